/* SPDX-License-Identifier: GPL-3.0-or-later */
/* One simulation: parameters, particles, neighbour lists, the per-step pair
   coefficients of the pressure kernel, and the chosen models. */
#ifndef MPF_SIM_H
#define MPF_SIM_H

#include <stddef.h>

#include "case.h"
#include "kernel.h"
#include "linsolve.h"
#include "neighbour.h"
#include "particles.h"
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

/* Time integrators of docs/model.md ("one time step"), chosen by case key. */
struct integrator {
	const char *name;
	const char *doc;
	int (*step)(struct sim *s, struct mpf_error *err);
};

const struct integrator *integrator_get(int which);
int integrator_full_implicit_step(struct sim *s, struct mpf_error *err);
/* dF_c/dx . v at the current positions (F_c: surface plus strain force), analytic or
   (fd != 0) by central differences: the full-implicit step's Hessian product, for tests. */
int integrator_full_hessian(struct sim *s, const double *v, double *hv, int fd, struct mpf_error *err);

/* Pressure-kernel pairs (r < r_e) with the coefficients the operators need:
   c_ij = W'(r_ij) e_ij / Cn, e_ij, and q_ij = -W'(r_ij) / (r_ij Cn). */
struct pairs {
	size_t cap;
	size_t *start;
	int *j;
	double *cx, *cy, *ex, *ey, *q;
};

/* Wall seconds summed over the steps. neighbour, forces and solve partition a step;
   search is the neighbour-list part of neighbour, and assembly, analysis,
   factorisation and triangular (the preconditioner's) are parts of solve; the rest of
   solve is the Krylov iteration itself (operator products, Hessian products, dots). */
struct timing {
	double neighbour, forces, solve;
	double search, assembly, analysis, factorisation, triangular;
};

struct sim {
	struct case_params c;
	struct kernel k;
	struct particles P;
	struct periodic pb;
	double domain[4];
	struct nlist nl;           /* all pairs r < max(r_e, r_es) */
	struct pairs op;           /* pairs r < r_e */
	const struct surface_model *st;
	const struct integrator *integ;
	const struct linsolve_method *ls;
	double t, dissipated;
	long step;
	double skin;               /* Verlet skin of nl in use [m] (case key skin; full_implicit: >= 0.5 l0) */
	double drag;               /* settling drag rate of this step [1/s]: settle_rate while t < settle_until */
	double lambda;             /* bulk viscosity of this step: settle_lambda while settling, else lambda */
	/* work */
	double *fx, *fy;           /* explicit forces */
	double *lam;               /* bulk-viscous coefficient per particle (lambda, + kappa dt) */
	double *g;                 /* scratch per particle */
	double *bj;                /* inverse 2x2 diagonal blocks: 3 per particle */
	int precond;               /* the case's preconditioner with `auto` resolved */
	int factor;                /* the case's factorisation with `auto` resolved */
	struct woodbury *pc;       /* Woodbury preconditioner state (precond.c) */
	long pc_age;               /* steps since the preconditioner was factorised */
	double *vec, *rhs, *work;  /* linear-system vectors, length 2n */
	/* statistics of the last step */
	struct linsolve_result lres;
	long iters_total;
	long newton_total;    /* full_implicit: Newton steps over the run */
	double residual_max;  /* full_implicit: the largest end-of-step relative residual */
	struct timing tm;
};

/* Build from a parsed case: particles, kernels, models. */
int sim_init(struct sim *s, const struct case_params *c, struct mpf_error *err);
void sim_free(struct sim *s);

/* Neighbours, pair coefficients, n_i, eps_i, and the surface model's fields at the
   current positions: everything the forces need. */
int sim_refresh(struct sim *s, struct mpf_error *err);

/* Move the fluid by dt u (step 1 of docs/model.md), wrap periodically, check the state. */
int sim_move(struct sim *s, struct mpf_error *err);

/* One time step with the chosen integrator; checks NaN/Inf and the domain. */
int sim_step(struct sim *s, struct mpf_error *err);

/* The mass term of the implicit velocity system, m/dt plus the settling drag m c
   (an implicit force -c m u: (m/dt + c m) u_new = (m/dt) u* + F). */
static inline double sim_alpha(const struct sim *s)
{
	return s->k.m / s->c.dt + s->k.m * s->drag;
}

/* --- operators (operators.c); Cn is M0 or N0 by the normalisation [choice] --- */
void ops_pairs(struct sim *s);
void ops_density(struct sim *s);
/* rho_s,i = rho0 (self + sum_j Ws(r_ij)) / Ns0 over fluid and wall, Eq. (8) */
void ops_surface_density(struct sim *s);
/* The same for the n particles of a neighbour list with the kernel k, into rhos: also
   the judge's, on another code's particles (verify/vv_peer.c) */
void ops_surface_density_of(const struct nlist *nl, const struct kernel *k, size_t n, double *rhos);
/* div_k = (1/Cn) sum_j (u_j - u_k) . e_kj (-W'_kj), for all k (fluid and wall) */
void ops_divergence(const struct sim *s, const double *u, const double *v, double *div);
/* F_i += V sum_j (f_i + f_j) c_ij on fluid i: the force of a pressure field f */
void ops_pressure_force(const struct sim *s, const double *f, double *fx, double *fy);
/* F_i += shear-viscous force of the velocity (u, v) on fluid i */
void ops_viscous_force(const struct sim *s, const double *u, const double *v, double *fx, double *fy);
/* kappa pressure kappa max(eps, 0) (or kappa eps unclipped) into f */
void ops_strain_pressure(const struct sim *s, double *f);
/* E_P = (V kappa / 2) sum eps_+^2 */
double ops_strain_energy(const struct sim *s);
/* Implicit operator y = (m/dt) x + B^T Lambda B x + K_mu x on [u(n), v(n)] */
void ops_apply(void *sim, const double *x, double *y);
void ops_block_jacobi_setup(struct sim *s);
void ops_block_jacobi(void *sim, const double *r, double *z);
/* Dissipation rate 2D = sum_k V lambda div_k^2 + u . K_mu u at the current velocity */
double ops_dissipation_rate(struct sim *s);

/* --- diagnostics (diagnostics.c) --- */
struct diag {
	double t, ekin, ep, es, eg, dissipated, px, py, lz;
	double rx, ry, rx_edge, ry_edge, xc, yc;  /* ry like rx; pi (rx^2 + ry^2) / 4 is the area of a uniform disk */
	double vmax, dmin;            /* largest fluid speed; smallest pair distance / l0 */
	double p_int, p_layer, p_all; /* mean pressure: interior, near-surface layer, all fluid */
	double pm_int;                /* mean mechanical (virial) pressure over the interior */
	long n_int, n_surf;
	double iters, resid;
	/* area-integrated pressure tensor, int p_ab dA = sum_i m u_a u_b + sum_{i<j} (x_i - x_j)_a f_ij,b,
	   f_ij the central pair force on i from j (surface, and the Eq. (6) pressure) */
	double pixx, piyy, pixy;
};
void sim_flags(struct sim *s);   /* surface / interior flags */
/* The flags of P from its rho_s: surface on fluid with rho_s < thr, interior on fluid
   with no surface particle closer than res (nl: pairs r < res at least); sim_flags,
   and the judge on another code's particles (verify/vv_peer.c) */
void sim_flags_of(struct particles *P, const struct nlist *nl, double thr, double res);
/* The shape of n particles at (x, y): the centroid, the x and y radii 2 sqrt<(x - xc)^2>
   (R for a uniform disk) and the half extents; sim_diagnose's, and the judge's on
   another code's drop (verify/vv_peer.c) */
struct sim_shape {
	double xc, yc, rx, ry, rx_edge, ry_edge;
};
void sim_shape_of(const double *x, const double *y, size_t n, struct sim_shape *sh);
/* The per-particle output fields at the current state: the flags, e_s and p_mech;
   returns the surface energy and fills the pair virial v (xx, yy, xy). */
double sim_fields(struct sim *s, double v[3]);
void sim_diagnose(struct sim *s, struct diag *d);
/* The fluid level of the column x in [a0, a1) minus that of [b0, b1) (col = a0 a1 b0
   b1): each column's fluid area above y0 (l0^2 per particle, its lattice cell) over the
   column's width. Where both columns are full at y0 the difference does not depend on
   y0; for a capillary rise it is h1 - h2 up to the menisci's shapes. */
double sim_level_difference(const struct sim *s, const double col[4], double y0);
/* The pair virial part of int p_ab dA: xx, yy, xy; and, if pm != NULL, each particle's
   mechanical pressure (half of each of its pair terms, trace / d, plus m |u|^2 / d, over V). */
void sim_virial(const struct sim *s, double v[3], double *pm);

#endif
