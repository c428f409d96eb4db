/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The many-body potential surface force of the seed's section 2.2, as pinned in
   docs/model.md:
     rho_s,i = rho0 sum_{j != i} Ws(r_ij) / Ns0           Eq. (8), over fluid and wall
     P_s,i   = a (rho_s,i - rho0)                         Eq. (8), sign restored
     E_s     = (a / (2 rho0)) sum_i (rho0 - rho_s,i)^2     Eq. (10), per particle
     F_s,i   = -dE_s/dx_i = (1/Ns0) sum_j (P_s,i + P_s,j) Ws'(r_ij) e_ij    Eq. (9), (11)
   With the [choice] ps_clip, P_s = min(P_s, 0) and E_s sums only rho_s < rho0, still
   an exact gradient. With ns0_self the self term Ws(0) = 1 is counted in rho_s and Ns0. */
#include <math.h>

#include "sim.h"
#include "surface.h"

static int manybody_prepare(struct sim *s)
{
	struct particles *P = &s->P;
	double rho0 = s->k.rho0, a = s->c.a;
	int clip = s->c.ps_clip;
	/* rho_s itself is computed by ops_surface_density: free-surface detection uses it too */
#pragma omp parallel for schedule(static)
	for (size_t i = 0; i < P->n; i++) {
		double ps = a * (P->rhos[i] - rho0);
		P->ps[i] = clip && ps > 0.0 ? 0.0 : ps;
	}
	return MPF_OK;
}

static void manybody_force(struct sim *s, double *fx, double *fy)
{
	const struct nlist *nl = &s->nl;
	const struct particles *P = &s->P;
	double res = s->k.res, inv = 1.0 / s->k.Ns0;
#pragma omp parallel for schedule(static)
	for (size_t i = 0; i < P->nf; i++) {
		double ax = 0.0, ay = 0.0;
		for (size_t e = nl->start[i]; e < nl->start[i + 1]; e++) {
			double r = nl->r[e];
			if (r >= res)
				continue;
			double w = (P->ps[i] + P->ps[nl->j[e]]) * kernel_dws(r, res) / r;
			ax += w * nl->dx[e];
			ay += w * nl->dy[e];
		}
		fx[i] += inv * ax;
		fy[i] += inv * ay;
	}
}

static double manybody_energy(struct sim *s, double *e)
{
	const struct particles *P = &s->P;
	double rho0 = s->k.rho0, c = s->c.a / (2.0 * rho0), sum = 0.0;
	for (size_t i = 0; i < P->n; i++) {
		double d = rho0 - P->rhos[i];
		double ei = (s->c.ps_clip && d < 0.0) ? 0.0 : c * d * d;
		if (e)
			e[i] = ei;
		sum += ei;
	}
	return sum;
}

/* Explicit stability: the stiffest mode is a particle oscillating against its
   neighbours; its spring constant is bounded by k = (2 a rho0 / Ns0^2) (sum_j |Ws'_0j|)^2,
   the largest eigenvalue of the Hessian of E_s on the lattice (Gershgorin-type bound),
   and symplectic Euler is stable for dt < 2 sqrt(m / k). */
static double lattice_dws(double r, void *ctx)
{
	return fabs(kernel_dws(r, *(double *)ctx));
}

static double manybody_dt_limit(const struct sim *s)
{
	double res = s->k.res;
	double sw = kernel_lattice_sum(s->k.l0, res, lattice_dws, &res);
	double k = 2.0 * s->c.a * s->k.rho0 * sw * sw / (s->k.Ns0 * s->k.Ns0);
	return k > 0.0 ? 2.0 * sqrt(s->k.m / k) : INFINITY;
}

const struct surface_model surface_manybody = {
	.name = "manybody",
	.doc = "many-body potential surface force (Kondo, seed Eqs. (7)-(11))",
	.prepare = manybody_prepare,
	.force = manybody_force,
	.energy = manybody_energy,
	.dt_limit = manybody_dt_limit,
};
