/* SPDX-License-Identifier: GPL-3.0-or-later */
/* report-values, the study's two sections: "Where methods fail" and "Speed
   against accuracy", from OUT/study/methods.csv (one row per solver run), OUT/study/
   calibration.csv and the series.csv of the run folders the rows name. Writes the
   macros of both sections into values.tex (tables, and conclusion sentences computed
   from the numbers) and the figures' data into OUT/figures/data/fail_*.{dat,gp} and
   speed_*.{dat,gp}. Without methods.csv every macro says so and no figure data is
   written (the report reads "Not yet run"). A file whose first line is a comment
   saying SYNTHETIC (tests/study_fixture.sh) is flagged: the report prints a warning. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_fit.h>

#include "values.h"

#define MAXG 32            /* models, scenes, (model, integrator) groups */
#define WITHIN 0.05        /* accurate enough: within 5 % of the converged sigma */

struct run {
	const char *experiment, *scene, *model, *integrator, *status, *cause, *measure, *dir;
	double l0, dt, res, R, t_fail, sigma, sigma_err, sigma_ref, wall_s, psteps;
	double err_theory, err_ref;   /* vv methods: |sigma / theory_stress - 1|, |sigma / sigma_ref - 1| */
	double dmin, nn_spread, energy_rise, mom_drift, com_dev, area_ratio, p_int, p_int_err;
	double p_eq6;              /* the interior's Eq. (6) pressure: the fluid's own (NaN if absent) */
	int ok;
	int ran;                   /* reached t_end: ok, or failed only after the fact (energy,
				      clustering), so its measures exist and say how it failed */
};

struct study {
	struct ctx *c;
	struct data_text t, cal;
	int have_cal;
	struct run *r;
	size_t n;
	const char *model[MAXG];
	int nmodel;
	double target, target_err;          /* the many-body film's sigma (calibration.csv) */
	double rho, re, l0p, dtp, resp;     /* Table 1: density, r_e, the paper's setting */
};

static int is(const char *a, const char *b)
{
	return a && b && strcmp(a, b) == 0;
}

/* models in the paper's order first (the many-body model, then its comparisons) */
static const char *const KNOWN[] = {"manybody", "pairwise", "tm", "csf"};
static const char *const KNOWN_TITLE[] = {"many-body", "pairwise (Kondo et al.\\ 2007)",
					  "Tartakovsky--Meakin", "CSF"};

static void title(FILE *f, const char *model)
{
	for (size_t k = 0; k < sizeof KNOWN / sizeof KNOWN[0]; k++)
		if (is(model, KNOWN[k])) {
			fputs(KNOWN_TITLE[k], f);
			return;
		}
	tex_text(f, model);
}

/* a cause of failure as the report says it: "nan" is the state's NaN, not a missing value */
static void cause(FILE *f, const char *c)
{
	tex_text(f, is(c, "nan") ? "NaN" : c && c[0] ? c : "cause not given");
}

static void pm(FILE *f, double v, double e, int digits)
{
	tex_num(f, v, digits);
	if (isfinite(v) && isfinite(e)) {
		fputs(" $\\pm$ ", f);
		tex_num(f, e, 2);
	}
}

/* a name for gnuplot: quotes would end its string */
static void gp_str(FILE *f, const char *name, int k, const char *s)
{
	fprintf(f, "%s%d = '", name, k);
	for (; *s; s++)
		fputc(*s == '\'' ? '_' : *s, f);
	fputs("'\n", f);
}

static double cell(const struct data_text *t, size_t i, const char *name)
{
	return data_text_num(t, i, data_text_col(t, name));
}

static const char *text(const struct data_text *t, size_t i, const char *name)
{
	return data_text_get(t, i, data_text_col(t, name));
}

static int load(struct study *st, struct mpf_error *err)
{
	char p[PATHLEN + 32];
	sfmt(p, sizeof p, "%s/study/methods.csv", st->c->out);
	int s = data_text_read(p, &st->t, err);
	if (s)
		return s;
	st->r = calloc(st->t.n ? st->t.n : 1, sizeof *st->r);
	if (!st->r)
		return mpf_fail(err, MPF_ENOMEM, "%s: out of memory", p);
	const struct data_text *t = &st->t;
	for (size_t i = 0; i < t->n; i++) {
		struct run *r = &st->r[st->n++];
		r->experiment = text(t, i, "experiment");
		r->scene = text(t, i, "scene");
		r->model = text(t, i, "model");
		r->integrator = text(t, i, "integrator");
		r->status = text(t, i, "status");
		r->cause = text(t, i, "cause");
		r->measure = text(t, i, "measure");
		r->dir = text(t, i, "dir");
		r->ok = is(r->status, "ok");
		r->cause = r->cause ? r->cause : "";
		r->ran = r->ok || is(r->cause, "energy") || is(r->cause, "clustering");
		r->l0 = cell(t, i, "l0"), r->dt = cell(t, i, "dt"), r->res = cell(t, i, "res");
		r->R = cell(t, i, "R"), r->t_fail = cell(t, i, "t_fail");
		r->sigma = cell(t, i, "sigma"), r->sigma_err = cell(t, i, "sigma_err");
		r->sigma_ref = cell(t, i, "sigma_ref"), r->wall_s = cell(t, i, "wall_s");
		r->err_theory = cell(t, i, "err_theory"), r->err_ref = cell(t, i, "err_ref");
		r->psteps = cell(t, i, "particle_steps"), r->dmin = cell(t, i, "dmin");
		r->nn_spread = cell(t, i, "nn_spread"), r->energy_rise = cell(t, i, "energy_rise");
		r->mom_drift = cell(t, i, "mom_drift"), r->com_dev = cell(t, i, "com_dev");
		r->area_ratio = cell(t, i, "area_ratio"), r->p_int = cell(t, i, "p_int");
		r->p_int_err = cell(t, i, "p_int_err");
		r->p_eq6 = data_text_col(t, "p_eq6") >= 0 ? cell(t, i, "p_eq6") : NAN;
	}
	/* the models: the known ones in their order, then the others as they come */
	for (size_t k = 0; k < sizeof KNOWN / sizeof KNOWN[0]; k++)
		for (size_t i = 0; i < st->n; i++)
			if (is(st->r[i].model, KNOWN[k])) {
				st->model[st->nmodel++] = KNOWN[k];
				break;
			}
	for (size_t i = 0; i < st->n && st->nmodel < MAXG; i++) {
		int seen = 0;
		for (int m = 0; m < st->nmodel; m++)
			seen |= is(st->model[m], st->r[i].model);
		if (!seen && st->r[i].model[0])
			st->model[st->nmodel++] = st->r[i].model;
	}
	/* the target: calibration.csv's, else the many-body film's sigma in methods.csv */
	st->target = st->target_err = NAN;
	sfmt(p, sizeof p, "%s/study/calibration.csv", st->c->out);
	struct mpf_error e2 = {0};
	if (exists(p)) {
		st->have_cal = said(data_text_read(p, &st->cal, &e2), &e2) == 0;
		for (size_t i = 0; st->have_cal && i < st->cal.n && !isfinite(st->target); i++) {
			st->target = cell(&st->cal, i, "target");
			st->target_err = cell(&st->cal, i, "target_err");
		}
	}
	for (size_t i = 0; i < st->n && !isfinite(st->target); i++)
		if (is(st->r[i].experiment, "calibration") && is(st->r[i].model, "manybody") && st->r[i].ok)
			st->target = st->r[i].sigma, st->target_err = st->r[i].sigma_err;
	const struct data_case *tc = st->c->have_table1 ? &st->c->table1 : NULL;
	const char *v;
	st->re = tc && (v = data_case_get(tc, "re")) ? atof(v) : NAN;
	st->l0p = tc && (v = data_case_get(tc, "l0")) ? atof(v) : NAN;
	st->dtp = tc && (v = data_case_get(tc, "dt")) ? atof(v) : NAN;
	st->resp = tc && (v = data_case_get(tc, "res")) ? atof(v) : NAN;
	st->rho = density(st->c);
	if (!isfinite(st->rho))
		st->rho = 1;   /* Table 1: m / l0^2 = 1 kg/m^2 */
	return MPF_OK;
}

static int close_to(double a, double b)
{
	return isfinite(a) && isfinite(b) && fabs(a - b) <= 1e-9 * fmax(fabs(a), fabs(b));
}

/* The rows of one experiment (scene, model NULL: any), in file order. */
static size_t pick(const struct study *st, const char *exp, const char *scene, const char *model,
		   const struct run **out, size_t cap)
{
	size_t k = 0;
	for (size_t i = 0; i < st->n && k < cap; i++) {
		const struct run *r = &st->r[i];
		if (is(r->experiment, exp) && (!scene || is(r->scene, scene)) && (!model || is(r->model, model)))
			out[k++] = r;
	}
	return k;
}

static const double *sort_key;
static int by_key(const void *a, const void *b)
{
	size_t i = *(const size_t *)a, j = *(const size_t *)b;
	return (sort_key[i] > sort_key[j]) - (sort_key[i] < sort_key[j]);
}

/* the rows sorted by one number (l0, dt, res, R) */
static void sort_runs(const struct run **v, size_t n, size_t offset)
{
	double *key = malloc((n ? n : 1) * sizeof *key);
	size_t *ix = malloc((n ? n : 1) * sizeof *ix);
	const struct run **w = malloc((n ? n : 1) * sizeof *w);
	if (!key || !ix || !w) {
		free(key), free(ix), free(w);
		return;
	}
	for (size_t i = 0; i < n; i++) {
		key[i] = *(const double *)((const char *)v[i] + offset);
		ix[i] = i;
		w[i] = v[i];
	}
	sort_key = key;
	qsort(ix, n, sizeof *ix, by_key);   /* ties keep no particular order: keys differ here */
	for (size_t i = 0; i < n; i++)
		v[i] = w[ix[i]];
	free(key), free(ix), free(w);
}
#define SORT(v, n, field) sort_runs(v, n, offsetof(struct run, field))

/* A run's series.csv (comments skipped, as the fixture has one), 0 if it has rows. */
static int run_series(const struct study *st, const struct run *r, struct data_series *s)
{
	if (!r->dir[0])
		return -1;
	char p[PATHLEN + 64];
	sfmt(p, sizeof p, "%s/study/%s/series.csv", st->c->out, r->dir);
	return load_table(p, s);
}

/* ------------------------------------------------------------------ 1. bulk pressure */

struct line {
	double slope, slope_err, icpt, icpt_err;
	int n;
};

/* P = slope x + icpt by weighted least squares (weights 1/e^2; unweighted when an
   error is missing), errors scaled by sqrt(chi2/dof) when that exceeds 1 (Birge, as the
   capillary-pressure benchmark does). */
static struct line fit_line(const double *x, const double *y, const double *e, size_t n)
{
	struct line L = {NAN, NAN, NAN, NAN, (int)n};
	if (n < 2)
		return L;
	double w[64];
	int weighted = 1;
	for (size_t i = 0; i < n; i++) {
		weighted &= isfinite(e[i]) && e[i] > 0;
		w[i] = weighted ? 1 / (e[i] * e[i]) : 1;
	}
	double c0, c1, c00, c01, c11, chi2;
	gsl_error_handler_t *prev = gsl_set_error_handler_off();
	int s = weighted ? gsl_fit_wlinear(x, 1, w, 1, y, 1, n, &c0, &c1, &c00, &c01, &c11, &chi2)
			 : gsl_fit_linear(x, 1, y, 1, n, &c0, &c1, &c00, &c01, &c11, &chi2);
	gsl_set_error_handler(prev);
	if (s)
		return L;
	double b = weighted && n > 2 && chi2 / (double)(n - 2) > 1 ? sqrt(chi2 / (double)(n - 2)) : 1;
	L.slope = c1, L.icpt = c0;
	L.slope_err = n > 2 || weighted ? b * sqrt(c11) : NAN;
	L.icpt_err = n > 2 || weighted ? b * sqrt(c00) : NAN;
	return L;
}

static void fail_list(FILE *f, const struct run *const *v, size_t n, const char *what)
{
	int first = 1;
	for (size_t i = 0; i < n; i++)
		if (!v[i]->ok) {
			fputs(first ? " Failed: " : "; ", f);
			first = 0;
			title(f, v[i]->model);
			fprintf(f, " at %s = ", what);
			tex_num(f, is(what, "$R$") ? v[i]->R : v[i]->dt, 3);
			fputs(" (", f);
			cause(f, v[i]->cause);
			if (isfinite(v[i]->t_fail)) {
				fputs(", $t = $ ", f);
				tex_num(f, v[i]->t_fail, 3);
				fputs("~s", f);
			}
			fputs(")", f);
		}
	if (!first)
		fputs(".", f);
}

static void bulk(FILE *f, struct study *st)
{
	const struct run *v[256];
	size_t nall = pick(st, "bulk", "drop_rest", NULL, v, 256);
	SORT(v, nall, R);
	/* the radii of the table's ratio column */
	double radii[16];
	int nr = 0;
	for (size_t i = 0; i < nall; i++) {
		int seen = 0;
		for (int k = 0; k < nr; k++)
			seen |= close_to(radii[k], v[i]->R);
		if (!seen && isfinite(v[i]->R) && nr < 16)
			radii[nr++] = v[i]->R;
	}
	macro_begin(f, "BulkRadii");
	for (int k = 0; k < nr; k++) {
		fputs(k ? ", " : "", f);
		tex_num(f, radii[k], 3);
	}
	macro_end(f);

	FILE *dat = nall ? open_out(st->c->data, "fail_bulk.dat") : NULL;
	FILE *gp = nall ? open_out(st->c->data, "fail_bulk.gp") : NULL;
	FILE *adat = nall ? open_out(st->c->data, "fail_area.dat") : NULL;
	FILE *agp = nall ? open_out(st->c->data, "fail_area.gp") : NULL;
	if (dat)
		fputs("# written by report-values from study/methods.csv (experiment bulk): per model a block\n"
		      "# 1/R [1/m]  P_int [N/m]  its error [N/m]  R [m]\n", dat);
	if (adat)
		fputs("# written by report-values from the largest bulk drop's series.csv per model: a block each\n"
		      "# t [s]  area(t)/area(0) = (rx^2 + ry^2)/(rx0^2 + ry0^2)\n", adat);
	int nb = 0, na = 0;
	struct line fits[MAXG];
	double amin[MAXG];
	macro_begin(f, "BulkRows");
	for (int m = 0; m < st->nmodel; m++) {
		const struct run *u[64];
		size_t nu = 0;
		for (size_t i = 0; i < nall && nu < 64; i++)
			if (is(v[i]->model, st->model[m]))
				u[nu++] = v[i];
		fits[m] = (struct line){NAN, NAN, NAN, NAN, 0};
		amin[m] = NAN;
		if (!nu)
			continue;
		double x[64], y[64], e[64];
		size_t k = 0;
		for (size_t i = 0; i < nu; i++) {
			if (u[i]->ran && isfinite(u[i]->area_ratio))   /* a stopped run's area says little */
				amin[m] = fmin(isfinite(amin[m]) ? amin[m] : INFINITY, u[i]->area_ratio);
			if (u[i]->ran && isfinite(u[i]->p_int) && u[i]->R > 0) {
				x[k] = 1 / u[i]->R, y[k] = u[i]->p_int, e[k] = u[i]->p_int_err;
				if (dat)
					fprintf(dat, "%.10g %.10g %.10g %.10g\n", x[k], y[k], isfinite(e[k]) ? e[k] : 0.0,
						u[i]->R);
				k++;
			}
		}
		if (k)
			fits[m] = fit_line(x, y, e, k);
		if (k && dat) {
			fputs("\n\n", dat);
			nb++;
			if (gp) {
				gp_str(gp, "model", nb, st->model[m]);
				char nm[32];
				sfmt(nm, sizeof nm, "slope%d", nb);
				gp_num(gp, nm, fits[m].slope);
				sfmt(nm, sizeof nm, "icpt%d", nb);
				gp_num(gp, nm, fits[m].icpt);
			}
		}
		fits[m].n = (int)k;
		title(f, st->model[m]);
		fputs(" & ", f);
		pm(f, fits[m].slope, fits[m].slope_err, 3);
		fputs(" & ", f);
		pm(f, fits[m].icpt, fits[m].icpt_err, 3);
		fputs(" & ", f);
		for (int q = 0; q < nr; q++) {
			double ratio = NAN;
			for (size_t i = 0; i < nu; i++)
				if (close_to(u[i]->R, radii[q]) && u[i]->ran)
					ratio = u[i]->p_int / (st->target / u[i]->R);
			fputs(q ? ", " : "", f);
			if (isfinite(ratio))
				tex_num(f, ratio, 3);
			else
				fputs("--", f);
		}
		fputs(" & ", f);
		tex_num(f, amin[m], 3);
		size_t nf = 0;
		for (size_t i = 0; i < nu; i++)
			nf += !u[i]->ok;
		fprintf(f, " & %zu of %zu \\\\\n", nf, nu);

		/* area(t)/area(0) of the largest drop of this model */
		struct data_series s;
		if (adat && run_series(st, u[nu - 1], &s) == 0) {
			const double *t = data_series_col(&s, "t"), *rx = data_series_col(&s, "rx"),
				     *ry = data_series_col(&s, "ry");
			double a0 = rx && ry ? rx[0] * rx[0] + ry[0] * ry[0] : NAN;
			if (t && isfinite(a0) && a0 > 0) {
				for (size_t i = 0; i < s.n; i++)
					fprintf(adat, "%.10g %.10g\n", t[i], (rx[i] * rx[i] + ry[i] * ry[i]) / a0);
				fputs("\n\n", adat);
				na++;
				if (agp) {
					gp_str(agp, "model", na, st->model[m]);
					fprintf(agp, "R%d = %.10g\n", na, u[nu - 1]->R);
				}
			}
			data_series_free(&s);
		}
	}
	if (!nall)
		fputs("\\multicolumn{6}{@{}l}{no rows of experiment \\texttt{bulk} in methods.csv} \\\\\n", f);
	macro_end(f);
	if (gp) {
		fprintf(gp, "# written by report-values: the weighted least-squares lines P = slope/R + icpt\nnb = %d\n", nb);
		gp_num(gp, "target", st->target);
		fclose(gp);
	}
	if (agp) {
		fprintf(agp, "na = %d\n", na);
		fclose(agp);
	}
	if (dat)
		fclose(dat);
	if (adat)
		fclose(adat);
	if (nb == 0 && st->c->data[0]) {   /* no points: no figure (figures.sh tests the file) */
		char p[PATHLEN + 32];
		sfmt(p, sizeof p, "%s/fail_bulk.dat", st->c->data);
		remove(p);
	}
	if (na == 0 && st->c->data[0]) {
		char p[PATHLEN + 32];
		sfmt(p, sizeof p, "%s/fail_area.dat", st->c->data);
		remove(p);
	}

	/* the conclusion: slope against the target, intercept in standard errors, shrinkage */
	macro_begin(f, "BulkSentence");
	if (!nall)
		fputs("No bulk rows.", f);
	for (int m = 0; m < st->nmodel; m++) {
		struct line L = fits[m];
		if (!isfinite(L.slope))
			continue;
		fputs("The ", f);
		title(f, st->model[m]);
		fputs(" model's slope is ", f);
		pm(f, L.slope, L.slope_err, 3);
		fputs("~N/m", f);
		if (isfinite(st->target) && st->target > 0) {
			fputs(" (", f);
			tex_num(f, L.slope / st->target, 3);
			fputs(" times the target)", f);
		}
		fputs(" and its intercept ", f);
		pm(f, L.icpt, L.icpt_err, 3);
		fputs("~N/m", f);
		if (isfinite(L.icpt_err) && L.icpt_err > 0) {
			double z = fabs(L.icpt) / L.icpt_err;
			fputs(", ", f);
			tex_num(f, z, 2);
			fprintf(f, " standard errors from zero (%s)", z > 3 ? "a bulk pressure the Laplace law does not have"
								  : z > 2 ? "marginal" : "consistent with none");
		}
		fprintf(f, "%s. ", L.n == 2 ? "; from two radii only, so its errors are the weights' alone" : "");
	}
	/* the fluid's own pressure (Eq. (6)) of the largest drop against the Laplace value:
	   what a pair model's bulk cohesion raises (docs/model.md, comparison models) */
	int said = 0;
	for (int m = 0; m < st->nmodel && isfinite(st->target) && st->target > 0; m++) {
		const struct run *big = NULL;
		for (size_t i = 0; i < nall; i++)
			if (is(v[i]->model, st->model[m]) && v[i]->ran && isfinite(v[i]->p_eq6) && v[i]->R > 0)
				big = v[i];
		if (!big)
			continue;
		fputs(said++ ? "; " : "The fluid's own (Eq.~(6)) interior pressure at the largest radius is ", f);
		tex_num(f, big->p_eq6 / (st->target / big->R), 3);
		fputs(" times the Laplace value with the ", f);
		title(f, st->model[m]);
		fputs(" model", f);
	}
	if (said)
		fputs(". ", f);
	int lo = -1, hi = -1;
	for (int m = 0; m < st->nmodel; m++)
		if (isfinite(amin[m])) {
			if (lo < 0 || amin[m] < amin[lo])
				lo = m;
			if (hi < 0 || amin[m] > amin[hi])
				hi = m;
		}
	if (lo >= 0 && hi != lo) {
		fputs("The drops shrank most with the ", f);
		title(f, st->model[lo]);
		fputs(" model (smallest area ", f);
		tex_num(f, amin[lo], 3);
		fputs(" of the initial) and least with the ", f);
		title(f, st->model[hi]);
		fputs(" model (", f);
		tex_num(f, amin[hi], 3);
		fputs(").", f);
	}
	fail_list(f, v, nall, "$R$");
	macro_end(f);
}

/* ------------------------------------------------------------------ 2. momentum */

static void momentum(FILE *f, struct study *st)
{
	static const char *const SC[2] = {"drop_osc", "drop_move"};
	const struct run *v[256];
	size_t nall = pick(st, "momentum", NULL, NULL, v, 256);
	FILE *dat = nall ? open_out(st->c->data, "fail_momentum.dat") : NULL;
	FILE *gp = nall ? open_out(st->c->data, "fail_momentum.gp") : NULL;
	if (dat)
		fputs("# written by report-values from the momentum runs' series.csv: a block per (model, scene)\n"
		      "# t [s]  |P(t) - P(0)| [kg/s] (points where it is 0 are left out: log scale)\n", dat);
	int nblock = 0;
	const struct run *cell_run[MAXG][2] = {{NULL}};
	macro_begin(f, "MomentumRows");
	for (int m = 0; m < st->nmodel; m++) {
		int any = 0;
		for (int s = 0; s < 2; s++)
			for (size_t i = 0; i < nall; i++)
				if (is(v[i]->model, st->model[m]) && is(v[i]->scene, SC[s]) && !cell_run[m][s])
					cell_run[m][s] = v[i], any = 1;
		if (!any)
			continue;
		title(f, st->model[m]);
		for (int s = 0; s < 2; s++) {
			const struct run *r = cell_run[m][s];
			if (!r)
				fputs(" & -- & --", f);
			else if (!r->ran) {
				fputs(" & \\multicolumn{2}{l}{\\textcolor{red}{failed (", f);
				cause(f, r->cause);
				fputs(")}}", f);
			} else {
				fputs(" & ", f);
				tex_num(f, r->mom_drift, 2);
				fputs(" & ", f);
				tex_num(f, r->com_dev, 2);
				if (!r->ok) {
					fputs(" \\textcolor{red}{(failed: ", f);
					cause(f, r->cause);
					fputs(")}", f);
				}
			}
			struct data_series ser;
			if (r && dat && run_series(st, r, &ser) == 0) {
				const double *t = data_series_col(&ser, "t"), *px = data_series_col(&ser, "px"),
					     *py = data_series_col(&ser, "py");
				int w = 0;
				for (size_t i = 0; t && px && py && i < ser.n; i++) {
					double d = hypot(px[i] - px[0], py[i] - py[0]);
					if (d > 0 && isfinite(d)) {
						fprintf(dat, "%.10g %.10g\n", t[i], d);
						w = 1;
					}
				}
				if (w) {
					fputs("\n\n", dat);
					nblock++;
					if (gp) {
						gp_str(gp, "model", nblock, st->model[m]);
						gp_str(gp, "scene", nblock, SC[s]);
						fprintf(gp, "mcol%d = %d\n", nblock, m + 1);
					}
				}
				data_series_free(&ser);
			}
		}
		fputs(" \\\\\n", f);
	}
	if (!nall)
		fputs("\\multicolumn{5}{@{}l}{no rows of experiment \\texttt{momentum} in methods.csv} \\\\\n", f);
	macro_end(f);
	if (gp) {
		fprintf(gp, "# written by report-values: the blocks of fail_momentum.dat\nnblock = %d\n", nblock);
		fclose(gp);
	}
	if (dat) {
		fclose(dat);
		if (!nblock) {
			char p[PATHLEN + 32];
			sfmt(p, sizeof p, "%s/fail_momentum.dat", st->c->data);
			remove(p);
		}
	}

	/* per scene: the largest and smallest drift, and how far above the many-body model */
	macro_begin(f, "MomentumSentence");
	if (!nall)
		fputs("No momentum rows.", f);
	for (int s = 0; s < 2; s++) {
		int hi = -1, lo = -1, mb = -1, chi = -1;
		for (int m = 0; m < st->nmodel; m++) {
			const struct run *r = cell_run[m][s];
			if (!r || !r->ran || !isfinite(r->mom_drift))
				continue;
			if (hi < 0 || r->mom_drift > cell_run[hi][s]->mom_drift)
				hi = m;
			if (lo < 0 || r->mom_drift < cell_run[lo][s]->mom_drift)
				lo = m;
			if (isfinite(r->com_dev) && (chi < 0 || r->com_dev > cell_run[chi][s]->com_dev))
				chi = m;
			if (is(st->model[m], "manybody"))
				mb = m;
		}
		if (hi < 0)
			continue;
		fputs(s == 0 ? "In the oscillating drop" : " In the translating drop", f);
		fputs(" the largest momentum drift $\\max|P(t) - P(0)|/(M U)$ is ", f);
		tex_num(f, cell_run[hi][s]->mom_drift, 2);
		fputs(" (", f);
		title(f, st->model[hi]);
		fputs("), the smallest ", f);
		tex_num(f, cell_run[lo][s]->mom_drift, 2);
		fputs(" (", f);
		title(f, st->model[lo]);
		fputs(")", f);
		double a = cell_run[hi][s]->mom_drift, b = mb >= 0 ? cell_run[mb][s]->mom_drift : NAN;
		if (mb >= 0 && mb != hi && a > 0 && b > 0) {
			fputs("; the largest is ", f);
			tex_num(f, log10(a / b), 2);
			fputs(" orders of magnitude above the many-body model's", f);
		}
		if (chi >= 0) {
			fputs("; the centre of mass strays furthest from its straight line with the ", f);
			title(f, st->model[chi]);
			fputs(" model (", f);
			tex_num(f, cell_run[chi][s]->com_dev, 2);
			fputs("~$l_0$)", f);
		}
		fputs(".", f);
	}
	int first = 1;
	for (size_t i = 0; i < nall; i++)
		if (!v[i]->ok) {
			fputs(first ? " Failed: " : "; ", f);
			first = 0;
			title(f, v[i]->model);
			fputs(", ", f);
			tex_text(f, v[i]->scene);
			fputs(" (", f);
			cause(f, v[i]->cause);
			fputs(")", f);
		}
	if (!first)
		fputs(".", f);
	macro_end(f);
}

/* ------------------------------------------------------------------ 3. time step */

static void timestep(FILE *f, struct study *st)
{
	const struct run *v[512];
	size_t nall = pick(st, "dt", NULL, NULL, v, 512);
	SORT(v, nall, dt);
	/* the capillary limit dt = sqrt(rho l0^3 / (2 pi sigma)) (Brackbill et al. 1992) */
	double l0 = nall ? v[0]->l0 : NAN;
	double dtcap = st->target > 0 && l0 > 0 ? sqrt(st->rho * l0 * l0 * l0 / (2 * PI * st->target)) : NAN;
	macro_num(f, "DtCap", dtcap, 3);
	macro_num(f, "DtRho", st->rho, 3);
	macro_num(f, "DtLzero", l0, 3);
	/* the groups (model, integrator), models in their order */
	const char *gm[MAXG], *gi[MAXG];
	int ng = 0;
	for (int m = 0; m < st->nmodel; m++)
		for (size_t i = 0; i < nall; i++) {
			if (!is(v[i]->model, st->model[m]))
				continue;
			int seen = 0;
			for (int g = 0; g < ng; g++)
				seen |= is(gm[g], v[i]->model) && is(gi[g], v[i]->integrator);
			if (!seen && ng < MAXG)
				gm[ng] = v[i]->model, gi[ng++] = v[i]->integrator;
		}
	FILE *dat = ng ? open_out(st->c->data, "fail_dt.dat") : NULL;
	FILE *gp = ng ? open_out(st->c->data, "fail_dt.gp") : NULL;
	if (dat)
		fputs("# written by report-values from study/methods.csv (experiment dt)\n"
		      "# dt [s]  row (model, integrator)  ok (1) or failed (0)  cause\n", dat);
	double pass[MAXG], fail[MAXG];
	const char *fcause[MAXG];
	macro_begin(f, "DtRows");
	for (int g = 0; g < ng; g++) {
		pass[g] = fail[g] = NAN;
		fcause[g] = "";
		for (size_t i = 0; i < nall; i++) {
			const struct run *r = v[i];
			if (!is(r->model, gm[g]) || !is(r->integrator, gi[g]))
				continue;
			if (dat)
				fprintf(dat, "%.10g %d %d %s\n", r->dt, g + 1, r->ok, r->ok ? "ok" : r->cause[0] ? r->cause : "?");
			if (r->ok)
				pass[g] = fmax(isfinite(pass[g]) ? pass[g] : -INFINITY, r->dt);
			else if (!isfinite(fail[g]))
				fail[g] = r->dt, fcause[g] = r->cause;   /* sorted: the first is the smallest */
		}
		if (gp) {
			char lab[80];
			sfmt(lab, sizeof lab, "%s / %s", gm[g], gi[g]);
			gp_str(gp, "group", g + 1, lab);
		}
		title(f, gm[g]);
		fputs(" & ", f);
		tex_text(f, gi[g]);
		fputs(" & ", f);
		tex_num(f, pass[g], 3);
		fputs(" & ", f);
		if (isfinite(fail[g])) {
			tex_num(f, fail[g], 3);
			fputs(" (", f);
			cause(f, fcause[g]);
			fputs(")", f);
		} else
			fputs("none", f);
		fputs(" & ", f);
		tex_num(f, pass[g] / dtcap, 3);
		fputs(" \\\\\n", f);
	}
	if (!ng)
		fputs("\\multicolumn{5}{@{}l}{no rows of experiment \\texttt{dt} in methods.csv} \\\\\n", f);
	macro_end(f);
	if (gp) {
		fprintf(gp, "# written by report-values: the rows of the stability map\nngroup = %d\n", ng);
		gp_num(gp, "dtcap", dtcap);
		fclose(gp);
	}
	if (dat)
		fclose(dat);

	macro_begin(f, "DtSentence");
	if (!ng)
		fputs("No time-step rows.", f);
	for (int g = 0; g < ng; g++) {
		fputs(g ? " " : "", f);
		fputs("The ", f);
		title(f, gm[g]);
		fputs(" model with the ", f);
		tex_text(f, gi[g]);
		fputs(" integrator ", f);
		if (isfinite(pass[g])) {
			fputs("passes up to $\\Delta t = $ ", f);
			tex_num(f, pass[g], 3);
			fputs("~s", f);
			if (isfinite(dtcap)) {
				fputs(" (", f);
				tex_num(f, pass[g] / dtcap, 3);
				fputs(" times the capillary limit)", f);
			}
		} else
			fputs("passes at no time step", f);
		if (isfinite(fail[g])) {
			fputs(" and fails first at ", f);
			tex_num(f, fail[g], 3);
			fputs("~s (", f);
			cause(f, fcause[g]);
			fputs(")", f);
			if (isfinite(pass[g]) && pass[g] > fail[g])
				fputs(", although a larger step passed", f);
		} else
			fputs(" and fails at none of the steps tried", f);
		fputs(".", f);
	}
	macro_end(f);
}

/* ------------------------------------------------------------------ 4. kernel radius */

static void kernel(FILE *f, struct study *st)
{
	const struct run *v[128];
	size_t n = pick(st, "kernel", "film", "manybody", v, 128);
	SORT(v, n, res);
	macro_num(f, "KernelRe", st->re, 3);
	FILE *dat = n ? open_out(st->c->data, "fail_kernel.dat") : NULL;
	if (dat) {
		fputs("# written by report-values from study/methods.csv (experiment kernel, film, manybody)\n"
		      "# r_es [m]  sigma [N/m]  its error  nn_spread  dmin [l0]  ok (1) or failed (0)\n", dat);
		for (size_t i = 0; i < n; i++)
			fprintf(dat, "%.10g %.10g %.10g %.10g %.10g %d\n", v[i]->res, v[i]->sigma,
				isfinite(v[i]->sigma_err) ? v[i]->sigma_err : 0.0, v[i]->nn_spread, v[i]->dmin, v[i]->ok);
		fclose(dat);
		FILE *gp = open_out(st->c->data, "fail_kernel.gp");
		if (gp) {
			fputs("# written by report-values: Table 1's r_e and the paper's r_es\n", gp);
			gp_num(gp, "re", st->re);
			gp_num(gp, "res_paper", st->resp);
			fclose(gp);
		}
	}
	macro_begin(f, "KernelRows");
	for (size_t i = 0; i < n; i++) {
		const struct run *r = v[i];
		tex_num(f, r->res, 3);
		fputs(isfinite(st->re) && r->res < st->re ? " ($< r_e$)" : isfinite(st->re) && r->res == st->re ? " ($= r_e$)" : "", f);
		fputs(" & ", f);
		if (r->ok)
			fputs("ok", f);
		else {
			fputs("\\textcolor{red}{failed (", f);
			cause(f, r->cause);
			fputs(")}", f);
		}
		fputs(" & ", f);
		pm(f, r->sigma, r->sigma_err, 3);
		fputs(" & ", f);
		tex_num(f, r->nn_spread, 2);
		fputs(" & ", f);
		tex_num(f, r->dmin, 2);
		fputs(" \\\\\n", f);
	}
	if (!n)
		fputs("\\multicolumn{5}{@{}l}{no rows of experiment \\texttt{kernel} in methods.csv} \\\\\n", f);
	macro_end(f);

	/* below r_e against at or above it: failures, dmin, nn_spread, sigma */
	macro_begin(f, "KernelSentence");
	size_t nb = 0, nbf = 0;
	double dmin_b = INFINITY, nn_b = -INFINITY, dmin_a = INFINITY, nn_a = -INFINITY;
	const struct run *paper = NULL;
	for (size_t i = 0; i < n; i++) {
		const struct run *r = v[i];
		if (close_to(r->res, st->resp))
			paper = r;
		if (isfinite(st->re) && r->res <= st->re) {
			nb++;
			nbf += !r->ok;
			dmin_b = fmin(dmin_b, r->dmin);
			nn_b = fmax(nn_b, r->nn_spread);
		} else {
			dmin_a = fmin(dmin_a, r->dmin);
			nn_a = fmax(nn_a, r->nn_spread);
		}
	}
	if (!n)
		fputs("No kernel-radius rows.", f);
	else if (!isfinite(st->re))
		fputs("Table~1's $r_e$ is not known here (reference/table1.ini), so runs below it cannot be told.", f);
	else if (!nb)
		fputs("No run had $r_{es} \\le r_e$.", f);
	else {
		fputs("With $r_{es} \\le r_e = $ ", f);
		tex_num(f, st->re, 3);
		fprintf(f, "~m, %zu of %zu run%s failed%s", nbf, nb, nb > 1 ? "s" : "", nbf ? " (" : "");
		int first = 1;
		for (size_t i = 0; i < n; i++)
			if (v[i]->res <= st->re && !v[i]->ok) {
				fputs(first ? "" : ", ", f);
				first = 0;
				cause(f, v[i]->cause);
				if (isfinite(v[i]->t_fail)) {
					fputs(" at $t = $ ", f);
					tex_num(f, v[i]->t_fail, 3);
					fputs("~s", f);
				}
			}
		fputs(nbf ? ")" : "", f);
		fputs(nb > 1 ? "; their smallest pair distance is " : "; its smallest pair distance is ", f);
		tex_num(f, dmin_b, 2);
		fputs(nb > 1 ? "~$l_0$ and their largest nearest-neighbour spread " : "~$l_0$ and its nearest-neighbour spread ", f);
		tex_num(f, nn_b, 2);
		fputs(", against ", f);
		tex_num(f, isfinite(dmin_a) ? dmin_a : NAN, 2);
		fputs("~$l_0$ and ", f);
		tex_num(f, isfinite(nn_a) ? nn_a : NAN, 2);
		fputs(" for $r_{es} > r_e$.", f);
	}
	if (paper && paper->ok && isfinite(paper->sigma)) {
		double lo = INFINITY, hi = -INFINITY;
		for (size_t i = 0; i < n; i++)
			if (v[i]->ok && isfinite(v[i]->sigma) && v[i]->res > st->re) {
				lo = fmin(lo, v[i]->sigma / paper->sigma);
				hi = fmax(hi, v[i]->sigma / paper->sigma);
			}
		fputs(" Where the film ran with $r_{es} > r_e$ its $\\sigma$ is ", f);
		tex_num(f, lo, 3);
		fputs(" to ", f);
		tex_num(f, hi, 3);
		fputs(" times that at the paper's $r_{es} = $ ", f);
		tex_num(f, st->resp, 3);
		fputs("~m (", f);
		pm(f, paper->sigma, paper->sigma_err, 3);
		fputs("~N/m).", f);
	}
	macro_end(f);
}

/* ------------------------------------------------------------------ calibration */

static void calibration(FILE *f, struct study *st)
{
	macro_begin(f, "CalibrationRows");
	const struct data_text *t = &st->cal;
	for (size_t i = 0; st->have_cal && i < t->n; i++) {
		title(f, text(t, i, "model"));
		fputs(" & ", f);
		tex_num(f, cell(t, i, "strength_lattice"), 3);
		fputs(" & ", f);
		pm(f, cell(t, i, "sigma_trial"), cell(t, i, "sigma_trial_err"), 4);
		fputs(" & ", f);
		tex_num(f, cell(t, i, "strength"), 4);
		fputs(" & ", f);
		pm(f, cell(t, i, "sigma"), cell(t, i, "sigma_err"), 4);
		fputs(" \\\\\n", f);
	}
	if (!st->have_cal)
		fputs("\\multicolumn{5}{@{}l}{no study/calibration.csv} \\\\\n", f);
	macro_end(f);
	macro_begin(f, "CalibrationTarget");
	pm(f, st->target, st->target_err, 4);
	macro_end(f);
}

/* ------------------------------------------------------------------ overall failures */

static void failures(FILE *f, struct study *st)
{
	macro_begin(f, "FailSummary");
	size_t nf = 0;
	for (size_t i = 0; i < st->n; i++)
		nf += !st->r[i].ok;
	fprintf(f, "Of the %zu runs of methods.csv, %zu failed", st->n, nf);
	fputs(nf ? ": " : ".", f);
	int firstm = 1;
	for (int m = 0; m < st->nmodel && nf; m++) {
		/* (experiment, cause) pairs with their counts, in file order */
		const char *ex[64], *ca[64];
		int cnt[64], np = 0, tot = 0;
		for (size_t i = 0; i < st->n; i++) {
			const struct run *r = &st->r[i];
			if (r->ok || !is(r->model, st->model[m]))
				continue;
			tot++;
			int k = 0;
			while (k < np && !(is(ex[k], r->experiment) && is(ca[k], r->cause)))
				k++;
			if (k == np && np < 64)
				ex[np] = r->experiment, ca[np] = r->cause, cnt[np++] = 0;
			if (k < 64)
				cnt[k]++;
		}
		if (!tot)
			continue;
		fputs(firstm ? "" : "; ", f);
		firstm = 0;
		title(f, st->model[m]);
		fprintf(f, " %d (", tot);
		for (int k = 0; k < np; k++) {
			fputs(k ? ", " : "", f);
			fprintf(f, "%d in ", cnt[k]);
			tex_text(f, ex[k]);
			fputs(" by ", f);
			cause(f, ca[k]);
		}
		fputs(")", f);
	}
	fputs(nf ? "." : "", f);
	macro_end(f);
}

/* ------------------------------------------------------------------ 5. resolution */

struct order {
	double p_fit, p_fit_err, p_rich, s_inf;
	int steps, monotone;       /* successive differences; all of one sign, shrinking towards l0 -> 0 */
};

/* sigma(l0) converging: (a) p from the least-squares line of log|sigma - sigma_finest|
   against log l0 over the coarser levels; (b) from the three finest levels when their
   ratio is constant, Richardson: p = log((s3 - s2)/(s2 - s1))/log r, s_inf = s1 -
   (s2 - s1)/(r^p - 1) (exact for sigma = s_inf + C l0^p). v sorted by l0, ok rows. */
static struct order conv_order(const struct run *const *v, size_t n)
{
	struct order o = {NAN, NAN, NAN, NAN, 0, 0};
	if (n < 3)
		return o;
	/* the asymptotic range, a rule fixed before the study ran: sigma(l0) converges
	   monotonically, every successive difference of one sign and smaller than the next
	   coarser one; otherwise no order is claimed (both estimates need it) */
	o.steps = (int)n - 1;
	o.monotone = 1;
	for (size_t i = 1; i + 1 < n; i++) {
		double d0 = v[i]->sigma - v[i - 1]->sigma, d1 = v[i + 1]->sigma - v[i]->sigma;
		if (d0 * d1 <= 0 || fabs(d0) >= fabs(d1))
			o.monotone = 0;
	}

	double x[64], y[64];
	size_t k = 0;
	for (size_t i = 1; i < n && k < 64; i++) {
		double d = fabs(v[i]->sigma - v[0]->sigma);
		if (d > 0 && v[i]->l0 > 0) {
			x[k] = log(v[i]->l0);
			y[k++] = log(d);
		}
	}
	if (k >= 2) {
		double c0, c1, c00, c01, c11, chi2;
		gsl_error_handler_t *prev = gsl_set_error_handler_off();
		if (!gsl_fit_linear(x, 1, y, 1, k, &c0, &c1, &c00, &c01, &c11, &chi2)) {
			o.p_fit = c1;
			o.p_fit_err = k > 2 ? sqrt(c11) : NAN;
		}
		gsl_set_error_handler(prev);
	}
	double r1 = v[1]->l0 / v[0]->l0, r2 = v[2]->l0 / v[1]->l0;
	double q = (v[2]->sigma - v[1]->sigma) / (v[1]->sigma - v[0]->sigma);
	if (o.monotone && r1 > 1 && fabs(r2 / r1 - 1) < 0.01 && q > 0 && isfinite(q)) {
		o.p_rich = log(q) / log(r1);
		o.s_inf = v[0]->sigma - (v[1]->sigma - v[0]->sigma) / (pow(r1, o.p_rich) - 1);
	}
	return o;
}

/* the scenes of an experiment in file order */
static int scenes(const struct study *st, const char *exp, const char **sc)
{
	int ns = 0;
	for (size_t i = 0; i < st->n; i++) {
		if (exp && !is(st->r[i].experiment, exp))
			continue;
		int seen = 0;
		for (int s = 0; s < ns; s++)
			seen |= is(sc[s], st->r[i].scene);
		if (!seen && ns < MAXG && st->r[i].scene[0])
			sc[ns++] = st->r[i].scene;
	}
	return ns;
}

static void resolution(FILE *f, struct study *st)
{
	const char *sc[MAXG];
	int ns = scenes(st, "resolution", sc);
	FILE *dat = ns ? open_out(st->c->data, "speed_resolution.dat") : NULL;
	FILE *gp = ns ? open_out(st->c->data, "speed_resolution.gp") : NULL;
	if (dat)
		fputs("# written by report-values from study/methods.csv (experiment resolution, manybody):\n"
		      "# a block per scene: l0 [m]  sigma [N/m]  its error  wall [s]  particle-steps\n", dat);
	struct order ord[MAXG];
	int nblock = 0;
	macro_begin(f, "ResolutionRows");
	for (int s = 0; s < ns; s++) {
		const struct run *all[64], *v[64];
		size_t na = pick(st, "resolution", sc[s], "manybody", all, 64), n = 0;
		SORT(all, na, l0);
		for (size_t i = 0; i < na; i++) {
			const struct run *r = all[i];
			tex_text(f, sc[s]);
			fputs(" & ", f);
			tex_num(f, r->l0, 3);
			fputs(" & ", f);
			if (r->ok)
				pm(f, r->sigma, r->sigma_err, 4);
			else {
				fputs("\\textcolor{red}{failed (", f);
				cause(f, r->cause);
				fputs(")}", f);
			}
			fputs(" & ", f);
			tex_num(f, r->wall_s, 3);
			fputs(" & ", f);
			tex_num(f, r->psteps, 3);
			fputs(" & ", f);
			tex_num(f, r->wall_s / r->psteps * 1e6, 3);
			fputs(" \\\\\n", f);
			if (r->ok && isfinite(r->sigma)) {
				v[n++] = r;
				if (dat)
					fprintf(dat, "%.10g %.10g %.10g %.10g %.10g\n", r->l0, r->sigma,
						isfinite(r->sigma_err) ? r->sigma_err : 0.0, r->wall_s, r->psteps);
			}
		}
		if (s + 1 < ns && na)
			fputs("\\midrule\n", f);
		ord[s] = conv_order(v, n);
		if (n && dat) {
			fputs("\n\n", dat);
			nblock++;
			if (gp)
				gp_str(gp, "scene", nblock, sc[s]);
		}
	}
	if (!ns)
		fputs("\\multicolumn{6}{@{}l}{no rows of experiment \\texttt{resolution} in methods.csv} \\\\\n", f);
	macro_end(f);
	if (gp) {
		fprintf(gp, "# written by report-values: the scenes of speed_resolution.dat\nnscene = %d\n", nblock);
		fclose(gp);
	}
	if (dat)
		fclose(dat);

	macro_begin(f, "OrderRows");
	for (int s = 0; s < ns; s++) {
		tex_text(f, sc[s]);
		fputs(" & ", f);
		pm(f, ord[s].p_fit, ord[s].p_fit_err, 3);
		fputs(" & ", f);
		tex_num(f, ord[s].p_rich, 3);
		fputs(" & ", f);
		tex_num(f, ord[s].s_inf, 4);
		fputs(" \\\\\n", f);
	}
	if (!ns)
		fputs("\\multicolumn{4}{@{}l}{no resolution rows} \\\\\n", f);
	macro_end(f);

	macro_begin(f, "ResolutionSentence");
	if (!ns)
		fputs("No resolution rows.", f);
	for (int s = 0; s < ns; s++) {
		const struct run *v[64];
		size_t n = pick(st, "resolution", sc[s], "manybody", v, 64), k = 0;
		SORT(v, n, l0);
		for (size_t i = 0; i < n; i++)
			if (v[i]->ok && isfinite(v[i]->sigma))
				v[k++] = v[i];
		if (k < 2)
			continue;
		fputs(s ? " " : "", f);
		fputs("In the ", f);
		tex_text(f, sc[s]);
		fputs(" scene $\\sigma$ goes from ", f);
		tex_num(f, v[k - 1]->sigma, 4);
		fputs(" at $l_0 = $ ", f);
		tex_num(f, v[k - 1]->l0, 3);
		fputs(" to ", f);
		tex_num(f, v[0]->sigma, 4);
		fputs(" at ", f);
		tex_num(f, v[0]->l0, 3);
		fputs("~m", f);
		if (!ord[s].monotone && ord[s].steps >= 2)
			fputs(", not monotonically: outside the asymptotic range, so no order of convergence is "
			      "claimed", f);
		if (isfinite(ord[s].p_rich)) {
			fputs("; the three finest levels give order $p = $ ", f);
			tex_num(f, ord[s].p_rich, 3);
			fputs(" and $\\sigma_\\infty = $ ", f);
			tex_num(f, ord[s].s_inf, 4);
			fputs("~N/m", f);
		}
		if (isfinite(ord[s].p_fit)) {
			fputs(" (the log-log fit against the finest level: ", f);
			tex_num(f, ord[s].p_fit, 3);
			fputs(ord[s].monotone ? ")" : ", which means nothing there)", f);
		}
		fputs("; the finest run took ", f);
		tex_num(f, v[0]->wall_s, 3);
		fputs("~s for ", f);
		tex_num(f, v[0]->psteps, 3);
		fputs(" particle-steps.", f);
	}
	macro_end(f);
}

/* ------------------------------------------------------------------ 6. speed against accuracy */

struct point {
	const struct run *r;
	double wall, err, err_ref;
	int nrun, paper, nref;
};

static int by_wall(const void *a, const void *b)
{
	const struct point *p = a, *q = b;
	return (p->wall > q->wall) - (p->wall < q->wall);
}

static void accuracy(FILE *f, struct study *st)
{
	/* one point per (model, l0, dt, integrator, r_es) and scene: the mean wall time, the
	   mean error against the theory reference |sigma/sigma_th - 1| (vv methods' err_theory,
	   the accuracy axis) and the mean film-relative error err_ref of its rows (radii,
	   seeds). A model without an energy (csf) has no theory reference and no point. */
	struct point *pt = calloc(st->n ? st->n : 1, sizeof *pt);
	if (!pt)
		return;
	size_t np = 0;
	for (size_t i = 0; i < st->n; i++) {
		const struct run *r = &st->r[i];
		if (!r->ok || !isfinite(r->err_theory) || !(r->wall_s > 0))
			continue;
		double e = r->err_theory;
		size_t k = 0;
		while (k < np && !(is(pt[k].r->model, r->model) && is(pt[k].r->scene, r->scene) &&
				   is(pt[k].r->integrator, r->integrator) && close_to(pt[k].r->l0, r->l0) &&
				   close_to(pt[k].r->dt, r->dt) && close_to(pt[k].r->res, r->res)))
			k++;
		if (k == np)
			pt[np++] = (struct point){r, 0, 0, 0, 0, is(r->model, "manybody") && close_to(r->l0, st->l0p) &&
								close_to(r->dt, st->dtp) && close_to(r->res, st->resp), 0};
		pt[k].wall += r->wall_s;
		pt[k].err += e;
		pt[k].nrun++;
		if (isfinite(r->err_ref))
			pt[k].err_ref += r->err_ref, pt[k].nref++;
	}
	for (size_t k = 0; k < np; k++) {
		pt[k].wall /= pt[k].nrun, pt[k].err /= pt[k].nrun;
		pt[k].err_ref = pt[k].nref ? pt[k].err_ref / pt[k].nref : NAN;
	}
	qsort(pt, np, sizeof *pt, by_wall);
	int npos = 0;
	for (size_t k = 0; k < np; k++)
		npos += pt[k].err > 0;
	if (npos) {
		FILE *dat = open_out(st->c->data, "speed_accuracy.dat");
		FILE *gp = open_out(st->c->data, "speed_accuracy.gp");
		FILE *par = open_out(st->c->data, "speed_pareto.dat");
		FILE *pap = open_out(st->c->data, "speed_paper.dat");
		int nb = 0;
		if (dat)
			fputs("# written by report-values from study/methods.csv: rows with a theory reference, a block\n"
			      "# per model: wall [s]  |sigma/sigma_th - 1|  scene  |sigma/sigma_ref - 1| (film-relative)\n", dat);
		for (int m = 0; m < st->nmodel && dat && gp; m++) {
			int any = 0;
			for (size_t k = 0; k < np; k++)
				if (is(pt[k].r->model, st->model[m]) && pt[k].err > 0) {
					fprintf(dat, "%.10g %.10g %s %.10g\n", pt[k].wall, pt[k].err, pt[k].r->scene,
						pt[k].err_ref);
					any = 1;
				}
			if (any) {
				fputs("\n\n", dat);
				gp_str(gp, "model", ++nb, st->model[m]);
			}
		}
		if (gp) {
			fprintf(gp, "# written by report-values: the blocks of speed_accuracy.dat\nnmodel = %d\n", nb);
			fclose(gp);
		}
		/* the Pareto front: each point that has a smaller error than every cheaper one */
		double best = INFINITY;
		if (par)
			fputs("# the Pareto front (cheapest for a given error): wall [s]  error\n", par);
		for (size_t k = 0; k < np && par; k++)
			if (pt[k].err > 0 && pt[k].err < best) {
				best = pt[k].err;
				fprintf(par, "%.10g %.10g\n", pt[k].wall, pt[k].err);
			}
		if (pap) {
			fputs("# the paper's setting (manybody, Table 1's l0, dt, r_es): wall [s]  error  scene\n", pap);
			for (size_t k = 0; k < np; k++)
				if (pt[k].paper && pt[k].err > 0)
					fprintf(pap, "%.10g %.10g %s\n", pt[k].wall, pt[k].err, pt[k].r->scene);
		}
		if (dat)
			fclose(dat);
		if (par)
			fclose(par);
		if (pap)
			fclose(pap);
	}
	fprintf(f, "\\newcommand\\AccuracyN{%zu}\n", np);

	/* per scene: the cheapest run within WITHIN of the converged sigma */
	const char *sc[MAXG];
	int ns = scenes(st, NULL, sc);
	macro_begin(f, "CheapestRows");
	char sentence[4096] = "";
	size_t sl = 0;
	int rows = 0;
	for (int s = 0; s < ns; s++) {
		const struct run *conv = NULL;
		for (size_t i = 0; i < st->n; i++) {
			const struct run *r = &st->r[i];
			if (is(r->experiment, "resolution") && is(r->model, "manybody") && is(r->scene, sc[s]) && r->ok &&
			    isfinite(r->sigma) && (!conv || r->l0 < conv->l0))
				conv = r;
		}
		if (!conv)
			continue;
		const struct run *best = NULL;
		for (size_t i = 0; i < st->n; i++) {
			const struct run *r = &st->r[i];
			/* the same model and geometry (drop radius) as the converged run: a setting of
			   the scene, not another model or drop that happens to land near its sigma */
			int same_R = (!isfinite(r->R) && !isfinite(conv->R)) || close_to(r->R, conv->R);
			if (is(r->scene, sc[s]) && is(r->model, conv->model) && same_R && r->ok && isfinite(r->sigma) &&
			    r->wall_s > 0 && fabs(r->sigma / conv->sigma - 1) <= WITHIN &&
			    (!best || r->wall_s < best->wall_s))
				best = r;
		}
		rows++;
		tex_text(f, sc[s]);
		fputs(" & ", f);
		tex_num(f, conv->sigma, 4);
		fputs(" ($l_0 = $ ", f);
		tex_num(f, conv->l0, 3);
		fputs(", ", f);
		tex_num(f, conv->wall_s, 3);
		fputs("~s) & ", f);
		if (best) {
			title(f, best->model);
			fputs(", ", f);
			tex_text(f, best->integrator);
			fputs(", $l_0 = $ ", f);
			tex_num(f, best->l0, 3);
			fputs(", $\\Delta t = $ ", f);
			tex_num(f, best->dt, 3);
			fputs(", $r_{es} = $ ", f);
			tex_num(f, best->res, 3);
			fputs(" & ", f);
			tex_num(f, best->sigma, 4);
			fputs(" (", f);
			tex_num(f, 100 * (best->sigma / conv->sigma - 1), 2);
			fputs("\\,\\%) & ", f);
			tex_num(f, best->wall_s, 3);
			if (best == conv)
				sl += (size_t)sfmt(sentence + sl, sizeof sentence - sl,
						   "%sfor %s only the converged run itself is within %g\\,\\%% (%.3g~s)",
						   sl ? "; " : "", sc[s], 100 * WITHIN, best->wall_s);
			else
				sl += (size_t)sfmt(sentence + sl, sizeof sentence - sl,
						   "%sfor %s the cheapest run within %g\\,\\%% costs %.3g~s, %.3g times less "
						   "than the converged one", sl ? "; " : "", sc[s], 100 * WITHIN, best->wall_s,
						   conv->wall_s / best->wall_s);
			if (sl >= sizeof sentence)
				sl = sizeof sentence - 1;
		} else
			fputs("none within 5\\,\\% & -- & --", f);
		fputs(" \\\\\n", f);
	}
	if (!rows)
		fputs("\\multicolumn{5}{@{}l}{no resolution rows of the many-body model: no converged $\\sigma$} \\\\\n", f);
	macro_end(f);

	macro_begin(f, "AccuracySentence");
	if (!np)
		fputs("No run has a theory reference (\\texttt{make study-methods} writes it).", f);
	else {
		int front = 0, paper_on = -1;
		double best = INFINITY;
		for (size_t k = 0; k < np; k++)
			if (pt[k].err > 0 && pt[k].err < best) {
				best = pt[k].err;
				front++;
				if (pt[k].paper)
					paper_on = 1;
			} else if (pt[k].paper && paper_on < 0)
				paper_on = 0;
		fprintf(f, "Of the %zu settings, %d are on the Pareto front", np, front);
		if (paper_on >= 0)
			fprintf(f, "; the paper's setting %s on it", paper_on ? "is" : "is not");
		size_t lo = 0;
		for (size_t k = 1; k < np; k++)
			if (pt[k].err < pt[lo].err)
				lo = k;
		fputs("; the smallest error, ", f);
		tex_num(f, pt[lo].err, 2);
		fputs(", is the ", f);
		title(f, pt[lo].r->model);
		fputs(" model's in the ", f);
		tex_text(f, pt[lo].r->scene);
		fputs(" scene at ", f);
		tex_num(f, pt[lo].wall, 3);
		fputs("~s (against its film, ", f);
		tex_num(f, pt[lo].err_ref, 2);
		fputs(").", f);
	}
	if (sentence[0]) {
		fputs(" Against the converged $\\sigma$: ", f);
		/* the sentence holds scene names: escape them as text, keep its TeX */
		for (const char *p = sentence; *p; p++)
			if (*p == '_')
				fputs("\\_", f);
			else
				fputc(*p, f);
		fputs(".", f);
	}
	macro_end(f);
	free(pt);
}

/* ------------------------------------------------------------------ the sections */

void write_study(FILE *f, struct ctx *c)
{
	struct study st = {.c = c};
	struct mpf_error err = {0};
	char p[PATHLEN + 32];
	sfmt(p, sizeof p, "%s/study/methods.csv", c->out);
	int have = exists(p);
	int bad = have && load(&st, &err);
	if (bad)
		fprintf(stderr, "report-values: %s\n", err.msg);
	fprintf(f, "\\newcommand\\HaveMethods{%d}\n", have && !bad ? 1 : 0);
	macro_begin(f, "MethodsStatus");
	if (!have) {
		tex_text(f, p);
		fputs(" is missing", f);
	} else if (bad)
		tex_text(f, err.msg);
	else {
		fprintf(f, "%zu runs read from ", st.n);
		tex_text(f, p);
	}
	macro_end(f);
	fprintf(f, "\\newcommand\\StudySynthetic{%d}\n",
		have && !bad && (strstr(st.t.comment, "SYNTHETIC") || strstr(st.t.comment, "synthetic")) ? 1 : 0);
	if (have && !bad) {
		calibration(f, &st);
		failures(f, &st);
		bulk(f, &st);
		momentum(f, &st);
		timestep(f, &st);
		kernel(f, &st);
		resolution(f, &st);
		accuracy(f, &st);
	}
	free(st.r);
	data_text_free(&st.t);
	if (st.have_cal)
		data_text_free(&st.cal);
}
