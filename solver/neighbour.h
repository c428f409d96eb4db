/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Neighbour search with a cell list (cell size >= the cut-off), correct across a
   periodic boundary in x. The list is a CSR table: the neighbours of particle i
   are entries start[i] .. start[i+1]-1, each with j and the minimum-image
   separation x_ij = x_j - x_i (pointing from i to j, as in docs/model.md). */
#ifndef MPF_NEIGHBOUR_H
#define MPF_NEIGHBOUR_H

#include <stddef.h>

#include "particles.h"
#include "status.h"

struct periodic {
	int on;        /* periodic in x */
	double x0, lx; /* period [x0, x0 + lx) */
};

struct nlist {
	double rc;
	size_t n, cap; /* particles listed, capacity of the entry arrays */
	size_t *start; /* n + 1 */
	int *j;
	double *dx, *dy, *r;
	/* cell grid, rebuilt each call */
	int ncx, ncy;
	size_t ncells_cap, ppart_cap;
	size_t *cell_start; /* ncells + 1 */
	int *cell_idx;      /* particles sorted by cell */
	int *pcell;         /* cell of each particle */
	size_t *count;      /* scratch: entries per particle */
	/* Verlet skin (nlist_refresh): positions at the last build, and how many builds */
	double *xref, *yref;
	size_t nref;
	double skin;
	long builds;
};

void nlist_init(struct nlist *nl);
void nlist_free(struct nlist *nl);

/* All pairs i != j with r_ij < rc, through a cell list. */
int nlist_build(struct nlist *nl, const struct particles *P, double rc, const struct periodic *pb,
		struct mpf_error *err);

/* A Verlet list: all pairs with r_ij < rc + skin, rebuilt only when some particle has
   moved more than skin / 2 since the last build (so that no pair can have come within
   rc unseen); otherwise only the separations are recomputed at the current positions.
   Entries then include pairs with r >= rc: every user applies its own cut-off (the
   kernels vanish there). skin 0: a plain list, built every call. */
int nlist_refresh(struct nlist *nl, const struct particles *P, double rc, double skin, const struct periodic *pb,
		  struct mpf_error *err);

/* The same list by brute force over all pairs, O(n^2): the reference for tests. */
int nlist_build_brute(struct nlist *nl, const struct particles *P, double rc, const struct periodic *pb,
		      struct mpf_error *err);

/* Minimum-image x separation. */
static inline double periodic_dx(const struct periodic *pb, double dx)
{
	if (pb && pb->on) {
		double h = 0.5 * pb->lx;
		if (dx > h)
			dx -= pb->lx;
		else if (dx < -h)
			dx += pb->lx;
	}
	return dx;
}

#endif
