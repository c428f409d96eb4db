/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "neighbour.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

void nlist_init(struct nlist *nl)
{
	memset(nl, 0, sizeof *nl);
}

void nlist_free(struct nlist *nl)
{
	free(nl->start);
	free(nl->j);
	free(nl->dx);
	free(nl->dy);
	free(nl->r);
	free(nl->cell_start);
	free(nl->cell_idx);
	free(nl->pcell);
	free(nl->count);
	free(nl->xref);
	free(nl->yref);
	nlist_init(nl);
}

static int reserve(void **p, size_t *cap, size_t need, size_t size)
{
	if (need <= *cap && *p)
		return MPF_OK;
	size_t c = need + need / 2 + 16;
	void *q = realloc(*p, c * size);
	if (!q)
		return MPF_ENOMEM;
	*p = q;
	*cap = c;
	return MPF_OK;
}

/* Per-particle arrays and the entry arrays, sized for n particles and m entries. */
static int nlist_reserve(struct nlist *nl, size_t n, size_t m)
{
	size_t c;
	c = nl->ppart_cap;
	if (reserve((void **)&nl->start, &c, n + 1, sizeof(size_t)))
		return MPF_ENOMEM;
	c = nl->ppart_cap;
	if (reserve((void **)&nl->pcell, &c, n + 1, sizeof(int)))
		return MPF_ENOMEM;
	c = nl->ppart_cap;
	if (reserve((void **)&nl->cell_idx, &c, n + 1, sizeof(int)))
		return MPF_ENOMEM;
	c = nl->ppart_cap;
	if (reserve((void **)&nl->count, &c, n + 1, sizeof(size_t)))
		return MPF_ENOMEM;
	nl->ppart_cap = c;
	if (m > nl->cap || !nl->j) {
		size_t cj = nl->cap, cx = nl->cap, cy = nl->cap, cr = nl->cap;
		if (reserve((void **)&nl->j, &cj, m, sizeof(int)) ||
		    reserve((void **)&nl->dx, &cx, m, sizeof(double)) ||
		    reserve((void **)&nl->dy, &cy, m, sizeof(double)) ||
		    reserve((void **)&nl->r, &cr, m, sizeof(double)))
			return MPF_ENOMEM;
		nl->cap = cj;
	}
	return MPF_OK;
}

struct grid {
	double x0, y0, hx, hy, lx;
	int ncx, ncy, periodic;
};

static int grid_make(struct grid *g, const struct particles *P, double rc, const struct periodic *pb,
		     struct mpf_error *err)
{
	double xmin = INFINITY, xmax = -INFINITY, ymin = INFINITY, ymax = -INFINITY;
	for (size_t i = 0; i < P->n; i++) {
		if (!isfinite(P->x[i]) || !isfinite(P->y[i]))
			return mpf_fail(err, MPF_ENAN, "neighbour search: particle %zu at non-finite position", i);
		xmin = fmin(xmin, P->x[i]);
		xmax = fmax(xmax, P->x[i]);
		ymin = fmin(ymin, P->y[i]);
		ymax = fmax(ymax, P->y[i]);
	}
	g->periodic = pb && pb->on;
	if (g->periodic) {
		g->ncx = (int)floor(pb->lx / rc);
		if (g->ncx < 3)
			return mpf_fail(err, MPF_EINPUT, "periodic length %g must be at least 3 cut-off radii (%g)",
					pb->lx, rc);
		g->x0 = pb->x0;
		g->lx = pb->lx;
		g->hx = pb->lx / g->ncx;
	} else {
		g->ncx = (int)floor((xmax - xmin) / rc) + 1;
		g->x0 = xmin;
		g->hx = rc;
	}
	g->ncy = (int)floor((ymax - ymin) / rc) + 1;
	g->y0 = ymin;
	g->hy = rc;
	if ((double)g->ncx * g->ncy > 5e7)
		return mpf_fail(err, MPF_EDOMAIN, "neighbour search: domain of %d x %d cells is too large", g->ncx,
				g->ncy);
	return MPF_OK;
}

static inline int grid_cx(const struct grid *g, double x)
{
	int c = (int)floor((x - g->x0) / g->hx);
	if (g->periodic)
		c = ((c % g->ncx) + g->ncx) % g->ncx;
	else if (c >= g->ncx)
		c = g->ncx - 1;
	return c < 0 ? 0 : c;
}

static inline int grid_cy(const struct grid *g, double y)
{
	int c = (int)floor((y - g->y0) / g->hy);
	if (c >= g->ncy)
		c = g->ncy - 1;
	return c < 0 ? 0 : c;
}

/* Visit the neighbours of i in a fixed order (cells, then particle index within a
   cell), so that the list does not depend on the thread count. fill == 0 counts. */
static size_t visit(const struct nlist *nl, const struct grid *g, const struct particles *P, double rc2,
		    const struct periodic *pb, size_t i, int fill, size_t at)
{
	int c = nl->pcell[i];
	int cx = c % g->ncx, cy = c / g->ncx;
	size_t m = 0;
	for (int oy = -1; oy <= 1; oy++) {
		int yy = cy + oy;
		if (yy < 0 || yy >= g->ncy)
			continue;
		for (int ox = -1; ox <= 1; ox++) {
			int xx = cx + ox;
			if (g->periodic)
				xx = (xx + g->ncx) % g->ncx;
			else if (xx < 0 || xx >= g->ncx)
				continue;
			size_t cc = (size_t)yy * g->ncx + xx;
			for (size_t q = nl->cell_start[cc]; q < nl->cell_start[cc + 1]; q++) {
				int j = nl->cell_idx[q];
				if ((size_t)j == i)
					continue;
				double dx = periodic_dx(pb, P->x[j] - P->x[i]);
				double dy = P->y[j] - P->y[i];
				double r2 = dx * dx + dy * dy;
				if (r2 >= rc2)
					continue;
				if (fill) {
					nl->j[at + m] = j;
					nl->dx[at + m] = dx;
					nl->dy[at + m] = dy;
					nl->r[at + m] = sqrt(r2);
				}
				m++;
			}
		}
	}
	return m;
}

int nlist_build(struct nlist *nl, const struct particles *P, double rc, const struct periodic *pb,
		struct mpf_error *err)
{
	struct grid g;
	int st = grid_make(&g, P, rc, pb, err);
	if (st)
		return st;
	size_t n = P->n, ncell = (size_t)g.ncx * g.ncy;
	if (nlist_reserve(nl, n, nl->cap ? nl->cap : 32 * n + 1))
		return mpf_fail(err, MPF_ENOMEM, "neighbour search: out of memory");
	size_t cc = nl->ncells_cap;
	if (reserve((void **)&nl->cell_start, &cc, ncell + 1, sizeof(size_t)))
		return mpf_fail(err, MPF_ENOMEM, "neighbour search: out of memory");
	nl->ncells_cap = cc;
	nl->ncx = g.ncx;
	nl->ncy = g.ncy;
	nl->rc = rc;
	nl->n = n;
	nl->skin = -1.0; /* not a Verlet list until nlist_refresh says so */

	/* stable counting sort of particles into cells */
	memset(nl->cell_start, 0, (ncell + 1) * sizeof(size_t));
	for (size_t i = 0; i < n; i++) {
		nl->pcell[i] = grid_cy(&g, P->y[i]) * g.ncx + grid_cx(&g, P->x[i]);
		nl->cell_start[nl->pcell[i] + 1]++;
	}
	for (size_t c = 0; c < ncell; c++)
		nl->cell_start[c + 1] += nl->cell_start[c];
	for (size_t i = 0; i < n; i++)
		nl->cell_idx[nl->cell_start[nl->pcell[i]]++] = (int)i;
	for (size_t c = ncell; c > 0; c--)
		nl->cell_start[c] = nl->cell_start[c - 1];
	nl->cell_start[0] = 0;

	double rc2 = rc * rc;
#pragma omp parallel for schedule(static)
	for (size_t i = 0; i < n; i++)
		nl->count[i] = visit(nl, &g, P, rc2, pb, i, 0, 0);
	nl->start[0] = 0;
	for (size_t i = 0; i < n; i++)
		nl->start[i + 1] = nl->start[i] + nl->count[i];
	if (nlist_reserve(nl, n, nl->start[n]))
		return mpf_fail(err, MPF_ENOMEM, "neighbour search: out of memory");
#pragma omp parallel for schedule(static)
	for (size_t i = 0; i < n; i++)
		visit(nl, &g, P, rc2, pb, i, 1, nl->start[i]);
	return MPF_OK;
}

int nlist_refresh(struct nlist *nl, const struct particles *P, double rc, double skin, const struct periodic *pb,
		  struct mpf_error *err)
{
	size_t n = P->n;
	int rebuild = !nl->start || nl->n != n || nl->nref != n || nl->skin != skin || nl->rc != rc + skin ||
		      skin <= 0.0;
	if (!rebuild) {
		/* the largest displacement since the build, squared */
		double lim = 0.5 * skin, d2 = 0.0;
		for (size_t i = 0; i < n; i++) {
			double dx = periodic_dx(pb, P->x[i] - nl->xref[i]), dy = P->y[i] - nl->yref[i];
			d2 = fmax(d2, dx * dx + dy * dy);
		}
		rebuild = d2 > lim * lim;
	}
	if (rebuild) {
		int st = nlist_build(nl, P, rc + (skin > 0.0 ? skin : 0.0), pb, err);
		if (st)
			return st;
		if (nl->nref != n) {
			free(nl->xref);
			free(nl->yref);
			nl->xref = malloc(n * sizeof *nl->xref);
			nl->yref = malloc(n * sizeof *nl->yref);
			nl->nref = nl->xref && nl->yref ? n : 0;
			if (!nl->nref)
				return mpf_fail(err, MPF_ENOMEM, "neighbour search: out of memory");
		}
		memcpy(nl->xref, P->x, n * sizeof *nl->xref);
		memcpy(nl->yref, P->y, n * sizeof *nl->yref);
		nl->skin = skin;
		nl->builds++;
		return MPF_OK;
	}
#pragma omp parallel for schedule(static)
	for (size_t i = 0; i < n; i++)
		for (size_t e = nl->start[i]; e < nl->start[i + 1]; e++) {
			int j = nl->j[e];
			double dx = periodic_dx(pb, P->x[j] - P->x[i]), dy = P->y[j] - P->y[i];
			nl->dx[e] = dx;
			nl->dy[e] = dy;
			nl->r[e] = sqrt(dx * dx + dy * dy);
		}
	return MPF_OK;
}

int nlist_build_brute(struct nlist *nl, const struct particles *P, double rc, const struct periodic *pb,
		      struct mpf_error *err)
{
	size_t n = P->n, m = 0;
	double rc2 = rc * rc;
	for (size_t i = 0; i < n; i++)
		for (size_t j = 0; j < n; j++) {
			if (i == j)
				continue;
			double dx = periodic_dx(pb, P->x[j] - P->x[i]), dy = P->y[j] - P->y[i];
			m += dx * dx + dy * dy < rc2;
		}
	if (nlist_reserve(nl, n, m + 1))
		return mpf_fail(err, MPF_ENOMEM, "neighbour search: out of memory");
	nl->n = n;
	nl->rc = rc;
	size_t at = 0;
	for (size_t i = 0; i < n; i++) {
		nl->start[i] = at;
		for (size_t j = 0; j < n; j++) {
			if (i == j)
				continue;
			double dx = periodic_dx(pb, P->x[j] - P->x[i]), dy = P->y[j] - P->y[i];
			double r2 = dx * dx + dy * dy;
			if (r2 < rc2) {
				nl->j[at] = (int)j;
				nl->dx[at] = dx;
				nl->dy[at] = dy;
				nl->r[at] = sqrt(r2);
				at++;
			}
		}
	}
	nl->start[n] = at;
	return MPF_OK;
}
