/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The periodic slabs of the theory references (theory_slab.c): built from the case,
   evaluated where their particles stand; theory_relax.c moves them. Internal to the
   theory references. A slab is periodic in x with two free faces. */
#ifndef MPF_THEORY_SLAB_H
#define MPF_THEORY_SLAB_H

#include <stddef.h>

#include "case.h"
#include "sim.h"
#include "status.h"
#include "theory.h"

/* A periodic slab of the case's model: cols sites across one period, rows layers, its
   faces (10) or (11) of the square lattice; the sim is to be freed (sim_free) also
   when this fails. */
int theory_slab_init(struct sim *s, const struct case_params *c, enum theory_face face, int cols, int rows,
		     struct mpf_error *err);

/* E_s + E_P at the current positions (after sim_refresh) */
double theory_slab_energy(struct sim *s);

/* int (p_yy - p_xx) dA at rest: the pair virial of the surface and strain forces */
double theory_slab_stress(struct sim *s);

/* The excess of an extensive X over the bulk, from two slabs of n1 < n2 particles and the
   same faces (the equimolar surface). */
double theory_excess(double x1, double x2, size_t n1, size_t n2);

/* rows and columns of a slab whose faces do not see each other and whose period the
   periodic neighbour search allows */
int theory_slab_rows(const struct case_params *c, enum theory_face face);
int theory_slab_cols(const struct case_params *c, enum theory_face face);

#endif
