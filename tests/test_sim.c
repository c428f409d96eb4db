/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The time step as a whole (docs/model.md, "consequences the tests must show"): with no
   walls and no gravity, linear and angular momentum are conserved to the solver
   residual; without surface tension the energy budget closes to O(dt); with surface
   tension the budget is measured and printed for each integrator, not asserted (the
   explicit strain term under the surface prestress is known to create energy). */
#include "diagnostics.h"
#include "integrator.h"
#include "testutil.h"

struct budget {
	double p0, p1, l0, l1, e0, emax_dev, emech_rise;
};

static void run(const char *text, long steps, struct budget *b)
{
	struct sim s;
	sim_from_text(&s, text);
	struct diag d;
	struct mpf_error err = { 0 };
	sim_diagnose(&s, &d);
	b->p0 = hypot(d.px, d.py);
	b->l0 = d.lz;
	b->e0 = d.ekin + d.ep + d.es + d.eg;
	b->emax_dev = 0;
	double emin = b->e0, rise = 0, pmax = 0, lmax = 0;
	for (long k = 0; k < steps; k++) {
		if (sim_step(&s, &err))
			fail_msg("step: %s", err.msg);
		sim_diagnose(&s, &d);
		double em = d.ekin + d.ep + d.es + d.eg;
		b->emax_dev = fmax(b->emax_dev, fabs(em + d.dissipated - b->e0));
		rise = fmax(rise, em - emin);
		emin = fmin(emin, em);
		pmax = fmax(pmax, hypot(d.px - 0, d.py - 0));
		lmax = fmax(lmax, fabs(d.lz));
	}
	b->p1 = hypot(d.px, d.py);
	b->l1 = d.lz;
	b->emech_rise = rise;
	sim_free(&s);
}

#define DROP TABLE1 "fluid_disk = 0 0 0.05\nt_end = 1\n"

/* Translating (0.3, 0.1) and rotating (omega = 2) free drop, 300 steps: every
   internal force is pairwise and central, so momentum changes only through the
   solver residual (1e-12 relative per step) and round-off. Under reading N: 1e-10
   relative to |P0|, and for L relative to |L0|. Under reading S
   the floor is round-off in the sum of bulk-viscous terms that are cond(A) ~ 1 +
   V lambda |B|^2 / (m/dt) ~ 1.2e5 times the mass term (lambda = 10000): the bound is
   steps * DBL_EPSILON * cond(A) = 300 * 2.2e-16 * 1.2e5 = 8e-9. */
static void test_momentum(void **state)
{
	(void)state;
	const char *variants[] = { "", "integrator = implicit_strain", "reading = S" };
	const double bound[] = { 1e-10, 1e-10, 8e-9 };
	for (int q = 0; q < 3; q++) {
		char text[1024];
		snprintf(text, sizeof text,
			 "%stranslate = 0.3 0.1\nomega = 2\nstrain_rate = 0.5\ndomain = -1 -1 1 1\n%s\n", DROP,
			 variants[q]);
		struct budget b;
		run(text, 300, &b);
		double dp = fabs(b.p1 - b.p0) / b.p0, dl = fabs(b.l1 - b.l0) / fabs(b.l0);
		print_message("  [%s] |dP|/P %.2e  |dL|/L %.2e\n", variants[q], dp, dl);
		assert_true(dp <= bound[q]);
		assert_true(dl <= bound[q]);
	}
}

/* a = 0, a jittered start (+-0.1 l0): the strain energy relaxes through the bulk
   viscosity. Symplectic Euler with the implicit dissipation is first order: the
   budget error must fall by about 2 when dt halves (1.6 .. 2.5 allows for the
   changing mix of terms). */
static void test_energy_budget_order(void **state)
{
	(void)state;
	double err[2];
	for (int h = 0; h < 2; h++) {
		char text[1024];
		snprintf(text, sizeof text, "%sa = 0\njitter = 0.1\ndt = %g\n", DROP, h ? 0.0005 : 0.001);
		struct budget b;
		run(text, h ? 400 : 200, &b);
		err[h] = b.emax_dev / b.e0;
		print_message("  a = 0, dt = %g: max |E + D - E0| / E0 = %.3e\n", h ? 0.0005 : 0.001, err[h]);
	}
	double ratio = err[0] / err[1];
	print_message("  ratio %.2f (first order: 2)\n", ratio);
	assert_true(ratio > 1.6 && ratio < 2.5);
}

/* With surface tension: measured, printed, not asserted (see the file comment). */
static void test_energy_with_surface_tension(void **state)
{
	(void)state;
	const char *variants[] = { "integrator = symplectic",
				   "integrator = implicit_strain",
				   "integrator = full_implicit",
				   "reading = S",
				   "reading = S\nintegrator = implicit_strain",
				   "reading = S\nintegrator = full_implicit" };
	for (int q = 0; q < 6; q++) {
		char text[1024];
		snprintf(text, sizeof text, "%sstrain_rate = 1\n%s\n", DROP, variants[q]);
		struct budget b;
		run(text, 300, &b);
		print_message("  [%s] E0 %.4e, max |E + D - E0| / E0 = %.3e, largest rise of E_mech %.3e\n",
			      variants[q], b.e0, b.emax_dev / b.e0, b.emech_rise);
	}
}

/* struct timing's partition (sim.h): search is a part of neighbour, and the
   preconditioner's parts are parts of solve. */
static void check_timing(const struct timing *t)
{
	assert_true(t->search > 0 && t->search <= t->neighbour);
	assert_true(t->forces >= 0 && t->solve >= 0);
	assert_true(t->assembly + t->analysis + t->factorisation + t->triangular <= t->solve);
}

/* Full-implicit (backward Euler) is dissipative: E_mech + dissipated never rises
   above its start, beyond the Newton tolerance (1e-6 relative residual, whose energy
   error is of that order of E0); linear momentum stays conserved (every force is an
   antisymmetric pair force), angular momentum is not (see integrator_full.c). */
static void full_implicit_case(const char *extra)
{
	struct budget b;
	char text[1024];
	snprintf(text, sizeof text,
		 "%sstrain_rate = 1\ntranslate = 0.3 0.1\ndomain = -1 -1 1 1\n"
		 "integrator = full_implicit\n%s\n",
		 DROP, extra);
	struct sim s;
	sim_from_text(&s, text);
	if (s.st->pair)
		sim_calibrate_pair(&s, SIGMA_MANYBODY);
	struct diag d;
	struct mpf_error err = { 0 };
	sim_diagnose(&s, &d);
	double e0 = d.ekin + d.ep + d.es + d.eg, p0 = hypot(d.px, d.py), rise = 0;
	for (int k = 0; k < 200; k++) {
		if (sim_step(&s, &err))
			fail_msg("step: %s", err.msg);
		sim_diagnose(&s, &d);
		rise = fmax(rise, d.ekin + d.ep + d.es + d.eg + d.dissipated - e0);
	}
	double dp = fabs(hypot(d.px, d.py) - p0) / p0;
	print_message(
		"  full_implicit [%s]: largest rise of E + D %.2e of E0, |dP|/P %.2e, %.1f CR iterations per step\n",
		extra, rise / e0, dp, (double)s.iters_total / 200);
	assert_true(rise <= 1e-6 * fabs(e0)); /* a pair model's E0 is a negative binding energy */
	assert_true(dp <= 1e-10);
	/* the Newton iterates' list checks count in search and not in solve: counted in
	   both, run.json's "fields" = neighbour - search would go negative */
	check_timing(&s.tm);
	sim_free(&s);
	(void)b;
}

/* the many-body model, and the pairwise model (a pair potential: the full-implicit step
   takes its Hessian through st->pair) */
static void test_full_implicit(void **state)
{
	(void)state;
	full_implicit_case("");
	full_implicit_case("surface_model = pairwise\npair_strength = 1");
}

/* The linearly implicit step (newton = linear) on the drop of full_implicit_case.
   With newton_accept at or below newton_tol it iterates to the fixed point of the
   full Newton iteration, so the two runs end within the Newton tolerance's reach of
   each other (a relative residual of 1e-6 leaves |du| ~ 1e-6 |u| a step: 1e-8 l0 in
   50 steps here; the bound is 1e-6 l0). With its default acceptance (1e-2) every step
   ends at or below it, in fewer Newton steps than the full iteration's, and momentum
   stays conserved: every force and the dissipative operator are antisymmetric pair
   terms, so only the linear residual's sum moves it. The energy of the step, which
   no longer solves backward Euler exactly, is printed here and checked on every
   benchmark run (energy_budget, emech_monotone). */
static void test_linear_newton(void **state)
{
	(void)state;
	const char *modes[] = { "newton = full", "newton = linear\nnewton_accept = 1e-9", "newton = linear" };
	struct sim s[3];
	for (int q = 0; q < 3; q++) {
		char text[1024];
		snprintf(text, sizeof text,
			 "%sstrain_rate = 1\ntranslate = 0.3 0.1\ndomain = -1 -1 1 1\n"
			 "integrator = full_implicit\n%s\n",
			 DROP, modes[q]);
		sim_from_text(&s[q], text);
	}
	struct diag d;
	sim_diagnose(&s[2], &d);
	double e0 = d.ekin + d.ep + d.es + d.eg, p0 = hypot(d.px, d.py), rise = 0;
	struct mpf_error err = { 0 };
	const int steps = 50;
	for (int k = 0; k < steps; k++) {
		for (int q = 0; q < 3; q++)
			if (sim_step(&s[q], &err))
				fail_msg("step (%s): %s", modes[q], err.msg);
		sim_diagnose(&s[2], &d);
		rise = fmax(rise, d.ekin + d.ep + d.es + d.eg + d.dissipated - e0);
	}
	double dmax = 0, dlin = 0;
	for (size_t i = 0; i < s[0].P.nf; i++) {
		dmax = fmax(dmax, hypot(s[1].P.x[i] - s[0].P.x[i], s[1].P.y[i] - s[0].P.y[i]));
		dlin = fmax(dlin, hypot(s[2].P.x[i] - s[0].P.x[i], s[2].P.y[i] - s[0].P.y[i]));
	}
	double l0 = s[0].c.l0, dp = fabs(hypot(d.px, d.py) - p0) / p0;
	print_message("  linear to newton_tol: %.2e l0 from full Newton; linear: %.2e l0, %.2f Newton steps a step "
		      "(full: %.2f), largest residual %.2e, rise of E + D %.2e of E0, |dP|/P %.2e\n",
		      dmax / l0, dlin / l0, (double)s[2].newton_total / steps, (double)s[0].newton_total / steps,
		      s[2].residual_max, rise / e0, dp);
	assert_true(dmax <= 1e-6 * l0);
	assert_true(s[1].residual_max <= s[1].c.newton_tol);
	assert_true(s[2].residual_max <= s[2].c.newton_accept);
	assert_true(s[2].newton_total < s[0].newton_total);
	assert_true(dp <= 1e-10);
	for (int q = 0; q < 3; q++)
		sim_free(&s[q]);
}

/* struct timing's partition (check_timing) after one symplectic step. The initial
   list build of sim_init used to be counted in search and not in neighbour, so
   run.json's "fields" (neighbour - search) went negative in short runs (5 steps of
   the R = 0.3 drop: -0.32 ms). */
static void test_timing_partition(void **state)
{
	(void)state;
	struct sim s;
	sim_from_text(&s, DROP);
	assert_true(s.tm.search == 0 && s.tm.neighbour == 0);
	struct mpf_error err = { 0 };
	if (sim_step(&s, &err))
		fail_msg("step: %s", err.msg);
	check_timing(&s.tm);
	sim_free(&s);
}

/* The analytic Hessian product of the full-implicit step (two linear pair sweeps)
   against central differences of the force, on a disordered drop (jitter 0.2 l0, so
   that strains of both signs, the strain clip and pairs near both cut-offs occur),
   under each [choice] that changes the energy. The difference quotient is accurate to
   about 1e-10 of |H v| here (truncation h^2 and round-off eps |F| / h at h |v| = 1e-6 l0). */
static void test_full_hessian(void **state)
{
	(void)state;
	/* the pair models at the strength of sigma = 0.076 (sim_calibrate_pair), where their
	   force is of the size of the many-body one; also with kappa = 0, where the strain
	   term, whose Hessian dominates the product under reading N, does not hide theirs */
	const char *variants[] = { "",
				   "ps_clip = yes",
				   "ns0_self = yes",
				   "strain_clip = no",
				   "normalisation = N0",
				   "surface_model = none",
				   "surface_model = pairwise\npair_strength = 1",
				   "surface_model = tm\npair_strength = 1",
				   "surface_model = pairwise\npair_strength = 1\nkappa = 0\nlambda = 100",
				   "surface_model = tm\npair_strength = 1\nkappa = 0\nlambda = 100" };
	for (size_t q = 0; q < sizeof variants / sizeof variants[0]; q++) {
		char text[1024];
		snprintf(text, sizeof text, "%sjitter = 0.2\nseed = 3\nintegrator = full_implicit\n%s\n", DROP,
			 variants[q]);
		struct sim s;
		sim_from_text(&s, text);
		if (s.st->pair)
			sim_calibrate_pair(&s, SIGMA_MANYBODY);
		size_t n = s.P.n;
		double *v = calloc(2 * n, sizeof *v), *ha = calloc(2 * n, sizeof *ha), *hf = calloc(2 * n, sizeof *hf);
		assert_non_null(v);
		assert_non_null(ha);
		assert_non_null(hf);
		unsigned long long r = 12345;
		for (size_t i = 0; i < s.P.nf; i++)
			for (int c = 0; c < 2; c++) {
				r = r * 6364136223846793005ULL + 1442695040888963407ULL;
				v[c * n + i] = (double)(r >> 11) / 9007199254740992.0 - 0.5;
			}
		struct mpf_error err = { 0 };
		assert_int_equal(integrator_full_hessian(&s, v, ha, 0, &err), MPF_OK);
		assert_int_equal(integrator_full_hessian(&s, v, hf, 1, &err), MPF_OK);
		double d2 = 0, a2 = 0;
		for (size_t i = 0; i < 2 * n; i++) {
			d2 += (ha[i] - hf[i]) * (ha[i] - hf[i]);
			a2 += hf[i] * hf[i];
		}
		double rel = a2 > 0 ? sqrt(d2 / a2) : sqrt(d2);
		print_message("  [%s] |Hv analytic - Hv fd| / |Hv| = %.2e\n", variants[q], rel);
		if (strcmp(variants[q], "surface_model = none") != 0 || a2 > 0)
			assert_true(rel < 1e-8);
		free(v);
		free(ha);
		free(hf);
		sim_free(&s);
	}
}

/* The level watch of a capillary rise (sim_level_difference): a pool at rest on
   [0, 0.40) x [0, 0.20), a narrow column of 10 sites and a wide one of 30. Above y0 =
   0.05 both are full to 0.20: levels 0.15 and 0.15. Ten particles taken from the
   wide column's bottom row (below y0) and put above the narrow one raise its level by
   10 l0^2 / 0.1 = l0 and leave the wide one's; moving y0 by a row changes both
   levels alike, and not their difference. */
static void test_level_difference(void **state)
{
	(void)state;
	struct sim s;
	sim_from_text(&s, TABLE1 "fluid_rect = 0 0 0.40 0.20\nt_end = 1\n");
	const double col[4] = { -0.005, 0.095, 0.095, 0.395 };
	assert_true(fabs(sim_level_difference(&s, col, 0.05)) < 1e-12);
	int moved = 0;
	for (size_t i = 0; i < s.P.nf; i++)
		if (s.P.x[i] > 0.095 && s.P.x[i] < 0.195 && s.P.y[i] < 0.005) {
			s.P.x[i] -= 0.10;
			s.P.y[i] = 0.25;
			moved++;
		}
	assert_int_equal(moved, 10);
	double d = sim_level_difference(&s, col, 0.05);
	assert_true(fabs(d - 0.01) < 1e-12);
	assert_true(fabs(sim_level_difference(&s, col, 0.055) - d) < 1e-12);
	assert_true(fabs(sim_level_difference(&s, col, 0.045) - d) < 1e-12);
	sim_free(&s);
}

/* A scene whose estimated memory exceeds the limit is refused before any particle is
   made, with the estimate in the message: a drop of R = 0.3 (about 2,800 particles,
   about 25 MB by the estimate) against a limit of 1 MB, then against 1 GB it builds. */
static void test_memory_refused(void **state)
{
	(void)state;
	struct case_params c;
	struct mpf_error err = { 0 };
	case_defaults(&c);
	assert_int_equal(case_load_string(&c, TABLE1 "fluid_disk = 0 0 0.3\nt_end = 1\n", "test", &err), 0);
	struct sim s;
	setenv("MPF_MEMORY_LIMIT", "1e6", 1);
	assert_int_not_equal(sim_init(&s, &c, &err), 0);
	unsetenv("MPF_MEMORY_LIMIT");
	assert_non_null(strstr(err.msg, "refused"));
	assert_non_null(strstr(err.msg, "2.83e+03 particles"));
	sim_free(&s);
	setenv("MPF_MEMORY_LIMIT", "1e9", 1);
	err = (struct mpf_error){ 0 };
	assert_int_equal(sim_init(&s, &c, &err), 0);
	unsetenv("MPF_MEMORY_LIMIT");
	sim_free(&s);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_momentum),
		cmocka_unit_test(test_energy_budget_order),
		cmocka_unit_test(test_energy_with_surface_tension),
		cmocka_unit_test(test_full_implicit),
		cmocka_unit_test(test_linear_newton),
		cmocka_unit_test(test_timing_partition),
		cmocka_unit_test(test_full_hessian),
		cmocka_unit_test(test_level_difference),
		cmocka_unit_test(test_memory_refused),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
