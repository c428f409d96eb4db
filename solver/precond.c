/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "precond.h"

#include <cholmod.h>
#include <math.h>
#include <omp.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "amg.h"
#include "sim.h"

/* OpenBLAS's own calls, present when the BLAS that CHOLMOD loads is OpenBLAS (the
   Debian alternative libblas.so.3 -> openblas-*), NULL otherwise */
extern void openblas_set_num_threads(int) __attribute__((weak));
extern char *openblas_get_corename(void) __attribute__((weak));

struct woodbury {
	cholmod_common cm;
	int amg;           /* S^-1 by AMG-preconditioned CG instead of CHOLMOD */
	cholmod_sparse *C; /* n x 2 nf */
	cholmod_factor *L; /* of alpha I + C C^T */
	cholmod_sparse *S; /* alpha I + C C^T, for AMG */
	struct amg *h;
	cholmod_dense *rr, *y, *w, *t, *Ywork, *Ework;
	size_t n, nf;
	double alpha;
	long factors, solves, inner;
};

void woodbury_free(struct woodbury *w)
{
	if (!w)
		return;
	cholmod_free_sparse(&w->C, &w->cm);
	cholmod_free_factor(&w->L, &w->cm);
	cholmod_free_sparse(&w->S, &w->cm);
	amg_free(w->h);
	cholmod_free_dense(&w->rr, &w->cm);
	cholmod_free_dense(&w->y, &w->cm);
	cholmod_free_dense(&w->w, &w->cm);
	cholmod_free_dense(&w->t, &w->cm);
	cholmod_free_dense(&w->Ywork, &w->cm);
	cholmod_free_dense(&w->Ework, &w->cm);
	cholmod_finish(&w->cm);
	free(w);
}

/* C = Lambda^(1/2) B in compressed columns: column i (u_i) and nf + i (v_i) of a
   fluid particle i hold d div_k / d u_i for every k that has i in its kernel:
   k = i gives sum_j c_ij, a neighbour k gives -c_ki = c_ik. */
static cholmod_sparse *assemble(struct sim *s, cholmod_common *cm)
{
	const struct pairs *op = &s->op;
	size_t nf = s->P.nf, n = s->P.n;
	size_t nnz = 0;
	for (size_t i = 0; i < nf; i++)
		nnz += 2 * (op->start[i + 1] - op->start[i] + 1);
	cholmod_sparse *C = cholmod_allocate_sparse(n, 2 * nf, nnz, 1, 1, 0, CHOLMOD_REAL, cm);
	if (!C)
		return NULL;
	int *cp = C->p, *ri = C->i;
	double *cx = C->x, V = s->k.V;
	/* rows must be sorted within a column: neighbour lists are not sorted by j,
	   so gather (row, value) and insertion-sort the short column */
	size_t at = 0;
	for (int comp = 0; comp < 2; comp++)
		for (size_t i = 0; i < nf; i++) {
			cp[comp * nf + i] = (int)at;
			size_t b = op->start[i], e = op->start[i + 1];
			double sdiag = 0.0;
			size_t c0 = at;
			for (size_t q = b; q < e; q++) {
				double c = comp ? op->cy[q] : op->cx[q];
				int k = op->j[q];
				sdiag += c;
				ri[at] = k;
				cx[at] = sqrt(V * s->lam[k]) * c;
				at++;
			}
			ri[at] = (int)i;
			cx[at] = sqrt(V * s->lam[i]) * sdiag;
			at++;
			for (size_t a = c0 + 1; a < at; a++) {
				int rk = ri[a];
				double rv = cx[a];
				size_t z = a;
				while (z > c0 && ri[z - 1] > rk) {
					ri[z] = ri[z - 1];
					cx[z] = cx[z - 1];
					z--;
				}
				ri[z] = rk;
				cx[z] = rv;
			}
		}
	cp[2 * nf] = (int)at;
	return C;
}

/* S = alpha I + C C^T with every diagonal entry present (a wall particle out of
   reach of the fluid has an empty row of C C^T). */
static cholmod_sparse *scalar_system(cholmod_sparse *C, double alpha, cholmod_common *cm)
{
	cholmod_sparse *G = cholmod_aat(C, NULL, 0, 1, cm);
	if (!G)
		return NULL;
	size_t n = C->nrow;
	const int *gp = G->p, *gi = G->i;
	const double *gx = G->x;
	cholmod_sparse *S = cholmod_allocate_sparse(n, n, (size_t)gp[n] + n, 1, 1, 0, CHOLMOD_REAL, cm);
	if (!S) {
		cholmod_free_sparse(&G, cm);
		return NULL;
	}
	int *sp = S->p, *si = S->i;
	double *sx = S->x;
	int at = 0;
	for (size_t j = 0; j < n; j++) {
		sp[j] = at;
		int diag = -1;
		for (int q = gp[j]; q < gp[j + 1]; q++) {
			if (gi[q] == (int)j)
				diag = at;
			si[at] = gi[q];
			sx[at++] = gx[q];
		}
		if (diag < 0) {
			diag = at;
			si[at] = (int)j;
			sx[at++] = 0.0;
		}
		sx[diag] += alpha;
	}
	sp[n] = at;
	cholmod_free_sparse(&G, cm);
	return S;
}

int woodbury_setup(struct sim *s, struct mpf_error *err)
{
	struct woodbury *w = s->pc;
	size_t n = s->P.n, nf = s->P.nf;
	if (!w) {
		w = calloc(1, sizeof *w);
		if (!w)
			return mpf_fail(err, MPF_ENOMEM, "preconditioner: out of memory");
		cholmod_start(&w->cm);
		/* Simplicial LDL' (no BLAS: the factor's bits are the compiler's alone) with
		   AMD, analysed afresh each step; or supernodal LL' (precond.h:
		   factor_resolve) with BLAS held to one thread. Measured on the R = 0.3 drop (user time of
		   300 steps): nested dissection (METIS) costs 25% more; keeping the pattern
		   over a skin of 0.1 to 0.5 l0 with explicit zeros (re-analysing only when a
		   particle moved skin/2) costs 4% to 60% more, because the extra fill outweighs
		   the analyses saved; reusing an ordering across patterns was slower still. */
		w->cm.supernodal = s->factor == FACTOR_SUPERNODAL ? CHOLMOD_SUPERNODAL : CHOLMOD_SIMPLICIAL;
		w->cm.final_ll = 0;
		if (s->factor == FACTOR_SUPERNODAL) {
			if (openblas_set_num_threads)
				openblas_set_num_threads(1);
			/* AMD alone. CHOLMOD's default also tries METIS where AMD fills
			   poorly (here from about 10^5 particles: below, both pick AMD) and
			   keeps the better; METIS's analysis costs more than its smaller fill
			   saves. Measured on the drop, 100,025 particles, 4 steps, supernodal,
			   ms per step analysis + factorisation: default 1383 + 1115 (METIS
			   chosen, 7.7 Gflop), METIS alone 1228 + 1082, AMD alone 224 + 1334
			   (11.6 Gflop); reusing the default's ordering for 4 steps 468 + 1163,
			   METIS's 386 + 1171: the step 4390, 4282, 3416, 3564 and 3389 ms. */
			w->cm.nmethods = 1;
			w->cm.method[0].ordering = CHOLMOD_AMD;
			/* CHOLMOD's supernode amalgamation left at its defaults (nrelax 4, 16,
			   48; zrelax 0.8, 0.1, 0.05). Measured at the paper's drop (100 steps,
			   full-implicit, two rounds, ms per step of factorisation + triangular
			   solves): defaults 13.7 + 4.0 and 13.6 + 4.1; nrelax 16, 48, 128: 12.9
			   + 5.5 and 11.8 + 4.2; nrelax 32, 96, 256 with zrelax 0.9, 0.3, 0.1:
			   12.7 + 6.5 and 11.2 + 5.1; nrelax 64, 192, 512 with zrelax 0.9, 0.5,
			   0.2: 15.0 + 10.3 and 12.2 + 7.7; the defaults again: 13.0 + 4.0 and
			   13.9 + 4.0. What larger supernodes save in the factorisation the
			   triangular solves lose, within the rounds' spread. */
		}
		w->cm.print = 0;
		w->cm.error_handler = NULL;
		w->amg = s->precond == PRECOND_WOODBURY_AMG;
		s->pc = w;
	}
	cholmod_common *cm = &w->cm;
	cholmod_free_sparse(&w->C, cm);
	cholmod_free_factor(&w->L, cm);
	double t0 = omp_get_wtime();
	w->C = assemble(s, cm);
	if (!w->C)
		return mpf_fail(err, MPF_ENOMEM, "preconditioner: cannot assemble C");
	w->alpha = sim_alpha(s);
	double t1 = omp_get_wtime(), t2 = t1;
	if (w->amg) {
		cholmod_free_sparse(&w->S, cm);
		w->S = scalar_system(w->C, w->alpha, cm);
		if (!w->S)
			return mpf_fail(err, MPF_ENOMEM, "preconditioner: cannot form alpha I + C C^T");
		t2 = omp_get_wtime();
		int st = amg_setup(&w->h, n, w->S->p, w->S->i, w->S->x, err);
		if (st)
			return st;
		if (!w->w || w->n != n) {
			cholmod_free_dense(&w->w, cm);
			w->w = cholmod_zeros(n, 1, CHOLMOD_REAL, cm);
			if (!w->w)
				return mpf_fail(err, MPF_ENOMEM, "preconditioner: out of memory");
		}
	} else {
		w->L = cholmod_analyze(w->C, cm);
		t2 = omp_get_wtime();
		double beta[2] = { w->alpha, 0.0 };
		if (!w->L || !cholmod_factorize_p(w->C, beta, NULL, 0, w->L, cm) || cm->status != CHOLMOD_OK)
			return mpf_fail(err, MPF_ENOCONV, "preconditioner: CHOLMOD factorisation failed (status %d)",
					cm->status);
	}
	/* AMG: analysis is forming S, factorisation the AMG setup, triangular the inner CG */
	double t3 = omp_get_wtime();
	s->tm.assembly += t1 - t0;
	s->tm.analysis += t2 - t1;
	s->tm.factorisation += t3 - t2;
	w->factors++;
	if (w->n != n || w->nf != nf || !w->rr) {
		cholmod_free_dense(&w->rr, cm);
		cholmod_free_dense(&w->y, cm);
		cholmod_free_dense(&w->t, cm);
		w->rr = cholmod_zeros(2 * nf, 1, CHOLMOD_REAL, cm);
		w->y = cholmod_zeros(n, 1, CHOLMOD_REAL, cm);
		w->t = cholmod_zeros(2 * nf, 1, CHOLMOD_REAL, cm);
		w->n = n;
		w->nf = nf;
		if (!w->rr || !w->y || !w->t)
			return mpf_fail(err, MPF_ENOMEM, "preconditioner: out of memory");
	}
	return MPF_OK;
}

void woodbury_apply(void *sim, const double *r, double *z)
{
	struct sim *s = sim;
	struct woodbury *w = s->pc;
	cholmod_common *cm = &w->cm;
	size_t n = w->n, nf = w->nf;
	double *rr = w->rr->x, one[2] = { 1, 0 }, zero[2] = { 0, 0 };
	memcpy(rr, r, nf * sizeof *rr);
	memcpy(rr + nf, r + n, nf * sizeof *rr);
	cholmod_sdmult(w->C, 0, one, zero, w->rr, w->y, cm);
	/* an inner CG that stops short (amg.c: 500 iterations) leaves a worse
	   preconditioner: the outer solve then takes more iterations or fails */
	double t0 = omp_get_wtime();
	if (w->amg)
		amg_solve(w->h, w->y->x, w->w->x, WOODBURY_AMG_TOL, &w->inner);
	else
		cholmod_solve2(CHOLMOD_A, w->L, w->y, NULL, &w->w, NULL, &w->Ywork, &w->Ework, cm);
	s->tm.triangular += omp_get_wtime() - t0;
	w->solves++;
	cholmod_sdmult(w->C, 1, one, zero, w->w, w->t, cm);
	const double *t = w->t->x;
	double ia = 1.0 / w->alpha;
	for (size_t i = 0; i < nf; i++) {
		z[i] = ia * (rr[i] - t[i]);
		z[n + i] = ia * (rr[nf + i] - t[nf + i]);
	}
	for (size_t i = nf; i < n; i++)
		z[i] = z[n + i] = 0.0;
}

long woodbury_factorisations(const struct woodbury *w)
{
	return w ? w->factors : 0;
}

double woodbury_inner_iterations(const struct woodbury *w)
{
	return w && w->amg && w->solves ? (double)w->inner / w->solves : 0.0;
}

int precond_resolve(int preconditioner, size_t nf, int full, int supernodal)
{
	if (preconditioner != PRECOND_AUTO)
		return preconditioner;
	size_t cross = supernodal ? PRECOND_AUTO_CROSSOVER_SUPERNODAL
		       : full     ? PRECOND_AUTO_CROSSOVER_FULL
				  : PRECOND_AUTO_CROSSOVER;
	return nf < cross ? PRECOND_WOODBURY : PRECOND_WOODBURY_AMG;
}

int factor_resolve(int factorisation, size_t n, int openblas)
{
	if (factorisation != FACTOR_AUTO)
		return factorisation;
	return openblas && n >= FACTOR_AUTO_SUPERNODAL ? FACTOR_SUPERNODAL : FACTOR_SIMPLICIAL;
}

int precond_have_openblas(void)
{
	return openblas_get_corename != NULL;
}

const char *factor_name(int factor)
{
	return case_enum_name("factorisation", factor);
}

const char *precond_factor_name(int preconditioner, int factor)
{
	return preconditioner == PRECOND_WOODBURY ? factor_name(factor) : "none";
}

const char *precond_blas(void)
{
	static char name[64];
	if (!openblas_get_corename)
		return "other";
	snprintf(name, sizeof name, "OpenBLAS %s", openblas_get_corename());
	return name;
}

const char *precond_name(int preconditioner)
{
	return case_enum_name("preconditioner", preconditioner);
}
