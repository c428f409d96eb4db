/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The diagnostics (diagnostics.c): the series' quantities, the output fields, the
   surface flags, the level difference and the pair virial. */
#ifndef MPF_DIAGNOSTICS_H
#define MPF_DIAGNOSTICS_H

#include <stddef.h>

struct sim;
struct particles;
struct nlist;

struct diag {
	double t, ekin, ep, es, eg, dissipated, px, py, lz;
	double rx, ry, rx_edge, ry_edge, xc, yc; /* ry like rx; pi (rx^2 + ry^2) / 4 is the area of a uniform disk */
	double vmax, dmin;                       /* largest fluid speed; smallest pair distance / l0 */
	double p_int, p_layer, p_all;            /* mean pressure: interior, near-surface layer, all fluid */
	double pm_int;                           /* mean mechanical (virial) pressure over the interior */
	long n_int, n_surf;
	double iters, resid;
	/* area-integrated pressure tensor, int p_ab dA = sum_i m u_a u_b + sum_{i<j} (x_i - x_j)_a f_ij,b,
	   f_ij the central pair force on i from j (surface, and the Eq. (6) pressure) */
	double pixx, piyy, pixy;
};
void sim_flags(struct sim *s); /* surface / interior flags */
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
