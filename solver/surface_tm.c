/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The pairwise surface force of Tartakovsky and Meakin (2005), as pinned in docs/model.md
   ("Comparison models"): the force on i from j
     F_ij = s cos(3 pi r / (2 h)) (x_i - x_j) / r     for r <= h, h = res,
   repulsive for r < h / 3, attractive for h / 3 < r < h. As a pair potential:
     T(r) = U'(r) = -s cos(3 pi r / (2 h)),           F_i = sum_j T(r_ij) e_ij   (T < 0 repulsive)
     U(r) = -s (2 h / (3 pi)) [sin(3 pi r / (2 h)) + 1],   U(h) = 0,   E = sum_pairs U,
   over fluid and wall neighbours. s = pair_strength [force]; U [energy]. Calibration:
   sigma = s gamma_1 (surface_pair_lattice_gamma). Like any pair attraction it leaves a
   cohesive bulk pressure of order sigma / h (docs/model.md). */
#include <math.h>

#include "sim.h"
#include "surface.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

static double tm_pair(const struct sim *s, double r, double *dTdr, double *U)
{
	double str = s->c.pair_strength, h = s->k.res;
	if (r >= h) {
		if (dTdr)
			*dTdr = 0.0;
		if (U)
			*U = 0.0;
		return 0.0;
	}
	double k = 1.5 * M_PI / h, ph = k * r;
	if (dTdr)
		*dTdr = str * k * sin(ph);
	if (U)
		*U = -str / k * (sin(ph) + 1.0);
	return -str * cos(ph);
}

const struct surface_model surface_tm = {
	.name = "tm",
	.doc = "pair force s cos(3 pi r / (2 res)) (x_i - x_j) / r, Tartakovsky and Meakin 2005 (docs/model.md); s = pair_strength",
	.prepare = surface_pair_prepare,
	.force = surface_pair_force,
	.energy = surface_pair_energy,
	.dt_limit = surface_pair_dt_limit,
	.pair = tm_pair,
	.check = surface_pair_check,
	.lattice_gamma = surface_pair_lattice_gamma,
};
