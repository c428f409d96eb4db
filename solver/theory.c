/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Theory references of a surface-tension model (theory.h, docs/theory.md): the table
   of every model's references, the readings of the seed, the paper's band. The
   references themselves: theory_continuum.c (quadrature), theory_slab.c (the frozen
   faces), theory_relax.c (the relaxed and reconstructed faces). */
#include "theory.h"
#include "theory_continuum.h"

#include <ini.h>
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

#include "sim.h"
#include "surface.h"

/* relative accuracy of the quadratures */
#define THEORY_EPSREL 1e-10

/* --- the table ------------------------------------------------------------------ */

/* The reading that Eq. (9) carries W_s where the gradient of E_s has W_s': the pair
   force (1/Ns0) (P_s,i + P_s,j) W_s(r_ij) l_u, attractive where P_s < 0 as the seed says
   it is. W_s has no unit where W_s' has 1/m, so the printed force is an energy, not a
   force: l_u = 1 m is the length a code in SI units supplies silently, and the sign is
   the one that makes it attract (W_s' < 0 < W_s). */
static int frozen_ws_reading(const struct case_params *c, double *stress, struct mpf_error *err)
{
	const double lu = 1.0; /* m */
	return theory_frozen_stress_kernel(c, kernel_ws, -lu, stress, err);
}

/* The case with its surface model set to `model`; a pair model gets the case's
   pair_strength when the case runs that model with one, and otherwise the strength that
   gives its frozen (10) face the sigma `target` (the suite's calibration rule:
   every model to the many-body model's sigma; strength = target / gamma_1). */
static int model_case(const struct case_params *c, const char *model, double target, struct case_params *d,
		      struct mpf_error *err)
{
	*d = *c;
	snprintf(d->surface_model, sizeof d->surface_model, "%s", model);
	const struct surface_model *m = surface_model_find(model);
	if (!m)
		return mpf_fail(err, MPF_EINPUT, "theory: no surface model '%s'", model);
	if (!m->pair)
		return MPF_OK;
	if (strcmp(c->surface_model, model) == 0 && c->pair_strength > 0.0)
		return MPF_OK;
	double g1;
	d->pair_strength = 1.0;
	int st = surface_lattice_gamma(d, &g1, err);
	if (st)
		return st;
	if (!(g1 > 0.0))
		return mpf_fail(err, MPF_EINPUT, "theory: %s has no positive flat-face energy (%g)", model, g1);
	d->pair_strength = target / g1;
	return MPF_OK;
}

struct theory_refs {
	double cont, cont_err;
	struct theory_face_result f10, f11, rel, rel_free;
	struct theory_relax_opts olay, ofree;
};

static int model_refs(const struct case_params *c, struct theory_refs *r, struct mpf_error *err)
{
	theory_relax_defaults(&r->olay, THEORY_RELAX_LAYERS);
	theory_relax_defaults(&r->ofree, THEORY_RELAX_FREE);
	int st = theory_continuum(c, THEORY_EPSREL, &r->cont, &r->cont_err, err);
	if (!st)
		st = theory_frozen(c, THEORY_FACE_10, &r->f10, err);
	if (!st)
		st = theory_frozen(c, THEORY_FACE_11, &r->f11, err);
	if (!st)
		st = theory_relaxed(c, &r->olay, &r->rel, err);
	if (!st)
		st = theory_relaxed(c, &r->ofree, &r->rel_free, err);
	return st;
}

/* Where the table goes: a row per reference with its formula, or (csv) model,
   reference, sigma only, for scripts. */
struct out {
	FILE *f;
	int csv;
};

static void emit(const struct out *o, const char *model, const char *ref, double v, const char *fmt, ...)
	__attribute__((format(printf, 5, 6)));

static void emit(const struct out *o, const char *model, const char *ref, double v, const char *fmt, ...)
{
	if (o->csv) {
		fprintf(o->f, "%s,%s,%.9g\n", model, ref, v);
		return;
	}
	char formula[2048];
	va_list ap;
	va_start(ap, fmt);
	vsnprintf(formula, sizeof formula, fmt, ap);
	va_end(ap);
	fprintf(o->f, "%-9s %-22s %11.6f  %s\n", model, ref, v, formula);
}

/* the layers' values of a frozen face, "v0, v1, ..." */
static const char *layers_text(char *buf, size_t len, const struct theory_face_result *r, int rhos)
{
	size_t at = 0;
	buf[0] = '\0';
	for (int k = 0; k < r->nlayers && at < len; k++)
		at += (size_t)snprintf(buf + at, len - at, "%s%.6g", k ? ", " : "",
				       rhos ? r->layer_rhos[k] : r->layer_de[k]);
	return buf;
}

static const char *const face_name[2] = { "(10)", "(11)" };

/* The many-body model's continuum and frozen faces, each with its formula in numbers */
static void print_manybody(const struct out *o, const struct case_params *c, const struct theory_refs *r)
{
	struct sim s;
	struct mpf_error e = { 0 };
	double I = NAN, A = NAN, res = c->res, l2 = c->l0 * c->l0;
	theory_bare_sim(&s, c, &e);
	theory_deficit_integral(theory_ws_of, &res, res, THEORY_EPSREL, &I, &A, NULL, &e);
	double nc = A / l2, self = c->ns0_self ? 1.0 : 0.0, rho0 = s.k.rho0;
	emit(o, "manybody", "continuum", r->cont,
	     "(a rho0 r_es / (2 l0^2)) [n_c / (n_c - 1 + %g)]^2 int_0^1 (1 - f(s))^2 ds = %.6g x (%.6g / %.6g)^2 x %.9g; "
	     "n_c = int W_s dA / l0^2 = pi r_es^2 / (3 l0^2); f(s): the share of W_s's weight inside the fluid at depth "
	     "s r_es; nested GSL QAG, outer error estimate %.2g",
	     self, c->a * rho0 * res / (2.0 * l2), nc, nc - 1.0 + self, I, r->cont_err);
	const struct theory_face_result *fr[2] = { &r->f10, &r->f11 };
	for (int k = 0; k < 2; k++) {
		char ref[32], lay[256];
		snprintf(ref, sizeof ref, "frozen %s energy", face_name[k]);
		emit(o, "manybody", ref, fr[k]->gamma,
		     "(a / (2 rho0 d)) sum_k (rho0 - rho_s,k)^2 + E_P / (2 L_x), d = %.6g l0 (sites along a layer); rho_s,k / rho0 "
		     "= %s (layers from the face; Ns0 = %.6g); E_P share %.3g",
		     fr[k]->row_spacing / c->l0, layers_text(lay, sizeof lay, fr[k], 1), s.k.Ns0, fr[k]->ep);
		snprintf(ref, sizeof ref, "frozen %s stress", face_name[k]);
		emit(o, "manybody", ref, fr[k]->stress,
		     "(int p_yy - p_xx dA) / (2 L_x): the pair virial of Eq. (9) and of the strain force, frozen slab");
	}
}

static void print_pair(const struct out *o, const struct case_params *c, const struct theory_refs *r)
{
	const char *m = c->surface_model;
	emit(o, m, "continuum", r->cont,
	     "-(1 / l0^4) int_0^res r^2 U(r) dr (the bonds a uniform half-plane misses), strength %.9g; GSL QAG error "
	     "estimate %.2g",
	     c->pair_strength, r->cont_err);
	const struct theory_face_result *fr[2] = { &r->f10, &r->f11 };
	for (int k = 0; k < 2; k++) {
		char ref[32], lay[256];
		snprintf(ref, sizeof ref, "frozen %s energy", face_name[k]);
		emit(o, m, ref, fr[k]->gamma,
		     "(1 / d) sum_k (e_k - e_bulk) + E_P / (2 L_x), e = (1/2) sum_j U(r_ij), d = %.6g l0; e_k - e_bulk = %s J/m "
		     "(layers from the face); E_P share %.3g",
		     fr[k]->row_spacing / c->l0, layers_text(lay, sizeof lay, fr[k], 0), fr[k]->ep);
		snprintf(ref, sizeof ref, "frozen %s stress", face_name[k]);
		emit(o, m, ref, fr[k]->stress,
		     "(int p_yy - p_xx dA) / (2 L_x), pair virial of the frozen slab, over its bulk");
	}
}

static void print_relaxed(const struct out *o, const char *m, const struct theory_refs *r, double l0)
{
	const struct theory_face_result *q = &r->rel;
	emit(o, m, "relaxed (10) energy", q->gamma,
	     "min of (E_s + E_P) over the layers' shifts (the face keeps its period l0), excess / (2 L_x); slabs of %zu and "
	     "%zu particles, L_x = %.4g; BFGS (GSL multimin), %d iterations, gradient down to %.2g; E_P share %.3g",
	     q->n[0], q->n[1], q->lx, q->iterations, q->gnorm, q->ep);
	emit(o, m, "relaxed (10) stress", q->stress,
	     "(int p_yy - p_xx dA) / (2 L_x) at that minimum (pair virial); stress - energy = %.6f",
	     q->stress - q->gamma);
	q = &r->rel_free;
	int cols = (int)lround(q->lx / l0);
	emit(o, m, "reconstructed energy", q->gamma,
	     "min of (E_s + E_P) over every position, (E - N e_bulk) / (2 L_x); mean of %d starts (sd %.2g), the outer %d "
	     "layers displaced by up to %g l0; slab of %zu particles, %d x %d l0; %d iterations in all; E_P share %.3g",
	     q->starts, q->gamma_sd, r->ofree.layers, r->ofree.jitter, q->n[0], cols, cols ? (int)(q->n[0] / cols) : 0,
	     q->iterations, q->ep);
	emit(o, m, "reconstructed stress", q->stress,
	     "(int p_yy - p_xx dA - N s_bulk) / (2 L_x) at those minima, mean (sd %.2g); stress - energy = %.6f",
	     q->stress_sd, q->stress - q->gamma);
}

int theory_print(FILE *f, const struct case_params *c, int csv, struct mpf_error *err)
{
	struct out o = { f, csv };
	struct case_params d;
	struct theory_refs mb;
	int st = model_case(c, "manybody", 0.0, &d, err);
	if (!st)
		st = model_refs(&d, &mb, err);
	if (st)
		return st;
	if (csv) {
		fprintf(f, "model,reference,sigma\n");
	} else {
		struct sim s;
		theory_bare_sim(&s, &d, err);
		fprintf(f,
			"# sigma from the models' formulas alone (docs/theory.md): excess energy and stress of a flat face, N/m\n"
			"# a = %g, rho0 = %g, l0 = %g, r_e = %g, r_es = %g, kappa = %g; ns0_self %s, ps_clip %s, strain_clip %s, "
			"normalisation %s\n",
			c->a, s.k.rho0, c->l0, c->re, c->res, c->kappa, c->ns0_self ? "yes" : "no",
			c->ps_clip ? "yes" : "no", c->strain_clip ? "yes" : "no", c->normalisation ? "N0" : "M0");
		fprintf(f, "%-9s %-22s %11s  %s\n", "model", "reference", "sigma", "formula");
	}
	print_manybody(&o, &d, &mb);
	print_relaxed(&o, "manybody", &mb, c->l0);
	const char *pairs[] = { "pairwise", "tm" };
	for (int k = 0; k < 2; k++) {
		struct theory_refs pr;
		st = model_case(c, pairs[k], mb.f10.gamma, &d, err);
		if (!st)
			st = model_refs(&d, &pr, err);
		if (st)
			return st;
		print_pair(&o, &d, &pr);
		print_relaxed(&o, pairs[k], &pr, c->l0);
	}
	return MPF_OK;
}

/* --- the readings of the seed that are still open ---------------------------------- */

enum reading_kind {
	READ_MODEL,    /* the solver's model under case keys: every reference computed */
	READ_NS0_EACH, /* N_s0 of each particle from its own initial state */
	READ_WS_EQ9,   /* W_s where Eq. (9) needs W_s': no energy, the frozen stress only */
	READ_FROZEN,   /* the solver's model, the continuum and frozen faces only */
};

struct reading {
	const char *name, *what;
	enum reading_kind kind;
	int ns0_self, ps_clip, strain_clip, normalisation, symbols_kept, volume;
	double a_scale; /* a -> a_scale a (0: 1) */
};

/* Each open reading as a change of the adopted one (docs/model.md lists the switches; reference/adopted.ini). */
static const struct reading readings[] = {
	{ "adopted",
	  "self term out of rho_s and N_s0, P_s as printed, N_s0 of the bulk lattice, W_s' in Eq. (9), "
	  "reading N (kappa = 10000), M0",
	  .kind = READ_MODEL, .strain_clip = 1 },
	{ "self", "self term W_s(0) = 1 in rho_s and N_s0", .kind = READ_MODEL, .ns0_self = 1, .strain_clip = 1 },
	{ "ps_clip", "P_s = 0 where rho_s >= rho0 (the later code's clip)", .kind = READ_MODEL, .ps_clip = 1,
	  .strain_clip = 1 },
	{ "self+clip", "both of the above", .kind = READ_MODEL, .ns0_self = 1, .ps_clip = 1, .strain_clip = 1 },
	{ "ns0_each", "N_s0 of each particle from its initial neighbourhood", .kind = READ_NS0_EACH },
	{ "ws_eq9", "W_s itself in Eq. (9), as printed (no energy; l_u = 1 m)", .kind = READ_WS_EQ9, .strain_clip = 1 },
	{ "reading_S", "symbols kept: kappa = 100 (the strain term only)", .kind = READ_MODEL, .strain_clip = 1,
	  .symbols_kept = 1 },
	{ "norm_N0", "operators normalised by N0 (the paper's literal w = W / N0)", .kind = READ_MODEL,
	  .strain_clip = 1, .normalisation = 1 },
	{ "strain_unclipped", "kappa eps unclipped: expansion costs strain energy", .kind = READ_MODEL },
	{ "self+S", "self term, and kappa = 100", .kind = READ_MODEL, .ns0_self = 1, .strain_clip = 1,
	  .symbols_kept = 1 },
	{ "self+clip+S", "self term, P_s <= 0, and kappa = 100", .kind = READ_MODEL, .ns0_self = 1, .ps_clip = 1,
	  .strain_clip = 1, .symbols_kept = 1 },
	/* at a l0^2 = 1e-6 against kappa = 10000 the surface force cannot move the particles
	   measurably, and the relaxation is not attempted */
	{ "volume", "E_s with the volume factor m / rho0 = l0^2 (a -> a l0^2)", .kind = READ_FROZEN, .strain_clip = 1,
	  .volume = 1 },
	/* not in the text (Eq. (9) prints the sum), but the mean is SPH's usual pair pressure:
	   F = -grad(E_s / 2), the adopted model at a / 2 */
	{ "half_force", "the mean (P_s,i + P_s,j) / 2 in Eq. (9) for the sum (a -> a / 2)", .kind = READ_MODEL,
	  .strain_clip = 1, .a_scale = 0.5 },
};

#define NREADINGS (sizeof readings / sizeof readings[0])
/* continuum, frozen (10) energy and stress, frozen (11), relaxed and reconstructed energy and stress */
#define NCOLS 8

static void reading_case(const struct case_params *c, const struct reading *r, struct case_params *d)
{
	*d = *c;
	snprintf(d->surface_model, sizeof d->surface_model, "manybody");
	d->ns0_self = r->ns0_self;
	d->ps_clip = r->ps_clip;
	d->strain_clip = r->strain_clip;
	d->normalisation = r->normalisation;
	/* Table 1's printed pair: the bulk modulus is the lambda row (N) or the kappa row (S) */
	d->kappa = r->symbols_kept ? c->table1_kappa : c->table1_lambda;
	d->lambda = r->symbols_kept ? c->table1_lambda : c->table1_kappa;
	if (r->volume)
		d->a = c->a * pow(c->l0, MPF_DIM);
	if (r->a_scale > 0.0)
		d->a = c->a * r->a_scale;
}

static int in_band(double v, const double band[2])
{
	return band && v >= band[0] && v <= band[1];
}

int theory_print_readings(FILE *f, const struct case_params *c, const double band[2], struct mpf_error *err)
{
	fprintf(f, "# the many-body model's sigma under each open reading of the seed (docs/theory.md), N/m\n");
	if (band)
		fprintf(f, "# '*': inside the paper's band [%g, %g]\n", band[0], band[1]);
	fprintf(f, "%-17s %10s %10s %10s %10s %10s %10s %10s %10s  %s\n", "reading", "continuum", "frozen10",
		"fr.stress", "frozen11", "relaxed", "rel.stress", "recon", "rec.stress", "what");
	for (size_t k = 0; k < NREADINGS; k++) {
		const struct reading *r = &readings[k];
		double v[NCOLS];
		for (int q = 0; q < NCOLS; q++)
			v[q] = NAN;
		struct case_params d;
		reading_case(c, r, &d);
		if (r->kind == READ_NS0_EACH) {
			/* rho_s,i = rho0 exactly at the start for every particle, and E_s >= 0: the
			   start is a global minimum with no force, whatever the face */
			for (int q = 0; q < NCOLS; q++)
				v[q] = 0.0;
		} else if (r->kind == READ_WS_EQ9) {
			int st = frozen_ws_reading(&d, &v[2], err);
			if (st)
				return st;
		} else if (r->kind == READ_FROZEN) {
			struct theory_face_result f10, f11;
			int st = theory_continuum(&d, THEORY_EPSREL, &v[0], NULL, err);
			if (!st)
				st = theory_frozen(&d, THEORY_FACE_10, &f10, err);
			if (!st)
				st = theory_frozen(&d, THEORY_FACE_11, &f11, err);
			if (st)
				return st;
			v[1] = f10.gamma;
			v[2] = f10.stress;
			v[3] = f11.gamma;
		} else {
			struct theory_refs m;
			int st = model_refs(&d, &m, err);
			if (st)
				return st;
			v[0] = m.cont;
			v[1] = m.f10.gamma;
			v[2] = m.f10.stress;
			v[3] = m.f11.gamma;
			v[4] = m.rel.gamma;
			v[5] = m.rel.stress;
			v[6] = m.rel_free.gamma;
			v[7] = m.rel_free.stress;
		}
		fprintf(f, "%-17s", r->name);
		for (int q = 0; q < NCOLS; q++) {
			if (isnan(v[q]))
				fprintf(f, " %10s", "-");
			else
				fprintf(f, " %9.4g%c", v[q], in_band(v[q], band) ? '*' : ' ');
		}
		fprintf(f, "  %s\n", r->what);
	}
	return MPF_OK;
}

struct band_ctx {
	double v[2];
	int seen;
};

static int band_handler(void *user, const char *section, const char *name, const char *value)
{
	struct band_ctx *b = user;
	if (strcmp(section, "band") != 0)
		return 1;
	int k = strcmp(name, "sigma_min") == 0 ? 0 : strcmp(name, "sigma_max") == 0 ? 1 : -1;
	if (k >= 0) {
		char *end;
		b->v[k] = strtod(value, &end);
		if (end == value || *end)
			return 0;
		b->seen |= 1 << k;
	}
	return 1;
}

int theory_band_load(const char *path, double band[2], struct mpf_error *err)
{
	struct band_ctx b = { { NAN, NAN }, 0 };
	int rc = ini_parse(path, band_handler, &b);
	if (rc < 0)
		return mpf_fail(err, MPF_EIO, "%s: cannot read", path);
	if (rc > 0)
		return mpf_fail(err, MPF_EINPUT, "%s:%d: bad line", path, rc);
	if (b.seen != 3 || !(b.v[0] < b.v[1]))
		return mpf_fail(err, MPF_EINPUT, "%s: needs [band] sigma_min < sigma_max", path);
	band[0] = b.v[0];
	band[1] = b.v[1];
	return MPF_OK;
}
