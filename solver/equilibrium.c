#include "equilibrium.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* Blocking: averaging neighbours in pairs leaves the mean unchanged, while the naive
   estimate sem_j^2 = sum (b - bbar)^2 / (m (m - 1)) over the m blocks of size B = 2^j
   rises towards the true variance of the mean and levels off once B exceeds the
   correlation time. The plateau is taken as the smallest level with
   B^3 > 2 n (sem_j / sem_0)^4, the optimal block size that balances the O(tau/B) bias
   against the O(sqrt(B/n)) scatter (Wolff, Comput. Phys. Commun. 156, 143 (2004); Lee
   et al., Phys. Rev. E 83, 066706 (2011)). If no level with enough blocks meets it,
   the record is too short for a plateau and the largest estimate is returned as the
   conservative one. */
int eq_stats(const double *y, size_t n, struct eq_stats *out)
{
	if (!y || !out || n < 2)
		return -1;
	double s = 0;
	for (size_t i = 0; i < n; i++) {
		if (!isfinite(y[i]))
			return -1;
		s += y[i];
	}
	/* two-pass mean and sd, as gsl_stats_mean and gsl_stats_sd_m compute them */
	double mean = 0;
	for (size_t i = 0; i < n; i++)
		mean += (y[i] - mean) / (double)(i + 1);
	double q = 0;
	for (size_t i = 0; i < n; i++)
		q += (y[i] - mean) * (y[i] - mean);
	double sd = sqrt(q / (double)(n - 1));
	if (!isfinite(mean) || !isfinite(sd) || !isfinite(s))
		return -1;
	out->mean = mean;
	out->sd = sd;
	out->n = n;
	out->sem = sd / sqrt((double)n);
	out->block = 1;
	if (!(sd > 0.0))
		return 0;
	double *b = malloc(n * sizeof *b);
	if (!b)
		return -2;
	memcpy(b, y, n * sizeof *b);
	const double sem0 = out->sem;
	double semmax = sem0;
	size_t bmax = 1, m = n, B = 1;
	int found = 0;
	for (;;) {
		double bbar = 0;
		for (size_t k = 0; k < m; k++)
			bbar += (b[k] - bbar) / (double)(k + 1);
		double ss = 0.0;
		for (size_t k = 0; k < m; k++)
			ss += (b[k] - bbar) * (b[k] - bbar);
		double sem = sqrt(ss / ((double)m * (double)(m - 1)));
		double ratio = sem / sem0;
		if ((double)B * (double)B * (double)B > 2.0 * (double)n * ratio * ratio * ratio * ratio) {
			out->sem = sem;
			out->block = B;
			found = 1;
			break;
		}
		if (sem > semmax) {
			semmax = sem;
			bmax = B;
		}
		if (m / 2 < EQ_MIN_BLOCKS)
			break;
		for (size_t k = 0; k < m / 2; k++)
			b[k] = 0.5 * (b[2 * k] + b[2 * k + 1]);
		m /= 2;
		B *= 2;
	}
	if (!found) {
		out->sem = semmax;
		out->block = bmax;
	}
	free(b);
	return 0;
}

double eq_drift(const double *t, const double *y, size_t n)
{
	if (n < 3)
		return NAN;
	double st = 0, sy = 0, stt = 0, sty = 0;
	for (size_t i = 0; i < n; i++) {
		st += t[i];
		sy += y[i];
		stt += t[i] * t[i];
		sty += t[i] * y[i];
	}
	double vt = stt - st * st / n;
	return vt > 0 ? (sty - st * sy / n) / vt * (t[n - 1] - t[0]) : NAN;
}

int eq_settled(double drift, double se, double mean)
{
	return isfinite(drift) && fabs(drift) <= fmax(EQ_DRIFT_SE * sqrt(12.0) * se, EQ_DRIFT_REL * fabs(mean));
}

int eq_end_init(struct eq_end *e, double window, double interval, double start)
{
	memset(e, 0, sizeof *e);
	if (!(window > 0) || !(interval > 0))
		return -1;
	e->window = window;
	e->start = start;
	e->rows = (size_t)lround(window / interval) + 1;
	e->t_settled = NAN;
	return e->rows >= 3 ? 0 : -1;
}

/* the rule over the last e->rows samples */
static int window_settled(const struct eq_end *e)
{
	const double *t = e->t + e->n - e->rows, *y = e->y + e->n - e->rows;
	struct eq_stats s;
	return eq_stats(y, e->rows, &s) == 0 && eq_settled(eq_drift(t, y, e->rows), s.sem, s.mean);
}

int eq_end_push(struct eq_end *e, double t, double y)
{
	if (e->done)
		return 1;
	if (e->n == e->cap) {
		size_t cap = e->cap ? 2 * e->cap : 256;
		double *a = realloc(e->t, cap * sizeof *a);
		if (!a)
			return -2;
		e->t = a;
		if (!(a = realloc(e->y, cap * sizeof *a)))
			return -2;
		e->y = a;
		e->cap = cap;
	}
	e->t[e->n] = t;
	e->y[e->n++] = y;
	const double eps = 1e-9 * fmax(1.0, fabs(t));
	if (e->n < e->rows || e->t[e->n - e->rows] < e->start - eps)
		return 0;
	if (isnan(e->t_settled)) {
		if (window_settled(e))
			e->t_settled = t; /* the averaging window starts here */
		return 0;
	}
	if (t < e->t_settled + e->window - eps)
		return 0;
	if (window_settled(e))
		return e->done = 1;
	e->t_settled = NAN; /* it did not hold over the averaging window: look again */
	return 0;
}

void eq_end_free(struct eq_end *e)
{
	free(e->t);
	free(e->y);
	memset(e, 0, sizeof *e);
	e->t_settled = NAN;
}
