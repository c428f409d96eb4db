/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The pairwise-potential surface force of Kondo, Koshizuka and Takimoto (2007), as
   pinned in docs/model.md ("Comparison models"; its exact form is not in the seed): a central
   force f(r) = C (r - l0)(r - r_e') along e_ij, repulsive for r < l0, attractive for
   l0 < r < r_e', zero beyond, with r_e' = res (the surface kernel radius, so the
   neighbour list over max(re, res) covers it). Written as a pair potential:
     T(r) = U'(r) = -C (r - l0)(r - res),        F_i = sum_j T(r_ij) e_ij   (T < 0 repulsive)
     U(r) = -C (r - res)^2 [(r - res) / 3 + (res - l0) / 2],   U(res) = 0,  E = sum_pairs U
   over fluid and wall neighbours (the walls attract like fluid: complete wetting, as the
   many-body model). C = pair_strength [force / length^2]; U [energy], T [force].
   Calibration: sigma = C gamma_1 on the frozen lattice (surface_pair_lattice_gamma).
   Unlike the many-body energy, U has a nonzero slope in the bulk: the attraction leaves
   a cohesive bulk pressure of order sigma / res (docs/model.md). */
#include <math.h>

#include "sim.h"
#include "surface.h"

static double pairwise_pair(const struct sim *s, double r, double *dTdr, double *U)
{
	double C = s->c.pair_strength, l0 = s->k.l0, res = s->k.res;
	if (r >= res) {
		if (dTdr)
			*dTdr = 0.0;
		if (U)
			*U = 0.0;
		return 0.0;
	}
	double q = r - res;
	if (dTdr)
		*dTdr = -C * ((r - l0) + q);
	if (U)
		*U = -C * q * q * (q / 3.0 + 0.5 * (res - l0));
	return -C * (r - l0) * q;
}

const struct surface_model surface_pairwise = {
	.name = "pairwise",
	.doc = "pair potential T = -C (r - l0)(r - res), Kondo, Koshizuka, Takimoto 2007 (docs/model.md); C = pair_strength",
	.prepare = surface_pair_prepare,
	.force = surface_pair_force,
	.energy = surface_pair_energy,
	.dt_limit = surface_pair_dt_limit,
	.pair = pairwise_pair,
	.check = surface_pair_check,
	.lattice_gamma = surface_pair_lattice_gamma,
};
