/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "amg.h"

#include <mpi.h>
#include <stdlib.h>

#include <HYPRE.h>
#include <HYPRE_krylov.h>
#include <HYPRE_parcsr_ls.h>

/* One rank: the particles are not distributed, so hypre works on MPI_COMM_SELF
   and each rank of an mpirun would solve the whole system. */
#define AMG_COMM MPI_COMM_SELF

struct amg {
	size_t n;
	HYPRE_IJMatrix A;
	HYPRE_IJVector b, x;
	HYPRE_ParCSRMatrix pA;
	HYPRE_ParVector pb, px;
	HYPRE_Solver pcg, prec;
	HYPRE_Int *ncols, *rows;
};

static int mpi_ours, hypre_on;

int amg_start(struct mpf_error *err)
{
	if (hypre_on)
		return MPF_OK;
	int on = 0;
	MPI_Initialized(&on);
	if (!on) {
		if (MPI_Init(NULL, NULL) != MPI_SUCCESS)
			return mpf_fail(err, MPF_EUNSUPPORTED, "amg: MPI_Init failed");
		mpi_ours = 1;
	}
	int size = 1;
	MPI_Comm_size(MPI_COMM_WORLD, &size);
	if (size > 1)
		return mpf_fail(err, MPF_EUNSUPPORTED,
				"amg: %d MPI ranks, but the particles are not distributed: run one rank", size);
	if (HYPRE_Init())
		return mpf_fail(err, MPF_EUNSUPPORTED, "amg: HYPRE_Init failed");
	hypre_on = 1;
	return MPF_OK;
}

void amg_stop(void)
{
	if (hypre_on)
		HYPRE_Finalize();
	hypre_on = 0;
	int fin = 0;
	MPI_Finalized(&fin);
	if (mpi_ours && !fin)
		MPI_Finalize();
	mpi_ours = 0;
}

int amg_started(void)
{
	return hypre_on;
}

static void amg_clear(struct amg *h)
{
	if (h->pcg)
		HYPRE_ParCSRPCGDestroy(h->pcg);
	if (h->prec)
		HYPRE_BoomerAMGDestroy(h->prec);
	if (h->A)
		HYPRE_IJMatrixDestroy(h->A);
	h->pcg = h->prec = NULL;
	h->A = NULL;
}

void amg_free(struct amg *h)
{
	if (!h)
		return;
	amg_clear(h);
	if (h->b)
		HYPRE_IJVectorDestroy(h->b);
	if (h->x)
		HYPRE_IJVectorDestroy(h->x);
	free(h->ncols);
	free(h->rows);
	free(h);
}

static HYPRE_IJVector vector_new(size_t n)
{
	HYPRE_IJVector v;
	HYPRE_IJVectorCreate(AMG_COMM, 0, (HYPRE_BigInt)n - 1, &v);
	HYPRE_IJVectorSetObjectType(v, HYPRE_PARCSR);
	HYPRE_IJVectorInitialize(v);
	HYPRE_IJVectorAssemble(v);
	return v;
}

int amg_setup(struct amg **hp, size_t n, const int *p, const int *i, const double *x, struct mpf_error *err)
{
	if (!hypre_on)
		return mpf_fail(err, MPF_EUNSUPPORTED, "amg: hypre not started (main calls amg_start)");
	struct amg *h = *hp;
	if (!h) {
		h = calloc(1, sizeof *h);
		if (!h)
			return mpf_fail(err, MPF_ENOMEM, "amg: out of memory");
		*hp = h;
	}
	amg_clear(h);
	if (h->n != n) {
		if (h->b)
			HYPRE_IJVectorDestroy(h->b);
		if (h->x)
			HYPRE_IJVectorDestroy(h->x);
		free(h->ncols);
		free(h->rows);
		h->ncols = malloc(n * sizeof *h->ncols);
		h->rows = malloc(n * sizeof *h->rows);
		if (!h->ncols || !h->rows)
			return mpf_fail(err, MPF_ENOMEM, "amg: out of memory");
		for (size_t k = 0; k < n; k++)
			h->rows[k] = (HYPRE_Int)k;
		h->b = vector_new(n);
		h->x = vector_new(n);
		h->n = n;
	}
	for (size_t k = 0; k < n; k++)
		h->ncols[k] = p[k + 1] - p[k];
	HYPRE_IJMatrixCreate(AMG_COMM, 0, (HYPRE_BigInt)n - 1, 0, (HYPRE_BigInt)n - 1, &h->A);
	HYPRE_IJMatrixSetObjectType(h->A, HYPRE_PARCSR);
	HYPRE_IJMatrixSetRowSizes(h->A, h->ncols);
	HYPRE_IJMatrixInitialize(h->A);
	/* the matrix is symmetric: its compressed columns are its compressed rows */
	HYPRE_IJMatrixSetValues(h->A, (HYPRE_Int)n, h->ncols, h->rows, i, x);
	if (HYPRE_IJMatrixAssemble(h->A))
		return mpf_fail(err, MPF_EUNSUPPORTED, "amg: hypre could not assemble S");
	HYPRE_IJMatrixGetObject(h->A, (void **)&h->pA);
	HYPRE_IJVectorGetObject(h->b, (void **)&h->pb);
	HYPRE_IJVectorGetObject(h->x, (void **)&h->px);

	/* One V-cycle per CG iteration. Chosen by callgrind instruction counts of 5 steps
	   of the R = 0.3 drop (2809 particles; CHOLMOD: 1.41e9), CG iterations per S^-1:
	     HMIS, ext+i (Pmax 4), hybrid sym. GS, theta 0.25     5.48e9  33.8
	     the same, l1-symmetric GS                             5.57e9  33.9
	     the same, theta 0.5                                   6.96e9  29.6
	     PMIS, hybrid sym. GS                                  5.12e9  35.0
	     HMIS, l1-sym. GS, one level of aggressive coarsening  4.28e9  45.2  <- this
	   Rejected by a screen of 5 steps at N = 10^4 under load (us per particle-step,
	   CG iterations; HMIS with l1-sym. GS: 62, 39): Falgout coarsening 108, 39;
	   classical interpolation 77, 43; 2 sweeps with theta 0.5 87, 25; theta 0.1
	   82, 56; Chebyshev smoother 75, 51; l1-Jacobi 88, 92; Pmax unlimited (20 steps)
	   40, 37 against 35, 35. No choice brought AMG below ~30 CG iterations for 13
	   digits; a likely reason (not checked) is that S, built from the square of the
	   divergence, has near-null modes that are not geometrically smooth. */
	HYPRE_BoomerAMGCreate(&h->prec);
	HYPRE_BoomerAMGSetPrintLevel(h->prec, 0);
	HYPRE_BoomerAMGSetMaxIter(h->prec, 1);
	HYPRE_BoomerAMGSetTol(h->prec, 0.0);
	HYPRE_BoomerAMGSetCoarsenType(h->prec, 10); /* HMIS */
	HYPRE_BoomerAMGSetInterpType(h->prec, 6);   /* extended+i */
	HYPRE_BoomerAMGSetPMaxElmts(h->prec, 4);
	HYPRE_BoomerAMGSetRelaxType(h->prec, 8); /* l1-scaled symmetric Gauss-Seidel */
	HYPRE_BoomerAMGSetStrongThreshold(h->prec, 0.25);
	HYPRE_BoomerAMGSetAggNumLevels(h->prec, 1);
	HYPRE_ParCSRPCGCreate(AMG_COMM, &h->pcg);
	HYPRE_PCGSetTwoNorm(h->pcg, 1);
	HYPRE_PCGSetMaxIter(h->pcg, 500);
	HYPRE_PCGSetPrintLevel(h->pcg, 0);
	HYPRE_ParCSRPCGSetPrecond(h->pcg, HYPRE_BoomerAMGSolve, HYPRE_BoomerAMGSetup, h->prec);
	if (HYPRE_ParCSRPCGSetup(h->pcg, h->pA, h->pb, h->px))
		return mpf_fail(err, MPF_EUNSUPPORTED, "amg: BoomerAMG setup failed");
	return MPF_OK;
}

int amg_solve(struct amg *h, const double *b, double *x, double tol, long *iters)
{
	HYPRE_Int n = (HYPRE_Int)h->n, it = 0;
	HYPRE_IJVectorSetValues(h->b, n, h->rows, b);
	HYPRE_ParVectorSetConstantValues(h->px, 0.0);
	HYPRE_PCGSetTol(h->pcg, tol);
	HYPRE_Int st = HYPRE_ParCSRPCGSolve(h->pcg, h->pA, h->pb, h->px);
	HYPRE_PCGGetNumIterations(h->pcg, &it);
	*iters += it;
	HYPRE_IJVectorGetValues(h->x, n, h->rows, x);
	if (st) {
		HYPRE_ClearAllErrors();
		return MPF_ENOCONV;
	}
	return MPF_OK;
}
