/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "linsolve.h"

#include <math.h>
#include <string.h>

#include "status.h"

#define DOT_BLOCKS 1024

double linsolve_dot(const double *a, const double *b, size_t n)
{
	size_t bs = (n + DOT_BLOCKS - 1) / DOT_BLOCKS;
	if (bs < 256)
		bs = 256;
	size_t nb = (n + bs - 1) / bs;
	double part[DOT_BLOCKS];
#pragma omp parallel for schedule(static)
	for (size_t k = 0; k < nb; k++) {
		size_t lo = k * bs, hi = lo + bs < n ? lo + bs : n;
		double s = 0.0;
		for (size_t i = lo; i < hi; i++)
			s += a[i] * b[i];
		part[k] = s;
	}
	double s = 0.0;
	for (size_t k = 0; k < nb; k++)
		s += part[k];
	return s;
}

static void precond(const struct linop *A, const double *r, double *z)
{
	if (A->precond)
		A->precond(A->ctx, r, z);
	else
		memcpy(z, r, A->n * sizeof *z);
}

/* r = b - A x and its relative norm; 1 when x already meets tol (or b = 0). */
static int initial_residual(const struct linop *A, const double *b, double *x, double *r, double tol, double *bn,
			    struct linsolve_result *res)
{
	size_t n = A->n;
	*bn = sqrt(linsolve_dot(b, b, n));
	res->iterations = 0;
	if (*bn == 0.0) {
		memset(x, 0, n * sizeof *x);
		res->residual = 0.0;
		return 1;
	}
	A->apply(A->ctx, x, r);
#pragma omp parallel for schedule(static)
	for (size_t i = 0; i < n; i++)
		r[i] = b[i] - r[i];
	res->residual = sqrt(linsolve_dot(r, r, n)) / *bn;
	return res->residual <= tol;
}

/* Preconditioned conjugate residual: with z = M^-1 r it minimises ||r||_{M^-1}
   over the Krylov space. z is recomputed from r each iteration rather than by the
   recurrence z -= alpha M^-1 A p: with a nearly exact preconditioner (Woodbury,
   whose cancellation leaves ~1e-10 relative error) the recurrence drifts away from
   M^-1 r after one step and the residual stagnates near 3e-10. Cost per iteration:
   one operator and two preconditioner applications. A solve to a loose tolerance
   (tol >= A->recurrence_tol, the inexact Newton steps of full_implicit) uses the
   recurrence and one preconditioner application per iteration. */
static int solve_cr(const struct linop *A, const double *b, double *x, double tol, int maxit, double *w,
		    struct linsolve_result *res)
{
	size_t n = A->n;
	double *r = w, *z = w + n, *Az = w + 2 * n, *p = w + 3 * n, *Ap = w + 4 * n, *q = w + 5 * n, bn;
	if (initial_residual(A, b, x, r, tol, &bn, res))
		return MPF_OK;
	precond(A, r, z);
	A->apply(A->ctx, z, Az);
	memcpy(p, z, n * sizeof *p);
	memcpy(Ap, Az, n * sizeof *Ap);
	double rho = linsolve_dot(z, Az, n);
	for (int k = 1; k <= maxit; k++) {
		precond(A, Ap, q);
		double den = linsolve_dot(Ap, q, n);
		if (!(den != 0.0) || !isfinite(rho))
			return MPF_ENOCONV;
		double alpha = rho / den;
#pragma omp parallel for schedule(static)
		for (size_t i = 0; i < n; i++) {
			x[i] += alpha * p[i];
			r[i] -= alpha * Ap[i];
		}
		res->iterations = k;
		res->residual = sqrt(linsolve_dot(r, r, n)) / bn;
		if (res->residual <= tol)
			return MPF_OK;
		if (A->recurrence_tol > 0.0 && tol >= A->recurrence_tol) {
#pragma omp parallel for schedule(static)
			for (size_t i = 0; i < n; i++)
				z[i] -= alpha * q[i];
		} else {
			precond(A, r, z);
		}
		A->apply(A->ctx, z, Az);
		double rho1 = linsolve_dot(z, Az, n);
		double beta = rho1 / rho;
		rho = rho1;
#pragma omp parallel for schedule(static)
		for (size_t i = 0; i < n; i++) {
			p[i] = z[i] + beta * p[i];
			Ap[i] = Az[i] + beta * Ap[i];
		}
	}
	return MPF_ENOCONV;
}

static int solve_cg(const struct linop *A, const double *b, double *x, double tol, int maxit, double *w,
		    struct linsolve_result *res)
{
	size_t n = A->n;
	double *r = w, *z = w + n, *p = w + 2 * n, *Ap = w + 3 * n, bn;
	if (initial_residual(A, b, x, r, tol, &bn, res))
		return MPF_OK;
	precond(A, r, z);
	memcpy(p, z, n * sizeof *p);
	double rz = linsolve_dot(r, z, n);
	for (int k = 1; k <= maxit; k++) {
		A->apply(A->ctx, p, Ap);
		double den = linsolve_dot(p, Ap, n);
		if (!(den > 0.0))
			return MPF_ENOCONV; /* CG needs a positive definite operator */
		double alpha = rz / den;
#pragma omp parallel for schedule(static)
		for (size_t i = 0; i < n; i++) {
			x[i] += alpha * p[i];
			r[i] -= alpha * Ap[i];
		}
		res->iterations = k;
		res->residual = sqrt(linsolve_dot(r, r, n)) / bn;
		if (res->residual <= tol)
			return MPF_OK;
		precond(A, r, z);
		double rz1 = linsolve_dot(r, z, n);
		double beta = rz1 / rz;
		rz = rz1;
#pragma omp parallel for schedule(static)
		for (size_t i = 0; i < n; i++)
			p[i] = z[i] + beta * p[i];
	}
	return MPF_ENOCONV;
}

const struct linsolve_method linsolve_cr = { "cr", "preconditioned conjugate residual (symmetric, possibly indefinite)",
					     6, solve_cr };
const struct linsolve_method linsolve_cg = { "cg", "preconditioned conjugate gradient (symmetric positive definite)", 4,
					     solve_cg };
