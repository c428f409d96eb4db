/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Matrix-free Krylov solvers for the implicit velocity system. Both take a
   symmetric operator and a symmetric positive definite preconditioner.
   Conjugate residual (the seed's CR, section 2.1) minimises the residual norm and
   also serves symmetric indefinite systems; conjugate gradient needs SPD.
   Dot products are summed in fixed blocks, so results do not depend on the
   number of threads (house rule 12). */
#ifndef MPF_LINSOLVE_H
#define MPF_LINSOLVE_H

#include <stddef.h>

struct linop {
	size_t n;
	void (*apply)(void *ctx, const double *x, double *y);   /* y = A x */
	void (*precond)(void *ctx, const double *r, double *z); /* z = M^-1 r; NULL: identity */
	void *ctx;
	/* CR only: below this relative tolerance z = M^-1 r is recomputed each iteration
	   (one more preconditioner application); at or above it the recurrence
	   z -= alpha M^-1 A p is accurate enough. 0: always recompute. */
	double recurrence_tol;
};

struct linsolve_result {
	int iterations;
	double residual; /* final ||b - A x|| / ||b|| (recursive residual) */
};

struct linsolve_method {
	const char *name;
	const char *doc;
	size_t nwork; /* work vectors of length n */
	int (*solve)(const struct linop *A, const double *b, double *x, double tol, int maxit, double *work,
		     struct linsolve_result *res);
};

extern const struct linsolve_method linsolve_cr, linsolve_cg;

/* 0 on convergence, MPF_ENOCONV otherwise (x then holds the last iterate). */
double linsolve_dot(const double *a, const double *b, size_t n);

#endif
