/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The surface and strain forces are exact negative gradients of their energies
   (docs/model.md: F_s = -dE_s/dx, Eq. (11); F_kappa = -dE_P/dx), checked by central
   differences on a disordered patch with a free surface and a wall; and the
   frozen flat-surface values that fix the surface threshold and the surface energy. */
#include <stdlib.h>

#include "operators.h"
#include "testutil.h"

/* A 10 x 6 block of fluid over a 4-layer wall, jittered by +-0.2 l0 so that the
   strain term is active (compressed pairs) and no lattice symmetry helps. */
static const char *patch(const char *extra, char *buf, size_t n)
{
	snprintf(buf, n,
		 "%sfluid_rect = 0 0.04 0.10 0.10\nwall_rect = -0.04 0 0.14 0.04\n"
		 "jitter = 0.2\nseed = 7\nt_end = 1\n%s\n",
		 TABLE1, extra);
	return buf;
}

static double energy_s(struct sim *s)
{
	sim_refresh_or_fail(s);
	return s->st->energy(s, NULL);
}

static double energy_p(struct sim *s)
{
	sim_refresh_or_fail(s);
	return ops_strain_energy(s);
}

/* max over fluid particles and axes of |F + dE/dx|, relative to max |F|. The step
   h = 1e-6 l0: the truncation error of the central difference is O(h^2 E''') ~
   1e-12 relative, round-off eps E / h ~ 1e-10 relative, both far below 1e-6. */
static double gradient_error(struct sim *s, double (*energy)(struct sim *), const double *fx, const double *fy)
{
	double h = 1e-6 * s->k.l0, err = 0, fbig = 0;
	for (size_t i = 0; i < s->P.nf; i++) {
		double *coord[2] = { &s->P.x[i], &s->P.y[i] };
		const double *f[2] = { fx, fy };
		for (int a = 0; a < 2; a++) {
			double x0 = *coord[a];
			*coord[a] = x0 + h;
			double ep = energy(s);
			*coord[a] = x0 - h;
			double em = energy(s);
			*coord[a] = x0;
			double fd = -(ep - em) / (2 * h);
			err = fmax(err, fabs(fd - f[a][i]));
			fbig = fmax(fbig, fabs(f[a][i]));
		}
	}
	energy(s);
	assert_true(fbig > 0);
	return err / fbig;
}

static void check_gradients(const char *extra)
{
	char buf[2048];
	struct sim s;
	sim_from_text(&s, patch(extra, buf, sizeof buf));
	size_t n = s.P.n;
	double *fx = calloc(n, sizeof *fx), *fy = calloc(n, sizeof *fy), *p = calloc(n, sizeof *p);
	sim_refresh_or_fail(&s);
	s.st->force(&s, fx, fy);
	double es = gradient_error(&s, energy_s, fx, fy);
	memset(fx, 0, n * sizeof *fx);
	memset(fy, 0, n * sizeof *fy);
	ops_strain_pressure(&s, p);
	ops_pressure_force(&s, p, fx, fy);
	int compressed = 0;
	for (size_t i = 0; i < n; i++)
		compressed += s.P.eps[i] > 0;
	assert_true(compressed > 5); /* the kappa term is really exercised */
	double ep = gradient_error(&s, energy_p, fx, fy);
	print_message("  [%s] surface %.2e  strain %.2e\n", extra, es, ep);
	assert_true(es <= 1e-6);
	assert_true(ep <= 1e-6);
	free(fx);
	free(fy);
	free(p);
	sim_free(&s);
}

static void test_gradients_default(void **state)
{
	(void)state;
	check_gradients("");
}
static void test_gradients_choices(void **state)
{
	(void)state;
	check_gradients("ps_clip = yes");
	check_gradients("ns0_self = yes\nstrain_clip = no");
	check_gradients("normalisation = N0\nreading = S");
}

/* The comparison pair models (docs/model.md), F_i = sum_j U'(r_ij) e_ij = -dE/dx_i with
   E = sum over pairs U. The check is relative, so any positive strength serves (1). */
static void test_gradients_pair_models(void **state)
{
	(void)state;
	check_gradients("surface_model = pairwise\npair_strength = 1");
	check_gradients("surface_model = tm\npair_strength = 1");
}

/* Frozen flat surface: a periodic film (periodic in x, free top and bottom) on the
   perfect lattice. rho_s of the outermost layer and the next fix the default
   surface threshold (case_keys.c); the surface energy per unit length of one surface
   is docs/model.md's 0.076 (self excluded) and 0.063 (self included). */
static void test_flat_surface(void **state)
{
	(void)state;
	const double expect[2] = { 0.076, 0.063 };
	for (int self = 0; self < 2; self++) {
		struct sim s;
		char text[1024];
		snprintf(text, sizeof text,
			 "%sfluid_rect = 0 0 0.4 0.3\nperiodic_x = 0 0.4\nt_end = 1\nns0_self = %s\n", TABLE1,
			 self ? "yes" : "no");
		sim_from_text(&s, text);
		double e = s.st->energy(&s, NULL) / (2 * 0.4); /* two surfaces of length 0.4 */
		double top = 0, second = 0;
		for (size_t i = 0; i < s.P.nf; i++) {
			if (fabs(s.P.y[i] - 0.29) < 1e-9)
				top = s.P.rhos[i];
			if (fabs(s.P.y[i] - 0.28) < 1e-9)
				second = s.P.rhos[i];
		}
		print_message("  self=%d: surface energy %.5f per length, rho_s layer1 %.4f layer2 %.4f\n", self, e,
			      top, second);
		assert_close(e, expect[self], 0.0005); /* docs/model.md quotes 2 digits */
		if (!self) {
			assert_true(top < s.c.surface_threshold);
			assert_true(second > s.c.surface_threshold);
		}
		sim_free(&s);
	}
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_gradients_default),
		cmocka_unit_test(test_gradients_choices),
		cmocka_unit_test(test_gradients_pair_models),
		cmocka_unit_test(test_flat_surface),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
