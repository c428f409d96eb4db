/* Full-implicit time integration (MODEL.md, "Time integration [choice]", variant 3):
   backward Euler for the positions, x_new = x_n + dt u, with every potential force
   taken at the new positions, solved by Jacobian-free Newton:
     R(u) = (m/dt)(u - u_n) + A_d u - F_c(x_n + dt u) - m g = 0,
     J v  = (m/dt) v + A_d v + dt H(x) v,   H v = -(F_c(x + h v) - F_c(x - h v)) / (2h),
   where F_c is the surface plus strain force (the exact negative gradient of
   E_s + E_P, so H is its Hessian, geometric stiffness included) and A_d the
   dissipative operator, held at the predicted positions x_n + dt u_n during the step
   as MODEL.md pins. Measured: evaluating A_d at each Newton iterate instead (J then
   lacks the geometric derivative of the stiff bulk-viscous term, lambda V |c'| |u| dt
   ~ m/dt) stalls Newton at a relative residual of 3e-2, and adding that derivative
   makes J nonsymmetric (no CR). The price of holding A_d: its central pair forces act
   along the predicted directions while the particles sit at x, so angular momentum
   is not conserved (a small strained drop: |L| drifted to 3e-4 of m N R^2 rate in
   300 steps). J is symmetric but indefinite
   where the surface pulls: conjugate residual, preconditioned by the Woodbury
   inverse of the Gauss-Newton part (m/dt) I + B^T V (lambda + kappa dt) B, SPD. */
#include <math.h>
#include <omp.h>
#include <stdlib.h>
#include <string.h>

#include "precond.h"
#include "sim.h"

struct full {
	struct sim *s;
	double *X, *Y;           /* positions at which F_c and H are taken */
	double *xn, *yn, *un, *vn;
	double *pk, *ps;            /* per-particle scratch of force_at */
	double *fp, *fm, *tx, *ty;  /* force scratch for H v */
	double h;
};

/* F_c at positions (X, Y) over the current pair list (built with a skin, so that the
   pairs inside the cut-offs do not change within the step). */
static void force_at(struct full *f, const double *X, const double *Y, double *fx, double *fy)
{
	struct sim *s = f->s;
	const struct nlist *nl = &s->nl;
	size_t n = s->P.n, nf = s->P.nf;
	double re = s->k.re, res = s->k.res, rho0 = s->k.rho0, N0 = s->k.N0, Cn = s->k.Cn;
	double self = s->k.ns0_self ? 1.0 : 0.0, scale = rho0 / s->k.Ns0, a = s->c.a, kappa = s->c.kappa;
	int sclip = s->c.strain_clip, pclip = s->c.ps_clip, many = strcmp(s->st->name, "manybody") == 0;
#pragma omp parallel for schedule(static)
	for (size_t i = 0; i < n; i++) {
		double w = 0.0, ws = self;
		for (size_t e = nl->start[i]; e < nl->start[i + 1]; e++) {
			int j = nl->j[e];
			double dx = periodic_dx(&s->pb, X[j] - X[i]), dy = Y[j] - Y[i], r = sqrt(dx * dx + dy * dy);
			w += kernel_w(r, re);
			ws += kernel_ws(r, res);
		}
		double eps = (w - N0) / Cn, p = a * (scale * ws - rho0);
		f->pk[i] = kappa * (sclip && eps < 0.0 ? 0.0 : eps);
		f->ps[i] = many ? (pclip && p > 0.0 ? 0.0 : p) : 0.0;
	}
	double cs = 1.0 / s->k.Ns0, cp = s->k.V / Cn;
#pragma omp parallel for schedule(static)
	for (size_t i = 0; i < nf; i++) {
		double ax = 0.0, ay = 0.0;
		for (size_t e = nl->start[i]; e < nl->start[i + 1]; e++) {
			int j = nl->j[e];
			double dx = periodic_dx(&s->pb, X[j] - X[i]), dy = Y[j] - Y[i], r = sqrt(dx * dx + dy * dy);
			double c = cs * (f->ps[i] + f->ps[j]) * kernel_dws(r, res) +
				   cp * (f->pk[i] + f->pk[j]) * kernel_dw(r, re);
			ax += c * dx / r;
			ay += c * dy / r;
		}
		fx[i] = ax;
		fy[i] = ay;
	}
	for (size_t i = nf; i < n; i++)
		fx[i] = fy[i] = 0.0;
}

/* y = J x = A_d x + (m/dt) x + dt H x, with H x by central differences of F_c. */
static void jacobian_apply(void *ctx, const double *x, double *y)
{
	struct full *f = ctx;
	struct sim *s = f->s;
	size_t n = s->P.n, nf = s->P.nf;
	ops_apply(s, x, y);
	double vmax = 0.0;
	for (size_t i = 0; i < nf; i++)
		vmax = fmax(vmax, fmax(fabs(x[i]), fabs(x[n + i])));
	if (vmax == 0.0)
		return;
	/* displacement h |x| = 1e-6 l0: truncation O(h^2) and round-off eps |F| / h both
	   stay near 1e-9 of the product */
	double h = 1e-6 * s->k.l0 / vmax, dt = s->c.dt;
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
	for (size_t i = 0; i < nf; i++) {
		y[i] -= dt * (f->fp[i] - f->fm[i]) / (2.0 * h);
		y[n + i] -= dt * (f->fp[n + i] - f->fm[n + i]) / (2.0 * h);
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

static int full_alloc(struct full *f, size_t n)
{
	double **a[] = { &f->X, &f->Y, &f->xn, &f->yn, &f->un, &f->vn, &f->pk, &f->ps,
			 &f->tx, &f->ty };
	for (size_t k = 0; k < sizeof a / sizeof a[0]; k++)
		if (!(*a[k] = calloc(n, sizeof(double))))
			return 0;
	return (f->fp = calloc(2 * n, sizeof(double))) && (f->fm = calloc(2 * n, sizeof(double)));
}

static void full_free(struct full *f)
{
	double *a[] = { f->X, f->Y, f->xn, f->yn, f->un, f->vn, f->pk, f->ps, f->tx, f->ty,
			f->fp, f->fm };
	for (size_t k = 0; k < sizeof a / sizeof a[0]; k++)
		free(a[k]);
}

int integrator_full_implicit_step(struct sim *s, struct mpf_error *err)
{
	struct particles *P = &s->P;
	size_t n = P->n, nf = P->nf;
	double dt = s->c.dt, m = s->k.m, alpha = m / dt;
	double t0 = omp_get_wtime();
	struct full f = { .s = s };
	if (!full_alloc(&f, n)) {
		full_free(&f);
		return mpf_fail(err, MPF_ENOMEM, "full_implicit: out of memory");
	}
	memcpy(f.xn, P->x, n * sizeof *f.xn);
	memcpy(f.yn, P->y, n * sizeof *f.yn);
	memcpy(f.un, P->u, n * sizeof *f.un);
	memcpy(f.vn, P->v, n * sizeof *f.vn);
	/* predicted positions: the dissipative operator and the pair list (with a skin of
	   0.5 l0, more than a step moves) are taken there */
	int st = sim_move(s, err);
	if (!st)
		st = nlist_build(&s->nl, P, fmax(s->k.re, s->k.res) + 0.5 * s->k.l0, &s->pb, err);
	if (st) {
		full_free(&f);
		return st;
	}
	ops_pairs(s);
	ops_density(s);
	for (size_t k = 0; k < n; k++) {
		int active = !s->c.strain_clip || P->eps[k] > 0.0;
		s->lam[k] = s->c.lambda + (active ? s->c.kappa * dt : 0.0);
	}
	struct linop J = { 2 * n, jacobian_apply, NULL, &f };
	if (s->precond == PRECOND_WOODBURY || s->precond == PRECOND_WOODBURY_AMG) {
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
		s->lam[k] = s->c.lambda;
	double t1 = omp_get_wtime();

	/* Newton from u = u_n */
	double gx = m * s->c.gravity[0], gy = m * s->c.gravity[1];
	double *R = s->rhs, *du = s->vec, *Fx = f.fp, *Fy = f.fp + n;
	double *U = malloc(2 * n * sizeof *U);
	if (!U) {
		full_free(&f);
		return mpf_fail(err, MPF_ENOMEM, "full_implicit: out of memory");
	}
	for (size_t i = 0; i < n; i++) {
		U[i] = i < nf ? f.un[i] : 0.0;
		U[n + i] = i < nf ? f.vn[i] : 0.0;
	}
	double bnorm = 0.0, rnorm = INFINITY;
	int it, lin_total = 0;
	for (it = 0; it <= s->c.newton_max; it++) {
		for (size_t i = 0; i < n; i++) {
			f.X[i] = i < nf ? f.xn[i] + dt * U[i] : f.xn[i];
			f.Y[i] = i < nf ? f.yn[i] + dt * U[n + i] : f.yn[i];
		}
		force_at(&f, f.X, f.Y, Fx, Fy);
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
		if (rnorm <= s->c.newton_tol || it == s->c.newton_max)
			break;
		memset(du, 0, 2 * n * sizeof *du);
		struct linsolve_result lr;
		/* an inexact Newton step: the Hessian products are good to ~1e-9 */
		st = s->ls->solve(&J, R, du, fmax(1e-9, 0.1 * s->c.newton_tol), s->c.max_iterations, s->work, &lr);
		lin_total += lr.iterations;
		if (st && lr.residual > 1e-3) {
			free(U);
			full_free(&f);
			return mpf_fail(err, MPF_ENOCONV, "step %ld, t = %.6g: full_implicit: %s reached only %.3g in %d iterations (Newton step %d)",
					s->step + 1, s->t + dt, s->ls->name, lr.residual, lr.iterations, it + 1);
		}
		for (size_t i = 0; i < 2 * n; i++)
			U[i] += du[i];
	}
	s->lres.iterations = lin_total;
	s->lres.residual = rnorm;
	s->iters_total += lin_total;
	if (rnorm > s->c.newton_tol) {
		free(U);
		full_free(&f);
		return mpf_fail(err, MPF_ENOCONV, "step %ld, t = %.6g: full_implicit: Newton reached only %.3g in %d steps (newton_tol %g)",
				s->step + 1, s->t + dt, rnorm, s->c.newton_max, s->c.newton_tol);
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
		P->p[k] -= s->c.lambda * P->div[k];
	s->t += dt;
	s->step++;
	double t3 = omp_get_wtime();
	s->tm.neighbour += (t1 - t0) + (t3 - t2);
	s->tm.solve += t2 - t1;
	return MPF_OK;
}
