/* SPDX-License-Identifier: GPL-3.0-or-later */
/* report-values, common pieces: paths and folders, JSON access, the data files through
   libdata, and the small writers of shell and gnuplot values. */
#include <dirent.h>
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "values.h"

/* The paper's values (seed section 3: sigma from Eq. (12), Eq. (13), Eq. (14); the film
   is not in the paper) and the reproduction band of the brief (reference/paper.ini);
   results.json's own values win where it has them. */
const char *const BENCH[NBENCH] = { "droplet_oscillation", "capillary_pressure", "capillary_rise", "film" };
const char *const BENCH_TITLE[NBENCH] = { "Droplet oscillation (Eq.~(12))", "Capillary pressure (Eq.~(13))",
					  "Capillary rise (Eq.~(14))", "Flat film (surface stress)" };

/* results.json's verdict on benchmark b against the paper's band (vv judge): 1 inside,
   0 outside, -1 no sigma */
int in_band(const struct ctx *c, int b)
{
	char path[96];
	sfmt(path, sizeof path, "gate.reproduction.in_band.%s", BENCH[b]);
	return jbool(jpath(c->res, path));
}

/* snprintf that truncates quietly: names and paths here are far shorter than the buffers */
int sfmt(char *dst, size_t cap, const char *fmt, ...)
{
	va_list ap;
	va_start(ap, fmt);
	int n = vsnprintf(dst, cap, fmt, ap);
	va_end(ap);
	return n;
}

/* ------------------------------------------------------------------ small helpers */

int exists(const char *path)
{
	struct stat st;
	return stat(path, &st) == 0;
}

FILE *open_out(const char *dir, const char *name)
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
char **list_dir(const char *dir, int *n)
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

void free_list(char **v, int n)
{
	for (int i = 0; i < n; i++)
		free(v[i]);
	free(v);
}

/* ------------------------------------------------------------------ JSON access */

struct json_object *jkey(struct json_object *o, const char *key)
{
	struct json_object *v = NULL;
	if (o && json_object_is_type(o, json_type_object) && json_object_object_get_ex(o, key, &v))
		return v;
	return NULL;
}

/* o.a.b.c for keys without dots */
struct json_object *jpath(struct json_object *o, const char *path)
{
	return data_json_get(o, path);
}

/* A number, or NaN for null, missing, or anything that is not a finite number. */
double jnum(struct json_object *o)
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

/* 1 true, 0 false, -1 missing or not a boolean */
int jbool(struct json_object *o)
{
	if (o && json_object_is_type(o, json_type_boolean))
		return json_object_get_boolean(o);
	return -1;
}

const char *jstr(struct json_object *o)
{
	return o && json_object_is_type(o, json_type_string) ? json_object_get_string(o) : NULL;
}

/* Array of numbers into v (NaN for non-numbers); returns the count, at most cap. */
int jnums(struct json_object *o, double *v, int cap)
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

/* ------------------------------------------------------------------ data files (libdata) */

/* A file that is there but malformed is said on stderr (figures.log) and treated as
   missing: the report must build from any state. */
int said(int st, const struct mpf_error *err)
{
	if (st && strstr(err->msg, "cannot open") == NULL)
		fprintf(stderr, "report-values: %s\n", err->msg);
	return st ? -1 : 0;
}

/* series.csv (strict), the judge's tables (comments, text as NaN): 0 if it has rows */
int load_series(const char *path, struct data_series *s)
{
	struct mpf_error err = { 0 };
	if (said(data_series_read(path, s, &err), &err))
		return -1;
	return s->n > 0 ? 0 : (data_series_free(s), -1);
}

int load_table(const char *path, struct data_series *s)
{
	struct mpf_error err = { 0 };
	if (said(data_table_read(path, s, &err), &err))
		return -1;
	return s->n > 0 ? 0 : (data_series_free(s), -1);
}

int load_snap(const char *path, struct data_snap *s)
{
	struct mpf_error err = { 0 };
	return said(data_snap_read(path, s, &err), &err);
}

/* table1.ini and case.txt through the solver's case parser */
int load_case(const char *path, struct data_case *dc)
{
	struct mpf_error err = { 0 };
	return said(data_case_read(path, dc, &err), &err);
}

void gp_num(FILE *f, const char *name, double v)
{
	/* gnuplot reads these with `load`: a have_ flag for each value that may be missing */
	fprintf(f, "have_%s = %d\n%s = %.10g\n", name, isfinite(v) ? 1 : 0, name, isfinite(v) ? v : 0.0);
}

struct json_object *bench(const struct ctx *c, int b)
{
	return jpath(jkey(c->res, "benchmarks"), BENCH[b]);
}

struct json_object *check(const struct ctx *c, const char *name)
{
	return jkey(jkey(c->res, "checks"), name);
}

/* "sigma" is the mechanical fit and "sigma_eq6" the Eq. (6) one (vv judge) */
void press_measures(const struct ctx *c, struct press_fit *mech, struct press_fit *eq6)
{
	struct json_object *p = bench(c, B_PRESS);
	*mech = (struct press_fit){ jnum(jkey(p, "sigma")), jnum(jkey(p, "sigma_err")), jnum(jkey(p, "intercept")),
				    jnum(jkey(p, "intercept_err")) };
	*eq6 = (struct press_fit){ jnum(jkey(p, "sigma_eq6")), jnum(jkey(p, "sigma_eq6_err")),
				   jnum(jkey(p, "intercept_eq6")), jnum(jkey(p, "intercept_eq6_err")) };
}

double density(const struct ctx *c)
{
	const struct data_case *dc = c->have_case ? &c->casekv : c->have_table1 ? &c->table1 : NULL;
	const char *m = dc ? data_case_get(dc, "mass") : NULL, *l = dc ? data_case_get(dc, "l0") : NULL;
	double mass = m ? atof(m) : NAN, l0 = l ? atof(l) : NAN;
	return l0 > 0 ? mass / (l0 * l0) : NAN;
}

int listed(const char *list, const char *name)
{
	if (!list)
		return 1;
	size_t n = strlen(name);
	for (const char *p = list; (p = strstr(p, name)); p += n)
		if ((p == list || p[-1] == ' ' || p[-1] == '\t') && (p[n] == 0 || p[n] == ' ' || p[n] == '\t'))
			return 1;
	return 0;
}
