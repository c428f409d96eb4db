/* SPDX-License-Identifier: GPL-3.0-or-later */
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

#include <json-c/json.h>

#include "testutil.h"
#include "vv.h"


/* sigma = rho R^3 (omega^2 + gamma^2) / 6, and its error against finite differences */
/* Eq. (12) in one place: the period of the paper's drop (R = 0.3, rho = 1) at the
   paper's sigma 0.044 is 2 pi sqrt(0.027 / 0.264) = 2.00937 s; sigma from omega_0^2
   inverts it; a sigma, rho or R that is not positive gives no period. */
static void test_eq12(void **state)
{
	(void)state;
	double T = vv_eq12_period(0.044, 1.0, 0.3);
	assert_true(fabs(T - 2.00936941) < 1e-7);
	double w = 2 * M_PI / T;
	assert_true(fabs(vv_eq12_sigma(w * w, 1.0, 0.3) - 0.044) < 1e-12);
	assert_true(isnan(vv_eq12_period(0.0, 1.0, 0.3)));
	assert_true(isnan(vv_eq12_period(0.044, -1.0, 0.3)));
	assert_true(isnan(vv_eq12_period(0.044, 1.0, NAN)));
}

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

/* The error model on synthetic data whose answers are known. */
static void test_combine(void **state)
{
	(void)state;
	struct vv_mean m;
	/* three values whose scatter (sd 1) exceeds their errors (0.1): se = 1 / sqrt 3,
	   chi2 = 2 / 0.01 over 2 dof */
	double x[] = { 1, 2, 3 }, e[] = { 0.1, 0.1, 0.1 };
	vv_combine(x, e, 3, &m);
	assert_true(fabs(m.mean - 2) < 1e-15 && fabs(m.sd - 1) < 1e-15);
	assert_true(fabs(m.se - 1 / sqrt(3.0)) < 1e-15);
	assert_true(fabs(m.chi2 - 200) < 1e-9 && m.dof == 2);
	/* errors larger than the scatter: the errors set the se */
	double e2[] = { 3, 3, 3 };
	vv_combine(x, e2, 3, &m);
	assert_true(fabs(m.se - 3 / sqrt(3.0)) < 1e-15);
	/* an unknown error: no chi2; a missing value is left out */
	double x3[] = { 1, NAN, 3 }, e3[] = { 0.5, 0.5, NAN };
	vv_combine(x3, e3, 3, &m);
	assert_int_equal(m.n, 2);
	assert_true(isnan(m.chi2) && m.dof == 0);
	assert_true(fabs(m.se - 1) < 1e-15); /* sd = sqrt 2, se = sqrt(2 / 2) */
}

/* about normal: the sum of 12 uniforms - 6 */
static double normal(unsigned long long *r)
{
	double u = 0;
	for (int k = 0; k < 12; k++) {
		*r = *r * 6364136223846793005ULL + 1442695040888963407ULL;
		u += (double)(*r >> 11) / 9007199254740992.0;
	}
	return u - 6.0;
}

/* An AR(1) series y_i = 0.9 y_i-1 + e_i, e_i about normal, continuing from the
   generator state r and the last value v. */
static void ar1(double *y, int n, unsigned long long *r, double *v)
{
	for (int i = 0; i < n; i++) {
		*v = 0.9 * *v + normal(r);
		y[i] = *v;
	}
}

/* Block averaging and the inefficiency see correlation that white-noise formulas miss:
   an AR(1) series with rho = 0.9 has g = (1 + rho) / (1 - rho) = 19. */
static void test_correlated_errors(void **state)
{
	(void)state;
	enum { N = 1 << 15 };
	static double y[N], t[N];
	unsigned long long r = 7;
	double v = 0;
	ar1(y, N, &r, &v);
	for (int i = 0; i < N; i++)
		t[i] = i;
	double g = vv_inefficiency(y, N);
	print_message("  AR(1), rho 0.9: g = %.2f (19 expected)\n", g);
	assert_true(g > 15 && g < 23);
	struct vv_tavg a;
	assert_int_equal(vv_time_average(t, y, N, 0, N, &a), 0);
	/* white-noise sem would be sd / sqrt(N); the block sem is about sqrt(g) times that */
	double sd = 1 / sqrt(1 - 0.81), white = sd / sqrt((double)N);
	print_message("  block se / white se = %.2f (sqrt 19 = 4.36 expected)\n", a.se / white);
	assert_true(a.se > 3 * white && a.se < 6 * white);
	/* the rule's false alarms on trend-free correlated noise: 0.3% at 3 standard errors
	   of the drift, more where the block se is itself uncertain; at most 2% of 400 */
	int alarms = 0;
	for (int rep = 0; rep < 400; rep++) {
		enum { M = 2048 };
		ar1(y, M, &r, &v);
		assert_int_equal(vv_time_average(t, y, M, 0, M, &a), 0);
		alarms += !a.settled;
	}
	print_message("  trend-free AR(1) series called unsettled: %d of 400\n", alarms);
	assert_true(alarms <= 8);
}

/* The equilibrium rule: a drift beyond 3 of its standard errors (sqrt 12 se of the
   mean) and beyond 1% of the mean is not settled. */
static void test_drift(void **state)
{
	(void)state;
	enum { N = 101 };
	double t[N], y[N], z[N];
	for (int i = 0; i < N; i++) {
		t[i] = 0.01 * i;
		y[i] = 2 + (i % 2 ? 0.01 : -0.01);                 /* noise, no trend */
		z[i] = 2 + 0.05 * t[i] + (i % 2 ? 0.001 : -0.001); /* drifts 0.05 = 2.5% */
	}
	struct vv_tavg a;
	assert_int_equal(vv_time_average(t, y, N, 0, 1, &a), 0);
	assert_true(a.settled);
	assert_int_equal(vv_time_average(t, z, N, 0, 1, &a), 0);
	assert_true(fabs(a.drift - 0.05) < 1e-3);
	assert_false(a.settled);
	assert_true(vv_settled(0.10, 0.01, 2.0));  /* within 3 sqrt(12) se = 0.104 */
	assert_false(vv_settled(0.11, 0.01, 2.0)); /* beyond that and 1% of 2 */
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

/* The Galilean check's value: the time realisation 2 (perturbed by order 1e-9 l0) takes
   to part from realisation 1, over the time the translated copy takes; at most 1 passes.
   The runs of record part at 0.77 and 0.83. */
static void test_galilean_value(void **state)
{
	(void)state;
	assert_float_equal(vv_galilean_value(0.83, 0.77), 0.77 / 0.83, 1e-15);
	assert_true(vv_galilean_value(0.83, 0.77) <= 1.0);
	/* a frame-dependent force parts the copy at once: fails */
	assert_true(vv_galilean_value(0.01, 0.77) > 1.0);
	/* the copy never parts within the run: passes */
	assert_true(vv_galilean_value(INFINITY, 0.77) == 0.0);
	/* the copy parts, realisation 2 never does: fails */
	assert_true(isinf(vv_galilean_value(0.83, INFINITY)));
	/* a missing run cannot pass */
	assert_true(isnan(vv_galilean_value(NAN, 0.77)));
	assert_true(isnan(vv_galilean_value(0.83, NAN)));
	struct vv_checks ck = { 0 };
	assert_true(vv_check_add(&ck, "g", vv_galilean_value(0.83, 0.77), 0, 1.0, 1, "x")->pass);
	assert_false(vv_check_add(&ck, "g", vv_galilean_value(0.3, 0.77), 0, 1.0, 1, "x")->pass);
	assert_false(vv_check_add(&ck, "g", vv_galilean_value(NAN, 0.77), 0, 1.0, 1, "x")->pass);
	free(ck.c);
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
	expect_case_error("method = oscillation\nfit_t0 = 1\nfit_t1 = 2\ngalilean = moving\n", "bad.ini",
			  "no variant 'moving'");
	expect_case_error("method = laplace\nvariant = a b\n", "bad.ini:15", "'variant'");
}

/* ci_ keys replace their keys in the CI subset only; the run list follows. */
static void test_case_runs(void **state)
{
	(void)state;
	const char *path = tmp_write("good.ini", case_text("method = laplace\nrealisations = 2\nperturb = 1e-9\n"
							   "avg_window = 1\n"
							   "radii = 0.1 0.2 0.3\nci_radii = 0.1 0.2\nci_t_end = 1.5\n"
							   "ci_snapshot_every = 0.05\n"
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
	assert_string_equal(runs[3].sets[4], "snapshot_every=0.05");
	assert_int_equal(runs[3].nsets, 5);
	assert_int_equal(runs[3].k, 2);
	/* another set of seeds (vv --first-seed 4 --realisations 3): s4 to s6, no variant */
	vc.first_seed = 4;
	vc.realisations = 3;
	assert_int_equal(vv_case_runs(&vc, "out", runs, &n, &err), MPF_OK);
	assert_int_equal(n, 2 * 3);
	assert_string_equal(runs[4].variant, "R0.2_s5_t1.5");
	assert_string_equal(runs[4].sets[1], "seed=5");
	assert_int_equal(runs[4].seed, 5);
	assert_int_equal(runs[4].k, 2);
	assert_int_equal(runs[5].extra, 0);
	assert_int_not_equal(vv_case_load(&vc, path, "most", &err), MPF_OK);
	/* every benchmark is in both subsets unless its [verify] subsets says otherwise */
	assert_int_equal(vv_case_load(&vc, path, "ci", &err), MPF_OK);
	assert_true(vv_case_in_subset(&vc));
	path = tmp_write("full.ini", case_text("method = film\navg_window = 1\nsubsets = full\n"));
	assert_int_equal(vv_case_load(&vc, path, "full", &err), MPF_OK);
	assert_true(vv_case_in_subset(&vc));
	assert_int_equal(vv_case_load(&vc, path, "ci", &err), MPF_OK);
	assert_false(vv_case_in_subset(&vc));
	path = tmp_write("bads.ini", case_text("method = film\navg_window = 1\nsubsets = full nightly\n"));
	err = (struct mpf_error){ 0 }; /* mpf_fail keeps the first error */
	assert_int_not_equal(vv_case_load(&vc, path, "full", &err), MPF_OK);
	assert_non_null(strstr(err.msg, "'nightly' is not full or ci"));
}

/* An adaptive end (end_watch) needs the judge's averaging window to be the solver's. */
static void test_case_end_window(void **state)
{
	(void)state;
	static char text[4096];
	snprintf(text, sizeof text,
		 TABLE1 "fluid_disk = 0 0 0.05\nt_end = 6\nsettle_until = 1\nend_watch = p_mech\n"
			"end_window = 1\n\n[verify]\nmethod = laplace\nradii = 0.1\navg_window = %s\n",
		 "0.5");
	struct vv_case vc;
	struct mpf_error err = { 0 };
	assert_int_not_equal(vv_case_load(&vc, tmp_write("endw.ini", text), "full", &err), MPF_OK);
	assert_non_null(strstr(err.msg, "must equal the case's end_window"));
	snprintf(text, sizeof text,
		 TABLE1 "fluid_disk = 0 0 0.05\nt_end = 6\nsettle_until = 1\nend_watch = p_mech\n"
			"end_window = 1\n\n[verify]\nmethod = laplace\nradii = 0.1\navg_window = %s\n",
		 "1");
	assert_int_equal(vv_case_load(&vc, tmp_write("endw.ini", text), "full", &err), MPF_OK);
	/* the solver refuses a window that does not fit in the run twice after settling */
	snprintf(text, sizeof text,
		 TABLE1 "fluid_disk = 0 0 0.05\nt_end = 2.5\nsettle_until = 1\nend_watch = stress\n"
			"end_window = 1\n\n[verify]\nmethod = film\navg_window = 1\n");
	err = (struct mpf_error){ 0 };
	assert_int_not_equal(vv_case_load(&vc, tmp_write("endw.ini", text), "full", &err), MPF_OK);
	assert_non_null(strstr(err.msg, "end_window"));
}

/* The capillary-rise judge on synthetic snapshots: two circular menisci (R1 = 0.06 in
   the inner gap, R2 = 0.3 in the outer one, their apices h1 and h2) with
   h1 - h2 = 0.4 + 0.02 t. Over the window [5, 6] the judge must find Eq. (14)'s sigma
   at the window's mean h1 - h2, the equilibrium rule must see the rise, the rate over
   the second half of the run must be 0.02, and the history file must hold every
   snapshot. */
static void write_menisci_snap(const char *dir, int k, double t, double h1, double h2)
{
	char path[600];
	snprintf(path, sizeof path, "%s/snap_%06d.vtk", dir, k);
	FILE *f = fopen(path, "w");
	assert_non_null(f);
	double pts[400][2];
	int n = 0;
	for (int i = 0; i <= 10; i++) { /* inner gap 0.035 .. 0.155, points 0.07 .. 0.13 */
		double x = 0.07 + 0.006 * i, dx = x - 0.1;
		pts[n][0] = x;
		pts[n++][1] = h1 + 0.06 - sqrt(0.06 * 0.06 - dx * dx);
	}
	for (int i = 0; i <= 40; i++) { /* outer gap 0.195 .. 0.795, points 0.3 .. 0.7 */
		double x = 0.3 + 0.01 * i, dx = x - 0.5;
		pts[n][0] = x;
		pts[n++][1] = h2 + 0.3 - sqrt(0.3 * 0.3 - dx * dx);
	}
	fprintf(f,
		"# vtk DataFile Version 3.0\nmpf snapshot t=%.6f step=%d case=rise\nASCII\nDATASET POLYDATA\n"
		"POINTS %d double\n",
		t, k, n);
	for (int i = 0; i < n; i++)
		fprintf(f, "%.12g %.12g 0\n", pts[i][0], pts[i][1]);
	fprintf(f, "POINT_DATA %d\nSCALARS type int 1\nLOOKUP_TABLE default\n", n);
	for (int i = 0; i < n; i++)
		fputs("0\n", f);
	fputs("SCALARS surface int 1\nLOOKUP_TABLE default\n", f);
	for (int i = 0; i < n; i++)
		fputs("1\n", f);
	fclose(f);
}

static void test_menisci_rate(void **state)
{
	(void)state;
	const char *path = tmp_write("rise.ini",
				     TABLE1 "fluid_rect = 0 0 0.8 0.6\ngravity = 0 -1\nt_end = 6\n\n"
					    "[verify]\nmethod = menisci\nrealisations = 1\ninner_gap = 0.035 0.155\n"
					    "outer_gap = 0.195 0.795\nwall_margin = 0.032\navg_window = 1.0\n");
	struct vv_case vc;
	struct mpf_error err = { 0 };
	assert_int_equal(vv_case_load(&vc, path, "full", &err), MPF_OK);
	char dir[512], data[512];
	snprintf(dir, sizeof dir, "%s/run", tmp_dir());
	snprintf(data, sizeof data, "%s/data", tmp_dir());
	assert_int_equal(vv_mkdirs(dir), 0);
	assert_int_equal(vv_mkdirs(data), 0);
	for (int k = 1; k <= 120; k++) {
		double t = 0.05 * k, h2 = 0.45 - 0.004 * t;
		write_menisci_snap(dir, k, t, h2 + 0.4 + 0.02 * t, h2);
	}
	struct vv_run run = { .ok = 1, .found = 1, .t = 6 };
	snprintf(run.dir, sizeof run.dir, "%s", dir);
	snprintf(run.variant, sizeof run.variant, "s1");
	struct vv_bench b = { .run_sigma = calloc(1, sizeof(double)) };
	assert_non_null(b.run_sigma);
	struct vv_checks ck = { 0 };
	assert_int_equal(vv_judge_menisci(&vc, &run, 1, data, &b, &ck, &err), MPF_OK);
	double rho = 1.0, dh = 0.4 + 0.02 * 5.5, sigma = rho * 1.0 * dh / (1.0 / 0.06 - 1.0 / 0.3);
	const struct vv_item *rate = vv_get(&b, "h_rate_second_half"), *h = vv_get(&b, "h1_minus_h2");
	assert_non_null(rate);
	assert_non_null(h);
	print_message("  synthetic rise: sigma %.6f (Eq. 14: %.6f), h1 - h2 %.6f, rate %.6f\n", b.sigma, sigma, h->v,
		      rate->v);
	assert_true(fabs(rate->v - 0.02) < 1e-6);
	assert_true(fabs(h->v - dh) < 1e-6);
	assert_true(fabs(b.sigma - sigma) < 1e-3 * sigma);
	int seen = 0;
	for (size_t i = 0; i < ck.n; i++)
		if (strstr(ck.c[i].name, "equilibrium")) {
			seen = 1;
			assert_false(ck.c[i].pass);
		}
	assert_true(seen);
	char hist[600], line[256];
	snprintf(hist, sizeof hist, "%s/rise_history.csv", data);
	FILE *f = fopen(hist, "r");
	assert_non_null(f);
	int rows = 0;
	while (fgets(line, sizeof line, f))
		rows += line[0] == 's';
	fclose(f);
	assert_int_equal(rows, 120);
	vv_bench_free(&b);
	free(ck.c);
	/* a run that ended at t = 4 (an adaptive end): the window is [3, 4], where it
	   ended, and the rate is over [2, 4] */
	run.t = 4;
	run.settled_end = 1;
	struct vv_bench b4 = { .run_sigma = calloc(1, sizeof(double)) };
	struct vv_checks ck4 = { 0 };
	assert_non_null(b4.run_sigma);
	assert_int_equal(vv_judge_menisci(&vc, &run, 1, data, &b4, &ck4, &err), MPF_OK);
	h = vv_get(&b4, "h1_minus_h2");
	assert_non_null(h);
	assert_true(fabs(h->v - (0.4 + 0.02 * 3.5)) < 1e-6);
	vv_bench_free(&b4);
	free(ck4.c);
}

/* The film judge on two synthetic realisations, one whose stress stays at 0.1 while its
   energy is 0.065 (a strained surface), one with both at 0.065 (a liquid's): sigma is
   their mean, its error takes their scatter (K = 2: |a - b| / 2), and the per-
   realisation energies and stress - energy differences are reported. */
static void test_film_states(void **state)
{
	(void)state;
	const char *path = tmp_write("film.ini",
				     TABLE1 "fluid_rect = 0 0 0.4 0.3\nperiodic_x = 0 0.4\nt_end = 2.5\n\n"
					    "[verify]\nmethod = film\nrealisations = 2\navg_window = 1.0\n");
	struct vv_case vc;
	struct mpf_error err = { 0 };
	assert_int_equal(vv_case_load(&vc, path, "full", &err), MPF_OK);
	double stress[2] = { 0.1, 0.065 }, energy = 0.065, Lx = 0.4;
	struct vv_run run[2] = { { .ok = 1, .found = 1 }, { .ok = 1, .found = 1 } };
	char data[512];
	snprintf(data, sizeof data, "%s/data", tmp_dir());
	assert_int_equal(vv_mkdirs(data), 0);
	for (int k = 0; k < 2; k++) {
		snprintf(run[k].dir, sizeof run[k].dir, "%s/s%d", tmp_dir(), k + 1);
		snprintf(run[k].variant, sizeof run[k].variant, "s%d", k + 1);
		assert_int_equal(vv_mkdirs(run[k].dir), 0);
		char name[64], *text = malloc(1 << 16);
		assert_non_null(text);
		size_t at = (size_t)snprintf(text, 1 << 16, "t,pixx,piyy,es,ep,n_surf\n");
		for (int q = 0; q <= 250; q++) /* pixx carries the stress, es + ep the energy */
			at += (size_t)snprintf(text + at, (1 << 16) - at, "%g,%.12g,0,%.12g,%.12g,%d\n", 0.01 * q,
					       -stress[k] * 2 * Lx, 0.75 * energy * 2 * Lx, 0.25 * energy * 2 * Lx,
					       90 + 2 * k);
		snprintf(name, sizeof name, "s%d/series.csv", k + 1);
		tmp_write(name, text);
		free(text);
	}
	struct vv_bench b = { .run_sigma = calloc(2, sizeof(double)) };
	assert_non_null(b.run_sigma);
	struct vv_checks ck = { 0 };
	assert_int_equal(vv_judge_film(&vc, run, 2, data, &b, &ck, &err), MPF_OK);
	print_message("  synthetic film: sigma %.6f +- %.6f; %s\n", b.sigma, b.sigma_err, b.summary);
	assert_true(fabs(b.sigma - 0.0825) < 1e-9);
	assert_true(fabs(b.sigma_err - 0.0175) < 1e-9);
	const struct vv_item *en = vv_get(&b, "surface_energy_k"), *ex = vv_get(&b, "stress_minus_energy_k");
	assert_non_null(en);
	assert_non_null(ex);
	assert_int_equal((int)en->n, 2);
	assert_int_equal((int)ex->n, 2);
	const struct vv_item *sp = vv_get(&b, "surface_particles_per_length_k");
	assert_non_null(sp);
	for (int k = 0; k < 2; k++) {
		assert_true(fabs(en->a[k] - energy) < 1e-9);
		assert_true(fabs(ex->a[k] - (stress[k] - energy)) < 1e-9);
		assert_true(fabs(sp->a[k] - (90 + 2 * k) / (2 * Lx)) < 1e-9);
	}
	vv_bench_free(&b);
	free(ck.c);
}

/* The regression gate's statistics: k(nu) is Student's two-sided quantile, the normal
   one's three standard errors for infinite nu; Welch's degrees of freedom. */
static void test_gate_k(void **state)
{
	(void)state;
	double kinf = vv_gate_k(0.0027, INFINITY);
	assert_true(fabs(kinf - 3.0) < 1e-3);
	/* fewer degrees of freedom, heavier tails: k grows, and tends to the normal one */
	assert_true(vv_gate_k(0.0027, 4) > vv_gate_k(0.0027, 8));
	assert_true(vv_gate_k(0.0027, 8) > vv_gate_k(0.0027, 1e6));
	assert_true(fabs(vv_gate_k(0.0027, 1e6) - kinf) < 1e-3);
	/* P(|t_4| > k) = alpha: the quantile is the one of that level */
	assert_true(vv_gate_k(0.0027, 4) > 6.0 && vv_gate_k(0.0027, 4) < 7.5);
	assert_true(isnan(vv_gate_k(0, 4)) && isnan(vv_gate_k(0.0027, 0)));
	/* Welch: two equal errors of 2 dof each give 4; an infinite side adds nothing;
	   both infinite, infinite */
	assert_true(fabs(vv_gate_welch(1, 2, 1, 2) - 4) < 1e-12);
	assert_true(fabs(vv_gate_welch(1, 2, 1, INFINITY) - 8) < 1e-12);
	assert_true(isinf(vv_gate_welch(1, INFINITY, 2, INFINITY)));
}

/* vv methods on a small fixture of row.csv files: the realisations' relative scatter of a
   (model, scene) from its seed pairs joins each row's error, the film of the same model,
   integrator, l0 and r_es is the reference, Table 1's l0 = 0.01 many-body runs repeat as
   resolution rows, and a run folder with a case.txt gets the theory reference of its case
   (none for CSF). The expected numbers are the shell collect's on the same rows. A row
   with a field missing is an error naming the file and line. */
static void mk(const char *rel)
{
	char cmd[512];
	snprintf(cmd, sizeof cmd, "mkdir -p %s/%s", tmp_dir(), rel);
	assert_int_equal(system(cmd), 0);
}

static void test_methods_collect(void **state)
{
	(void)state;
	const char *out_rel = "mstudy";
	mk("mstudy/methods/calibration/manybody_s1");
	mk("mstudy/methods/bulk_a");
	mk("mstudy/methods/bulk_b");
	mk("mstudy/methods/bulk_csf");
	tmp_write(
		"mstudy/methods/calibration/row.csv",
		"calibration,film,manybody,full_implicit,0.01,0.001,0.032,nan,0.01,1,film_stress,ok,none,nan,0.0752,0.0021,65.1,3600000,0.74,0.05,0.001,1e-13,0.01,nan,0.001,0.0001,0.002,0.0002,methods/calibration/manybody_s1\n"
		"calibration,film,manybody,full_implicit,0.01,0.001,0.032,nan,0.01,2,film_stress,ok,none,nan,0.0851,0.0019,64.2,3600000,0.73,0.05,0.001,1e-13,0.01,nan,0.001,0.0001,0.002,0.0002,methods/calibration/manybody_s2\n");
	tmp_write(
		"mstudy/methods/bulk_a/row.csv",
		"bulk,drop_rest,manybody,full_implicit,0.01,0.001,0.032,0.2,0.01,1,laplace,ok,none,nan,0.101,0.002,50,3700000,0.7,0.05,0.001,1e-13,0.01,0.99,0.5,0.01,0.9,0.02,methods/bulk_a\n");
	tmp_write(
		"mstudy/methods/bulk_b/row.csv",
		"bulk,drop_rest,manybody,full_implicit,0.01,0.001,0.032,0.2,0.01,2,laplace,ok,none,nan,0.109,0.002,51,3700000,0.7,0.05,0.001,1e-13,0.01,0.99,0.54,0.01,0.95,0.02,methods/bulk_b\n");
	tmp_write(
		"mstudy/methods/bulk_csf/row.csv",
		"bulk,drop_rest,csf,symplectic,0.01,0.001,0.032,0.1,0.14,1,laplace,ok,none,nan,0.071,0.004,9,900000,0.7,0.05,0.001,1e-13,0.01,0.99,0.7,0.04,0.8,0.03,methods/bulk_csf\n");
	tmp_write("mstudy/methods/calibration/manybody_s1/case.txt", TABLE1 "fluid_disk = 0 0 0.05\nt_end = 1\n");
	tmp_write("mstudy/methods/bulk_csf/case.txt",
		  TABLE1 "fluid_disk = 0 0 0.05\nt_end = 1\nsurface_model = csf\ncsf_sigma = 0.14\n");
	char out[300];
	snprintf(out, sizeof out, "%s/%s", tmp_dir(), out_rel);
	size_t n = 0;
	struct mpf_error err = { 0 };
	tmp_write("mstudy/table1.ini", TABLE1);
	char table1[300];
	snprintf(table1, sizeof table1, "%s/mstudy/table1.ini", tmp_dir());
	assert_int_equal(vv_methods_collect(out, table1, 2, &n, &err), MPF_OK);
	assert_int_equal(n, 7); /* five rows, the calibration film of seed 1 and bulk_a again as resolution */
	char path[400];
	snprintf(path, sizeof path, "%s/methods.csv", out);
	struct data_text t;
	assert_int_equal(data_text_read(path, &t, &err), MPF_OK);
	int cd = data_text_col(&t, "dir"), ce = data_text_col(&t, "experiment"), cr = data_text_col(&t, "sigma_ref"),
	    cre = data_text_col(&t, "sigma_ref_err"), cs = data_text_col(&t, "sigma_err"),
	    cl = data_text_col(&t, "real_sd_rel"), cts = data_text_col(&t, "theory_stress"),
	    cet = data_text_col(&t, "err_theory"), cef = data_text_col(&t, "err_ref");
	assert_true(cd >= 0 && ce >= 0 && cr >= 0 && cre >= 0 && cs >= 0 && cl >= 0 && cts >= 0 && cet >= 0 &&
		    cef >= 0);
	int seen = 0, res = 0;
	for (size_t i = 0; i < t.n; i++) {
		const char *d = data_text_get(&t, i, cd);
		res += !strcmp(data_text_get(&t, i, ce), "resolution");
		if (!strcmp(d, "methods/bulk_a") && strcmp(data_text_get(&t, i, ce), "resolution")) {
			/* rel = sqrt(var / mean^2) of 0.101 and 0.109; err = sqrt(0.002^2 + (rel 0.101)^2) */
			assert_true(fabs(data_text_num(&t, i, cl) - 0.0538748) < 1e-7);
			assert_true(fabs(data_text_num(&t, i, cs) - 0.00579727) < 1e-8);
			/* the two calibration films: mean 0.08015, sqrt(max(sd^2, mean err^2) / 2) */
			assert_true(fabs(data_text_num(&t, i, cr) - 0.08015) < 1e-9);
			assert_true(fabs(data_text_num(&t, i, cre) - 0.00515761) < 1e-8);
			assert_true(fabs(data_text_num(&t, i, cef) - fabs(0.101 / 0.08015 - 1)) < 1e-5);
			assert_true(isnan(data_text_num(&t, i, cts))); /* no case.txt in its folder */
			seen |= 1;
		}
		if (!strcmp(d, "methods/calibration/manybody_s1")) {
			double ts = data_text_num(&t, i, cts);
			assert_true(ts > 0.05 && ts < 0.12); /* the face's stress, 0.0757 in docs/theory.md */
			assert_true(fabs(data_text_num(&t, i, cet) - fabs(0.0752 / ts - 1)) < 1e-4);
			seen |= 2;
		}
		if (!strcmp(d, "methods/bulk_csf")) {
			assert_true(isnan(data_text_num(&t, i, cts)) && isnan(data_text_num(&t, i, cet)));
			seen |= 4;
		}
	}
	assert_int_equal(seen, 7);
	assert_int_equal(res, 2);
	data_text_free(&t);
	/* Table 1 read from its file: at another l0 no row is Table 1's, none repeats */
	tmp_write("mstudy/table1_l0.ini", "dt = 0.001\nl0 = 0.02\nres = 0.032\n");
	snprintf(table1, sizeof table1, "%s/mstudy/table1_l0.ini", tmp_dir());
	assert_int_equal(vv_methods_collect(out, table1, 0, &n, &err), MPF_OK);
	assert_int_equal(n, 5);
	/* a table without res is an error naming the file and key */
	tmp_write("mstudy/table1_nores.ini", "dt = 0.001\nl0 = 0.01\n");
	snprintf(table1, sizeof table1, "%s/mstudy/table1_nores.ini", tmp_dir());
	assert_int_not_equal(vv_methods_collect(out, table1, 0, &n, &err), MPF_OK);
	assert_non_null(strstr(err.msg, "table1_nores.ini: key 'res'"));
	snprintf(table1, sizeof table1, "%s/mstudy/table1.ini", tmp_dir());
	err = (struct mpf_error){ 0 };
	/* a row with a field missing */
	tmp_write("mstudy/methods/bulk_b/row.csv", "bulk,drop_rest,manybody\n");
	assert_int_not_equal(vv_methods_collect(out, table1, 0, &n, &err), MPF_OK);
	assert_non_null(strstr(err.msg, "bulk_b/row.csv:1"));
}

/* gate.ini, paper.ini and a case's [verify] section are read as the solver reads its case
   files: a directory or a file past CASE_MAX_BYTES is refused with the reason (before, a
   directory loaded as an empty table, and a FIFO would have waited for a writer), and so
   is a line longer than libinih's buffer (make fuzz: a long comment's tail was read as a
   key of its own, on a line the file does not have) */
static void test_table_guards(void **state)
{
	(void)state;
	struct vv_table *t = malloc(sizeof *t);
	assert_non_null(t);
	struct mpf_error err = { 0 };
	assert_int_not_equal(vv_table_load(t, "/tmp", &err), MPF_OK);
	assert_non_null(strstr(err.msg, "a directory"));
	char *big = malloc(CASE_MAX_BYTES + 2);
	assert_non_null(big);
	memset(big, '#', CASE_MAX_BYTES + 1);
	big[CASE_MAX_BYTES + 1] = 0;
	const char *path = tmp_write("big.ini", big);
	free(big);
	err = (struct mpf_error){ 0 };
	assert_int_not_equal(vv_table_load(t, path, &err), MPF_OK);
	assert_non_null(strstr(err.msg, "larger than"));
	char text[400];
	snprintf(text, sizeof text, "#%0198d x = 1\n[band]\nsigma_min = 0.033\nsigma_max = 0.048\n", 0);
	err = (struct mpf_error){ 0 };
	assert_int_not_equal(vv_table_load_text(t, text, "a/paper.ini", &err), MPF_OK);
	assert_non_null(strstr(err.msg, "a/paper.ini:1: "));
	assert_non_null(strstr(err.msg, "line longer than"));
	struct vv_case vc;
	err = (struct mpf_error){ 0 };
	assert_int_not_equal(vv_case_load(&vc, "/tmp", "full", &err), MPF_OK);
	assert_non_null(strstr(err.msg, "a directory"));
	free(t);
}

/* Against the paper: the drop's period against Eq. (12) at the paper's sigma, a length the
   paper gives against ours of its name, the half-gap sigma against the paper's sigma, each
   within [band] match_rel; no paper value, no entry; no match_rel, no verdict. */
static void test_paper_match(void **state)
{
	(void)state;
	struct mpf_error err = { 0 };
	struct vv_table *paper = calloc(1, sizeof *paper);
	assert_int_equal(vv_table_load(paper,
				       tmp_write("paper.ini", "[droplet_oscillation]\nsigma = 0.044\n"
							      "[capillary_rise]\nsigma = 0.041\nh1_minus_h2 = 0.54\n"
							      "[band]\nmatch_rel = 0.10\n"),
				       &err),
			 MPF_OK);
	struct vv_bench b[3];
	memset(b, 0, sizeof b);
	strcpy(b[0].name, "droplet_oscillation");
	strcpy(b[0].method, "oscillation");
	b[0].sigma = 0.1;
	vv_put(&b[0], "period", 1.9);
	vv_put(&b[0], "density", 1.0);
	vv_put(&b[0], "radius_equivalent", 0.3);
	strcpy(b[1].name, "capillary_rise");
	strcpy(b[1].method, "menisci");
	b[1].sigma = 0.082;
	vv_put(&b[1], "h1_minus_h2", 0.60);
	vv_put(&b[1], "sigma_half_gaps", 0.0415);
	strcpy(b[2].name, "film");
	strcpy(b[2].method, "film");
	struct json_object *o[3];
	for (int k = 0; k < 3; k++) {
		o[k] = json_object_new_object();
		vv_paper_match(o[k], &b[k], paper);
	}
	struct json_object *m, *x, *v;
	assert_true(json_object_object_get_ex(o[0], "paper_match", &m) && json_object_object_get_ex(m, "period", &x));
	assert_true(json_object_object_get_ex(x, "paper", &v));
	assert_true(fabs(json_object_get_double(v) - vv_eq12_period(0.044, 1.0, 0.3)) < 1e-8);
	assert_true(json_object_object_get_ex(x, "off", &v));
	assert_true(fabs(json_object_get_double(v) - (1.9 / vv_eq12_period(0.044, 1.0, 0.3) - 1)) < 1e-8);
	assert_true(json_object_object_get_ex(x, "matches", &v) && json_object_get_boolean(v)); /* -5.4 % */
	assert_true(json_object_object_get_ex(o[0], "sigma_over_paper", &v));
	assert_true(fabs(json_object_get_double(v) - 0.1 / 0.044) < 1e-8);
	assert_true(json_object_object_get_ex(o[1], "paper_match", &m));
	assert_true(json_object_object_get_ex(m, "h1_minus_h2", &x) && json_object_object_get_ex(x, "matches", &v));
	assert_false(json_object_get_boolean(v)); /* +11 % */
	assert_true(json_object_object_get_ex(m, "sigma_half_gaps", &x) && json_object_object_get_ex(x, "matches", &v));
	assert_true(json_object_get_boolean(v)); /* +1.2 % */
	assert_false(json_object_object_get_ex(o[2], "paper_match", &m));
	assert_false(json_object_object_get_ex(o[2], "sigma_over_paper", &m));
	/* without match_rel the comparison stands and the verdict is null */
	assert_int_equal(vv_table_load(paper, tmp_write("paper.ini", "[droplet_oscillation]\nsigma = 0.044\n"), &err),
			 MPF_OK);
	json_object_put(o[0]);
	o[0] = json_object_new_object();
	vv_paper_match(o[0], &b[0], paper);
	assert_true(json_object_object_get_ex(o[0], "paper_match", &m) && json_object_object_get_ex(m, "period", &x));
	assert_true(json_object_object_get_ex(x, "matches", &v) && v == NULL);
	for (int k = 0; k < 3; k++)
		json_object_put(o[k]);
	for (int k = 0; k < 3; k++)
		free(b[k].it);
	free(paper);
}

/* The readers from text (tests, make fuzz) read as the readers of files do: the suite's
   case files, for both subsets, and its reference tables to the same structure; an
   error names the name given for the file, with the line and the key */
static void test_load_text(void **state)
{
	(void)state;
	static struct vv_case a, b;
	static struct vv_table ta, tb;
	const char *files[] = { "verify/capillary_pressure.ini",
				"verify/capillary_rise.ini",
				"verify/droplet_oscillation.ini",
				"verify/film.ini",
				"reference/gate.ini",
				"reference/paper.ini" };
	struct mpf_error err = { 0 };
	for (size_t f = 0; f < sizeof files / sizeof files[0]; f++) {
		char path[600], why[300];
		snprintf(path, sizeof path, "%s/%s", SRCDIR, files[f]);
		char *text = case_read_file(path, why, sizeof why);
		if (!text)
			fail_msg("%s", why);
		if (f < 4) {
			for (int ci = 0; ci < 2; ci++) {
				const char *subset = ci ? "ci" : "full";
				if (vv_case_load(&a, path, subset, &err) ||
				    vv_case_load_text(&b, text, path, subset, &err))
					fail_msg("%s", err.msg);
				assert_memory_equal(&a, &b, sizeof a);
			}
		} else {
			if (vv_table_load(&ta, path, &err) || vv_table_load_text(&tb, text, path, &err))
				fail_msg("%s", err.msg);
			assert_true(ta.n > 0);
			assert_memory_equal(&ta, &tb, sizeof ta);
		}
		free(text);
	}
	assert_int_not_equal(
		vv_case_load_text(&b, case_text("method = film\navg_window = 1\nbogus = 1\n"), "a/b.ini", "full", &err),
		MPF_OK);
	assert_non_null(strstr(err.msg, "[verify] key 'bogus': unknown key"));
	assert_int_equal(strncmp(err.msg, "a/b.ini:", 8), 0);
	err = (struct mpf_error){ 0 };
	assert_int_not_equal(vv_table_load_text(&tb, "[regression]\nk_sd = 4\nslack = 2\n", "a/gate.ini", &err),
			     MPF_OK);
	assert_string_equal(err.msg, "a/gate.ini:3: unknown key 'slack' in section [regression]");
	/* the same text under another name is a table of any keys */
	assert_int_equal(vv_table_load_text(&tb, "[regression]\nk_sd = 4\nslack = 2\n", "a/paper.ini", &err), MPF_OK);
	assert_string_equal(vv_table_get(&tb, "regression", "slack"), "2");
}

/* Regression: a gate line holds a new draw within k(nu) sqrt(se_rec^2 + se_new^2) of the
   recorded value; a reported line is shown and never fails the gate; an old-form or
   missing line fails; a passing check recorded as "pass" must keep passing; a failing
   count must keep failing. Reproduction: band and ratio. Consistency: where the
   subset measures it; the energy route's two-sample test. */
static void test_gate(void **state)
{
	(void)state;
	struct mpf_error err = { 0 };
	struct vv_table *gate = calloc(1, sizeof *gate), *paper = calloc(1, sizeof *paper);
	assert_int_equal(vv_table_load(paper,
				       tmp_write("paper.ini", "[band]\nsigma_min = 0.033\nsigma_max = 0.048\n"
							      "max_over_min = 1.25\n"),
				       &err),
			 MPF_OK);
	/* a: se 0.0002 with infinite dof, tol = 3 sqrt(2) 0.0002 = 0.000849 when the new se
	   is the same; b reported */
	const char *g = tmp_write("gate.ini",
				  "[regression]\nenforced = ci\nalpha = 0.0027\nmax_rel = 0.05\nk_sd = 4\n"
				  "rel_floor = 0.01\n[reproduction]\nbenchmarks = a b\n[expected.ci]\n"
				  "a.sigma = 0.040 0.0002 inf gate\nb.sigma = 0.045 0.003 2 report\na.k1 = pass\n");
	assert_int_equal(vv_table_load(gate, g, &err), MPF_OK);
	struct vv_bench b[2];
	memset(b, 0, sizeof b);
	strcpy(b[0].name, "a");
	strcpy(b[1].name, "b");
	b[0].sigma = 0.0408; /* 0.0008 < 0.000849 */
	b[0].redraw_se = 0.0002;
	b[0].redraw_dof = INFINITY;
	b[1].sigma = 0.010; /* beyond k(4) sqrt(2) 0.003 = 0.028, but a reported line */
	b[1].redraw_se = 0.003;
	b[1].redraw_dof = 2;
	struct vv_checks ck = { 0 };
	vv_check_add(&ck, "a.k1", 1e-15, 0, 1e-12, 1, "round-off");
	struct vv_gate r;
	assert_int_equal(vv_gate_apply(gate, paper, "ci", b, 2, &ck, &r, &err), MPF_OK);
	assert_true(r.regression_pass);
	assert_true(r.regression_enforced);
	assert_int_equal(r.nlines, 2);
	assert_true(r.lines[0].gate && r.lines[0].pass);
	assert_true(fabs(r.lines[0].tol - 3.0 * sqrt(2.0) * 0.0002) < 1e-6);
	assert_true(!r.lines[1].gate && !r.lines[1].pass);
	/* the tolerance takes the new run's own error: a noisier redraw is allowed more */
	b[0].sigma = 0.0410;
	assert_int_equal(vv_gate_apply(gate, paper, "ci", b, 2, &ck, &r, &err), MPF_OK);
	assert_false(r.regression_pass);
	assert_non_null(strstr(r.failures[0], "a.sigma = 0.041 outside"));
	b[0].redraw_se = 0.0003;
	assert_int_equal(vv_gate_apply(gate, paper, "ci", b, 2, &ck, &r, &err), MPF_OK);
	assert_true(r.regression_pass);
	/* a subset not listed under enforced: judged, not enforced */
	assert_int_equal(vv_gate_apply(gate, paper, "full", b, 2, &ck, &r, &err), MPF_OK);
	assert_false(r.regression_enforced);
	assert_string_equal(r.failures[0], "a.sigma: not recorded");
	b[0].sigma = 0.040;
	b[1].sigma = 0.045;

	/* a pooled check is held to its recorded value only when every recorded benchmark was
	   judged: with b judged alone, all.pool = 5 (recorded 1 +- 0.5) does not count */
	struct vv_table *gp = calloc(1, sizeof *gp);
	assert_int_equal(
		vv_table_load(gp,
			      tmp_write("gatep.ini", "[regression]\nalpha = 0.0027\nk_sd = 4\n[reproduction]\n"
						     "benchmarks = a b\n[expected.ci]\na.sigma = 0.040 0.002 2 gate\n"
						     "b.sigma = 0.045 0.001 2 gate\nall.pool = 1 0.5\n"),
			      &err),
		MPF_OK);
	struct vv_checks cp = { 0 };
	vv_check_add(&cp, "all.pool", 5.0, 0, 10.0, 1, "pooled");
	assert_int_equal(vv_gate_apply(gp, paper, "ci", b + 1, 1, &cp, &r, &err), MPF_OK);
	assert_true(r.regression_pass);
	assert_int_equal(vv_gate_apply(gp, paper, "ci", b, 2, &cp, &r, &err), MPF_OK);
	assert_false(r.regression_pass);
	assert_non_null(strstr(r.failures[0], "all.pool = 5 outside"));
	free(cp.c);
	cp = (struct vv_checks){ 0 };
	/* a line in the old form "value tolerance" is not taken: record it afresh */
	assert_int_equal(vv_table_load(gp,
				       tmp_write("gateo.ini", "[regression]\nalpha = 0.0027\n[reproduction]\n"
							      "benchmarks = a\n[expected.ci]\na.sigma = 0.040 0.002\n"),
				       &err),
			 MPF_OK);
	assert_int_equal(vv_gate_apply(gp, paper, "ci", b, 1, &cp, &r, &err), MPF_OK);
	assert_false(r.regression_pass);
	assert_non_null(strstr(r.failures[0], "record it afresh"));
	free(gp);

	/* checks: a recorded pass that fails, and an unrecorded check */
	ck.c[0].pass = 0;
	vv_check_add(&ck, "b.k2", 3.0, 0, 1.0, 1, "new");
	assert_int_equal(vv_gate_apply(gate, paper, "ci", b, 2, &ck, &r, &err), MPF_OK);
	assert_false(r.regression_pass);
	assert_int_equal(r.nfail, 2);
	assert_non_null(strstr(r.failures[0], "a.k1"));
	assert_string_equal(r.failures[1], "b.k2: not recorded");
	assert_true(r.reproduction_pass);
	b[0].sigma = 0.034; /* in the band, but 0.045 / 0.034 = 1.32 > 1.25 */
	assert_int_equal(vv_gate_apply(gate, paper, "ci", b, 2, &ck, &r, &err), MPF_OK);
	assert_false(r.reproduction_pass);
	assert_string_equal(r.verdict, "NOT REPRODUCED");
	assert_non_null(strstr(r.reasons[0], "max/min"));

	/* consistency: enforced where the subset measures it (full here), max/min of the
	   listed sigmas; the energy route's two-sample test in both subsets */
	assert_int_equal(
		vv_table_load(gate,
			      tmp_write("gate.ini", "[regression]\nk_sd = 4\nrel_floor = 0.01\n"
						    "alpha = 0.0027\nmax_rel = 0.05\n[consistency]\nenforced = yes\n"
						    "subsets = full\nbenchmarks = a b\nmax_over_min = 1.25\n"
						    "[consistency_energy]\nenforced = yes\nsubsets = full ci\n"
						    "benchmarks = a b\n[reproduction]\nbenchmarks = a b\n"),
			      &err),
		MPF_OK);
	b[0].sigma = 0.040;
	b[1].sigma = 0.049;
	assert_int_equal(vv_gate_apply(gate, paper, "full", b, 2, &ck, &r, &err), MPF_OK);
	assert_true(r.consistency_enforced && r.consistency_measured && r.consistency_pass);
	assert_true(fabs(r.consistency_ratio - 1.225) < 1e-12);
	b[1].sigma = 0.051;
	assert_int_equal(vv_gate_apply(gate, paper, "full", b, 2, &ck, &r, &err), MPF_OK);
	assert_false(r.consistency_pass);
	assert_int_equal(vv_gate_apply(gate, paper, "ci", b, 2, &ck, &r, &err), MPF_OK);
	assert_true(!r.consistency_measured && r.consistency_pass);
	/* a sigma at or below zero (a rise that did not rise) fails, named, and a ratio of
	   mixed signs (0.040 / -0.0002 = -200, below the limit) cannot pass it */
	b[1].sigma = -0.0002;
	assert_int_equal(vv_gate_apply(gate, paper, "full", b, 2, &ck, &r, &err), MPF_OK);
	assert_false(r.consistency_pass);
	assert_true(r.nconsist >= 1 && strstr(r.consist[r.nconsist - 1], "b: sigma -0.0002 is not positive"));
	assert_false(r.reproduction_pass);
	b[1].sigma = 0.051;
	/* the energy route: 0.0650 +- 0.0002 against 0.0652 +- 0.0001, both of infinite dof:
	   0.0002 within 3 sqrt(5e-8) = 0.00067 passes; 0.0660 does not */
	assert_int_equal(vv_put(&b[0], "sigma_energy", 0.0650), 0);
	assert_int_equal(vv_put(&b[0], "sigma_energy_err", 0.0002), 0);
	assert_int_equal(vv_put_redraw(&b[0], "sigma_energy", 0.0002, INFINITY), 0);
	assert_int_equal(vv_put(&b[1], "sigma_energy", 0.0652), 0);
	assert_int_equal(vv_put(&b[1], "sigma_energy_err", 0.0001), 0);
	assert_int_equal(vv_put_redraw(&b[1], "sigma_energy", 0.0001, INFINITY), 0);
	assert_int_equal(vv_gate_apply(gate, paper, "ci", b, 2, &ck, &r, &err), MPF_OK);
	assert_true(r.energy_measured && r.energy_enforced && r.energy_pass);
	assert_true(fabs(r.energy_tol - 3.0 * sqrt(5e-8)) < 1e-5);
	((struct vv_item *)vv_get(&b[1], "sigma_energy"))->v = 0.0660;
	assert_int_equal(vv_gate_apply(gate, paper, "ci", b, 2, &ck, &r, &err), MPF_OK);
	assert_false(r.energy_pass);
	((struct vv_item *)vv_get(&b[1], "sigma_energy"))->v = 0.0652;
	/* judged alone (make verify-a), the route cannot be compared: not measured, not failed */
	assert_int_equal(vv_gate_apply(gate, paper, "ci", b, 1, &ck, &r, &err), MPF_OK);
	assert_true(!r.energy_measured && r.energy_pass);
	assert_non_null(strstr(r.energy_note, "not both judged"));

	/* the theory reference: each listed energy route against it, two-sample; a route
	   0.0650 +- 0.0002 (inf dof) against 0.0653 +- 0.0001 (5 dof): Welch nu =
	   (4e-8 + 1e-8)^2 / (1e-16 / 5) = 125, k(125) = 3.1, tol = 3.1 sqrt(5e-8) = 0.0007:
	   pass; at 0.0640, 0.0013 apart: fail. Stress routes: sigma / stress. Not listed in
	   the subset: not measured, and passing */
	struct vv_table *gt = calloc(1, sizeof *gt);
	assert_non_null(gt);
	assert_int_equal(
		vv_table_load(gt,
			      tmp_write("gatet.ini", "[regression]\nalpha = 0.0027\n[theory]\n"
						     "enforced = yes\nsubsets = full ci\nbenchmarks = a\nstarts = 6\n"
						     "[reproduction]\nbenchmarks = a b\n"),
			      &err),
		MPF_OK);
	struct vv_theory th = { .computed = 1,
				.starts = 6,
				.energy = 0.0653,
				.energy_se = 0.0001,
				.energy_nu = 5,
				.stress = 0.08,
				.stress_se = 0.004 };
	vv_gate_theory(gt, "ci", b, 2, &th, &r);
	assert_true(r.theory_measured && r.theory_enforced && r.theory_pass);
	assert_int_equal(r.ntheory, 1);
	assert_true(fabs(r.theory_lines[0].nu - 125) < 1e-6);
	assert_true(fabs(r.theory_lines[0].diff + 0.0003) < 1e-12);
	assert_true(r.theory_lines[0].tol > 0.00068 && r.theory_lines[0].tol < 0.00072);
	assert_int_equal(r.nstress, 2);
	assert_true(fabs(r.stress_lines[1].ratio - 0.051 / 0.08) < 1e-12);
	((struct vv_item *)vv_get(&b[0], "sigma_energy"))->v = 0.0640;
	vv_gate_theory(gt, "ci", b, 2, &th, &r);
	assert_false(r.theory_pass);
	assert_non_null(strstr(r.theory_note, "a 0.06400"));
	/* no reference computed: fails where measured, says why */
	th.computed = 0;
	vv_gate_theory(gt, "full", b, 2, &th, &r);
	assert_false(r.theory_pass);
	assert_non_null(strstr(r.theory_note, "not computed"));
	/* a benchmark left out of this judge is not held (make verify-film judges the film
	   alone); when none is judged the test is not measured */
	th.computed = 1;
	assert_int_equal(
		vv_table_load(gt,
			      tmp_write("gatet.ini", "[regression]\nalpha = 0.0027\n[theory]\n"
						     "enforced = yes\nsubsets = full\nbenchmarks = c\nstarts = 6\n"
						     "[reproduction]\nbenchmarks = a b\n"),
			      &err),
		MPF_OK);
	vv_gate_theory(gt, "full", b, 2, &th, &r);
	assert_true(r.theory_pass && !r.theory_measured);
	assert_non_null(strstr(r.theory_note, "c: not judged"));
	/* and then the judge has no case to compute the reference from: still not measured
	   (make verify-droplet_oscillation used to fail on "not computed") */
	th.computed = 0;
	vv_gate_theory(gt, "full", b, 2, &th, &r);
	assert_true(r.theory_pass && !r.theory_measured);
	th.computed = 1;
	vv_gate_theory(gt, "ci", b, 2, &th, &r);
	assert_true(!r.theory_measured && r.theory_pass);
	((struct vv_item *)vv_get(&b[0], "sigma_energy"))->v = 0.0650;
	free(gt);

	/* the record rule: "value se dof role"; a line gates when k(2 nu) sqrt(2) se is at
	   most max_rel of the value. a: 3 sqrt(2) 0.0002 = 0.00085 < 5% of 0.040: gate.
	   b: k(4) sqrt(2) 0.002 = 0.019 > 5% of 0.051: report. */
	b[0].redraw_se = 0.0002;
	b[0].redraw_dof = INFINITY;
	b[1].redraw_se = 0.002;
	b[1].redraw_dof = 2;
	char *text = NULL;
	size_t len = 0;
	FILE *f = open_memstream(&text, &len);
	struct vv_checks none = { 0 };
	assert_int_equal(vv_gate_record(f, gate, "ci", b, 2, &none), MPF_OK);
	fclose(f);
	assert_non_null(strstr(text, "a.sigma = 0.04 0.0002 inf gate  #"));
	assert_non_null(strstr(text, "b.sigma = 0.051 0.002 2 report  #"));
	assert_non_null(strstr(text, "a.sigma_energy = 0.065 0.0002 inf gate  #"));
	/* what it records, the gate reads back: the same values pass */
	char whole0[2048];
	snprintf(whole0, sizeof whole0,
		 "[regression]\nalpha = 0.0027\nmax_rel = 0.05\nk_sd = 4\n[reproduction]\n"
		 "benchmarks = a b\n%s",
		 text);
	free(text);
	struct vv_table *gr = calloc(1, sizeof *gr);
	assert_int_equal(vv_table_load(gr, tmp_write("gater.ini", whole0), &err), MPF_OK);
	assert_int_equal(vv_gate_apply(gr, paper, "ci", b, 2, &none, &r, &err), MPF_OK);
	assert_true(r.regression_pass);
	assert_int_equal(r.nlines, 4);
	/* the energy route held like sigma: 5% off fails it */
	((struct vv_item *)vv_get(&b[0], "sigma_energy"))->v = 0.065 * 1.05;
	assert_int_equal(vv_gate_apply(gr, paper, "ci", b, 2, &none, &r, &err), MPF_OK);
	assert_false(r.regression_pass);
	assert_non_null(strstr(r.failures[0], "a.sigma_energy"));
	((struct vv_item *)vv_get(&b[0], "sigma_energy"))->v = 0.065;
	free(gr);

	/* a failing count (vv_check.count) is recorded as "fail" and held to failing: another
	   count that still fails passes the line, a count of 0 (the check passes) fails it */
	struct vv_checks cc = { 0 };
	vv_check_add(&cc, "a.equilibrium", 3, 0, 0, 1, "count")->count = 1;
	vv_check_add(&cc, "a.drift", 3, 0.1, 0, 1, "a value");
	f = open_memstream(&text, &len);
	assert_int_equal(vv_gate_record(f, gate, "ci", b, 1, &cc), MPF_OK);
	fclose(f);
	assert_non_null(strstr(text, "a.equilibrium = fail  # value 3, a count: held to failing\n"));
	assert_non_null(strstr(text, "a.drift = 3 0.4\n"));
	char whole[2048];
	snprintf(whole, sizeof whole, "[regression]\nalpha = 0.0027\nk_sd = 4\n[reproduction]\nbenchmarks = a\n%s",
		 text);
	const char *rec = tmp_write("gatec.ini", whole);
	free(text);
	struct vv_table *gc = calloc(1, sizeof *gc);
	assert_int_equal(vv_table_load(gc, rec, &err), MPF_OK);
	b[0].sigma = 0.040;
	assert_int_equal(vv_gate_apply(gc, paper, "ci", b, 1, &cc, &r, &err), MPF_OK);
	assert_true(r.regression_pass);
	cc.c[0].value = 2; /* 2 of 3 still drifting: still failing */
	assert_int_equal(vv_gate_apply(gc, paper, "ci", b, 1, &cc, &r, &err), MPF_OK);
	assert_true(r.regression_pass);
	cc.c[1].value = 2; /* the value that is not a count is held to its tolerance */
	assert_int_equal(vv_gate_apply(gc, paper, "ci", b, 1, &cc, &r, &err), MPF_OK);
	assert_false(r.regression_pass);
	assert_non_null(strstr(r.failures[0], "a.drift = 2 outside"));
	cc.c[1].value = 3;
	cc.c[0].value = 0;
	cc.c[0].pass = 1; /* every realisation settled */
	assert_int_equal(vv_gate_apply(gc, paper, "ci", b, 1, &cc, &r, &err), MPF_OK);
	assert_false(r.regression_pass);
	assert_non_null(strstr(r.failures[0], "a.equilibrium = 0 passes its check (recorded failing)"));
	free(cc.c);
	free(gc);
	vv_bench_free(&b[0]);
	vv_bench_free(&b[1]);
	/* gate.ini rejects unknown keys, naming file and line */
	assert_int_not_equal(vv_table_load(gate, tmp_write("gate.ini", "[regression]\nk_sd = 4\nslack = 2\n"), &err),
			     MPF_OK);
	assert_non_null(strstr(err.msg, "gate.ini:3"));
	free(ck.c);
	free(gate);
	free(paper);
}

/* vv row (the methods study's verdicts, vv_row.c) on synthetic run folders: each
   failure criterion fires at its first row and not before, a stopped run takes its
   cause from the solver's message, and the measures are what their definitions give. */
static void row_folder(const char *name, const char *status, const char *message, double t_end, const char *rows)
{
	char path[128], text[600];
	snprintf(path, sizeof path, "%s/%s", tmp_dir(), name);
	assert_int_equal(vv_mkdirs(path), 0);
	snprintf(text, sizeof text,
		 "{\"name\": \"x\", \"status\": \"%s\", \"message\": \"%s\", \"wall_s\": 2.5, \"t\": %g, "
		 "\"particles\": 100, \"fluid\": 100, \"steps\": 300}\n",
		 status, message, t_end);
	snprintf(path, sizeof path, "%s/run.json", name);
	tmp_write(path, text);
	snprintf(text, sizeof text, TABLE1 "t_end = %g\nfluid_disk = 0 0 0.05\n", t_end);
	snprintf(path, sizeof path, "%s/case.txt", name);
	tmp_write(path, text);
	snprintf(path, sizeof path, "%s/series.csv", name);
	char series[4096];
	snprintf(series, sizeof series, "t,ekin,es,ep,etotal,dmin,px,py,xc,yc,rx,ry,pixx,piyy,pm_int,p_int\n%s", rows);
	tmp_write(path, series);
}

static void row_of(const char *name, const char *measure, double window, double uref, double esigma, char *out,
		   size_t n)
{
	char path[128];
	snprintf(path, sizeof path, "%s/%s", tmp_dir(), name);
	struct vv_row_opts o = { measure, window, NAN, NAN, uref, esigma };
	struct mpf_error err = { 0 };
	FILE *f = fmemopen(out, n, "w");
	assert_non_null(f);
	int st = vv_row(path, &o, f, &err);
	fclose(f);
	if (st)
		fail_msg("vv_row: %s", err.msg);
}

static void test_row(void **state)
{
	(void)state;
	char out[512];
	/* E_kin + E_s + E_P = 1 at t = 0; E_total reaches 1 + 1.0 (the bound, not above) at
	   t = 0.1 and 1 + 1.5 at 0.2: energy fails at 0.2 */
	row_folder("energy", "ok", "", 0.3,
		   "0,0.2,0.5,0.3,1,1,0,0,0,0,0.1,0.1,0,0,0.5,0.7\n"
		   "0.1,0.2,0.5,0.3,2,0.9,0,0,0,0,0.1,0.1,0,0,0.5,0.7\n"
		   "0.2,0.2,0.5,0.3,2.5,0.9,0,0,0,0,0.1,0.1,0,0,0.5,0.7\n"
		   "0.3,0.2,0.5,0.3,2.5,0.9,0,0,0,0,0.1,0.1,0,0,0.5,0.7\n");
	row_of("energy", "laplace", 0.3, 0, 0, out, sizeof out);
	assert_true(strncmp(out, "failed,energy,0.2,", 18) == 0);
	/* R = sqrt(N l0^2 / pi) with N = 100, l0 = 0.01; P_mech = 0.5 */
	char want[64];
	snprintf(want, sizeof want, ",%.6g,", 0.5 * sqrt(100 * 1e-4 / M_PI));
	assert_non_null(strstr(out, want));
	/* a pair at 0.5 l0 is the bound, not below; 0.49 at t = 0.2 is clustering */
	row_folder("cluster", "ok", "", 0.3,
		   "0,0.2,0.5,0.3,1,1,0,0,0,0,0.1,0.1,0,0,0.5,0.7\n"
		   "0.1,0.2,0.5,0.3,1,0.5,0,0,0,0,0.1,0.1,0,0,0.5,0.7\n"
		   "0.2,0.2,0.5,0.3,1,0.49,0,0,0,0,0.1,0.1,0,0,0.5,0.7\n"
		   "0.3,0.2,0.5,0.3,1,0.9,0,0,0,0,0.1,0.1,0,0,0.5,0.7\n");
	row_of("cluster", "none", 0, 0, 0, out, sizeof out);
	assert_true(strncmp(out, "failed,clustering,0.2,", 22) == 0);
	/* momentum: P grows to 1e-3 against M uref = 100 * 1e-4 * 0.5; the centre of mass
	   moves 0.02 off its straight path (2 l0); the area shrinks to 0.8 */
	row_folder("moving", "ok", "", 0.3,
		   "0,0.2,0.5,0.3,1,1,0,0,0,0,0.1,0.1,0,0,0.5,0.7\n"
		   "0.1,0.2,0.5,0.3,1,1,0.0005,0,0.01,0,0.1,0.1,0,0,0.5,0.7\n"
		   "0.2,0.2,0.5,0.3,1,1,0.001,0,0.02,0,0.08,0.1,0,0,0.5,0.7\n"
		   "0.3,0.2,0.5,0.3,1,1,0.001,0,0.02,0,0.1,0.1,0,0,0.5,0.7\n");
	row_of("moving", "none", 0, 0.5, 0, out, sizeof out);
	assert_true(strncmp(out, "ok,none,nan,", 12) == 0);
	char *c = out;
	for (int k = 0; k < 10; k++) /* to the mom_drift cell */
		c = strchr(c, ',') + 1;
	double drift, dev, area;
	assert_int_equal(sscanf(c, "%lf,%lf,%lf", &drift, &dev, &area), 3);
	assert_true(fabs(drift - 0.001 / (100 * 1e-4 * 0.5)) < 1e-3 * drift);
	assert_true(fabs(dev - 2.0) < 1e-3);
	assert_true(fabs(area - (0.08 * 0.08 + 0.01) / 0.02) < 1e-3);
	/* a stopped run: the cause from the solver's message */
	row_folder("escaped", "failed", "step 5, t = 0.005: particle 3 left the domain", 0.3,
		   "0,0.2,0.5,0.3,1,1,0,0,0,0,0.1,0.1,0,0,0.5,0.7\n");
	row_of("escaped", "none", 0, 0, 0, out, sizeof out);
	assert_true(strncmp(out, "failed,escape,0.3,", 18) == 0);
	row_folder("nan", "failed", "step 5, t = 0.005: particle 3 has a non-finite position", 0.3,
		   "0,0.2,0.5,0.3,1,1,0,0,0,0,0.1,0.1,0,0,0.5,0.7\n");
	row_of("nan", "none", 0, 0, 0, out, sizeof out);
	assert_true(strncmp(out, "failed,nan,", 11) == 0);
	/* with --esigma the reference is E_0 = E_kin(0) + sigma 2 pi R, R = sqrt(100 l0^2 / pi):
	   sigma 2 pi R = 1.6 puts E_0 at 1.8 and the rises 1.0 and 1.5 pass; half that sigma
	   puts E_0 at 1.0: 1.0 at t = 0.1 is the bound, 1.5 at 0.2 fails */
	double R = sqrt(100 * 1e-4 / M_PI), S = 1.6 / (2 * M_PI * R);
	row_of("energy", "none", 0, 0, S, out, sizeof out);
	assert_true(strncmp(out, "ok,none,", 8) == 0);
	row_of("energy", "none", 0, 0, 0.5 * S, out, sizeof out);
	assert_true(strncmp(out, "failed,energy,0.2,", 18) == 0);
}

/* The error-bar check across independent sets (vv_coverage.c): its arithmetic, its
   expectation when the errors are right, and that it sees errors half as large. */
static void test_coverage(void **state)
{
	(void)state;
	int dof;
	double x[3] = { 1, 2, 3 }, e[3] = { 1, 1, 1 };
	assert_true(fabs(vv_coverage_chi2(x, e, 3, &dof, NULL, NULL, NULL) - 2.0) < 1e-15 && dof == 2);
	e[2] = sqrt(7.0); /* mean e^2 = 3 */
	double m, sd, rms;
	assert_true(fabs(vv_coverage_chi2(x, e, 3, &dof, &m, &sd, &rms) - 2.0 / 3.0) < 1e-15);
	assert_true(fabs(m - 2.0) < 1e-15 && fabs(sd - 1.0) < 1e-15 && fabs(rms - sqrt(3.0)) < 1e-15);
	assert_true(fabs(vv_coverage_expect(3, 3) - 1.5) < 1e-15);
	assert_true(isnan(vv_coverage_expect(2, 2)) && isnan(vv_coverage_chi2(x, e, 1, &dof, NULL, NULL, NULL)));
	/* the range right errors give: 3 sets of 3, one estimate: sqrt(F(2, 6) / 1.5) has
	   its 5th and 95th percentiles at sqrt(0.0517 / 1.5) = 0.186 and sqrt(5.14 / 1.5) =
	   1.85; six estimates narrow it about 1 */
	double lo, hi, lo6, hi6;
	int k3[6] = { 3, 3, 3, 3, 3, 3 };
	assert_int_equal(vv_coverage_range(3, k3, 1, &lo, &hi), 0);
	assert_true(fabs(lo - 0.186) < 0.02 && fabs(hi - 1.85) < 0.06);
	assert_int_equal(vv_coverage_range(3, k3, 6, &lo6, &hi6), 0);
	assert_true(lo6 > lo + 0.2 && hi6 < hi - 0.2 && lo6 < 1 && hi6 > 1);
	assert_int_equal(vv_coverage_range(1, k3, 1, &lo, &hi), -1);
	/* 2000 estimates, each 3 sets of 3 normal realisations reporting sd / sqrt(3): the
	   pooled ratio is 1 (sd of the mean of 2000 F(2, 6) values: 3% of 1.5), and 2 when
	   every set reports half its error */
	unsigned long long r = 12345;
	for (int half = 0; half < 2; half++) {
		double chi2 = 0, expect = 0;
		for (int q = 0; q < 2000; q++) {
			for (int g = 0; g < 3; g++) {
				double y[3], m = 0, v = 0;
				for (int k = 0; k < 3; k++)
					m += (y[k] = 5.0 + 0.1 * normal(&r)) / 3;
				for (int k = 0; k < 3; k++)
					v += (y[k] - m) * (y[k] - m) / 2;
				x[g] = m;
				e[g] = sqrt(v / 3) / (half ? 2 : 1);
			}
			chi2 += vv_coverage_chi2(x, e, 3, &dof, NULL, NULL, NULL);
			expect += dof * vv_coverage_expect(3, 3);
		}
		double ratio = sqrt(chi2 / expect);
		if (half)
			assert_true(fabs(ratio - 2.0) < 0.1);
		else
			assert_true(fabs(ratio - 1.0) < 0.05);
	}
}

/* vv_coverage on results files: rows, the pooled ratio, and errors naming the file */
static void test_coverage_files(void **state)
{
	(void)state;
	const char *p[3];
	char name[32], text[512];
	const double film[3] = { 0.070, 0.075, 0.080 }, en[3] = { 0.0651, 0.0652, 0.0653 };
	for (int g = 0; g < 3; g++) {
		snprintf(text, sizeof text,
			 "{\"subset\": \"ci\", \"benchmarks\": {\"film\": {\"sigma\": %g, \"sigma_err\": 0.005,"
			 " \"sigma_energy\": %g, \"sigma_energy_err\": 0.0001, \"sigma_realisations\": [1, 2, 3]}}}",
			 film[g], en[g]);
		snprintf(name, sizeof name, "r%d.json", g);
		p[g] = strdup(tmp_write(name, text));
	}
	char *buf = NULL;
	size_t len = 0;
	FILE *m = open_memstream(&buf, &len);
	double pooled = 0;
	struct mpf_error err = { 0 };
	assert_int_equal(vv_coverage(p, 3, m, &pooled, &err), 0);
	fclose(m);
	/* film: sd 0.005, rms error 0.005: chi2 = 2, ratio sqrt(1 / 1.5); energy: sd 1e-4,
	   chi2 2 again; pooled sqrt(4 / 6) */
	assert_non_null(strstr(buf, "film.sigma,3,3,0.075,0.005,0.005,0.816,2.000,2,1.500,,"));
	assert_non_null(strstr(buf, "film.sigma_energy,3,3,0.0652,0.0001,0.0001,0.816,2.000,2,1.500,,"));
	assert_true(fabs(pooled - sqrt(4.0 / 6.0)) < 1e-12);
	assert_non_null(strstr(buf, "pooled,3,,,,,0.816,4.000,4,1.500,1.5,"));
	free(buf);
	/* a set without the benchmark, another subset, too few sets */
	const char *q[2] = { p[0], tmp_write("bad.json", "{\"subset\": \"ci\", \"benchmarks\": {}}") };
	m = open_memstream(&buf, &len);
	assert_int_not_equal(vv_coverage(q, 2, m, &pooled, &err), 0);
	fclose(m);
	free(buf);
	assert_non_null(strstr(err.msg, "bad.json: no benchmark 'film'"));
	q[1] = tmp_write("full.json", "{\"subset\": \"full\", \"benchmarks\": {}}");
	err = (struct mpf_error){ 0 };
	m = open_memstream(&buf, &len);
	assert_int_not_equal(vv_coverage(q, 2, m, &pooled, &err), 0);
	fclose(m);
	free(buf);
	assert_non_null(strstr(err.msg, "full.json: key 'subset' is 'full'"));
	err = (struct mpf_error){ 0 };
	assert_int_not_equal(vv_coverage(q, 1, stdout, &pooled, &err), 0);
	for (int g = 0; g < 3; g++)
		free((char *)p[g]);
}

/* A run is complete when it reached its own t_end: a variant's t_end= among its settings
   (the last of them, as the solver takes it) in place of the subset's. */
static void test_run_t_end(void **state)
{
	(void)state;
	mk("copy");
	tmp_write("copy/run.json", "{\"status\": \"ok\", \"t\": 1.5, \"steps\": 1500, \"fluid\": 10}");
	struct vv_run r;
	memset(&r, 0, sizeof r);
	snprintf(r.dir, sizeof r.dir, "%s/copy", tmp_dir());
	struct mpf_error err = { 0 };
	assert_int_equal(vv_run_read(&r, 5, &err), MPF_OK);
	assert_true(r.found && !r.ok); /* the subset's t_end, 5: not reached */
	snprintf(r.sets[r.nsets++], sizeof r.sets[0], "t_end=2.5");
	snprintf(r.sets[r.nsets++], sizeof r.sets[0], "t_end=1.5");
	assert_int_equal(vv_run_read(&r, 5, &err), MPF_OK);
	assert_true(r.ok);
	r.nsets = 1; /* t_end=2.5 alone: not reached */
	assert_int_equal(vv_run_read(&r, 5, &err), MPF_OK);
	assert_true(!r.ok);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_eq12),
		cmocka_unit_test(test_table_guards),
		cmocka_unit_test(test_methods_collect),
		cmocka_unit_test(test_sigma_oscillation),
		cmocka_unit_test(test_combine),
		cmocka_unit_test(test_correlated_errors),
		cmocka_unit_test(test_drift),
		cmocka_unit_test(test_energy_measures),
		cmocka_unit_test(test_galilean_value),
		cmocka_unit_test_setup_teardown(test_case_errors, tmp_setup, tmp_teardown),
		cmocka_unit_test(test_load_text),
		cmocka_unit_test_setup_teardown(test_case_runs, tmp_setup, tmp_teardown),
		cmocka_unit_test(test_gate_k),
		cmocka_unit_test_setup_teardown(test_case_end_window, tmp_setup, tmp_teardown),
		cmocka_unit_test_setup_teardown(test_gate, tmp_setup, tmp_teardown),
		cmocka_unit_test_setup_teardown(test_paper_match, tmp_setup, tmp_teardown),
		cmocka_unit_test_setup_teardown(test_row, tmp_setup, tmp_teardown),
		cmocka_unit_test_setup_teardown(test_menisci_rate, tmp_setup, tmp_teardown),
		cmocka_unit_test_setup_teardown(test_film_states, tmp_setup, tmp_teardown),
		cmocka_unit_test(test_coverage),
		cmocka_unit_test_setup_teardown(test_coverage_files, tmp_setup, tmp_teardown),
		cmocka_unit_test_setup_teardown(test_run_t_end, tmp_setup, tmp_teardown),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
