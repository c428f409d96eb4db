/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "sim.h"

#include <math.h>
#include <omp.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "integrator.h"
#include "operators.h"
#include "precond.h"
#include "scene.h"
#include "surface.h"

static void pairs_free(struct pairs *op)
{
	free(op->start);
	free(op->j);
	free(op->cx);
	free(op->cy);
	free(op->ex);
	free(op->ey);
	free(op->q);
	memset(op, 0, sizeof *op);
}

void sim_free(struct sim *s)
{
	particles_free(&s->P);
	nlist_free(&s->nl);
	pairs_free(&s->op);
	free(s->fx);
	free(s->fy);
	free(s->lam);
	free(s->g);
	free(s->bj);
	free(s->vec);
	free(s->rhs);
	free(s->work);
	woodbury_free(s->pc);
	memset(s, 0, sizeof *s);
}

static int sim_alloc_work(struct sim *s)
{
	size_t n = s->P.n;
	s->fx = calloc(n, sizeof(double));
	s->fy = calloc(n, sizeof(double));
	s->lam = calloc(n, sizeof(double));
	s->g = calloc(n, sizeof(double));
	s->bj = calloc(3 * n, sizeof(double));
	s->vec = calloc(2 * n, sizeof(double));
	s->rhs = calloc(2 * n, sizeof(double));
	s->work = calloc(2 * n * 6, sizeof(double));
	s->op.start = calloc(n + 1, sizeof(size_t));
	return s->fx && s->fy && s->lam && s->g && s->bj && s->vec && s->rhs && s->work && s->op.start;
}

/* A particle outside the domain, or a non-finite coordinate, stops the run. */
static int sim_check_state(struct sim *s, struct mpf_error *err)
{
	const struct particles *P = &s->P;
	for (size_t i = 0; i < P->nf; i++) {
		if (!isfinite(P->x[i]) || !isfinite(P->y[i]) || !isfinite(P->u[i]) || !isfinite(P->v[i]))
			return mpf_fail(err, MPF_ENAN, "step %ld, t = %.6g: particle %zu has a non-finite %s", s->step,
					s->t, i, !isfinite(P->x[i]) || !isfinite(P->y[i]) ? "position" : "velocity");
		int outx = !s->pb.on && (P->x[i] < s->domain[0] || P->x[i] > s->domain[2]);
		if (outx || P->y[i] < s->domain[1] || P->y[i] > s->domain[3])
			return mpf_fail(
				err, MPF_EDOMAIN,
				"step %ld, t = %.6g: particle %zu left the domain [%g, %g] x [%g, %g] at (%g, %g)",
				s->step, s->t, i, s->domain[0], s->domain[2], s->domain[1], s->domain[3], P->x[i],
				P->y[i]);
	}
	return MPF_OK;
}

int sim_init(struct sim *s, const struct case_params *c, struct mpf_error *err)
{
	memset(s, 0, sizeof *s);
	s->c = *c;
	double rho0 = c->mass / pow(c->l0, MPF_DIM);
	kernel_init(&s->k, c->l0, c->re, c->res, rho0, c->normalisation ? KERNEL_NORM_N0 : KERNEL_NORM_M0, c->ns0_self);
	s->st = surface_model_find(c->surface_model);
	if (!s->st) {
		char names[256] = "";
		for (const struct surface_model *const *m = surface_model_list(); *m; m++) {
			strncat(names, " ", sizeof names - strlen(names) - 1);
			strncat(names, (*m)->name, sizeof names - strlen(names) - 1);
		}
		return mpf_fail(err, MPF_EINPUT, "key 'surface_model': unknown model '%s' (known:%s)", c->surface_model,
				names);
	}
	s->integ = integrator_get(c->integrator);
	if (!s->integ)
		return mpf_fail(err, MPF_EINPUT, "key 'integrator': unknown integrator");
	if (s->st->check) {
		int st = s->st->check(s, err);
		if (st)
			return st;
	}
	s->ls = c->linear_solver == LINSOLVE_CG ? &linsolve_cg : &linsolve_cr;
	s->lambda = c->lambda;
	/* the full-implicit step keeps one pair list through its Newton iterations and needs
	   a skin for that (integrator_full.c); one skin for both of its lists */
	s->skin = (c->integrator == INTEG_FULL_IMPLICIT ? fmax(c->skin, 0.5) : c->skin) * c->l0;
	if (particles_alloc(&s->P, 1024))
		return mpf_fail(err, MPF_ENOMEM, "out of memory");
	int st = scene_build(&s->P, c, err);
	if (st)
		return st;
	s->pb.on = c->periodic_x[1] > c->periodic_x[0];
	s->pb.x0 = c->periodic_x[0];
	s->pb.lx = c->periodic_x[1] - c->periodic_x[0];
	if (s->pb.on)
		for (size_t i = 0; i < s->P.n; i++)
			s->P.x[i] = s->pb.x0 + fmod(fmod(s->P.x[i] - s->pb.x0, s->pb.lx) + s->pb.lx, s->pb.lx);
	{
		/* default domain: the initial extent plus its own size on every side */
		double x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
		for (size_t i = 0; i < s->P.n; i++) {
			x0 = fmin(x0, s->P.x[i]);
			x1 = fmax(x1, s->P.x[i]);
			y0 = fmin(y0, s->P.y[i]);
			y1 = fmax(y1, s->P.y[i]);
		}
		double w = x1 - x0 + c->l0, h = y1 - y0 + c->l0;
		s->domain[0] = x0 - w;
		s->domain[1] = y0 - h;
		s->domain[2] = x1 + w;
		s->domain[3] = y1 + h;
	}
	s->factor = factor_resolve(c->factorisation, s->P.n, precond_have_openblas());
	s->precond = precond_resolve(c->preconditioner, s->P.nf, c->integrator == INTEG_FULL_IMPLICIT,
				     s->factor == FACTOR_SUPERNODAL);
	if (c->domain[2] > c->domain[0])
		memcpy(s->domain, c->domain, sizeof s->domain);
	if (!sim_alloc_work(s))
		return mpf_fail(err, MPF_ENOMEM, "out of memory");
	st = sim_check_state(s, err);
	if (st)
		return st;
	st = sim_refresh(s, err);
	if (st)
		return st;
	/* struct timing covers the steps: the initial list build is not a step's search
	   (counted, it made run.json's "fields" = neighbour - search negative in short runs) */
	memset(&s->tm, 0, sizeof s->tm);
	/* the pressure of the initial state, for output at t = 0 */
	ops_strain_pressure(s, s->P.p);
	ops_divergence(s, s->P.u, s->P.v, s->P.div);
	for (size_t k = 0; k < s->P.n; k++)
		s->P.p[k] -= c->lambda * s->P.div[k];
	return MPF_OK;
}

int sim_refresh(struct sim *s, struct mpf_error *err)
{
	double rc = fmax(s->k.re, s->k.res), t0 = omp_get_wtime();
	int st = nlist_refresh(&s->nl, &s->P, rc, s->skin, &s->pb, err);
	s->tm.search += omp_get_wtime() - t0;
	if (st)
		return st;
	ops_pairs(s);
	ops_density(s);
	ops_surface_density(s);
	return s->st->prepare(s);
}

int sim_step(struct sim *s, struct mpf_error *err)
{
	/* the settling phase of the static benchmarks: a drag that vanishes at rest, so
	   the equilibrium it leads to is that of the undamped model (t within half a step
	   of settle_until counts as reached, against round-off in t) */
	int settling = s->t < s->c.settle_until - 0.5 * s->c.dt;
	s->drag = settling ? s->c.settle_rate : 0.0;
	s->lambda = settling && s->c.settle_lambda > 0.0 ? s->c.settle_lambda : s->c.lambda;
	int st = s->integ->step(s, err);
	if (st)
		return st;
	return sim_check_state(s, err);
}

/* Move the fluid by dt u, wrap across the periodic boundary, check the state. */
int sim_move(struct sim *s, struct mpf_error *err)
{
	struct particles *P = &s->P;
	double dt = s->c.dt;
	for (size_t i = 0; i < P->nf; i++) {
		P->x[i] += dt * P->u[i];
		P->y[i] += dt * P->v[i];
		if (s->pb.on) {
			if (P->x[i] < s->pb.x0)
				P->x[i] += s->pb.lx;
			else if (P->x[i] >= s->pb.x0 + s->pb.lx)
				P->x[i] -= s->pb.lx;
		}
	}
	return sim_check_state(s, err);
}
