/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Fitting and summary statistics for the V&V harness, on top of GSL.
 *
 * Every function returns 0 on success or one of the negative FIT_E* codes; none
 * prints or exits.  Functions that call GSL routines able to raise a GSL error
 * switch GSL's abort-on-error handler off for the duration of the call and put
 * the caller's handler back before returning.  The handler is process-global in
 * GSL, so these functions must not run concurrently with other GSL users that
 * rely on the handler (the fits themselves keep no other global state).
 *
 * All reported errors are 1-sigma.  Where the data carry no weights, the noise
 * level is estimated from the residuals, i.e. the covariance is scaled by
 * chi2/dof; every fit therefore needs dof >= 1.
 */
#ifndef FIT_H
#define FIT_H

#include <stddef.h>

enum {
	FIT_SUCCESS = 0,
	FIT_EINPUT = -1,  /* n too small, NULL pointer, non-finite or unsorted data */
	FIT_ENOCONV = -2, /* the nonlinear solver did not converge */
	FIT_EDEGEN = -3,  /* degenerate problem: collinear points, zero variance... */
	FIT_ENOMEM = -4,  /* allocation failed */
	FIT_ERANGE = -5   /* a result is not representable (overflow) */
};

/* Damped sinusoid y(t) = c + A exp(-gamma t) cos(omega t + phi) by nonlinear
 * least squares (gsl_multifit_nlinear, trust region with Levenberg-Marquardt
 * steps, analytic Jacobian).  The start is made internally: omega from the peak
 * of the periodogram of y - mean(y), gamma (>= 0) from the decay of per-period
 * amplitudes, then c, A, phi from a linear least-squares fit at that gamma and
 * omega.  Errors: covariance (J^T J)^-1 scaled by chi2/dof (unweighted data).
 * t must be strictly increasing and span at least one period; n >= 6.
 * On return A >= 0, omega > 0, phi in (-pi, pi]; gamma is not constrained
 * (a growing signal gives gamma < 0).  chi2 = sum of squared residuals,
 * dof = n - 5, iterations = accepted trust-region steps.
 * On any failure *out is unspecified (this holds for all fits below). */
struct fit_damped {
	double c, A, gamma, omega, phi;
	double err_c, err_A, err_gamma, err_omega, err_phi;
	double chi2;
	int dof;
	int iterations;
};
int fit_damped_sinusoid(const double *t, const double *y, size_t n, struct fit_damped *out);

/* Straight line y = slope*x + intercept.  w[i] = 1/sd_i^2 (>= 0, at least two
 * positive); errors then follow from the weights alone and chi2 is the
 * weighted chi-square.  w == NULL: unweighted, n >= 3, chi2 the sum of
 * squared residuals and the errors scaled by chi2/dof.  cov = cov(slope, intercept); dof counts points with
 * positive weight, minus 2. */
struct fit_line {
	double slope, intercept, err_slope, err_intercept, cov, chi2;
	int dof;
};
int fit_line(const double *x, const double *y, const double *w, size_t n, struct fit_line *out);

/* Circle (x - xc)^2 + (y - yc)^2 = r^2 through n >= 4 points: algebraic (Kasa)
 * fit as the start, refined by minimising the geometric distances
 * d_i = |p_i - centre| - r with gsl_multifit_nlinear; usable on short noisy
 * arcs.  rms = sqrt(sum d_i^2 / n); errors from (J^T J)^-1 scaled by
 * chi2/(n - 3); iterations as above. */
struct fit_circle {
	double xc, yc, r, err_xc, err_yc, err_r, rms;
	int n;
	int iterations;
};
int fit_circle(const double *x, const double *y, size_t n, struct fit_circle *out);

/* mean, sample standard deviation (n - 1) and standard error of the mean
 * corrected for autocorrelation by block averaging; block = number of samples
 * per block at the level that was chosen (1: no correlation detected or too
 * few samples to block).  n >= 2. */
struct fit_stats {
	double mean, sd, sem;
	size_t n;
	size_t block;
};
int fit_stats(const double *y, size_t n, struct fit_stats *out);

const char *fit_strerror(int status);

#endif
