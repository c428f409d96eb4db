/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Full-implicit time integration (docs/model.md, "Time integration [choice]", variant 3):
   backward Euler for the positions, x_new = x_n + dt u, with every potential force
   taken at the new positions, solved by Jacobian-free Newton:
     R(u) = (m/dt)(u - u_n) + A_d u - F_c(x_n + dt u) - m g = 0,
     J v  = (m/dt) v + A_d v + dt H(x) v,   H v = -(F_c(x + h v) - F_c(x - h v)) / (2h),
   where F_c is the surface plus strain force (the exact negative gradient of
   E_s + E_P, so H is its Hessian, geometric stiffness included; E_s of the many-body
   model, or the pair potential of a central pair model, st->pair) and A_d the
   dissipative operator, held at the predicted positions x_n + dt u_n during the step
   as docs/model.md pins. Measured: evaluating A_d at each Newton iterate instead (J then
   lacks the geometric derivative of the stiff bulk-viscous term, lambda V |c'| |u| dt
   ~ m/dt) stalls Newton at a relative residual of 3e-2, and adding that derivative
   makes J nonsymmetric (no CR). Angular momentum: with x_new = x_n + dt u_new,
   L_new - L_n = sum m x_n x (u_new - u_n) = dt sum x_n x F exactly, and a central
   pair force taken along the directions at positions y gives sum y x F = 0, so
     L_new - L_n = -dt^2 [ sum u_new x F_c + sum u_n x F_d ]
   (F_c at x_new, F_d of A_d at the predicted x_n + dt u_n). Backward Euler itself
   does not conserve L: its first term is there wherever A_d is held, and only an
   integrator that takes the forces at x_n (symplectic Euler: exact) or at the midpoint
   removes it. Holding A_d at x_n instead (its term then zero by construction) was
   measured and rejected (R = 0.1 drop, strain rate 1, translating at
   (0.3, 0.1), jitter 0.01 l0, 300 steps): max |L - L0| 1.26e-5 against 9.1e-7 at
   the predicted positions, and 15% less dissipated (3.70e-3 against 4.37e-3): its
   discrete divergence lags the motion by dt u. (The earlier note: a small strained
   drop drifted to 3e-4 of m N R^2 rate in 300 steps.) J is symmetric but indefinite
   where the surface pulls: conjugate residual, preconditioned by the Woodbury
   inverse of the Gauss-Newton part (m/dt) I + B^T V (lambda + kappa dt) B, SPD. */
#include <math.h>
#include <omp.h>
#include <stdlib.h>
#include <string.h>

#include "integrator.h"
#include "operators.h"
#include "precond.h"
#include "sim.h"
#include "surface.h"

struct full {
	struct sim *s;
	double *X, *Y; /* positions at which F_c and H are taken */
	double *xn, *yn, *un, *vn;
	double *pk, *ps; /* strain and surface pressures at (X, Y) */
	double *hk, *hs; /* their derivatives: d pk / d n, d ps / d rho_s (0 where clipped) */
	double *dk, *ds; /* scratch of the Hessian product: the pressures' changes */
	/* The pairs of particle i inside r_es at (X, Y), at entries nl->start[i] ..
	   nl->start[i] + cnt[i] - 1: j, e_ij, Ws', W', and (fluid i, after the pressures)
	   g = T_ij / r_ij and d2 = cs (ps_i + ps_j) Ws'' + cp (pk_i + pk_j) W''. */
	size_t *cnt;
	int *cj;
	double *ex, *ey, *s1, *k1, *g, *d2;
	size_t npairs;
	int many; /* the surface model is the many-body one */
	/* a central pair model's T(r) and dT/dr (st->pair), or NULL */
	double (*pair)(const struct sim *s, double r, double *dTdr, double *U);
	double *fp, *fm, *tx, *ty; /* force scratch of the finite-difference H v */
};

/* d^2 Ws / dr^2 = (12 q^2 - 4) / r_es^2 for q = r / r_es < 1 */
static inline double kernel_d2ws(double r, double res)
{
	if (r >= res)
		return 0.0;
	double q = r / res;
	return (12.0 * q * q - 4.0) / (res * res);
}

/* The per-particle pressures of F_c and their derivatives, from n_i (w) and rho_s (ws). */
static inline void pressures(const struct full *f, size_t i, double w, double ws)
{
	const struct sim *s = f->s;
	double eps = (w - s->k.N0) / s->k.Cn, scale = s->k.rho0 / s->k.Ns0;
	double p = s->c.a * (scale * ws - s->k.rho0);
	int kclip = s->c.strain_clip && eps < 0.0, sclip = s->c.ps_clip && p > 0.0, many = f->many;
	f->pk[i] = kclip ? 0.0 : s->c.kappa * eps;
	f->hk[i] = kclip ? 0.0 : s->c.kappa / s->k.Cn;
	f->ps[i] = many && !sclip ? p : 0.0;
	f->hs[i] = many && !sclip ? s->c.a * scale : 0.0;
}

/* F_c at positions (X, Y) over the current pair list (a Verlet list that covers them):
     F_i = sum_j T_ij e_ij,  T_ij = cs (ps_i + ps_j) Ws'_ij + cp (pk_i + pk_j) W'_ij [+ T(r_ij)],
   cs = 1 / Ns0, cp = V / Cn (the surface force of Eq. (9) and the kappa pressure force),
   and T(r) of a central pair model (its dT/dr joins d2).
   The first sweep keeps the pairs inside r_es with their geometry, the second sums the
   force from them and keeps what hessian_apply needs. */
static void force_at(struct full *f, const double *X, const double *Y, double *fx, double *fy)
{
	struct sim *s = f->s;
	const struct nlist *nl = &s->nl;
	size_t n = s->P.n, nf = s->P.nf;
	double re = s->k.re, res = s->k.res, self = s->k.ns0_self ? 1.0 : 0.0;
#pragma omp parallel for schedule(static)
	for (size_t i = 0; i < n; i++) {
		double w = 0.0, ws = self;
		size_t at = nl->start[i];
		for (size_t e = nl->start[i]; e < nl->start[i + 1]; e++) {
			int j = nl->j[e];
			double dx = periodic_dx(&s->pb, X[j] - X[i]), dy = Y[j] - Y[i], r = sqrt(dx * dx + dy * dy);
			if (r >= res && r >= re)
				continue;
			w += kernel_w(r, re);
			ws += kernel_ws(r, res);
			f->cj[at] = j;
			f->ex[at] = dx / r;
			f->ey[at] = dy / r;
			f->s1[at] = kernel_dws(r, res);
			f->k1[at] = kernel_dw(r, re);
			/* d2 holds Ws'' and g holds W'' / r until the second sweep combines them */
			f->d2[at] = kernel_d2ws(r, res);
			f->g[at] = r;
			at++;
		}
		f->cnt[i] = at - nl->start[i];
		pressures(f, i, w, ws);
	}
	double cs = 1.0 / s->k.Ns0, cp = s->k.V / s->k.Cn;
#pragma omp parallel for schedule(static)
	for (size_t i = 0; i < nf; i++) {
		double ax = 0.0, ay = 0.0;
		for (size_t e = nl->start[i]; e < nl->start[i] + f->cnt[i]; e++) {
			int j = f->cj[e];
			double Ps = f->ps[i] + f->ps[j], Pk = f->pk[i] + f->pk[j], r = f->g[e];
			double T = cs * Ps * f->s1[e] + cp * Pk * f->k1[e], dT = 0.0;
			if (f->pair)
				T += f->pair(s, r, &dT, NULL);
			ax += T * f->ex[e];
			ay += T * f->ey[e];
			f->g[e] = T / r;
			f->d2[e] = cs * Ps * f->d2[e] + (r < re ? 2.0 * cp * Pk : 0.0);
			if (f->pair)
				f->d2[e] += dT;
		}
		fx[i] = ax;
		fy[i] = ay;
	}
	for (size_t i = nf; i < n; i++)
		fx[i] = fy[i] = 0.0;
}

/* dF = dF_c/dx . v = -H v, exactly, from the pairs that force_at kept. With
   d_ij = e_ij . (v_j - v_i) the change of r_ij:
     d ps_k = hs_k sum_j Ws'_kj d_kj,   d pk_k = hk_k sum_j W'_kj d_kj     (sweep 1)
     dF_i = sum_j [dT_ij e_ij + T_ij (v_j - v_i - d_ij e_ij) / r_ij],
     dT_ij = cs (d ps_i + d ps_j) Ws'_ij + cp (d pk_i + d pk_j) W'_ij + d2_ij d_ij  (sweep 2),
   d2 including a pair model's dT/dr.
   Two linear sweeps over the pairs, no square roots: the finite-difference product
   it replaces costs two force evaluations. */
static void hessian_apply(struct full *f, const double *v, double *dfx, double *dfy)
{
	struct sim *s = f->s;
	const struct nlist *nl = &s->nl;
	size_t n = s->P.n, nf = s->P.nf;
	const double *vx = v, *vy = v + n;
#pragma omp parallel for schedule(static)
	for (size_t k = 0; k < n; k++) {
		double a = 0.0, b = 0.0;
		for (size_t e = nl->start[k]; e < nl->start[k] + f->cnt[k]; e++) {
			int j = f->cj[e];
			double d = f->ex[e] * (vx[j] - vx[k]) + f->ey[e] * (vy[j] - vy[k]);
			a += f->s1[e] * d;
			b += f->k1[e] * d;
		}
		f->ds[k] = f->hs[k] * a;
		f->dk[k] = f->hk[k] * b;
	}
	double cs = 1.0 / s->k.Ns0, cp = s->k.V / s->k.Cn;
#pragma omp parallel for schedule(static)
	for (size_t i = 0; i < nf; i++) {
		double ax = 0.0, ay = 0.0;
		for (size_t e = nl->start[i]; e < nl->start[i] + f->cnt[i]; e++) {
			int j = f->cj[e];
			double ux = vx[j] - vx[i], uy = vy[j] - vy[i];
			double ex = f->ex[e], ey = f->ey[e], d = ex * ux + ey * uy;
			double dT = cs * (f->ds[i] + f->ds[j]) * f->s1[e] + cp * (f->dk[i] + f->dk[j]) * f->k1[e] +
				    f->d2[e] * d;
			double g = f->g[e];
			ax += dT * ex + g * (ux - d * ex);
			ay += dT * ey + g * (uy - d * ey);
		}
		dfx[i] = ax;
		dfy[i] = ay;
	}
	for (size_t i = nf; i < n; i++)
		dfx[i] = dfy[i] = 0.0;
}

/* dF by central differences of F_c (hessian = fd): the check on hessian_apply. */
static void hessian_fd(struct full *f, const double *x, double *dfx, double *dfy)
{
	struct sim *s = f->s;
	size_t n = s->P.n;
	double vmax = 0.0;
	for (size_t i = 0; i < s->P.nf; i++)
		vmax = fmax(vmax, fmax(fabs(x[i]), fabs(x[n + i])));
	if (vmax == 0.0) {
		memset(dfx, 0, n * sizeof *dfx);
		memset(dfy, 0, n * sizeof *dfy);
		return;
	}
	/* displacement h |x| = 1e-6 l0: truncation O(h^2) and round-off eps |F| / h both
	   stay near 1e-9 of the product */
	double h = 1e-6 * s->k.l0 / vmax;
	/* force_at overwrites the kept pairs; the analytic product is not used meanwhile */
	for (size_t i = 0; i < n; i++) {
		f->tx[i] = f->X[i] + h * x[i];
		f->ty[i] = f->Y[i] + h * x[n + i];
	}
	force_at(f, f->tx, f->ty, f->fp, f->fp + n);
	for (size_t i = 0; i < n; i++) {
		f->tx[i] = f->X[i] - h * x[i];
		f->ty[i] = f->Y[i] - h * x[n + i];
	}
	force_at(f, f->tx, f->ty, f->fm, f->fm + n);
	for (size_t i = 0; i < n; i++) {
		dfx[i] = (f->fp[i] - f->fm[i]) / (2.0 * h);
		dfy[i] = (f->fp[n + i] - f->fm[n + i]) / (2.0 * h);
	}
}

/* y = J x = A_d x + (m/dt) x + dt H x = A_d x + (m/dt) x - dt dF(x). */
static void jacobian_apply(void *ctx, const double *x, double *y)
{
	struct full *f = ctx;
	struct sim *s = f->s;
	size_t n = s->P.n, nf = s->P.nf;
	double dt = s->c.dt, *dfx = f->tx, *dfy = f->ty;
	ops_apply(s, x, y);
	if (s->c.hessian == HESSIAN_FD) {
		hessian_fd(f, x, f->fm, f->fm + n);
		dfx = f->fm;
		dfy = f->fm + n;
	} else {
		hessian_apply(f, x, dfx, dfy);
	}
	for (size_t i = 0; i < nf; i++) {
		y[i] -= dt * dfx[i];
		y[n + i] -= dt * dfy[i];
	}
}

static void full_woodbury(void *ctx, const double *r, double *z)
{
	woodbury_apply(((struct full *)ctx)->s, r, z);
}

static void full_jacobi(void *ctx, const double *r, double *z)
{
	ops_block_jacobi(((struct full *)ctx)->s, r, z);
}

/* (Re)size the per-pair arrays for a list of npairs entries. */
static int full_pairs_alloc(struct full *f, size_t npairs)
{
	double **b[] = { &f->ex, &f->ey, &f->s1, &f->k1, &f->g, &f->d2 };
	for (size_t k = 0; k < sizeof b / sizeof b[0]; k++) {
		free(*b[k]);
		if (!(*b[k] = malloc((npairs ? npairs : 1) * sizeof(double))))
			return 0;
	}
	free(f->cj);
	f->npairs = npairs;
	return (f->cj = malloc((npairs ? npairs : 1) * sizeof *f->cj)) != NULL;
}

static int full_alloc(struct full *f, size_t n, size_t npairs)
{
	/* once per step, not once per particle and force evaluation */
	f->many = strcmp(f->s->st->name, "manybody") == 0;
	f->pair = f->s->st->pair;
	double **a[] = { &f->X,  &f->Y,  &f->xn, &f->yn, &f->un, &f->vn, &f->pk,
			 &f->ps, &f->hk, &f->hs, &f->dk, &f->ds, &f->tx, &f->ty };
	for (size_t k = 0; k < sizeof a / sizeof a[0]; k++)
		if (!(*a[k] = calloc(n, sizeof(double))))
			return 0;
	return full_pairs_alloc(f, npairs) && (f->fp = calloc(2 * n, sizeof(double))) &&
	       (f->fm = calloc(2 * n, sizeof(double))) && (f->cnt = calloc(n, sizeof *f->cnt));
}

static void full_free(struct full *f)
{
	double *a[] = { f->X,  f->Y,  f->xn, f->yn, f->un, f->vn, f->pk, f->ps, f->hk, f->hs, f->dk,
			f->ds, f->tx, f->ty, f->ex, f->ey, f->s1, f->k1, f->g,  f->d2, f->fp, f->fm };
	for (size_t k = 0; k < sizeof a / sizeof a[0]; k++)
		free(a[k]);
	free(f->cj);
	free(f->cnt);
}

int integrator_full_implicit_step(struct sim *s, struct mpf_error *err)
{
	struct particles *P = &s->P;
	size_t n = P->n, nf = P->nf;
	double dt = s->c.dt, m = s->k.m, alpha = m / dt;
	double t0 = omp_get_wtime();
	struct full f = { .s = s };
	double *x0 = malloc(4 * n * sizeof *x0);
	if (!x0)
		return mpf_fail(err, MPF_ENOMEM, "full_implicit: out of memory");
	memcpy(x0, P->x, n * sizeof *x0);
	memcpy(x0 + n, P->y, n * sizeof *x0);
	memcpy(x0 + 2 * n, P->u, n * sizeof *x0);
	memcpy(x0 + 3 * n, P->v, n * sizeof *x0);
	/* predicted positions: the dissipative operator is taken there. The pair list is a
	   Verlet list with a skin of at least 0.5 l0 (sim_init), checked again at every Newton
	   iterate, so that no pair can come within the cut-offs unseen. */
	int st = sim_move(s, err);
	double skin = s->skin;
	if (!st) {
		double ts = omp_get_wtime();
		st = nlist_refresh(&s->nl, P, fmax(s->k.re, s->k.res), skin, &s->pb, err);
		s->tm.search += omp_get_wtime() - ts;
	}
	if (!st && !full_alloc(&f, n, s->nl.start[n]))
		st = mpf_fail(err, MPF_ENOMEM, "full_implicit: out of memory");
	if (st) {
		free(x0);
		full_free(&f);
		return st;
	}
	memcpy(f.xn, x0, n * sizeof *f.xn);
	memcpy(f.yn, x0 + n, n * sizeof *f.yn);
	memcpy(f.un, x0 + 2 * n, n * sizeof *f.un);
	memcpy(f.vn, x0 + 3 * n, n * sizeof *f.vn);
	free(x0);
	ops_pairs(s);
	ops_density(s);
	for (size_t k = 0; k < n; k++) {
		int active = !s->c.strain_clip || P->eps[k] > 0.0;
		s->lam[k] = s->lambda + (active ? s->c.kappa * dt : 0.0);
	}
	double ta = omp_get_wtime(), tforce = 0.0, tsearch = 0.0;
	/* the recurrence of CR drifts to ~1e-10 of the residual (linsolve.c): fine for the
	   inexact Newton steps, whose forcing terms lie far above that */
	struct linop J = { 2 * n, jacobian_apply, NULL, &f, 1e-8 };
	if (s->precond == PRECOND_WOODBURY || s->precond == PRECOND_WOODBURY_AMG) {
		/* A new factor every step. Keeping an older one (the exact inverse of an older
		   Gauss-Newton part, still SPD; refactor_iterations of the symplectic step) was
		   measured and rejected (300 steps of the R = 0.3 drop and 150 of
		   the rise, interleaved, one thread): the drop's CR iterations per step went
		   from 9.7 to 18.6 / 24.3 / 31.0 (refactor after 15 / 25 / 40), its us per
		   particle-step from 21.4 to 17.4 / 22.9 / 22.4 (medians of 3): 20% at best;
		   the rise's from 26.4-27.1 (9.4 iterations) to 25.6-27.5 / 30.3-31.6 /
		   30.9 (12 / 15 / 20): no gain. Worse, at the same newton_tol it is less
		   accurate: 100 steps of a small drop with one factor throughout ended
		   4.0e-5 l0 from the run with a factor every step, which itself lay 3.9e-7 l0
		   from a run at newton_tol / 100. The residual it leaves sits in the soft
		   (divergence-free) modes, where |du| = |R| / (m/dt). */
		if ((st = woodbury_setup(s, err))) {
			full_free(&f);
			return st;
		}
		J.precond = full_woodbury;
	} else if (s->precond == PRECOND_BLOCK_JACOBI) {
		ops_block_jacobi_setup(s);
		J.precond = full_jacobi;
	}
	for (size_t k = 0; k < n; k++)
		s->lam[k] = s->lambda;
	double t1 = omp_get_wtime();

	/* Newton from u = u_n */
	double gx = m * s->c.gravity[0], gy = m * s->c.gravity[1];
	double *R = s->rhs, *du = s->vec, *Fx = f.fp, *Fy = f.fp + n;
	double *U = malloc(2 * n * sizeof *U);
	if (!U) {
		full_free(&f);
		return mpf_fail(err, MPF_ENOMEM, "full_implicit: out of memory");
	}
	/* Newton starts from u_n. Measured and not adopted (R = 0.3 drop, 100 steps,
	   beside another run): the extrapolation 2 u_n - u_n-1 cut the CR iterations
	   per step from 10.3 to 9.4 but not the Newton iterations (4.0 force evaluations per
	   step either way), 77.4 against 72.9 ms per step: 6%, for a change of every
	   trajectory (and so of every recorded sigma's realisations). */
	for (size_t i = 0; i < n; i++) {
		U[i] = i < nf ? f.un[i] : 0.0;
		U[n + i] = i < nf ? f.vn[i] : 0.0;
	}
	double bnorm = 0.0, rnorm = INFINITY, rprev = INFINITY, eta = 0.0;
	/* newton = linear, the linearly implicit step: each Newton step is solved to
	   newton_tol of |b| and the step ends once the residual at its end is at most
	   newton_accept, so one Newton step and two residuals per step where that holds,
	   against about three and four of the inexact Newton iteration to newton_tol. It is
	   the Newton step of backward Euler from u_n (a Rosenbrock-type step), first order
	   like backward Euler; the residual it leaves is O(dt^2) in the velocities.
	   Measured and not adopted (one thread, the other core busy alike): after one
	   Newton step the relative residual is far from small in the static benchmarks,
	   a geometric mean of 0.1 over t < 0.5 of the R = 0.3 capillary drop, up to 2, and
	   1e-2 to 1e-4 later (the strain clip switches particles between active and not,
	   so Newton is only piecewise quadratic), and the one tight solve costs more CR
	   iterations than the inexact steps: the R = 0.3 capillary drop to t = 3, side by
	   side, 150.6 s against 149.7 s for newton = full (1.57 against 2.55 Newton steps
	   and 9.2 against 7.8 CR iterations a step); the rise over t < 0.2, three
	   interleaved rounds, 85.2 against 99.1 ms a step (medians; 1.78 against 3.0
	   Newton steps). The numeric factorisation of S, once a step either way, stays. */
	int linear = s->c.newton == NEWTON_LINEAR, it, lin_total = 0;
	double accept = linear ? fmax(s->c.newton_accept, s->c.newton_tol) : s->c.newton_tol;
	for (it = 0; it <= s->c.newton_max; it++) {
		for (size_t i = 0; i < n; i++) {
			f.X[i] = i < nf ? f.xn[i] + dt * U[i] : f.xn[i];
			f.Y[i] = i < nf ? f.yn[i] + dt * U[n + i] : f.yn[i];
		}
		/* the Verlet list must cover the Newton positions too; if they strayed more than
		   skin / 2 from where it was built (a strong first step), build it there */
		struct particles at = *P;
		at.x = f.X;
		at.y = f.Y;
		long nb = s->nl.builds;
		double ts = omp_get_wtime();
		st = nlist_refresh(&s->nl, &at, fmax(s->k.re, s->k.res), skin, &s->pb, err);
		tsearch += omp_get_wtime() - ts;
		if (!st && s->nl.builds != nb && !full_pairs_alloc(&f, s->nl.start[n]))
			st = mpf_fail(err, MPF_ENOMEM, "full_implicit: out of memory");
		if (st) {
			free(U);
			full_free(&f);
			return st;
		}
		double tf = omp_get_wtime();
		force_at(&f, f.X, f.Y, Fx, Fy);
		tforce += omp_get_wtime() - tf;
		/* fp is reused by jacobian_apply: keep the residual in R first */
		ops_apply(s, U, R);
		double r2 = 0.0, b2 = 0.0;
		for (size_t i = 0; i < nf; i++) {
			double bx = alpha * f.un[i] + Fx[i] + gx, by = alpha * f.vn[i] + Fy[i] + gy;
			R[i] = bx - R[i];
			R[n + i] = by - R[n + i];
			r2 += R[i] * R[i] + R[n + i] * R[n + i];
			b2 += bx * bx + by * by;
		}
		for (size_t i = nf; i < n; i++)
			R[i] = R[n + i] = 0.0;
		if (it == 0)
			bnorm = sqrt(b2);
		rnorm = bnorm > 0 ? sqrt(r2) / bnorm : 0.0;
		/* the linearly implicit step takes its Newton step even where the residual at
		   u_n is already below newton_accept (a small step of a fast flow) */
		if (rnorm <= s->c.newton_tol || (rnorm <= accept && it > 0) || it == s->c.newton_max)
			break;
		memset(du, 0, 2 * n * sizeof *du);
		struct linsolve_result lr;
		/* Inexact Newton: the linear residual relative to |R| is the forcing term eta.
		   Eisenstat and Walker's choice 2 (SIAM J. Sci. Comput. 17, 1996):
		   eta_k = 0.9 (|R_k| / |R_k-1|)^2, safeguarded by 0.9 eta_k-1^2 when that
		   exceeds 0.1, at most newton_eta, and at least what the stopping test needs
		   (0.5 newton_tol |b| / |R_k|: no oversolving of the last step). newton_eta = 0
		   solves every step to 0.1 newton_tol. The finite-difference products are good
		   to ~1e-9 only. */
		double tol = fmax(1e-9, 0.1 * s->c.newton_tol);
		if (linear)
			tol = fmin(0.1, fmax(1e-9, s->c.newton_tol / rnorm));
		else if (s->c.newton_eta > 0.0) {
			double e = it == 0 ? s->c.newton_eta : 0.9 * (rnorm / rprev) * (rnorm / rprev);
			if (it > 0 && 0.9 * eta * eta > 0.1)
				e = fmax(e, 0.9 * eta * eta);
			eta = fmin(e, s->c.newton_eta);
			tol = fmax(eta, 0.5 * s->c.newton_tol / rnorm);
			if (s->c.hessian == HESSIAN_FD)
				tol = fmax(tol, 1e-9);
		}
		rprev = rnorm;
		st = s->ls->solve(&J, R, du, tol, s->c.max_iterations, s->work, &lr);
		lin_total += lr.iterations;
		if (st && lr.residual > 1e-3) {
			free(U);
			full_free(&f);
			return mpf_fail(
				err, MPF_ENOCONV,
				"step %ld, t = %.6g: full_implicit: %s reached only %.3g in %d iterations (Newton step %d)",
				s->step + 1, s->t + dt, s->ls->name, lr.residual, lr.iterations, it + 1);
		}
		for (size_t i = 0; i < 2 * n; i++)
			U[i] += du[i];
	}
	s->lres.iterations = lin_total;
	s->lres.residual = rnorm;
	s->iters_total += lin_total;
	s->newton_total += it;
	if (rnorm > s->residual_max)
		s->residual_max = rnorm;
	if (rnorm > accept) {
		free(U);
		full_free(&f);
		return mpf_fail(err, MPF_ENOCONV,
				"step %ld, t = %.6g: full_implicit: Newton reached only %.3g in %d steps (%s %g)",
				s->step + 1, s->t + dt, rnorm, s->c.newton_max, linear ? "newton_accept" : "newton_tol",
				accept);
	}
	double t2 = omp_get_wtime();
	/* the dissipation at the operator of the step, then the new state */
	for (size_t i = 0; i < nf; i++) {
		P->u[i] = U[i];
		P->v[i] = U[n + i];
	}
	s->dissipated += dt * ops_dissipation_rate(s);
	for (size_t i = 0; i < nf; i++) {
		P->x[i] = f.X[i];
		P->y[i] = f.Y[i];
		if (s->pb.on) {
			if (P->x[i] < s->pb.x0)
				P->x[i] += s->pb.lx;
			else if (P->x[i] >= s->pb.x0 + s->pb.lx)
				P->x[i] -= s->pb.lx;
		}
	}
	free(U);
	full_free(&f);
	st = sim_refresh(s, err);
	if (st)
		return st;
	ops_strain_pressure(s, P->p);
	ops_divergence(s, P->u, P->v, P->div);
	for (size_t k = 0; k < n; k++)
		P->p[k] -= s->lambda * P->div[k];
	s->t += dt;
	s->step++;
	double t3 = omp_get_wtime();
	(void)t1;
	/* the Newton iterates' list checks are neighbour time, not solve time (counted in
	   both, run.json's "fields" would go negative) */
	s->tm.search += tsearch;
	s->tm.neighbour += (ta - t0) + (t3 - t2) + tsearch;
	s->tm.forces += tforce;
	s->tm.solve += t2 - ta - tforce - tsearch;
	return MPF_OK;
}

int integrator_full_hessian(struct sim *s, const double *v, double *hv, int fd, struct mpf_error *err)
{
	size_t n = s->P.n;
	struct full f = { .s = s };
	int st = nlist_refresh(&s->nl, &s->P, fmax(s->k.re, s->k.res), s->skin, &s->pb, err);
	if (st)
		return st;
	if (!full_alloc(&f, n, s->nl.start[n])) {
		full_free(&f);
		return mpf_fail(err, MPF_ENOMEM, "full_implicit: out of memory");
	}
	memcpy(f.X, s->P.x, n * sizeof *f.X);
	memcpy(f.Y, s->P.y, n * sizeof *f.Y);
	force_at(&f, f.X, f.Y, f.fp, f.fp + n);
	if (fd)
		hessian_fd(&f, v, hv, hv + n);
	else
		hessian_apply(&f, v, hv, hv + n);
	full_free(&f);
	return MPF_OK;
}
