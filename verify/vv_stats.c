/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Shared pieces of the benchmark methods: the run's files, windows, and the error
   model. Every sigma is a mean over K realisations; each realisation's
   value carries a within-run standard error (block averaging for time averages, the
   fit covariance inflated by the residuals' correlation for fits); the mean's
   standard error is the larger of what the realisations' scatter and what the
   within-run errors say, and their chi-square against each other is kept, so that the
   report can show whether the within-run errors are right. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "fit.h"
#include "vv.h"

int vv_series_read(const char *dir, struct data_series *s, const char *const *names, const double **cols, int ncols,
		   size_t min_rows, struct mpf_error *err)
{
	char path[700];
	snprintf(path, sizeof path, "%s/series.csv", dir);
	int st = data_series_read(path, s, err);
	for (int k = 0; !st && k < ncols; k++) {
		int optional = names[k][0] == '?';
		if (!(cols[k] = data_series_col(s, names[k] + optional)) && !optional)
			st = mpf_fail(err, MPF_EIO, "%s: no column '%s'", path, names[k]);
	}
	if (!st && s->n < min_rows)
		st = mpf_fail(err, MPF_EIO, "%s: fewer than two rows", path);
	if (st && s->col)
		data_series_free(s);
	return st;
}

int vv_series_cols(const struct vv_run *r, struct data_series *s, const char *const *names, const double **cols,
		   int ncols, struct mpf_error *err)
{
	return vv_series_read(r->dir, s, names, cols, ncols, 2, err);
}

FILE *vv_data_open(const char *datadir, const char *name, const char *suffix, struct mpf_error *err)
{
	char path[700];
	snprintf(path, sizeof path, "%s/%s%s", datadir, name, suffix);
	FILE *f = fopen(path, "w");
	if (!f)
		mpf_fail(err, MPF_EIO, "%s: cannot write", path);
	return f;
}

double vv_mean(const double *a, int n, double *sd)
{
	double s = 0, q = 0;
	int m = 0;
	for (int i = 0; i < n; i++)
		if (isfinite(a[i])) {
			s += a[i];
			m++;
		}
	double mu = m ? s / m : NAN;
	for (int i = 0; i < n; i++)
		if (isfinite(a[i]))
			q += (a[i] - mu) * (a[i] - mu);
	if (sd)
		*sd = m > 1 ? sqrt(q / (m - 1)) : m ? 0.0 : NAN;
	return mu;
}

void vv_combine(const double *x, const double *e, int n, struct vv_mean *m)
{
	memset(m, 0, sizeof *m);
	m->mean = vv_mean(x, n, &m->sd);
	double q = 0, chi2 = 0;
	int k = 0, ke = 0;
	for (int i = 0; i < n; i++) {
		if (!isfinite(x[i]))
			continue;
		k++;
		if (isfinite(e[i]) && e[i] > 0) {
			q += e[i] * e[i];
			chi2 += (x[i] - m->mean) * (x[i] - m->mean) / (e[i] * e[i]);
			ke++;
		}
	}
	m->n = k;
	m->erms = ke ? sqrt(q / ke) : NAN;
	m->chi2 = ke == k && k > 1 ? chi2 : NAN;
	m->dof = ke == k && k > 1 ? k - 1 : 0;
	if (!k) {
		m->se = NAN;
		return;
	}
	/* one realisation: its own error is all there is */
	double var = k > 1 ? m->sd * m->sd : 0.0;
	if (ke)
		var = fmax(var, m->erms * m->erms);
	m->se = k > 1 || ke ? sqrt(var / k) : NAN;
}

void vv_window(const double *t, size_t n, double t0, double t1, size_t *i0, size_t *i1)
{
	size_t a = 0, b = n;
	while (a < n && t[a] < t0 - 1e-9)
		a++;
	while (b > a && t[b - 1] > t1 + 1e-9)
		b--;
	*i0 = a;
	*i1 = b;
}

double vv_drift(const double *t, const double *y, size_t n)
{
	return eq_drift(t, y, n);
}

int vv_settled(double drift, double se, double mean)
{
	return eq_settled(drift, se, mean);
}

double vv_inefficiency(const double *r, size_t n)
{
	if (n < 4)
		return 1.0;
	double m = 0, c0 = 0;
	for (size_t i = 0; i < n; i++)
		m += r[i];
	m /= n;
	for (size_t i = 0; i < n; i++)
		c0 += (r[i] - m) * (r[i] - m);
	if (!(c0 > 0))
		return 1.0;
	/* g = 1 + 2 sum rho_k over the initial positive sequence (Geyer 1992) */
	double g = 1.0;
	for (size_t k = 1; k < n / 2; k++) {
		double ck = 0;
		for (size_t i = 0; i + k < n; i++)
			ck += (r[i] - m) * (r[i + k] - m);
		double rho = ck / c0;
		if (rho <= 0)
			break;
		g += 2.0 * rho;
	}
	return g;
}

int vv_time_average(const double *t, const double *y, size_t n, double t0, double t1, struct vv_tavg *a)
{
	size_t i0, i1;
	vv_window(t, n, t0, t1, &i0, &i1);
	memset(a, 0, sizeof *a);
	a->mean = a->se = a->drift = NAN;
	a->n = i1 - i0;
	struct fit_stats fs;
	if (i1 - i0 < 3 || fit_stats(y + i0, i1 - i0, &fs))
		return FIT_EINPUT;
	a->mean = fs.mean;
	a->se = fs.sem;
	a->drift = vv_drift(t + i0, y + i0, i1 - i0);
	a->settled = vv_settled(a->drift, a->se, a->mean);
	return 0;
}

void vv_equilibrium_report(const struct vv_case *vc, struct vv_bench *b, struct vv_checks *ck, const char *what,
			   const char *units, int nbad, int n)
{
	char nm[96];
	snprintf(nm, sizeof nm, "%s.equilibrium", vc->name);
	if (vc->c.end_watch)
		vv_put_text(b, "equilibrium_rule",
			    "|drift of %s| <= max(%g sqrt(12) se, %g |mean|) over a window of %g, "
			    "first on the trailing window from t = %g on, then over the averaging window after it, "
			    "where each run ends (at t_end = %g at the latest: not settled)",
			    what, VV_DRIFT_SE, VV_DRIFT_REL, vc->c.end_window, vc->c.settle_until + vc->c.end_window,
			    vc->t_end);
	else
		vv_put_text(b, "equilibrium_rule",
			    "over the last %g of each run, |drift of %s| <= max(%g sqrt(12) se, %g |mean|)",
			    vc->avg_window, what, VV_DRIFT_SE, VV_DRIFT_REL);
	struct vv_check *c = vv_check_add(ck, nm, nbad, 0, 0, 1,
					  "%s whose %s drifted over the last %g beyond max(%g "
					  "sqrt(12) se, %g |mean|): %d of %d",
					  units, what, vc->avg_window, VV_DRIFT_SE, VV_DRIFT_REL, nbad, n);
	if (c)
		c->count = 1;
	if (nbad)
		vv_put_text(b, "caveat",
			    "%d of %d %s did not meet the equilibrium rule (the drift of %s over the last %g)", nbad, n,
			    units, what, vc->avg_window);
}

double vv_mean_dof(const struct vv_mean *m)
{
	if (m->n < 1)
		return NAN;
	/* the within-run errors (block averages, fit covariances) are the larger: their
	   own degrees of freedom are many */
	if (isfinite(m->erms) && (m->n == 1 || m->erms > m->sd))
		return INFINITY;
	return m->n > 1 ? m->n - 1 : NAN;
}

int vv_put_redraw(struct vv_bench *b, const char *key, double se, double dof)
{
	char k[40];
	snprintf(k, sizeof k, "%s_redraw_se", key);
	int st = vv_put(b, k, se);
	snprintf(k, sizeof k, "%s_redraw_dof", key);
	return st ? st : vv_put(b, k, dof);
}

void vv_put_mean(struct vv_bench *b, const struct vv_mean *m)
{
	b->redraw_se = m->se;
	b->redraw_dof = vv_mean_dof(m);
	b->sigma = m->mean;
	b->sigma_err = m->se;
	b->sigma_spread = m->sd;
	b->scatter_chi2 = m->chi2;
	b->scatter_dof = m->dof;
}
