/* SPDX-License-Identifier: GPL-3.0-or-later */
/* vv study: the methods study's analysis (vv_study.h). This file reads the rows, holds
   what the sections share, writes analysis.json, and analyses the failures, the bulk
   pressure and the momentum; vv_study_speed.c the time step, the kernel radius, the
   resolution and the speed against accuracy. Rows are named in analysis.json by their
   index in methods.csv (0 the first data row), in the order each list gives. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <json-c/json.h>

#include "fit.h"
#include "vv.h"
#include "vv_study.h"

int vv_study_is(const char *a, const char *b)
{
	return a && b && strcmp(a, b) == 0;
}

int vv_study_close(double a, double b)
{
	return isfinite(a) && isfinite(b) && fabs(a - b) <= 1e-9 * fmax(fabs(a), fabs(b));
}

/* models in the paper's order first (the many-body model, then its comparisons) */
const char *const vv_study_known[VV_STUDY_NKNOWN] = { "manybody", "pairwise", "tm", "csf" };

static double table_num(const struct data_case *tc, const char *key)
{
	const char *v = tc ? data_case_get(tc, key) : NULL;
	return v ? atof(v) : NAN;
}

int vv_study_load(struct vv_study *st, const char *dir, const char *table, struct mpf_error *err)
{
	memset(st, 0, sizeof *st);
	snprintf(st->dir, sizeof st->dir, "%s", dir);
	char p[1100];
	snprintf(p, sizeof p, "%s/methods.csv", dir);
	int s = data_text_read(p, &st->t, err);
	if (s)
		return s;
	st->synthetic = (strstr(st->t.comment, "SYNTHETIC") || strstr(st->t.comment, "synthetic"));
	st->r = calloc(st->t.n ? st->t.n : 1, sizeof *st->r);
	if (!st->r)
		return mpf_fail(err, MPF_ENOMEM, "%s: out of memory", p);
	const struct data_text *t = &st->t;
	for (size_t i = 0; i < t->n; i++) {
		struct vv_study_run *r = &st->r[st->n++];
		r->experiment = data_text_get_named(t, i, "experiment");
		r->scene = data_text_get_named(t, i, "scene");
		r->model = data_text_get_named(t, i, "model");
		r->integrator = data_text_get_named(t, i, "integrator");
		r->status = data_text_get_named(t, i, "status");
		r->cause = data_text_get_named(t, i, "cause");
		r->measure = data_text_get_named(t, i, "measure");
		r->dir = data_text_get_named(t, i, "dir");
		r->ok = vv_study_is(r->status, "ok");
		r->cause = r->cause ? r->cause : "";
		r->ran = r->ok || vv_study_is(r->cause, "energy") || vv_study_is(r->cause, "clustering");
		r->l0 = data_text_num_named(t, i, "l0"), r->dt = data_text_num_named(t, i, "dt"),
		r->res = data_text_num_named(t, i, "res");
		r->R = data_text_num_named(t, i, "R"), r->t_fail = data_text_num_named(t, i, "t_fail");
		r->sigma = data_text_num_named(t, i, "sigma"), r->sigma_err = data_text_num_named(t, i, "sigma_err");
		r->sigma_ref = data_text_num_named(t, i, "sigma_ref"), r->wall_s = data_text_num_named(t, i, "wall_s");
		r->err_theory = data_text_num_named(t, i, "err_theory"),
		r->err_ref = data_text_num_named(t, i, "err_ref");
		r->psteps = data_text_num_named(t, i, "particle_steps"), r->dmin = data_text_num_named(t, i, "dmin");
		r->nn_spread = data_text_num_named(t, i, "nn_spread"),
		r->energy_rise = data_text_num_named(t, i, "energy_rise");
		r->mom_drift = data_text_num_named(t, i, "mom_drift"),
		r->com_dev = data_text_num_named(t, i, "com_dev");
		r->area_ratio = data_text_num_named(t, i, "area_ratio"), r->p_int = data_text_num_named(t, i, "p_int");
		r->p_int_err = data_text_num_named(t, i, "p_int_err");
		r->p_eq6 = data_text_col(t, "p_eq6") >= 0 ? data_text_num_named(t, i, "p_eq6") : NAN;
	}
	for (size_t k = 0; k < VV_STUDY_NKNOWN; k++)
		for (size_t i = 0; i < st->n; i++)
			if (vv_study_is(st->r[i].model, vv_study_known[k])) {
				st->model[st->nmodel++] = vv_study_known[k];
				break;
			}
	for (size_t i = 0; i < st->n && st->nmodel < VV_STUDY_MAXG; i++) {
		int seen = 0;
		for (int m = 0; m < st->nmodel; m++)
			seen |= vv_study_is(st->model[m], st->r[i].model);
		if (!seen && st->r[i].model[0])
			st->model[st->nmodel++] = st->r[i].model;
	}
	/* the target: calibration.csv's, else the many-body film's sigma in methods.csv */
	st->target = st->target_err = NAN;
	snprintf(p, sizeof p, "%s/calibration.csv", dir);
	struct mpf_error e2 = { 0 };
	FILE *probe = fopen(p, "r");
	if (probe) {
		fclose(probe);
		st->have_cal = data_text_read(p, &st->cal, &e2) == 0;
		if (!st->have_cal)
			fprintf(stderr, "vv study: %s\n", e2.msg);
		for (size_t i = 0; st->have_cal && i < st->cal.n && !isfinite(st->target); i++) {
			st->target = data_text_num_named(&st->cal, i, "target");
			st->target_err = data_text_num_named(&st->cal, i, "target_err");
		}
	}
	for (size_t i = 0; i < st->n && !isfinite(st->target); i++)
		if (vv_study_is(st->r[i].experiment, "calibration") && vv_study_is(st->r[i].model, "manybody") &&
		    st->r[i].ok)
			st->target = st->r[i].sigma, st->target_err = st->r[i].sigma_err;
	/* Table 1; without it the numbers that need it are NaN (n/a in the report) */
	struct data_case tc;
	struct mpf_error e3 = { 0 };
	int have_table = table && data_case_read(table, &tc, &e3) == 0;
	if (table && !have_table)
		fprintf(stderr, "vv study: %s\n", e3.msg);
	const struct data_case *tcp = have_table ? &tc : NULL;
	st->re = table_num(tcp, "re"), st->l0p = table_num(tcp, "l0");
	st->dtp = table_num(tcp, "dt"), st->resp = table_num(tcp, "res");
	double mass = table_num(tcp, "mass");
	st->rho = st->l0p > 0 ? mass / (st->l0p * st->l0p) : NAN;
	return MPF_OK;
}

void vv_study_free(struct vv_study *st)
{
	free(st->r);
	st->r = NULL;
	data_text_free(&st->t);
	if (st->have_cal)
		data_text_free(&st->cal);
	st->have_cal = 0;
}

/* The rows of one experiment (scene, model NULL: any), in file order. */
size_t vv_study_pick(const struct vv_study *st, const char *exp, const char *scene, const char *model, size_t *out,
		     size_t cap)
{
	size_t k = 0;
	for (size_t i = 0; i < st->n && k < cap; i++) {
		const struct vv_study_run *r = &st->r[i];
		if (vv_study_is(r->experiment, exp) && (!scene || vv_study_is(r->scene, scene)) &&
		    (!model || vv_study_is(r->model, model)))
			out[k++] = i;
	}
	return k;
}

static const double *sort_key;
static int by_key(const void *a, const void *b)
{
	size_t i = *(const size_t *)a, j = *(const size_t *)b;
	return (sort_key[i] > sort_key[j]) - (sort_key[i] < sort_key[j]);
}

/* rows sorted by one number (l0, dt, res, R) */
void vv_study_sort(const struct vv_study *st, size_t *v, size_t n, size_t offset)
{
	double *key = malloc((n ? n : 1) * sizeof *key);
	size_t *ix = malloc((n ? n : 1) * sizeof *ix);
	size_t *w = malloc((n ? n : 1) * sizeof *w);
	if (!key || !ix || !w) {
		free(key), free(ix), free(w);
		return;
	}
	for (size_t i = 0; i < n; i++) {
		key[i] = *(const double *)((const char *)&st->r[v[i]] + offset);
		ix[i] = i;
		w[i] = v[i];
	}
	sort_key = key;
	qsort(ix, n, sizeof *ix, by_key); /* ties keep no particular order: keys differ here */
	for (size_t i = 0; i < n; i++)
		v[i] = w[ix[i]];
	free(key), free(ix), free(w);
}

/* the scenes of an experiment (NULL: any) in file order */
int vv_study_scenes(const struct vv_study *st, const char *exp, const char **sc)
{
	int ns = 0;
	for (size_t i = 0; i < st->n; i++) {
		if (exp && !vv_study_is(st->r[i].experiment, exp))
			continue;
		int seen = 0;
		for (int s = 0; s < ns; s++)
			seen |= vv_study_is(sc[s], st->r[i].scene);
		if (!seen && ns < VV_STUDY_MAXG && st->r[i].scene[0])
			sc[ns++] = st->r[i].scene;
	}
	return ns;
}

/* A row's series.csv (comments skipped), 0 if it has rows. */
int vv_study_series(const struct vv_study *st, size_t row, struct data_series *s)
{
	const char *d = st->r[row].dir;
	if (!d || !d[0])
		return -1;
	char p[2200];
	snprintf(p, sizeof p, "%s/%s/series.csv", st->dir, d);
	struct mpf_error err = { 0 };
	if (data_table_read(p, s, &err)) {
		fprintf(stderr, "vv study: %s\n", err.msg);
		return -1;
	}
	if (!s->n) {
		data_series_free(s);
		return -1;
	}
	return 0;
}

struct json_object *vv_study_rows(struct json_object *o, const char *key, const size_t *v, size_t n)
{
	struct json_object *a = data_json_add_array(o, key);
	for (size_t i = 0; i < n; i++)
		json_object_array_add(a, json_object_new_int64((int64_t)v[i]));
	return a;
}

static void add_row(struct json_object *o, const char *key, long row)
{
	data_json_add(o, key, row >= 0 ? json_object_new_int64(row) : NULL);
}

/* ------------------------------------------------------------------ failures */

void vv_study_failures(const struct vv_study *st, struct json_object *o)
{
	size_t nf = 0;
	for (size_t i = 0; i < st->n; i++)
		nf += !st->r[i].ok;
	json_object_object_add(o, "failed", json_object_new_int64((int64_t)nf));
	struct json_object *a = data_json_add_array(o, "models");
	for (int m = 0; m < st->nmodel && nf; m++) {
		/* (experiment, cause) pairs with their counts, in file order */
		size_t first[64];
		int cnt[64], np = 0, tot = 0;
		for (size_t i = 0; i < st->n; i++) {
			const struct vv_study_run *r = &st->r[i];
			if (r->ok || !vv_study_is(r->model, st->model[m]))
				continue;
			tot++;
			int k = 0;
			while (k < np && !(vv_study_is(st->r[first[k]].experiment, r->experiment) &&
					   vv_study_is(st->r[first[k]].cause, r->cause)))
				k++;
			if (k == np && np < 64)
				first[np] = i, cnt[np++] = 0;
			if (k < 64)
				cnt[k]++;
		}
		if (!tot)
			continue;
		struct json_object *e = json_object_new_object();
		json_object_array_add(a, e);
		data_json_add_str(e, "model", st->model[m]);
		json_object_object_add(e, "failed", json_object_new_int(tot));
		struct json_object *c = data_json_add_array(e, "causes");
		for (int k = 0; k < np; k++) {
			struct json_object *x = json_object_new_object();
			json_object_array_add(c, x);
			add_row(x, "row", (long)first[k]);
			json_object_object_add(x, "count", json_object_new_int(cnt[k]));
		}
	}
}

/* ------------------------------------------------------------------ bulk pressure */

struct line {
	double slope, slope_err, icpt, icpt_err;
	int n;
};

/* P = slope x + icpt by weighted least squares (weights 1/e^2, Birge-scaled as the
   capillary-pressure benchmark's line; unweighted when an error is missing, its errors
   then from the residuals, none from two points). */
static struct line line_fit(const double *x, const double *y, const double *e, size_t n)
{
	struct line L = { NAN, NAN, NAN, NAN, (int)n };
	if (n < 2)
		return L;
	double w[64];
	int weighted = 1;
	for (size_t i = 0; i < n; i++) {
		weighted &= isfinite(e[i]) && e[i] > 0;
		w[i] = weighted ? 1 / (e[i] * e[i]) : 1;
	}
	struct fit_line fl;
	int st = weighted ? vv_fit_line_birge(x, y, w, n, &fl) : fit_line(x, y, n > 2 ? NULL : w, n, &fl);
	if (st)
		return L;
	L.slope = fl.slope, L.icpt = fl.intercept;
	L.slope_err = n > 2 || weighted ? fl.err_slope : NAN;
	L.icpt_err = n > 2 || weighted ? fl.err_intercept : NAN;
	return L;
}

/* the rows of v that failed, in v's order */
static void failed_rows(const struct vv_study *st, struct json_object *o, const size_t *v, size_t n)
{
	struct json_object *a = data_json_add_array(o, "failed");
	for (size_t i = 0; i < n; i++)
		if (!st->r[v[i]].ok)
			json_object_array_add(a, json_object_new_int64((int64_t)v[i]));
}

void vv_study_bulk(const struct vv_study *st, struct json_object *o)
{
	size_t v[256];
	size_t nall = vv_study_pick(st, "bulk", "drop_rest", NULL, v, 256);
	VV_STUDY_SORT(st, v, nall, R);
	vv_study_rows(o, "rows", v, nall);
	double radii[16];
	int nr = 0;
	for (size_t i = 0; i < nall; i++) {
		int seen = 0;
		for (int k = 0; k < nr; k++)
			seen |= vv_study_close(radii[k], st->r[v[i]].R);
		if (!seen && isfinite(st->r[v[i]].R) && nr < 16)
			radii[nr++] = st->r[v[i]].R;
	}
	data_json_add_nums(o, "radii", radii, (size_t)nr);
	double amin[VV_STUDY_MAXG];
	struct json_object *entry[VV_STUDY_MAXG] = { NULL };
	struct json_object *models = data_json_add_array(o, "models");
	for (int m = 0; m < st->nmodel; m++) {
		size_t u[64], nu = 0;
		for (size_t i = 0; i < nall && nu < 64; i++)
			if (vv_study_is(st->r[v[i]].model, st->model[m]))
				u[nu++] = v[i];
		amin[m] = NAN;
		if (!nu)
			continue;
		struct json_object *e = entry[m] = json_object_new_object();
		json_object_array_add(models, e);
		data_json_add_str(e, "model", st->model[m]);
		vv_study_rows(e, "rows", u, nu);
		double x[64], y[64], err[64];
		size_t k = 0, nf = 0;
		struct json_object *pts = data_json_add_array(e, "points");
		for (size_t i = 0; i < nu; i++) {
			const struct vv_study_run *r = &st->r[u[i]];
			nf += !r->ok;
			if (r->ran && isfinite(r->area_ratio)) /* a stopped run's area says little */
				amin[m] = fmin(isfinite(amin[m]) ? amin[m] : INFINITY, r->area_ratio);
			if (r->ran && isfinite(r->p_int) && r->R > 0) {
				x[k] = 1 / r->R, y[k] = r->p_int, err[k] = r->p_int_err;
				double p4[4] = { x[k], y[k], err[k], r->R };
				json_object_array_add(pts, data_json_nums(p4, 4));
				k++;
			}
		}
		struct line L = k ? line_fit(x, y, err, k) : (struct line){ NAN, NAN, NAN, NAN, 0 };
		L.n = (int)k;
		data_json_add_num(e, "slope", L.slope);
		data_json_add_num(e, "slope_err", L.slope_err);
		data_json_add_num(e, "intercept", L.icpt);
		data_json_add_num(e, "intercept_err", L.icpt_err);
		json_object_object_add(e, "n", json_object_new_int(L.n));
		data_json_add_num(e, "slope_over_target",
				  isfinite(st->target) && st->target > 0 ? L.slope / st->target : NAN);
		/* the intercept in standard errors: above 3 a bulk pressure the Laplace law does not
		   have, above 2 marginal, else none */
		double z = isfinite(L.icpt_err) && L.icpt_err > 0 ? fabs(L.icpt) / L.icpt_err : NAN;
		data_json_add_num(e, "intercept_z", z);
		data_json_add_str(e, "intercept_verdict",
				  !isfinite(z) ? ""
				  : z > 3      ? "bulk"
				  : z > 2      ? "marginal"
					       : "none");
		/* P_int against the Laplace pressure of the target, per radius */
		double ratio[16];
		for (int q = 0; q < nr; q++) {
			ratio[q] = NAN;
			for (size_t i = 0; i < nu; i++)
				if (vv_study_close(st->r[u[i]].R, radii[q]) && st->r[u[i]].ran)
					ratio[q] = st->r[u[i]].p_int / (st->target / st->r[u[i]].R);
		}
		data_json_add_nums(e, "laplace_ratio", ratio, (size_t)nr);
		data_json_add_num(e, "area_min", amin[m]);
		json_object_object_add(e, "failed", json_object_new_int64((int64_t)nf));
		/* area(t)/area(0) of the largest drop of this model */
		struct data_series s;
		if (vv_study_series(st, u[nu - 1], &s) == 0) {
			const double *t = data_series_col(&s, "t"), *rx = data_series_col(&s, "rx"),
				     *ry = data_series_col(&s, "ry");
			double a0 = rx && ry ? rx[0] * rx[0] + ry[0] * ry[0] : NAN;
			if (t && isfinite(a0) && a0 > 0) {
				data_json_add_num(e, "area_R", st->r[u[nu - 1]].R);
				struct json_object *h = data_json_add_array(e, "area");
				for (size_t i = 0; i < s.n; i++) {
					double p2[2] = { t[i], (rx[i] * rx[i] + ry[i] * ry[i]) / a0 };
					json_object_array_add(h, data_json_nums(p2, 2));
				}
			}
			data_series_free(&s);
		}
		/* the fluid's own (Eq. (6)) interior pressure of the largest drop against the
		   Laplace value: what a pair model's bulk cohesion raises */
		double eq6 = NAN;
		for (size_t i = 0; i < nall && isfinite(st->target) && st->target > 0; i++) {
			const struct vv_study_run *r = &st->r[v[i]];
			if (vv_study_is(r->model, st->model[m]) && r->ran && isfinite(r->p_eq6) && r->R > 0)
				eq6 = r->p_eq6 / (st->target / r->R);
		}
		data_json_add_num(e, "eq6_laplace_ratio", eq6);
	}
	int lo = -1, hi = -1;
	for (int m = 0; m < st->nmodel; m++)
		if (isfinite(amin[m])) {
			if (lo < 0 || amin[m] < amin[lo])
				lo = m;
			if (hi < 0 || amin[m] > amin[hi])
				hi = m;
		}
	data_json_add_str(o, "shrank_most", lo >= 0 && hi != lo ? st->model[lo] : "");
	data_json_add_str(o, "shrank_least", lo >= 0 && hi != lo ? st->model[hi] : "");
	failed_rows(st, o, v, nall);
}

/* ------------------------------------------------------------------ momentum */

static const char *const MOM_SCENE[2] = { "drop_osc", "drop_move" };

void vv_study_momentum(const struct vv_study *st, struct json_object *o)
{
	size_t v[256];
	size_t nall = vv_study_pick(st, "momentum", NULL, NULL, v, 256);
	vv_study_rows(o, "rows", v, nall);
	long cellr[VV_STUDY_MAXG][2];
	struct json_object *cells = data_json_add_array(o, "models");
	for (int m = 0; m < st->nmodel; m++) {
		int any = 0;
		for (int s = 0; s < 2; s++) {
			cellr[m][s] = -1;
			for (size_t i = 0; i < nall && cellr[m][s] < 0; i++)
				if (vv_study_is(st->r[v[i]].model, st->model[m]) &&
				    vv_study_is(st->r[v[i]].scene, MOM_SCENE[s]))
					cellr[m][s] = (long)v[i], any = 1;
		}
		if (!any)
			continue;
		struct json_object *e = json_object_new_object();
		json_object_array_add(cells, e);
		data_json_add_str(e, "model", st->model[m]);
		json_object_object_add(e, "model_index", json_object_new_int(m));
		struct json_object *sa = data_json_add_array(e, "scenes");
		for (int s = 0; s < 2; s++) {
			struct json_object *c = json_object_new_object();
			json_object_array_add(sa, c);
			add_row(c, "row", cellr[m][s]);
			/* |P(t) - P(0)|: the points where it is 0 are left out (a log scale) */
			struct data_series ser;
			struct json_object *h = NULL;
			if (cellr[m][s] >= 0 && vv_study_series(st, (size_t)cellr[m][s], &ser) == 0) {
				const double *t = data_series_col(&ser, "t"), *px = data_series_col(&ser, "px"),
					     *py = data_series_col(&ser, "py");
				for (size_t i = 0; t && px && py && i < ser.n; i++) {
					double d = hypot(px[i] - px[0], py[i] - py[0]);
					if (d > 0 && isfinite(d)) {
						if (!h)
							h = data_json_add_array(c, "drift");
						double p2[2] = { t[i], d };
						json_object_array_add(h, data_json_nums(p2, 2));
					}
				}
				data_series_free(&ser);
			}
		}
	}
	/* per scene: the largest and smallest drift, and how far above the many-body model */
	struct json_object *sc = data_json_add_array(o, "scenes");
	for (int s = 0; s < 2; s++) {
		int hi = -1, lo = -1, mb = -1, chi = -1;
		for (int m = 0; m < st->nmodel; m++) {
			if (cellr[m][s] < 0)
				continue;
			const struct vv_study_run *r = &st->r[cellr[m][s]];
			if (!r->ran || !isfinite(r->mom_drift))
				continue;
			if (hi < 0 || r->mom_drift > st->r[cellr[hi][s]].mom_drift)
				hi = m;
			if (lo < 0 || r->mom_drift < st->r[cellr[lo][s]].mom_drift)
				lo = m;
			if (isfinite(r->com_dev) && (chi < 0 || r->com_dev > st->r[cellr[chi][s]].com_dev))
				chi = m;
			if (vv_study_is(st->model[m], "manybody"))
				mb = m;
		}
		struct json_object *e = json_object_new_object();
		json_object_array_add(sc, e);
		data_json_add_str(e, "scene", MOM_SCENE[s]);
		add_row(e, "largest", hi >= 0 ? cellr[hi][s] : -1);
		add_row(e, "smallest", lo >= 0 ? cellr[lo][s] : -1);
		add_row(e, "com_furthest", chi >= 0 ? cellr[chi][s] : -1);
		double a = hi >= 0 ? st->r[cellr[hi][s]].mom_drift : NAN;
		double b = mb >= 0 ? st->r[cellr[mb][s]].mom_drift : NAN;
		data_json_add_num(e, "orders_above_manybody",
				  mb >= 0 && mb != hi && a > 0 && b > 0 ? log10(a / b) : NAN);
	}
	failed_rows(st, o, v, nall);
}

/* ------------------------------------------------------------------ the file */

int vv_study_write(const char *dir, const char *table, struct mpf_error *err)
{
	struct vv_study st;
	char p[1100];
	snprintf(p, sizeof p, "%s/analysis.json", dir);
	int s = vv_study_load(&st, dir, table, err);
	if (s) {
		remove(p); /* an analysis of other rows must not outlive them */
		vv_study_free(&st);
		return s;
	}
	struct json_object *o = json_object_new_object();
	data_json_add_str(o, "written_by", "vv study (verify/vv_study.c) from methods.csv and calibration.csv");
	json_object_object_add(o, "runs", json_object_new_int64((int64_t)st.n));
	data_json_add_bool(o, "synthetic", st.synthetic);
	data_json_add_num(o, "target", st.target);
	data_json_add_num(o, "target_err", st.target_err);
	data_json_add_num(o, "density", st.rho);
	struct json_object *ms = data_json_add_array(o, "models");
	for (int m = 0; m < st.nmodel; m++)
		json_object_array_add(ms, json_object_new_string(st.model[m]));
	vv_study_failures(&st, data_json_add_object(o, "failures"));
	vv_study_bulk(&st, data_json_add_object(o, "bulk"));
	vv_study_momentum(&st, data_json_add_object(o, "momentum"));
	vv_study_timestep(&st, data_json_add_object(o, "dt"));
	vv_study_kernel(&st, data_json_add_object(o, "kernel"));
	vv_study_resolution(&st, data_json_add_object(o, "resolution"));
	vv_study_accuracy(&st, data_json_add_object(o, "accuracy"));
	s = data_json_write(p, o, err);
	json_object_put(o);
	vv_study_free(&st);
	return s;
}

int vv_study_main(int argc, char **argv)
{
	const char *dir = NULL, *table = "reference/table1.ini";
	for (int i = 2; i < argc; i++)
		if (!strcmp(argv[i], "--table") && i + 1 < argc)
			table = argv[++i];
		else if (argv[i][0] != '-' && !dir)
			dir = argv[i];
		else {
			fprintf(stderr, "vv study: bad option '%s' (see vv --help)\n", argv[i]);
			return 2;
		}
	if (!dir) {
		fprintf(stderr, "vv study: which folder? (vv study OUT, OUT holding methods.csv)\n");
		return 2;
	}
	struct mpf_error err = { 0 };
	if (vv_study_write(dir, table, &err)) {
		fprintf(stderr, "vv study: %s\n", err.msg);
		return 2;
	}
	fprintf(stderr, "study: %s/analysis.json\n", dir);
	return 0;
}
