/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "output.h"

#include <errno.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "diagnostics.h"
#include "sim.h"

int output_open(struct output_file *o, const char *path, struct mpf_error *err)
{
	o->f = NULL;
	if ((size_t)snprintf(o->path, sizeof o->path, "%s", path) >= sizeof o->path)
		return mpf_fail(err, MPF_EIO, "%.200s...: path too long", path);
	snprintf(o->tmp, sizeof o->tmp, "%s.tmp%ld", path, (long)getpid());
	o->f = fopen(o->tmp, "w");
	if (!o->f)
		return mpf_fail(err, MPF_EIO, "%s: cannot write: %s", o->tmp, strerror(errno));
	return MPF_OK;
}

int output_commit(struct output_file *o, struct mpf_error *err)
{
	if (!o->f)
		return mpf_fail(err, MPF_EIO, "%s: not open", o->path);
	int bad = ferror(o->f);
	bad |= fclose(o->f) != 0;
	o->f = NULL;
	if (bad) {
		remove(o->tmp);
		return mpf_fail(err, MPF_EIO, "%s: write failed", o->tmp);
	}
	if (rename(o->tmp, o->path) != 0) {
		int e = errno;
		remove(o->tmp);
		return mpf_fail(err, MPF_EIO, "%s: cannot rename to %s: %s", o->tmp, o->path, strerror(e));
	}
	return MPF_OK;
}

void output_discard(struct output_file *o)
{
	if (o->f) {
		fclose(o->f);
		o->f = NULL;
		remove(o->tmp);
	}
}

/* a column list laid out by hand: clang-format 14 is not stable on it */
/* clang-format off */
#define SERIES_COLUMNS(X) \
	X(t) X(ekin) X(ep) X(es) X(eg) X(dissipated) X(px) X(py) X(lz) X(rx) X(iters) \
	X(rx_edge) X(ry_edge) X(xc) X(yc) X(vmax) X(dmin) X(p_int) X(p_layer) X(p_all) X(resid) \
	X(pixx) X(piyy) X(pixy) X(pm_int) X(ry)
/* clang-format on */

void output_series_header(FILE *f)
{
	const char *sep = "";
#define HEAD(c)                      \
	fprintf(f, "%s%s", sep, #c); \
	sep = ",";
	SERIES_COLUMNS(HEAD)
#undef HEAD
	fprintf(f, ",emech,etotal,n_int,n_surf\n");
}

void output_series_row(FILE *f, const struct diag *d)
{
	const char *sep = "";
#define ROW(c)                                    \
	fprintf(f, "%s%.12g", sep, (double)d->c); \
	sep = ",";
	SERIES_COLUMNS(ROW)
#undef ROW
	double emech = d->ekin + d->ep + d->es + d->eg;
	fprintf(f, ",%.12g,%.12g,%ld,%ld\n", emech, emech + d->dissipated, d->n_int, d->n_surf);
	fflush(f);
}

static void vtk_scalars_d(FILE *f, const char *name, const double *a, size_t n)
{
	fprintf(f, "SCALARS %s double 1\nLOOKUP_TABLE default\n", name);
	for (size_t i = 0; i < n; i++)
		fprintf(f, "%.10g\n", a[i]);
}

static void vtk_scalars_i(FILE *f, const char *name, const int *a, size_t n)
{
	fprintf(f, "SCALARS %s int 1\nLOOKUP_TABLE default\n", name);
	for (size_t i = 0; i < n; i++)
		fprintf(f, "%d\n", a[i]);
}

int output_vtk(const struct sim *s, const char *path, struct mpf_error *err)
{
	const struct particles *P = &s->P;
	struct output_file o;
	if (output_open(&o, path, err))
		return MPF_EIO;
	FILE *f = o.f;
	size_t n = P->n;
	fprintf(f, "# vtk DataFile Version 3.0\nmpf snapshot t=%.6f step=%ld case=%s\nASCII\nDATASET POLYDATA\n", s->t,
		s->step, s->c.name);
	fprintf(f, "POINTS %zu double\n", n);
	for (size_t i = 0; i < n; i++)
		fprintf(f, "%.12g %.12g 0\n", P->x[i], P->y[i]);
	fprintf(f, "VERTICES %zu %zu\n", n, 2 * n);
	for (size_t i = 0; i < n; i++)
		fprintf(f, "1 %zu\n", i);
	fprintf(f, "POINT_DATA %zu\n", n);
	vtk_scalars_i(f, "type", P->type, n);
	vtk_scalars_i(f, "surface", P->surface, n);
	vtk_scalars_i(f, "interior", P->interior, n);
	vtk_scalars_d(f, "pressure", P->p, n);
	vtk_scalars_d(f, "eps", P->eps, n);
	vtk_scalars_d(f, "rho_s", P->rhos, n);
	vtk_scalars_d(f, "p_s", P->ps, n);
	vtk_scalars_d(f, "e_s", P->es, n);
	vtk_scalars_d(f, "p_mech", P->pm, n);
	fprintf(f, "VECTORS velocity double\n");
	for (size_t i = 0; i < n; i++)
		fprintf(f, "%.10g %.10g 0\n", P->u[i], P->v[i]);
	return output_commit(&o, err);
}

int output_mkdirs(const char *path)
{
	char tmp[4096];
	snprintf(tmp, sizeof tmp, "%s", path);
	for (char *p = tmp + 1; *p; p++)
		if (*p == '/') {
			*p = 0;
			if (mkdir(tmp, 0777) && errno != EEXIST)
				return -1;
			*p = '/';
		}
	return mkdir(tmp, 0777) && errno != EEXIST ? -1 : 0;
}
