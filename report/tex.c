/* SPDX-License-Identifier: GPL-3.0-or-later */
/* report-values, LaTeX: text and numbers made safe for LaTeX, macros, and values.tex
   itself (write_values calls the table and sentence writers). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "values.h"

/* ------------------------------------------------------------------ LaTeX output */

/* Text with the LaTeX specials escaped, line breaks allowed after / _ = , and the
   UTF-8 characters a results file is likely to hold mapped to LaTeX; any other
   non-ASCII character becomes '?', so that no input can break the build. */
void tex_text(FILE *f, const char *s)
{
	static const struct {
		unsigned cp;
		const char *tex;
	} map[] = {
		{0x3c3, "$\\sigma$"}, {0x3ba, "$\\kappa$"}, {0x3bb, "$\\lambda$"}, {0x3bc, "$\\mu$"},
		{0x3b3, "$\\gamma$"}, {0x3c9, "$\\omega$"}, {0x3c6, "$\\phi$"}, {0x3c0, "$\\pi$"},
		{0x3c1, "$\\rho$"}, {0x3b5, "$\\varepsilon$"}, {0x3c4, "$\\tau$"}, {0x394, "$\\Delta$"},
		{0x2264, "$\\le$"}, {0x2265, "$\\ge$"}, {0xb1, "$\\pm$"}, {0xd7, "$\\times$"},
		{0x2212, "$-$"}, {0x2013, "--"}, {0x2014, "---"}, {0x2026, "\\ldots{}"}, {0xb0, "$^\\circ$"},
		{0xb2, "$^2$"}, {0xb3, "$^3$"}, {0xb7, "$\\cdot$"}, {0x2248, "$\\approx$"},
		{0x2260, "$\\ne$"}, {0x2192, "$\\to$"}, {0x221e, "$\\infty$"}, {0x2018, "`"}, {0x2019, "'"},
		{0x201c, "``"}, {0x201d, "''"}, {0x2032, "$'$"},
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
		case '{': case '}': case '$': case '&': case '#': case '%':
			fprintf(f, "\\%c", c);
			break;
		case '_': fputs("\\_\\allowbreak{}", f); break;
		case '^': fputs("\\textasciicircum{}", f); break;
		case '~': fputs("\\textasciitilde{}", f); break;
		case '<': fputs("\\textless{}", f); break;
		case '>': fputs("\\textgreater{}", f); break;
		case '|': fputs("\\textbar{}", f); break;
		case '"': fputs("\\textquotedbl{}", f); break;
		case '/': fputs("/\\allowbreak{}", f); break;
		case '=': fputs("=\\allowbreak{}", f); break;
		case '\n': case '\r': case '\t': fputc(' ', f); break;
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

/* v +- e: v with `digits` significant digits, e with two (e left out when not finite) */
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
		json_object_object_foreach(o, k, v) {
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

/* what results.json says of a gate's enforcement */
static const char *enforced(int b)
{
	return b > 0 ? "enforced" : b == 0 ? "not enforced" : "enforcement not stated";
}

/* A list as one small inline paragraph "a; b; c.", so that page one keeps it: past
   LIST_MAX items the rest is counted (results.json has them all). */
#define LIST_MAX 10
/* The regression gate's estimate lines as results.json gives them: which gate and which
   are reported beside the gate (a redraw alone moves them by more than max_rel), each
   with the recorded value, the new one and the tolerance; a table body for page one. */
static void gate_lines(FILE *f, struct json_object *rg)
{
	struct json_object *a = jkey(rg, "lines");
	size_t n = a && json_object_is_type(a, json_type_array) ? json_object_array_length(a) : 0;
	macro_num(f, "GateMaxRel", 100 * jnum(jkey(rg, "max_rel")), 2);
	macro_begin(f, "GateLines");
	if (!n)
		fputs("\\multicolumn{6}{@{}l}{results.json lists no estimate lines.}\\tabularnewline\n", f);
	for (size_t i = 0; i < n; i++) {
		struct json_object *l = json_object_array_get_idx(a, i);
		const char *role = jstr(jkey(l, "role"));
		int gate = role && !strcmp(role, "gate"), pass = jbool(jkey(l, "pass"));
		double rec = jnum(jkey(l, "recorded")), tol = jnum(jkey(l, "tolerance"));
		fputs("\\texttt{", f);
		tex_json(f, jkey(l, "name"));
		fputs("} & ", f);
		fputs(gate ? "gate" : "reported", f);
		fputs(" & ", f);
		tex_num(f, jnum(jkey(l, "value")), 4);
		fputs(" & ", f);
		tex_num(f, rec, 4);
		fputs(" & ", f);
		tex_num(f, tol, 2);
		fprintf(f, " (%.1f\\%%) & ", isfinite(tol / rec) ? 100 * fabs(tol / rec) : NAN);
		if (gate)
			fputs(pass ? "\\textcolor{okgreen}{pass}" : "\\textcolor{red}{\\textbf{FAIL}}", f);
		else
			fputs(pass ? "(within)" : "(outside)", f);
		fputs("\\tabularnewline\n", f);
	}
	macro_end(f);
}

static void write_list(FILE *f, const char *name, struct json_object *a, const char *empty)
{
	macro_begin(f, name);
	size_t n = a && json_object_is_type(a, json_type_array) ? json_object_array_length(a) : 0;
	if (n > 6)
		fprintf(f, "(%zu) ", n);
	for (size_t i = 0; i < n && i < LIST_MAX; i++) {
		fputs(i ? "; " : "", f);
		tex_json(f, json_object_array_get_idx(a, i));
	}
	if (n > LIST_MAX)
		fprintf(f, "; \\ldots{} and %zu more (all in results.json)", n - LIST_MAX);
	fputs(n ? "." : empty, f);
	macro_end(f);
}

void write_values(struct ctx *c)
{
	FILE *f = open_out(c->rep, "values.tex");
	if (!f)
		return;
	fputs("% written by report-values from results.json, the run folders and table1.ini\n", f);
	macro_text(f, "ResultsStatus", c->res_status);
	fprintf(f, "\\newcommand\\HaveResults{%d}\n", c->res ? 1 : 0);
	struct json_object *pv = jkey(c->res, "provenance");
	macro_begin(f, "Commit");
	tex_json(f, jkey(pv, "commit"));
	if (jbool(jkey(pv, "uncommitted_changes")) == 1)
		fputs(" (with uncommitted changes)", f);
	macro_end(f);
	macro_begin(f, "Compiler");
	tex_json(f, jkey(pv, "compiler"));
	macro_end(f);
	macro_begin(f, "RunDate");
	tex_json(f, jkey(pv, "date"));
	macro_end(f);
	macro_begin(f, "Cores");
	tex_json(f, jkey(pv, "cores"));
	macro_end(f);
	macro_begin(f, "Subset");
	tex_json(f, jkey(c->res, "subset"));
	macro_end(f);

	struct json_object *g = jkey(c->res, "gate");
	struct json_object *rp = jkey(g, "reproduction"), *rg = jkey(g, "regression");
	const char *verdict = jstr(jkey(rp, "verdict"));
	int rpass = jbool(jkey(rp, "pass"));
	if (rpass < 0 && verdict)
		rpass = strcmp(verdict, "REPRODUCED") == 0;
	macro_text(f, "ReproVerdict", verdict ? verdict : rpass == 1 ? "REPRODUCED" : rpass == 0 ? "NOT REPRODUCED"
												 : "NO VERDICT");
	macro_text(f, "ReproState", state(rpass));
	write_list(f, "ReproReasons", jkey(rp, "reasons"), "none given.");
	int gpass = jbool(jkey(rg, "pass"));
	macro_text(f, "GateState", state(gpass));
	write_list(f, "GateFailures", jkey(rg, "failures"), gpass == 1 ? "none." : "none listed.");
	gate_lines(f, rg);

	/* the four sigmas; the reproduction's agreement over the benchmarks it lists */
	const char *rlist = jstr(jkey(rp, "benchmarks"));
	int nsig = 0, nrep = 0;
	for (int b = 0; b < NBENCH; b++) {
		struct json_object *o = bench(c, b);
		c->sigma[b] = jnum(jkey(o, "sigma"));
		c->sigma_err[b] = jnum(jkey(o, "sigma_err"));
		c->sigma_spread[b] = jnum(jkey(o, "sigma_spread"));
		struct json_object *k = jkey(o, "sigma_realisations");
		c->nreal[b] = k && json_object_is_type(k, json_type_array) ? (int)json_object_array_length(k) : -1;
		double chi2 = jnum(jkey(o, "scatter_chi2")), dof = jnum(jkey(o, "scatter_dof"));
		c->scatter[b] = dof > 0 && chi2 >= 0 ? sqrt(chi2 / dof) : NAN;
		/* the paper's values come from results.json (vv judge reads reference/paper.ini) */
		c->paper[b] = jnum(jkey(o, "paper_sigma"));
		/* without a list in results.json: the benchmarks with a paper value */
		if (rlist ? !listed(rlist, BENCH[b]) : !isfinite(c->paper[b]))
			continue;
		nrep++;
		if (isfinite(c->sigma[b]))
			nsig++;
	}
	c->theory_stress = jnum(jpath(c->res, "theory.stress"));
	c->theory_stress_se = jnum(jpath(c->res, "theory.stress_se"));
	macro_begin(f, "SigmaRows");
	for (int b = 0; b < NBENCH; b++)
		sigma_row(f, c, b);
	macro_end(f);
	/* the reproduction's ratio and verdicts, as vv judge wrote them */
	double ratio = nsig == nrep && nsig > 1 ? jnum(jkey(rp, "ratio")) : NAN;
	fprintf(f, "\\newcommand\\NRepro{%d}\n", nrep);
	macro_num(f, "SigmaRatio", ratio, 3);
	macro_text(f, "SigmaRatioState", state(isfinite(ratio) ? jbool(jkey(rp, "ratio_pass")) : -1));
	macro_text(f, "BandState", state(nsig == nrep && nrep ? jbool(jkey(rp, "band_pass")) : -1));
	double lo = NAN, hi = NAN;
	double band[2];
	if (jnums(jkey(rp, "band"), band, 2) == 2)
		lo = band[0], hi = band[1];
	macro_num(f, "BandLo", lo, 3);
	macro_num(f, "BandHi", hi, 3);
	macro_num(f, "RatioMax", jnum(jkey(rp, "max_over_min_limit")), 3);
	macro_text(f, "GateEnforced", enforced(jbool(jkey(rg, "enforced"))));
	macro_text(f, "ReproEnforced", enforced(jbool(jkey(rp, "enforced"))));

	write_table1(f, c);
	write_checks(f, c);
	write_runs(f, c);
	write_variants(f, c);
	write_bench_details(f, c);
	write_sentences(f, c);
	write_compare(f, c);
	write_study(f, c);
	fclose(f);
}
