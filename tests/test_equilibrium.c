/* The equilibrium rule and the adaptive end of static runs (solver/equilibrium.c):
   a stationary series ends one window after the first window that holds; a drifting
   one never ends; a series that relaxes and then holds ends only after it holds; the
   harness's statistics are the solver's. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>
#include <math.h>
#include <stdlib.h>

#include "equilibrium.h"
#include "fit.h"

/* a reproducible noise in [-1, 1] */
static double noise(unsigned *s)
{
	*s = *s * 1103515245u + 12345u;
	return ((*s >> 8) & 0xffff) / 32767.5 - 1.0;
}

/* Feed y(t) at interval dt from t = 0 until the rule ends the run or t_max; the end time. */
static double run(double (*y)(double, unsigned *), double window, double start, double t_max, struct eq_end *e)
{
	const double dt = 0.01;
	unsigned seed = 7;
	assert_int_equal(eq_end_init(e, window, dt, start), 0);
	for (long k = 0; k * dt <= t_max + 1e-9; k++) {
		double t = k * dt;
		if (eq_end_push(e, t, y(t, &seed)))
			return t;
	}
	return INFINITY;
}

static double flat(double t, unsigned *s)
{
	(void)t;
	return 1.0 + 1e-3 * noise(s);
}
static double ramp(double t, unsigned *s)
{
	return 1.0 + 0.05 * t + 1e-3 * noise(s);
}
/* relaxes by 20% with a time constant of 0.5, then noise only */
static double relax(double t, unsigned *s)
{
	return 1.0 + 0.2 * exp(-t / 0.5) + 1e-4 * noise(s);
}

static void test_end_stationary(void **state)
{
	(void)state;
	struct eq_end e;
	/* the first trailing window [1, 2] holds; the averaging window [2, 3] holds too */
	double t = run(flat, 1.0, 1.0, 6.0, &e);
	assert_true(fabs(t - 3.0) < 1e-9);
	assert_true(fabs(e.t_settled - 2.0) < 1e-9);
	assert_true(e.done);
	eq_end_free(&e);
}

static void test_end_drifting(void **state)
{
	(void)state;
	struct eq_end e;
	/* 5% a unit of time against a 1% rule and tiny noise: never settles */
	assert_true(isinf(run(ramp, 1.0, 1.0, 6.0, &e)));
	assert_false(e.done);
	eq_end_free(&e);
}

static void test_end_relaxing(void **state)
{
	(void)state;
	struct eq_end e;
	double t = run(relax, 1.0, 0.0, 20.0, &e);
	/* the drift over a window starting at t0 is about 0.2 exp(-t0 / 0.5): the 1% rule
	   first holds once that is below 0.01 (t0 near 1.5); the noise rule is tighter */
	assert_true(isfinite(t));
	assert_true(e.t_settled >= 2.4);
	assert_true(fabs(t - e.t_settled - 1.0) < 1e-9);
	/* over the averaging window itself the rule holds */
	size_t n = 101;
	const double *tt = e.t + e.n - n, *yy = e.y + e.n - n;
	struct eq_stats s;
	assert_int_equal(eq_stats(yy, n, &s), 0);
	assert_true(eq_settled(eq_drift(tt, yy, n), s.sem, s.mean));
	eq_end_free(&e);
}

static void test_end_bad_window(void **state)
{
	(void)state;
	struct eq_end e;
	assert_int_not_equal(eq_end_init(&e, 0.004, 0.01, 0.0), 0); /* fewer than three rows */
	assert_int_not_equal(eq_end_init(&e, 0.0, 0.01, 0.0), 0);
}

/* the harness's fit_stats is the solver's eq_stats */
static void test_stats_shared(void **state)
{
	(void)state;
	double y[500];
	unsigned s = 3;
	double prev = 0;
	for (int i = 0; i < 500; i++)
		y[i] = prev = 0.9 * prev + noise(&s); /* correlated: blocking matters */
	struct eq_stats a;
	struct fit_stats b;
	assert_int_equal(eq_stats(y, 500, &a), 0);
	assert_int_equal(fit_stats(y, 500, &b), FIT_SUCCESS);
	assert_true(a.mean == b.mean && a.sem == b.sem && a.block == b.block);
	assert_true(a.block > 1 && a.sem > a.sd / sqrt(500.0));
	assert_int_not_equal(eq_stats(y, 1, &a), 0);
	y[3] = NAN;
	assert_int_not_equal(eq_stats(y, 500, &a), 0);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_end_stationary), cmocka_unit_test(test_end_drifting),
		cmocka_unit_test(test_end_relaxing),   cmocka_unit_test(test_end_bad_window),
		cmocka_unit_test(test_stats_shared),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
