/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The one nonlinear least-squares driver of the fits (fit_nls.c), shared by the
 * damped sinusoid (fit_damped.c) and the circle (fit.c).
 *
 * A fit is solved in dimensionless variables (fit.c's note on scaling): the data are
 * scaled into two arrays u, v of n values each (the sinusoid: time and signal; the
 * circle: the two coordinates), the model's residuals and Jacobian are evaluated on
 * them, and the solution is mapped back at the end.  struct fit_nls_model says how;
 * fit_nls runs the rest: the scratch arrays, Levenberg-Marquardt from the start,
 * the covariance, GSL's error handler off for the whole fit.
 */
#ifndef FIT_NLS_H
#define FIT_NLS_H

#include <stddef.h>

#include <gsl/gsl_matrix.h>
#include <gsl/gsl_vector.h>

/* parameters of a model at the most */
#define FIT_NLS_PMAX 8

/* The scaled data, the params of f and df. */
struct fit_nls_data {
	const double *u, *v;
	size_t n;
};

struct fit_nls_model {
	size_t p; /* parameters, at most FIT_NLS_PMAX */
	/* residuals f_i(q) and their Jacobian on the scaled data (gsl_multifit_nlinear_fdf) */
	int (*f)(const gsl_vector *q, void *data, gsl_vector *f);
	int (*df)(const gsl_vector *q, void *data, gsl_matrix *J);
	/* scale the caller's n points (x_i, y_i) into u and v and put the start into q0; a
       FIT_E* code */
	int (*scale)(void *ctx, const double *x, const double *y, size_t n, double *u, double *v, double *q0);
	/* map the solution back: q, cov = (J^T J)^-1 at q (unscaled by chi2), chi2 = |f|^2
       of the scaled problem, iterations accepted; a FIT_E* code */
	int (*unscale)(void *ctx, size_t n, const gsl_vector *q, const gsl_matrix *cov, double chi2, int iterations);
};

/* Fit model m to the n points (x_i, y_i), ctx being the callbacks' (the results and
   the scales between them); 0 or a FIT_E* code. */
int fit_nls(const struct fit_nls_model *m, const double *x, const double *y, size_t n, void *ctx);

/* Whether a[0..n) are all finite. */
int fit_all_finite(const double *a, size_t n);

#endif
