/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Particles as a struct of arrays (house rule 3). Fluid particles come first,
   [0, nf), wall particles after, [nf, n): the implicit solve works on the
   contiguous fluid block. */
#ifndef MPF_PARTICLES_H
#define MPF_PARTICLES_H

#include <stddef.h>

enum particle_type { PARTICLE_FLUID = 0, PARTICLE_WALL = 1 };

struct particles {
	size_t n, nf, cap;
	double *x, *y, *u, *v;
	int *type;
	/* fields of the current step, for every particle (fluid and wall) */
	double *nd;      /* number density n_i = sum_j W(r_ij) */
	double *eps;     /* volumetric strain (n_i - N0)/Cn, compression positive */
	double *div;     /* divergence of the solved velocity */
	double *p;       /* pressure of Eq. (6): kappa max(eps,0) - lambda div */
	double *rhos;    /* surface density rho_s of Eq. (8) */
	double *ps;      /* surface pressure P_s of Eq. (8) */
	double *es;      /* surface energy per particle, the summand of Eq. (10) */
	double *pm;      /* mechanical pressure: (m |u|^2 + half the pair virial) / (d V) */
	double *nx, *ny; /* csf: colour gradient n_i [1/m] (surface_csf.c) */
	double *curv;    /* csf: curvature kappa_i = -div(n / |n|) [1/m], 0 without a valid normal */
	int *surface;    /* 1 on free-surface fluid particles (rho_s threshold) */
	int *interior;   /* 1 on fluid particles farther than r_es from any surface particle */
};

int particles_alloc(struct particles *P, size_t cap);
void particles_free(struct particles *P);
/* Append one particle; fluid particles must all be added before walls. */
int particles_push(struct particles *P, double x, double y, double u, double v, int type);

#endif
