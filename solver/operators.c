/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Particle operators of the seed's section 2.1 in the reading of docs/model.md.
   Every force here is the exact negative gradient of an energy or a dissipation
   function, so that the pairwise terms are antisymmetric and central. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "operators.h"
#include "sim.h"

void ops_pairs(struct sim *s)
{
	const struct nlist *nl = &s->nl;
	struct pairs *op = &s->op;
	size_t n = s->P.n;
	double re = s->k.re, Cn = s->k.Cn;
	op->start[0] = 0;
	for (size_t i = 0; i < n; i++) {
		size_t m = 0;
		for (size_t e = nl->start[i]; e < nl->start[i + 1]; e++)
			m += nl->r[e] < re;
		op->start[i + 1] = op->start[i] + m;
	}
	size_t need = op->start[n];
	if (need > op->cap) {
		size_t c = need + need / 2 + 16;
		op->j = realloc(op->j, c * sizeof *op->j);
		op->cx = realloc(op->cx, c * sizeof(double));
		op->cy = realloc(op->cy, c * sizeof(double));
		op->ex = realloc(op->ex, c * sizeof(double));
		op->ey = realloc(op->ey, c * sizeof(double));
		op->q = realloc(op->q, c * sizeof(double));
		op->cap = c;
	}
#pragma omp parallel for schedule(static)
	for (size_t i = 0; i < n; i++) {
		size_t at = op->start[i];
		for (size_t e = nl->start[i]; e < nl->start[i + 1]; e++) {
			double r = nl->r[e];
			if (r >= re)
				continue;
			double ex = nl->dx[e] / r, ey = nl->dy[e] / r, w = kernel_dw(r, re) / Cn;
			op->j[at] = nl->j[e];
			op->ex[at] = ex;
			op->ey[at] = ey;
			op->cx[at] = w * ex;
			op->cy[at] = w * ey;
			op->q[at] = -w / r;
			at++;
		}
	}
}

/* n_i = sum_j W(r_ij) and eps_i = (n_i - N0) / Cn (docs/model.md: with Cn = M0 a uniform
   compression x -> (1-s) x gives eps = d s). */
void ops_density(struct sim *s)
{
	const struct nlist *nl = &s->nl;
	struct particles *P = &s->P;
	double re = s->k.re;
#pragma omp parallel for schedule(static)
	for (size_t i = 0; i < P->n; i++) {
		double nd = 0.0;
		for (size_t e = nl->start[i]; e < nl->start[i + 1]; e++)
			nd += kernel_w(nl->r[e], re);
		P->nd[i] = nd;
		P->eps[i] = (nd - s->k.N0) / s->k.Cn;
	}
}

void ops_surface_density(struct sim *s)
{
	ops_surface_density_of(&s->nl, &s->k, s->P.n, s->P.rhos);
}

void ops_surface_density_of(const struct nlist *nl, const struct kernel *k, size_t n, double *rhos)
{
	double res = k->res, self = k->ns0_self ? 1.0 : 0.0, scale = k->rho0 / k->Ns0;
#pragma omp parallel for schedule(static)
	for (size_t i = 0; i < n; i++) {
		double w = self;
		for (size_t e = nl->start[i]; e < nl->start[i + 1]; e++)
			w += kernel_ws(nl->r[e], res);
		rhos[i] = scale * w;
	}
}

void ops_divergence(const struct sim *s, const double *u, const double *v, double *div)
{
	const struct pairs *op = &s->op;
#pragma omp parallel for schedule(static)
	for (size_t k = 0; k < s->P.n; k++) {
		double d = 0.0;
		for (size_t e = op->start[k]; e < op->start[k + 1]; e++) {
			int j = op->j[e];
			d += (u[k] - u[j]) * op->cx[e] + (v[k] - v[j]) * op->cy[e];
		}
		div[k] = d;
	}
}

/* F_i = (V/Cn) sum_j (f_i + f_j) W'_ij e_ij: -V grad f on the lattice (the seed's
   gradient, Eq. (4)-(5), with the sign restored; repulsive for f > 0). */
void ops_pressure_force(const struct sim *s, const double *f, double *fx, double *fy)
{
	const struct pairs *op = &s->op;
	double V = s->k.V;
#pragma omp parallel for schedule(static)
	for (size_t i = 0; i < s->P.nf; i++) {
		double ax = 0.0, ay = 0.0;
		for (size_t e = op->start[i]; e < op->start[i + 1]; e++) {
			double w = f[i] + f[op->j[e]];
			ax += w * op->cx[e];
			ay += w * op->cy[e];
		}
		fx[i] += V * ax;
		fy[i] += V * ay;
	}
}

/* The shear-viscous pair term of the central or the vector form, added to (bx, by). */
static inline void shear_pair(const struct pairs *op, size_t e, double du, double dv, int central, double *bx,
			      double *by)
{
	if (central) {
		double pr = (du * op->ex[e] + dv * op->ey[e]) * op->q[e];
		*bx += pr * op->ex[e];
		*by += pr * op->ey[e];
	} else {
		*bx += du * op->q[e];
		*by += dv * op->q[e];
	}
}

/* Central form (docs/model.md): F_i = V mu 2(d+2)/Cn sum_j [(u_j - u_i).e_ij] e_ij (-W'_ij)/r_ij,
   which gives mu (lap u + 2 grad div u) on the lattice, vanishes on rigid rotation and
   conserves angular momentum. Vector form (the seed's Eq. (5)):
   F_i = V mu 2/Cn sum_j (u_j - u_i)(-W'_ij)/r_ij, the Laplacian normalised on the lattice. */
void ops_viscous_force(const struct sim *s, const double *u, const double *v, double *fx, double *fy)
{
	const struct pairs *op = &s->op;
	double mu = s->c.mu;
	if (mu == 0.0)
		return;
	int central = s->c.viscosity == VISC_CENTRAL;
	double coef = s->k.V * mu * (central ? 2.0 * (MPF_DIM + 2) : 2.0);
#pragma omp parallel for schedule(static)
	for (size_t i = 0; i < s->P.nf; i++) {
		double ax = 0.0, ay = 0.0;
		for (size_t e = op->start[i]; e < op->start[i + 1]; e++) {
			int j = op->j[e];
			shear_pair(op, e, u[j] - u[i], v[j] - v[i], central, &ax, &ay);
		}
		fx[i] += coef * ax;
		fy[i] += coef * ay;
	}
}

void ops_strain_pressure(const struct sim *s, double *f)
{
	const struct particles *P = &s->P;
	double kappa = s->c.kappa;
	int clip = s->c.strain_clip;
#pragma omp parallel for schedule(static)
	for (size_t i = 0; i < P->n; i++) {
		double e = P->eps[i];
		f[i] = kappa * (clip && e < 0.0 ? 0.0 : e);
	}
}

double ops_strain_energy(const struct sim *s)
{
	const struct particles *P = &s->P;
	double sum = 0.0;
	for (size_t i = 0; i < P->n; i++) {
		double e = P->eps[i];
		if (!(s->c.strain_clip && e < 0.0))
			sum += e * e;
	}
	return 0.5 * s->k.V * s->c.kappa * sum;
}

/* y = A x with A = (m/dt) I + B^T Lambda B + K_mu over the fluid velocities. The
   vectors hold [u(0..n), v(0..n)]; wall entries are zero on input and output, so
   the walls enter with their fixed (zero) velocity. B^T Lambda B x at i is
   sum_j (g_i + g_j) c_ij with g_k = V lambda_k div_k: the negative of the
   bulk-viscous force, -dD/du with D = (V/2) sum_k lambda_k div_k^2. */
void ops_apply(void *sim, const double *x, double *y)
{
	struct sim *s = sim;
	const struct pairs *op = &s->op;
	size_t n = s->P.n, nf = s->P.nf;
	const double *u = x, *v = x + n;
	double *g = s->g, V = s->k.V, alpha = sim_alpha(s);
#pragma omp parallel for schedule(static)
	for (size_t k = 0; k < n; k++) {
		double d = 0.0;
		for (size_t e = op->start[k]; e < op->start[k + 1]; e++) {
			int j = op->j[e];
			d += (u[k] - u[j]) * op->cx[e] + (v[k] - v[j]) * op->cy[e];
		}
		g[k] = V * s->lam[k] * d;
	}
	double mu = s->c.mu;
	int central = s->c.viscosity == VISC_CENTRAL;
	double coef = V * mu * (central ? 2.0 * (MPF_DIM + 2) : 2.0);
#pragma omp parallel for schedule(static)
	for (size_t i = 0; i < nf; i++) {
		double ax = 0.0, ay = 0.0, bx = 0.0, by = 0.0;
		for (size_t e = op->start[i]; e < op->start[i + 1]; e++) {
			int j = op->j[e];
			double w = g[i] + g[j];
			ax += w * op->cx[e];
			ay += w * op->cy[e];
			if (mu != 0.0)
				shear_pair(op, e, u[j] - u[i], v[j] - v[i], central, &bx, &by);
		}
		y[i] = alpha * u[i] + ax - coef * bx;
		y[n + i] = alpha * v[i] + ay - coef * by;
	}
	for (size_t i = nf; i < n; i++)
		y[i] = y[n + i] = 0.0;
}

/* Exact 2x2 diagonal blocks of A: d div_i/d u_i = sum_j c_ij and d div_j/d u_i = c_ij. */
void ops_block_jacobi_setup(struct sim *s)
{
	const struct pairs *op = &s->op;
	size_t nf = s->P.nf;
	double V = s->k.V, alpha = sim_alpha(s), mu = s->c.mu;
	int central = s->c.viscosity == VISC_CENTRAL;
	double coef = V * mu * (central ? 2.0 * (MPF_DIM + 2) : 2.0);
#pragma omp parallel for schedule(static)
	for (size_t i = 0; i < nf; i++) {
		double sx = 0.0, sy = 0.0, xx = 0.0, xy = 0.0, yy = 0.0, kx = 0.0, kxy = 0.0, ky = 0.0;
		for (size_t e = op->start[i]; e < op->start[i + 1]; e++) {
			int j = op->j[e];
			double cx = op->cx[e], cy = op->cy[e], lj = s->lam[j];
			sx += cx;
			sy += cy;
			xx += lj * cx * cx;
			xy += lj * cx * cy;
			yy += lj * cy * cy;
			if (central) {
				kx += op->q[e] * op->ex[e] * op->ex[e];
				kxy += op->q[e] * op->ex[e] * op->ey[e];
				ky += op->q[e] * op->ey[e] * op->ey[e];
			} else {
				kx += op->q[e];
				ky += op->q[e];
			}
		}
		double li = s->lam[i];
		double a = alpha + V * (li * sx * sx + xx) + coef * kx;
		double b = V * (li * sx * sy + xy) + coef * kxy;
		double d = alpha + V * (li * sy * sy + yy) + coef * ky;
		double det = a * d - b * b;
		s->bj[3 * i] = d / det;
		s->bj[3 * i + 1] = -b / det;
		s->bj[3 * i + 2] = a / det;
	}
}

void ops_block_jacobi(void *sim, const double *r, double *z)
{
	struct sim *s = sim;
	size_t n = s->P.n, nf = s->P.nf;
#pragma omp parallel for schedule(static)
	for (size_t i = 0; i < nf; i++) {
		const double *b = s->bj + 3 * i;
		z[i] = b[0] * r[i] + b[1] * r[n + i];
		z[n + i] = b[1] * r[i] + b[2] * r[n + i];
	}
	for (size_t i = nf; i < n; i++)
		z[i] = z[n + i] = 0.0;
}

double ops_dissipation_rate(struct sim *s)
{
	struct particles *P = &s->P;
	size_t n = P->n;
	ops_divergence(s, P->u, P->v, P->div);
	double sum = 0.0;
	for (size_t k = 0; k < n; k++)
		sum += P->div[k] * P->div[k];
	sum *= s->k.V * s->lambda;
	if (s->drag > 0.0) /* the settling drag's 2 D = c m |u|^2 */
		for (size_t i = 0; i < P->nf; i++)
			sum += s->drag * s->k.m * (P->u[i] * P->u[i] + P->v[i] * P->v[i]);
	if (s->c.mu != 0.0) {
		memset(s->fx, 0, n * sizeof *s->fx);
		memset(s->fy, 0, n * sizeof *s->fy);
		ops_viscous_force(s, P->u, P->v, s->fx, s->fy);
		for (size_t i = 0; i < P->nf; i++)
			sum -= P->u[i] * s->fx[i] + P->v[i] * s->fy[i];
	}
	return sum;
}
