/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Another code's runs (docs/foreign.md, verify/vv_peer.c) on synthetic run folders in the
   foreign format, written here, whose answers are known by construction:
   - a drop whose x and y axes oscillate, x (1 + a e^(-gamma t) cos(omega t)), y over the
     same: the period 2 pi / omega and Eq. (12)'s sigma with the inertia rho + rho_outer;
   - two menisci, arcs of known radii and apices with the top particle of every column on
     its arc and no surface field: the surface found by the solver's rule, Eq. (14)'s sigma;
   - disks whose particles carry the code's own pressure sigma / R + c: the Laplace slope;
   - folders with a piece missing: the error names the file and the field.
   The same path as vv peer: vv_case_load, vv_case_runs, vv_run_read, vv_peer_derive, the
   method's judge; and the command itself on the drop. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>

#include "testutil.h"
#include "vv.h"

#define MAXP 4096

struct pts {
	size_t n;
	double x[MAXP], y[MAXP], type[MAXP], p[MAXP];
};

static void add(struct pts *P, double x, double y, int type, double p)
{
	assert_true(P->n < MAXP);
	P->x[P->n] = x;
	P->y[P->n] = y;
	P->type[P->n] = type;
	P->p[P->n++] = p;
}

/* One snapshot of the foreign format: positions, the field 'type' (unless no_type) and
   'pressure' (when pressure is set), t in the title line. */
static void write_snap(const char *dir, int k, double t, const struct pts *P, int no_type, int pressure)
{
	char path[700];
	snprintf(path, sizeof path, "%s/snap_%06d.vtk", dir, k);
	struct data_snap s = { .t = t, .step = k, .n = P->n, .x = (double *)P->x, .y = (double *)P->y };
	if (!no_type) {
		snprintf(s.fname[s.nfield], sizeof s.fname[0], "type");
		s.ncomp[s.nfield] = 1;
		s.f[s.nfield++] = (double *)P->type;
	}
	if (pressure) {
		snprintf(s.fname[s.nfield], sizeof s.fname[0], "pressure");
		s.ncomp[s.nfield] = 1;
		s.f[s.nfield++] = (double *)P->p;
	}
	struct mpf_error err = { 0 };
	assert_int_equal(data_snap_write(path, &s, "synthetic foreign run", &err), MPF_OK);
}

static void write_run_json(const char *dir, double t)
{
	char path[700];
	snprintf(path, sizeof path, "%s/run.json", dir);
	FILE *f = fopen(path, "w");
	assert_non_null(f);
	fprintf(f, "{\"status\": \"ok\", \"t\": %.10g, \"wall_s\": 1.5, \"steps\": 100, \"code\": \"synthetic\"}\n", t);
	fclose(f);
}

static const char *run_dir(const char *rel)
{
	static char d[600];
	snprintf(d, sizeof d, "%s/runs/%s", tmp_dir(), rel);
	assert_int_equal(vv_mkdirs(d), 0);
	return d;
}

/* The lattice disk of radius R at spacing 0.01 (the case's l0) */
static void disk(struct pts *P, double R, double p)
{
	for (int i = -60; i <= 60; i++)
		for (int j = -60; j <= 60; j++)
			if (hypot(0.01 * i, 0.01 * j) < R)
				add(P, 0.01 * i, 0.01 * j, VV_PEER_FLUID, p);
}

/* One judgement: the case, its runs, the benchmark's values and checks. */
struct judged {
	struct vv_case vc;
	struct vv_run runs[VV_MAX_RUNS];
	struct vv_bench b;
	struct vv_checks ck;
	struct mpf_error err;
};

/* The judge's path of vv peer for one case: load, runs, run.json, derive, judge; the
   status, with j (calloc'd) in *out for judged_free. */
static int judge(const char *case_path, struct judged **out)
{
	struct judged *j = *out = calloc(1, sizeof *j);
	assert_non_null(j);
	char root[600], data[600];
	snprintf(root, sizeof root, "%s/runs", tmp_dir());
	snprintf(data, sizeof data, "%s/data", tmp_dir());
	assert_int_equal(vv_mkdirs(data), 0);
	assert_int_equal(vv_case_load(&j->vc, case_path, "full", &j->err), MPF_OK);
	int n = 0, st;
	assert_int_equal(vv_case_runs(&j->vc, root, j->runs, &n, &j->err), MPF_OK);
	for (int r = 0; r < n; r++) {
		struct mpf_error e2 = { 0 };
		vv_run_read(&j->runs[r], j->vc.t_end, &e2);
		if ((st = vv_peer_derive(&j->vc, &j->runs[r], &j->err)))
			return st;
	}
	j->b.run_sigma = calloc(n, sizeof(double));
	assert_non_null(j->b.run_sigma);
	st = vv_method_find(j->vc.method)->judge(&j->vc, j->runs, n, data, &j->b, &j->ck, &j->err);
	if (!st)
		vv_peer_report(&j->vc, j->runs, n, &j->b);
	return st;
}

static struct judged *judge_ok(const char *case_path)
{
	struct judged *j;
	assert_int_equal(judge(case_path, &j), MPF_OK);
	return j;
}

static void judged_free(struct judged *j)
{
	vv_bench_free(&j->b);
	free(j->ck.c);
	free(j);
}

static const double OSC_W = 2 * M_PI / 0.5, OSC_G = 0.5, OSC_A = 0.05;

static const char *osc_case(void)
{
	return tmp_write("drop.ini", TABLE1 "fluid_disk = 0 0 0.1\nt_end = 2\n\n[verify]\nmethod = oscillation\n"
					    "fit_t0 = 0.5\nfit_t1 = 2\nsigma_input = 0.02\nrho_outer = 1\n");
}

static void osc_fixture(const char *dir, int no_type)
{
	struct pts *P0 = calloc(1, sizeof *P0), *P = calloc(1, sizeof *P);
	assert_non_null(P0);
	assert_non_null(P);
	disk(P0, 0.1, 0);
	for (int k = 0; k <= 100; k++) {
		double t = 0.02 * k, s = 1 + OSC_A * exp(-OSC_G * t) * cos(OSC_W * t);
		P->n = 0;
		for (size_t i = 0; i < P0->n; i++)
			add(P, P0->x[i] * s, P0->y[i] / s, VV_PEER_FLUID, 0);
		add(P, 0.5, 0.5, VV_PEER_OTHER, 0); /* a point of the fluid around it: not the drop's */
		write_snap(dir, k, t, P, no_type, 0);
	}
	write_run_json(dir, 2);
	free(P0);
	free(P);
}

static void test_peer_oscillation(void **state)
{
	(void)state;
	const char *path = osc_case();
	osc_fixture(run_dir("drop/s1"), 0);
	struct judged *j = judge_ok(path);
	const struct vv_bench *b = &j->b;
	/* R: the equivalent radius of the drop's points (the other fluid's point is not one) */
	assert_int_equal(j->runs[0].fluid, 305);
	assert_int_equal(j->runs[0].particles, 306);
	double R = sqrt(305 * 1e-4 / M_PI), sigma = 2.0 * R * R * R * (OSC_W * OSC_W + OSC_G * OSC_G) / 6;
	const struct vv_item *T = vv_get(b, "period"), *Tin = vv_get(b, "period_input"), *g = vv_get(b, "gamma");
	assert_non_null(T);
	assert_non_null(Tin);
	assert_non_null(g);
	print_message("  synthetic drop: period %.9f (0.5), gamma %.9f (0.5), sigma %.9f (%.9f)\n", T->v, g->v,
		      b->sigma, sigma);
	assert_true(fabs(T->v - 0.5) < 1e-6);
	assert_true(fabs(g->v - OSC_G) < 1e-5);
	assert_true(fabs(b->sigma - sigma) < 1e-6 * sigma);
	/* the period the input sigma implies, with the same inertia */
	assert_true(fabs(Tin->v - vv_eq12_period(0.02, 2.0, R)) < 1e-12);
	assert_true(fabs(vv_get(b, "sigma_over_input")->v - b->sigma / 0.02) < 1e-12);
	assert_non_null(strstr(vv_get(b, "energy_route")->s, "not applicable"));
	assert_true(isnan(vv_get(b, "es_per_length_t0")->v));
	judged_free(j);
}

/* The menisci: inner gap [0.035, 0.155] (plates at x in [0, 0.04) and [0.16, 0.2)), outer
   gap [0.195, 0.795], periodic in x over [0, 0.8); arcs of radii R1 = 0.1 and R2 = 0.6
   about the gaps' middles, apices h1 = 0.8 and h2 = 0.4; a bottom wall below y = 0.2. */
static const double MEN_R1 = 0.1, MEN_R2 = 0.6, MEN_H1 = 0.8, MEN_H2 = 0.4;

static double arc(double x, double xc, double R, double h)
{
	return h + R - sqrt(R * R - (x - xc) * (x - xc));
}

static void test_peer_menisci(void **state)
{
	(void)state;
	const char *path = tmp_write(
		"rise.ini",
		TABLE1 "fluid_rect = 0 0 0.8 0.6\ngravity = 0 -1\nperiodic_x = 0 0.8\n"
		       "domain = 0 0 0.8 2\nt_end = 1\n\n[verify]\nmethod = menisci\ninner_gap = 0.035 0.155\n"
		       "outer_gap = 0.195 0.795\nwall_margin = 0.032\navg_window = 1.0\n");
	const char *dir = run_dir("rise/s1");
	struct pts *P = calloc(1, sizeof *P);
	assert_non_null(P);
	for (int i = 0; i < 80; i++) {
		double x = 0.01 * i;
		int plate = i < 4 || (i >= 16 && i < 20);
		for (int j = 16; j < (plate ? 100 : 20); j++)
			add(P, x, 0.01 * j, VV_PEER_WALL, 0);
		if (plate)
			continue;
		/* a column of fluid from its arc down to the bottom wall */
		double top = i < 16 ? arc(x, 0.095, MEN_R1, MEN_H1) : arc(x, 0.495, MEN_R2, MEN_H2);
		for (double y = top; y >= 0.2; y -= 0.01)
			add(P, x, y, VV_PEER_FLUID, 0);
	}
	for (int k = 0; k <= 4; k++)
		write_snap(dir, k, 0.25 * k, P, 0, 0);
	write_run_json(dir, 1);
	free(P);
	struct judged *j = judge_ok(path);
	const struct vv_bench *b = &j->b;
	double sigma = 1.0 * 1.0 * (MEN_H1 - MEN_H2) / (1 / MEN_R1 - 1 / MEN_R2);
	const struct vv_item *h = vv_get(b, "h1_minus_h2"), *r1 = vv_get(b, "r1"), *r2 = vv_get(b, "r2");
	print_message("  synthetic menisci: h1 - h2 %.9f (0.4), R1 %.9f (0.1), R2 %.9f (0.6), sigma %.9f (%.9f)\n",
		      h->v, r1->v, r2->v, b->sigma, sigma);
	assert_true(fabs(h->v - (MEN_H1 - MEN_H2)) < 1e-9);
	assert_true(fabs(r1->v - MEN_R1) < 1e-9 && fabs(r2->v - MEN_R2) < 1e-9);
	assert_true(fabs(b->sigma - sigma) < 1e-9 * sigma);
	judged_free(j);
}

/* Disks of R = 0.1, 0.2, 0.3 whose every fluid particle has the pressure 0.05 / R + 0.3
   (R of the particle count, as the judge's), +- 1e-4 from one snapshot to the next: the
   slope is 0.05, the intercept 0.3. */
static void test_peer_laplace(void **state)
{
	(void)state;
	const char *path = tmp_write("drops.ini",
				     TABLE1 "fluid_disk = 0 0 0.3\nt_end = 1\n\n[verify]\nmethod = laplace\n"
					    "radii = 0.1 0.2 0.3\navg_window = 0.5\nsigma_input = 0.05\n");
	struct pts *P = calloc(1, sizeof *P);
	assert_non_null(P);
	const double radii[] = { 0.1, 0.2, 0.3 };
	for (int i = 0; i < 3; i++) {
		char rel[64];
		snprintf(rel, sizeof rel, "drops/R%g_s1", radii[i]);
		const char *dir = run_dir(rel);
		P->n = 0;
		disk(P, radii[i], 0);
		double R = sqrt(P->n * 1e-4 / M_PI);
		/* a time series with noise of mean zero over the averaging window [0.5, 1] */
		for (int k = 0; k <= 10; k++) {
			for (size_t q = 0; q < P->n; q++)
				P->p[q] = 0.05 / R + 0.3 + (k % 2 ? 1e-4 : -1e-4);
			write_snap(dir, k, 0.1 * k, P, 0, 1);
		}
		write_run_json(dir, 1);
	}
	free(P);
	struct judged *j = judge_ok(path);
	const struct vv_bench *b = &j->b;
	const struct vv_item *c = vv_get(b, "intercept"), *e = vv_get(b, "sigma_energy");
	print_message("  synthetic drops: sigma %.9f (0.05), intercept %.9f (0.3)\n", b->sigma, c->v);
	assert_true(fabs(b->sigma - 0.05) < 1e-9);
	assert_true(fabs(c->v - 0.3) < 1e-9);
	assert_true(isnan(e->v)); /* the energy route: not applicable */
	assert_true(fabs(vv_get(b, "sigma_over_input")->v - 1) < 1e-7);
	judged_free(j);
}

/* A piece missing: the error names the file and what is missing. */
static void expect_error(const char *case_path, const char *fragment, const char *file)
{
	struct judged *j;
	assert_int_not_equal(judge(case_path, &j), MPF_OK);
	print_message("  %s\n", j->err.msg);
	assert_non_null(strstr(j->err.msg, fragment));
	assert_non_null(strstr(j->err.msg, file));
	judged_free(j);
}

static void test_peer_missing(void **state)
{
	(void)state;
	/* snapshots without the field 'type' */
	osc_fixture(run_dir("drop/s1"), 1);
	expect_error(osc_case(), "no field 'type'", "drop/s1/snap_000000.vtk");
	/* no run.json */
	char cmd[700];
	snprintf(cmd, sizeof cmd, "rm %s/runs/drop/s1/run.json", tmp_dir());
	assert_int_equal(system(cmd), 0);
	expect_error(osc_case(), "run.json: missing", "drop/s1");
	/* the capillary pressure without the code's pressure */
	const char *path = tmp_write("drops.ini",
				     TABLE1 "fluid_disk = 0 0 0.3\nt_end = 1\n\n[verify]\nmethod = laplace\n"
					    "radii = 0.1\navg_window = 0.5\n");
	struct pts *P = calloc(1, sizeof *P);
	assert_non_null(P);
	disk(P, 0.1, 0);
	const char *dir = run_dir("drops/R0.1_s1");
	for (int k = 0; k <= 3; k++)
		write_snap(dir, k, 0.1 * k, P, 0, 0);
	write_run_json(dir, 0.3);
	free(P);
	expect_error(path, "no field 'pressure'", "drops/R0.1_s1/snap_000000.vtk");
	/* no snapshots at all */
	snprintf(cmd, sizeof cmd, "rm %s/snap_*.vtk", dir);
	assert_int_equal(system(cmd), 0);
	expect_error(path, "no snapshot", "drops/R0.1_s1");
}

/* The command: vv peer judges the drop into results.json (exit 0) and names the missing
   field on stderr (exit 2). */
static void test_peer_command(void **state)
{
	(void)state;
	const char *path = osc_case();
	osc_fixture(run_dir("drop/s1"), 0);
	char cmd[2000], out[700];
	snprintf(out, sizeof out, "%s/out/results.json", tmp_dir());
	snprintf(cmd, sizeof cmd, "%s/vv peer %s --runs %s/runs --out %s > %s/log 2>&1", BUILDDIR, path, tmp_dir(), out,
		 tmp_dir());
	assert_int_equal(system(cmd), 0);
	struct json_object *o, *bench, *drop, *v;
	struct mpf_error err = { 0 };
	assert_int_equal(data_json_read(out, &o, &err), MPF_OK);
	assert_true(json_object_object_get_ex(o, "benchmarks", &bench));
	assert_true(json_object_object_get_ex(bench, "drop", &drop));
	assert_true(json_object_object_get_ex(drop, "period", &v));
	assert_true(fabs(json_object_get_double(v) - 0.5) < 1e-6);
	json_object_put(o);
	osc_fixture(run_dir("drop/s1"), 1);
	char log[700], line[1024] = "";
	snprintf(log, sizeof log, "%s/log", tmp_dir());
	int st = system(cmd);
	assert_true(WIFEXITED(st) && WEXITSTATUS(st) == 2);
	FILE *f = fopen(log, "r");
	assert_non_null(f);
	assert_non_null(fgets(line, sizeof line, f));
	fclose(f);
	assert_non_null(strstr(line, "no field 'type'"));
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test_setup_teardown(test_peer_oscillation, tmp_setup, tmp_teardown),
		cmocka_unit_test_setup_teardown(test_peer_menisci, tmp_setup, tmp_teardown),
		cmocka_unit_test_setup_teardown(test_peer_laplace, tmp_setup, tmp_teardown),
		cmocka_unit_test_setup_teardown(test_peer_missing, tmp_setup, tmp_teardown),
		cmocka_unit_test_setup_teardown(test_peer_command, tmp_setup, tmp_teardown),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
