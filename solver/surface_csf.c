/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The continuum surface force (Brackbill, Kothe and Zemach 1992) in SPH form (Morris
   2000), single phase with a free surface, as pinned in docs/model.md ("Comparison models"):
     colour     c = 1 on fluid AND wall particles [choice: the walls are wetted, as in the
                many-body model; a fluid-wall contact is no interface], 0 outside;
     normal     n_i = grad c_i = sum_j V grad_i W(r_ij) = (1/Ns0) sum_j (-Ws'(r_ij)) e_ij  [1/m],
                with W = Ws / (Ns0 V), the surface kernel over res normalised so that the
                smoothed colour sum_j V W_ij is 1 in the lattice bulk; n points into the fluid;
     valid      where |n_i| > csf_threshold / res [choice] (default 0.2, case.c: the two
                outermost layers of a lattice face, above the noise of a disordered bulk;
                Morris's two-phase 0.01, as recalled, gives that noise normals);
     curvature  kappa_i = -div(n_hat)_i  [1/m] over the neighbours j with a valid normal, by
                the kernel-gradient-corrected SPH divergence (Bonet and Lok 1999):
                  B = sum_j (-Ws'_ij) (n_hat_j - n_hat_i) e_ij^T,  A = sum_j (-Ws'_ij) r_ij e_ij e_ij^T,
                  div = tr(B A^-1),
                exact for a linear field over any neighbourhood. The plain normalisation
                (1/d) sum_j r |Ws'| is exact only for an isotropic one: in the surface band,
                whose valid neighbours lie mostly along the surface, it overestimates the
                curvature by up to a factor d. kappa = 0 where A is near singular;
     force      F_i = sigma kappa_i n_i V on fluid particles, sigma = csf_sigma [force].
   Sign: for a disk of radius R, n_hat = -x / |x|, kappa = 1/R > 0 and F points inward.
   Across a free surface the particles carry only the part 1 - c_s of the colour jump
   (c_s ~ 0.6 on the outermost layer, no particles outside), so sum_i V n_i per unit
   length of a flat lattice face is Ms0 / (2 Ns0), Ms0 = (1/d) sum_j r_0j |Ws'(r_0j)|,
   not 1 (0.5396 on the Table 1 lattice, tests/test_surface_models.c): the Laplace
   pressure is about that fraction of sigma / R, and a study calibrates csf_sigma like
   the pair strengths.
   CSF has no potential energy: energy() is 0, and the energy check for CSF is the
   kinetic + dissipated budget, with no potential; it conserves neither momentum (the
   force is not a pair force: the net force on a drop is small, not zero) nor energy
   exactly, which is one of the seed's points against it. The pair virial (sim_virial)
   does not include it. */
#include <math.h>
#include <string.h>

#include "sim.h"
#include "surface.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

static inline int csf_valid(const struct particles *P, size_t i, double thr)
{
	return P->nx[i] * P->nx[i] + P->ny[i] * P->ny[i] > thr * thr;
}

static int csf_prepare(struct sim *s)
{
	struct particles *P = &s->P;
	const struct nlist *nl = &s->nl;
	double res = s->k.res, inv = 1.0 / s->k.Ns0, thr = s->c.csf_threshold / res;
	memset(P->ps, 0, P->n * sizeof *P->ps);
#pragma omp parallel for schedule(static)
	for (size_t i = 0; i < P->n; i++) {
		double ax = 0.0, ay = 0.0;
		for (size_t e = nl->start[i]; e < nl->start[i + 1]; e++) {
			double r = nl->r[e];
			if (r >= res)
				continue;
			double w = -kernel_dws(r, res) / r;
			ax += w * nl->dx[e];
			ay += w * nl->dy[e];
		}
		P->nx[i] = inv * ax;
		P->ny[i] = inv * ay;
	}
#pragma omp parallel for schedule(static)
	for (size_t i = 0; i < P->n; i++) {
		P->curv[i] = 0.0;
		if (i >= P->nf || !csf_valid(P, i, thr))
			continue;
		double ni = hypot(P->nx[i], P->ny[i]), hx = P->nx[i] / ni, hy = P->ny[i] / ni;
		double axx = 0.0, axy = 0.0, ayy = 0.0, bxx = 0.0, bxy = 0.0, byx = 0.0, byy = 0.0;
		for (size_t e = nl->start[i]; e < nl->start[i + 1]; e++) {
			size_t j = (size_t)nl->j[e];
			double r = nl->r[e];
			if (r >= res || !csf_valid(P, j, thr))
				continue;
			double nj = hypot(P->nx[j], P->ny[j]);
			double dnx = P->nx[j] / nj - hx, dny = P->ny[j] / nj - hy;
			double w = -kernel_dws(r, res), ex = nl->dx[e] / r, ey = nl->dy[e] / r;
			axx += w * r * ex * ex;
			axy += w * r * ex * ey;
			ayy += w * r * ey * ey;
			bxx += w * dnx * ex;
			bxy += w * dnx * ey;
			byx += w * dny * ex;
			byy += w * dny * ey;
		}
		double det = axx * ayy - axy * axy, tr = axx + ayy;
		/* near singular: the valid neighbours (almost) on one line, no 2D divergence */
		if (!(det > 1e-6 * tr * tr))
			continue;
		P->curv[i] = -(bxx * ayy - (bxy + byx) * axy + byy * axx) / det;
	}
	return MPF_OK;
}

static void csf_force(struct sim *s, double *fx, double *fy)
{
	const struct particles *P = &s->P;
	double c = s->c.csf_sigma * s->k.V;
	for (size_t i = 0; i < P->nf; i++) {
		fx[i] += c * P->curv[i] * P->nx[i];
		fy[i] += c * P->curv[i] * P->ny[i];
	}
}

static double csf_energy(struct sim *s, double *e)
{
	if (e)
		memset(e, 0, s->P.n * sizeof *e);
	return 0.0;
}

/* The capillary time-step limit of Brackbill et al. (1992): a capillary wave resolved
   at the spacing l0 must not cross a particle in one step, dt < sqrt(rho l0^3 / (2 pi sigma)). */
static double csf_dt_limit(const struct sim *s)
{
	double sigma = s->c.csf_sigma;
	return sigma > 0.0 ? sqrt(s->k.rho0 * pow(s->k.l0, 3) / (2.0 * M_PI * sigma)) : INFINITY;
}

/* On a flat lattice face the colour gradient carries Ms0 / (2 Ns0) of the jump (header),
   Ms0 = (1/d) sum_j r_0j |Ws'(r_0j)|: the sigma a unit csf_sigma gives a Laplace
   pressure, to the extent that the curvature is right. */
static double csf_rdws(double r, void *ctx)
{
	return -r * kernel_dws(r, *(double *)ctx);
}

static double csf_lattice_gamma(const struct sim *s)
{
	double res = s->k.res;
	return kernel_lattice_sum(s->k.l0, res, csf_rdws, &res) / MPF_DIM / (2.0 * s->k.Ns0);
}

static int csf_check(const struct sim *s, struct mpf_error *err)
{
	if (s->c.integrator == INTEG_FULL_IMPLICIT)
		return mpf_fail(
			err, MPF_EINPUT,
			"surface_model csf has no energy; full_implicit needs one: use integrator = symplectic");
	if (!(s->c.csf_sigma > 0.0))
		return mpf_fail(err, MPF_EINPUT, "surface_model csf needs csf_sigma > 0");
	return MPF_OK;
}

const struct surface_model surface_csf = {
	.name = "csf",
	.doc = "continuum surface force sigma kappa n V, Brackbill 1992 / Morris 2000 (docs/model.md); no energy; sigma = csf_sigma",
	.prepare = csf_prepare,
	.force = csf_force,
	.energy = csf_energy,
	.dt_limit = csf_dt_limit,
	.check = csf_check,
	.lattice_gamma = csf_lattice_gamma,
};
