/* The harness's own logic on synthetic inputs (the fits are tested in test_fit.c):
   the sigma of Eq. (12) and its error, the equilibrium rule, the energy measures,
   the [verify] parser (errors name file, line and key; ci_ keys apply only to the CI
   subset), the run list, the readers of mpf's files, and the gate. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "testutil.h"
#include "vv.h"



/* sigma = rho R^3 (omega^2 + gamma^2) / 6, and its error against finite differences */
static void test_sigma_oscillation(void **state)
{
	(void)state;
	double s, e, w = 2 * M_PI / 1.4, g = 0.1, R = 0.3, ew = 1e-3, eg = 2e-3;
	vv_sigma_oscillation(1.0, R, w, ew, g, eg, &s, &e);
	assert_true(fabs(s - R * R * R * (w * w + g * g) / 6) < 1e-15);
	double h = 1e-6, s1, s2, dummy;
	vv_sigma_oscillation(1.0, R, w + h, 0, g, 0, &s1, &dummy);
	vv_sigma_oscillation(1.0, R, w - h, 0, g, 0, &s2, &dummy);
	double dw = (s1 - s2) / (2 * h);
	vv_sigma_oscillation(1.0, R, w, 0, g + h, 0, &s1, &dummy);
	vv_sigma_oscillation(1.0, R, w, 0, g - h, 0, &s2, &dummy);
	double dg = (s1 - s2) / (2 * h);
	assert_true(fabs(e - hypot(dw * ew, dg * eg)) < 1e-9 * e);
	/* the undamped limit is Eq. (12): tau = 2 pi sqrt(R^3 rho / (6 sigma)) */
	vv_sigma_oscillation(1.0, R, w, 0, 0, 0, &s, &e);
	assert_true(fabs(2 * M_PI * sqrt(R * R * R / (6 * s)) - 1.4) < 1e-12);
}

/* ekin = exp(-t) falls below 0.1 of its maximum at t = ln 10; the pressure relaxes
   much faster and carries noise, so the rule picks the first window past ln 10. */
static void test_equilibrium(void **state)
{
	(void)state;
	enum { N = 501 };
	double t[N], p[N], ek[N], q[N];
	for (int i = 0; i < N; i++) {
		t[i] = 0.01 * i;
		ek[i] = exp(-t[i]);
		p[i] = 2 + 0.5 * exp(-t[i] / 0.3) + (i % 2 ? 0.01 : -0.01);  /* noise without a trend */
		q[i] = 2 + t[i];  /* drifts for ever */
	}
	long i0 = vv_equilibrium(t, p, ek, N, 0.5, 1.0, 0.1);
	assert_int_equal(i0, (long)ceil(100 * log(10.0)));
	assert_int_equal(vv_equilibrium(t, q, ek, N, 0.5, 1.0, 0.1), -1);
	/* settled only at t = 4.6, too late for an average over 1.0 before t = 5 */
	assert_int_equal(vv_equilibrium(t, p, ek, N, 0.5, 1.0, exp(-4.6)), -1);
	assert_true(vv_equilibrium(t, p, ek, N, 0.5, 0.3, exp(-4.6)) > 0);
}

static void test_energy_measures(void **state)
{
	(void)state;
	double e[] = { 3, 2, 2.5, 1, 1.2, 0.9 }, down[] = { 3, 2, 2, 1 }, t[] = { 0, 1, 2, 3, 4, 5 };
	assert_true(fabs(vv_max_rise(e, 6) - 0.5) < 1e-15);
	assert_true(vv_max_rise(down, 4) == 0.0);
	assert_true(fabs(vv_max_rate(t, e, 6) - 1.5) < 1e-15);
	assert_true(fabs(vv_max_drift(e, 6) - 2.1) < 1e-15);
}

static const char *case_text(const char *verify)
{
	static char text[4096];
	snprintf(text, sizeof text, TABLE1 "fluid_disk = 0 0 0.05\nt_end = 2\n\n[verify]\n%s", verify);
	return text;
}

static void expect_case_error(const char *verify, const char *frag1, const char *frag2)
{
	struct vv_case vc;
	struct mpf_error err = { 0 };
	const char *path = tmp_write("bad.ini", case_text(verify));
	assert_int_not_equal(vv_case_load(&vc, path, "full", &err), MPF_OK);
	if (!strstr(err.msg, frag1) || !strstr(err.msg, frag2))
		fail_msg("message '%s' lacks '%s' or '%s'", err.msg, frag1, frag2);
}

static void test_case_errors(void **state)
{
	(void)state;
	expect_case_error("method = laplace\nwindow = 3\n", "bad.ini:15", "'window': unknown key");
	expect_case_error("method = oscillation\nfit_t0 = 1\n", "bad.ini", "needs the key 'fit_t1'");
	expect_case_error("method = laplace\nci_window = 3\n", "bad.ini:15", "'ci_window'");
	expect_case_error("method = nonsense\n", "bad.ini", "unknown method 'nonsense'");
	expect_case_error("realisations = 2\n", "bad.ini", "'method'");
	expect_case_error("method = laplace\nrealisations = 0\n", "bad.ini:15", "'realisations'");
	expect_case_error("method = laplace\nci_realisations = 2.5\n", "bad.ini:15", "'ci_realisations'");
	expect_case_error("method = laplace\nradii = 0.1 x\n", "bad.ini:15", "'radii'");
	expect_case_error("method = oscillation\nfit_t0 = 1\nfit_t1 = 2\ngalilean = moving\n", "bad.ini", "no variant 'moving'");
	expect_case_error("method = laplace\nvariant = a b\n", "bad.ini:15", "'variant'");
}

/* ci_ keys replace their keys in the CI subset only; the run list follows. */
static void test_case_runs(void **state)
{
	(void)state;
	const char *path = tmp_write("good.ini", case_text("method = laplace\nrealisations = 2\nperturb = 1e-9\n"
							   "eq_window = 0.5\neq_ekin_fraction = 0.1\navg_window = 1\n"
							   "radii = 0.1 0.2 0.3\nci_radii = 0.1 0.2\nci_t_end = 1.5\n"
							   "variant = moving translate=0.3,0.1\n"));
	struct vv_case vc;
	struct mpf_error err = { 0 };
	struct vv_run runs[VV_MAX_RUNS];
	int n;
	assert_int_equal(vv_case_load(&vc, path, "full", &err), MPF_OK);
	assert_string_equal(vc.name, "good");
	assert_int_equal(vc.nradii, 3);
	assert_true(vc.t_end == 2.0);
	assert_int_equal(vv_case_runs(&vc, "out", runs, &n, &err), MPF_OK);
	assert_int_equal(n, 3 * 2 + 1);
	assert_string_equal(runs[0].variant, "R0.1_s1");
	assert_string_equal(runs[5].variant, "R0.3_s2");
	assert_string_equal(runs[5].dir, "out/good/R0.3_s2");
	assert_string_equal(runs[5].sets[0], "perturb=1e-09");
	assert_string_equal(runs[5].sets[1], "seed=2");
	assert_string_equal(runs[5].sets[2], "fluid_disk=0,0,0.3");
	assert_int_equal(runs[5].nsets, 3);
	assert_string_equal(runs[6].variant, "moving_s1");
	assert_int_equal(runs[6].extra, 1);
	assert_string_equal(runs[6].sets[runs[6].nsets - 1], "translate=0.3,0.1");

	assert_int_equal(vv_case_load(&vc, path, "ci", &err), MPF_OK);
	assert_int_equal(vc.nradii, 2);
	assert_true(vc.t_end == 1.5);
	assert_int_equal(vv_case_runs(&vc, "out", runs, &n, &err), MPF_OK);
	assert_int_equal(n, 2 * 2 + 1);
	assert_string_equal(runs[3].variant, "R0.2_s2_t1.5");
	assert_string_equal(runs[3].sets[3], "t_end=1.5");
	assert_int_not_equal(vv_case_load(&vc, path, "most", &err), MPF_OK);
}

/* Regression: within tolerance passes, outside or unrecorded fails; a passing check
   recorded as "pass" must keep passing. Reproduction: band and ratio. */
static void test_gate(void **state)
{
	(void)state;
	struct mpf_error err = { 0 };
	struct vv_table *gate = calloc(1, sizeof *gate), *paper = calloc(1, sizeof *paper);
	assert_int_equal(vv_table_load(paper, tmp_write("paper.ini", "[band]\nsigma_min = 0.033\nsigma_max = 0.048\n"
							 "max_over_min = 1.25\n"), &err), MPF_OK);
	const char *g = tmp_write("gate.ini", "[regression]\nk_sd = 4\nrel_floor = 0.01\n[reproduction]\n"
				   "benchmarks = a b\n[expected.ci]\na.sigma = 0.040 0.002\nb.sigma = 0.045 0.001\n"
				   "a.k1 = pass\n");
	assert_int_equal(vv_table_load(gate, g, &err), MPF_OK);
	struct vv_bench b[2];
	memset(b, 0, sizeof b);
	strcpy(b[0].name, "a");
	strcpy(b[1].name, "b");
	b[0].sigma = 0.041;
	b[1].sigma = 0.045;
	struct vv_checks ck = { 0 };
	vv_check_add(&ck, "a.k1", 1e-15, 0, 1e-12, 1, "round-off");
	struct vv_gate r;
	assert_int_equal(vv_gate_apply(gate, paper, "ci", b, 2, &ck, &r, &err), MPF_OK);
	assert_true(r.regression_pass);
	assert_true(r.reproduction_pass);
	assert_string_equal(r.verdict, "REPRODUCED");

	b[1].sigma = 0.0475;  /* outside 0.045 +- 0.001, still in the band */
	ck.c[0].pass = 0;
	vv_check_add(&ck, "b.k2", 3.0, 0, 1.0, 1, "new");
	assert_int_equal(vv_gate_apply(gate, paper, "ci", b, 2, &ck, &r, &err), MPF_OK);
	assert_false(r.regression_pass);
	assert_int_equal(r.nfail, 3);
	assert_non_null(strstr(r.failures[0], "b.sigma = 0.0475 outside"));
	assert_non_null(strstr(r.failures[1], "a.k1"));
	assert_string_equal(r.failures[2], "b.k2: not recorded");
	assert_true(r.reproduction_pass);

	b[0].sigma = 0.034;  /* in the band, but 0.0475 / 0.034 = 1.40 > 1.25 */
	assert_int_equal(vv_gate_apply(gate, paper, "ci", b, 2, &ck, &r, &err), MPF_OK);
	assert_false(r.reproduction_pass);
	assert_string_equal(r.verdict, "NOT REPRODUCED");
	assert_non_null(strstr(r.reasons[0], "max/min"));
	/* another subset has nothing recorded */
	assert_int_equal(vv_gate_apply(gate, paper, "full", b, 2, &ck, &r, &err), MPF_OK);
	assert_string_equal(r.failures[0], "a.sigma: not recorded");
	/* gate.ini rejects unknown keys, naming file and line */
	assert_int_not_equal(vv_table_load(gate, tmp_write("gate.ini", "[regression]\nk_sd = 4\nslack = 2\n"), &err),
			     MPF_OK);
	assert_non_null(strstr(err.msg, "gate.ini:3"));
	free(ck.c);
	free(gate);
	free(paper);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_sigma_oscillation),
		cmocka_unit_test(test_equilibrium),
		cmocka_unit_test(test_energy_measures),
		cmocka_unit_test_setup_teardown(test_case_errors, tmp_setup, tmp_teardown),
		cmocka_unit_test_setup_teardown(test_case_runs, tmp_setup, tmp_teardown),
		cmocka_unit_test_setup_teardown(test_gate, tmp_setup, tmp_teardown),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
