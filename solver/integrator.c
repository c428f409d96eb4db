/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Time integrators (docs/model.md, "one time step" and "Time integration [choice]").
   symplectic:      potentials explicit at the moved positions, dissipation implicit.
   implicit_strain: as symplectic, with the strain linearised at the new positions,
                    eps(x + dt u) ~ eps(x) - dt div(u), so kappa dt joins lambda in the
                    matrix where the strain term is active (Gauss-Newton); still SPD.
   full_implicit:   backward Euler with the potentials' full Hessians (integrator_full.c). */
#include <math.h>
#include <omp.h>
#include <string.h>

#include "integrator.h"
#include "operators.h"
#include "precond.h"
#include "sim.h"
#include "surface.h"

static int step_semi_implicit(struct sim *s, int implicit_strain, struct mpf_error *err)
{
	struct particles *P = &s->P;
	size_t n = P->n, nf = P->nf;
	double dt = s->c.dt, m = s->k.m, alpha = m / dt, kappa = s->c.kappa, alpha_eff = sim_alpha(s);
	double t0 = omp_get_wtime();

	/* 1-2: move, neighbours, densities and surface fields at the new positions */
	int st = sim_move(s, err);
	if (!st)
		st = sim_refresh(s, err);
	if (st)
		return st;
	double t1 = omp_get_wtime();

	/* 3: explicit forces: surface tension, the kappa pressure, gravity */
	memset(s->fx, 0, n * sizeof *s->fx);
	memset(s->fy, 0, n * sizeof *s->fy);
	s->st->force(s, s->fx, s->fy);
	ops_strain_pressure(s, P->p);
	ops_pressure_force(s, P->p, s->fx, s->fy);
	double gx = m * s->c.gravity[0], gy = m * s->c.gravity[1];
	/* rhs = (m/dt) u*, with u* = u + dt F / m; u* (damped by the settling drag, if
	   any) is also the warm start */
	for (size_t i = 0; i < nf; i++) {
		s->rhs[i] = alpha * P->u[i] + s->fx[i] + gx;
		s->rhs[n + i] = alpha * P->v[i] + s->fy[i] + gy;
		s->vec[i] = s->rhs[i] / alpha_eff;
		s->vec[n + i] = s->rhs[n + i] / alpha_eff;
	}
	for (size_t i = nf; i < n; i++)
		s->rhs[i] = s->rhs[n + i] = s->vec[i] = s->vec[n + i] = 0.0;
	for (size_t k = 0; k < n; k++) {
		int active = !s->c.strain_clip || P->eps[k] > 0.0;
		s->lam[k] = s->lambda + (implicit_strain && active ? kappa * dt : 0.0);
	}
	double t2 = omp_get_wtime();

	/* 4: the implicit dissipative step, an SPD system over the fluid velocities */
	struct linop A = { 2 * n, ops_apply, NULL, s, 0.0 };
	if (s->precond == PRECOND_BLOCK_JACOBI) {
		ops_block_jacobi_setup(s);
		A.precond = ops_block_jacobi;
	} else if (s->precond == PRECOND_WOODBURY || s->precond == PRECOND_WOODBURY_AMG) {
		/* an older factor is still an SPD preconditioner (of an older A0); refactor
		   when the last solve needed more than refactor_iterations. Not a saving:
		   measured (the paper's drop, 300 steps, one thread, 3 rounds
		   interleaved; refactor_iterations = 0 / 3 / 6 / 12): every second step reuses
		   the factor and its CR then takes about 234 iterations instead of 2 (mean
		   117.9 a step), 7.4 against 31.4 to 32.1 us per particle-step. The likely
		   cause: the stiff part is large against alpha (the diagonal of C C^T is 670
		   times alpha on this drop), so even a small relative change of it is large
		   against alpha in the soft modes, where A0 is about alpha. Hence the
		   default 0, a fresh factor every step. */
		if (!s->pc || s->lres.iterations > s->c.refactor_iterations || s->c.refactor_iterations == 0) {
			st = woodbury_setup(s, err);
			if (st)
				return st;
		}
		A.precond = woodbury_apply;
	}
	st = s->ls->solve(&A, s->rhs, s->vec, s->c.tolerance, s->c.max_iterations, s->work, &s->lres);
	s->iters_total += s->lres.iterations;
	if (st)
		return mpf_fail(
			err, MPF_ENOCONV,
			"step %ld, t = %.6g: %s did not reach the relative residual %g in %d iterations (reached %.3g)",
			s->step + 1, s->t + dt, s->ls->name, s->c.tolerance, s->lres.iterations, s->lres.residual);
	for (size_t i = 0; i < nf; i++) {
		P->u[i] = s->vec[i];
		P->v[i] = s->vec[n + i];
	}
	double t3 = omp_get_wtime();

	/* 5: the pressure of Eq. (6) as the forces saw it, and the dissipated energy */
	s->dissipated += dt * ops_dissipation_rate(s); /* also fills P->div */
	for (size_t k = 0; k < n; k++)
		P->p[k] -= s->lam[k] * P->div[k];
	s->t += dt;
	s->step++;
	double t4 = omp_get_wtime();
	s->tm.neighbour += t1 - t0;
	s->tm.forces += (t2 - t1) + (t4 - t3);
	s->tm.solve += t3 - t2;
	return MPF_OK;
}

static int step_symplectic(struct sim *s, struct mpf_error *err)
{
	return step_semi_implicit(s, 0, err);
}

static int step_implicit_strain(struct sim *s, struct mpf_error *err)
{
	return step_semi_implicit(s, 1, err);
}


static const struct integrator integrators[] = {
	{ "symplectic", "potentials explicit, dissipation implicit (SPD)", step_symplectic },
	{ "implicit_strain", "strain linearised at the new positions, Gauss-Newton (SPD)", step_implicit_strain },
	{ "full_implicit", "backward Euler with full Hessians (symmetric indefinite, CR)",
	  integrator_full_implicit_step },
};

const struct integrator *integrator_get(int which)
{
	if (which < 0 || which >= (int)(sizeof integrators / sizeof integrators[0]))
		return NULL;
	return &integrators[which];
}
