/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The algebraic-multigrid Woodbury path (precond.h, amg.h) against the CHOLMOD one:
   the same solution to the solver tolerance, the same outer iteration counts,
   momentum conserved to the solver tolerance, and bit-identical steps on 1 and 2
   threads. hypre needs MPI: the group setup starts it (singleton, no mpirun). */
#include <omp.h>

#include "amg.h"
#include "diagnostics.h"
#include "operators.h"
#include "testutil.h"

#define TOL 1e-12 /* the case default (case_keys.c says why) */

static int mpi_setup(void **state)
{
	(void)state;
	struct mpf_error err = { 0 };
	if (amg_start(&err)) {
		print_error("%s\n", err.msg);
		return -1;
	}
	return 0;
}

static int mpi_teardown(void **state)
{
	(void)state;
	amg_stop();
	return 0;
}

static void random_field(const struct sim *s, double *x, unsigned seed)
{
	srand(seed);
	size_t n = s->P.n;
	for (size_t i = 0; i < 2 * n; i++)
		x[i] = (i % n) < s->P.nf ? 2.0 * rand() / RAND_MAX - 1.0 : 0.0;
}

/* Solve A x = b with CR and the Woodbury preconditioner of the case text. */
static void solve(const char *text, double **xo, double **bo, struct sim *s, int *iters)
{
	sim_from_text(s, text);
	size_t n = s->P.n, N = 2 * n;
	for (size_t k = 0; k < n; k++)
		s->lam[k] = s->c.lambda + (s->P.eps[k] > 0 ? s->c.kappa * s->c.dt : 0.0);
	double *b = calloc(N, 8), *x = calloc(N, 8);
	random_field(s, b, 7);
	struct mpf_error err = { 0 };
	if (woodbury_setup(s, &err))
		fail_msg("woodbury_setup: %s", err.msg);
	struct linop A = { N, ops_apply, woodbury_apply, s, 0.0 };
	struct linsolve_result res;
	assert_int_equal(s->ls->solve(&A, b, x, TOL, 100, s->work, &res), 0);
	*iters = res.iterations;
	*xo = x;
	*bo = b;
}

/* Two configurations of the Woodbury solve (Table 1, a scene, then `a` or `b`). Both
   meet ||b - A x|| <= TOL ||b||, so ||A (x_b - x_a)|| <= 2 TOL ||b||: the residual of
   the difference is the bound that does not depend on cond(A). The scenes: a jittered
   free drop, and a block over a wall (wall rows in S). `b` must not cost outer
   iterations: at most one more than `a`. check (or NULL) sees both states and both
   iteration counts. */
static void solves_agree(const char *a, const char *b,
			 void (*check)(const struct sim *sa, const struct sim *sb, int ita, int itb))
{
	const char *scenes[] = {
		"fluid_disk = 0 0 0.1\njitter = 0.1\nt_end = 1\n",
		"fluid_rect = 0 0.04 0.12 0.12\nwall_rect = -0.04 0 0.16 0.04\njitter = 0.2\nt_end = 1\nmu = 0.01\n",
	};
	for (int q = 0; q < 2; q++) {
		char t1[1024], t2[1024];
		snprintf(t1, sizeof t1, TABLE1 "%s%s", scenes[q], a);
		snprintf(t2, sizeof t2, TABLE1 "%s%s", scenes[q], b);
		struct sim s1, s2;
		double *x1, *x2, *b1, *b2;
		int it1, it2;
		solve(t1, &x1, &b1, &s1, &it1);
		solve(t2, &x2, &b2, &s2, &it2);
		size_t N = 2 * s1.P.n;
		double *d = calloc(N, 8), *Ad = calloc(N, 8);
		for (size_t i = 0; i < N; i++)
			d[i] = x2[i] - x1[i];
		ops_apply(&s1, d, Ad);
		double rel = sqrt(linsolve_dot(Ad, Ad, N) / linsolve_dot(b1, b1, N));
		double dx = sqrt(linsolve_dot(d, d, N) / linsolve_dot(x1, x1, N));
		print_message("  scene %d (%zu particles): CR iterations %d and %d; ||A dx|| / ||b|| %.2e, "
			      "||dx|| / ||x|| %.2e\n",
			      q, s1.P.n, it1, it2, rel, dx);
		assert_true(rel <= 2 * TOL);
		assert_true(it2 <= it1 + 1);
		if (check)
			check(&s1, &s2, it1, it2);
		free(x1);
		free(x2);
		free(b1);
		free(b2);
		free(d);
		free(Ad);
		sim_free(&s1);
		sim_free(&s2);
	}
}

static void amg_check(const struct sim *sa, const struct sim *sb, int ita, int itb)
{
	(void)sa;
	(void)ita;
	(void)itb;
	assert_int_equal(sb->precond, PRECOND_WOODBURY_AMG);
	print_message("    AMG: %.1f CG per S^-1\n", woodbury_inner_iterations(sb->pc));
}

/* CHOLMOD (simplicial, auto's choice below 10^4 particles) against AMG */
static void test_amg_matches_cholmod(void **state)
{
	(void)state;
	solves_agree("preconditioner = woodbury\n", "preconditioner = woodbury_amg\n", amg_check);
}

/* test_sim.c's momentum test with the AMG path: a translating, rotating free drop,
   300 steps. Momentum changes only through the solver residual (1e-12 relative per
   step), so the bound of test_sim.c holds: 1e-10 relative for P and L. */
static void test_amg_momentum(void **state)
{
	(void)state;
	struct sim s;
	sim_from_text(&s, TABLE1 "fluid_disk = 0 0 0.05\nt_end = 1\ntranslate = 0.3 0.1\nomega = 2\n"
				 "strain_rate = 0.5\ndomain = -1 -1 1 1\npreconditioner = woodbury_amg\n");
	struct diag d;
	struct mpf_error err = { 0 };
	sim_diagnose(&s, &d);
	double p0 = hypot(d.px, d.py), l0 = d.lz;
	for (int k = 0; k < 300; k++)
		if (sim_step(&s, &err))
			fail_msg("step: %s", err.msg);
	sim_diagnose(&s, &d);
	double dp = fabs(hypot(d.px, d.py) - p0) / p0, dl = fabs(d.lz - l0) / fabs(l0);
	print_message("  woodbury_amg: |dP|/P %.2e  |dL|/L %.2e, %.2f CR iterations per step\n", dp, dl,
		      (double)s.iters_total / s.step);
	assert_true(dp <= 1e-10);
	assert_true(dl <= 1e-10);
	sim_free(&s);
}

/* House rule 12: 20 steps of a strained drop (Table 1 plus `extra`) on 1 and on 2
   threads give bit-identical positions and velocities. */
static void steps_thread_independent(const char *extra)
{
	double *out[2];
	size_t nf = 0;
	char text[1024];
	snprintf(text, sizeof text, TABLE1 "fluid_disk = 0 0 0.1\nstrain_rate = 1\nt_end = 1\n%s", extra);
	for (int t = 0; t < 2; t++) {
		omp_set_num_threads(t + 1);
		struct sim s;
		sim_from_text(&s, text);
		struct mpf_error err = { 0 };
		for (int k = 0; k < 20; k++)
			if (sim_step(&s, &err))
				fail_msg("step: %s", err.msg);
		nf = s.P.nf;
		out[t] = malloc(4 * nf * sizeof(double));
		memcpy(out[t], s.P.x, nf * sizeof(double));
		memcpy(out[t] + nf, s.P.y, nf * sizeof(double));
		memcpy(out[t] + 2 * nf, s.P.u, nf * sizeof(double));
		memcpy(out[t] + 3 * nf, s.P.v, nf * sizeof(double));
		sim_free(&s);
	}
	omp_set_num_threads(1);
	assert_memory_equal(out[0], out[1], 4 * nf * sizeof(double));
	free(out[0]);
	free(out[1]);
}

/* with hypre in the loop */
static void test_amg_thread_independent(void **state)
{
	(void)state;
	steps_thread_independent("preconditioner = woodbury_amg\n");
}

/* `auto` takes CHOLMOD below the crossover and AMG from it on, the symplectic step's
   crossover or the full-implicit step's for the simplicial factorisation, the
   supernodal one's for either step; the others pass. */
static void test_auto(void **state)
{
	(void)state;
	size_t nx = PRECOND_AUTO_CROSSOVER, nf = PRECOND_AUTO_CROSSOVER_FULL;
	assert_true(nf > nx);
	assert_int_equal(precond_resolve(PRECOND_AUTO, nx - 1, 0, 0), PRECOND_WOODBURY);
	assert_int_equal(precond_resolve(PRECOND_AUTO, nx, 0, 0), PRECOND_WOODBURY_AMG);
	assert_int_equal(precond_resolve(PRECOND_AUTO, nx, 1, 0), PRECOND_WOODBURY);
	assert_int_equal(precond_resolve(PRECOND_AUTO, nf - 1, 1, 0), PRECOND_WOODBURY);
	assert_int_equal(precond_resolve(PRECOND_AUTO, nf, 1, 0), PRECOND_WOODBURY_AMG);
	assert_int_equal(precond_resolve(PRECOND_WOODBURY, 10 * nf, 1, 0), PRECOND_WOODBURY);
	assert_int_equal(precond_resolve(PRECOND_BLOCK_JACOBI, 10 * nx, 0, 0), PRECOND_BLOCK_JACOBI);
	/* with the supernodal factorisation, AMG only from PRECOND_AUTO_CROSSOVER_SUPERNODAL */
	size_t ns = PRECOND_AUTO_CROSSOVER_SUPERNODAL;
	assert_true(ns > nf);
	for (int full = 0; full < 2; full++) {
		assert_int_equal(precond_resolve(PRECOND_AUTO, nf, full, 1), PRECOND_WOODBURY);
		assert_int_equal(precond_resolve(PRECOND_AUTO, ns - 1, full, 1), PRECOND_WOODBURY);
		assert_int_equal(precond_resolve(PRECOND_AUTO, ns, full, 1), PRECOND_WOODBURY_AMG);
	}
}

static void supernodal_check(const struct sim *sa, const struct sim *sb, int ita, int itb)
{
	assert_int_equal(sa->factor, FACTOR_SIMPLICIAL);
	assert_int_equal(sb->factor, FACTOR_SUPERNODAL);
	assert_true(ita <= itb + 1);
	print_message("    supernodal through %s\n", precond_blas());
}

/* CHOLMOD's supernodal LL' (BLAS) against its simplicial LDL' (no BLAS): the same
   solution to the solver tolerance, and the same CR iteration count within one. */
static void test_supernodal_matches_simplicial(void **state)
{
	(void)state;
	solves_agree("preconditioner = woodbury\nfactorisation = simplicial\n",
		     "preconditioner = woodbury\nfactorisation = supernodal\n", supernodal_check);
}

/* with BLAS in the loop: the full-implicit step and the supernodal factor */
static void test_supernodal_thread_independent(void **state)
{
	(void)state;
	steps_thread_independent("integrator = full_implicit\npreconditioner = woodbury\nfactorisation = supernodal\n");
}

/* factorisation = auto: supernodal from FACTOR_AUTO_SUPERNODAL particles, and only
   with OpenBLAS; the explicit choices pass; the case default is auto. */
static void test_factor_auto(void **state)
{
	(void)state;
	size_t nc = FACTOR_AUTO_SUPERNODAL;
	assert_int_equal(factor_resolve(FACTOR_AUTO, nc - 1, 1), FACTOR_SIMPLICIAL);
	assert_int_equal(factor_resolve(FACTOR_AUTO, nc, 1), FACTOR_SUPERNODAL);
	assert_int_equal(factor_resolve(FACTOR_AUTO, 100 * nc, 0), FACTOR_SIMPLICIAL);
	assert_int_equal(factor_resolve(FACTOR_SUPERNODAL, 10, 0), FACTOR_SUPERNODAL);
	assert_int_equal(factor_resolve(FACTOR_SIMPLICIAL, 100 * nc, 1), FACTOR_SIMPLICIAL);
	assert_string_equal(factor_name(FACTOR_SUPERNODAL), "supernodal");
	assert_string_equal(factor_name(FACTOR_AUTO), "auto");
	assert_string_equal(factor_name(FACTOR_AUTO + 1), "?");
	/* the names come from the case file's table of values (case_enum_name) */
	assert_string_equal(precond_name(PRECOND_WOODBURY_AMG), "woodbury_amg");
	assert_string_equal(precond_name(PRECOND_AUTO), "auto");
	assert_string_equal(precond_name(-1), "?");
	assert_string_equal(case_enum_name("dt", 0), "?");
	/* run.json names a factorisation only where one is made */
	assert_string_equal(precond_factor_name(PRECOND_WOODBURY, FACTOR_SUPERNODAL), "supernodal");
	assert_string_equal(precond_factor_name(PRECOND_WOODBURY, FACTOR_SIMPLICIAL), "simplicial");
	assert_string_equal(precond_factor_name(PRECOND_WOODBURY_AMG, FACTOR_SUPERNODAL), "none");
	assert_string_equal(precond_factor_name(PRECOND_BLOCK_JACOBI, FACTOR_SIMPLICIAL), "none");
	assert_string_equal(precond_factor_name(PRECOND_NONE, FACTOR_SIMPLICIAL), "none");
	struct sim s;
	sim_from_text(&s, TABLE1 "fluid_disk = 0 0 0.1\nt_end = 1\n");
	assert_int_equal(s.c.factorisation, FACTOR_AUTO);
	assert_int_equal(s.factor, FACTOR_SIMPLICIAL);
	sim_free(&s);
	assert_int_equal(strncmp(precond_blas(), "OpenBLAS ", 9) == 0, precond_have_openblas());
}

/* Under make test-sanitize, LeakSanitizer asks this before its check at exit. OpenMPI
   (MPI_Init for hypre) leaves allocations in its dlopen'ed plugins, unloaded at
   MPI_Finalize, so their frames have no module name and tests/lsan.supp cannot reach
   them: this one suite skips the leak check; ASan's and UBSan's other checks stay on,
   and every other suite keeps its leak check. */
__attribute__((used)) int __lsan_is_turned_off(void)
{
	return 1;
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_amg_matches_cholmod),
		cmocka_unit_test(test_amg_momentum),
		cmocka_unit_test(test_amg_thread_independent),
		cmocka_unit_test(test_auto),
		cmocka_unit_test(test_supernodal_matches_simplicial),
		cmocka_unit_test(test_supernodal_thread_independent),
		cmocka_unit_test(test_factor_auto),
	};
	return cmocka_run_group_tests(tests, mpi_setup, mpi_teardown);
}
