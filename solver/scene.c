/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "scene.h"

#include <math.h>
#include <stdlib.h>

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif
#include <stdint.h>
#include <unistd.h>

static uint64_t splitmix64(uint64_t x)
{
	x += 0x9e3779b97f4a7c15ULL;
	x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
	x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
	return x ^ (x >> 31);
}

double scene_uniform(long seed, unsigned stream, size_t index)
{
	uint64_t h = splitmix64(splitmix64((uint64_t)seed * 4 + stream) ^ (uint64_t)index);
	return 2.0 * ((double)(h >> 11) * 0x1.0p-53) - 1.0;
}

/* A site is inside a rectangle when x0 <= x < x1 (half-open, so adjacent
   rectangles do not share sites); tol absorbs the round-off of i * l0. */
static int in_rect(const double *r, double x, double y, double tol)
{
	return x >= r[0] - tol && x < r[2] - tol && y >= r[1] - tol && y < r[3] - tol;
}

static int in_disk(const double *d, double x, double y, double tol)
{
	double dx = x - d[0], dy = y - d[1];
	return sqrt(dx * dx + dy * dy) < d[2] - tol;
}

static int site_kind(const struct case_params *c, double x, double y, double tol)
{
	for (int k = 0; k < c->wall_rect.n; k++)
		if (in_rect(c->wall_rect.v[k], x, y, tol))
			return PARTICLE_WALL;
	for (int k = 0; k < c->fluid_rect.n; k++)
		if (in_rect(c->fluid_rect.v[k], x, y, tol))
			return PARTICLE_FLUID;
	for (int k = 0; k < c->fluid_disk.n; k++)
		if (in_disk(c->fluid_disk.v[k], x, y, tol))
			return PARTICLE_FLUID;
	return -1;
}

/* The memory a run of the case needs, estimated before any particle is made: the
   particles the shapes hold (their areas over l0^2, overlaps counted twice: it errs
   high) times 2 KB of per-particle arrays and work plus 160 B per neighbour within
   max(r_e, r_es) plus the list's skin (at least 0.5 l0, the full-implicit step's). At
   Table 1's radii that is 8.9 KB a particle; a drop of R = 1 (31,400 particles) measured
   7.0 KB a particle beyond the R = 0.5 one's. The limit is the machine's physical memory,
   or MPF_MEMORY_LIMIT bytes. */
static double scene_memory(const struct case_params *c, double *particles)
{
	double area = 0.0;
	for (int k = 0; k < c->fluid_disk.n; k++)
		area += M_PI * c->fluid_disk.v[k][2] * c->fluid_disk.v[k][2];
	const struct case_shapes *rects[2] = { &c->fluid_rect, &c->wall_rect };
	for (int s = 0; s < 2; s++)
		for (int k = 0; k < rects[s]->n; k++) {
			const double *r = rects[s]->v[k];
			area += fabs((r[2] - r[0]) * (r[3] - r[1]));
		}
	double n = area / (c->l0 * c->l0);
	double rc = fmax(c->re, c->res) / c->l0 + fmax(c->skin, 0.5);
	*particles = n;
	return n * (2048.0 + 160.0 * M_PI * rc * rc);
}

static double memory_limit(void)
{
	const char *e = getenv("MPF_MEMORY_LIMIT");
	char *end;
	double v = e ? strtod(e, &end) : NAN;
	if (e && end != e && v > 0)
		return v;
	long pages = sysconf(_SC_PHYS_PAGES), size = sysconf(_SC_PAGESIZE);
	return pages > 0 && size > 0 ? (double)pages * (double)size : INFINITY;
}

int scene_build(struct particles *P, const struct case_params *c, struct mpf_error *err)
{
	double l0 = c->l0, tol = 1e-6 * l0;
	double np, need = scene_memory(c, &np), have = memory_limit();
	if (need > have)
		return mpf_fail(err, MPF_EINPUT,
				"scene: about %.3g particles (l0 = %g) need about %.3g GB, more than the "
				"%.3g GB this machine has (MPF_MEMORY_LIMIT): refused before any is made",
				np, l0, need / 1e9, have / 1e9);
	double x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
	for (int k = 0; k < c->fluid_disk.n; k++) {
		const double *d = c->fluid_disk.v[k];
		if (!(d[2] > 0))
			return mpf_fail(err, MPF_EINPUT, "fluid_disk %d: radius must be positive", k + 1);
		x0 = fmin(x0, d[0] - d[2]);
		x1 = fmax(x1, d[0] + d[2]);
		y0 = fmin(y0, d[1] - d[2]);
		y1 = fmax(y1, d[1] + d[2]);
	}
	const struct case_shapes *rects[2] = { &c->fluid_rect, &c->wall_rect };
	for (int s = 0; s < 2; s++)
		for (int k = 0; k < rects[s]->n; k++) {
			const double *r = rects[s]->v[k];
			if (!(r[2] > r[0] && r[3] > r[1]))
				return mpf_fail(err, MPF_EINPUT, "%s %d: need x1 > x0 and y1 > y0",
						s ? "wall_rect" : "fluid_rect", k + 1);
			x0 = fmin(x0, r[0]);
			x1 = fmax(x1, r[2]);
			y0 = fmin(y0, r[1]);
			y1 = fmax(y1, r[3]);
		}
	double ox = c->lattice_origin[0], oy = c->lattice_origin[1];
	double th = c->lattice_angle * M_PI / 180.0, cs = cos(th), sn = sin(th);
	/* site (i, j) is at R(theta) (i + ox, j + oy) l0: cover the bounding box's corners */
	double a0 = INFINITY, a1 = -INFINITY, b0 = INFINITY, b1 = -INFINITY;
	for (int q = 0; q < 4; q++) {
		double x = q & 1 ? x1 : x0, y = q & 2 ? y1 : y0;
		double a = (cs * x + sn * y) / l0 - ox, b = (-sn * x + cs * y) / l0 - oy;
		a0 = fmin(a0, a);
		a1 = fmax(a1, a);
		b0 = fmin(b0, b);
		b1 = fmax(b1, b);
	}
	long i0 = (long)floor(a0) - 1, i1 = (long)ceil(a1) + 1;
	long j0 = (long)floor(b0) - 1, j1 = (long)ceil(b1) + 1;
	if ((double)(i1 - i0) * (double)(j1 - j0) > 4e8)
		return mpf_fail(err, MPF_EINPUT, "scene: %ld x %ld lattice sites is too many", i1 - i0, j1 - j0);
	for (int pass = PARTICLE_FLUID; pass <= PARTICLE_WALL; pass++)
		for (long j = j0; j <= j1; j++)
			for (long i = i0; i <= i1; i++) {
				double x = (cs * (i + ox) - sn * (j + oy)) * l0,
				       y = (sn * (i + ox) + cs * (j + oy)) * l0;
				if (site_kind(c, x, y, tol) != pass)
					continue;
				/* periodic: one site per image, from the half-open period window */
				if (c->periodic_x[1] > c->periodic_x[0] &&
				    (x < c->periodic_x[0] - tol || x >= c->periodic_x[1] - tol))
					continue;
				if (particles_push(P, x, y, 0.0, 0.0, pass))
					return mpf_fail(err, MPF_ENOMEM, "scene: out of memory");
			}
	if (P->nf == 0)
		return mpf_fail(err, MPF_EINPUT, "scene: the fluid shapes contain no lattice site");
	/* disorder: jitter (a disordered start) and perturb (round-off-level realisations) */
	for (size_t i = 0; i < P->nf; i++) {
		P->x[i] += l0 * (c->jitter * scene_uniform(c->seed, 0, 2 * i) +
				 c->perturb * scene_uniform(c->seed, 1, 2 * i));
		P->y[i] += l0 * (c->jitter * scene_uniform(c->seed, 0, 2 * i + 1) +
				 c->perturb * scene_uniform(c->seed, 1, 2 * i + 1));
	}
	/* initial velocity about the fluid centroid */
	double xc = 0.0, yc = 0.0;
	for (size_t i = 0; i < P->nf; i++) {
		xc += P->x[i];
		yc += P->y[i];
	}
	xc /= P->nf;
	yc /= P->nf;
	for (size_t i = 0; i < P->nf; i++) {
		double dx = P->x[i] - xc, dy = P->y[i] - yc;
		P->u[i] = c->strain_rate * dx - c->omega * dy + c->translate[0];
		P->v[i] = -c->strain_rate * dy + c->omega * dx + c->translate[1];
	}
	return MPF_OK;
}
