/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The continuum reference's pieces that the table of theory.c prints its formulas with
   (theory_continuum.c); internal to the theory references. */
#ifndef MPF_THEORY_CONTINUUM_H
#define MPF_THEORY_CONTINUUM_H

#include "case.h"
#include "sim.h"
#include "status.h"

/* A sim with the case's kernel and model and no particles: the pair hooks and the
   kernel constants read only c and k (as surface_lattice_gamma). */
int theory_bare_sim(struct sim *s, const struct case_params *c, struct mpf_error *err);

/* The surface kernel W_s(r) of radius *(double *)ctx: theory_deficit_integral's w. */
double theory_ws_of(double r, void *ctx);

#endif
