/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The sigma a surface-tension model implies by its formulas alone, without dynamics:
   the theory reference of the suite (docs/theory.md). Three references per model, all
   computed through the solver's own kernels and models (kernel.h, the registry's
   energy and force hooks, ops_*, sim_virial), never through copies of their formulas:
     continuum  the excess energy of a flat surface of a uniform half-plane, by
                quadrature (GSL QAG/QAGS);
     frozen     the excess energy (and the virial stress) of a flat (10) or (11) face of
                the perfect square lattice, from a periodic slab's particles;
     relaxed    the same (10) slab with the particles moved to a local minimum of the
                model's energy plus the fluid's own strain energy, E_s + E_P (GSL
                multimin): its excess energy and its virial surface stress, for the face
                relaxed layer by layer and for the face left free to reconstruct.
   Excess quantities per unit length of face, in N/m (energy per area in 2D). A slab is
   periodic in x with two free faces; excesses are over its bulk (the equimolar surface). */
#ifndef MPF_THEORY_H
#define MPF_THEORY_H

#include <stdio.h>

#include "case.h"
#include "status.h"

enum theory_face { THEORY_FACE_10 = 0, THEORY_FACE_11 = 1 };

#define THEORY_LAYERS 6

/* One face evaluated: surface energy gamma = E_excess / (2 L_x) and surface stress
   = (int p_yy - p_xx dA)_excess / (2 L_x), E = E_s + E_P, both over the slab's bulk. */
struct theory_face_result {
	double gamma, stress;
	double ep; /* E_P's share of gamma (the strain energy's excess / (2 L_x)) */
	/* frozen faces: the outer layers of a face, from the face inwards: mean rho_s / rho0
	   and mean surface-energy share per particle over the bulk's, e_k - e_bulk */
	int nlayers;
	double layer_rhos[THEORY_LAYERS], layer_de[THEORY_LAYERS];
	double row_spacing;         /* spacing of the sites along a layer: l0 (10), sqrt(2) l0 (11) */
	double lx;                  /* period of the slab [m] */
	size_t n[2];                /* particles of the two slabs whose difference gives the bulk */
	int iterations;             /* minimiser iterations (relaxed; summed over its slabs) */
	double gnorm;               /* largest final gradient norm, relative to the initial one */
	int starts;                 /* relaxed FREE: starts averaged */
	double gamma_sd, stress_sd; /* relaxed FREE: their standard deviations */
	double bulk_e, bulk_t;      /* frozen: the bulk's energy and int (p_yy - p_xx) dA per particle */
};

/* The relaxed face's two kinds. LAYERS: each layer of sites moves as one, the face keeps
   the lattice's period along it (relaxed, not reconstructed); from the perfect lattice,
   deterministic. FREE: every particle moves on its own, from the lattice with the outer
   `layers` rows of each face displaced at random by up to jitter l0 (the lattice's
   symmetry would otherwise hold the minimiser on it); the face reconstructs into one of
   many nearby minima, so `starts` seeds are relaxed and their mean and spread kept. */
enum theory_relax_mode { THEORY_RELAX_LAYERS = 0, THEORY_RELAX_FREE = 1 };

/* cols, rows: the slab in sites (0: the least the periodic neighbour search and the
   faces' separation allow; FREE: twice that many columns); rows_extra: LAYERS' second,
   thicker slab; gtol: stop at a gradient norm below gtol times the initial one; etol: or
   when 100 iterations lower the energy by less than etol of its value. */
struct theory_relax_opts {
	enum theory_relax_mode mode;
	int cols, rows, rows_extra;
	int starts, layers;
	double jitter;
	long seed;
	double gtol, etol;
	int max_iterations;
};

void theory_relax_defaults(struct theory_relax_opts *o, enum theory_relax_mode mode);

/* The deficit integral of a kernel w of radius h:
     I = int_0^1 (T(s h) / A)^2 ds,   T(z) = int_{y > z} w(|x|) dA,   A = int w(|x|) dA,
   T / A being the share of the kernel's weight beyond a flat surface at depth z, A by
   radial quadrature and T by nested quadrature in y and x. Relative accuracy epsrel;
   abserr: the quadrature's error estimate of I. */
int theory_deficit_integral(double (*w)(double r, void *ctx), void *ctx, double h, double epsrel, double *I, double *A,
			    double *abserr, struct mpf_error *err);

/* Continuum excess energy of a flat surface for the case's surface model. Many-body:
     sigma_c = (a rho0 r_es / (2 l0^2)) [n_c / (n_c - 1 + self)]^2 I,   n_c = A / l0^2,
   (a point at depth z has rho_s / rho0 = (n_c f - 1 + self) / (n_c - 1 + self), f = 1 - T / A:
   the continuum sum of Ws over the fluid less the own site's Ws(0) = 1). Pair models:
     sigma_c = -(1 / l0^4) int_0^res r^2 U(r) dr. */
int theory_continuum(const struct case_params *c, double epsrel, double *sigma, double *abserr, struct mpf_error *err);

/* The frozen face of the case's model (the perfect lattice, no relaxation): two slabs
   of the same faces whose difference is the bulk. */
int theory_frozen(const struct case_params *c, enum theory_face face, struct theory_face_result *r,
		  struct mpf_error *err);

/* The relaxed (10) face of the case's model (theory_relax_opts; LAYERS: two slabs, the
   excess over the relaxed bulk; FREE: one slab per start, its bulk taken as the frozen
   lattice's). Fails (MPF_ENOCONV) when the minimiser does not stop in max_iterations. */
int theory_relaxed(const struct case_params *c, const struct theory_relax_opts *o, struct theory_face_result *r,
		   struct mpf_error *err);

/* The frozen (10) face's virial stress (the excess int (p_yy - p_xx) dA / (2 L_x)) with
   the many-body pair force of Eq. (9) written (1/Ns0) (P_s,i + P_s,j) scale K(r_ij) e_ij:
   K = kernel_dws, scale = 1 is the adopted force (theory_frozen's stress); the readings
   table puts K = kernel_ws, scale = -1 m (the seed's Eq. (9) as printed, no gradient). */
int theory_frozen_stress_kernel(const struct case_params *c, double (*K)(double r, double res), double scale,
				double *stress, struct mpf_error *err);

/* The many-body model's references under each open reading of the seed, one row each;
   band (or NULL): the paper's band, whose members are marked. */
int theory_print_readings(FILE *f, const struct case_params *c, const double band[2], struct mpf_error *err);

/* The paper's band, [band] sigma_min and sigma_max of a file like reference/paper.ini. */
int theory_band_load(const char *path, double band[2], struct mpf_error *err);

/* mpf CASE --theory: the table of references (model, reference, value, formula) for the
   many-body, pairwise and tm models, or (csv) model,reference,sigma lines. A pair model
   gets the case's pair_strength when the case runs that model with one, else the
   strength that gives its frozen (10) face the many-body model's. */
int theory_print(FILE *f, const struct case_params *c, int csv, struct mpf_error *err);

#endif
