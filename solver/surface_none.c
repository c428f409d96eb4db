/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The null surface-tension model: no force, no energy. */
#include <math.h>
#include <string.h>

#include "sim.h"
#include "surface.h"

static int none_prepare(struct sim *s)
{
	memset(s->P.ps, 0, s->P.n * sizeof *s->P.ps);
	return MPF_OK;
}

static void none_force(struct sim *s, double *fx, double *fy)
{
	(void)s;
	(void)fx;
	(void)fy;
}

static double none_energy(struct sim *s, double *e)
{
	if (e)
		memset(e, 0, s->P.n * sizeof *e);
	return 0.0;
}

static double none_dt_limit(const struct sim *s)
{
	(void)s;
	return INFINITY;
}

const struct surface_model surface_none = {
	.name = "none",
	.doc = "no surface tension",
	.prepare = none_prepare,
	.force = none_force,
	.energy = none_energy,
	.dt_limit = none_dt_limit,
};
