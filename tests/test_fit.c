/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Unit tests for verify/fit.c, fit_damped.c and fit_nls.c on synthetic data with
 * known answers.
 *
 * Tolerances follow from the noise and the number of points:
 *  - a fitted parameter must lie within K_SIGMA of its own reported 1-sigma
 *    error (Gaussian noise, fixed seeds: a 4-sigma excursion has probability
 *    6e-5, so a failure means a wrong estimate, not bad luck);
 *  - a reported error, which is sigma_hat sqrt(diag (J^T J)^-1), is compared
 *    with the exact sigma sqrt(diag (J^T J)^-1) at the true parameters; the
 *    residual estimate sigma_hat from dof degrees of freedom has relative
 *    standard deviation 1/sqrt(2 dof), and K_SIGMA of those is allowed;
 *  - noiseless data are held to rounding-level bounds.
 */
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <stdlib.h>
#include <cmocka.h>

#include <gsl/gsl_blas.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_linalg.h>
#include <gsl/gsl_math.h>
#include <gsl/gsl_matrix.h>
#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>

#include "fit.h"

#define K_SIGMA 4.0

#define assert_close(got, want, tol)                                                                  \
	do {                                                                                          \
		double got_ = (got), want_ = (want), tol_ = (tol);                                    \
		if (!(fabs(got_ - want_) <= tol_)) {                                                  \
			print_error("%s = %.17g, expected %.17g +- %.3g\n", #got, got_, want_, tol_); \
			fail();                                                                       \
		}                                                                                     \
	} while (0)

static gsl_rng *new_rng(unsigned long seed)
{
	gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
	assert_non_null(r);
	gsl_rng_set(r, seed);
	return r;
}

/* sigma^2 (J^T J)^-1: the covariance of a least-squares fit with noise sd
 * sigma, to first order (exact for the linearised model). */
static void expected_cov(const gsl_matrix *J, double sigma, gsl_matrix *cov)
{
	gsl_blas_dgemm(CblasTrans, CblasNoTrans, 1.0, J, J, 0.0, cov);
	assert_int_equal(gsl_linalg_cholesky_decomp1(cov), GSL_SUCCESS);
	assert_int_equal(gsl_linalg_cholesky_invert(cov), GSL_SUCCESS);
	gsl_matrix_scale(cov, sigma * sigma);
}

/* ------------------------------------------------------------------------ */
/* Damped sinusoid y = c + A exp(-gamma t) cos(omega t + phi). */

struct damped_truth {
	double c, A, gamma, omega, phi;
};

static const struct damped_truth REF = { 0.6, 0.05, 0.3, 2.0 * M_PI / 2.0, 0.4 };
enum { NDAMP = 1000 };

static double damped_model(const struct damped_truth *p, double t)
{
	return p->c + p->A * exp(-p->gamma * t) * cos(p->omega * t + p->phi);
}

static void test_damped_noisy(void **state)
{
	(void)state;
	const double sigma = 1e-3;
	static double t[NDAMP], y[NDAMP];
	gsl_rng *r = new_rng(20240601);
	for (size_t i = 0; i < NDAMP; i++) {
		t[i] = 10.0 * (double)i / (NDAMP - 1);
		y[i] = damped_model(&REF, t[i]) + gsl_ran_gaussian(r, sigma);
	}
	gsl_rng_free(r);

	struct fit_damped f;
	assert_int_equal(fit_damped_sinusoid(t, y, NDAMP, &f), FIT_SUCCESS);
	assert_int_equal(f.dof, NDAMP - 5);
	assert_true(f.iterations > 0);

	gsl_matrix *J = gsl_matrix_alloc(NDAMP, 5), *cov = gsl_matrix_alloc(5, 5);
	for (size_t i = 0; i < NDAMP; i++) {
		double e = exp(-REF.gamma * t[i]), th = REF.omega * t[i] + REF.phi;
		gsl_matrix_set(J, i, 0, 1.0);
		gsl_matrix_set(J, i, 1, e * cos(th));
		gsl_matrix_set(J, i, 2, -t[i] * REF.A * e * cos(th));
		gsl_matrix_set(J, i, 3, -t[i] * REF.A * e * sin(th));
		gsl_matrix_set(J, i, 4, -REF.A * e * sin(th));
	}
	expected_cov(J, sigma, cov);

	const double got[5] = { f.c, f.A, f.gamma, f.omega, f.phi };
	const double err[5] = { f.err_c, f.err_A, f.err_gamma, f.err_omega, f.err_phi };
	const double want[5] = { REF.c, REF.A, REF.gamma, REF.omega, REF.phi };
	/* sigma_hat from 995 dof: relative sd 1/sqrt(2 dof) = 2.2 %.  J at the
     * fitted rather than the true parameters shifts the errors by
     * O(err/param) < 1 %, inside the 9 % allowed. */
	const double err_tol = K_SIGMA / sqrt(2.0 * f.dof);
	for (size_t k = 0; k < 5; k++) {
		assert_close(got[k], want[k], K_SIGMA * err[k]);
		assert_close(err[k] / sqrt(gsl_matrix_get(cov, k, k)), 1.0, err_tol);
	}
	/* E[chi2] = dof sigma^2 with relative sd sqrt(2/dof). */
	assert_close(f.chi2 / (f.dof * sigma * sigma), 1.0, K_SIGMA * sqrt(2.0 / f.dof));

	gsl_matrix_free(cov);
	gsl_matrix_free(J);
}

/* Exact data: the step test stops at a scaled step of 1e-10 and LM converges
 * quadratically on a zero-residual problem, so only rounding is left:
 * ~1e-16 times the condition number of J (~1e3 here), far below 1e-8.
 * Residuals are rounding in evaluating exp/cos: |f_i| < 1e-14, chi2 < n 1e-28. */
#define EXACT_TOL 1e-8

static void test_damped_noiseless(void **state)
{
	(void)state;
	static double t[NDAMP], y[NDAMP];
	for (size_t i = 0; i < NDAMP; i++) {
		t[i] = 10.0 * (double)i / (NDAMP - 1);
		y[i] = damped_model(&REF, t[i]);
	}
	struct fit_damped f;
	assert_int_equal(fit_damped_sinusoid(t, y, NDAMP, &f), FIT_SUCCESS);
	assert_close(f.c, REF.c, EXACT_TOL);
	assert_close(f.A, REF.A, EXACT_TOL);
	assert_close(f.gamma, REF.gamma, EXACT_TOL);
	assert_close(f.omega, REF.omega, EXACT_TOL);
	assert_close(f.phi, REF.phi, EXACT_TOL);
	assert_true(f.chi2 < NDAMP * 1e-28);
	assert_true(f.err_omega < EXACT_TOL && f.err_gamma < EXACT_TOL);
}

/* Origin far from t = 0 and a negative amplitude: A is defined at t = 0, so
 * A = -0.05 e^6 gives a 0.05 signal on t in [20, 30]; the fit must report
 * the equivalent A > 0, phi + pi (wrapped into (-pi, pi]).  A is large here,
 * so it is compared relatively. */
static void test_damped_shifted_origin(void **state)
{
	(void)state;
	const double t0 = 20.0;
	struct damped_truth p = REF;
	p.A = -REF.A * exp(REF.gamma * t0);
	static double t[NDAMP], y[NDAMP];
	for (size_t i = 0; i < NDAMP; i++) {
		t[i] = t0 + 10.0 * (double)i / (NDAMP - 1);
		y[i] = damped_model(&p, t[i]);
	}
	struct fit_damped f;
	assert_int_equal(fit_damped_sinusoid(t, y, NDAMP, &f), FIT_SUCCESS);
	assert_close(f.A / -p.A, 1.0, EXACT_TOL);
	assert_close(f.c, p.c, EXACT_TOL);
	assert_close(f.gamma, p.gamma, EXACT_TOL);
	assert_close(f.omega, p.omega, EXACT_TOL);
	assert_true(f.phi > -M_PI && f.phi <= M_PI);
	assert_close(remainder(f.phi - (p.phi + M_PI), 2.0 * M_PI), 0.0, EXACT_TOL);
}

/* ------------------------------------------------------------------------ */
/* Straight lines. */

enum { NLINE = 200 };

/* Exact data on irregular abscissae: centred sums make the solution accurate
 * to a few ulps of the largest |y|, times (range/spread of x)^2 ~ 10, hence
 * 1e-12 of that scale; the errors come from a rounding-level chi2 and must
 * vanish to the same level. */
static void test_line_exact(void **state)
{
	(void)state;
	const double m = 2.5, b = -1.2, tol = 1e-12;
	double x[NLINE], y[NLINE], w[NLINE];
	for (size_t i = 0; i < NLINE; i++) {
		x[i] = 0.01 * (double)(i * i);
		y[i] = m * x[i] + b;
		w[i] = 1.0 + (double)(i % 7);
	}
	const double yscale = fabs(m) * x[NLINE - 1] + fabs(b);
	struct fit_line f;
	assert_int_equal(fit_line(x, y, NULL, NLINE, &f), FIT_SUCCESS);
	assert_close(f.slope, m, tol * fabs(m));
	assert_close(f.intercept, b, tol * yscale);
	assert_int_equal(f.dof, NLINE - 2);
	assert_true(f.err_slope < tol * fabs(m) && f.err_intercept < tol * yscale);

	assert_int_equal(fit_line(x, y, w, NLINE, &f), FIT_SUCCESS);
	assert_close(f.slope, m, tol * fabs(m));
	assert_close(f.intercept, b, tol * yscale);
	assert_true(f.chi2 < tol);
}

/* Heteroscedastic noise sd_i, w_i = 1/sd_i^2.  With weights the covariance
 * is a function of w and x only: with S = sum w, Sx = sum w x,
 * Sxx = sum w x^2, D = S Sxx - Sx^2,
 *   var(slope) = S/D, var(intercept) = Sxx/D, cov = -Sx/D,
 * which must be reproduced to rounding (1e-10 relative, D loses ~3 digits to
 * cancellation).  chi2 ~ chi-square(dof): mean dof, sd sqrt(2 dof). */
static void test_line_weighted(void **state)
{
	(void)state;
	const double m = -0.7, b = 3.0;
	double x[NLINE], y[NLINE], w[NLINE];
	gsl_rng *r = new_rng(77);
	double S = 0.0, Sx = 0.0, Sxx = 0.0;
	for (size_t i = 0; i < NLINE; i++) {
		x[i] = 10.0 * (double)i / NLINE;
		double sd = 0.05 * (1.0 + x[i]);
		y[i] = m * x[i] + b + gsl_ran_gaussian(r, sd);
		w[i] = 1.0 / (sd * sd);
		S += w[i];
		Sx += w[i] * x[i];
		Sxx += w[i] * x[i] * x[i];
	}
	gsl_rng_free(r);
	const double D = S * Sxx - Sx * Sx, rel = 1e-10;

	struct fit_line f;
	assert_int_equal(fit_line(x, y, w, NLINE, &f), FIT_SUCCESS);
	assert_int_equal(f.dof, NLINE - 2);
	assert_close(f.err_slope, sqrt(S / D), rel * sqrt(S / D));
	assert_close(f.err_intercept, sqrt(Sxx / D), rel * sqrt(Sxx / D));
	assert_close(f.cov, -Sx / D, rel * Sx / D);
	assert_close(f.slope, m, K_SIGMA * f.err_slope);
	assert_close(f.intercept, b, K_SIGMA * f.err_intercept);
	assert_close(f.chi2, f.dof, K_SIGMA * sqrt(2.0 * f.dof));
}

/* Unweighted noisy line: the errors are scaled by chi2/dof, so err_slope
 * must match sigma / sqrt(sum (x - xbar)^2) to within the relative sd
 * 1/sqrt(2 dof) of the residual estimate of sigma. */
static void test_line_unweighted_noise(void **state)
{
	(void)state;
	const double m = 1.5, b = 0.25, sigma = 0.1;
	double x[NLINE], y[NLINE];
	gsl_rng *r = new_rng(4242);
	double xbar = 0.0, sxx = 0.0;
	for (size_t i = 0; i < NLINE; i++) {
		x[i] = -1.0 + 2.0 * (double)i / (NLINE - 1);
		y[i] = m * x[i] + b + gsl_ran_gaussian(r, sigma);
		xbar += x[i] / NLINE;
	}
	gsl_rng_free(r);
	for (size_t i = 0; i < NLINE; i++)
		sxx += (x[i] - xbar) * (x[i] - xbar);

	struct fit_line f;
	assert_int_equal(fit_line(x, y, NULL, NLINE, &f), FIT_SUCCESS);
	const double want = sigma / sqrt(sxx);
	assert_close(f.err_slope / want, 1.0, K_SIGMA / sqrt(2.0 * f.dof));
	assert_close(f.err_intercept / (sigma / sqrt((double)NLINE)), 1.0, K_SIGMA / sqrt(2.0 * f.dof));
	assert_close(f.slope, m, K_SIGMA * f.err_slope);
	assert_close(f.intercept, b, K_SIGMA * f.err_intercept);
}

static void test_line_degenerate(void **state)
{
	(void)state;
	double x[5] = { 2, 2, 2, 2, 2 }, y[5] = { 1, 2, 3, 4, 5 }, w[5] = { 1, 0, 0, 0, 0 };
	struct fit_line f;
	assert_int_equal(fit_line(x, y, NULL, 5, &f), FIT_EDEGEN);
	double x2[5] = { 1, 2, 3, 4, 5 };
	/* One positive weight leaves one point: too few, not degenerate. */
	assert_int_equal(fit_line(x2, y, w, 5, &f), FIT_EINPUT);
	w[1] = -1.0;
	assert_int_equal(fit_line(x2, y, w, 5, &f), FIT_EINPUT);
}

/* ------------------------------------------------------------------------ */
/* Circles.  Geometric residuals d_i = |p_i - c| - r have Jacobian rows
 * (-cos th_i, -sin th_i, -1) at the true circle; isotropic noise sigma on x
 * and y gives radial noise sigma to first order (the tangential part changes
 * d_i only at O(sigma^2/r)). */

static void circle_expected_cov(const double *th, size_t n, double sigma, gsl_matrix *cov)
{
	gsl_matrix *J = gsl_matrix_alloc(n, 3);
	for (size_t i = 0; i < n; i++) {
		gsl_matrix_set(J, i, 0, -cos(th[i]));
		gsl_matrix_set(J, i, 1, -sin(th[i]));
		gsl_matrix_set(J, i, 2, -1.0);
	}
	expected_cov(J, sigma, cov);
	gsl_matrix_free(J);
}

static void check_noisy_circle(const double *th, size_t n, double xc, double yc, double r, double sigma,
			       unsigned long seed)
{
	double *x = malloc(n * sizeof *x), *y = malloc(n * sizeof *y);
	assert_non_null(x);
	assert_non_null(y);
	gsl_rng *g = new_rng(seed);
	for (size_t i = 0; i < n; i++) {
		x[i] = xc + r * cos(th[i]) + gsl_ran_gaussian(g, sigma);
		y[i] = yc + r * sin(th[i]) + gsl_ran_gaussian(g, sigma);
	}
	gsl_rng_free(g);

	struct fit_circle f;
	assert_int_equal(fit_circle(x, y, n, &f), FIT_SUCCESS);
	assert_int_equal(f.n, (int)n);
	gsl_matrix *cov = gsl_matrix_alloc(3, 3);
	circle_expected_cov(th, n, sigma, cov);
	const double dof = (double)n - 3.0;
	const double got[3] = { f.xc, f.yc, f.r }, want[3] = { xc, yc, r };
	const double err[3] = { f.err_xc, f.err_yc, f.err_r };
	for (size_t k = 0; k < 3; k++) {
		assert_close(got[k], want[k], K_SIGMA * err[k]);
		assert_close(err[k] / sqrt(gsl_matrix_get(cov, k, k)), 1.0, K_SIGMA / sqrt(2.0 * dof));
	}
	/* n rms^2 = chi2 ~ sigma^2 chi-square(n - 3). */
	assert_close(n * f.rms * f.rms / (dof * sigma * sigma), 1.0, K_SIGMA * sqrt(2.0 / dof));
	gsl_matrix_free(cov);
	free(x);
	free(y);
}

/* 60-degree arc: the centre is poorly constrained along the arc's bisector
 * (errors ~ 20x those of a full circle), and the algebraic start is biased
 * towards a smaller radius; the refined fit must still be unbiased within
 * its errors, and those must match the linearised covariance. */
static void test_circle_arc(void **state)
{
	(void)state;
	enum { N = 400 };
	double th[N];
	const double a0 = 20.0 * M_PI / 180.0, span = 60.0 * M_PI / 180.0;
	for (size_t i = 0; i < N; i++)
		th[i] = a0 + span * (double)i / (N - 1);
	check_noisy_circle(th, N, 1.5, -0.5, 2.0, 0.01, 99);
}

/* Full circle: exact points (irregular angles) must be reproduced to
 * rounding, 1e-12 relative to r; noisy equally spaced points have
 * J^T J = diag(n/2, n/2, n), i.e. err_xc = sigma sqrt(2/n), err_r = sigma/sqrt(n),
 * checked through check_noisy_circle. */
static void test_circle_full(void **state)
{
	(void)state;
	enum { NEXACT = 13, NNOISY = 360 };
	const double xc = -3.0, yc = 7.0, r = 0.5, tol = 1e-12 * r;
	double x[NEXACT], y[NEXACT];
	for (size_t i = 0; i < NEXACT; i++) {
		double th = 2.0 * M_PI * ((double)i + 0.3 * sin(1.7 * (double)i)) / NEXACT;
		x[i] = xc + r * cos(th);
		y[i] = yc + r * sin(th);
	}
	struct fit_circle f;
	assert_int_equal(fit_circle(x, y, NEXACT, &f), FIT_SUCCESS);
	assert_close(f.xc, xc, tol);
	assert_close(f.yc, yc, tol);
	assert_close(f.r, r, tol);
	assert_true(f.rms < tol);

	double th[NNOISY];
	for (size_t i = 0; i < NNOISY; i++)
		th[i] = 2.0 * M_PI * (double)i / NNOISY;
	check_noisy_circle(th, NNOISY, xc, yc, r, 0.02, 5);
}

static void test_circle_degenerate(void **state)
{
	(void)state;
	double x[5] = { 0, 1, 2, 3, 4 }, y[5] = { 1, 3, 5, 7, 9 };
	struct fit_circle f;
	assert_int_equal(fit_circle(x, y, 5, &f), FIT_EDEGEN);
	double same[5] = { 1, 1, 1, 1, 1 };
	assert_int_equal(fit_circle(same, same, 5, &f), FIT_EDEGEN);
}

/* ------------------------------------------------------------------------ */
/* Summary statistics. */

enum { NSTAT = 1 << 16 };

/* Relative sd of a blocking estimate of the sem from nb blocks
 * (Flyvbjerg & Petersen 1989, Gaussian block means): 1/sqrt(2 (nb - 1)). */
static double blocking_rel_sd(const struct fit_stats *s)
{
	double nb = floor((double)s->n / (double)s->block);
	return 1.0 / sqrt(2.0 * (nb - 1.0));
}

/* iid Gaussian: sem must equal sd/sqrt(n) within the blocking estimate's own
 * scatter; mean within 4 sem, sd within 4 sd/sqrt(2n). */
static void test_stats_iid(void **state)
{
	(void)state;
	const double mu = 3.0, sigma = 2.0;
	static double y[NSTAT];
	gsl_rng *r = new_rng(31337);
	for (size_t i = 0; i < NSTAT; i++)
		y[i] = mu + gsl_ran_gaussian(r, sigma);
	gsl_rng_free(r);

	struct fit_stats s;
	assert_int_equal(fit_stats(y, NSTAT, &s), FIT_SUCCESS);
	assert_int_equal(s.n, NSTAT);
	const double sem_iid = sigma / sqrt((double)NSTAT);
	assert_close(s.mean, mu, K_SIGMA * sem_iid);
	assert_close(s.sd, sigma, K_SIGMA * sigma / sqrt(2.0 * NSTAT));
	assert_close(s.sem / (s.sd / sqrt((double)NSTAT)), 1.0, K_SIGMA * blocking_rel_sd(&s));
}

/* AR(1) x_i = phi x_{i-1} + e_i, var(e) = 1: marginal variance 1/(1 - phi^2)
 * and var(mean) -> var/n (1 + phi)/(1 - phi), 19x the iid value for
 * phi = 0.9.  A block of B samples still misses the fraction
 * 2 phi (1 - phi^B) / (B (1 - phi^2)) of it, so the blocking estimate is
 * compared with that expectation at the block size it chose. */
static void test_stats_ar1(void **state)
{
	(void)state;
	const double phi = 0.9;
	static double y[NSTAT];
	gsl_rng *r = new_rng(8675309);
	const double sd_marg = 1.0 / sqrt(1.0 - phi * phi);
	y[0] = gsl_ran_gaussian(r, sd_marg);
	for (size_t i = 1; i < NSTAT; i++)
		y[i] = phi * y[i - 1] + gsl_ran_gaussian(r, 1.0);
	gsl_rng_free(r);

	struct fit_stats s;
	assert_int_equal(fit_stats(y, NSTAT, &s), FIT_SUCCESS);
	const double naive = s.sd / sqrt((double)NSTAT);
	const double inefficiency = (1.0 + phi) / (1.0 - phi);
	const double B = (double)s.block;
	const double missing = 2.0 * phi * (1.0 - pow(phi, B)) / (B * (1.0 - phi * phi));
	const double want = sd_marg / sqrt((double)NSTAT) * sqrt(inefficiency * (1.0 - missing));
	/* "Markedly larger": the true ratio is sqrt(19) = 4.4; demand 3. */
	assert_true(s.sem > 3.0 * naive);
	assert_close(s.sem / want, 1.0, K_SIGMA * blocking_rel_sd(&s));
}

static void test_stats_small_and_constant(void **state)
{
	(void)state;
	const double c[4] = { 1.25, 1.25, 1.25, 1.25 }, two[2] = { 1.0, 3.0 };
	struct fit_stats s;
	assert_int_equal(fit_stats(c, 4, &s), FIT_SUCCESS);
	assert_true(s.mean == 1.25 && s.sd == 0.0 && s.sem == 0.0);
	/* n = 2: mean 2, sd sqrt(2), sem = sd/sqrt(2) = 1 exactly (no blocking). */
	assert_int_equal(fit_stats(two, 2, &s), FIT_SUCCESS);
	assert_close(s.mean, 2.0, 1e-15);
	assert_close(s.sd, sqrt(2.0), 1e-15);
	assert_close(s.sem, 1.0, 1e-15);
}

/* ------------------------------------------------------------------------ */
/* Bad input and error reporting. */

static void test_bad_input(void **state)
{
	(void)state;
	double t[8] = { 0, 1, 2, 3, 4, 5, 6, 7 }, y[8] = { 0, 1, 0, -1, 0, 1, 0, -1 };
	struct fit_damped fd;
	struct fit_line fl;
	struct fit_circle fc;
	struct fit_stats fs;

	assert_int_equal(fit_damped_sinusoid(t, y, 3, &fd), FIT_EINPUT);
	assert_int_equal(fit_damped_sinusoid(NULL, y, 8, &fd), FIT_EINPUT);
	assert_int_equal(fit_damped_sinusoid(t, y, 8, NULL), FIT_EINPUT);
	assert_int_equal(fit_line(t, y, NULL, 2, &fl), FIT_EINPUT);
	assert_int_equal(fit_line(t, NULL, NULL, 8, &fl), FIT_EINPUT);
	assert_int_equal(fit_circle(t, y, 3, &fc), FIT_EINPUT);
	assert_int_equal(fit_stats(y, 1, &fs), FIT_EINPUT);
	assert_int_equal(fit_stats(NULL, 8, &fs), FIT_EINPUT);

	y[5] = NAN;
	assert_int_equal(fit_damped_sinusoid(t, y, 8, &fd), FIT_EINPUT);
	assert_int_equal(fit_line(t, y, NULL, 8, &fl), FIT_EINPUT);
	assert_int_equal(fit_circle(t, y, 8, &fc), FIT_EINPUT);
	assert_int_equal(fit_stats(y, 8, &fs), FIT_EINPUT);
	y[5] = INFINITY;
	assert_int_equal(fit_stats(y, 8, &fs), FIT_EINPUT);
	y[5] = 1.0;

	t[4] = t[3];
	assert_int_equal(fit_damped_sinusoid(t, y, 8, &fd), FIT_EINPUT);
	t[4] = 4.0;
	const double flat[8] = { 2, 2, 2, 2, 2, 2, 2, 2 };
	assert_int_equal(fit_damped_sinusoid(t, flat, 8, &fd), FIT_EDEGEN);

	const int codes[] = { FIT_SUCCESS, FIT_EINPUT, FIT_ENOCONV, FIT_EDEGEN, FIT_ENOMEM, FIT_ERANGE };
	const char *unknown = fit_strerror(12345);
	assert_non_null(unknown);
	for (size_t i = 0; i < sizeof codes / sizeof codes[0]; i++) {
		assert_non_null(fit_strerror(codes[i]));
		assert_true(fit_strerror(codes[i])[0] != '\0');
		assert_string_not_equal(fit_strerror(codes[i]), unknown);
	}
}

/* The caller's GSL error handler must be back in place after every call,
 * successful or not, and must not have been invoked. */
static int handler_calls;
static void counting_handler(const char *reason, const char *file, int line, int gsl_errno)
{
	(void)reason;
	(void)file;
	(void)line;
	(void)gsl_errno;
	handler_calls++;
}

static void test_error_handler_restored(void **state)
{
	(void)state;
	gsl_error_handler_t *orig = gsl_set_error_handler(counting_handler);
	double t[NDAMP], y[NDAMP];
	for (size_t i = 0; i < NDAMP; i++) {
		t[i] = 10.0 * (double)i / (NDAMP - 1);
		y[i] = damped_model(&REF, t[i]);
	}
	struct fit_damped fd;
	struct fit_circle fc;
	struct fit_line fl;
	handler_calls = 0;
	assert_int_equal(fit_damped_sinusoid(t, y, NDAMP, &fd), FIT_SUCCESS);
	assert_ptr_equal(gsl_set_error_handler(counting_handler), counting_handler);
	double cx[6], cy[6];
	for (size_t i = 0; i < 6; i++) {
		cx[i] = cos((double)i);
		cy[i] = sin((double)i);
	}
	assert_int_equal(fit_circle(cx, cy, 6, &fc), FIT_SUCCESS);
	assert_ptr_equal(gsl_set_error_handler(counting_handler), counting_handler);
	double lx[4] = { 0, 1, 2, 3 }, ly[4] = { 0, 2, 4, 6 };
	assert_int_equal(fit_circle(lx, ly, 4, &fc), FIT_EDEGEN);
	assert_ptr_equal(gsl_set_error_handler(counting_handler), counting_handler);
	assert_int_equal(fit_line(lx, ly, NULL, 4, &fl), FIT_SUCCESS);
	assert_ptr_equal(gsl_set_error_handler(orig), counting_handler);
	assert_int_equal(handler_calls, 0);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_damped_noisy),
		cmocka_unit_test(test_damped_noiseless),
		cmocka_unit_test(test_damped_shifted_origin),
		cmocka_unit_test(test_line_exact),
		cmocka_unit_test(test_line_weighted),
		cmocka_unit_test(test_line_unweighted_noise),
		cmocka_unit_test(test_line_degenerate),
		cmocka_unit_test(test_circle_arc),
		cmocka_unit_test(test_circle_full),
		cmocka_unit_test(test_circle_degenerate),
		cmocka_unit_test(test_stats_iid),
		cmocka_unit_test(test_stats_ar1),
		cmocka_unit_test(test_stats_small_and_constant),
		cmocka_unit_test(test_bad_input),
		cmocka_unit_test(test_error_handler_restored),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
