/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The damped-sinusoid fit of fit.h: the start from the periodogram and the
 * envelope, then Levenberg-Marquardt through fit_nls (fit_nls.h).
 *
 * Internally z = (y - ybar)/ys against tau = (t - t0)/T:
 *   z(tau) = c' + A' exp(-g tau) cos(w tau + phi')
 * with g = gamma T, w = omega T, c = ybar + ys c', A = ys A' exp(gamma t0),
 * phi = phi' - omega t0.
 */
#include "fit.h"
#include "fit_nls.h"

#include <math.h>
#include <stdlib.h>

#include <gsl/gsl_errno.h>
#include <gsl/gsl_fit.h>
#include <gsl/gsl_linalg.h>
#include <gsl/gsl_math.h>
#include <gsl/gsl_statistics_double.h>

/* Periodogram grid: 4 points per Fourier resolution element 2 pi / span, so
 * the true peak is never more than 1/8 of a resolution element from a grid
 * point; capped to keep the O(n K) cost bounded for long records. */
#define PGRAM_OVERSAMPLE 4.0
#define PGRAM_KMAX       8192
/* Golden-section refinement of the peak to this fraction of the grid step. */
#define PGRAM_REFINE 1e-6

/* c', A', g, w, phi' */
#define DAMPED_NPAR 5

/* Symmetric positive-definite 3x3 system M x = r (row-major M). */
static int solve3(double M[9], double r[3], double x[3])
{
	gsl_matrix_view mv = gsl_matrix_view_array(M, 3, 3);
	gsl_vector_view rv = gsl_vector_view_array(r, 3);
	gsl_vector_view xv = gsl_vector_view_array(x, 3);
	if (gsl_linalg_cholesky_decomp1(&mv.matrix))
		return FIT_EDEGEN;
	if (gsl_linalg_cholesky_solve(&mv.matrix, &rv.vector, &xv.vector))
		return FIT_EDEGEN;
	return fit_all_finite(x, 3) ? FIT_SUCCESS : FIT_EDEGEN;
}

static void accumulate3(double M[9], double r[3], const double b[3], double z)
{
	for (int j = 0; j < 3; j++) {
		r[j] += b[j] * z;
		for (int k = 0; k < 3; k++)
			M[3 * j + k] += b[j] * b[k];
	}
}

static int damped_f(const gsl_vector *q, void *params, gsl_vector *f)
{
	const struct fit_nls_data *d = params;
	double c = gsl_vector_get(q, 0), A = gsl_vector_get(q, 1);
	double g = gsl_vector_get(q, 2), w = gsl_vector_get(q, 3), ph = gsl_vector_get(q, 4);
	for (size_t i = 0; i < d->n; i++) {
		double tau = d->u[i];
		gsl_vector_set(f, i, c + A * exp(-g * tau) * cos(w * tau + ph) - d->v[i]);
	}
	return GSL_SUCCESS;
}

static int damped_df(const gsl_vector *q, void *params, gsl_matrix *J)
{
	const struct fit_nls_data *d = params;
	double A = gsl_vector_get(q, 1);
	double g = gsl_vector_get(q, 2), w = gsl_vector_get(q, 3), ph = gsl_vector_get(q, 4);
	for (size_t i = 0; i < d->n; i++) {
		double tau = d->u[i];
		double e = exp(-g * tau), th = w * tau + ph;
		double ec = e * cos(th), es = e * sin(th);
		gsl_matrix_set(J, i, 0, 1.0);
		gsl_matrix_set(J, i, 1, ec);
		gsl_matrix_set(J, i, 2, -tau * A * ec);
		gsl_matrix_set(J, i, 3, -tau * A * es);
		gsl_matrix_set(J, i, 4, -A * es);
	}
	return GSL_SUCCESS;
}

/* Schuster periodogram |sum z e^{-i w tau}|^2 (z has zero mean). */
static double pgram_power(const double *tau, const double *z, size_t n, double w)
{
	double re = 0.0, im = 0.0;
	for (size_t i = 0; i < n; i++) {
		re += z[i] * cos(w * tau[i]);
		im += z[i] * sin(w * tau[i]);
	}
	return re * re + im * im;
}

/* Angular frequency (per unit tau) of the periodogram peak between one cycle
 * per record and the Nyquist frequency of the mean spacing.  The grid is
 * evaluated with a rotation recurrence in w for each sample, so the cost is
 * O(n K) multiply-adds and no trigonometric calls in the inner loop. */
static int guess_frequency(const double *tau, const double *z, size_t n, double *wout)
{
	const double wmin = 2.0 * M_PI, wmax = M_PI * (double)(n - 1);
	double dw = 2.0 * M_PI / PGRAM_OVERSAMPLE;
	size_t K = (size_t)ceil((wmax - wmin) / dw) + 1;
	if (K > PGRAM_KMAX) {
		K = PGRAM_KMAX;
		dw = (wmax - wmin) / (double)(K - 1);
	}
	if (K < 3)
		K = 3;
	double *re = calloc(2 * K, sizeof *re);
	if (!re)
		return FIT_ENOMEM;
	double *im = re + K;

	for (size_t i = 0; i < n; i++) {
		double c = cos(wmin * tau[i]), s = sin(wmin * tau[i]);
		double cd = cos(dw * tau[i]), sd = sin(dw * tau[i]);
		for (size_t k = 0; k < K; k++) {
			re[k] += z[i] * c;
			im[k] += z[i] * s;
			double cn = c * cd - s * sd;
			s = s * cd + c * sd;
			c = cn;
		}
	}
	size_t kbest = 0;
	double pbest = -1.0;
	for (size_t k = 0; k < K; k++) {
		double pk = re[k] * re[k] + im[k] * im[k];
		if (pk > pbest) {
			pbest = pk;
			kbest = k;
		}
	}
	free(re);
	if (!(pbest > 0.0))
		return FIT_EDEGEN;

	/* Golden-section search for the maximum between the grid neighbours. */
	const double gr = 0.5 * (sqrt(5.0) - 1.0);
	double a = wmin + dw * (kbest > 0 ? (double)kbest - 1.0 : 0.0);
	double b = fmin(wmin + dw * ((double)kbest + 1.0), wmax);
	double x1 = b - gr * (b - a), x2 = a + gr * (b - a);
	double p1 = pgram_power(tau, z, n, x1), p2 = pgram_power(tau, z, n, x2);
	while (b - a > PGRAM_REFINE * dw) {
		if (p1 > p2) {
			b = x2;
			x2 = x1;
			p2 = p1;
			x1 = b - gr * (b - a);
			p1 = pgram_power(tau, z, n, x1);
		} else {
			a = x1;
			x1 = x2;
			p1 = p2;
			x2 = a + gr * (b - a);
			p2 = pgram_power(tau, z, n, x2);
		}
	}
	*wout = 0.5 * (a + b);
	return FIT_SUCCESS;
}

/* Decay rate from the envelope: in each whole period the amplitude of
 * d + a cos(w tau) + b sin(w tau) is fitted, then log(amplitude) is regressed
 * on time.  var(log amp) ~ sigma^2 / (m amp^2), hence the weights m amp^2,
 * which keep windows that have decayed into the noise (and whose amplitude is
 * biased upwards by it) from dragging the rate down. */
static double guess_decay(const double *tau, const double *z, size_t n, double w)
{
	const double P = 2.0 * M_PI / w;
	const size_t nwin = (size_t)floor(1.0 / P);
	double tc[64], la[64], wt[64];
	size_t used = 0, i = 0;
	if (nwin < 2)
		return 0.0;
	/* Long records: merge periods so that at most 64 windows remain. */
	size_t per = (nwin + 63) / 64;
	double len = P * (double)per;

	for (size_t k = 0; k * per < nwin && used < 64; k++) {
		double lo = len * (double)k, hi = fmin(lo + len, P * (double)nwin);
		double M[9] = { 0 }, r[3] = { 0 }, sol[3], tsum = 0.0;
		size_t m = 0;
		while (i < n && tau[i] < lo)
			i++;
		for (size_t j = i; j < n && tau[j] < hi; j++, m++) {
			double b[3] = { 1.0, cos(w * tau[j]), sin(w * tau[j]) };
			accumulate3(M, r, b, z[j]);
			tsum += tau[j];
		}
		if (m < 4 || solve3(M, r, sol))
			continue;
		double amp = hypot(sol[1], sol[2]);
		if (!(amp > 0.0))
			continue;
		tc[used] = tsum / (double)m;
		la[used] = log(amp);
		wt[used] = (double)m * amp * amp;
		used++;
	}
	if (used < 2)
		return 0.0;
	double c0, c1, c00, c01, c11, chisq;
	if (gsl_fit_wlinear(tc, 1, wt, 1, la, 1, used, &c0, &c1, &c00, &c01, &c11, &chisq))
		return 0.0;
	return (isfinite(c1) && c1 < 0.0) ? -c1 : 0.0;
}

static int damped_guess(const double *tau, const double *z, size_t n, double q[5])
{
	double w = 0.0;
	int rc = guess_frequency(tau, z, n, &w);
	if (rc)
		return rc;
	double g = guess_decay(tau, z, n, w);

	/* Given g and w the model is linear in (c', A' cos phi', -A' sin phi'). */
	double M[9] = { 0 }, r[3] = { 0 }, sol[3];
	for (size_t i = 0; i < n; i++) {
		double e = exp(-g * tau[i]);
		double b[3] = { 1.0, e * cos(w * tau[i]), e * sin(w * tau[i]) };
		accumulate3(M, r, b, z[i]);
	}
	rc = solve3(M, r, sol);
	if (rc)
		return rc;
	q[0] = sol[0];
	q[1] = hypot(sol[1], sol[2]);
	q[2] = g;
	q[3] = w;
	q[4] = atan2(-sol[2], sol[1]);
	return q[1] > 0.0 ? FIT_SUCCESS : FIT_EDEGEN;
}

static double wrap_phase(double ph)
{
	ph = remainder(ph, 2.0 * M_PI);
	return ph <= -M_PI ? ph + 2.0 * M_PI : ph;
}

/* The results, and the scales between the caller's data and the fit's. */
struct damped_ctx {
	struct fit_damped *out;
	double t0, T, ybar, ys;
};

static int damped_scale(void *ctx, const double *t, const double *y, size_t n, double *tau, double *z, double *q0)
{
	struct damped_ctx *x = ctx;
	const double t0 = t[0], T = t[n - 1] - t[0];
	const double ybar = gsl_stats_mean(y, 1, n);
	const double ys = gsl_stats_sd_m(y, 1, n, ybar);
	if (!(ys > 0.0) || !isfinite(ys) || !(T > 0.0) || !isfinite(T))
		return isfinite(ys) && isfinite(T) ? FIT_EDEGEN : FIT_ERANGE;
	for (size_t i = 0; i < n; i++) {
		tau[i] = (t[i] - t0) / T;
		z[i] = (y[i] - ybar) / ys;
	}
	x->t0 = t0;
	x->T = T;
	x->ybar = ybar;
	x->ys = ys;
	return damped_guess(tau, z, n, q0);
}

static int damped_unscale(void *ctx, size_t n, const gsl_vector *q, const gsl_matrix *cov, double chi2s, int iters)
{
	const struct damped_ctx *x = ctx;
	const size_t p = DAMPED_NPAR;
	const double t0 = x->t0, T = x->T, ybar = x->ybar, ys = x->ys;
	struct fit_damped *out = x->out;
	const int dof = (int)(n - p);
	double C[DAMPED_NPAR][DAMPED_NPAR], sg[DAMPED_NPAR] = { 1, 1, 1, 1, 1 };
	double cs = gsl_vector_get(q, 0), As = gsl_vector_get(q, 1);
	double g = gsl_vector_get(q, 2), w = gsl_vector_get(q, 3), phs = gsl_vector_get(q, 4);
	/* A cos(th) = (-A) cos(th + pi) and cos(w tau + ph) = cos(-w tau - ph):
     * map onto A >= 0, w > 0; the covariance follows the sign changes. */
	if (As < 0.0) {
		As = -As;
		phs += M_PI;
		sg[1] = -1.0;
	}
	if (w < 0.0) {
		w = -w;
		phs = -phs;
		sg[3] = -1.0;
		sg[4] = -1.0;
	}
	for (size_t i = 0; i < p; i++)
		for (size_t j = 0; j < p; j++)
			C[i][j] = sg[i] * sg[j] * gsl_matrix_get(cov, i, j) * chi2s / dof;

	const double gamma = g / T, omega = w / T, grow = exp(gamma * t0);
	const double A = ys * As * grow, s0 = t0 / T;
	/* Diagonal of G C G^T for the back-transformation above; A depends on A'
     * and g, phi on phi' and w. */
	double vA = ys * grow * ys * grow * C[1][1] + 2.0 * ys * grow * A * s0 * C[1][2] + A * s0 * A * s0 * C[2][2];
	double vphi = s0 * s0 * C[3][3] - 2.0 * s0 * C[3][4] + C[4][4];

	out->c = ybar + ys * cs;
	out->A = A;
	out->gamma = gamma;
	out->omega = omega;
	out->phi = wrap_phase(phs - omega * t0);
	out->err_c = ys * sqrt(C[0][0]);
	out->err_A = sqrt(fmax(vA, 0.0));
	out->err_gamma = sqrt(C[2][2]) / T;
	out->err_omega = sqrt(C[3][3]) / T;
	out->err_phi = sqrt(fmax(vphi, 0.0));
	out->chi2 = ys * ys * chi2s;
	out->dof = dof;
	out->iterations = iters;
	const double all[] = { out->c,     out->A,         out->gamma,     out->omega,   out->phi, out->err_c,
			       out->err_A, out->err_gamma, out->err_omega, out->err_phi, out->chi2 };
	if (!fit_all_finite(all, sizeof all / sizeof all[0]))
		return FIT_ERANGE;
	return FIT_SUCCESS;
}

int fit_damped_sinusoid(const double *t, const double *y, size_t n, struct fit_damped *out)
{
	if (!t || !y || !out || n < 6 || !fit_all_finite(t, n) || !fit_all_finite(y, n))
		return FIT_EINPUT;
	for (size_t i = 1; i < n; i++)
		if (!(t[i] > t[i - 1]))
			return FIT_EINPUT;
	static const struct fit_nls_model m = { DAMPED_NPAR, damped_f, damped_df, damped_scale, damped_unscale };
	struct damped_ctx x = { out, 0.0, 0.0, 0.0, 0.0 };
	return fit_nls(&m, t, y, n, &x);
}
