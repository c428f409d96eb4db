/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The slabs of the theory references (theory_slab.h) and what a slab's particles give
   as they stand: the frozen faces of theory.h, their energy and virial stress over the
   bulk. */
#include "theory.h"
#include "theory_slab.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "diagnostics.h"
#include "operators.h"
#include "sim.h"
#include "surface.h"

/* Verlet skin of the slabs' neighbour lists [l0]: the relaxation moves particles by a
   fraction of l0, and the list is rebuilt only when one has moved half the skin */
#define THEORY_SKIN 0.5

/* A periodic slab of the case's model: cols sites across one period, rows layers, its
   faces (10) or (11) of the square lattice. The (11) lattice is the (10) one turned by
   45 degrees: sites sqrt(2) l0 apart along a row, rows l0 / sqrt(2) apart. Window edges
   a quarter l0 off every site (sites lie on multiples of l0 / sqrt(2)). */
int theory_slab_init(struct sim *s, const struct case_params *c, enum theory_face face, int cols, int rows,
		     struct mpf_error *err)
{
	struct case_params d = *c;
	double l0 = c->l0, sx = face == THEORY_FACE_11 ? sqrt(2.0) * l0 : l0;
	double sy = face == THEORY_FACE_11 ? l0 / sqrt(2.0) : l0, off = 0.25 * l0;
	double lx = cols * sx;
	d.fluid_disk.n = 0;
	d.wall_rect.n = 0;
	d.fluid_rect.n = 1;
	d.fluid_rect.v[0][0] = -off;
	d.fluid_rect.v[0][1] = -off;
	d.fluid_rect.v[0][2] = lx - off;
	d.fluid_rect.v[0][3] = rows * sy - off;
	d.periodic_x[0] = -off;
	d.periodic_x[1] = lx - off;
	d.lattice_angle = face == THEORY_FACE_11 ? 45.0 : 0.0;
	d.lattice_origin[0] = d.lattice_origin[1] = 0.0;
	memset(d.domain, 0, sizeof d.domain);
	d.jitter = d.perturb = 0.0;
	d.skin = THEORY_SKIN;
	d.strain_rate = d.omega = d.translate[0] = d.translate[1] = 0.0;
	d.gravity[0] = d.gravity[1] = 0.0;
	d.integrator = INTEG_SYMPLECTIC;
	d.preconditioner = PRECOND_NONE;
	int st = sim_init(s, &d, err);
	if (!st && s->P.nf != (size_t)cols * (size_t)rows)
		st = mpf_fail(err, MPF_EINPUT, "theory: slab of %d x %d sites holds %zu particles", cols, rows,
			      s->P.nf);
	return st;
}

/* E_s + E_P at the current positions (after sim_refresh) */
double theory_slab_energy(struct sim *s)
{
	return s->st->energy(s, NULL) + ops_strain_energy(s);
}

/* int (p_yy - p_xx) dA at rest: the pair virial of the surface and strain forces */
double theory_slab_stress(struct sim *s)
{
	double v[3];
	ops_strain_pressure(s, s->P.p);
	sim_virial(s, v, NULL);
	return v[1] - v[0];
}

/* The excess of an extensive X over the bulk, from two slabs of n1 < n2 particles and the
   same faces: the bulk share (X2 - X1) / (n2 - n1) per particle (the equimolar surface). */
double theory_excess(double x1, double x2, size_t n1, size_t n2)
{
	return x1 - (double)n1 * (x2 - x1) / ((double)n2 - (double)n1);
}

/* rows of a slab whose faces do not see each other: r_es / layer spacing, both sides, + 2 */
int theory_slab_rows(const struct case_params *c, enum theory_face face)
{
	double sy = face == THEORY_FACE_11 ? c->l0 / sqrt(2.0) : c->l0;
	return 2 * (int)ceil(fmax(c->res, c->re) / sy) + 2;
}

/* columns: a period of at least 3 cut-offs and skins (the periodic cell list needs it) */
int theory_slab_cols(const struct case_params *c, enum theory_face face)
{
	double sx = face == THEORY_FACE_11 ? sqrt(2.0) * c->l0 : c->l0;
	return (int)ceil(3.0 * (fmax(c->res, c->re) + THEORY_SKIN * c->l0) / sx * (1.0 + 1e-9));
}

/* The layers of the top face of a frozen slab (theory_face_result): mean rho_s / rho0
   and surface energy per particle of each, the bulk's taken from the middle layer. */
static void slab_layers(struct sim *s, enum theory_face face, int rows, struct theory_face_result *r)
{
	struct particles *P = &s->P;
	double sy = face == THEORY_FACE_11 ? s->k.l0 / sqrt(2.0) : s->k.l0, ymax = -INFINITY;
	double rho[THEORY_LAYERS] = { 0 }, es[THEORY_LAYERS] = { 0 }, mid = 0.0;
	int cnt[THEORY_LAYERS] = { 0 }, nmid = 0;
	s->st->energy(s, P->es);
	for (size_t i = 0; i < P->nf; i++)
		ymax = fmax(ymax, P->y[i]);
	for (size_t i = 0; i < P->nf; i++) {
		long k = lround((ymax - P->y[i]) / sy);
		if (k < THEORY_LAYERS) {
			rho[k] += P->rhos[i] / s->k.rho0;
			es[k] += P->es[i];
			cnt[k]++;
		}
		if (k == rows / 2) {
			mid += P->es[i];
			nmid++;
		}
	}
	double eb = nmid ? mid / nmid : 0.0;
	/* the layers that carry an excess: those closer to the face than the cut-off */
	r->nlayers = (int)fmin(THEORY_LAYERS, ceil(fmax(s->k.res, s->k.re) / sy));
	for (int k = 0; k < r->nlayers; k++) {
		r->layer_rhos[k] = cnt[k] ? rho[k] / cnt[k] : NAN;
		r->layer_de[k] = cnt[k] ? es[k] / cnt[k] - eb : NAN;
	}
	r->row_spacing = face == THEORY_FACE_11 ? sqrt(2.0) * s->k.l0 : s->k.l0;
}

int theory_frozen(const struct case_params *c, enum theory_face face, struct theory_face_result *r,
		  struct mpf_error *err)
{
	memset(r, 0, sizeof *r);
	int cols = theory_slab_cols(c, face), rows = theory_slab_rows(c, face);
	double e[2], t[2], p[2];
	for (int k = 0; k < 2; k++) {
		struct sim s;
		int st = theory_slab_init(&s, c, face, cols, rows + 2 * k, err);
		if (st) {
			sim_free(&s);
			return st;
		}
		e[k] = theory_slab_energy(&s);
		p[k] = ops_strain_energy(&s);
		t[k] = theory_slab_stress(&s);
		r->n[k] = s.P.nf;
		r->lx = s.pb.lx;
		if (k == 1)
			slab_layers(&s, face, rows + 2, r);
		sim_free(&s);
	}
	double dn = (double)r->n[1] - (double)r->n[0];
	r->bulk_e = (e[1] - e[0]) / dn;
	r->bulk_t = (t[1] - t[0]) / dn;
	r->gamma = theory_excess(e[0], e[1], r->n[0], r->n[1]) / (2.0 * r->lx);
	r->ep = theory_excess(p[0], p[1], r->n[0], r->n[1]) / (2.0 * r->lx);
	r->stress = theory_excess(t[0], t[1], r->n[0], r->n[1]) / (2.0 * r->lx);
	return MPF_OK;
}

/* int (p_yy - p_xx) dA of a frozen slab whose surface pair force is
   (1/Ns0) (P_s,i + P_s,j) scale K(r_ij) e_ij (the adopted Eq. (9): K = W_s', scale = 1),
   with the adopted strain force (zero on the lattice, through sim_virial). */
static double slab_stress_kernel(struct sim *s, double (*K)(double r, double res), double scale)
{
	const struct particles *P = &s->P;
	const struct nlist *nl = &s->nl;
	double res = s->k.res, cs = scale / s->k.Ns0, xx = 0.0, yy = 0.0, v[3];
	for (size_t i = 0; i < P->nf; i++)
		for (size_t e = nl->start[i]; e < nl->start[i + 1]; e++) {
			double r = nl->r[e];
			if (r >= res)
				continue;
			double f = cs * (P->ps[i] + P->ps[nl->j[e]]) * K(r, res);
			xx += -f / r * nl->dx[e] * nl->dx[e];
			yy += -f / r * nl->dy[e] * nl->dy[e];
		}
	/* the strain pressure's share, through sim_virial with the surface pressure off */
	double *ps = malloc(P->n * sizeof *ps);
	if (!ps)
		return NAN;
	memcpy(ps, P->ps, P->n * sizeof *ps);
	memset(P->ps, 0, P->n * sizeof *P->ps);
	ops_strain_pressure(s, s->P.p);
	sim_virial(s, v, NULL);
	memcpy(P->ps, ps, P->n * sizeof *ps);
	free(ps);
	/* each pair was visited from both ends */
	return 0.5 * (yy - xx) + v[1] - v[0];
}

int theory_frozen_stress_kernel(const struct case_params *c, double (*K)(double r, double res), double scale,
				double *stress, struct mpf_error *err)
{
	int cols = theory_slab_cols(c, THEORY_FACE_10), rows = theory_slab_rows(c, THEORY_FACE_10);
	double t[2], lx = 0.0;
	size_t n[2];
	for (int k = 0; k < 2; k++) {
		struct sim s;
		int st = theory_slab_init(&s, c, THEORY_FACE_10, cols, rows + 2 * k, err);
		if (st) {
			sim_free(&s);
			return st;
		}
		t[k] = slab_stress_kernel(&s, K, scale);
		n[k] = s.P.nf;
		lx = s.pb.lx;
		sim_free(&s);
	}
	*stress = theory_excess(t[0], t[1], n[0], n[1]) / (2.0 * lx);
	return MPF_OK;
}
