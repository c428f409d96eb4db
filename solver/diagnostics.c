/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Diagnostics of the current state: the energies, momenta and observables of
   docs/model.md step 5, and the pressure averages of the capillary-pressure benchmark. */
#include <math.h>

#include "diagnostics.h"
#include "operators.h"
#include "sim.h"
#include "surface.h"

/* Free-surface particles: fluid with rho_s < surface_threshold rho0. Interior: fluid
   particles with no free-surface particle closer than r_es (and not one themselves):
   the seed's section 3.2 "after extracting the particles near the surface". */
void sim_flags(struct sim *s)
{
	sim_flags_of(&s->P, &s->nl, s->c.surface_threshold * s->k.rho0, s->k.res);
}

void sim_flags_of(struct particles *P, const struct nlist *nl, double thr, double res)
{
	for (size_t i = 0; i < P->n; i++)
		P->surface[i] = i < P->nf && P->rhos[i] < thr;
	for (size_t i = 0; i < P->n; i++) {
		int in = i < P->nf && !P->surface[i];
		for (size_t e = nl->start[i]; in && e < nl->start[i + 1]; e++)
			if (nl->r[e] < res && P->surface[nl->j[e]])
				in = 0;
		P->interior[i] = in;
	}
}

/* Every internal conservative force is a sum of central pair terms: the surface
   force (1/Ns0) (P_s,i + P_s,j) Ws'(r_ij) e_ij (Eq. (9)), or T(r_ij) e_ij of a pair
   model (st->pair: pairwise, tm), and the pressure force (V/Cn) (P_i + P_j) W'(r_ij) e_ij
   with P of Eq. (6). (CSF is no pair force and is not included.) Their virial over all pairs,
   with minimum-image separations, is exact for a periodic film: the surface stress
   of a flat film normal to y is (int p_yy - p_xx dA) / (2 L_x). */
void sim_virial(const struct sim *s, double v[3], double *pm)
{
	const struct particles *P = &s->P;
	const struct nlist *nl = &s->nl;
	double re = s->k.re, res = s->k.res, cs = 1.0 / s->k.Ns0, cp = s->k.V / s->k.Cn;
	double xx = 0, yy = 0, xy = 0;
	double (*pair)(const struct sim *, double, double *, double *) = s->st->pair;
	for (size_t i = 0; i < P->n; i++) {
		double ax = 0, ay = 0, axy = 0;
		for (size_t e = nl->start[i]; e < nl->start[i + 1]; e++) {
			size_t j = (size_t)nl->j[e];
			if (i >= P->nf && j >= P->nf)
				continue; /* wall-wall pairs carry no fluid stress */
			double r = nl->r[e], f = 0;
			if (r < res)
				f += cs * (P->ps[i] + P->ps[j]) * kernel_dws(r, res);
			if (pair && r < res)
				f += pair(s, r, NULL, NULL);
			if (r < re)
				f += cp * (P->p[i] + P->p[j]) * kernel_dw(r, re);
			/* (x_i - x_j)_a f_ij,b with f_ij = f e_ij, e_ij = (x_j - x_i)/r */
			double g = -f / r;
			ax += g * nl->dx[e] * nl->dx[e];
			ay += g * nl->dy[e] * nl->dy[e];
			axy += g * nl->dx[e] * nl->dy[e];
		}
		xx += ax;
		yy += ay;
		xy += axy;
		if (pm)
			pm[i] = (s->k.m * (P->u[i] * P->u[i] + P->v[i] * P->v[i]) + 0.5 * (ax + ay)) /
				(MPF_DIM * s->k.V);
	}
	/* each pair was visited from both ends */
	v[0] = 0.5 * xx;
	v[1] = 0.5 * yy;
	v[2] = 0.5 * xy;
}

double sim_fields(struct sim *s, double v[3])
{
	sim_flags(s);
	sim_virial(s, v, s->P.pm);
	return s->st->energy(s, s->P.es);
}

void sim_diagnose(struct sim *s, struct diag *d)
{
	struct particles *P = &s->P;
	size_t nf = P->nf;
	double m = s->k.m;
	double vir[3];
	d->es = sim_fields(s, vir);
	d->t = s->t;
	d->ep = ops_strain_energy(s);
	d->dissipated = s->dissipated;
	double ek = 0, eg = 0, px = 0, py = 0, lz = 0, vmax = 0;
	for (size_t i = 0; i < nf; i++) {
		double u = P->u[i], v = P->v[i];
		ek += u * u + v * v;
		eg -= s->c.gravity[0] * P->x[i] + s->c.gravity[1] * P->y[i];
		px += u;
		py += v;
		lz += P->x[i] * v - P->y[i] * u;
		vmax = fmax(vmax, sqrt(u * u + v * v));
	}
	d->ekin = 0.5 * m * ek;
	d->eg = m * eg;
	d->px = m * px;
	d->py = m * py;
	d->lz = m * lz;
	d->vmax = vmax;
	struct sim_shape sh;
	sim_shape_of(P->x, P->y, nf, &sh);
	d->xc = sh.xc;
	d->yc = sh.yc;
	d->rx = sh.rx;
	d->ry = sh.ry;
	d->rx_edge = sh.rx_edge;
	d->ry_edge = sh.ry_edge;
	double pint = 0, play = 0, pall = 0, dmin = INFINITY;
	long nint = 0, nlay = 0, nsurf = 0;
	for (size_t i = 0; i < nf; i++) {
		pall += P->p[i];
		if (P->interior[i]) {
			pint += P->p[i];
			nint++;
		} else {
			play += P->p[i];
			nlay++;
		}
		nsurf += P->surface[i];
		for (size_t e = s->nl.start[i]; e < s->nl.start[i + 1]; e++)
			dmin = fmin(dmin, s->nl.r[e]);
	}
	d->p_int = nint ? pint / nint : NAN;
	double pmi = 0;
	for (size_t i = 0; i < nf; i++)
		if (P->interior[i])
			pmi += P->pm[i];
	d->pm_int = nint ? pmi / nint : NAN;
	d->p_layer = nlay ? play / nlay : NAN;
	d->p_all = pall / nf;
	d->n_int = nint;
	d->n_surf = nsurf;
	d->dmin = dmin / s->k.l0;
	d->resid = s->lres.residual;
	double kxx = 0, kyy = 0, kxy = 0;
	for (size_t i = 0; i < nf; i++) {
		kxx += P->u[i] * P->u[i];
		kyy += P->v[i] * P->v[i];
		kxy += P->u[i] * P->v[i];
	}
	d->pixx = m * kxx + vir[0];
	d->piyy = m * kyy + vir[1];
	d->pixy = m * kxy + vir[2];
}

void sim_shape_of(const double *x, const double *y, size_t n, struct sim_shape *sh)
{
	double xc = 0, yc = 0;
	for (size_t i = 0; i < n; i++) {
		xc += x[i];
		yc += y[i];
	}
	sh->xc = xc / n;
	sh->yc = yc / n;
	double sxx = 0, syy = 0, xmin = INFINITY, xmax = -INFINITY, ymin = INFINITY, ymax = -INFINITY;
	for (size_t i = 0; i < n; i++) {
		double dx = x[i] - sh->xc;
		sxx += dx * dx;
		syy += (y[i] - sh->yc) * (y[i] - sh->yc);
		xmin = fmin(xmin, x[i]);
		xmax = fmax(xmax, x[i]);
		ymin = fmin(ymin, y[i]);
		ymax = fmax(ymax, y[i]);
	}
	sh->rx = 2.0 * sqrt(sxx / n);
	sh->ry = 2.0 * sqrt(syy / n);
	sh->rx_edge = 0.5 * (xmax - xmin);
	sh->ry_edge = 0.5 * (ymax - ymin);
}

double sim_level_difference(const struct sim *s, const double col[4], double y0)
{
	const struct particles *P = &s->P;
	long na = 0, nb = 0;
	for (size_t i = 0; i < P->nf; i++) {
		if (P->y[i] < y0)
			continue;
		double x = P->x[i];
		na += x >= col[0] && x < col[1];
		nb += x >= col[2] && x < col[3];
	}
	double cell = s->c.l0 * s->c.l0;
	return cell * ((double)na / (col[1] - col[0]) - (double)nb / (col[3] - col[2]));
}
