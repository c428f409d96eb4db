/* report-values: the numbers of the report and the data of its figures, taken from
   OUT/results.json (written by `vv judge`), the run folders OUT/runs/<case>/<variant>/
   and reference/table1.ini. Writes
     OUT/report/values.tex          \newcommand macros and table rows for report/report.tex
     OUT/figures/data/select.sh     which run folders and snapshots the figures use (sh)
     OUT/figures/data/NAME.gp        scalars for the gnuplot scripts (have_* flags for missing)
     OUT/figures/data/NAME.dat, .csv columns for the gnuplot scripts
     OUT/figures/data/fig1.vtk      the initial droplet thinned for the velocity arrows
   Anything missing (no results.json, a key absent or null, no run folder) becomes
   "n/a" or a have_* = 0 flag and a visible note: the report must build from any state.
   Usage: report-values [--out DIR] [--table FILE]; DIR defaults to $REPORT_OUT or "out". */
#include "data.h"
#include "output.h"

#include <dirent.h>
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#define PI 3.14159265358979323846
#define PATHLEN 1024

/* snprintf that truncates quietly: names and paths here are far shorter than the buffers */
static int sfmt(char *dst, size_t cap, const char *fmt, ...) __attribute__((format(printf, 3, 4)));
static int sfmt(char *dst, size_t cap, const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	int n = vsnprintf(dst, cap, fmt, ap);
	va_end(ap);
	return n;
}

/* The paper's values (seed section 3: sigma from Eq. (12), Eq. (13), Eq. (14)) and the
   reproduction band of the brief; results.json's own values win where it has them. */
static const char *const BENCH[3] = {"droplet_oscillation", "capillary_pressure", "capillary_rise"};
static const char *const BENCH_TITLE[3] = {"Droplet oscillation (Eq.~(12))", "Capillary pressure (Eq.~(13))",
					   "Capillary rise (Eq.~(14))"};
static const double SIGMA_PAPER[3] = {0.044, 0.037, 0.041};
static const double BAND_LO = 0.033, BAND_HI = 0.048, RATIO_MAX = 1.25;

/* ------------------------------------------------------------------ small helpers */

static int exists(const char *path)
{
	struct stat st;
	return stat(path, &st) == 0;
}

static FILE *open_out(const char *dir, const char *name)
{
	char p[PATHLEN];
	sfmt(p, sizeof p, "%s/%s", dir, name);
	FILE *f = fopen(p, "w");
	if (!f)
		fprintf(stderr, "report-values: cannot write %s: %s\n", p, strerror(errno));
	return f;
}

static int cmp_str(const void *a, const void *b)
{
	return strcmp(*(char *const *)a, *(char *const *)b);
}

/* Sorted names of the entries of dir (no dot files); NULL-terminated, malloc'd. */
static char **list_dir(const char *dir, int *n)
{
	*n = 0;
	DIR *d = opendir(dir);
	if (!d)
		return NULL;
	char **v = NULL;
	int cap = 0;
	struct dirent *e;
	while ((e = readdir(d))) {
		if (e->d_name[0] == '.')
			continue;
		if (*n + 2 > cap) {
			cap = cap ? 2 * cap : 16;
			char **w = realloc(v, (size_t)cap * sizeof *w);
			if (!w)
				break;
			v = w;
		}
		v[(*n)++] = strdup(e->d_name);
		v[*n] = NULL;
	}
	closedir(d);
	if (v)
		qsort(v, (size_t)*n, sizeof *v, cmp_str);
	return v;
}

static void free_list(char **v, int n)
{
	for (int i = 0; i < n; i++)
		free(v[i]);
	free(v);
}

/* ------------------------------------------------------------------ JSON access */

static struct json_object *jkey(struct json_object *o, const char *key)
{
	struct json_object *v = NULL;
	if (o && json_object_is_type(o, json_type_object) && json_object_object_get_ex(o, key, &v))
		return v;
	return NULL;
}

/* o.a.b.c for keys without dots */
static struct json_object *jpath(struct json_object *o, const char *path)
{
	char buf[256];
	sfmt(buf, sizeof buf, "%s", path);
	char *save = NULL;
	for (char *k = strtok_r(buf, ".", &save); k && o; k = strtok_r(NULL, ".", &save))
		o = jkey(o, k);
	return o;
}

/* A number, or NaN for null, missing, or anything that is not a finite number. */
static double jnum(struct json_object *o)
{
	if (!o)
		return NAN;
	if (json_object_is_type(o, json_type_double) || json_object_is_type(o, json_type_int))
		return json_object_get_double(o);
	if (json_object_is_type(o, json_type_string)) {
		const char *s = json_object_get_string(o);
		char *end;
		double v = strtod(s, &end);
		return end != s && *end == 0 ? v : NAN;
	}
	return NAN;
}

/* The first of several candidate keys that holds a number. */
static double jnum_any(struct json_object *o, const char *const *keys)
{
	for (; *keys; keys++) {
		double v = jnum(jpath(o, *keys));
		if (isfinite(v))
			return v;
	}
	return NAN;
}

/* 1 true, 0 false, -1 missing or not a boolean */
static int jbool(struct json_object *o)
{
	if (o && json_object_is_type(o, json_type_boolean))
		return json_object_get_boolean(o);
	return -1;
}

static const char *jstr(struct json_object *o)
{
	return o && json_object_is_type(o, json_type_string) ? json_object_get_string(o) : NULL;
}

/* Array of numbers into v (NaN for non-numbers); returns the count, at most cap. */
static int jnums(struct json_object *o, double *v, int cap)
{
	if (!o || !json_object_is_type(o, json_type_array))
		return 0;
	int n = (int)json_object_array_length(o);
	if (n > cap)
		n = cap;
	for (int i = 0; i < n; i++)
		v[i] = jnum(json_object_array_get_idx(o, (size_t)i));
	return n;
}

/* ------------------------------------------------------------------ LaTeX output */

/* Text with the LaTeX specials escaped, line breaks allowed after / _ = , and the
   UTF-8 characters a results file is likely to hold mapped to LaTeX; any other
   non-ASCII character becomes '?', so that no input can break the build. */
static void tex_text(FILE *f, const char *s)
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

/* A number in math mode with `digits` significant digits, "n/a" when not finite. */
static void tex_num(FILE *f, double v, int digits)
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

/* A value of a key = value file: a number as tex_num (case.txt writes %.17g), else text. */
static void tex_value(FILE *f, const char *s)
{
	char *end;
	double v = s ? strtod(s, &end) : NAN;
	if (s && end != s && *end == 0)
		tex_num(f, v, 6);
	else
		tex_text(f, s);
}

/* Any JSON value as short text: numbers as tex_num, arrays of up to 8 items. */
static void tex_json(FILE *f, struct json_object *o)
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

static void macro_begin(FILE *f, const char *name)
{
	fprintf(f, "\\newcommand\\%s{", name);
}

static void macro_end(FILE *f)
{
	fputs("}\n", f);
}

static void macro_text(FILE *f, const char *name, const char *s)
{
	macro_begin(f, name);
	tex_text(f, s);
	macro_end(f);
}

static void macro_num(FILE *f, const char *name, double v, int digits)
{
	macro_begin(f, name);
	tex_num(f, v, digits);
	macro_end(f);
}

/* "pass", "fail" or "unknown", for \ifstate tests in report.tex */
static const char *state(int b)
{
	return b > 0 ? "pass" : b == 0 ? "fail" : "unknown";
}

/* ------------------------------------------------------------------ data files (libdata) */

/* A file that is there but malformed is said on stderr (figures.log) and treated as
   missing: the report must build from any state. */
static int said(int st, const struct mpf_error *err)
{
	if (st && strstr(err->msg, "cannot open") == NULL)
		fprintf(stderr, "report-values: %s\n", err->msg);
	return st ? -1 : 0;
}

/* series.csv (strict), the judge's tables (comments, text as NaN): 0 if it has rows */
static int series_read(const char *path, struct data_series *s)
{
	struct mpf_error err = {0};
	if (said(data_series_read(path, s, &err), &err))
		return -1;
	return s->n > 0 ? 0 : (data_series_free(s), -1);
}

static int table_read(const char *path, struct data_series *s)
{
	struct mpf_error err = {0};
	if (said(data_table_read(path, s, &err), &err))
		return -1;
	return s->n > 0 ? 0 : (data_series_free(s), -1);
}

static int snap_read(const char *path, struct data_snap *s)
{
	struct mpf_error err = {0};
	return said(data_snap_read(path, s, &err), &err);
}

/* table1.ini and case.txt through the solver's case parser */
static int case_read(const char *path, struct data_case *dc)
{
	struct mpf_error err = {0};
	return said(data_case_read(path, dc, &err), &err);
}

/* ------------------------------------------------------------------ run folders */

struct snaps {
	int n;
	char **path;
	double *t;
};

static void snaps_free(struct snaps *s)
{
	free_list(s->path, s->n);
	free(s->t);
	memset(s, 0, sizeof *s);
}

/* initial.vtk (t = 0), the snap_*.vtk in time order, and final.vtk if it is later. */
static void snaps_list(const char *dir, struct snaps *s)
{
	memset(s, 0, sizeof *s);
	int n;
	char **names = list_dir(dir, &n);
	s->path = calloc((size_t)n + 3, sizeof *s->path);
	s->t = calloc((size_t)n + 3, sizeof *s->t);
	if (!s->path || !s->t) {
		free_list(names, n);
		return;
	}
	char p[PATHLEN];
	sfmt(p, sizeof p, "%s/initial.vtk", dir);
	if (exists(p)) {
		s->path[s->n] = strdup(p);
		s->t[s->n++] = 0;
	}
	for (int i = 0; i < n; i++) {
		size_t len = strlen(names[i]);
		if (strncmp(names[i], "snap_", 5) || len < 9 || strcmp(names[i] + len - 4, ".vtk"))
			continue;
		sfmt(p, sizeof p, "%s/%s", dir, names[i]);
		double t = data_snap_time(p);
		if (!isfinite(t) || (s->n && t <= s->t[s->n - 1]))
			continue;  /* names are zero-padded steps: sorted by name is by time */
		s->path[s->n] = strdup(p);
		s->t[s->n++] = t;
	}
	sfmt(p, sizeof p, "%s/final.vtk", dir);
	double t = data_snap_time(p);
	if (isfinite(t) && (!s->n || t > s->t[s->n - 1])) {
		s->path[s->n] = strdup(p);
		s->t[s->n++] = t;
	}
	free_list(names, n);
}

/* The radius in a variant name "R<r>_...", NaN if none. */
static double variant_radius(const char *v)
{
	if (v[0] != 'R')
		return NAN;
	char *end;
	double r = strtod(v + 1, &end);
	return end != v + 1 && (*end == '_' || *end == 0) ? r : NAN;
}

/* Realisation 1 of the plain runs: a name "s1", "s1_..." or "R<r>_s1..." */
static int is_first_realisation(const char *v)
{
	const char *p = v;
	if (isfinite(variant_radius(v)))
		p = strchr(v, '_') + 1;
	return p[0] == 's' && p[1] == '1' && (p[2] == 0 || p[2] == '_');
}

/* The run folder a figure uses: realisation 1 (of the largest radius if want_largest),
   else the first folder in name order that has a series.csv. "" if none. */
static void pick_run(const char *out, const char *cas, int want_largest, char *dir, size_t cap)
{
	char base[PATHLEN];
	sfmt(base, sizeof base, "%s/runs/%s", out, cas);
	int n;
	char **v = list_dir(base, &n);
	int best = -1, any = -1;
	double rbest = -1;
	for (int i = 0; i < n; i++) {
		char p[PATHLEN];
		sfmt(p, sizeof p, "%s/%s/series.csv", base, v[i]);
		if (!exists(p))
			sfmt(p, sizeof p, "%s/%s/final.vtk", base, v[i]);
		if (!exists(p))
			continue;
		if (any < 0)
			any = i;
		if (!is_first_realisation(v[i]))
			continue;
		double r = variant_radius(v[i]);
		if (best < 0 || (want_largest && isfinite(r) && r > rbest)) {
			best = i;
			rbest = isfinite(r) ? r : rbest;
		}
	}
	if (best < 0)
		best = any;
	dir[0] = 0;
	if (best >= 0)
		sfmt(dir, cap, "%s/%s", base, v[best]);
	free_list(v, n);
}

/* Indices of the snapshots nearest to t0 + k (t1 - t0) / (m - 1), k = 0..m-1, without
   repeats; returns how many. */
static int pick_times(const struct snaps *s, double t0, double t1, int m, int *idx)
{
	int k = 0;
	for (int j = 0; j < m && s->n; j++) {
		double target = m > 1 ? t0 + j * (t1 - t0) / (m - 1) : t0;
		int best = 0;
		for (int i = 1; i < s->n; i++)
			if (fabs(s->t[i] - target) < fabs(s->t[best] - target))
				best = i;
		if (k == 0 || best != idx[k - 1])
			idx[k++] = best;
	}
	return k;
}

static void sh_quote(FILE *f, const char *s)
{
	fputc('\'', f);
	for (; *s; s++)
		if (*s == '\'')
			fputs("'\\''", f);
		else
			fputc(*s, f);
	fputc('\'', f);
}

static void gp_num(FILE *f, const char *name, double v)
{
	/* gnuplot reads these with `load`: a have_ flag for each value that may be missing */
	fprintf(f, "have_%s = %d\n%s = %.10g\n", name, isfinite(v) ? 1 : 0, name, isfinite(v) ? v : 0.0);
}

/* ------------------------------------------------------------------ the report */

struct ctx {
	char out[PATHLEN], table[PATHLEN], data[PATHLEN], rep[PATHLEN];
	struct json_object *res;   /* NULL when results.json is missing or unreadable */
	char res_status[512];
	char dir_drop[PATHLEN], dir_press[PATHLEN], dir_rise[PATHLEN];
	struct data_case table1, casekv;
	int have_table1, have_case;
	double sigma[3], sigma_err[3], sigma_spread[3], paper[3];
	char fit_source[128], circle_source[128];  /* where the fitted curves came from */
};

static struct json_object *bench(const struct ctx *c, int b)
{
	return jpath(jkey(c->res, "benchmarks"), BENCH[b]);
}

/* select.sh: the folders and snapshots the figures use; fig1.vtk; menisci data. */
static void write_select(struct ctx *c)
{
	FILE *f = open_out(c->data, "select.sh");
	if (!f)
		return;
	fputs("# written by report-values: the run folders and snapshots of the figures\n", f);
	fputs("drop_dir=", f);
	sh_quote(f, c->dir_drop);
	fputs("\npress_dir=", f);
	sh_quote(f, c->dir_press);
	fputs("\nrise_dir=", f);
	sh_quote(f, c->dir_rise);
	fputc('\n', f);

	/* Fig. 2: nine snapshots over one period from t = 0 (the fitted period, else
	   Eq. (12) with the paper's sigma). */
	struct snaps s;
	snaps_list(c->dir_drop, &s);
	double R = jnum_any(bench(c, 0), (const char *const[]){"R", "radius_equivalent", NULL});
	if (!isfinite(R))
		R = 0.3;
	double T = jnum(jpath(bench(c, 0), "period"));
	const char *Tsrc = "the fitted period";
	if (!isfinite(T) || T <= 0) {
		T = 2 * PI * sqrt(R * R * R / (6 * SIGMA_PAPER[0]));
		Tsrc = "no fitted period: Eq. (12) with the paper's sigma";
	}
	int idx[16], m = s.n ? pick_times(&s, 0, T, 9, idx) : 0;
	double ext = 0;
	fputs("fig2_snaps='", f);
	for (int k = 0; k < m; k++) {
		fprintf(f, "%s%s", k ? " " : "", s.path[idx[k]]);
		struct data_snap p;
		if (snap_read(s.path[idx[k]], &p) == 0) {
			double xc = 0, yc = 0;
			for (size_t i = 0; i < p.n; i++) {
				xc += p.x[i];
				yc += p.y[i];
			}
			xc /= p.n;
			yc /= p.n;
			for (size_t i = 0; i < p.n; i++) {
				ext = fmax(ext, fabs(p.x[i] - xc));
				ext = fmax(ext, fabs(p.y[i] - yc));
			}
			data_snap_free(&p);
		}
	}
	fprintf(f, "'\nfig2_period=%.4g\nfig2_period_source=", T);
	sh_quote(f, Tsrc);
	fputc('\n', f);
	ext = ext > 0 ? 1.06 * ext + 0.01 : 0.4;
	fprintf(f, "fig2_view='%.6g %.6g %.6g %.6g'\n", -ext, -ext, ext, ext);
	snaps_free(&s);

	/* Fig. 1: the initial droplet thinned to every other lattice site, so that the
	   arrows can be seen. */
	char p[PATHLEN];
	sfmt(p, sizeof p, "%s/initial.vtk", c->dir_drop);
	struct data_snap in;
	if (c->dir_drop[0] && snap_read(p, &in) == 0 && data_snap_field(&in, "velocity", 3)) {
		const double *u = data_snap_field(&in, "velocity", 3), *ty = data_snap_field(&in, "type", 1);
		double l0 = 0.01, xmin = in.x[0], ymin = in.y[0], umax = 0, ext1 = 0;
		const char *l0s = c->have_case ? data_case_get(&c->casekv, "l0") : NULL;
		if (l0s)
			l0 = atof(l0s);
		for (size_t i = 0; i < in.n; i++) {
			xmin = fmin(xmin, in.x[i]);
			ymin = fmin(ymin, in.y[i]);
		}
		int keep = 0;
		char *sel = calloc((size_t)in.n, 1);
		for (size_t i = 0; sel && i < in.n; i++) {
			long ix = lround((in.x[i] - xmin) / l0), iy = lround((in.y[i] - ymin) / l0);
			if (ix % 2 == 0 && iy % 2 == 0) {
				sel[i] = 1;
				keep++;
			}
			umax = fmax(umax, hypot(u[3 * i], u[3 * i + 1]));
			ext1 = fmax(ext1, fmax(fabs(in.x[i]), fabs(in.y[i])));
		}
		FILE *v = sel ? open_out(c->data, "fig1.vtk") : NULL;
		if (v) {
			fprintf(v, "# vtk DataFile Version 3.0\nfig1: every other site of %s t=0\nASCII\n"
				   "DATASET POLYDATA\nPOINTS %d double\n", p, keep);
			for (size_t i = 0; i < in.n; i++)
				if (sel[i])
					fprintf(v, "%.10g %.10g 0\n", in.x[i], in.y[i]);
			fprintf(v, "VERTICES %d %d\n", keep, 2 * keep);
			for (int i = 0; i < keep; i++)
				fprintf(v, "1 %d\n", i);
			fprintf(v, "POINT_DATA %d\nSCALARS type int 1\nLOOKUP_TABLE default\n", keep);
			for (size_t i = 0; i < in.n; i++)
				if (sel[i])
					fprintf(v, "%d\n", ty ? (int)ty[i] : 0);
			fputs("VECTORS velocity double\n", v);
			for (size_t i = 0; i < in.n; i++)
				if (sel[i])
					fprintf(v, "%.10g %.10g 0\n", u[3 * i], u[3 * i + 1]);
			fclose(v);
			/* the longest arrow about 1.8 l0 long, the scale rounded down to 1, 2 or 5
			   times a power of ten so that the title can say it plainly */
			double scale = umax > 0 ? 1.8 * l0 / umax : 1;
			double dec = pow(10, floor(log10(scale))), mant = scale / dec;
			scale = (mant >= 5 ? 5 : mant >= 2 ? 2 : 1) * dec;
			fprintf(f, "fig1_scale=%.3g\nfig1_umax=%.6g\nfig1_view='%.6g %.6g %.6g %.6g'\nfig1_radius=%.6g\n",
				scale, umax, -ext1 - 3 * l0, -ext1 - 3 * l0, ext1 + 3 * l0, ext1 + 3 * l0, 0.3 * l0);
		}
		free(sel);
		data_snap_free(&in);
	}

	/* Fig. 7: six snapshots from t = 0 to equilibrium (results.json's time, else the
	   last snapshot). Fig. 8: the last one. */
	static const char *const teq_keys[] = {"t_eq", "t_equilibrium", "equilibrium_t", "eq_t0", "t_eq0", NULL};
	snaps_list(c->dir_rise, &s);
	double teq = jnum_any(bench(c, 2), teq_keys);
	double tlast = s.n ? s.t[s.n - 1] : 0;
	if (!isfinite(teq) || teq <= 0 || teq > tlast)
		teq = tlast;
	m = s.n ? pick_times(&s, 0, teq, 6, idx) : 0;
	fputs("fig7_snaps='", f);
	for (int k = 0; k < m; k++)
		fprintf(f, "%s%s", k ? " " : "", s.path[idx[k]]);
	fputs("'\n", f);
	fclose(f);

	/* Fig. 8 data: surface particles and walls of the last snapshot. */
	struct data_snap last;
	if (s.n && snap_read(s.path[s.n - 1], &last) == 0) {
		const double *ty = data_snap_field(&last, "type", 1), *sf = data_snap_field(&last, "surface", 1);
		FILE *a = open_out(c->data, "menisci_surface.dat"), *w = open_out(c->data, "menisci_walls.dat");
		if (a && w) {
			fprintf(a, "# x [m]  y [m]: surface fluid particles of %s (t = %g)\n", s.path[s.n - 1], last.t);
			fputs("# x [m]  y [m]: wall particles\n", w);
			for (size_t i = 0; i < last.n; i++) {
				int wall = ty && ty[i] > 0.5;
				if (wall)
					fprintf(w, "%.8g %.8g\n", last.x[i], last.y[i]);
				else if (sf && sf[i] > 0.5)
					fprintf(a, "%.8g %.8g\n", last.x[i], last.y[i]);
			}
		}
		if (a)
			fclose(a);
		if (w)
			fclose(w);
		data_snap_free(&last);
	}
	snaps_free(&s);
}

/* the gnuplot scalars and columns */
/* The judge's figure data OUT/data/<data_name><suffix>: <bench><suffix> if there,
   else the first file (in name order) ending in suffix; "" if none. */
static void judge_data(const char *out, const char *benchname, const char *suffix, char *path, size_t cap)
{
	char dir[PATHLEN];
	sfmt(dir, sizeof dir, "%s/data", out);
	sfmt(path, cap, "%s/%s%s", dir, benchname, suffix);
	if (exists(path))
		return;
	path[0] = 0;
	int n;
	char **v = list_dir(dir, &n);
	size_t ls = strlen(suffix);
	for (int i = 0; i < n && !path[0]; i++) {
		size_t l = strlen(v[i]);
		if (l > ls && strcmp(v[i] + l - ls, suffix) == 0)
			sfmt(path, cap, "%s/%s", dir, v[i]);
	}
	free_list(v, n);
}

/* The first local maximum of y (a crest of the fitted curve), NaN if none. */
static double first_crest(const double *t, const double *y, int n)
{
	for (int i = 1; i + 1 < n; i++)
		if (isfinite(y[i - 1]) && isfinite(y[i]) && isfinite(y[i + 1]) && y[i] >= y[i - 1] && y[i] > y[i + 1])
			return t[i];
	return NAN;
}

static void write_plot_data(struct ctx *c)
{
	struct json_object *d = bench(c, 0), *p = bench(c, 1), *r = bench(c, 2);
	/* Fig. 3: the fitted curve over its window, sampled from the parameters when
	   results.json has them (c + A exp(-gamma t) cos(omega t + phi)), else the judge's
	   own curve (out/data/droplet_oscillation_rx.csv, column fit_rx). */
	double fc = jnum(jkey(d, "c")), fA = jnum(jkey(d, "A")), fg = jnum(jkey(d, "gamma"));
	double fw = jnum(jkey(d, "omega")), fphi = jnum(jkey(d, "phi"));
	double t0 = jnum(jkey(d, "fit_t0")), t1 = jnum(jkey(d, "fit_t1"));
	double win[2];
	if ((!isfinite(t0) || !isfinite(t1)) &&
	    jnums(jpath(c->res, "subset_detail.droplet_oscillation.fit_window"), win, 2) == 2)
		t0 = win[0], t1 = win[1];
	int have_fit = 0;
	double crest = NAN;
	char csv[PATHLEN + 32];
	judge_data(c->out, BENCH[0], "_rx.csv", csv, sizeof csv);
	FILE *f = open_out(c->data, "droplet_fit.csv");
	if (f) {
		fputs("t,fit\n", f);  /* t [s], fitted x radius [m]; comma-separated like series.csv */
		struct data_series s;
		if (isfinite(fc) && isfinite(fA) && isfinite(fg) && isfinite(fw) && isfinite(fphi) && isfinite(t0) &&
		    isfinite(t1) && t1 > t0) {
			double tt[401], yy[401];
			for (int i = 0; i <= 400; i++) {
				tt[i] = t0 + (t1 - t0) * i / 400;
				yy[i] = fc + fA * exp(-fg * tt[i]) * cos(fw * tt[i] + fphi);
				fprintf(f, "%.10g,%.10g\n", tt[i], yy[i]);
			}
			have_fit = 1;
			crest = first_crest(tt, yy, 401);
			sfmt(c->fit_source, sizeof c->fit_source, "the fit parameters of results.json");
		} else if (table_read(csv, &s) == 0) {
			const double *t = data_series_col(&s, "t"), *y = data_series_col(&s, "fit_rx");
			for (size_t i = 0; t && y && i < s.n; i++)
				if (isfinite(t[i]) && isfinite(y[i])) {
					fprintf(f, "%.10g,%.10g\n", t[i], y[i]);
					have_fit = 1;
				}
			if (t && y)
				crest = first_crest(t, y, (int)s.n);
			if (have_fit)
				sfmt(c->fit_source, sizeof c->fit_source, "the judge's fitted curve (%s)", csv + strlen(c->out) + 1);
			data_series_free(&s);
		}
		fclose(f);
	}
	f = open_out(c->data, "droplet.gp");
	if (f) {
		fputs("# written by report-values from results.json: the damped-sinusoid fit\n", f);
		fprintf(f, "have_fit = %d\n", have_fit);
		gp_num(f, "fit_t0", t0);
		gp_num(f, "fit_t1", t1);
		gp_num(f, "fit_period", jnum(jkey(d, "period")));
		gp_num(f, "crest", crest);
		double R = jnum_any(d, (const char *const[]){"R", "radius_equivalent", NULL});
		gp_num(f, "R", R);
		if (!isfinite(R))
			R = 0.3;   /* seed section 3.1 */
		/* Eq. (12) with the paper's sigma, rho = rho0 = 1 (Table 1: m / l0^2) */
		fprintf(f, "sigma_paper = %.6g\ntau_paper = %.10g\n", SIGMA_PAPER[0],
			2 * PI * sqrt(R * R * R / (6 * SIGMA_PAPER[0])));
		fclose(f);
	}
	f = open_out(c->data, "capillary_pressure.dat");
	int npts = 0;
	if (f) {
		double R[64], P[64], E[64], M[64];
		int n = jnums(jkey(p, "radii"), R, 64), np = jnums(jkey(p, "p_in"), P, 64);
		int ne = jnums(jkey(p, "p_in_err"), E, 64), nm = jnums(jkey(p, "p_mech"), M, 64);
		if (np < n)
			n = np;
		/* p_mech: the interior mechanical (virial) pressure, NaN when absent */
		fputs("# 1/R [1/m]  P_in [N/m]  P_in error [N/m]  R [m]  P_mech [N/m]\n", f);
		for (int i = 0; i < n; i++)
			if (isfinite(R[i]) && R[i] > 0 && isfinite(P[i])) {
				fprintf(f, "%.10g %.10g %.10g %.10g %.10g\n", 1 / R[i], P[i],
					i < ne && isfinite(E[i]) ? E[i] : 0.0, R[i], i < nm ? M[i] : NAN);
				npts++;
			}
		fclose(f);
	}
	f = open_out(c->data, "capillary_pressure.gp");
	if (f) {
		fputs("# written by report-values from results.json: the Young-Laplace fit\n", f);
		fprintf(f, "npts = %d\n", npts);
		gp_num(f, "sigma", jnum(jkey(p, "sigma")));
		gp_num(f, "intercept", jnum(jkey(p, "intercept")));
		gp_num(f, "sigma_mech", jnum(jkey(p, "sigma_mech")));
		gp_num(f, "intercept_mech", jnum(jkey(p, "intercept_mech")));
		fprintf(f, "sigma_paper = %.6g\n", SIGMA_PAPER[1]);
		fclose(f);
	}
	/* Fig. 8: circle centres and radii from results.json where it has them, else the
	   judge's last circle fit of the first realisation (data/capillary_rise_menisci.csv:
	   run,t,h1,h2,r1,r2,xc1,yc1,xc2,yc2,...) */
	double cx[3] = {NAN, NAN, NAN}, cy[3] = {NAN, NAN, NAN}, cr[3] = {NAN, NAN, NAN}, ch[3] = {NAN, NAN, NAN};
	for (int k = 1; k <= 2; k++) {
		char kx[3][4][24];
		const char *kp[3][5];
		static const char *const fmt[3][4] = {{"circle%d_xc", "xc%d", "x%d_c", "c%d_x"},
						      {"circle%d_yc", "yc%d", "y%d_c", "c%d_y"},
						      {"circle%d_r", "r%d", "R%d", "circle%d_R"}};
		for (int a = 0; a < 3; a++) {
			for (int b = 0; b < 4; b++) {
				sfmt(kx[a][b], sizeof kx[a][b], fmt[a][b], k);
				kp[a][b] = kx[a][b];
			}
			kp[a][4] = NULL;
		}
		char hk[8];
		sfmt(hk, sizeof hk, "h%d", k);
		cx[k] = jnum_any(r, kp[0]);
		cy[k] = jnum_any(r, kp[1]);
		cr[k] = jnum_any(r, kp[2]);
		ch[k] = jnum(jkey(r, hk));
	}
	judge_data(c->out, BENCH[2], "_menisci.csv", csv, sizeof csv);
	struct data_series m;
	if ((!isfinite(cx[1]) || !isfinite(cy[1]) || !isfinite(cx[2]) || !isfinite(cy[2])) && table_read(csv, &m) == 0) {
		/* the rows of the first run come first; the run column is text (NaN here), so
		   take the last row before the time goes back */
		const double *t = data_series_col(&m, "t");
		int last = 0;
		while (t && (size_t)last + 1 < m.n && t[last + 1] > t[last])
			last++;
		static const char *const col[4][3] = {{"xc1", "xc2"}, {"yc1", "yc2"}, {"r1", "r2"}, {"h1", "h2"}};
		double *dst[4] = {cx, cy, cr, ch};
		for (int a = 0; a < 4; a++)
			for (int k = 1; k <= 2; k++) {
				const double *v = data_series_col(&m, col[a][k - 1]);
				if (v)
					dst[a][k] = v[last];
			}
		sfmt(c->circle_source, sizeof c->circle_source, "the judge's last circle fit (%s)",
		     csv + strlen(c->out) + 1);
		data_series_free(&m);
	} else if (isfinite(cx[1]))
		sfmt(c->circle_source, sizeof c->circle_source, "results.json");
	f = open_out(c->data, "capillary_rise.gp");
	if (f) {
		fputs("# written by report-values: the fitted menisci (results.json or data/capillary_rise_menisci.csv)\n", f);
		for (int k = 1; k <= 2; k++) {
			char name[16];
			sfmt(name, sizeof name, "c%d_x", k);
			gp_num(f, name, cx[k]);
			sfmt(name, sizeof name, "c%d_y", k);
			gp_num(f, name, cy[k]);
			sfmt(name, sizeof name, "c%d_r", k);
			gp_num(f, name, cr[k]);
			sfmt(name, sizeof name, "h%d", k);
			gp_num(f, name, ch[k]);
		}
		gp_num(f, "dh", jnum(jkey(r, "h1_minus_h2")));
		fclose(f);
	}
}

static void sigma_row(FILE *f, const struct ctx *c, int b)
{
	fprintf(f, "%s & ", BENCH_TITLE[b]);
	tex_num(f, c->sigma[b], 4);
	fputs(" & ", f);
	if (isfinite(c->sigma_err[b]))
		tex_num(f, c->sigma_err[b], 2);
	else
		fputs("n/a", f);
	fputs(" & ", f);
	tex_num(f, c->sigma_spread[b], 2);
	fputs(" & ", f);
	tex_num(f, c->paper[b], 3);
	fputs(" & ", f);
	double s = c->sigma[b];
	if (!isfinite(s))
		fputs("\\textcolor{red}{n/a}", f);
	else if (s >= BAND_LO && s <= BAND_HI)
		fputs("\\textcolor{okgreen}{yes}", f);
	else
		fputs("\\textcolor{red}{no}", f);
	fputs(" \\\\\n", f);
}

/* What a check tests, from results.json if it says, else from its name. */
static const char *check_doc(const char *name, struct json_object *c)
{
	static const char *const keys[] = {"what", "doc", "description", "test", "tests", NULL};
	for (const char *const *k = keys; *k; k++) {
		const char *s = jstr(jkey(c, *k));
		if (s)
			return s;
	}
	static const struct {
		const char *part, *doc;
	} known[] = {
		{"es_localised", "the surface energy sits on the surface layer (share of E_s near the free surface, Fig. 5)"},
		{"energy_budget", "E_total = E_mech + dissipated stays at its initial value (no energy created)"},
		{"emech", "the mechanical energy never rises (the paper's claim of section 2.1)"},
		{"angular_momentum", "angular momentum conserved to the solver residual"},
		{"kernel", "lattice constants and operators of the kernels (N0, M0, Ns0) as pinned in MODEL.md"},
		{"cluster", "no particle clustering: smallest pair distance at least 0.5 l0 throughout"},
		{"dmin", "smallest pair distance relative to l0"},
		{"momentum", "linear and angular momentum conserved to the solver residual"},
		{"conservation", "momentum and energy budget conserved (E_kin + E_P + E_s + E_g + dissipated)"},
		{"energy", "the mechanical energy does not grow (thermodynamic consistency)"},
		{"es_final", "surface energy of the final state against the frozen-lattice estimate"},
		{"galilean", "Galilean invariance: a translated run gives the same sigma"},
		{"converge", "the implicit solve reached its tolerance"},
		{"status", "every run finished"},
		{"runs", "every run finished"},
		{"band", "sigma inside the reproduction band"},
		{"ratio", "agreement of the three sigma estimates (max / min)"},
		{"intercept", "the Young-Laplace intercept is zero within its error"},
		{"period", "oscillation period measured and finite"},
		{"equilibrium", "an equilibrium was reached for the time averages"},
		{"sigma", "a sigma estimate exists and is finite"},
	};
	for (size_t i = 0; i < sizeof known / sizeof known[0]; i++)
		if (strstr(name, known[i].part))
			return known[i].doc;
	return NULL;
}

static void write_checks(FILE *f, const struct ctx *c)
{
	struct json_object *ck = jkey(c->res, "checks");
	int n = 0, nfail = 0;
	macro_begin(f, "CheckRows");
	if (ck && json_object_is_type(ck, json_type_object)) {
		json_object_object_foreach(ck, name, o) {
			int pass = jbool(jkey(o, "pass"));
			int upper = jbool(jkey(o, "upper"));
			const char *cmp = jstr(jkey(o, "comparison"));  /* "value <= limit" */
			if (upper < 0 && cmp)
				upper = strstr(cmp, "<") ? 1 : strstr(cmp, ">") ? 0 : -1;
			n++;
			nfail += pass != 1;
			fputs("\\textbf{", f);
			tex_text(f, name);
			fputs("} & ", f);
			tex_json(f, jkey(o, "value"));
			double sd = jnum_any(o, (const char *const[]){"sd", "spread", NULL});
			if (isfinite(sd) && sd > 0) {
				fputs(" $\\pm$ ", f);
				tex_num(f, sd, 2);
			}
			fputs(" & ", f);
			fputs(upper == 1 ? "$\\le$ " : upper == 0 ? "$\\ge$ " : "", f);
			tex_json(f, jkey(o, "limit"));
			fputs(" & ", f);
			fputs(pass == 1 ? "\\textcolor{okgreen}{\\textbf{pass}}" : pass == 0 ? "\\textcolor{red}{\\textbf{FAIL}}"
											: "\\textcolor{red}{n/a}", f);
			fputs(" \\\\*\n\\multicolumn{4}{@{}p{0.95\\linewidth}@{}}{\\small\\quad ", f);
			const char *doc = check_doc(name, o);
			fputs("\\emph{Tests:} ", f);
			tex_text(f, doc ? doc : "(not described in results.json)");
			fputs(". \\emph{Reason:} ", f);
			tex_text(f, jstr(jkey(o, "reason")) ? jstr(jkey(o, "reason")) : "none given");
			struct json_object *known = jkey(o, "known");
			if (known) {
				fputs(" \\emph{Known:} ", f);
				tex_json(f, known);
			}
			fputs("} \\\\[2pt]\n", f);
		}
	}
	if (!n) {
		fputs("\\multicolumn{4}{@{}l}{\\textcolor{red}{No checks in results.json (", f);
		tex_text(f, c->res_status);
		fputs(").}} \\\\\n", f);
	}
	macro_end(f);
	fprintf(f, "\\newcommand\\NChecks{%d}\n\\newcommand\\NChecksFailed{%d}\n", n, nfail);
}

/* One row of the run table: name, particles, steps, wall time, status (red when
   red_failed and not "ok"), then suffix. Returns the wall time, 0 if missing. */
static double run_row(FILE *f, const char *name, struct json_object *o, const char *suffix, int red_failed)
{
	double w = jnum(jkey(o, "wall_s"));
	tex_text(f, name);
	fputs(" & ", f);
	tex_json(f, jkey(o, "particles"));
	fputs(" & ", f);
	tex_json(f, jkey(o, "steps"));
	fputs(" & ", f);
	tex_num(f, w, 3);
	fputs(" & ", f);
	const char *st = jstr(jkey(o, "status"));
	if (red_failed && st && strcmp(st, "ok")) {
		fputs("\\textcolor{red}{", f);
		tex_text(f, st);
		fputs("}", f);
	} else
		tex_json(f, jkey(o, "status"));
	fprintf(f, "%s \\\\\n", suffix);
	return isfinite(w) ? w : 0;
}

/* "runs": {"<case>/<variant>": {...}}; else the run.json files of OUT/runs. */
static void write_runs(FILE *f, const struct ctx *c)
{
	struct json_object *runs = jkey(c->res, "runs");
	double total = 0;
	int n = 0;
	macro_begin(f, "RunRows");
	if (runs && json_object_is_type(runs, json_type_object)) {
		json_object_object_foreach(runs, name, o) {
			total += run_row(f, name, o, "", 1);
			n++;
		}
	} else {
		char base[PATHLEN];
		sfmt(base, sizeof base, "%s/runs", c->out);
		int nc;
		char **cases = list_dir(base, &nc);
		for (int i = 0; i < nc; i++) {
			char cd[PATHLEN];
			sfmt(cd, sizeof cd, "%s/%s", base, cases[i]);
			int nv;
			char **v = list_dir(cd, &nv);
			for (int k = 0; k < nv; k++) {
				char p[PATHLEN + 64], name[PATHLEN];
				sfmt(p, sizeof p, "%s/%s/run.json", cd, v[k]);
				struct json_object *o;
				struct mpf_error err = {0};
				if (!exists(p) || said(data_json_read(p, &o, &err), &err))
					continue;
				sfmt(name, sizeof name, "%s/%s", cases[i], v[k]);
				total += run_row(f, name, o, " (run.json)", 0);
				n++;
				json_object_put(o);
			}
			free_list(v, nv);
		}
		free_list(cases, nc);
	}
	if (!n)
		fputs("\\multicolumn{5}{@{}l}{No runs found.} \\\\\n", f);
	macro_end(f);
	fprintf(f, "\\newcommand\\NRuns{%d}\n", n);
	macro_num(f, "WallTotal", total, 4);
}

/* Table 1 as printed (seed section 3), as reference/table1.ini has it, as the case ran. */
static void write_table1(FILE *f, const struct ctx *c)
{
	static const struct {
		const char *key, *printed, *symbol, *unit;
	} row[] = {
		{"dt", "Time step $\\Delta t$ = 0.001", "$\\Delta t$", "s"},
		{"l0", "Particle spacing $l_0$ = 0.01", "$l_0$", "m"},
		{"mass", "Mass $m$ = 0.0001", "$m$", "kg (per unit depth)"},
		{"mu", "Viscosity $\\mu$ = $1.0\\times10^{-10}$", "$\\mu$", "Pa\\,s"},
		{"re", "Effective radius $r_e$ = 0.015", "$r_e$", "m"},
		{"table1_kappa", "Bulk viscosity $\\kappa$ = 100", "$\\kappa$", "bulk modulus (times the strain)"},
		{"table1_lambda", "Bulk modulus $\\lambda$ = 10000", "$\\lambda$", "bulk viscosity (times the strain rate)"},
		{"res", "Effective radius $r_{es}$ = 0.032", "$r_{es}$", "m"},
		{"a", "Coefficient $a$ = 0.01", "$a$", "surface-tension coefficient, Eq.~(8)"},
	};
	macro_begin(f, "TableOneRows");
	for (size_t i = 0; i < sizeof row / sizeof row[0]; i++) {
		fprintf(f, "%s & \\texttt{", row[i].printed);
		tex_text(f, row[i].key);
		fputs("} = ", f);
		tex_value(f, c->have_table1 ? data_case_get(&c->table1, row[i].key) : NULL);
		fputs(" & ", f);
		const char *key = row[i].key;
		if (strcmp(key, "table1_kappa") == 0)
			key = "kappa";
		else if (strcmp(key, "table1_lambda") == 0)
			key = "lambda";
		fprintf(f, "%s = ", row[i].symbol);
		tex_value(f, c->have_case ? data_case_get(&c->casekv, key) : NULL);
		fprintf(f, " & %s \\\\\n", row[i].unit);
	}
	macro_end(f);

	const char *rt = c->have_table1 ? data_case_get(&c->table1, "reading") : NULL;
	const char *rc = c->have_case ? data_case_get(&c->casekv, "reading") : NULL;
	const char *rd = rc ? rc : rt;
	double tk = c->have_table1 && data_case_get(&c->table1, "table1_kappa") ? atof(data_case_get(&c->table1, "table1_kappa")) : 100;
	double tl = c->have_table1 && data_case_get(&c->table1, "table1_lambda") ? atof(data_case_get(&c->table1, "table1_lambda")) : 10000;
	double kc = c->have_case && data_case_get(&c->casekv, "kappa") ? atof(data_case_get(&c->casekv, "kappa")) : NAN;
	double lc = c->have_case && data_case_get(&c->casekv, "lambda") ? atof(data_case_get(&c->casekv, "lambda")) : NAN;
	const char *dts = c->have_case ? data_case_get(&c->casekv, "dt") : NULL;
	if (!dts && c->have_table1)
		dts = data_case_get(&c->table1, "dt");
	double dt = dts ? atof(dts) : 0.001;  /* Table 1 */
	macro_begin(f, "ReadingText");
	if (rd && strcmp(rd, "N") == 0)
		fprintf(f, "Reading~N (names kept): the bulk modulus is $\\kappa = %g$ (multiplies the strain) and the "
			   "bulk viscosity is $\\lambda = %g$ (multiplies the strain rate), per MODEL.md; "
			   "$\\kappa\\,\\Delta t = %g$.", tl, tk, tl * dt);
	else if (rd && strcmp(rd, "S") == 0)
		fprintf(f, "Reading~S (symbols kept): $\\kappa = %g$ is the bulk modulus and $\\lambda = %g$ the bulk "
			   "viscosity, per MODEL.md; $\\kappa\\,\\Delta t = %g$.", tk, tl, tk * dt);
	else
		fputs("\\textcolor{red}{The reading (N or S) is not stated in table1.ini nor in a case.txt.}", f);
	fputs(" \\texttt{reference/table1.ini} says \\texttt{reading = ", f);
	tex_text(f, rt);
	fputs("}; the droplet run's \\texttt{case.txt} says \\texttt{reading = ", f);
	tex_text(f, rc);
	fputs("}, \\texttt{kappa = ", f);
	tex_text(f, c->have_case ? data_case_get(&c->casekv, "kappa") : NULL);
	fputs("}, \\texttt{lambda = ", f);
	tex_text(f, c->have_case ? data_case_get(&c->casekv, "lambda") : NULL);
	fputs("}.", f);
	if (rd && isfinite(kc) && isfinite(lc)) {
		int n = strcmp(rd, "N") == 0;
		double ek = n ? tl : tk, el = n ? tk : tl;
		if (kc != ek || lc != el)
			fputs(" \\textcolor{red}{The case overrides the reading's pair.}", f);
	}
	macro_end(f);

	static const char *const choice[] = {"integrator", "strain_clip", "ps_clip", "ns0_self", "viscosity",
					     "normalisation", "surface_model", "linear_solver", "preconditioner",
					     "tolerance", "surface_threshold"};
	macro_begin(f, "ChoiceRows");
	for (size_t i = 0; i < sizeof choice / sizeof choice[0]; i++) {
		fputs("\\texttt{", f);
		tex_text(f, choice[i]);
		fputs("} & ", f);
		tex_value(f, c->have_case ? data_case_get(&c->casekv, choice[i]) : NULL);
		fputs(" \\\\\n", f);
	}
	macro_end(f);
}

/* The [choice] variants: results.json "variants" or "study", in whatever shape. */
static void write_variants(FILE *f, const struct ctx *c)
{
	struct json_object *v = jkey(c->res, "variants");
	const char *from = "variants";
	if (!v) {
		v = jkey(c->res, "study");
		from = "study";
	}
	int n = 0;
	macro_begin(f, "VariantRows");
	if (v && json_object_is_type(v, json_type_object)) {
		json_object_object_foreach(v, name, o) {
			fputs("\\textbf{", f);
			tex_text(f, name);
			fputs("} & ", f);
			tex_json(f, o);
			fputs(" \\\\\n", f);
			n++;
		}
	} else if (v && json_object_is_type(v, json_type_array)) {
		size_t len = json_object_array_length(v);
		for (size_t i = 0; i < len; i++) {
			struct json_object *o = json_object_array_get_idx(v, i);
			const char *name = jstr(jkey(o, "name"));
			fputs("\\textbf{", f);
			if (name)
				tex_text(f, name);
			else
				fprintf(f, "%zu", i + 1);
			fputs("} & ", f);
			tex_json(f, o);
			fputs(" \\\\\n", f);
			n++;
		}
	}
	/* else the study's table (verify/study/study.sh table OUT): one line per run,
	   experiment,variant,quantity,value,... */
	static const char *const study_csv[] = {"study/study.csv", "study.csv"};
	for (size_t k = 0; !n && k < sizeof study_csv / sizeof study_csv[0]; k++) {
		char path[PATHLEN + 32], line[2048], head[2048] = "";
		sfmt(path, sizeof path, "%s/%s", c->out, study_csv[k]);
		FILE *in = fopen(path, "r");
		if (!in)
			continue;
		char *hv[32];
		int nh = 0;
		if (fgets(head, sizeof head, in)) {
			char *save = NULL;
			for (char *t = strtok_r(head, ",\r\n", &save); t && nh < 32; t = strtok_r(NULL, ",\r\n", &save))
				hv[nh++] = t;
		}
		while (nh >= 2 && fgets(line, sizeof line, in)) {
			char *fv[32], *p = line;
			int nf = 0;
			line[strcspn(line, "\r\n")] = 0;
			while (nf < 32) {
				fv[nf++] = p;
				char *comma = strchr(p, ',');
				if (!comma)
					break;
				*comma = 0;
				p = comma + 1;
			}
			if (nf < 2)
				continue;
			fputs("\\textbf{", f);
			tex_text(f, fv[0]);
			fputs(": ", f);
			tex_text(f, fv[1]);
			fputs("} & ", f);
			for (int i = 2; i < nf && i < nh; i++) {
				fputs(i > 2 ? "; " : "", f);
				tex_text(f, hv[i]);
				fputs(" = ", f);
				tex_value(f, fv[i]);
			}
			fputs(" \\\\\n", f);
			n++;
		}
		fclose(in);
		from = study_csv[k];
	}
	macro_end(f);
	fprintf(f, "\\newcommand\\NVariants{%d}\n", n);
	macro_text(f, "VariantsFrom", n ? from : "");
}

/* Every value results.json gives per benchmark (whatever its keys), and the caveats. */
static void write_bench_details(FILE *f, const struct ctx *c)
{
	macro_begin(f, "BenchDetails");
	int any = 0;
	for (int b = 0; b < 3; b++) {
		struct json_object *o = bench(c, b);
		fputs("\\multicolumn{2}{@{}l}{\\textbf{", f);
		tex_text(f, BENCH[b]);
		fputs("}} \\\\*\n", f);
		if (!o || !json_object_is_type(o, json_type_object)) {
			fputs("\\multicolumn{2}{@{}l}{\\quad n/a: not in results.json} \\\\\n", f);
			continue;
		}
		json_object_object_foreach(o, key, v) {
			fputs("\\quad \\texttt{", f);
			tex_text(f, key);
			fputs("} & ", f);
			tex_json(f, v);
			fputs(" \\\\\n", f);
			any = 1;
		}
	}
	macro_end(f);
	fprintf(f, "\\newcommand\\HaveBenchDetails{%d}\n", any);
	macro_begin(f, "Caveats");
	int nc = 0;
	for (int b = 0; b < 3; b++) {
		const char *cv = jstr(jkey(bench(c, b), "caveat"));
		if (!cv)
			continue;
		fputs(nc++ ? "\n" : "\\begin{itemize}\\setlength\\itemsep{0pt}\n", f);
		fputs("\\item ", f);
		tex_text(f, BENCH[b]);
		fputs(": ", f);
		tex_text(f, cv);
	}
	if (nc)
		fputs("\n\\end{itemize}", f);
	macro_end(f);
	fprintf(f, "\\newcommand\\NCaveats{%d}\n", nc);
}

/* Sentences about the figures, driven by the data. */
static void write_sentences(FILE *f, struct ctx *c)
{
	struct json_object *d = bench(c, 0), *p = bench(c, 1), *r = bench(c, 2);
	double R = jnum_any(d, (const char *const[]){"R", "radius_equivalent", NULL});
	double Ru = isfinite(R) ? R : 0.3;
	double T = jnum(jkey(d, "period"));
	double taup = 2 * PI * sqrt(Ru * Ru * Ru / (6 * SIGMA_PAPER[0]));
	macro_begin(f, "DropletSentence");
	fputs("Our fitted period is $\\tau = $ ", f);
	tex_num(f, T, 4);
	fputs("~s (damping rate $\\gamma = $ ", f);
	tex_num(f, jnum(jkey(d, "gamma")), 3);
	fputs("~1/s, fit over $t \\in [$", f);
	tex_num(f, jnum(jkey(d, "fit_t0")), 3);
	fputs(", ", f);
	tex_num(f, jnum(jkey(d, "fit_t1")), 3);
	fputs("$]$~s), giving $\\sigma = $ ", f);
	tex_num(f, c->sigma[0], 3);
	fprintf(f, "~N/m; the paper's $\\sigma = %g$ implies $\\tau = %.3f$~s by Eq.~(12) for $R = %g$~m", SIGMA_PAPER[0],
		taup, Ru);
	if (isfinite(T) && T > 0)
		fprintf(f, " (our period is %.2f times that)", T / taup);
	fputs(".", f);
	macro_end(f);

	macro_begin(f, "PressureSentence");
	fputs("Our Young--Laplace fit gives $\\sigma = $ ", f);
	tex_num(f, c->sigma[1], 3);
	fputs(" $\\pm$ ", f);
	tex_num(f, c->sigma_err[1], 2);
	fputs("~N/m with intercept ", f);
	tex_num(f, jnum(jkey(p, "intercept")), 3);
	fputs(" $\\pm$ ", f);
	tex_num(f, jnum(jkey(p, "intercept_err")), 2);
	fprintf(f, "~N/m; the paper's line $\\sigma = %g$ passes through the origin", SIGMA_PAPER[1]);
	if (isfinite(c->sigma[1]))
		fprintf(f, " (our slope is %.2f times the paper's)", c->sigma[1] / SIGMA_PAPER[1]);
	fputs(".", f);
	macro_end(f);

	macro_begin(f, "RiseSentence");
	fputs("At equilibrium our $h_1 - h_2 = $ ", f);
	tex_num(f, jnum(jkey(r, "h1_minus_h2")), 3);
	fputs("~m with $R_1 = $ ", f);
	tex_num(f, jnum_any(r, (const char *const[]){"r1", "R1", "circle1_r", NULL}), 3);
	fputs("~m and $R_2 = $ ", f);
	tex_num(f, jnum_any(r, (const char *const[]){"r2", "R2", "circle2_r", NULL}), 3);
	fputs("~m, giving $\\sigma = $ ", f);
	tex_num(f, c->sigma[2], 3);
	fputs("~N/m by Eq.~(14); the paper has $h_1 - h_2 = 0.54$~m, $R_1 = 0.06$~m, $R_2 = 0.30$~m, "
	      "$\\sigma = 0.041$~N/m.", f);
	macro_end(f);

	/* energy and momentum of the droplet run, from its series.csv */
	char path[PATHLEN + 16];
	sfmt(path, sizeof path, "%s/series.csv", c->dir_drop);
	struct data_series s;
	macro_begin(f, "EnergySentence");
	if (c->dir_drop[0] && series_read(path, &s) == 0) {
		const double *t = data_series_col(&s, "t"), *et = data_series_col(&s, "etotal"), *em = data_series_col(&s, "emech");
		const double *px = data_series_col(&s, "px"), *py = data_series_col(&s, "py"), *lz = data_series_col(&s, "lz");
		int n = s.n;
		if (t && et && n > 1) {
			double rise = 0, lo = et[0];
			for (int i = 1; i < n; i++) {
				lo = fmin(lo, et[i]);
				rise = fmax(rise, et[i] - lo);
			}
			fputs("From $t = 0$ to ", f);
			tex_num(f, t[n - 1], 3);
			fputs("~s the total energy $E_\\mathrm{kin} + E_P + E_s + E_g + $ dissipated went from ", f);
			tex_num(f, et[0], 5);
			fputs(" to ", f);
			tex_num(f, et[n - 1], 5);
			fputs("~J/m (", f);
			tex_num(f, 100 * (et[n - 1] - et[0]) / fabs(et[0]), 3);
			fputs("\\,\\%; largest rise above its running minimum ", f);
			tex_num(f, rise, 3);
			fputs("~J/m)", f);
			if (em) {
				double erise = 0, elo = em[0];
				for (int i = 1; i < n; i++) {
					elo = fmin(elo, em[i]);
					erise = fmax(erise, em[i] - elo);
				}
				fputs("; the mechanical energy rose by at most ", f);
				tex_num(f, erise, 3);
				fputs("~J/m above its running minimum", f);
			}
			fputs(".", f);
		} else
			fputs("The droplet's series.csv has no energy columns.", f);
		if (px && py && lz) {
			double mp = 0, ml = 0;
			for (int i = 0; i < n; i++) {
				mp = fmax(mp, fmax(fabs(px[i]), fabs(py[i])));
				ml = fmax(ml, fabs(lz[i]));
			}
			fputs(" The largest $|p_x|, |p_y|$ was ", f);
			tex_num(f, mp, 3);
			fputs("~kg/s and the largest $|L_z|$ ", f);
			tex_num(f, ml, 3);
			fputs("~kg\\,m/s (per unit depth).", f);
		}
		data_series_free(&s);
	} else
		fputs("No droplet-oscillation series.csv was found.", f);
	macro_end(f);
	macro_text(f, "FitSource", c->fit_source[0] ? c->fit_source
						 : "none (results.json has no fit parameters and out/data no fitted curve)");
	macro_text(f, "CircleSource", c->circle_source[0] ? c->circle_source
						       : "none (no circle fits in results.json or out/data)");
	macro_text(f, "DropDir", c->dir_drop[0] ? c->dir_drop + strlen(c->out) + 1 : "none");
	macro_text(f, "PressDir", c->dir_press[0] ? c->dir_press + strlen(c->out) + 1 : "none");
	macro_text(f, "RiseDir", c->dir_rise[0] ? c->dir_rise + strlen(c->out) + 1 : "none");
}

static void write_list(FILE *f, const char *name, struct json_object *a, const char *empty)
{
	macro_begin(f, name);
	size_t n = a && json_object_is_type(a, json_type_array) ? json_object_array_length(a) : 0;
	if (n > 6) {  /* a long list as one small paragraph, so that page one keeps it */
		fprintf(f, "(%zu) {\\small ", n);
		for (size_t i = 0; i < n; i++) {
			fputs(i ? "; " : "", f);
			tex_json(f, json_object_array_get_idx(a, i));
		}
		fputs(".}", f);
	} else if (n) {
		fputs("\\begin{itemize}\\setlength\\itemsep{0pt}\n", f);
		for (size_t i = 0; i < n; i++) {
			fputs("\\item ", f);
			tex_json(f, json_object_array_get_idx(a, i));
			fputc('\n', f);
		}
		fputs("\\end{itemize}", f);
	} else
		fputs(empty, f);
	macro_end(f);
}

static void write_values(struct ctx *c)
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

	/* the three sigmas and their agreement */
	double smin = INFINITY, smax = -INFINITY;
	int nsig = 0;
	for (int b = 0; b < 3; b++) {
		struct json_object *o = bench(c, b);
		c->sigma[b] = jnum(jkey(o, "sigma"));
		c->sigma_err[b] = jnum(jkey(o, "sigma_err"));
		c->sigma_spread[b] = jnum(jkey(o, "sigma_spread"));
		double pp = jnum_any(o, (const char *const[]){"paper_sigma", "sigma_paper", "paper", "reference", NULL});
		c->paper[b] = isfinite(pp) ? pp : SIGMA_PAPER[b];
		if (isfinite(c->sigma[b])) {
			smin = fmin(smin, c->sigma[b]);
			smax = fmax(smax, c->sigma[b]);
			nsig++;
		}
	}
	macro_begin(f, "SigmaRows");
	for (int b = 0; b < 3; b++)
		sigma_row(f, c, b);
	macro_end(f);
	double ratio = nsig == 3 && smin > 0 ? smax / smin : NAN;
	macro_num(f, "SigmaRatio", ratio, 3);
	macro_text(f, "SigmaRatioState", state(isfinite(ratio) ? ratio <= RATIO_MAX : -1));
	int inband = nsig == 3;
	for (int b = 0; b < 3; b++)
		inband &= isfinite(c->sigma[b]) && c->sigma[b] >= BAND_LO && c->sigma[b] <= BAND_HI;
	macro_text(f, "BandState", state(nsig == 3 ? inband : -1));
	double lo = NAN, hi = NAN;
	double band[2];
	if (jnums(jkey(rp, "band"), band, 2) == 2)
		lo = band[0], hi = band[1];
	macro_num(f, "BandLo", isfinite(lo) ? lo : BAND_LO, 3);
	macro_num(f, "BandHi", isfinite(hi) ? hi : BAND_HI, 3);
	double rm = jnum_any(rp, (const char *const[]){"max_over_min_limit", "max_ratio", "ratio_max", NULL});
	macro_num(f, "RatioMax", isfinite(rm) ? rm : RATIO_MAX, 3);

	write_table1(f, c);
	write_checks(f, c);
	write_runs(f, c);
	write_variants(f, c);
	write_bench_details(f, c);
	write_sentences(f, c);
	fclose(f);
}

static void usage(FILE *f)
{
	fputs("usage: report-values [--out DIR] [--table FILE]\n"
	      "Reads DIR/results.json, DIR/runs/<case>/<variant>/ and the Table 1 file (default\n"
	      "reference/table1.ini) and writes DIR/report/values.tex (LaTeX macros) and\n"
	      "DIR/figures/data/ (select.sh, *.gp, *.dat, fig1.vtk) for figures/figures.sh.\n"
	      "DIR defaults to $REPORT_OUT, else 'out'. Missing inputs become n/a, never an error.\n", f);
}

int main(int argc, char **argv)
{
	static struct ctx c;
	const char *out = getenv("REPORT_OUT");
	const char *table = "reference/table1.ini";
	for (int i = 1; i < argc; i++) {
		if (strcmp(argv[i], "--out") == 0 && i + 1 < argc)
			out = argv[++i];
		else if (strcmp(argv[i], "--table") == 0 && i + 1 < argc)
			table = argv[++i];
		else if (strcmp(argv[i], "--help") == 0 || strcmp(argv[i], "-h") == 0) {
			usage(stdout);
			return 0;
		} else {
			fprintf(stderr, "report-values: unknown argument '%s'\n", argv[i]);
			usage(stderr);
			return 1;
		}
	}
	sfmt(c.out, sizeof c.out, "%s", out && *out ? out : "out");
	sfmt(c.table, sizeof c.table, "%s", table);
	sfmt(c.data, sizeof c.data, "%s/figures/data", c.out);
	sfmt(c.rep, sizeof c.rep, "%s/report", c.out);
	if (output_mkdirs(c.data) || output_mkdirs(c.rep)) {
		fprintf(stderr, "report-values: cannot create %s or %s: %s\n", c.data, c.rep, strerror(errno));
		return 1;
	}

	char p[PATHLEN + 16];
	struct mpf_error err = {0};
	sfmt(p, sizeof p, "%s/results.json", c.out);
	if (!exists(p))
		sfmt(c.res_status, sizeof c.res_status, "%s is missing", p);
	else if (data_json_read(p, &c.res, &err))
		sfmt(c.res_status, sizeof c.res_status, "%s", err.msg);
	else
		sfmt(c.res_status, sizeof c.res_status, "read from %s", p);
	if (!c.res)
		fprintf(stderr, "report-values: %s: the report shows n/a\n", c.res_status);

	c.have_table1 = case_read(c.table, &c.table1) == 0;
	pick_run(c.out, BENCH[0], 0, c.dir_drop, sizeof c.dir_drop);
	pick_run(c.out, BENCH[1], 1, c.dir_press, sizeof c.dir_press);
	pick_run(c.out, BENCH[2], 0, c.dir_rise, sizeof c.dir_rise);
	/* Table 1 "as the case says": the droplet run's resolved keys, else any run's */
	const char *dirs[3] = {c.dir_drop, c.dir_press, c.dir_rise};
	for (int i = 0; i < 3 && !c.have_case; i++)
		if (dirs[i][0]) {
			sfmt(p, sizeof p, "%s/case.txt", dirs[i]);
			c.have_case = case_read(p, &c.casekv) == 0;
		}

	write_select(&c);
	write_plot_data(&c);
	write_values(&c);
	json_object_put(c.res);
	return 0;
}
