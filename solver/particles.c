/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "particles.h"

#include <stdlib.h>
#include <string.h>

#include "status.h"

#define DOUBLE_FIELDS(X) X(x) X(y) X(u) X(v) X(nd) X(eps) X(div) X(p) X(rhos) X(ps) X(es) X(pm) X(nx) X(ny) X(curv)
#define INT_FIELDS(X)    X(type) X(surface) X(interior)

int particles_alloc(struct particles *P, size_t cap)
{
	memset(P, 0, sizeof *P);
	if (cap == 0)
		cap = 1;
	int ok = 1;
#define ALLOC(f) ok &= (P->f = calloc(cap, sizeof *P->f)) != NULL;
	DOUBLE_FIELDS(ALLOC)
	INT_FIELDS(ALLOC)
#undef ALLOC
	if (!ok) {
		particles_free(P);
		return MPF_ENOMEM;
	}
	P->cap = cap;
	return MPF_OK;
}

void particles_free(struct particles *P)
{
#define FREE(f)     \
	free(P->f); \
	P->f = NULL;
	DOUBLE_FIELDS(FREE)
	INT_FIELDS(FREE)
#undef FREE
	P->n = P->nf = P->cap = 0;
}

static int particles_grow(struct particles *P)
{
	size_t cap = P->cap * 2;
	int ok = 1;
#define GROW(f)                                                                  \
	{                                                                        \
		void *q = realloc(P->f, cap * sizeof *P->f);                     \
		if (q) {                                                         \
			P->f = q;                                                \
			memset(P->f + P->cap, 0, (cap - P->cap) * sizeof *P->f); \
		} else                                                           \
			ok = 0;                                                  \
	}
	DOUBLE_FIELDS(GROW)
	INT_FIELDS(GROW)
#undef GROW
	if (!ok)
		return MPF_ENOMEM;
	P->cap = cap;
	return MPF_OK;
}

int particles_push(struct particles *P, double x, double y, double u, double v, int type)
{
	if (type == PARTICLE_FLUID && P->n != P->nf)
		return MPF_EINPUT;
	if (P->n == P->cap && particles_grow(P) != MPF_OK)
		return MPF_ENOMEM;
	size_t i = P->n++;
	P->x[i] = x;
	P->y[i] = y;
	P->u[i] = u;
	P->v[i] = v;
	P->type[i] = type;
	if (type == PARTICLE_FLUID)
		P->nf++;
	return MPF_OK;
}
