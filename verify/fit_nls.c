/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The nonlinear least-squares driver of the fits (fit_nls.h): Levenberg-Marquardt
 * (GSL multifit_nlinear) in the model's scaled variables.
 *
 * The nonlinear fits are solved in dimensionless variables (time mapped onto
 * [0, 1], data divided by their spread, coordinates centred and scaled) so that
 * every parameter is O(1).  That makes one relative step tolerance meaningful
 * for all parameters, including those whose true value is zero, where GSL's
 * own test |dx_i| <= xtol (|x_i| + xtol) would demand an absolute step of
 * xtol^2.  Results and covariances are mapped back at the end.
 */
#include "fit_nls.h"
#include "fit.h"

#include <float.h>
#include <math.h>
#include <stdlib.h>

#include <gsl/gsl_blas.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_multifit_nlinear.h>

/* Accepted-step tolerance, relative to max(|x_i|, 1) in the scaled variables.
 * The final Levenberg-Marquardt steps converge at least linearly with a small
 * ratio, so the remaining error is well below this. */
#define NLS_XTOL    1e-10
#define NLS_MAXITER 500
/* GSL reports GSL_ENOPROG after 15 consecutive rejected steps, which is what
 * happens once the cost is at rounding level.  It is accepted as convergence
 * only if the Gauss-Newton step from there, (J^T J)^-1 J^T f, is this small. */
#define NLS_STALL_TOL 1e-6
/* Columns of J whose pivot in the QRPT factorisation falls below this fraction
 * of the largest one are treated as linearly dependent: degenerate fit. */
#define NLS_RANK_EPS (64.0 * DBL_EPSILON)

int fit_all_finite(const double *a, size_t n)
{
	for (size_t i = 0; i < n; i++)
		if (!isfinite(a[i]))
			return 0;
	return 1;
}

/* Levenberg-Marquardt on fdf from x (overwritten with the solution).
 * cov receives (J^T J)^-1 at the solution, unscaled; chi2 = |f|^2. */
static int nls_solve(gsl_multifit_nlinear_fdf *fdf, gsl_vector *x, gsl_matrix *cov, double *chi2, int *iterations)
{
	const size_t p = fdf->p;
	int rc = FIT_SUCCESS;
	gsl_multifit_nlinear_parameters par = gsl_multifit_nlinear_default_parameters();
	par.trs = gsl_multifit_nlinear_trs_lm;

	gsl_multifit_nlinear_workspace *w = gsl_multifit_nlinear_alloc(gsl_multifit_nlinear_trust, &par, fdf->n, p);
	gsl_vector *xold = gsl_vector_alloc(p);
	gsl_vector *step = gsl_vector_alloc(p);
	if (!w || !xold || !step) {
		rc = FIT_ENOMEM;
		goto done;
	}
	if (gsl_multifit_nlinear_init(x, fdf, w)) {
		rc = FIT_ENOCONV;
		goto done;
	}

	int converged = 0, stalled = 0;
	for (int it = 0; it < NLS_MAXITER && !converged && !stalled; it++) {
		gsl_vector_memcpy(xold, gsl_multifit_nlinear_position(w));
		int s = gsl_multifit_nlinear_iterate(w);
		if (s == GSL_ENOPROG) {
			stalled = 1;
		} else if (s != GSL_SUCCESS) {
			rc = FIT_ENOCONV;
			goto done;
		} else {
			const gsl_vector *xn = gsl_multifit_nlinear_position(w);
			double worst = 0.0;
			for (size_t i = 0; i < p; i++) {
				double xi = gsl_vector_get(xn, i);
				double d = fabs(xi - gsl_vector_get(xold, i)) / fmax(fabs(xi), 1.0);
				worst = fmax(worst, d);
			}
			if (!isfinite(worst)) {
				rc = FIT_ENOCONV;
				goto done;
			}
			converged = worst <= NLS_XTOL;
		}
	}

	const gsl_matrix *J = gsl_multifit_nlinear_jac(w);
	const gsl_vector *f = gsl_multifit_nlinear_residual(w);
	gsl_vector_memcpy(x, gsl_multifit_nlinear_position(w));
	if (gsl_multifit_nlinear_covar(J, NLS_RANK_EPS, cov)) {
		rc = FIT_EDEGEN;
		goto done;
	}
	for (size_t i = 0; i < p; i++) {
		double d = gsl_matrix_get(cov, i, i);
		if (!(d > 0.0) || !isfinite(d)) {
			rc = FIT_EDEGEN;
			goto done;
		}
	}
	if (stalled && !converged) {
		gsl_vector *g = xold;
		gsl_blas_dgemv(CblasTrans, 1.0, J, f, 0.0, g);
		gsl_blas_dsymv(CblasUpper, 1.0, cov, g, 0.0, step);
		converged = 1;
		for (size_t i = 0; i < p; i++)
			if (!(fabs(gsl_vector_get(step, i)) <= NLS_STALL_TOL * fmax(fabs(gsl_vector_get(x, i)), 1.0)))
				converged = 0;
	}
	if (!converged) {
		rc = FIT_ENOCONV;
		goto done;
	}
	gsl_blas_ddot(f, f, chi2);
	*iterations = (int)gsl_multifit_nlinear_niter(w);

done:
	gsl_vector_free(step);
	gsl_vector_free(xold);
	if (w)
		gsl_multifit_nlinear_free(w);
	return rc;
}


static int nls_run(const struct fit_nls_model *m, const double *x, const double *y, size_t n, void *ctx)
{
	const size_t p = m->p;
	int rc;
	double *u = malloc(2 * n * sizeof *u);
	gsl_vector *q = gsl_vector_alloc(p);
	gsl_matrix *cov = gsl_matrix_alloc(p, p);
	if (p > FIT_NLS_PMAX || !u || !q || !cov) {
		rc = p > FIT_NLS_PMAX ? FIT_EINPUT : FIT_ENOMEM;
		goto done;
	}
	double *v = u + n, q0[FIT_NLS_PMAX];
	rc = m->scale(ctx, x, y, n, u, v, q0);
	if (rc)
		goto done;
	for (size_t i = 0; i < p; i++)
		gsl_vector_set(q, i, q0[i]);

	struct fit_nls_data d = { u, v, n };
	gsl_multifit_nlinear_fdf fdf = { 0 };
	fdf.f = m->f;
	fdf.df = m->df;
	fdf.n = n;
	fdf.p = p;
	fdf.params = &d;
	double chi2 = 0.0;
	int iters = 0;
	rc = nls_solve(&fdf, q, cov, &chi2, &iters);
	if (!rc)
		rc = m->unscale(ctx, n, q, cov, chi2, iters);

done:
	gsl_matrix_free(cov);
	gsl_vector_free(q);
	free(u);
	return rc;
}

int fit_nls(const struct fit_nls_model *m, const double *x, const double *y, size_t n, void *ctx)
{
	gsl_error_handler_t *prev = gsl_set_error_handler_off();
	int rc = nls_run(m, x, y, n, ctx);
	gsl_set_error_handler(prev);
	return rc;
}
