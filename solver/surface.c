/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Registry of surface-tension models (house rule 4). The null model comes first.
   Also the parts the central pair models share (surface.h): their force, energy, time-step
   bound and flat-face lattice surface energy, all through the model's pair hook. */
#include <math.h>
#include <string.h>

#include "sim.h"
#include "surface.h"

extern const struct surface_model surface_none, surface_manybody, surface_pairwise, surface_tm, surface_csf;

static const struct surface_model *const registry[] = { &surface_none, &surface_manybody, &surface_pairwise,
							&surface_tm,   &surface_csf,      NULL };

const struct surface_model *const *surface_model_list(void)
{
	return registry;
}

const struct surface_model *surface_model_find(const char *name)
{
	for (int i = 0; registry[i]; i++)
		if (strcmp(registry[i]->name, name) == 0)
			return registry[i];
	return NULL;
}

/* F_i = sum_j T(r_ij) e_ij = -dE/dx_i with E = sum over pairs U(r_ij): antisymmetric
   and central, so momentum and angular momentum are exact. */
void surface_pair_force(struct sim *s, double *fx, double *fy)
{
	const struct nlist *nl = &s->nl;
	double res = s->k.res;
	double (*pair)(const struct sim *, double, double *, double *) = s->st->pair;
#pragma omp parallel for schedule(static)
	for (size_t i = 0; i < s->P.nf; i++) {
		double ax = 0.0, ay = 0.0;
		for (size_t e = nl->start[i]; e < nl->start[i + 1]; e++) {
			double r = nl->r[e];
			if (r >= res)
				continue;
			double w = pair(s, r, NULL, NULL) / r;
			ax += w * nl->dx[e];
			ay += w * nl->dy[e];
		}
		fx[i] += ax;
		fy[i] += ay;
	}
}

/* Half of each pair's U to each of its particles, fluid and wall: the total is the sum
   over pairs (wall-wall pairs included, a constant as the walls are fixed, as in the
   many-body model's E_s). */
double surface_pair_energy(struct sim *s, double *e)
{
	const struct nlist *nl = &s->nl;
	double res = s->k.res, sum = 0.0;
	for (size_t i = 0; i < s->P.n; i++) {
		double ei = 0.0;
		for (size_t e = nl->start[i]; e < nl->start[i + 1]; e++) {
			double r = nl->r[e], U = 0.0;
			if (r >= res)
				continue;
			s->st->pair(s, r, NULL, &U);
			ei += 0.5 * U;
		}
		if (e)
			e[i] = ei;
		sum += ei;
	}
	return sum;
}

/* The Hessian of E = sum over pairs U has the 2x2 blocks H_ij = -(U'' e e^T + (U'/r)(1 - e e^T))
   (j != i) and H_ii = -sum_j H_ij, each of norm max(|T'|, |T| / r); Gershgorin: every
   eigenvalue is at most k = 2 sum_j max(|T'(r_0j)|, |T(r_0j)| / r_0j) on the lattice, and
   symplectic Euler is stable for dt < 2 sqrt(m / k) (as surface_manybody.c). */
struct pair_ctx {
	const struct sim *s;
};

static double lattice_stiffness(double r, void *ctx)
{
	const struct sim *s = ((struct pair_ctx *)ctx)->s;
	double dT = 0.0, T = s->st->pair(s, r, &dT, NULL);
	return fmax(fabs(dT), fabs(T) / r);
}

double surface_pair_dt_limit(const struct sim *s)
{
	struct pair_ctx ctx = { s };
	double k = 2.0 * kernel_lattice_sum(s->k.l0, s->k.res, lattice_stiffness, &ctx);
	return k > 0.0 ? 2.0 * sqrt(s->k.m / k) : INFINITY;
}

int surface_pair_prepare(struct sim *s)
{
	memset(s->P.ps, 0, s->P.n * sizeof *s->P.ps);
	return MPF_OK;
}

int surface_pair_check(const struct sim *s, struct mpf_error *err)
{
	if (!(s->c.pair_strength > 0.0))
		return mpf_fail(err, MPF_EINPUT,
				"surface_model %s needs pair_strength > 0 (mpf CASE --lattice-gamma prints "
				"the flat-face surface energy per unit strength)",
				s->st->name);
	return MPF_OK;
}

double surface_pair_lattice_gamma(const struct sim *s)
{
	if (!s->st || !s->st->pair)
		return NAN;
	struct sim one = *s; /* shallow: the pair hooks read only c and k */
	one.c.pair_strength = 1.0;
	double l0 = s->k.l0, res = s->k.res, sum = 0.0;
	int m = (int)ceil(res / l0) + 1;
	/* offset (a, b) l0 with b >= 1 joins b pairs per column across the cut */
	for (int b = 1; b <= m; b++)
		for (int a = -m; a <= m; a++) {
			double r = l0 * sqrt((double)(a * a + b * b)), U = 0.0;
			if (r >= res)
				continue;
			s->st->pair(&one, r, NULL, &U);
			sum += b * U;
		}
	return -sum / (2.0 * l0);
}

int surface_lattice_gamma(const struct case_params *c, double *gamma, struct mpf_error *err)
{
	struct sim s;
	memset(&s, 0, sizeof s);
	s.c = *c;
	kernel_init(&s.k, c->l0, c->re, c->res, c->mass / pow(c->l0, MPF_DIM),
		    c->normalisation ? KERNEL_NORM_N0 : KERNEL_NORM_M0, c->ns0_self);
	s.st = surface_model_find(c->surface_model);
	if (!s.st)
		return mpf_fail(err, MPF_EINPUT, "key 'surface_model': unknown model '%s'", c->surface_model);
	if (!s.st->lattice_gamma)
		return mpf_fail(err, MPF_EINPUT,
				"surface_model %s has no lattice calibration (not a pair potential or csf): the "
				"lattice gamma is for pairwise, tm and csf",
				s.st->name);
	*gamma = s.st->lattice_gamma(&s);
	return MPF_OK;
}
