/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The surface-tension models' interface and registry (surface.c), and the parts the
   central pair models share. */
#ifndef MPF_SURFACE_H
#define MPF_SURFACE_H

#include "case.h"
#include "status.h"

struct sim;

/* Surface-tension models behind one interface (house rule 4): a new model is one
   file plus one line in surface.c's registry. */
struct surface_model {
	const char *name;
	const char *doc;
	/* per-particle quantities at the current positions (e.g. rho_s, P_s) */
	int (*prepare)(struct sim *s);
	/* add the surface force on every fluid particle to fx, fy */
	void (*force)(struct sim *s, double *fx, double *fy);
	/* total surface energy; per-particle shares into e (length n) if e != NULL */
	double (*energy)(struct sim *s, double *e);
	/* largest stable explicit time step for this model, or INFINITY */
	double (*dt_limit)(const struct sim *s);
	/* Optional (NULL: none). Central pair models, F_i = sum_j T(r_ij) e_ij from a pair
	   potential U with U(res) = 0: T(r) = U'(r) (T < 0 repulsive), and dT/dr into *dTdr
	   and U(r) into *U where those are not NULL; 0 for r >= res. The full-implicit step
	   and the pair virial (sim_virial) use it; NULL for many-body, none and CSF. */
	double (*pair)(const struct sim *s, double r, double *dTdr, double *U);
	/* Optional: refuse, at setup, a case this model cannot run (error as value). */
	int (*check)(const struct sim *s, struct mpf_error *err);
	/* Optional: the sigma of a flat (10) face of the frozen square lattice at unit
	   strength (pair_strength or csf_sigma = 1), from lattice sums: the calibration's
	   first guess, strength = sigma / gamma_1 (mpf --lattice-gamma). */
	double (*lattice_gamma)(const struct sim *s);
};

const struct surface_model *surface_model_find(const char *name);
const struct surface_model *const *surface_model_list(void);

/* Shared parts of the central pair models (surface.c), through st->pair:
   F_i += sum_j T(r_ij) e_ij over fluid i (fluid and wall j); e_i = (1/2) sum_j U(r_ij)
   over every particle, so E = sum over pairs of U; the Gershgorin-type lattice bound
   dt < 2 sqrt(m / k), k = 2 sum_j max(|T'(r_0j)|, |T(r_0j)| / r_0j). */
void surface_pair_force(struct sim *s, double *fx, double *fy);
double surface_pair_energy(struct sim *s, double *e);
double surface_pair_dt_limit(const struct sim *s);
/* A pair model keeps no per-particle fields: P_s (written to the output) is zero. */
int surface_pair_prepare(struct sim *s);
/* A pair model needs pair_strength > 0 (the message names the model). */
int surface_pair_check(const struct sim *s, struct mpf_error *err);
/* Surface energy per unit length of a flat (10) face of the perfect square lattice at
   unit strength (the model's pair with pair_strength = 1): the bonds that straddle a cut,
   gamma_1 = -(1/(2 l0)) sum_{offsets (a, b) l0, b >= 1} b U(r_ab) (b of them per column),
   a cut making two faces. A study sets pair_strength = sigma / gamma_1. NAN for a model
   without a pair potential. */
double surface_pair_lattice_gamma(const struct sim *s);
/* The same from a case alone (kernel and model, no particles): for mpf --lattice-gamma. */
int surface_lattice_gamma(const struct case_params *c, double *gamma, struct mpf_error *err);

#endif
