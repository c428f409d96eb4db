/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Lattice constants against hand values, and the bulk of the initial lattice. */
#include "diagnostics.h"
#include "testutil.h"

/* Hand values for Table 1 (l0 = 0.01, r_e = 0.015, r_es = 0.032). Within r_e: 4
   neighbours at l0 and 4 at sqrt(2) l0. Within r_es: shells r^2/l0^2 = 1, 2, 4, 5,
   8, 9, 10 with 4, 4, 4, 8, 4, 4, 8 sites. */
static void test_lattice_constants(void **state)
{
	(void)state;
	struct kernel k;
	kernel_init(&k, 0.01, 0.015, 0.032, 1.0, KERNEL_NORM_M0, 0);
	double d2 = 0.015 - 0.01 * sqrt(2.0);
	double N0 = 4 * 0.005 * 0.005 + 4 * d2 * d2;
	double M0 = (4 * 0.01 * 2 * 0.005 + 4 * 0.01 * sqrt(2.0) * 2 * d2) / 2;
	double Ns0 = 0;
	int shells[][2] = { { 1, 4 }, { 2, 4 }, { 4, 4 }, { 5, 8 }, { 8, 4 }, { 9, 4 }, { 10, 8 } };
	for (int q = 0; q < 7; q++) {
		double s = 1.0 - shells[q][0] * 1e-4 / (0.032 * 0.032);
		Ns0 += shells[q][1] * s * s;
	}
	assert_close(k.N0, N0, 1e-15 * N0);
	assert_close(k.M0, M0, 1e-15 * M0);
	assert_close(k.Ns0, Ns0, 1e-13);
	assert_close(k.Ns0, 9.68164, 5e-6); /* docs/model.md's printed value, 6 digits */
	assert_close(k.Cn, k.M0, 0);
	assert_close(k.M0 / k.N0, 2.41421356, 1e-8); /* docs/model.md: literal 1/N0 is 2.41x too strong */
	kernel_init(&k, 0.01, 0.015, 0.032, 1.0, KERNEL_NORM_N0, 1);
	assert_close(k.Ns0, Ns0 + 1.0, 1e-13); /* self term: 10.68164 */
	assert_close(k.Cn, k.N0, 0);
	assert_close(k.V, 1e-4, 1e-20);
}

/* W and Ws values and derivatives: the derivative against a central difference. */
static void test_kernel_derivatives(void **state)
{
	(void)state;
	double re = 0.015, res = 0.032, h = 1e-9;
	for (double r = 0.001; r < 0.032; r += 0.0013) {
		double fd = (kernel_w(r + h, re) - kernel_w(r - h, re)) / (2 * h);
		if (fabs(r - re) > 2 * h)
			assert_close(kernel_dw(r, re), fd, 1e-6);
		fd = (kernel_ws(r + h, res) - kernel_ws(r - h, res)) / (2 * h);
		assert_close(kernel_dws(r, res), fd, 1e-5);
	}
	assert_close(kernel_w(re, re), 0, 0);
	assert_close(kernel_ws(res, res), 0, 0);
	assert_close(kernel_ws(0, res), 1, 0);
}

/* In the bulk of the initial lattice (particles farther than r_es from the
   surface, so every kernel sum is complete): n_i = N0, eps_i = 0, rho_s = rho0,
   P_s = 0, to round-off. */
static void test_bulk_of_lattice(void **state)
{
	(void)state;
	for (int self = 0; self < 2; self++) {
		struct sim s;
		char text[1024];
		snprintf(text, sizeof text, "%sfluid_disk = 0 0 0.1\nt_end = 1\nns0_self = %s\n", TABLE1,
			 self ? "yes" : "no");
		sim_from_text(&s, text);
		sim_flags(&s);
		int nbulk = 0;
		for (size_t i = 0; i < s.P.nf; i++) {
			double r = hypot(s.P.x[i], s.P.y[i]);
			if (r > 0.1 - 0.032 - 0.01)
				continue;
			nbulk++;
			assert_close(s.P.nd[i], s.k.N0, 1e-13 * s.k.N0);
			assert_close(s.P.eps[i], 0.0, 1e-12);
			assert_close(s.P.rhos[i], 1.0, 1e-13);
			assert_close(s.P.ps[i], 0.0, 1e-15);
			assert_int_equal(s.P.interior[i], 1);
		}
		assert_true(nbulk > 50);
		sim_free(&s);
	}
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_lattice_constants),
		cmocka_unit_test(test_kernel_derivatives),
		cmocka_unit_test(test_bulk_of_lattice),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
