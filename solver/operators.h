/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The operators (operators.c): pair coefficients, densities, divergence, forces, the
   implicit operator and its preconditioner. Cn is M0 or N0 by the normalisation [choice]. */
#ifndef MPF_OPERATORS_H
#define MPF_OPERATORS_H

#include <stddef.h>

struct sim;
struct nlist;
struct kernel;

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

#endif
