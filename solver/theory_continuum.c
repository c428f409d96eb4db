/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The continuum reference of theory.h: the excess energy of a flat surface of a uniform
   half-plane, by quadrature (GSL QAG/QAGS; docs/theory.md). */
#include "theory.h"
#include "theory_continuum.h"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include <math.h>
#include <string.h>

#include "sim.h"
#include "surface.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

#define QUAD_LIMIT 1000

/* The nested quadrature of theory_deficit_integral: one workspace per level. */
struct deficit {
	double (*w)(double r, void *ctx);
	void *ctx;
	double h, epsrel, y;
	gsl_integration_workspace *wx, *wy, *ws;
	int status;
};

/* The inner levels of a nested quadrature are asked for a share of the outer tolerance,
   but no less than 1e-12 relative: below that GSL reports round-off (GSL_EROUND), and the
   value it returns is then at round-off, which is accepted. */
static double inner_tol(double epsrel, double share)
{
	return fmax(share * epsrel, 1e-12);
}

static double radial_integrand(double r, void *p)
{
	struct deficit *d = p;
	return 2.0 * M_PI * r * d->w(r, d->ctx);
}

static double x_integrand(double x, void *p)
{
	struct deficit *d = p;
	return d->w(sqrt(x * x + d->y * d->y), d->ctx);
}

/* int_{-X}^{X} w(sqrt(x^2 + y^2)) dx over the chord at height y, X = sqrt(h^2 - y^2) */
static double chord_integrand(double y, void *p)
{
	struct deficit *d = p;
	double X = sqrt(fmax(d->h * d->h - y * y, 0.0)), v = 0.0, e;
	if (X <= 0.0)
		return 0.0;
	d->y = y;
	gsl_function F = { x_integrand, d };
	int st = gsl_integration_qag(&F, 0.0, X, 0.0, inner_tol(d->epsrel, 1e-3), QUAD_LIMIT, GSL_INTEG_GAUSS21, d->wx,
				     &v, &e);
	if (st && st != GSL_EROUND)
		d->status = st;
	return 2.0 * v;
}

/* T(z) = int_z^h chord(y) dy: the kernel's weight beyond a surface at distance z */
static double beyond(struct deficit *d, double z)
{
	double v = 0.0, e;
	gsl_function F = { chord_integrand, d };
	int st = gsl_integration_qags(&F, z, d->h, 0.0, inner_tol(d->epsrel, 1e-2), QUAD_LIMIT, d->wy, &v, &e);
	if (st && st != GSL_EROUND)
		d->status = st;
	return v;
}

struct deficit_outer {
	struct deficit *d;
	double A;
};

static double deficit_integrand(double s, void *p)
{
	struct deficit_outer *o = p;
	double t = beyond(o->d, s * o->d->h) / o->A;
	return t * t;
}

int theory_deficit_integral(double (*w)(double r, void *ctx), void *ctx, double h, double epsrel, double *I, double *A,
			    double *abserr, struct mpf_error *err)
{
	if (!(h > 0.0) || !(epsrel > 0.0))
		return mpf_fail(err, MPF_EINPUT, "theory: deficit integral needs h > 0 and epsrel > 0");
	struct deficit d = { w, ctx, h, epsrel, 0.0, NULL, NULL, NULL, 0 };
	d.wx = gsl_integration_workspace_alloc(QUAD_LIMIT);
	d.wy = gsl_integration_workspace_alloc(QUAD_LIMIT);
	d.ws = gsl_integration_workspace_alloc(QUAD_LIMIT);
	if (!d.wx || !d.wy || !d.ws) {
		gsl_integration_workspace_free(d.wx);
		gsl_integration_workspace_free(d.wy);
		gsl_integration_workspace_free(d.ws);
		return mpf_fail(err, MPF_ENOMEM, "theory: out of memory");
	}
	gsl_error_handler_t *prev = gsl_set_error_handler_off();
	double a = 0.0, ae, v = 0.0, e = 0.0;
	gsl_function R = { radial_integrand, &d };
	int st = gsl_integration_qag(&R, 0.0, h, 0.0, inner_tol(epsrel, 1e-3), QUAD_LIMIT, GSL_INTEG_GAUSS21, d.ws, &a,
				     &ae);
	if (!st && a > 0.0) {
		struct deficit_outer o = { &d, a };
		gsl_function F = { deficit_integrand, &o };
		st = gsl_integration_qag(&F, 0.0, 1.0, 0.0, epsrel, QUAD_LIMIT, GSL_INTEG_GAUSS41, d.ws, &v, &e);
	}
	gsl_set_error_handler(prev);
	gsl_integration_workspace_free(d.wx);
	gsl_integration_workspace_free(d.wy);
	gsl_integration_workspace_free(d.ws);
	if (st || d.status || !(a > 0.0))
		return mpf_fail(err, MPF_ENOCONV, "theory: deficit quadrature failed (%s)",
				gsl_strerror(st         ? st
					     : d.status ? d.status
							: GSL_EDOM));
	*I = v;
	if (A)
		*A = a;
	if (abserr)
		*abserr = e;
	return MPF_OK;
}

/* A sim with the case's kernel and model and no particles: the pair hooks and the
   kernel constants read only c and k (as surface_lattice_gamma). */
int theory_bare_sim(struct sim *s, const struct case_params *c, struct mpf_error *err)
{
	memset(s, 0, sizeof *s);
	s->c = *c;
	kernel_init(&s->k, c->l0, c->re, c->res, c->mass / pow(c->l0, MPF_DIM),
		    c->normalisation ? KERNEL_NORM_N0 : KERNEL_NORM_M0, c->ns0_self);
	s->st = surface_model_find(c->surface_model);
	if (!s->st)
		return mpf_fail(err, MPF_EINPUT, "key 'surface_model': unknown model '%s'", c->surface_model);
	return MPF_OK;
}

double theory_ws_of(double r, void *ctx)
{
	return kernel_ws(r, *(double *)ctx);
}

struct pair_moment {
	const struct sim *s;
};

static double pair_moment_integrand(double r, void *p)
{
	const struct sim *s = ((struct pair_moment *)p)->s;
	double U = 0.0;
	s->st->pair(s, r, NULL, &U);
	return r * r * U;
}

int theory_continuum(const struct case_params *c, double epsrel, double *sigma, double *abserr, struct mpf_error *err)
{
	struct sim s;
	int st = theory_bare_sim(&s, c, err);
	if (st)
		return st;
	double l0 = s.k.l0, l2 = l0 * l0, res = s.k.res;
	if (strcmp(s.st->name, "manybody") == 0) {
		double I, A, e;
		st = theory_deficit_integral(theory_ws_of, &res, res, epsrel, &I, &A, &e, err);
		if (st)
			return st;
		double nc = A / l2, q = nc / (nc - 1.0 + (s.k.ns0_self ? 1.0 : 0.0));
		double pre = c->a * s.k.rho0 * res / (2.0 * l2) * q * q;
		*sigma = pre * I;
		if (abserr)
			*abserr = pre * e;
		return MPF_OK;
	}
	if (s.st->pair) {
		struct pair_moment m = { &s };
		gsl_function F = { pair_moment_integrand, &m };
		gsl_integration_workspace *w = gsl_integration_workspace_alloc(QUAD_LIMIT);
		if (!w)
			return mpf_fail(err, MPF_ENOMEM, "theory: out of memory");
		gsl_error_handler_t *prev = gsl_set_error_handler_off();
		double v = 0.0, e = 0.0;
		/* U is smooth on [0, res) for both pair models (a cubic, a sine): one panel */
		st = gsl_integration_qag(&F, 0.0, res, 0.0, epsrel, QUAD_LIMIT, GSL_INTEG_GAUSS41, w, &v, &e);
		gsl_set_error_handler(prev);
		gsl_integration_workspace_free(w);
		if (st)
			return mpf_fail(err, MPF_ENOCONV, "theory: pair quadrature failed (%s)", gsl_strerror(st));
		*sigma = -v / (l2 * l2);
		if (abserr)
			*abserr = e / (l2 * l2);
		return MPF_OK;
	}
	return mpf_fail(err, MPF_EINPUT, "theory: surface_model %s has no energy to take a continuum limit of",
			s.st->name);
}
