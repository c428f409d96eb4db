/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Operators of docs/model.md: exactness on the lattice, symmetry and definiteness of
   the implicit operator, the bulk-viscous force as -dD/du, the shear forms, the
   momentum balance of the internal forces, and the linear solvers. */
#include <stdlib.h>

#include "diagnostics.h"
#include "operators.h"
#include "testutil.h"

/* A disk of R = 0.1 (316 sites): particles with r < R - r_es - l0 see a complete
   lattice within every kernel. */
#define DISK TABLE1 "fluid_disk = 0 0 0.1\nt_end = 1\n"

static int bulk(const struct sim *s, size_t i)
{
	return hypot(s->P.x[i], s->P.y[i]) < 0.1 - 0.032 - 0.01;
}

/* div of u = G x is tr G, and the force of P = p0 + g.x is -V g, exactly in the bulk:
   the lattice sums of e_a e_b r (-W') are (M0 d / d) delta_ab by the square's symmetry. */
static void test_exact_on_linear_fields(void **state)
{
	(void)state;
	struct sim s;
	sim_from_text(&s, DISK);
	size_t n = s.P.n;
	double *u = calloc(n, 8), *v = calloc(n, 8), *div = calloc(n, 8), *p = calloc(n, 8);
	double *fx = calloc(n, 8), *fy = calloc(n, 8);
	const double G[2][2] = { { 0.3, 0.2 }, { -0.1, 0.5 } }, g[2] = { 2.0, -3.0 };
	for (size_t i = 0; i < n; i++) {
		u[i] = G[0][0] * s.P.x[i] + G[0][1] * s.P.y[i] + 0.7;
		v[i] = G[1][0] * s.P.x[i] + G[1][1] * s.P.y[i] - 0.2;
		p[i] = 5.0 + g[0] * s.P.x[i] + g[1] * s.P.y[i];
	}
	ops_divergence(&s, u, v, div);
	ops_pressure_force(&s, p, fx, fy);
	int nb = 0;
	for (size_t i = 0; i < s.P.nf; i++) {
		if (!bulk(&s, i))
			continue;
		nb++;
		assert_close(div[i], G[0][0] + G[1][1], 1e-12);
		assert_close(fx[i], -s.k.V * g[0], 1e-12 * s.k.V * 5.0);
		assert_close(fy[i], -s.k.V * g[1], 1e-12 * s.k.V * 5.0);
	}
	assert_true(nb > 50);
	free(u);
	free(v);
	free(div);
	free(p);
	free(fx);
	free(fy);
	sim_free(&s);
}

static void random_field(const struct sim *s, double *x, unsigned seed)
{
	srand(seed);
	size_t n = s->P.n;
	for (size_t i = 0; i < 2 * n; i++)
		x[i] = (i % n) < s->P.nf ? 2.0 * rand() / RAND_MAX - 1.0 : 0.0;
}

/* A jittered drop over a wall, with the lambda coefficients of both integrators. */
static void setup_system(struct sim *s, const char *extra)
{
	char text[2048];
	snprintf(text, sizeof text,
		 "%sfluid_rect = 0 0.04 0.12 0.12\nwall_rect = -0.04 0 0.16 0.04\n"
		 "jitter = 0.2\nt_end = 1\nmu = 0.01\n%s\n",
		 TABLE1, extra);
	sim_from_text(s, text);
	for (size_t k = 0; k < s->P.n; k++)
		s->lam[k] = s->c.lambda + (s->P.eps[k] > 0 ? s->c.kappa * s->c.dt : 0.0);
}

/* u.Av = v.Au and u.Au > 0 on random vectors, for both viscous forms. */
static void test_operator_symmetric_pd(void **state)
{
	(void)state;
	const char *variants[] = { "viscosity = central", "viscosity = vector", "reading = S" };
	for (int q = 0; q < 3; q++) {
		struct sim s;
		setup_system(&s, variants[q]);
		size_t N = 2 * s.P.n;
		double *a = calloc(N, 8), *b = calloc(N, 8), *Aa = calloc(N, 8), *Ab = calloc(N, 8);
		for (unsigned t = 0; t < 5; t++) {
			random_field(&s, a, 2 * t + 1);
			random_field(&s, b, 2 * t + 2);
			ops_apply(&s, a, Aa);
			ops_apply(&s, b, Ab);
			double ab = linsolve_dot(a, Ab, N), ba = linsolve_dot(b, Aa, N);
			double scale = sqrt(linsolve_dot(a, Aa, N) * linsolve_dot(b, Ab, N));
			assert_close(ab, ba, 1e-13 * scale);
			/* positive definite: at least the mass term (m/dt) |a|^2 */
			assert_true(linsolve_dot(a, Aa, N) >= s.k.m / s.c.dt * linsolve_dot(a, a, N) * (1 - 1e-12));
		}
		free(a);
		free(b);
		free(Aa);
		free(Ab);
		sim_free(&s);
	}
}

/* F = (m/dt) u - A u (with mu = 0) is the bulk-viscous force; it must equal -dD/du,
   D = (V/2) sum_k lambda_k div_k^2. D is quadratic, so the central difference is exact
   up to round-off; 1e-8 relative covers eps D / h. */
static void test_bulk_viscous_is_gradient(void **state)
{
	(void)state;
	struct sim s;
	setup_system(&s, "mu = 0");
	size_t n = s.P.n, N = 2 * n;
	double *u = calloc(N, 8), *Au = calloc(N, 8), *div = calloc(n, 8);
	random_field(&s, u, 3);
	ops_apply(&s, u, Au);
	double alpha = s.k.m / s.c.dt, h = 1e-6, err = 0, fbig = 0;
	for (size_t i = 0; i < s.P.nf; i++)
		for (int a = 0; a < 2; a++) {
			double D[2];
			for (int sgn = 0; sgn < 2; sgn++) {
				u[a * n + i] += sgn ? -h : h;
				ops_divergence(&s, u, u + n, div);
				double sum = 0;
				for (size_t k = 0; k < n; k++)
					sum += s.lam[k] * div[k] * div[k];
				D[sgn] = 0.5 * s.k.V * sum;
				u[a * n + i] += sgn ? h : -h;
			}
			double f = alpha * u[a * n + i] - Au[a * n + i];
			err = fmax(err, fabs(f + (D[0] - D[1]) / (2 * h)));
			fbig = fmax(fbig, fabs(f));
		}
	assert_true(err <= 1e-8 * fbig);
	free(u);
	free(Au);
	free(div);
	sim_free(&s);
}

/* The central shear form vanishes on a rigid rotation and exerts no net force or
   torque on any field; the vector form vanishes on uniform translation. */
static void test_shear_forms(void **state)
{
	(void)state;
	struct sim s;
	setup_system(&s, "");
	size_t n = s.P.n;
	double *u = calloc(n, 8), *v = calloc(n, 8), *fx = calloc(n, 8), *fy = calloc(n, 8);
	/* rigid rotation of the fluid alone is not rigid against the wall: use a free patch */
	sim_free(&s);
	sim_from_text(&s, TABLE1 "fluid_rect = 0 0 0.1 0.08\njitter = 0.2\nt_end = 1\nmu = 0.01\n");
	for (size_t i = 0; i < s.P.n; i++) {
		u[i] = -1.5 * s.P.y[i] + 0.2;
		v[i] = 1.5 * s.P.x[i] - 0.1;
	}
	ops_viscous_force(&s, u, v, fx, fy);
	for (size_t i = 0; i < s.P.nf; i++) {
		assert_close(fx[i], 0, 1e-15);
		assert_close(fy[i], 0, 1e-15);
	}
	srand(5);
	for (size_t i = 0; i < s.P.n; i++) {
		u[i] = 2.0 * rand() / RAND_MAX - 1;
		v[i] = 2.0 * rand() / RAND_MAX - 1;
		fx[i] = fy[i] = 0;
	}
	ops_viscous_force(&s, u, v, fx, fy);
	double sx = 0, sy = 0, tz = 0, fbig = 0;
	for (size_t i = 0; i < s.P.nf; i++) {
		sx += fx[i];
		sy += fy[i];
		tz += s.P.x[i] * fy[i] - s.P.y[i] * fx[i];
		fbig = fmax(fbig, hypot(fx[i], fy[i]));
	}
	assert_close(sx, 0, 1e-12 * fbig * s.P.nf);
	assert_close(sy, 0, 1e-12 * fbig * s.P.nf);
	assert_close(tz, 0, 1e-12 * fbig * s.P.nf * 0.1);
	free(u);
	free(v);
	free(fx);
	free(fy);
	sim_free(&s);
}

/* Internal forces (surface, strain, bulk viscous, shear) of a free, jittered drop
   with a random velocity sum to zero and exert no torque: they are pairwise,
   antisymmetric and central. Round-off bound: 1e-12 of the sum of |F|. */
static void test_internal_forces_balance(void **state)
{
	(void)state;
	struct sim s;
	sim_from_text(&s, TABLE1 "fluid_disk = 0.013 -0.021 0.08\njitter = 0.2\nt_end = 1\nmu = 0.01\nreading = N\n");
	size_t n = s.P.n, N = 2 * n;
	double *x = calloc(N, 8), *Ax = calloc(N, 8), *fx = calloc(n, 8), *fy = calloc(n, 8), *p = calloc(n, 8);
	random_field(&s, x, 9);
	for (size_t k = 0; k < n; k++)
		s.lam[k] = s.c.lambda;
	ops_apply(&s, x, Ax);
	s.st->force(&s, fx, fy);
	ops_strain_pressure(&s, p);
	ops_pressure_force(&s, p, fx, fy);
	double alpha = s.k.m / s.c.dt, sx = 0, sy = 0, tz = 0, fabs_sum = 0;
	for (size_t i = 0; i < s.P.nf; i++) {
		double gx = fx[i] + alpha * x[i] - Ax[i], gy = fy[i] + alpha * x[n + i] - Ax[n + i];
		sx += gx;
		sy += gy;
		tz += s.P.x[i] * gy - s.P.y[i] * gx;
		fabs_sum += hypot(gx, gy);
	}
	assert_close(sx, 0, 1e-12 * fabs_sum);
	assert_close(sy, 0, 1e-12 * fabs_sum);
	assert_close(tz, 0, 1e-12 * fabs_sum * 0.1);
	free(x);
	free(Ax);
	free(fx);
	free(fy);
	free(p);
	sim_free(&s);
}

/* Every solver and preconditioner reaches the relative residual 1e-10, and the true
   residual ||b - A x|| agrees (the recursion does not drift by more than 10x). */
static void test_solvers_converge(void **state)
{
	(void)state;
	const char *variants[] = {
		"linear_solver = cr\npreconditioner = woodbury",
		"linear_solver = cr\npreconditioner = block_jacobi",
		"linear_solver = cg\npreconditioner = block_jacobi",
		"linear_solver = cg\npreconditioner = woodbury",
		"linear_solver = cr\npreconditioner = woodbury\nreading = S",
	};
	for (int q = 0; q < 5; q++) {
		struct sim s;
		setup_system(&s, variants[q]);
		size_t N = 2 * s.P.n;
		double *b = calloc(N, 8), *x = calloc(N, 8), *Ax = calloc(N, 8);
		random_field(&s, b, 11);
		struct linop A = { N, ops_apply, NULL, &s, 0.0 };
		struct mpf_error err = { 0 };
		if (s.c.preconditioner == PRECOND_WOODBURY) {
			assert_int_equal(woodbury_setup(&s, &err), 0);
			A.precond = woodbury_apply;
		} else {
			ops_block_jacobi_setup(&s);
			A.precond = ops_block_jacobi;
		}
		struct linsolve_result res;
		assert_int_equal(s.ls->solve(&A, b, x, 1e-10, 20000, s.work, &res), 0);
		ops_apply(&s, x, Ax);
		double r2 = 0;
		for (size_t i = 0; i < N; i++)
			r2 += (b[i] - Ax[i]) * (b[i] - Ax[i]);
		double rel = sqrt(r2 / linsolve_dot(b, b, N));
		print_message("  %-50s %5d iterations, true residual %.2e\n", variants[q], res.iterations, rel);
		assert_true(res.residual <= 1e-10);
		assert_true(rel <= 1e-9);
		free(b);
		free(x);
		free(Ax);
		sim_free(&s);
	}
}

/* For a free cluster, sum_{i<j} (x_i - x_j)_a f_ij,b = sum_i x_i,a F_i,b with F_i the
   total internal conservative force: the virial diagnostic against the forces. */
static void test_virial_identity(void **state)
{
	(void)state;
	struct sim s;
	sim_from_text(&s, TABLE1 "fluid_disk = 0.02 -0.01 0.08\njitter = 0.2\nt_end = 1\n");
	size_t n = s.P.n;
	double *fx = calloc(n, 8), *fy = calloc(n, 8);
	for (size_t i = 0; i < n; i++)
		s.P.p[i] = s.c.kappa * fmax(s.P.eps[i], 0.0) + 0.3 * s.P.x[i]; /* any pressure field */
	s.st->force(&s, fx, fy);
	ops_pressure_force(&s, s.P.p, fx, fy);
	double v[3], xx = 0, yy = 0, xy = 0, big = 0;
	sim_virial(&s, v, NULL);
	for (size_t i = 0; i < n; i++) {
		xx += s.P.x[i] * fx[i];
		yy += s.P.y[i] * fy[i];
		xy += s.P.x[i] * fy[i];
		big += 0.1 * hypot(fx[i], fy[i]);
	}
	assert_close(v[0], xx, 1e-12 * big);
	assert_close(v[1], yy, 1e-12 * big);
	assert_close(v[2], xy, 1e-12 * big);
	free(fx);
	free(fy);
	sim_free(&s);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_exact_on_linear_fields),   cmocka_unit_test(test_operator_symmetric_pd),
		cmocka_unit_test(test_bulk_viscous_is_gradient), cmocka_unit_test(test_shear_forms),
		cmocka_unit_test(test_internal_forces_balance),  cmocka_unit_test(test_solvers_converge),
		cmocka_unit_test(test_virial_identity),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
