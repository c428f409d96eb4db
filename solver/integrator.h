/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Time integrators of docs/model.md ("one time step"), chosen by case key
   (integrator.c; the full-implicit step in integrator_full.c). */
#ifndef MPF_INTEGRATOR_H
#define MPF_INTEGRATOR_H

#include "status.h"

struct sim;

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

#endif
