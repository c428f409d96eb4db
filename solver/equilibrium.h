/* The equilibrium rule of the static benchmarks, shared by the solver (which ends a
   run by it) and the harness (which judges by it): over a window of samples y(t), the
   drift (least-squares slope times the window's span) is at most EQ_DRIFT_SE of its
   own standard errors (not detectable in the noise) or at most EQ_DRIFT_REL of the
   mean (negligible). For samples spread evenly over the window the drift's standard
   error is sqrt(12) times that of the mean, correlation included (the same blocking
   factor scales both). The rule was fixed before any sigma was looked at. */
#ifndef MPF_EQUILIBRIUM_H
#define MPF_EQUILIBRIUM_H

#include <stddef.h>

#define EQ_DRIFT_SE  3.0
#define EQ_DRIFT_REL 0.01
/* Blocking uses a level only while it keeps this many blocks, so that the error of
   the error, 1 / sqrt(2 (nb - 1)), stays below about 18%. */
#define EQ_MIN_BLOCKS 16

/* Mean, sd and the standard error of the mean of y corrected for correlation by block
   averaging (Flyvbjerg and Petersen 1989); block: samples per block chosen. 0, or -1
   (n < 2 or a non-finite sample), -2 (out of memory). */
struct eq_stats {
	double mean, sd, sem;
	size_t n, block;
};
int eq_stats(const double *y, size_t n, struct eq_stats *out);
/* Least-squares slope of y(t) times the span of t (NaN for fewer than 3 samples). */
double eq_drift(const double *t, const double *y, size_t n);
/* The rule's verdict from a drift, the mean's standard error and the mean. */
int eq_settled(double drift, double se, double mean);

/* The adaptive end of a static run. The criterion is first met on the trailing
   window [t - w, t] (which starts at or after `start`, the end of any settling
   phase); the averaging window is the stretch [t_s, t_s + w] after that time t_s; the
   run ends at t_s + w when the criterion holds over the averaging window too, and
   otherwise looks again, window by window. The case's t_end is the longest it runs. */
struct eq_end {
	double window, start; /* w [s]; earliest start of a window [s] */
	size_t rows;          /* samples in a window: w / output interval + 1 */
	double *t, *y;
	size_t n, cap;
	double t_settled; /* start of the current averaging window (NaN: none) */
	int done;         /* the criterion held over the averaging window */
};
int eq_end_init(struct eq_end *e, double window, double interval, double start);
/* Add the sample at time t; 1 when the run should end now, 0 to go on, -2 out of memory. */
int eq_end_push(struct eq_end *e, double t, double y);
void eq_end_free(struct eq_end *e);

#endif
