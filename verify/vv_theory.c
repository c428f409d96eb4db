/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The theory reference of the judge: the surface energy and stress the potential
   itself implies for a benchmark's case, by the solver's theory code (solver/theory.c,
   docs/theory.md), without dynamics. The gate holds the energy routes to it
   (vv_gate_theory, gate.ini [theory]). */
#include <math.h>
#include <omp.h>
#include <stdio.h>
#include <string.h>

#include "theory.h"
#include "vv.h"

int vv_theory_compute(const struct case_params *c, const char *source, int starts, struct vv_theory *t,
		      struct mpf_error *err)
{
	memset(t, 0, sizeof *t);
	t->energy = t->energy_se = t->stress = t->stress_se = t->frozen_energy = t->frozen_stress = NAN;
	t->continuum = t->energy_nu = t->energy_sd = t->stress_sd = NAN;
	if (starts < 2)
		return mpf_fail(err, MPF_EINPUT, "theory: at least 2 starts are needed for an error (%d given)",
				starts);
	struct theory_relax_opts o;
	theory_relax_defaults(&o, THEORY_RELAX_FREE);
	o.starts = starts;
	struct theory_face_result fr, f10;
	double cerr;
	/* one thread: the slabs are small, and the judge may share the machine with solver
	   runs, where OpenMP's barriers cost far more than they gain */
	int threads = omp_get_max_threads();
	omp_set_num_threads(1);
	int st = theory_relaxed(c, &o, &fr, err);
	if (!st)
		st = theory_frozen(c, THEORY_FACE_10, &f10, err);
	if (!st)
		st = theory_continuum(c, 1e-8, &t->continuum, &cerr, err);
	omp_set_num_threads(threads);
	if (st)
		return st;
	t->computed = 1;
	t->starts = fr.starts;
	t->energy = fr.gamma;
	t->energy_sd = fr.gamma_sd;
	t->energy_se = fr.gamma_sd / sqrt((double)fr.starts);
	t->energy_nu = fr.starts - 1;
	t->stress = fr.stress;
	t->stress_sd = fr.stress_sd;
	t->stress_se = fr.stress_sd / sqrt((double)fr.starts);
	t->frozen_energy = f10.gamma;
	t->frozen_stress = f10.stress;
	snprintf(t->source, sizeof t->source, "%.159s", source);
	snprintf(t->formula, sizeof t->formula,
		 "the reconstructed (10) face: min of E_s + E_P over every particle position, "
		 "(E - N e_bulk) / (2 L_x), mean of %d starts (the outer %d layers displaced by up to %g l0), "
		 "%d minimiser iterations in all (docs/theory.md)",
		 fr.starts, o.layers, o.jitter, fr.iterations);
	return MPF_OK;
}
