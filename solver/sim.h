/* SPDX-License-Identifier: GPL-3.0-or-later */
/* One simulation: parameters, particles, neighbour lists, the per-step pair
   coefficients of the pressure kernel, and the chosen models; its setup, refresh and
   step. The models, integrators, operators and diagnostics that work on it have their
   own headers: surface.h, integrator.h, operators.h, diagnostics.h. */
#ifndef MPF_SIM_H
#define MPF_SIM_H

#include <stddef.h>

#include "case.h"
#include "kernel.h"
#include "linsolve.h"
#include "neighbour.h"
#include "particles.h"
#include "status.h"

struct surface_model;
struct integrator;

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
	struct nlist nl; /* all pairs r < max(r_e, r_es) */
	struct pairs op; /* pairs r < r_e */
	const struct surface_model *st;
	const struct integrator *integ;
	const struct linsolve_method *ls;
	double t, dissipated;
	long step;
	double skin;   /* Verlet skin of nl in use [m] (case key skin; full_implicit: >= 0.5 l0) */
	double drag;   /* settling drag rate of this step [1/s]: settle_rate while t < settle_until */
	double lambda; /* bulk viscosity of this step: settle_lambda while settling, else lambda */
	/* work */
	double *fx, *fy;          /* explicit forces */
	double *lam;              /* bulk-viscous coefficient per particle (lambda, + kappa dt) */
	double *g;                /* scratch per particle */
	double *bj;               /* inverse 2x2 diagonal blocks: 3 per particle */
	int precond;              /* the case's preconditioner with `auto` resolved */
	int factor;               /* the case's factorisation with `auto` resolved */
	struct woodbury *pc;      /* Woodbury preconditioner state (precond.c) */
	long pc_age;              /* steps since the preconditioner was factorised */
	double *vec, *rhs, *work; /* linear-system vectors, length 2n */
	/* statistics of the last step */
	struct linsolve_result lres;
	long iters_total;
	long newton_total;   /* full_implicit: Newton steps over the run */
	double residual_max; /* full_implicit: the largest end-of-step relative residual */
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

#endif
