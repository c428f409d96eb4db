/* SPDX-License-Identifier: GPL-3.0-or-later */
/* report-values, LaTeX: text and numbers made safe for LaTeX, and the macros of
   values.tex, for every section's writer. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "latex.h"
#include "values.h"

/* Text with the LaTeX specials escaped, line breaks allowed after / _ = , and the
   UTF-8 characters a results file is likely to hold mapped to LaTeX; any other
   non-ASCII character becomes '?', so that no input can break the build. */
void tex_text(FILE *f, const char *s)
{
	static const struct {
		unsigned cp;
		const char *tex;
	} map[] = {
		{ 0x3c3, "$\\sigma$" },   { 0x3ba, "$\\kappa$" },
		{ 0x3bb, "$\\lambda$" },  { 0x3bc, "$\\mu$" },
		{ 0x3b3, "$\\gamma$" },   { 0x3c9, "$\\omega$" },
		{ 0x3c6, "$\\phi$" },     { 0x3c0, "$\\pi$" },
		{ 0x3c1, "$\\rho$" },     { 0x3b5, "$\\varepsilon$" },
		{ 0x3c4, "$\\tau$" },     { 0x394, "$\\Delta$" },
		{ 0x2264, "$\\le$" },     { 0x2265, "$\\ge$" },
		{ 0xb1, "$\\pm$" },       { 0xd7, "$\\times$" },
		{ 0x2212, "$-$" },        { 0x2013, "--" },
		{ 0x2014, "---" },        { 0x2026, "\\ldots{}" },
		{ 0xb0, "$^\\circ$" },    { 0xb2, "$^2$" },
		{ 0xb3, "$^3$" },         { 0xb7, "$\\cdot$" },
		{ 0x2248, "$\\approx$" }, { 0x2260, "$\\ne$" },
		{ 0x2192, "$\\to$" },     { 0x221e, "$\\infty$" },
		{ 0x2018, "`" },          { 0x2019, "'" },
		{ 0x201c, "``" },         { 0x201d, "''" },
		{ 0x2032, "$'$" },
	};
	if (!s) {
		fputs("n/a", f);
		return;
	}
	const unsigned char *p = (const unsigned char *)s;
	while (*p) {
		unsigned c = *p;
		if (c >= 0x80) {
			unsigned cp = 0;
			int len = c >= 0xf0 ? 4 : c >= 0xe0 ? 3 : c >= 0xc0 ? 2 : 1;
			cp = len == 1 ? c : c & (0x3f >> (len - 1));
			int k = 1;
			for (; k < len && (p[k] & 0xc0) == 0x80; k++)
				cp = (cp << 6) | (p[k] & 0x3f);
			const char *t = "?";
			for (size_t i = 0; i < sizeof map / sizeof map[0]; i++)
				if (map[i].cp == cp)
					t = map[i].tex;
			fputs(t, f);
			p += k;
			continue;
		}
		switch (c) {
		case '\\': fputs("\\textbackslash{}", f); break;
		case '{':
		case '}':
		case '$':
		case '&':
		case '#':
		case '%': fprintf(f, "\\%c", c); break;
		case '_': fputs("\\_\\allowbreak{}", f); break;
		case '^': fputs("\\textasciicircum{}", f); break;
		case '~': fputs("\\textasciitilde{}", f); break;
		case '<': fputs("\\textless{}", f); break;
		case '>': fputs("\\textgreater{}", f); break;
		case '|': fputs("\\textbar{}", f); break;
		case '"': fputs("\\textquotedbl{}", f); break;
		case '/': fputs("/\\allowbreak{}", f); break;
		case '=': fputs("=\\allowbreak{}", f); break;
		case '\n':
		case '\r':
		case '\t': fputc(' ', f); break;
		default:
			if (c >= 0x20)
				fputc((int)c, f);
		}
		p++;
	}
}

/* A number inside math in the format fmt, or \mathrm{n/a} when it is missing. */
void tex_in_math(FILE *f, const char *fmt, double v)
{
	if (!isfinite(v))
		fputs("\\mathrm{n/a}", f);
	else
		fprintf(f, fmt, v);
}

/* A number in math mode with `digits` significant digits, "n/a" when not finite. */
void tex_num(FILE *f, double v, int digits)
{
	if (!isfinite(v)) {
		fputs("n/a", f);
		return;
	}
	char b[64];
	sfmt(b, sizeof b, "%.*g", digits, v);
	char *e = strchr(b, 'e');
	if (!e) {
		fprintf(f, "$%s$", b);
		return;
	}
	*e = 0;
	int ex = atoi(e + 1);
	if (strcmp(b, "1") == 0)
		fprintf(f, "$10^{%d}$", ex);
	else if (strcmp(b, "-1") == 0)
		fprintf(f, "$-10^{%d}$", ex);
	else
		fprintf(f, "$%s\\times10^{%d}$", b, ex);
}

/* value +- error (two digits), or the value alone when the error is missing */
void tex_pm(FILE *f, double v, double e, int digits)
{
	tex_num(f, v, digits);
	if (isfinite(v) && isfinite(e)) {
		fputs(" $\\pm$ ", f);
		tex_num(f, e, 2);
	}
}

/* A value of a key = value file: a number as tex_num (case.txt writes %.17g), else text. */
void tex_value(FILE *f, const char *s)
{
	char *end;
	double v = s ? strtod(s, &end) : NAN;
	if (s && end != s && *end == 0)
		tex_num(f, v, 6);
	else
		tex_text(f, s);
}

/* Any JSON value as short text: numbers as tex_num, arrays of up to 8 items. */
void tex_json(FILE *f, struct json_object *o)
{
	if (!o) {
		fputs("n/a", f);
		return;
	}
	switch (json_object_get_type(o)) {
	case json_type_null: fputs("n/a", f); break;
	case json_type_boolean: fputs(json_object_get_boolean(o) ? "yes" : "no", f); break;
	case json_type_double:
	case json_type_int: tex_num(f, json_object_get_double(o), 4); break;
	case json_type_string: tex_text(f, json_object_get_string(o)); break;
	case json_type_array: {
		size_t n = json_object_array_length(o);
		fputc('[', f);
		for (size_t i = 0; i < n && i < 8; i++) {
			if (i)
				fputs(", ", f);
			tex_json(f, json_object_array_get_idx(o, i));
		}
		if (n > 8)
			fprintf(f, ", \\ldots{} (%zu)", n);
		fputc(']', f);
		break;
	}
	case json_type_object: {
		int first = 1;
		fputc('(', f);
		json_object_object_foreach(o, k, v)
		{
			fputs(first ? "" : "; ", f);
			first = 0;
			tex_text(f, k);
			fputs(" = ", f);
			tex_json(f, v);
		}
		fputc(')', f);
		break;
	}
	}
}

void macro_begin(FILE *f, const char *name)
{
	fprintf(f, "\\newcommand\\%s{", name);
}

void macro_end(FILE *f)
{
	fputs("}\n", f);
}

void macro_text(FILE *f, const char *name, const char *s)
{
	macro_begin(f, name);
	tex_text(f, s);
	macro_end(f);
}

void macro_num(FILE *f, const char *name, double v, int digits)
{
	macro_begin(f, name);
	tex_num(f, v, digits);
	macro_end(f);
}

/* "pass", "fail" or "unknown", for \ifstate tests in report.tex */
const char *state(int b)
{
	return b > 0 ? "pass" : b == 0 ? "fail" : "unknown";
}
