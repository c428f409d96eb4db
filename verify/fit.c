/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Fits used by the V&V harness: straight line, circle, and autocorrelation-aware
 * summary statistics; the damped sinusoid is fit_damped.c, and the nonlinear
 * fits' driver (Levenberg-Marquardt in scaled variables) fit_nls.c.  See fit.h
 * for the contracts.
 */
#include "fit.h"
#include "fit_nls.h"
#include "equilibrium.h"

#include <float.h>
#include <math.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_fit.h>
#include <gsl/gsl_statistics_double.h>

/* Points whose centred, scaled scatter matrix has det <= this are collinear to
 * working precision (thickness/length ~ 1e-6). */
#define CIRCLE_COLLINEAR 1e-12
/* uc, vc, r in the scaled coordinates */
#define CIRCLE_NPAR 3

const char *fit_strerror(int status)
{
	switch (status) {
	case FIT_SUCCESS: return "success";
	case FIT_EINPUT: return "invalid input (too few points, NULL pointer, non-finite or unsorted data)";
	case FIT_ENOCONV: return "nonlinear least-squares solver did not converge";
	case FIT_EDEGEN: return "degenerate problem (collinear points, zero variance or undetermined parameter)";
	case FIT_ENOMEM: return "out of memory";
	case FIT_ERANGE: return "result not representable (overflow)";
	default: return "unknown fit status";
	}
}

/* ---------------------------------------------------------------------------
 * Straight line. */
int fit_line(const double *x, const double *y, const double *w, size_t n, struct fit_line *out)
{
	if (!x || !y || !out || n < (w ? 2u : 3u) || !fit_all_finite(x, n) || !fit_all_finite(y, n))
		return FIT_EINPUT;
	size_t npos = n;
	if (w) {
		npos = 0;
		for (size_t i = 0; i < n; i++) {
			if (!isfinite(w[i]) || w[i] < 0.0)
				return FIT_EINPUT;
			npos += w[i] > 0.0;
		}
		if (npos < 2)
			return FIT_EINPUT;
	}

	/* Distinct abscissae: the weighted spread of x must exceed the rounding
     * level of x itself, otherwise the normal equations are singular. */
	double sw = 0.0, swx = 0.0, xmax = 0.0;
	for (size_t i = 0; i < n; i++) {
		double wi = w ? w[i] : 1.0;
		sw += wi;
		swx += wi * x[i];
		if (wi > 0.0)
			xmax = fmax(xmax, fabs(x[i]));
	}
	double xbar = swx / sw, sxx = 0.0;
	for (size_t i = 0; i < n; i++)
		sxx += (w ? w[i] : 1.0) * (x[i] - xbar) * (x[i] - xbar);
	if (!isfinite(sw) || !isfinite(sxx))
		return FIT_ERANGE;
	if (!(sqrt(sxx / sw) > 8.0 * DBL_EPSILON * xmax))
		return FIT_EDEGEN;

	double c0, c1, cov00, cov01, cov11, chisq;
	gsl_error_handler_t *prev = gsl_set_error_handler_off();
	/* Without weights gsl_fit_linear already scales the covariance by
     * chisq/(n - 2), the residual estimate of the noise variance. */
	int s = w ? gsl_fit_wlinear(x, 1, w, 1, y, 1, n, &c0, &c1, &cov00, &cov01, &cov11, &chisq)
		  : gsl_fit_linear(x, 1, y, 1, n, &c0, &c1, &cov00, &cov01, &cov11, &chisq);
	gsl_set_error_handler(prev);
	if (s)
		return FIT_EDEGEN;

	out->slope = c1;
	out->intercept = c0;
	out->err_slope = sqrt(cov11);
	out->err_intercept = sqrt(cov00);
	out->cov = cov01;
	out->chi2 = chisq;
	out->dof = (int)npos - 2;
	const double all[] = { out->slope, out->intercept, out->err_slope, out->err_intercept, out->cov, out->chi2 };
	return fit_all_finite(all, sizeof all / sizeof all[0]) ? FIT_SUCCESS : FIT_ERANGE;
}

/* ---------------------------------------------------------------------------
 * Circle.  Coordinates u = (x - xbar)/s, v = (y - ybar)/s with s the rms
 * distance from the centroid, so mean(u^2 + v^2) = 1. */
static int circle_f(const gsl_vector *q, void *params, gsl_vector *f)
{
	const struct fit_nls_data *d = params;
	double a = gsl_vector_get(q, 0), b = gsl_vector_get(q, 1), r = gsl_vector_get(q, 2);
	for (size_t i = 0; i < d->n; i++)
		gsl_vector_set(f, i, hypot(d->u[i] - a, d->v[i] - b) - r);
	return GSL_SUCCESS;
}

static int circle_df(const gsl_vector *q, void *params, gsl_matrix *J)
{
	const struct fit_nls_data *d = params;
	double a = gsl_vector_get(q, 0), b = gsl_vector_get(q, 1);
	for (size_t i = 0; i < d->n; i++) {
		double du = d->u[i] - a, dv = d->v[i] - b, h = hypot(du, dv);
		/* A point at the centre has no defined radial direction; its distance
         * is stationary to first order in the centre position there. */
		gsl_matrix_set(J, i, 0, h > 0.0 ? -du / h : 0.0);
		gsl_matrix_set(J, i, 1, h > 0.0 ? -dv / h : 0.0);
		gsl_matrix_set(J, i, 2, -1.0);
	}
	return GSL_SUCCESS;
}

/* The results, and the centroid and scale between the caller's points and the fit's. */
struct circle_ctx {
	struct fit_circle *out;
	double xbar, ybar, s, s2;
};

static int circle_scale(void *ctx, const double *x, const double *y, size_t n, double *u, double *v, double *q0)
{
	struct circle_ctx *c = ctx;
	const double xbar = gsl_stats_mean(x, 1, n), ybar = gsl_stats_mean(y, 1, n);
	double s2 = 0.0;
	for (size_t i = 0; i < n; i++)
		s2 += ((x[i] - xbar) * (x[i] - xbar) + (y[i] - ybar) * (y[i] - ybar)) / (double)n;
	const double s = sqrt(s2);
	if (!isfinite(s))
		return FIT_ERANGE;
	if (!(s > 0.0))
		return FIT_EDEGEN;
	double suu = 0.0, suv = 0.0, svv = 0.0, suz = 0.0, svz = 0.0;
	for (size_t i = 0; i < n; i++) {
		u[i] = (x[i] - xbar) / s;
		v[i] = (y[i] - ybar) / s;
		double zi = u[i] * u[i] + v[i] * v[i];
		suu += u[i] * u[i];
		suv += u[i] * v[i];
		svv += v[i] * v[i];
		suz += u[i] * zi;
		svz += v[i] * zi;
	}
	suu /= (double)n;
	suv /= (double)n;
	svv /= (double)n;
	suz /= (double)n;
	svz /= (double)n;
	/* trace(scatter) = 1 here, so det is the product of the eigenvalues
     * relative to the squared trace. */
	const double det = suu * svv - suv * suv;
	if (!(det > CIRCLE_COLLINEAR))
		return FIT_EDEGEN;
	/* Kasa: least squares for u^2 + v^2 = 2 uc u + 2 vc v + (r^2 - uc^2 - vc^2),
     * linear in its coefficients; with centred data the constant equals
     * mean(u^2 + v^2) = 1, so r^2 = 1 + uc^2 + vc^2. */
	const double uc = 0.5 * (svv * suz - suv * svz) / det;
	const double vc = 0.5 * (suu * svz - suv * suz) / det;
	q0[0] = uc;
	q0[1] = vc;
	q0[2] = sqrt(1.0 + uc * uc + vc * vc);
	c->xbar = xbar;
	c->ybar = ybar;
	c->s = s;
	c->s2 = s2;
	return FIT_SUCCESS;
}

static int circle_unscale(void *ctx, size_t n, const gsl_vector *q, const gsl_matrix *cov, double chi2s, int iters)
{
	const struct circle_ctx *c = ctx;
	const size_t p = CIRCLE_NPAR;
	const double s = c->s;
	struct fit_circle *out = c->out;
	/* Residuals and parameters both scale with s. */
	const double var = c->s2 * chi2s / (double)(n - p);
	out->xc = c->xbar + s * gsl_vector_get(q, 0);
	out->yc = c->ybar + s * gsl_vector_get(q, 1);
	out->r = s * fabs(gsl_vector_get(q, 2));
	out->err_xc = sqrt(var * gsl_matrix_get(cov, 0, 0));
	out->err_yc = sqrt(var * gsl_matrix_get(cov, 1, 1));
	out->err_r = sqrt(var * gsl_matrix_get(cov, 2, 2));
	out->rms = s * sqrt(chi2s / (double)n);
	out->n = (int)n;
	out->iterations = iters;
	const double all[] = { out->xc, out->yc, out->r, out->err_xc, out->err_yc, out->err_r, out->rms };
	return fit_all_finite(all, sizeof all / sizeof all[0]) ? FIT_SUCCESS : FIT_ERANGE;
}

int fit_circle(const double *x, const double *y, size_t n, struct fit_circle *out)
{
	if (!x || !y || !out || n < 4 || !fit_all_finite(x, n) || !fit_all_finite(y, n))
		return FIT_EINPUT;
	static const struct fit_nls_model m = { CIRCLE_NPAR, circle_f, circle_df, circle_scale, circle_unscale };
	struct circle_ctx c = { out, 0.0, 0.0, 0.0, 0.0 };
	return fit_nls(&m, x, y, n, &c);
}

/* Statistics: the mean's standard error corrected for correlation by blocking, the
 * solver's own (solver/equilibrium.c), so that the harness judges equilibrium with
 * the numbers the solver ends its runs by. */
int fit_stats(const double *y, size_t n, struct fit_stats *out)
{
	if (!y || !out || n < 2)
		return FIT_EINPUT;
	struct eq_stats s;
	int st = eq_stats(y, n, &s);
	if (st)
		return st == -2 ? FIT_ENOMEM : FIT_EINPUT;
	out->mean = s.mean;
	out->sd = s.sd;
	out->sem = s.sem;
	out->n = s.n;
	out->block = s.block;
	return FIT_SUCCESS;
}
