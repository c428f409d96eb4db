/* SPDX-License-Identifier: GPL-3.0-or-later */
/* vv methods OUT: the methods study's rows (OUT/methods/<run>/row.csv, one line per solver
   run from verify/study/methods.sh run: the plan's fields, the measure, the cells of
   `vv row`, the run folder) collected into OUT/methods.csv, with
   1. the scatter between realisations: the rows that differ only in the seed (the
      calibration's film pairs, the _s2 replicas) give per (model, scene) the relative sd
      of sigma, rel = sqrt(mean over groups of s^2 / mean^2); every row of that model and
      scene gets sigma_err = sqrt(within^2 + (rel sigma)^2), one realisation's error with
      the realisations included (with two per group, rel is itself uncertain by about
      70%); the within-run error stays as sigma_err_within, rel as real_sd_rel;
   2. sigma_ref: the film of the same model, integrator, l0 and r_es (the same dt if there
      is one, else the calibration's, at the paper's dt), combined over its realisations as
      vv_combine does: sqrt(max(sd^2, mean err^2) / n); err_ref = |sigma / sigma_ref - 1|,
      a consistency measure (the film's stress scatters between realisations);
   3. the theory reference: the reconstructed face of the run's own case, the minimum of
      E_s + E_P over every particle position from `starts` random starts (6 by default, as
      the judge's reference, gate.ini [theory]; solver/theory.c), its surface stress
      theory_stress with the starts' standard error theory_stress_se, its energy
      theory_energy, and err_theory = |sigma / theory_stress - 1|, the accuracy axis of the
      speed-against-accuracy chart (every measure of the study is a stress route). The
      stress is a draw between nearby minima, known to about 6% from six starts, against
      the 17 to 29% by which the many-body film's stress scatters between realisations.
      None for CSF, which has no energy, and for a run whose folder holds no case.txt;
   4. the runs at Table 1's l0 and r_es (read from the table file, reference/table1.ini)
      of the other experiments repeated as resolution rows.
   The same rules as the shell collect they replace, which they reproduce cell for cell
   but for the added columns. */
#include <glob.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "output.h"
#include "vv.h"

#define NF       29 /* fields of a row.csv line */
#define MAX_KEYS 512


const char vv_methods_header[] =
	"experiment,scene,model,integrator,l0,dt,res,R,strength,seed,status,cause,t_fail,sigma,sigma_err,"
	"measure,sigma_ref,sigma_ref_err,wall_s,particle_steps,dmin,nn_spread,energy_rise,mom_drift,com_dev,"
	"area_ratio,p_int,p_int_err,p_eq6,p_eq6_err,sigma_err_within,real_sd_rel,theory_stress,theory_stress_se,"
	"theory_energy,err_theory,err_ref,dir";

struct mrow {
	char *line;        /* the fields, NUL-separated */
	const char *f[NF]; /* f[0] .. f[28]: the 1-based fields 1 .. 29 */
	double err, th_stress, th_stress_se, th_energy;
	const char *err_text; /* sigma_err as written when not recomputed */
};

/* a group: for the realisations' scatter the sums of its values and squares, for the films
   the values and their errors themselves (vv_combine takes them), and the count */
#define ACC_VALUES 64
struct acc {
	char key[256];
	double s, q;
	int n;
	double v[ACC_VALUES], ve[ACC_VALUES];
};

static struct acc *acc_find(struct acc *a, int *na, const char *key)
{
	for (int i = 0; i < *na; i++)
		if (!strcmp(a[i].key, key))
			return &a[i];
	if (*na == MAX_KEYS)
		return NULL;
	struct acc *x = &a[(*na)++];
	memset(x, 0, sizeof *x);
	snprintf(x->key, sizeof x->key, "%s", key);
	return x;
}

static const struct acc *acc_get(const struct acc *a, int na, const char *key)
{
	for (int i = 0; i < na; i++)
		if (!strcmp(a[i].key, key))
			return &a[i];
	return NULL;
}

/* the columns of a row.csv line, the layout read here by position: the plan's settings,
   vv row's cells, the folder */
int vv_methods_row_column(const char *name)
{
	char head[1024];
	snprintf(head, sizeof head, "experiment,scene,model,integrator,l0,dt,res,R,strength,seed,measure,%s,dir",
		 vv_row_header);
	int k = 0;
	for (char *save = NULL, *t = strtok_r(head, ",", &save); t; t = strtok_r(NULL, ",", &save), k++)
		if (!strcmp(t, name))
			return k;
	return -1;
}

/* a film's value and error into its group, kept for vv_combine (0: the group is full) */
static int acc_keep(struct acc *x, double v, double e)
{
	if (x->n == ACC_VALUES)
		return 0;
	x->v[x->n] = v;
	x->ve[x->n] = e;
	x->n++;
	return 1;
}

/* the group's mean and its standard error as the judge combines realisations */
static void comb(const struct acc *x, double *mean, double *se)
{
	struct vv_mean m;
	vv_combine(x->v, x->ve, x->n, &m);
	*mean = m.mean;
	*se = m.se;
}

/* Table 1's spacing and surface-tension radius, from the table file every case includes */
static int table1_read(const char *path, double *l0, double *res, struct mpf_error *err)
{
	struct data_case dc;
	int st = data_case_read(path, &dc, err);
	if (st)
		return st;
	if (!data_case_get(&dc, "l0") || !data_case_get(&dc, "res"))
		return mpf_fail(err, MPF_EINPUT, "%s: key '%s': vv methods needs Table 1's l0 and res", path,
				data_case_get(&dc, "l0") ? "res" : "l0");
	*l0 = dc.c.l0;
	*res = dc.c.res;
	return MPF_OK;
}

/* the same number as written in a row and as read from the table */
static int same(const char *cell, double v)
{
	return fabs(data_cell_num(cell) - v) <= 1e-9 * fabs(v);
}

/* the relaxed (10) face of a run's case, cached by the parameters it depends on */
struct th_cache {
	char key[512];
	double stress, stress_se, energy;
};

static void theory_of(const char *out, const char *dir, int starts, struct th_cache *tc, int *ntc, double *stress,
		      double *stress_se, double *energy)
{
	*stress = *stress_se = *energy = NAN;
	char path[4200];
	snprintf(path, sizeof path, "%s/%s/case.txt", out, dir);
	struct case_params c;
	struct mpf_error err = { 0 };
	case_defaults(&c);
	if (access(path, F_OK) != 0)
		return; /* mpf refused the run's case: no folder to read (the row says so) */
	if (case_load(&c, path, NULL, 0, &err)) {
		fprintf(stderr, "vv methods: no theory reference: %s\n", err.msg);
		return;
	}
	if (!strcmp(c.surface_model, "csf") || !strcmp(c.surface_model, "none"))
		return;
	char key[512];
	snprintf(key, sizeof key, "%s %.17g %.17g %.17g %.17g %.17g %.17g %.17g %d %d %d %d %d", c.surface_model, c.a,
		 c.pair_strength, c.l0, c.re, c.res, c.kappa, c.table1_kappa, c.reading, c.ns0_self, c.ps_clip,
		 c.strain_clip, c.normalisation);
	for (int i = 0; i < *ntc; i++)
		if (!strcmp(tc[i].key, key)) {
			*stress = tc[i].stress;
			*stress_se = tc[i].stress_se;
			*energy = tc[i].energy;
			return;
		}
	struct vv_theory t;
	fprintf(stderr, "vv methods: theory of %s (%s, l0 %g, r_es %g; %d starts) ...\n", dir, c.surface_model, c.l0,
		c.res, starts);
	if (vv_theory_compute(&c, path, starts, &t, &err)) {
		fprintf(stderr, "vv methods: %s: theory: %s\n", path, err.msg);
	} else {
		*stress = t.stress;
		*stress_se = t.stress_se;
		*energy = t.energy;
	}
	if (*ntc < MAX_KEYS) {
		snprintf(tc[*ntc].key, sizeof tc[*ntc].key, "%s", key);
		tc[*ntc].stress = *stress;
		tc[*ntc].stress_se = *stress_se;
		tc[(*ntc)++].energy = *energy;
	}
}

/* a number as the shell collect printed it (awk's %.6g), "nan" when missing */
static void put(FILE *f, double v)
{
	if (isfinite(v))
		fprintf(f, ",%.6g", v);
	else
		fputs(",nan", f);
}

static void write_row(FILE *f, const struct mrow *r, const char *experiment, double rel, double ref, double rerr)
{
	fputs(experiment, f);
	for (int k = 1; k < 10; k++)
		fprintf(f, ",%s", r->f[k]);
	fprintf(f, ",%s,%s,%s,%s", r->f[11], r->f[12], r->f[13], r->f[14]);
	if (r->err_text)
		fprintf(f, ",%s", r->err_text);
	else
		put(f, r->err);
	fprintf(f, ",%s", r->f[10]);
	put(f, ref);
	put(f, rerr);
	for (int k = 16; k < 28; k++)
		fprintf(f, ",%s", r->f[k]);
	fprintf(f, ",%s", r->f[15]);
	put(f, rel);
	double s = data_cell_num(r->f[14]);
	put(f, r->th_stress);
	put(f, r->th_stress_se);
	put(f, r->th_energy);
	put(f, r->th_stress > 0 ? fabs(s / r->th_stress - 1) : NAN);
	put(f, ref != 0 ? fabs(s / ref - 1) : NAN);
	fprintf(f, ",%s\n", r->f[28]);
}

int vv_methods_collect(const char *out, const char *table1, int starts, size_t *nrows, struct mpf_error *err)
{
	double l0_t1 = NAN, res_t1 = NAN;
	int tst = table1_read(table1, &l0_t1, &res_t1, err);
	if (tst)
		return tst;
	char pat[4200];
	snprintf(pat, sizeof pat, "%s/methods/*/row.csv", out);
	glob_t g;
	int gr = glob(pat, 0, NULL, &g);
	if (gr == GLOB_NOMATCH)
		g.gl_pathc = 0;
	else if (gr)
		return mpf_fail(err, MPF_EIO, "vv methods: cannot list %s", pat);
	size_t cap = 64, n = 0;
	struct mrow *r = malloc(cap * sizeof *r);
	struct acc *grp = calloc(MAX_KEYS, sizeof *grp), *rs = calloc(MAX_KEYS, sizeof *rs),
		   *film = calloc(MAX_KEYS, sizeof *film), *cal = calloc(MAX_KEYS, sizeof *cal);
	struct th_cache *tc = calloc(MAX_KEYS, sizeof *tc);
	int ng = 0, nrs = 0, nfilm = 0, ncal = 0, ntc = 0, st = MPF_OK;
	if (!r || !grp || !rs || !film || !cal || !tc) {
		st = mpf_fail(err, MPF_ENOMEM, "vv methods: out of memory");
		goto done;
	}
	for (size_t p = 0; p < g.gl_pathc && !st; p++) {
		char why[300];
		char *text = case_read_file(g.gl_pathv[p], why, sizeof why);
		if (!text) {
			st = mpf_fail(err, MPF_EIO, "vv methods: %s", why);
			break;
		}
		int lineno = 0;
		for (char *save = NULL, *ln = strtok_r(text, "\n", &save); ln; ln = strtok_r(NULL, "\n", &save)) {
			lineno++;
			if (!*ln)
				continue;
			if (n == cap) {
				struct mrow *t = realloc(r, 2 * cap * sizeof *r);
				if (!t) {
					st = mpf_fail(err, MPF_ENOMEM, "vv methods: out of memory");
					break;
				}
				r = t;
				cap *= 2;
			}
			struct mrow *x = &r[n];
			memset(x, 0, sizeof *x);
			if (!(x->line = strdup(ln))) {
				st = mpf_fail(err, MPF_ENOMEM, "vv methods: out of memory");
				break;
			}
			int k = 0;
			for (char *c = x->line; k < NF; k++) {
				x->f[k] = c;
				char *e = strchr(c, ',');
				if (!e) {
					k++;
					break;
				}
				*e = '\0';
				c = e + 1;
			}
			if (k != NF || strchr(x->f[NF - 1], ',')) {
				free(x->line);
				st = mpf_fail(err, MPF_EINPUT, "%s:%d: %d fields, expected %d", g.gl_pathv[p], lineno,
					      k, NF);
				break;
			}
			n++;
		}
		free(text);
	}
	if (st)
		goto done;
	/* 1. the scatter between realisations, per (model, scene) */
	char key[512];
	for (size_t i = 0; i < n; i++) {
		const char *const *f = r[i].f;
		double s = data_cell_num(f[14]);
		if (strcmp(f[11], "ok") || !isfinite(s))
			continue;
		snprintf(key, sizeof key, "%s|%s|%s|%s|%s|%s|%s|%s\x1f%s|%s", f[0], f[1], f[2], f[3], f[4], f[5], f[6],
			 f[7], f[2], f[1]);
		struct acc *a = acc_find(grp, &ng, key);
		if (a)
			a->s += s, a->q += s * s, a->n++;
	}
	for (int i = 0; i < ng; i++) {
		if (grp[i].n < 2)
			continue;
		double m = grp[i].s / grp[i].n, v = (grp[i].q - grp[i].n * m * m) / (grp[i].n - 1);
		if (m == 0)
			continue;
		struct acc *a = acc_find(rs, &nrs, strchr(grp[i].key, '\x1f') + 1);
		if (a)
			a->s += (v > 0 ? v : 0) / (m * m), a->n++;
	}
	/* 2. each row's error, and the films' sums */
	for (size_t i = 0; i < n; i++) {
		struct mrow *x = &r[i];
		const char *const *f = x->f;
		snprintf(key, sizeof key, "%s|%s", f[2], f[1]);
		const struct acc *a = acc_get(rs, nrs, key);
		double s = data_cell_num(f[14]), e = data_cell_num(f[15]);
		x->err_text = f[15];
		if (a && isfinite(s) && isfinite(e)) {
			double rel = sqrt(a->s / a->n);
			x->err = sqrt(e * e + rel * s * rel * s);
			x->err_text = NULL;
		}
		double errv = x->err_text ? e : x->err;
		if (!strcmp(f[1], "film") && !strcmp(f[11], "ok") && isfinite(s)) {
			snprintf(key, sizeof key, "%s|%s|%s|%s|%s", f[2], f[3], f[4], f[6], f[5]);
			struct acc *b = acc_find(film, &nfilm, key), *c = NULL;
			int cal_row = !strcmp(f[0], "calibration");
			if (cal_row) {
				snprintf(key, sizeof key, "%s|%s|%s|%s", f[2], f[3], f[4], f[6]);
				c = acc_find(cal, &ncal, key);
			}
			if (!b || !acc_keep(b, s, errv) || (cal_row && (!c || !acc_keep(c, s, errv)))) {
				st = mpf_fail(err, MPF_EINPUT,
					      "vv methods: more than %d film groups or %d films in one (%s)", MAX_KEYS,
					      ACC_VALUES, f[28]);
				goto done;
			}
		}
		x->th_stress = x->th_stress_se = x->th_energy = NAN;
	}
	/* 3. the theory reference of each run's case */
	if (starts >= 2)
		for (size_t i = 0; i < n; i++)
			theory_of(out, r[i].f[28], starts, tc, &ntc, &r[i].th_stress, &r[i].th_stress_se,
				  &r[i].th_energy);
	/* 4. the table */
	char path[4200];
	snprintf(path, sizeof path, "%s/methods.csv", out);
	struct output_file o;
	if ((st = output_open(&o, path, err)))
		goto done;
	fprintf(o.f, "%s\n", vv_methods_header);
	size_t rows = 0;
	for (size_t i = 0; i < n; i++) {
		const struct mrow *x = &r[i];
		const char *const *f = x->f;
		snprintf(key, sizeof key, "%s|%s", f[2], f[1]);
		const struct acc *a = acc_get(rs, nrs, key);
		double rel = a ? sqrt(a->s / a->n) : NAN, ref = NAN, rerr = NAN;
		snprintf(key, sizeof key, "%s|%s|%s|%s|%s", f[2], f[3], f[4], f[6], f[5]);
		const struct acc *b = acc_get(film, nfilm, key);
		snprintf(key, sizeof key, "%s|%s|%s|%s", f[2], f[3], f[4], f[6]);
		const struct acc *c = acc_get(cal, ncal, key);
		if (b)
			comb(b, &ref, &rerr);
		else if (c)
			comb(c, &ref, &rerr);
		write_row(o.f, x, f[0], rel, ref, rerr);
		rows++;
		double R = data_cell_num(f[7]);
		if (same(f[4], l0_t1) && !strcmp(f[2], "manybody") && !strcmp(f[3], "full_implicit") &&
		    same(f[6], res_t1) && data_cell_num(f[9]) == 1 &&
		    ((!strcmp(f[0], "calibration") && !strcmp(f[1], "film")) || (!strcmp(f[0], "bulk") && R == 0.2) ||
		     (!strcmp(f[0], "momentum") && !strcmp(f[1], "drop_osc")))) {
			write_row(o.f, x, "resolution", rel, ref, rerr);
			rows++;
		}
	}
	st = output_commit(&o, err);
	if (nrows)
		*nrows = rows;
done:
	for (size_t i = 0; i < n; i++)
		free(r[i].line);
	free(r);
	free(grp);
	free(rs);
	free(film);
	free(cal);
	free(tc);
	if (g.gl_pathc)
		globfree(&g);
	return st;
}

/* vv methods OUT [--starts N | --no-theory] [--table1 FILE] (vv --help) */
int vv_methods_main(int argc, char **argv)
{
	int starts = 6;
	const char *dir = NULL, *table1 = "reference/table1.ini";
	for (int i = 2; i < argc; i++)
		if (!strcmp(argv[i], "--no-theory"))
			starts = 0;
		else if (!strcmp(argv[i], "--table1") && i + 1 < argc)
			table1 = argv[++i];
		else if (!strcmp(argv[i], "--starts") && i + 1 < argc) {
			char *end;
			long v = strtol(argv[++i], &end, 10);
			if (*end || v < 2 || v > 64) {
				fprintf(stderr, "vv methods: --starts '%s': expected 2 to 64\n", argv[i]);
				return 2;
			}
			starts = (int)v;
		} else if (argv[i][0] != '-' && !dir)
			dir = argv[i];
		else {
			fprintf(stderr, "vv methods: bad option '%s' (see vv --help)\n", argv[i]);
			return 2;
		}
	if (!dir) {
		fprintf(stderr, "vv methods: which folder? (vv methods OUT)\n");
		return 2;
	}
	size_t rows = 0;
	struct mpf_error err = { 0 };
	if (vv_methods_collect(dir, table1, starts, &rows, &err)) {
		fprintf(stderr, "%s\n", err.msg);
		return 2;
	}
	fprintf(stderr, "methods: %s/methods.csv (%zu rows)\n", dir, rows);
	return 0;
}
