/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The relaxed faces of theory.h: a slab's particles (or its layers) moved to a local
   minimum of E_s + E_P by GSL's BFGS minimiser, from the lattice (LAYERS) or from faces
   displaced at random (FREE: the face reconstructs). */
#include "theory.h"
#include "theory_slab.h"

#include <gsl/gsl_blas.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_multimin.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "operators.h"
#include "scene.h"
#include "sim.h"
#include "surface.h"

/* iterations per block of the relaxation's energy test */
#define THEORY_STALL_BLOCK 100

void theory_relax_defaults(struct theory_relax_opts *o, enum theory_relax_mode mode)
{
	memset(o, 0, sizeof *o);
	o->mode = mode;
	o->rows_extra = 6;
	o->starts = 2;
	o->layers = 4;
	o->jitter = 0.05;
	o->seed = 1;
	o->gtol = 1e-9;
	o->etol = 1e-9;
	o->max_iterations = 50000;
}

/* Displace the particles of the outer `layers` rows of each face of a (10) slab by up to
   jitter l0 per axis, keyed by the site as counted from its face (face, row from the
   face, column), so that a face starts alike whatever the slab's thickness; the bulk
   stays on the lattice. */
static int slab_perturb_faces(struct sim *s, double jitter, int layers, long seed, struct mpf_error *err)
{
	struct particles *P = &s->P;
	double l0 = s->k.l0, ymax = -INFINITY;
	int cols = (int)lround(s->pb.lx / l0);
	for (size_t i = 0; i < P->nf; i++)
		ymax = fmax(ymax, P->y[i]);
	for (size_t i = 0; i < P->nf; i++) {
		long top = lround((ymax - P->y[i]) / l0), bot = lround(P->y[i] / l0);
		int side = top < bot;
		long k = side ? top : bot;
		if (k >= layers)
			continue;
		long col = ((lround(P->x[i] / l0) % cols) + cols) % cols;
		size_t site = ((size_t)side * (size_t)layers + (size_t)k) * (size_t)cols + (size_t)col;
		P->x[i] += jitter * l0 * scene_uniform(seed, 2, 2 * site);
		P->y[i] += jitter * l0 * scene_uniform(seed, 2, 2 * site + 1);
	}
	return sim_refresh(s, err);
}

/* -d(E_s + E_P)/dx into fx, fy: the surface force and the strain pressure's force */
static void slab_force(struct sim *s, double *fx, double *fy)
{
	size_t n = s->P.n;
	memset(fx, 0, n * sizeof *fx);
	memset(fy, 0, n * sizeof *fy);
	s->st->force(s, fx, fy);
	ops_strain_pressure(s, s->P.p);
	ops_pressure_force(s, s->P.p, fx, fy);
}

/* The minimiser's view of a slab. Free: the variables are every fluid particle's x and y;
   layers: one (x, y) shift per layer of sites, every particle of a layer moving with it,
   which keeps the face's period of one site (a relaxed face without reconstruction). In
   units of l0; the energy in units of its value at the start. */
struct relax {
	struct sim *s;
	double l0, escale;
	int layers; /* 1: layer shifts; 0: free */
	int nlay;
	int *lay;        /* layer of each particle */
	double *x0, *y0; /* positions at the start */
	struct mpf_error *err;
	int status;
};

static void relax_set(struct relax *r, const gsl_vector *v)
{
	struct sim *s = r->s;
	for (size_t i = 0; i < s->P.nf; i++) {
		size_t q = r->layers ? (size_t)r->lay[i] : i;
		double x = r->x0[i] + r->l0 * gsl_vector_get(v, 2 * q);
		s->P.x[i] = s->pb.x0 + fmod(fmod(x - s->pb.x0, s->pb.lx) + s->pb.lx, s->pb.lx);
		s->P.y[i] = r->y0[i] + r->l0 * gsl_vector_get(v, 2 * q + 1);
	}
	int st = sim_refresh(s, r->err);
	if (st && !r->status)
		r->status = st;
}

static double relax_f(const gsl_vector *v, void *p)
{
	struct relax *r = p;
	relax_set(r, v);
	return r->status ? GSL_NAN : theory_slab_energy(r->s) / r->escale;
}

/* dE/dv: minus the force on each particle, summed over a layer in the layer mode */
static void relax_df(const gsl_vector *v, void *p, gsl_vector *g)
{
	struct relax *r = p;
	relax_set(r, v);
	struct sim *s = r->s;
	slab_force(s, s->fx, s->fy);
	double k = r->l0 / r->escale;
	gsl_vector_set_zero(g);
	for (size_t i = 0; i < s->P.nf; i++) {
		size_t q = r->layers ? (size_t)r->lay[i] : i;
		*gsl_vector_ptr(g, 2 * q) -= k * s->fx[i];
		*gsl_vector_ptr(g, 2 * q + 1) -= k * s->fy[i];
	}
}

static void relax_fdf(const gsl_vector *v, void *p, double *f, gsl_vector *g)
{
	struct relax *r = p;
	relax_df(v, p, g); /* refreshes the fields at v */
	*f = r->status ? GSL_NAN : theory_slab_energy(r->s) / r->escale;
}

/* Minimise E_s + E_P over the fluid positions of s from where they are (free) or over
   its layers' shifts (layers; a (10) slab: layer k at y = k l0). */
static int relax_run(struct sim *s, const struct theory_relax_opts *o, int *iters, double *gnorm, struct mpf_error *err)
{
	size_t nf = s->P.nf;
	struct relax r = { s, s->k.l0, 1.0, o->mode == THEORY_RELAX_LAYERS, 0, NULL, NULL, NULL, err, 0 };
	r.escale = fmax(fabs(theory_slab_energy(s)), 1e-300);
	r.lay = malloc(nf * sizeof *r.lay);
	r.x0 = malloc(nf * sizeof *r.x0);
	r.y0 = malloc(nf * sizeof *r.y0);
	if (!r.lay || !r.x0 || !r.y0) {
		free(r.lay);
		free(r.x0);
		free(r.y0);
		return mpf_fail(err, MPF_ENOMEM, "theory: out of memory");
	}
	for (size_t i = 0; i < nf; i++) {
		r.x0[i] = s->P.x[i];
		r.y0[i] = s->P.y[i];
		r.lay[i] = (int)lround(s->P.y[i] / r.l0);
		if (r.lay[i] + 1 > r.nlay)
			r.nlay = r.lay[i] + 1;
	}
	size_t n = 2 * (r.layers ? (size_t)r.nlay : nf);
	gsl_vector *x = gsl_vector_calloc(n);
	gsl_multimin_fdfminimizer *m = gsl_multimin_fdfminimizer_alloc(gsl_multimin_fdfminimizer_vector_bfgs2, n);
	if (!x || !m) {
		gsl_vector_free(x);
		gsl_multimin_fdfminimizer_free(m);
		free(r.lay);
		free(r.x0);
		free(r.y0);
		return mpf_fail(err, MPF_ENOMEM, "theory: out of memory");
	}
	gsl_multimin_function_fdf F = { relax_f, relax_df, relax_fdf, n, &r };
	gsl_error_handler_t *prev = gsl_set_error_handler_off();
	gsl_multimin_fdfminimizer_set(m, &F, x, 1e-2, 0.1);
	double g0 = gsl_blas_dnrm2(m->gradient), fmark = m->f;
	int it = 0, st = GSL_CONTINUE;
	while (st == GSL_CONTINUE && it < o->max_iterations && !r.status) {
		it++;
		st = gsl_multimin_fdfminimizer_iterate(m);
		if (st)
			break;
		st = gsl_multimin_test_gradient(m->gradient, o->gtol * g0);
		/* the soft modes of the lattice (a row pairing changes the energy at fourth order
		   only) bring the gradient down slowly while the energy has settled: stop when a
		   block of iterations lowers the energy by less than etol of its value */
		if (st == GSL_CONTINUE && it % THEORY_STALL_BLOCK == 0) {
			if (fmark - m->f <= o->etol * fabs(m->f))
				st = GSL_SUCCESS;
			fmark = m->f;
		}
	}
	double gn = gsl_blas_dnrm2(m->gradient) / (g0 > 0 ? g0 : 1.0);
	/* leave the particles at the best point found */
	relax_set(&r, m->x);
	gsl_set_error_handler(prev);
	gsl_multimin_fdfminimizer_free(m);
	gsl_vector_free(x);
	free(r.lay);
	free(r.x0);
	free(r.y0);
	*iters = it;
	*gnorm = gn;
	if (r.status)
		return r.status;
	/* ENOPROG: the line search finds no lower energy along its direction, at the
	   round-off of the energy: a minimum as far as the energy can tell */
	if (st == GSL_CONTINUE)
		return mpf_fail(err, MPF_ENOCONV,
				"theory: relaxation not converged in %d iterations (gradient %.3g of its start)", it,
				gn);
	if (st && st != GSL_ENOPROG)
		return mpf_fail(err, MPF_ENOCONV,
				"theory: relaxation stopped after %d iterations (%s), gradient %.3g of its start", it,
				gsl_strerror(st), gn);
	return MPF_OK;
}

/* One relaxed slab: its energy, strain energy and int (p_yy - p_xx) dA at the minimum */
static int relax_slab(const struct case_params *c, const struct theory_relax_opts *o, int cols, int rows, long seed,
		      double out[3], struct theory_face_result *r, size_t *n, struct mpf_error *err)
{
	struct sim s;
	int it = 0, st = theory_slab_init(&s, c, THEORY_FACE_10, cols, rows, err);
	double gn = 0.0;
	if (!st && o->mode == THEORY_RELAX_FREE)
		st = slab_perturb_faces(&s, o->jitter, o->layers, seed, err);
	if (!st)
		st = relax_run(&s, o, &it, &gn, err);
	if (!st) {
		out[0] = theory_slab_energy(&s);
		out[1] = ops_strain_energy(&s);
		out[2] = theory_slab_stress(&s);
		*n = s.P.nf;
		r->lx = s.pb.lx;
		r->iterations += it;
		r->gnorm = fmax(r->gnorm, gn);
	}
	sim_free(&s);
	return st;
}

int theory_relaxed(const struct case_params *c, const struct theory_relax_opts *o, struct theory_face_result *r,
		   struct mpf_error *err)
{
	memset(r, 0, sizeof *r);
	int free_mode = o->mode == THEORY_RELAX_FREE;
	int cols = o->cols > 0 ? o->cols : (free_mode ? 2 : 1) * theory_slab_cols(c, THEORY_FACE_10);
	int rows = o->rows > 0 ? o->rows : theory_slab_rows(c, THEORY_FACE_10);
	double v[2][3];
	if (!free_mode) {
		for (int k = 0; k < 2; k++) {
			int st = relax_slab(c, o, cols, rows + k * o->rows_extra, o->seed, v[k], r, &r->n[k], err);
			if (st)
				return st;
		}
		r->gamma = theory_excess(v[0][0], v[1][0], r->n[0], r->n[1]) / (2.0 * r->lx);
		r->ep = theory_excess(v[0][1], v[1][1], r->n[0], r->n[1]) / (2.0 * r->lx);
		r->stress = theory_excess(v[0][2], v[1][2], r->n[0], r->n[1]) / (2.0 * r->lx);
		return MPF_OK;
	}
	/* FREE: one slab per start, its bulk taken as the perfect lattice's (the start's
	   defects and strains in the bulk are part of what relaxes) */
	struct theory_face_result fz;
	int st = theory_frozen(c, THEORY_FACE_10, &fz, err);
	if (st)
		return st;
	int K = o->starts > 0 ? o->starts : 1;
	double sg = 0.0, sg2 = 0.0, ss = 0.0, ss2 = 0.0, sp = 0.0;
	for (int k = 0; k < K; k++) {
		st = relax_slab(c, o, cols, rows, o->seed + k, v[0], r, &r->n[0], err);
		if (st)
			return st;
		double N = (double)r->n[0], L = 2.0 * r->lx;
		double g = (v[0][0] - N * fz.bulk_e) / L, t = (v[0][2] - N * fz.bulk_t) / L;
		sg += g;
		sg2 += g * g;
		ss += t;
		ss2 += t * t;
		sp += v[0][1] / L;
	}
	r->starts = K;
	r->gamma = sg / K;
	r->stress = ss / K;
	r->ep = sp / K;
	r->gamma_sd = K > 1 ? sqrt(fmax(sg2 - K * r->gamma * r->gamma, 0.0) / (K - 1)) : 0.0;
	r->stress_sd = K > 1 ? sqrt(fmax(ss2 - K * r->stress * r->stress, 0.0) / (K - 1)) : 0.0;
	return MPF_OK;
}
