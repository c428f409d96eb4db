/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The theory references (solver/theory.c, docs/theory.md): the quadrature against an
   independent evaluation, the lattice sums against the continuum as r_es / l0 grows,
   the frozen face against the pair models' own lattice calibration, the layer formula
   it prints and the stress of the readings table's kernel hook, the relaxed faces below the frozen ones, linearity in the
   strength, and the virial stress as the energy's derivative under stretching. */
#include <gsl/gsl_integration.h>

#include "diagnostics.h"
#include "operators.h"
#include "testutil.h"
#include "theory.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

/* Table 1 and a case for the theory (its geometry is the theory's own; the case needs one) */
static void table1_case(struct case_params *c, const char *extra)
{
	char text[1024];
	struct mpf_error err = { 0 };
	snprintf(text, sizeof text, "%sfluid_rect = 0 0 0.4 0.3\nperiodic_x = 0 0.4\nt_end = 1\n%s", TABLE1, extra);
	case_defaults(c);
	if (case_load_string(c, text, "test", &err))
		fail_msg("case: %s", err.msg);
}

static double ws_unit(double r, void *ctx)
{
	(void)ctx;
	return kernel_ws(r, 1.0);
}

/* The kernel's share beyond a surface at depth s (units of r_es), from the chord
   int (1 - x^2 - y^2)^2 dx over |x| < c = sqrt(1 - y^2), which is 2 c^5 (1 - 2/3 + 1/5)
   = (16/15) (1 - y^2)^(5/2), and A = pi / 3: a closed form the quadrature never sees,
   by fixed Gauss-Legendre. */
static double share_beyond(double s, gsl_integration_glfixed_table *t)
{
	double sum = 0.0;
	for (size_t k = 0; k < t->n; k++) {
		double y, w;
		gsl_integration_glfixed_point(s, 1.0, k, &y, &w, t);
		sum += w * (16.0 / 15.0) * pow(1.0 - y * y, 2.5);
	}
	return sum / (M_PI / 3.0);
}

/* The deficit integral of W_s converges: at epsrel 1e-10 it matches the closed-form chord
   to 1e-8 relative (the accuracy the reference is held to), at 1e-6 to 1e-6, and
   A = pi r_es^2 / 3.
   The reference: 256 Gauss-Legendre points in s and in y (one of GSL's tabulated orders;
   the nodes it computes for other orders, 200 or 400, move the result by 5e-10);
   measured: 512 points give the same digits, 100 differ by 3e-14, and the quadrature
   at 1e-10 agrees with it to 1e-15. */
static void test_quadrature_converges(void **state)
{
	(void)state;
	gsl_integration_glfixed_table *t = gsl_integration_glfixed_table_alloc(256);
	double ref = 0.0;
	for (size_t k = 0; k < t->n; k++) {
		double s, w;
		gsl_integration_glfixed_point(0.0, 1.0, k, &s, &w, t);
		double f = share_beyond(s, t);
		ref += w * f * f;
	}
	gsl_integration_glfixed_table_free(t);
	struct mpf_error err = { 0 };
	double I, A, e;
	assert_int_equal(theory_deficit_integral(ws_unit, NULL, 1.0, 1e-10, &I, &A, &e, &err), MPF_OK);
	assert_close(A, M_PI / 3.0, 1e-12);
	assert_close(I, ref, 1e-8 * ref);
	assert_true(e <= 1e-8 * I);
	double I6;
	assert_int_equal(theory_deficit_integral(ws_unit, NULL, 1.0, 1e-6, &I6, NULL, NULL, &err), MPF_OK);
	assert_close(I6, ref, 1e-6 * ref);
}

/* The many-body continuum prints (a rho0 r_es / (2 l0^2)) [n_c / (n_c - 1 + self)]^2 I:
   the self term changes it by exactly ((n_c - 1) / n_c)^2, n_c = pi r_es^2 / (3 l0^2). */
static void test_continuum_self_term(void **state)
{
	(void)state;
	struct case_params c;
	struct mpf_error err = { 0 };
	double s0, s1, I;
	table1_case(&c, "");
	assert_int_equal(theory_continuum(&c, 1e-10, &s0, NULL, &err), MPF_OK);
	c.ns0_self = 1;
	assert_int_equal(theory_continuum(&c, 1e-10, &s1, NULL, &err), MPF_OK);
	double nc = M_PI * c.res * c.res / (3.0 * c.l0 * c.l0);
	assert_close(s1 / s0, pow((nc - 1.0) / nc, 2), 1e-10);
	assert_int_equal(theory_deficit_integral(ws_unit, NULL, 1.0, 1e-10, &I, NULL, NULL, &err), MPF_OK);
	assert_close(s1, c.a * 1.0 * c.res / (2.0 * c.l0 * c.l0) * I, 1e-10 * s1);
}

/* The frozen face's lattice sum tends to the continuum as r_es / l0 grows (l0, r_e, a
   fixed; r_es = 3.2, 6.4, 12.8 l0), for every model and both faces: |lattice / continuum
   - 1| shrinks at each doubling and ends below 2% (measured: docs/theory.md). */
static void test_lattice_tends_to_continuum(void **state)
{
	(void)state;
	const char *models[] = { "manybody", "pairwise", "tm" };
	const double q[] = { 3.2, 6.4, 12.8 };
	for (int m = 0; m < 3; m++)
		for (int face = 0; face < 2; face++) {
			double prev = INFINITY;
			for (int k = 0; k < 3; k++) {
				struct case_params c;
				char extra[128];
				snprintf(extra, sizeof extra, "surface_model = %s\npair_strength = 1\nres = %.17g\n",
					 models[m], q[k] * 0.01);
				table1_case(&c, extra);
				struct mpf_error err = { 0 };
				double sc;
				struct theory_face_result r;
				if (theory_continuum(&c, 1e-10, &sc, NULL, &err) || theory_frozen(&c, face, &r, &err))
					fail_msg("%s", err.msg);
				double dev = fabs(r.gamma / sc - 1.0);
				print_message(
					"%-8s (%s) r_es/l0 %4.1f: lattice %.6g continuum %.6g, ratio - 1 = %+.4f\n",
					models[m], face ? "11" : "10", q[k], r.gamma, sc, r.gamma / sc - 1.0);
				assert_true(dev < prev);
				prev = dev;
			}
			assert_true(prev < 0.02);
		}
}

/* The frozen (10) face from the slab's particles equals the pair models' own lattice
   calibration, -(1 / (2 l0)) sum_{b >= 1} b U(r_ab) (surface_pair_lattice_gamma): two
   routes through the same pair function, to round-off. And the many-body face equals the
   layer formula it prints, (a / (2 rho0 l0)) sum_k (rho0 - rho_s,k)^2. */
static void test_frozen_face_formulas(void **state)
{
	(void)state;
	const char *pairs[] = { "pairwise", "tm" };
	for (int m = 0; m < 2; m++) {
		struct case_params c;
		char extra[128];
		snprintf(extra, sizeof extra, "surface_model = %s\npair_strength = 2.5\n", pairs[m]);
		table1_case(&c, extra);
		struct mpf_error err = { 0 };
		struct theory_face_result r;
		double g1;
		assert_int_equal(theory_frozen(&c, THEORY_FACE_10, &r, &err), MPF_OK);
		assert_int_equal(surface_lattice_gamma(&c, &g1, &err), MPF_OK);
		assert_close(r.gamma, 2.5 * g1, 1e-11 * fabs(r.gamma));
	}
	struct case_params c;
	table1_case(&c, "");
	struct mpf_error err = { 0 };
	struct theory_face_result r;
	assert_int_equal(theory_frozen(&c, THEORY_FACE_10, &r, &err), MPF_OK);
	double sum = 0.0;
	for (int k = 0; k < r.nlayers; k++)
		sum += pow(1.0 - r.layer_rhos[k], 2);
	assert_close(r.gamma, c.a / (2.0 * c.l0) * sum, 1e-11 * r.gamma);
	/* and it is the frozen (10) lattice value, 0.076 */
	assert_close(r.gamma, 0.076, 0.0005);
	/* the readings table's stress with a kernel of its own, given the adopted W_s', is the
	   adopted stress of the solver's virial */
	double t;
	assert_int_equal(theory_frozen_stress_kernel(&c, kernel_dws, 1.0, &t, &err), MPF_OK);
	assert_close(t, r.stress, 1e-12 * r.stress);
}

/* The relaxed faces of the many-body model lie below both frozen faces (its bulk energy
   is zero, so every excess here is over the same bulk), the reconstructed one below the
   layer-relaxed one (its minimiser may move the particles the layers hold together).
   The reconstruction: one start on a 12-column slab, to keep the test short. */
static void test_relaxed_below_frozen(void **state)
{
	(void)state;
	struct case_params c;
	table1_case(&c, "");
	struct mpf_error err = { 0 };
	struct theory_face_result f10, f11, lay, rec;
	struct theory_relax_opts o;
	assert_int_equal(theory_frozen(&c, THEORY_FACE_10, &f10, &err), MPF_OK);
	assert_int_equal(theory_frozen(&c, THEORY_FACE_11, &f11, &err), MPF_OK);
	theory_relax_defaults(&o, THEORY_RELAX_LAYERS);
	assert_int_equal(theory_relaxed(&c, &o, &lay, &err), MPF_OK);
	theory_relax_defaults(&o, THEORY_RELAX_FREE);
	o.starts = 1;
	o.cols = 12;
	assert_int_equal(theory_relaxed(&c, &o, &rec, &err), MPF_OK);
	print_message("frozen (10) %.6f (11) %.6f, relaxed %.6f, reconstructed %.6f (stress %.6f, %.6f)\n", f10.gamma,
		      f11.gamma, lay.gamma, rec.gamma, lay.stress, rec.stress);
	assert_true(lay.gamma < f10.gamma && lay.gamma < f11.gamma);
	assert_true(rec.gamma < lay.gamma);
}

/* Every reference is linear in the strength: a -> 3 a (many-body), pair_strength -> 3 x
   (pair models) scales the continuum and the frozen faces by 3 to round-off. The relaxed
   face balances E_s against E_P, so it scales by 3 when kappa scales with a (a change of
   the energy unit; to the minimiser's tolerance, 1e-6); with a alone the surface presses
   harder on the strain term and the face relaxes further: measured 0.76% below linear
   at 3 a, held here to 1.5%. */
static void test_linear_in_strength(void **state)
{
	(void)state;
	const char *models[] = { "manybody", "pairwise", "tm" };
	for (int m = 0; m < 3; m++) {
		struct case_params c1, c3;
		char extra[128];
		snprintf(extra, sizeof extra, "surface_model = %s\npair_strength = 1\n", models[m]);
		table1_case(&c1, extra);
		c3 = c1;
		if (m == 0)
			c3.a = 3.0 * c1.a;
		else
			c3.pair_strength = 3.0 * c1.pair_strength;
		struct mpf_error err = { 0 };
		double s1, s3;
		assert_int_equal(theory_continuum(&c1, 1e-10, &s1, NULL, &err), MPF_OK);
		assert_int_equal(theory_continuum(&c3, 1e-10, &s3, NULL, &err), MPF_OK);
		assert_close(s3, 3.0 * s1, 1e-12 * fabs(s3));
		for (int face = 0; face < 2; face++) {
			struct theory_face_result r1, r3;
			assert_int_equal(theory_frozen(&c1, face, &r1, &err), MPF_OK);
			assert_int_equal(theory_frozen(&c3, face, &r3, &err), MPF_OK);
			assert_close(r3.gamma, 3.0 * r1.gamma, 1e-12 * fabs(r3.gamma));
			assert_close(r3.stress, 3.0 * r1.stress, 1e-12 * fabs(r3.stress));
		}
	}
	struct case_params c1, c3, c3a;
	table1_case(&c1, "");
	c3 = c1;
	c3.a = 3.0 * c1.a;
	c3a = c3;
	c3.kappa = 3.0 * c1.kappa;
	struct theory_relax_opts o;
	theory_relax_defaults(&o, THEORY_RELAX_LAYERS);
	struct theory_face_result r1, r3, r3a;
	struct mpf_error err = { 0 };
	assert_int_equal(theory_relaxed(&c1, &o, &r1, &err), MPF_OK);
	assert_int_equal(theory_relaxed(&c3, &o, &r3, &err), MPF_OK);
	assert_int_equal(theory_relaxed(&c3a, &o, &r3a, &err), MPF_OK);
	print_message("relaxed: a %.8f, 3a and 3 kappa %.8f, 3a %.8f (over 3)\n", r1.gamma, r3.gamma / 3,
		      r3a.gamma / 3);
	assert_close(r3.gamma, 3.0 * r1.gamma, 1e-6 * r3.gamma);
	assert_close(r3.stress, 3.0 * r1.stress, 1e-6 * r3.stress);
	assert_true(r3a.gamma < 3.0 * r1.gamma && r3a.gamma > (1.0 - 0.015) * 3.0 * r1.gamma);
}

/* The stress route is the energy's derivative: stretching a frozen slab along x by
   x -> (1 + h) x (period too) changes E_s + E_P by -(int p_xx dA) h to first order, with
   int p_xx dA the pair virial (sim_virial) the stress route reads. One-sided (a stretch:
   a squeeze would wake the clipped strain energy, whose second derivative jumps at the
   lattice's eps = 0), second order, (-3 E(0) + 4 E(h) - E(2h)) / (2 h), h = 1e-6:
   truncation ~h^2, round-off ~1e-16 E / h, both below 1e-7 relative. */
static double stretched_energy(struct sim *s, const double *x0, double lx0, double h)
{
	for (size_t i = 0; i < s->P.n; i++)
		s->P.x[i] = x0[i] * (1.0 + h);
	s->pb.lx = lx0 * (1.0 + h);
	sim_refresh_or_fail(s);
	return s->st->energy(s, NULL) + ops_strain_energy(s);
}

static void test_virial_is_derivative(void **state)
{
	(void)state;
	const char *models[] = { "manybody", "pairwise", "tm" };
	for (int m = 0; m < 3; m++) {
		char text[1024];
		snprintf(text, sizeof text,
			 "%sfluid_rect = 0 0 0.12 0.1\nperiodic_x = 0 0.12\nt_end = 1\nsurface_model = %s\n"
			 "pair_strength = 1\n",
			 TABLE1, models[m]);
		struct sim s;
		sim_from_text(&s, text);
		double v[3], h = 1e-6;
		ops_strain_pressure(&s, s.P.p);
		sim_virial(&s, v, NULL);
		double *x0 = malloc(s.P.n * sizeof *x0), lx0 = s.pb.lx;
		memcpy(x0, s.P.x, s.P.n * sizeof *x0);
		double e0 = stretched_energy(&s, x0, lx0, 0.0), e1 = stretched_energy(&s, x0, lx0, h);
		double e2 = stretched_energy(&s, x0, lx0, 2.0 * h);
		double dE = (-3.0 * e0 + 4.0 * e1 - e2) / (2.0 * h);
		print_message("%-8s dE/dh %.9g, -int p_xx dA %.9g\n", models[m], dE, -v[0]);
		assert_close(dE, -v[0], 1e-7 * fabs(v[0]));
		free(x0);
		sim_free(&s);
	}
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_quadrature_converges),       cmocka_unit_test(test_continuum_self_term),
		cmocka_unit_test(test_lattice_tends_to_continuum), cmocka_unit_test(test_frozen_face_formulas),
		cmocka_unit_test(test_relaxed_below_frozen),       cmocka_unit_test(test_linear_in_strength),
		cmocka_unit_test(test_virial_is_derivative),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
