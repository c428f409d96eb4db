/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Algebraic multigrid for the scalar Woodbury system S = alpha I + C C^T
   (precond.h): hypre's BoomerAMG as the preconditioner of CG, to a tight relative
   residual, so that the Woodbury formula sees a near-exact S^-1. An AMG V-cycle
   alone is not enough: with S^-1 in error by e, the Woodbury preconditioner turns
   indefinite in the compressive modes once e exceeds about alpha / sigma_max(C)^2,
   about 1e-3 for Table 1.
   hypre runs on MPI. The library does not start MPI: main (or a test) calls
   amg_start when it has chosen the AMG path, amg_stop at the end. */
#ifndef MPF_AMG_H
#define MPF_AMG_H

#include <stddef.h>

#include "status.h"

struct amg;

/* MPI_Init (singleton, no mpirun needed) unless MPI is already running, then
   HYPRE_Init. amg_stop undoes what amg_start did. */
int amg_start(struct mpf_error *err);
void amg_stop(void);
int amg_started(void);

/* Set up the hierarchy for the symmetric n x n matrix given by compressed
   columns (p, i, x) (equal to its compressed rows); *h is created on first use. */
int amg_setup(struct amg **h, size_t n, const int *p, const int *i, const double *x, struct mpf_error *err);
/* x = S^-1 b by AMG-preconditioned CG from x = 0 to the relative residual tol;
   returns 0, or MPF_ENOCONV when CG stops short. Adds its iterations to *iters. */
int amg_solve(struct amg *h, const double *b, double *x, double tol, long *iters);
void amg_free(struct amg *h);

#endif
