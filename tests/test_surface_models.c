/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The comparison surface models of docs/model.md ("Comparison models (where methods fail)"):
   pairwise (Kondo, Koshizuka, Takimoto 2007), tm (Tartakovsky and Meakin 2005) and csf
   (Brackbill 1992 / Morris 2000), against the many-body model. Properties: the pinned pair
   forms, antisymmetric central pair forces (momentum exact), zero force in the perfect
   lattice's bulk, the bulk virial pressure that tells pair models from the many-body one,
   the flat-face calibration gamma_1 against the model's own energy, CSF's curvature on a
   lattice disk and its net force, and the cases a model refuses. F = -dE/dx of the pair
   models is in test_surface.c, their Hessian product in test_sim.c. */
#include <float.h>

#include "diagnostics.h"
#include "testutil.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

static const char *const pair_models[] = { "pairwise", "tm" };

/* a periodic film on the perfect lattice, free top and bottom (as test_surface.c) */
#define SLAB_LX  0.4
#define SLAB     "fluid_rect = 0 0 0.4 0.3\nperiodic_x = 0 0.4\nt_end = 1\n"
#define SLAB_TOP 0.29 /* the last row of sites */

static void sim_model(struct sim *s, const char *geometry, const char *model, const char *extra)
{
	char text[2048];
	snprintf(text, sizeof text, "%s%ssurface_model = %s\npair_strength = 1\ncsf_sigma = %g\n%s\n", TABLE1, geometry,
		 model, SIGMA_MANYBODY, extra);
	sim_from_text(s, text);
	if (s->st->pair)
		sim_calibrate_pair(s, SIGMA_MANYBODY);
}

/* Deep interior of the slab: farther than 2 res from both faces, so that every
   neighbour's neighbourhood (the many-body P_s, the CSF normals) is complete. */
static int deep(const struct sim *s, size_t i)
{
	double d = 2.0 * s->k.res;
	return s->P.y[i] > d && s->P.y[i] < SLAB_TOP - d;
}

/* The pinned forms (docs/model.md): pairwise f = C (r - l0)(r - res) along e_ij, repulsive
   below l0, attractive up to res, zero beyond; tm: the force on i from j is
   s cos(3 pi r / (2 h)) (x_i - x_j) / r, h = res. And U(res) = 0, U' = T, dT/dr by
   central differences in r (step 1e-7 res: truncation and round-off both ~1e-9 relative,
   checked to 1e-6). */
static void test_pair_forms(void **state)
{
	(void)state;
	for (int m = 0; m < 2; m++) {
		struct sim s;
		sim_model(&s, SLAB, pair_models[m], "");
		double l0 = s.k.l0, h = s.k.res, str = s.c.pair_strength, U = 1.0, dT;
		assert_true(s.st->pair(&s, h, &dT, &U) == 0.0 && U == 0.0 && dT == 0.0);
		assert_true(s.st->pair(&s, 1.5 * h, NULL, NULL) == 0.0);
		for (int k = 1; k < 40; k++) {
			double r = h * k / 40.0, want;
			if (m == 0) {
				want = -str * (r - l0) * (r - h);
				/* T < 0 repulsive below l0, T > 0 attractive between l0 and res */
				if (fabs(r - l0) > 1e-12)
					assert_true((r < l0) == (want < 0));
			} else {
				/* the force on i from j, s cos(.) (x_i - x_j)/r, is T e_ij with T = -s cos(.) */
				want = -str * cos(3.0 * M_PI * r / (2.0 * h));
			}
			double T = s.st->pair(&s, r, &dT, &U);
			assert_close(T, want, 1e-14 * fabs(str) * (m == 0 ? h * h : 1.0));
			double d = 1e-7 * h, Up, Um, dTp, dTm;
			double Tp = s.st->pair(&s, r + d, &dTp, &Up), Tm = s.st->pair(&s, r - d, &dTm, &Um);
			double scale = fabs(str) * (m == 0 ? h * h : 1.0);
			assert_close((Up - Um) / (2 * d), T, 1e-6 * scale);
			assert_close((Tp - Tm) / (2 * d), dT, 1e-6 * scale / h);
		}
		sim_free(&s);
	}
}

/* Antisymmetric central pair forces: the total force and torque on a jittered cluster
   (no walls) vanish up to the rounding of the sums. Each pair's two terms are exact
   negatives (x_ij = -x_ji in floating point), so the bound is that of summation:
   (m + N) eps S with m the largest neighbour count, N the particles and S = sum |T_ij|
   (times the largest |x| for the torque, whose lever arms are rounded separately). */
static void test_pair_momentum(void **state)
{
	(void)state;
	for (int m = 0; m < 2; m++) {
		struct sim s;
		sim_model(&s, "fluid_disk = 0 0 0.06\njitter = 0.2\nseed = 5\nt_end = 1\n", pair_models[m], "");
		size_t n = s.P.n, mmax = 0;
		double *fx = calloc(n, sizeof *fx), *fy = calloc(n, sizeof *fy);
		s.st->force(&s, fx, fy);
		double px = 0, py = 0, lz = 0, S = 0, xmax = 0;
		for (size_t i = 0; i < s.P.nf; i++) {
			px += fx[i];
			py += fy[i];
			lz += s.P.x[i] * fy[i] - s.P.y[i] * fx[i];
			xmax = fmax(xmax, hypot(s.P.x[i], s.P.y[i]));
			size_t cnt = s.nl.start[i + 1] - s.nl.start[i];
			mmax = cnt > mmax ? cnt : mmax;
			for (size_t e = s.nl.start[i]; e < s.nl.start[i + 1]; e++)
				S += fabs(s.st->pair(&s, s.nl.r[e], NULL, NULL));
		}
		double bound = (double)(mmax + s.P.nf) * DBL_EPSILON * S;
		print_message("  [%s] |sum F| %.2e, |sum x F| %.2e, S %.2e, bound %.2e\n", pair_models[m],
			      hypot(px, py), fabs(lz), S, bound);
		assert_true(s.P.n == s.P.nf && s.P.nf > 100);
		assert_true(hypot(px, py) <= bound);
		assert_true(fabs(lz) <= 2.0 * bound * xmax);
		free(fx);
		free(fy);
		sim_free(&s);
	}
}

/* Zero force on the deep interior of the perfect lattice, for every model: by the
   lattice's symmetry each neighbour's pull is cancelled by its mirror image; what is
   left is round-off, 1e-12 of the largest (surface) force. CSF: n = 0 there (below the
   validity threshold by round-off only), so no curvature and no force. */
static void test_lattice_bulk_force(void **state)
{
	(void)state;
	const char *models[] = { "manybody", "pairwise", "tm", "csf" };
	for (int m = 0; m < 4; m++) {
		struct sim s;
		sim_model(&s, SLAB, models[m], "");
		size_t n = s.P.n;
		double *fx = calloc(n, sizeof *fx), *fy = calloc(n, sizeof *fy), fin = 0, fall = 0, nin = 0;
		s.st->force(&s, fx, fy);
		long nd = 0;
		for (size_t i = 0; i < s.P.nf; i++) {
			double f = hypot(fx[i], fy[i]);
			fall = fmax(fall, f);
			if (deep(&s, i)) {
				fin = fmax(fin, f);
				nin = fmax(nin, hypot(s.P.nx[i], s.P.ny[i]));
				nd++;
			}
		}
		print_message("  [%s] deep interior (%ld): max |F| %.2e of the largest %.2e%s", models[m], nd, fin,
			      fall, m == 3 ? "" : "\n");
		if (m == 3)
			print_message(", max |n| res %.2e\n", nin * s.k.res);
		assert_true(nd > 100 && fall > 0);
		assert_true(fin <= 1e-12 * fall);
		if (m == 3) {
			assert_true(nin * s.k.res <= 1e-12);
			assert_true(fin == 0.0); /* no valid normal, no curvature, no force */
		}
		free(fx);
		free(fy);
		sim_free(&s);
	}
}

static double pair_rt(double r, void *ctx)
{
	const struct sim *s = ctx;
	return s->st->pair(s, r, NULL, NULL) * r;
}

/* What distinguishes the models (docs/model.md): in the bulk of the perfect lattice a pair
   attraction leaves a cohesive virial pressure, p = -(1/(2 d V)) sum_j T(r_0j) r_0j < 0,
   of order sigma / res and larger than the largest Laplace pressure of the benchmarks,
   sigma / R at R = 0.1 (the smallest capillary-pressure drop, seed section 3.2); the
   many-body energy has zero value and slope there, so its bulk virial pressure is zero
   up to round-off (1e-12 sigma / res). The measured p_mech (sim_virial) of the deep
   interior is checked against the lattice sum to 1e-10 (round-off of ~30 terms). The
   Eq. (6) pressure is set to zero first: on the perfect lattice it is only the round-off
   of kappa eps (kappa = 1e4 under reading N: ~1e-11), not what is tested here. */
static void test_bulk_virial_pressure(void **state)
{
	(void)state;
	const char *models[] = { "manybody", "pairwise", "tm" };
	for (int m = 0; m < 3; m++) {
		struct sim s;
		sim_model(&s, SLAB, models[m], "");
		double vir[3];
		memset(s.P.p, 0, s.P.n * sizeof *s.P.p);
		sim_virial(&s, vir, s.P.pm);
		double pmin = INFINITY, pmax = -INFINITY, scale = SIGMA_MANYBODY / s.k.res;
		for (size_t i = 0; i < s.P.nf; i++)
			if (deep(&s, i)) {
				pmin = fmin(pmin, s.P.pm[i]);
				pmax = fmax(pmax, s.P.pm[i]);
			}
		if (!s.st->pair) {
			print_message("  [%s] bulk p_mech in [%.2e, %.2e] (sigma / res = %.3g)\n", models[m], pmin,
				      pmax, scale);
			assert_true(fmax(fabs(pmin), fabs(pmax)) <= 1e-12 * scale);
		} else {
			double want = -kernel_lattice_sum(s.k.l0, s.k.res, pair_rt, &s) / (2.0 * MPF_DIM * s.k.V);
			print_message(
				"  [%s] bulk p_mech %.5g (lattice sum %.5g) = %.2f sigma / res = %.1f sigma / R(0.1)\n",
				models[m], pmin, want, pmin / scale, pmin / (SIGMA_MANYBODY / 0.1));
			assert_close(pmin, want, 1e-10 * fabs(want));
			assert_close(pmax, want, 1e-10 * fabs(want));
			assert_true(want < 0);
			assert_true(-want > SIGMA_MANYBODY / 0.1);
		}
		sim_free(&s);
	}
}

/* The calibration reproduced: on the perfect-lattice periodic slab, (E_slab - N e_bulk)
   / (2 L_x) from the model's own energy() (e_bulk: the share of a deep-interior particle)
   is the lattice-sum gamma at that strength, sigma = 0.076 by construction. Both are
   sums of the same U over different bookkeeping (neighbour lists against offsets);
   they agree to round-off, 1e-9 of E_slab / (2 L_x) (some 2e4 terms of both signs). */
static void test_calibration(void **state)
{
	(void)state;
	for (int m = 0; m < 2; m++) {
		struct sim s;
		sim_model(&s, SLAB, pair_models[m], "");
		double *e = calloc(s.P.n, sizeof *e);
		double E = s.st->energy(&s, e), eb = NAN;
		for (size_t i = 0; i < s.P.nf; i++)
			if (deep(&s, i))
				eb = e[i];
		double gamma = (E - (double)s.P.nf * eb) / (2.0 * SLAB_LX);
		double want = s.c.pair_strength * surface_pair_lattice_gamma(&s);
		print_message("  [%s] strength %.6g: slab surface energy %.9g, lattice gamma %.9g\n", pair_models[m],
			      s.c.pair_strength, gamma, want);
		assert_close(want, SIGMA_MANYBODY, 1e-12);
		assert_close(gamma, want, 1e-9 * fabs(E) / (2.0 * SLAB_LX));
		free(e);
		sim_free(&s);
	}
}

/* CSF's colour gradient captures only the particles' part of the jump: sum_i V n_y,i
   over the upper half of the slab, per unit length, is Ms0 / (2 Ns0) with
   Ms0 = (1/d) sum_j r_0j |Ws'(r_0j)| (the pairs straddling the mid-plane, counted as in
   surface_pair_lattice_gamma); so the Laplace pressure is that fraction of sigma / R.
   Checked to 1e-10 (round-off). */
static double sum_rdws(double r, void *ctx)
{
	return -r * kernel_dws(r, *(double *)ctx);
}

static void test_csf_flat_jump(void **state)
{
	(void)state;
	struct sim s;
	sim_model(&s, SLAB, "csf", "");
	double ny = 0;
	for (size_t i = 0; i < s.P.nf; i++)
		if (s.P.y[i] > 0.5 * SLAB_TOP)
			ny += s.P.ny[i];
	double res = s.k.res, ms0 = kernel_lattice_sum(s.k.l0, res, sum_rdws, &res) / MPF_DIM;
	double jump = -s.k.V * ny / SLAB_LX, want = ms0 / (2.0 * s.k.Ns0);
	print_message("  csf: colour jump carried by a flat face %.6f (Ms0 / (2 Ns0) = %.6f)\n", jump, want);
	assert_close(jump, want, 1e-10);
	/* and it is csf's lattice calibration (mpf --lattice-gamma) */
	assert_close(s.st->lattice_gamma(&s), want, 1e-12);
	sim_free(&s);
}

/* CSF on a lattice disk, R = 0.1: the curvature of the free-surface particles (the
   rho_s flag) is about 1/R, positive, and the force points inward. The lattice disk's
   boundary is a staircase of facets (kappa ~ 0) and corners (large kappa), and the
   stencil of valid normals is one-sided (inward): the particles' kappa R ranges over
   0.2 .. 2.0 and its mean comes out 1.32 (measured; 1.22 at R = 0.2 and 1.23 at R = 0.3,
   so the bias is set by the staircase at fixed res / l0, not by R; with csf_threshold
   0.01 the uncorrected divergence normalisation gave 1.37 against 1.29 for the corrected
   one, surface_csf.c). Asserted: every kappa > 0 and the mean kappa R in
   [0.75, 1.35], which catches a sign error and a factor 2 either way. The net force is zero
   by the lattice disk's symmetry; on a slightly jittered disk (0.02 l0) it is small but,
   the force being no pair force, not zero: above 1e-8 of sum |F_i| (far above round-off,
   1e-15), below 1e-2 (measured 1.9e-3; 4e-2 with csf_threshold 0.01, which gives the
   jittered bulk normals). */
static void test_csf_disk(void **state)
{
	(void)state;
	const double R = 0.1;
	for (int jit = 0; jit < 2; jit++) {
		struct sim s;
		sim_model(&s, "fluid_disk = 0 0 0.1\nt_end = 1\n", "csf", jit ? "jitter = 0.02\nseed = 4\n" : "");
		double vir[3];
		sim_fields(&s, vir);
		size_t n = s.P.n;
		double *fx = calloc(n, sizeof *fx), *fy = calloc(n, sizeof *fy);
		s.st->force(&s, fx, fy);
		double kmin = INFINITY, kmax = -INFINITY, ksum = 0, px = 0, py = 0, fabs_sum = 0;
		long ns = 0, outward = 0;
		for (size_t i = 0; i < s.P.nf; i++) {
			px += fx[i];
			py += fy[i];
			fabs_sum += hypot(fx[i], fy[i]);
			if (!s.P.surface[i])
				continue;
			double k = s.P.curv[i];
			kmin = fmin(kmin, k);
			kmax = fmax(kmax, k);
			ksum += k;
			ns++;
			outward += fx[i] * s.P.x[i] + fy[i] * s.P.y[i] >= 0;
		}
		double net = hypot(px, py) / fabs_sum;
		print_message("  csf disk%s: %ld surface particles, kappa R in [%.3f, %.3f], mean %.4f; "
			      "%ld outward; |sum F| / sum |F| %.2e\n",
			      jit ? " (jittered)" : "", ns, kmin * R, kmax * R, ksum / ns * R, outward, net);
		assert_true(ns > 40);
		if (!jit) {
			assert_true(kmin > 0);
			assert_true(ksum / ns * R > 0.75 && ksum / ns * R < 1.35);
			assert_int_equal(outward, 0);
			assert_true(net < 1e-12);
		} else {
			assert_true(net > 1e-8 && net < 1e-2);
		}
		free(fx);
		free(fy);
		sim_free(&s);
	}
}

/* What a model refuses, as error values (mpf exits 2, tests/cli_check.sh): CSF with the
   full-implicit step (no energy to take the Hessian of), a pair model or CSF without
   its strength. */
static void expect_refused(const char *extra, const char *frag)
{
	char text[2048];
	snprintf(text, sizeof text, "%sfluid_disk = 0 0 0.05\nt_end = 1\n%s\n", TABLE1, extra);
	struct case_params c;
	struct mpf_error err = { 0 };
	case_defaults(&c);
	assert_int_equal(case_load_string(&c, text, "test", &err), MPF_OK);
	struct sim s;
	int st = sim_init(&s, &c, &err);
	sim_free(&s);
	if (st != MPF_EINPUT || !strstr(err.msg, frag))
		fail_msg("[%s]: status %d, message '%s' (expected '%s')", extra, st, err.msg, frag);
}

static void test_refused(void **state)
{
	(void)state;
	expect_refused("surface_model = csf\ncsf_sigma = 0.076\nintegrator = full_implicit",
		       "surface_model csf has no energy; full_implicit needs one: use integrator = symplectic");
	expect_refused("surface_model = csf", "csf needs csf_sigma > 0");
	expect_refused("surface_model = pairwise", "pairwise needs pair_strength > 0");
	expect_refused("surface_model = tm", "tm needs pair_strength > 0");
	/* and what they accept */
	struct sim s;
	sim_from_text(&s, TABLE1 "fluid_disk = 0 0 0.05\nt_end = 1\nsurface_model = tm\npair_strength = 0.01\n"
				 "integrator = full_implicit\n");
	sim_free(&s);
	struct case_params c;
	struct mpf_error err = { 0 };
	case_defaults(&c);
	double g;
	assert_int_equal(case_load_string(&c, TABLE1 "fluid_disk = 0 0 0.05\nt_end = 1\n", "test", &err), MPF_OK);
	assert_int_equal(surface_lattice_gamma(&c, &g, &err), MPF_EINPUT); /* many-body: no pair */
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_pair_forms),         cmocka_unit_test(test_pair_momentum),
		cmocka_unit_test(test_lattice_bulk_force), cmocka_unit_test(test_bulk_virial_pressure),
		cmocka_unit_test(test_calibration),        cmocka_unit_test(test_csf_flat_jump),
		cmocka_unit_test(test_csf_disk),           cmocka_unit_test(test_refused),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
