/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The study's analyses on small synthetic run folders whose answers are known: the
   film and drop states (vv states, verify/vv_states.c), a variant's row of the
   reproduction study and the adoption rule (vv variant, vv adopt, verify/vv_adopt.c),
   sigma against the averaging window and the settling protocol against a long run
   (vv settling, vv protocol, verify/vv_settling.c). The folders' lengths differ from
   the protocol's (a film of width 0.2, drops with l0 = 0.02), so an analysis that fixed
   L_x = 0.4 or l0^2 = 1e-4 fails here. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "testutil.h"
#include "vv.h"

static const char *path_in(const char *dir, const char *name)
{
	static char p[512];
	snprintf(p, sizeof p, "%s/%s/%s", tmp_dir(), dir, name);
	return p;
}

static void write_file(const char *dir, const char *name, const char *text)
{
	char d[512];
	snprintf(d, sizeof d, "%s/%s", tmp_dir(), dir);
	assert_int_equal(vv_mkdirs(d), 0);
	FILE *f = fopen(path_in(dir, name), "w");
	assert_non_null(f);
	fputs(text, f);
	fclose(f);
}

static void run_json(const char *dir, const char *status, double wall, long fluid)
{
	char text[512];
	snprintf(text, sizeof text,
		 "{\n  \"name\": \"x\",\n  \"status\": \"%s\",\n  \"message\": \"\",\n"
		 "  \"wall_s\": %.4f,\n  \"particles\": %ld,\n  \"fluid\": %ld,\n  \"t\": 3\n}\n",
		 status, wall, fluid, fluid);
	write_file(dir, "run.json", text);
}

static char *slurp(const char *path)
{
	static char buf[8192];
	FILE *f = fopen(path, "r");
	assert_non_null(f);
	size_t n = fread(buf, 1, sizeof buf - 1, f);
	fclose(f);
	buf[n] = 0;
	return buf;
}

/* the film's stress per length, 0.05 + 0.01 t + off, from pixx; energy per length 0.06 */
#define FILM_LX 0.2
static void film_series(const char *dir, double off)
{
	char *text = malloc(1 << 16);
	assert_non_null(text);
	size_t at = (size_t)snprintf(text, 1 << 16, "t,pixx,piyy,es,ep\n");
	for (int q = 0; q <= 300; q++) {
		double t = 0.01 * q, s = 0.05 + 0.01 * t + off;
		at += (size_t)snprintf(text + at, (1 << 16) - at, "%g,%.12g,0,%.12g,%.12g\n", t, -s * 2 * FILM_LX,
				       0.75 * 0.06 * 2 * FILM_LX, 0.25 * 0.06 * 2 * FILM_LX);
	}
	write_file(dir, "series.csv", text);
	free(text);
}

/* ten particles at y = 0 .. 9 (mean 4.5), the surface flag on those at y in bottom and top */
static void film_vtk(const char *dir, int nbottom, int ntop)
{
	double x[10], y[10], surf[10];
	for (int i = 0; i < 10; i++) {
		x[i] = 0.01 * i;
		y[i] = i;
		surf[i] = i < nbottom || i >= 10 - ntop;
	}
	struct data_snap s = { .t = 3, .step = 3000, .n = 10, .x = x, .y = y, .nfield = 1 };
	snprintf(s.fname[0], sizeof s.fname[0], "surface");
	s.ncomp[0] = 1;
	s.f[0] = surf;
	struct mpf_error err = { 0 };
	assert_int_equal(data_snap_write(path_in(dir, "final.vtk"), &s, "test", &err), MPF_OK);
}

static void film_run(const char *dir, double off, int nbottom, int ntop)
{
	run_json(dir, "ok", 10.0, 10);
	write_file(dir, "case.txt", TABLE1 "fluid_rect = 0 0 0.2 0.3\nperiodic_x = 0 0.2\nt_end = 3\n");
	film_series(dir, off);
	film_vtk(dir, nbottom, ntop);
}

/* vv states on the folder tmp/sub: its summary (malloc'd) and its table in t */
static char *states_of(const char *sub, int film, size_t runs, struct data_text *t)
{
	char dir[512], *out = NULL;
	size_t len = 0, n = 0;
	snprintf(dir, sizeof dir, "%s/%s", tmp_dir(), sub);
	FILE *sum = open_memstream(&out, &len);
	assert_non_null(sum);
	struct mpf_error err = { 0 };
	assert_int_equal(vv_states(dir, film, sum, &n, &err), MPF_OK);
	fclose(sum);
	assert_int_equal(n, runs);
	assert_int_equal(data_text_read(path_in(sub, film ? "film_states.csv" : "drop_states.csv"), t, &err), MPF_OK);
	assert_int_equal(t->n, runs);
	print_message("%s", out);
	return out;
}

/* vv states film: the windows' means with the case's L_x, the faces split at the mean
   y, folders without final.vtk left out, and the summary per protocol from the table */
static void test_film_states(void **state)
{
	(void)state;
	film_run("fs/settle_s1", 0.0, 2, 1);
	film_run("fs/settle_s2", 0.002, 2, 2);
	film_run("fs/none_s1", 0.01, 3, 3);
	write_file("fs/settle_s3", "run.json", "{}\n"); /* no series.csv, no final.vtk: skipped */
	struct data_text t;
	char *out = states_of("fs", 1, 3, &t);
	const double off[3] = { 0.01, 0.0, 0.002 }; /* glob order: none_s1, settle_s1, settle_s2 */
	const int faces[3][2] = { { 3, 3 }, { 1, 2 }, { 2, 2 } };
	for (size_t r = 0; r < 3; r++) {
		assert_string_equal(data_text_get(&t, r, 0), r ? "settle" : "none");
		assert_string_equal(data_text_get(&t, r, 1), r == 2 ? "2" : "1");
		assert_true(data_text_num(&t, r, data_text_col(&t, "t_end")) == 3);
		/* the stress rises as 0.01 t: its means over [1.5, 2.5] and [2, 3] */
		assert_true(fabs(data_text_num(&t, r, data_text_col(&t, "stress_1.5_2.5")) - (0.07 + off[r])) < 1e-6);
		assert_true(fabs(data_text_num(&t, r, data_text_col(&t, "stress_last1")) - (0.075 + off[r])) < 1e-6);
		assert_true(fabs(data_text_num(&t, r, data_text_col(&t, "energy_last1")) - 0.06) < 1e-6);
		assert_true(data_text_num(&t, r, data_text_col(&t, "surface_top")) == faces[r][0]);
		assert_true(data_text_num(&t, r, data_text_col(&t, "surface_bottom")) == faces[r][1]);
	}
	data_text_free(&t);
	/* settle: stress 0.075 and 0.077 (sd 0.001 sqrt 2); its faces have 1, 2, 2 and 2 */
	char want[1024];
	double m = 0.076, sd = sqrt(2 * 0.001 * 0.001);
	snprintf(
		want, sizeof want,
		"none (1 runs): stress over the last 1.0 %.4f, sd 0.0000, se 0.0000; energy 0.06000, sd 0.00000; faces: 2 "
		"with 3 surface particles\n"
		"settle (2 runs): stress over the last 1.0 %.4f, sd %.4f, se %.4f; energy 0.06000, sd 0.00000; faces: 1 "
		"with 1 surface particles 3 with 2 surface particles\n",
		0.085, m, sd, sd / sqrt(2));
	assert_string_equal(out, want);
	assert_string_equal(slurp(path_in("fs", "film_states.txt")), want);
	free(out);
	/* a film folder whose case is not periodic is an error that names it */
	write_file("fs/settle_s1", "case.txt", TABLE1 "fluid_rect = 0 0 0.2 0.3\nt_end = 3\n");
	char dir[512];
	snprintf(dir, sizeof dir, "%s/fs", tmp_dir());
	struct mpf_error err = { 0 };
	assert_int_not_equal(vv_states(dir, 1, stdout, NULL, &err), MPF_OK);
	assert_non_null(strstr(err.msg, "settle_s1/case.txt"));
}

/* vv states drop: R = sqrt(N l0^2 / pi) with the case's l0, the last 1.0, the summary
   per surface count */
static void test_drop_states(void **state)
{
	(void)state;
	const long N = 300;
	const double l0 = 0.02, R = sqrt(N * l0 * l0 / M_PI), L = 2 * M_PI * R;
	for (int k = 0; k < 2; k++) {
		char dir[64];
		snprintf(dir, sizeof dir, "ds/R0.2_s%d", k + 1);
		run_json(dir, "ok", 5.0, N);
		write_file(dir, "case.txt",
			   "dt = 0.001\nl0 = 0.02\nmass = 0.0004\nmu = 1e-10\nre = 0.03\nres = 0.064\n"
			   "a = 0.01\ntable1_kappa = 100\ntable1_lambda = 10000\nfluid_disk = 0 0 0.2\n"
			   "t_end = 3\n");
		char *text = malloc(1 << 16);
		assert_non_null(text);
		size_t at = (size_t)snprintf(text, 1 << 16, "t,n_surf,pm_int,es,ep\n");
		/* before t = 2 other values, which the last 1.0 leaves out */
		for (int q = 0; q <= 300; q++)
			at += (size_t)snprintf(text + at, (1 << 16) - at, "%g,%d,%g,%g,%g\n", 0.01 * q,
					       q < 200 ? 10 : 60 + 2 * k, q < 200 ? 9.0 : 0.5 + 0.1 * k, 0.03, 0.01);
		write_file(dir, "series.csv", text);
		free(text);
	}
	struct data_text t;
	char *out = states_of("ds", 0, 2, &t);
	for (size_t r = 0; r < 2; r++) {
		assert_true(data_text_num(&t, r, 1) == 60 + 2 * (int)r);
		assert_true(fabs(data_text_num(&t, r, 2) - (60 + 2 * (int)r) / L) < 1e-5 * (60 / L));
		assert_true(fabs(data_text_num(&t, r, 3) - (0.5 + 0.1 * (int)r) * R) < 1e-5 * R);
		assert_true(fabs(data_text_num(&t, r, 4) - 0.04 / L) < 1e-5 * 0.04 / L);
	}
	data_text_free(&t);
	char want[512];
	snprintf(want, sizeof want,
		 "n_surf 60 (%.2f /m, 1 runs): P_mech R %.4f, sd 0.0000; energy per length %.5f\n"
		 "n_surf 62 (%.2f /m, 1 runs): P_mech R %.4f, sd 0.0000; energy per length %.5f\n",
		 60 / L, 0.5 * R, 0.04 / L, 62 / L, 0.6 * R, 0.04 / L);
	assert_string_equal(out, want);
	free(out);
}

/* one run of a variant: etotal rises by 0.002 at t = 0.5 over emech(0) = 0.1, dmin dips
   to 0.6 at t = 1; per length the stress is 0.1 + off, the energy 0.065; the drop's
   pressures 1, 2, 3 */
static void variant_run(const char *dir, const char *status, double t_end, double off, int film)
{
	run_json(dir, status, 12.5, 314);
	write_file(dir, "case.txt",
		   film ? TABLE1 "fluid_rect = 0 0 0.2 0.3\nperiodic_x = 0 0.2\nt_end = 2\n"
			: TABLE1 "fluid_disk = 0 0 0.1\nt_end = 2\n");
	char *text = malloc(1 << 17);
	assert_non_null(text);
	size_t at = (size_t)snprintf(text, 1 << 17, "t,etotal,emech,dmin,es,ep,piyy,pixx,p_int,pm_int,p_layer\n");
	for (int q = 0; q <= (int)lround(t_end * 100); q++) {
		double t = 0.01 * q;
		at += (size_t)snprintf(text + at, (1 << 17) - at, "%g,%g,0.1,%g,%.12g,%.12g,0,%.12g,1,2,3\n", t,
				       q == 50  ? 0.102
				       : q > 50 ? 0.1005
						: 0.1,
				       q == 100 ? 0.6 : 0.9, 0.05 * 2 * FILM_LX, 0.015 * 2 * FILM_LX,
				       -(0.1 + off) * 2 * FILM_LX);
	}
	write_file(dir, "series.csv", text);
	free(text);
}

static char *row_of(const char *dir, const char *name, const char *sets)
{
	static char line[1024];
	char d[512];
	snprintf(d, sizeof d, "%s/%s", tmp_dir(), dir);
	FILE *f = fmemopen(line, sizeof line, "w");
	struct mpf_error err = { 0 };
	assert_int_equal(vv_variant_row(d, name, sets, f, &err), MPF_OK);
	fclose(f);
	return line;
}

/* vv variant: the film per length of its case's L_x, the drop times R = sqrt(N l0^2 /
   pi), the rise and dmin; a failed run is named in the settings, a short one has no
   measures */
static void test_variant_row(void **state)
{
	(void)state;
	variant_run("sv/a/film", "ok", 2, 0.0, 1);
	variant_run("sv/a/drop", "ok", 2, 0.0, 0);
	double R = sqrt(314 * 1e-4 / M_PI);
	char want[1024];
	snprintf(want, sizeof want, "a,\"dt=0.002\",0.065,0.1,%.5g,%.5g,%.5g,0.02,0.02,0.6,0.6,25\n", R, 2 * R, 3 * R);
	assert_string_equal(row_of("sv/a", "a", "dt=0.002"), want);
	/* a failed drop, and a film shorter than 1.0 */
	variant_run("sv/b/film", "ok", 0.9, 0.0, 1);
	variant_run("sv/b/drop", "failed", 2, 0.0, 0);
	snprintf(want, sizeof want, "b,\" drop failed;\",nan,nan,%.5g,%.5g,%.5g,nan,0.02,nan,0.6,25\n", R, 2 * R,
		 3 * R);
	assert_string_equal(row_of("sv/b", "b", ""), want);
	/* no film folder at all (mpf refused its case): failed, no measures, the drop's wall */
	variant_run("sv/c/drop", "ok", 2, 0.0, 0);
	snprintf(want, sizeof want, "c,\"x=1 film failed;\",nan,nan,%.5g,%.5g,%.5g,nan,0.02,nan,0.6,12.5\n", R, 2 * R,
		 3 * R);
	assert_string_equal(row_of("sv/c", "c", "x=1"), want);
}

/* vv adopt: the budget below 1% of E_mech(0) in both runs (strictly), no pair closer
   than 0.5 l0 in either, a candidate only when the runs ran, and the drop's virial
   against the film's stress */
static void test_adopt(void **state)
{
	(void)state;
	char study[512], out[512];
	snprintf(study, sizeof study, "%s/study.csv", tmp_dir());
	snprintf(out, sizeof out, "%s/adoption.csv", tmp_dir());
	FILE *f = fopen(study, "w");
	assert_non_null(f);
	fprintf(f, "%s\n", vv_variant_header);
	fputs("default,\"\",0.065,0.1,0.2,0.12,0.9,9.9,7.9,0.71,0.70,41\n"
	      "full,\"integrator=full_implicit\",0.065,0.1,0.19,0.11,0.91,0,0.0099,0.5,0.77,150\n"
	      "edge,\"a=1\",0.065,0.1,0.19,0.11,0.91,0.01,0,0.77,0.77,150\n"
	      "close,\"b=1\",0.065,0.1,0.19,0.11,0.91,0,0,0.77,0.49,150\n"
	      "broke,\"c=1 drop failed;\",0.065,0.1,nan,nan,nan,0,nan,0.77,nan,3\n",
	      f);
	fclose(f);
	struct mpf_error err = { 0 };
	size_t n = 0;
	assert_int_equal(vv_adopt(study, out, &n, &err), MPF_OK);
	assert_int_equal(n, 5);
	struct data_text t;
	assert_int_equal(data_text_read(out, &t, &err), MPF_OK);
	int cs = data_text_col(&t, "state"), cb = data_text_col(&t, "budget_ok"),
	    cc = data_text_col(&t, "no_clustering"), ca = data_text_col(&t, "candidate"),
	    cp = data_text_col(&t, "virial_vs_film_pct");
	assert_true(cs > 0 && cb > 0 && cc > 0 && ca > 0 && cp > 0);
	const char *want[5][4] = { { "runs", "no", "yes", "no" },
				   { "runs", "yes", "yes", "yes" },
				   { "runs", "no", "yes", "no" },
				   { "runs", "yes", "no", "no" },
				   { "fails", "no", "no", "no" } };
	for (size_t r = 0; r < 5; r++) {
		assert_string_equal(data_text_get(&t, r, cs), want[r][0]);
		assert_string_equal(data_text_get(&t, r, cb), want[r][1]);
		assert_string_equal(data_text_get(&t, r, cc), want[r][2]);
		assert_string_equal(data_text_get(&t, r, ca), want[r][3]);
	}
	assert_string_equal(data_text_get(&t, 1, data_text_col(&t, "settings")), "integrator=full_implicit");
	assert_true(fabs(data_text_num(&t, 0, cp) - 20) < 1e-9);
	assert_true(fabs(data_text_num(&t, 1, cp) - 10) < 1e-9);
	assert_true(isnan(data_text_num(&t, 4, cp)));
	data_text_free(&t);
	/* a study.csv without the rule's columns is an error that names the column */
	f = fopen(study, "w");
	assert_non_null(f);
	fputs("variant,settings\ndefault,\"\"\n", f);
	fclose(f);
	assert_int_not_equal(vv_adopt(study, out, &n, &err), MPF_OK);
	assert_non_null(strstr(err.msg, "film_stress"));
}

/* vv settling (longname NULL) or vv protocol (the long run tmp/sub/longname) on the run
   folders tmp/sub/names, into tmp/sub; what it prints in *text (malloc'd) */
static int settling_study(const char *sub, const char *longname, const char *const *names, int n, char **text,
			  struct mpf_error *err)
{
	char out[512], lng[512], d[8][512];
	const char *dirs[8];
	assert_true(n <= 8);
	for (int i = 0; i < n; i++) {
		snprintf(d[i], sizeof d[i], "%s/%s/%s", tmp_dir(), sub, names[i]);
		dirs[i] = d[i];
	}
	snprintf(out, sizeof out, "%s/%s", tmp_dir(), sub);
	snprintf(lng, sizeof lng, "%s/%s/%s", tmp_dir(), sub, longname ? longname : "");
	size_t len = 0;
	*text = NULL;
	FILE *f = open_memstream(text, &len);
	assert_non_null(f);
	int st = longname ? vv_protocol(out, lng, dirs, n, f, err) : vv_settling(out, dirs, n, f, err);
	fclose(f);
	return st;
}

/* a drop's case with l0 = 0.02 */
#define DROP_L0_002                                                                            \
	"dt = 0.001\nl0 = 0.02\nmass = 0.0004\nmu = 1e-10\nre = 0.03\nres = 0.064\na = 0.01\n" \
	"table1_kappa = 100\ntable1_lambda = 10000\nfluid_disk = 0 0 0.2\nt_end = 8\n"

/* the settling fixture's pressures at time t: in the window ending at t1 (2, 4, 6, 8) on
   the line sigma / R + c, sigma = 0.07 + 0.005 t1, c = 0.1 (Eq. (6)) and half the slope,
   c = -0.1 (virial), with R the group's radius to three decimals; between the windows 99 */
static double settling_p(double t, double Rg, double off, int virial)
{
	for (int t1 = 2; t1 <= 8; t1 += 2)
		if (t >= t1 - 1 - 1e-9 && t <= t1 + 1e-9) {
			double sig = 0.07 + 0.005 * t1;
			return virial ? 0.5 * sig / Rg - 0.1 + off : sig / Rg + 0.1 + off;
		}
	return 99;
}

static void settling_run(const char *dir, long N, double Rg, double off)
{
	run_json(dir, "ok", 1.0, N);
	write_file(dir, "case.txt", DROP_L0_002);
	char *text = malloc(1 << 16);
	assert_non_null(text);
	size_t at = (size_t)snprintf(text, 1 << 16, "t,p_int,pm_int\n");
	for (int q = 0; q <= 800; q++)
		at += (size_t)snprintf(text + at, (1 << 16) - at, "%g,%.12g,%.12g\n", 0.01 * q,
				       settling_p(0.01 * q, Rg, off, 0), settling_p(0.01 * q, Rg, off, 1));
	write_file(dir, "series.csv", text);
	free(text);
}

/* vv settling: R from each run's N and its case's l0 = 0.02 (a fixed l0^2 = 1e-4 halves
   it), the realisations of a radius averaged, the line through the radii per window and
   pressure, a folder without series.csv left out */
static void test_settling(void **state)
{
	(void)state;
	const long N[2] = { 300, 700 };
	double Rg[2];
	char key[2][16];
	for (int r = 0; r < 2; r++) {
		snprintf(key[r], sizeof key[r], "%.3f", sqrt(N[r] * 0.02 * 0.02 / M_PI));
		Rg[r] = strtod(key[r], NULL);
	}
	assert_string_equal(key[0], "0.195");
	settling_run("se/R0.2_s1", N[0], Rg[0], 0.01);
	settling_run("se/R0.2_s2", N[0], Rg[0], -0.01);
	settling_run("se/R0.3_s1", N[1], Rg[1], 0.0);
	run_json("se/R0.3_s2", "ok", 1.0, 5); /* no series.csv: left out */
	const char *names[4] = { "R0.2_s1", "R0.2_s2", "R0.3_s1", "R0.3_s2" };
	struct mpf_error err = { 0 };
	char *echo;
	assert_int_equal(settling_study("se", NULL, names, 4, &echo, &err), MPF_OK);
	assert_string_equal(echo, slurp(path_in("se", "settling.csv")));
	free(echo);
	struct data_text t;
	assert_int_equal(data_text_read(path_in("se", "settling.csv"), &t, &err), MPF_OK);
	assert_int_equal(t.n, 8);
	for (size_t r = 0; r < t.n; r++) {
		int t1 = 2 + 2 * (int)(r / 2), virial = (int)(r % 2);
		double sig = (virial ? 0.5 : 1) * (0.07 + 0.005 * t1), c = virial ? -0.1 : 0.1;
		assert_true(data_text_num(&t, r, 0) == t1);
		assert_string_equal(data_text_get(&t, r, 1), virial ? "virial" : "Eq6");
		assert_true(fabs(data_text_num(&t, r, 2) - sig) < 2e-4);
		assert_true(fabs(data_text_num(&t, r, 3) - c) < 2e-4);
		/* the cells R:P_in_R, the first under "R", the rest under "P_in_R..." */
		char want[128], got[128];
		snprintf(want, sizeof want, "%s:%.4f,%s:%.4f", key[0], sig + c * Rg[0], key[1], sig + c * Rg[1]);
		snprintf(got, sizeof got, "%s,%s", data_text_get(&t, r, 4), data_text_get(&t, r, 5));
		assert_string_equal(got, want);
	}
	data_text_free(&t);
}

/* pm_int of a protocol fixture: rows to t_end - 1 - 0.01, then 100 samples in the last
   1.0 (t_end - 0.99 ... t_end), y(i) for the i-th of them */
static void protocol_run(const char *dir, double t_end, double (*y)(int, double), double a)
{
	write_file(dir, "run.json", "{}\n");
	char *text = malloc(1 << 16);
	assert_non_null(text);
	size_t at = (size_t)snprintf(text, 1 << 16, "t,pm_int\n");
	int q0 = (int)lround((t_end - 1) * 100);
	for (int q = 0; q < q0; q++)
		at += (size_t)snprintf(text + at, (1 << 16) - at, "%g,9\n", 0.01 * q);
	for (int i = 0; i < 100; i++)
		at += (size_t)snprintf(text + at, (1 << 16) - at, "%.12g,%.12g\n", 0.01 * (q0 + 1 + i), y(i, a));
	write_file(dir, "series.csv", text);
	free(text);
}

/* the long run: 0.6 +- 0.003 alternating in blocks of 10 samples (se 0.003 / 3) */
static double long_y(int i, double a)
{
	return a + ((i / 10) % 2 ? -0.003 : 0.003);
}

/* a protocol run: a + 0.01 per unit time about the middle of its 100 samples */
static double trend_y(int i, double a)
{
	return a + 0.01 * 0.01 * (i - 49.5);
}

/* vv protocol: the mean, the se of 10 blocks and the drift over the last 1.0 of each run,
   the long run named by its end (here t = 6), the summary from the table as written */
static void test_protocol(void **state)
{
	(void)state;
	protocol_run("pr/long", 6, long_y, 0.6);
	const double a[3] = { 0.5, 0.52, 0.54 };
	const char *names[3] = { "R0.2_s1", "R0.2_s2", "R0.2_s3" };
	for (int k = 0; k < 3; k++) {
		char sub[64];
		snprintf(sub, sizeof sub, "pr/%s", names[k]);
		protocol_run(sub, 2.5, trend_y, a[k]);
	}
	struct mpf_error err = { 0 };
	char *sum;
	assert_int_equal(settling_study("pr", "long", names, 3, &sum, &err), MPF_OK);
	struct data_text t;
	assert_int_equal(data_text_read(path_in("pr", "protocol.csv"), &t, &err), MPF_OK);
	assert_int_equal(t.n, 4);
	assert_string_equal(data_text_get(&t, 0, 0), "long_t6");
	assert_string_equal(data_text_get(&t, 2, 0), "protocol_R0.2_s2");
	assert_true(fabs(data_text_num(&t, 0, 1) - 0.6) < 1e-9);
	assert_true(fabs(data_text_num(&t, 0, 2) - 0.001) < 1e-9);
	/* a trend g: block means g 0.1 (b - 4.5), se = g sqrt(0.825 / 90), drift g 0.99 */
	const double g = 0.01;
	for (size_t r = 1; r < 4; r++) {
		assert_true(fabs(data_text_num(&t, r, 1) - a[r - 1]) < 1e-6);
		assert_true(fabs(data_text_num(&t, r, 2) - g * sqrt(0.825 / 90)) < 1e-6);
		assert_true(fabs(data_text_num(&t, r, 3) - g * 0.99) < 1e-6);
	}
	data_text_free(&t);
	char want[512];
	double sd = 0.02;
	snprintf(want, sizeof want,
		 "protocol (3 runs): p_mech 0.5200, sd %.4f; long run without it (t = 6): 0.6000 +- "
		 "0.0010; difference 0.0800 = %.1f combined sd\n",
		 sd, 0.08 / sqrt(sd * sd * (1 + 1.0 / 3) + 1e-6));
	assert_string_equal(sum, want);
	assert_string_equal(slurp(path_in("pr", "protocol.txt")), want);
	free(sum);
	/* a run with fewer than 10 samples in its last 1.0 is an error that names it */
	write_file("pr/R0.2_s3", "series.csv", "t,pm_int\n0,1\n0.5,1\n1,1\n");
	assert_int_not_equal(settling_study("pr", "long", names, 3, &sum, &err), MPF_OK);
	free(sum);
	assert_non_null(strstr(err.msg, "R0.2_s3/series.csv"));
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test_setup_teardown(test_film_states, tmp_setup, tmp_teardown),
		cmocka_unit_test_setup_teardown(test_drop_states, tmp_setup, tmp_teardown),
		cmocka_unit_test_setup_teardown(test_variant_row, tmp_setup, tmp_teardown),
		cmocka_unit_test_setup_teardown(test_adopt, tmp_setup, tmp_teardown),
		cmocka_unit_test_setup_teardown(test_settling, tmp_setup, tmp_teardown),
		cmocka_unit_test_setup_teardown(test_protocol, tmp_setup, tmp_teardown),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
