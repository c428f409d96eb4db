/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Another code's runs (docs/foreign.md). A foreign run folder brings run.json and legacy
   VTK snapshots: positions, a type per point and, where an estimate needs it, the code's
   own pressure. What the suite's solver writes into series.csv itself (the drop's radii,
   the interior pressure, the surface counts) is derived here from the snapshots by the
   solver's own functions (sim_shape_of; rho_s and the flags of sim_flags_of), so that the
   folder becomes a suite run folder and the benchmark's judge reads it as it reads the
   suite's runs: one judge, no second formula. A folder of the suite's own solver (it has
   mpf's case.txt) is judged as it is, so that one judgement holds both codes' drops. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "diagnostics.h"
#include "operators.h"
#include "output.h"
#include "sim.h"
#include "vv.h"

/* The doc that says what a run must bring, named in every error about a missing piece. */
#define FOREIGN_DOC "docs/foreign.md"

int vv_peer_flags(const struct vv_case *vc, const struct data_snap *s, const double *type, double *surface,
		  double *interior, struct mpf_error *err)
{
	const struct case_params *c = &vc->c;
	struct kernel k;
	kernel_init(&k, c->l0, c->re, c->res, c->mass / pow(c->l0, MPF_DIM),
		    c->normalisation ? KERNEL_NORM_N0 : KERNEL_NORM_M0, c->ns0_self);
	struct periodic pb = { c->periodic_x[1] > c->periodic_x[0], c->periodic_x[0],
			       c->periodic_x[1] - c->periodic_x[0] };
	struct particles P;
	struct nlist nl;
	nlist_init(&nl);
	size_t *at = malloc((s->n ? s->n : 1) * sizeof *at); /* particle index -> point */
	int st = particles_alloc(&P, s->n ? s->n : 1);
	if (st || !at) {
		free(at);
		if (!st)
			particles_free(&P);
		return mpf_fail(err, MPF_ENOMEM, "out of memory");
	}
	/* the solver's order: fluid first, then walls; another fluid is not counted */
	for (int pass = 0; pass < 2; pass++)
		for (size_t i = 0; i < s->n; i++)
			if (type[i] == (pass ? VV_PEER_WALL : VV_PEER_FLUID)) {
				at[P.n] = i;
				particles_push(&P, s->x[i], s->y[i], 0, 0, pass ? PARTICLE_WALL : PARTICLE_FLUID);
			}
	st = nlist_build(&nl, &P, k.res, &pb, err);
	if (!st) {
		ops_surface_density_of(&nl, &k, P.n, P.rhos);
		sim_flags_of(&P, &nl, c->surface_threshold * k.rho0, k.res);
		for (size_t i = 0; i < s->n; i++) {
			surface[i] = 0;
			if (interior)
				interior[i] = 0;
		}
		for (size_t q = 0; q < P.n; q++) {
			surface[at[q]] = P.surface[q];
			if (interior)
				interior[at[q]] = P.interior[q];
		}
	}
	nlist_free(&nl);
	particles_free(&P);
	free(at);
	return st;
}

/* The columns derived per method; the shape's always. */
static const char series_head[] = "t,rx,ry,rx_edge,ry_edge,xc,yc,p_int,p_layer,p_all,vmax,n_int,n_surf";

/* One snapshot's row of series.csv; *nfluid its count of the case's fluid. */
static int snap_row(const struct vv_case *vc, const char *path, int pressure, FILE *f, double *t, size_t *nfluid,
		    size_t *npoints, struct mpf_error *err)
{
	struct data_snap s;
	int st = data_snap_read(path, &s, err);
	if (st)
		return st;
	const double *type = data_snap_field(&s, "type", 1), *p = data_snap_field(&s, "pressure", 1);
	const double *vel = data_snap_field(&s, "velocity", 3);
	double *xy = NULL, *flags = NULL;
	size_t nf = 0;
	*t = s.t;
	*npoints = s.n;
	if (!isfinite(s.t)) {
		st = mpf_fail(err, MPF_EIO, "%s: no time: the title line (line 2) must hold t=<time> (%s)", path,
			      FOREIGN_DOC);
		goto done;
	}
	if (!type) {
		st = mpf_fail(err, MPF_EIO,
			      "%s: no field 'type' (SCALARS type: %d the benchmark's fluid, %d wall, "
			      "%d another fluid; %s)",
			      path, VV_PEER_FLUID, VV_PEER_WALL, VV_PEER_OTHER, FOREIGN_DOC);
		goto done;
	}
	if (pressure && !p) {
		st = mpf_fail(err, MPF_EIO, "%s: no field 'pressure': method %s needs the code's own pressure (%s)",
			      path, vc->method, FOREIGN_DOC);
		goto done;
	}
	for (size_t i = 0; i < s.n; i++) {
		if (type[i] != VV_PEER_FLUID && type[i] != VV_PEER_WALL && type[i] != VV_PEER_OTHER) {
			st = mpf_fail(err, MPF_EIO,
				      "%s: point %zu has type %g: expected %d (fluid), %d (wall) or %d "
				      "(another fluid) (%s)",
				      path, i, type[i], VV_PEER_FLUID, VV_PEER_WALL, VV_PEER_OTHER, FOREIGN_DOC);
			goto done;
		}
		nf += type[i] == VV_PEER_FLUID;
	}
	*nfluid = nf;
	if (!nf) {
		st = mpf_fail(err, MPF_EIO, "%s: no point of type %d (the benchmark's fluid)", path, VV_PEER_FLUID);
		goto done;
	}
	if (!(xy = malloc(2 * nf * sizeof *xy)) || (pressure && !(flags = malloc(2 * s.n * sizeof *flags)))) {
		st = mpf_fail(err, MPF_ENOMEM, "out of memory");
		goto done;
	}
	double vmax = vel ? 0.0 : NAN;
	for (size_t i = 0, q = 0; i < s.n; i++)
		if (type[i] == VV_PEER_FLUID) {
			xy[q] = s.x[i];
			xy[nf + q++] = s.y[i];
			if (vel)
				vmax = fmax(vmax, hypot(vel[3 * i], vel[3 * i + 1]));
		}
	struct sim_shape sh;
	sim_shape_of(xy, xy + nf, nf, &sh);
	fprintf(f, "%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g", s.t, sh.rx, sh.ry, sh.rx_edge, sh.ry_edge, sh.xc,
		sh.yc);
	if (pressure) {
		/* sim_diagnose's averages over the flags of the solver's rule */
		double *surf = flags, *in = flags + s.n, pint = 0, play = 0, pall = 0;
		long nint = 0, nlay = 0, nsurf = 0;
		if ((st = vv_peer_flags(vc, &s, type, surf, in, err)))
			goto done;
		for (size_t i = 0; i < s.n; i++)
			if (type[i] == VV_PEER_FLUID) {
				pall += p[i];
				if (in[i] != 0) {
					pint += p[i];
					nint++;
				} else {
					play += p[i];
					nlay++;
				}
				nsurf += surf[i] != 0;
			}
		fprintf(f, ",%.12g,%.12g,%.12g,%.12g,%ld,%ld\n", nint ? pint / nint : NAN, nlay ? play / nlay : NAN,
			pall / nf, vmax, nint, nsurf);
	} else {
		fprintf(f, ",nan,nan,nan,%.12g,0,0\n", vmax);
	}
done:
	free(xy);
	free(flags);
	data_snap_free(&s);
	return st;
}

/* A run folder of the suite's own solver: mpf writes case.txt, a foreign run brings none. */
static int suite_run(const struct vv_run *r)
{
	char path[700];
	snprintf(path, sizeof path, "%s/case.txt", r->dir);
	return access(path, F_OK) == 0;
}

int vv_peer_derive(const struct vv_case *vc, struct vv_run *r, struct mpf_error *err)
{
	if (r->found && suite_run(r))
		return MPF_OK;
	if (!r->found)
		return mpf_fail(err, MPF_EIO,
				"%s/run.json: missing: a run brings run.json with its status and the "
				"time it reached, t (%s)",
				r->dir, FOREIGN_DOC);
	int pressure = !strcmp(vc->method, "laplace");
	if (strcmp(vc->method, "oscillation") && strcmp(vc->method, "menisci") && !pressure)
		return mpf_fail(err, MPF_EINPUT,
				"%s: method %s: not judged on another code's runs (oscillation, "
				"laplace and menisci are; %s)",
				vc->path, vc->method, FOREIGN_DOC);
	char **paths;
	size_t np;
	int st = data_snap_list(r->dir, &paths, &np, err);
	if (st)
		return st;
	if (np < 2) {
		data_paths_free(paths, np);
		return mpf_fail(err, MPF_EIO, "%s: %s snapshot (snap_*.vtk): a run brings one per output time (%s)",
				r->dir, np ? "one" : "no", FOREIGN_DOC);
	}
	char path[700];
	snprintf(path, sizeof path, "%s/series.csv", r->dir);
	struct output_file o;
	if ((st = output_open(&o, path, err))) {
		data_paths_free(paths, np);
		return st;
	}
	fprintf(o.f, "%s\n", series_head);
	double last = -INFINITY;
	for (size_t k = 0; k < np && !st; k++) {
		double t;
		size_t nf = 0, n = 0;
		st = snap_row(vc, paths[k], pressure, o.f, &t, &nf, &n, err);
		if (!st && !(t > last))
			st = mpf_fail(err, MPF_EIO, "%s: t = %g does not follow the previous snapshot's %g", paths[k],
				      t, last);
		if (!st && k == 0) {
			r->fluid = (long)nf;
			r->particles = (long)n;
		}
		last = t;
	}
	data_paths_free(paths, np);
	if (st) {
		output_discard(&o);
		return st;
	}
	return output_commit(&o, err);
}

void vv_peer_report(const struct vv_case *vc, const struct vv_run *runs, int nruns, struct vv_bench *b)
{
	if (nruns > 0 && runs[0].found && suite_run(&runs[0]))
		return;
	vv_put_text(b, "runs_of", "another code (%s): series.csv derived from its snapshots", FOREIGN_DOC);
	vv_put_text(b, "energy_route", "not applicable: it needs the suite's potential (E_s, E_P)");
	if (vc->rho_outer > 0)
		vv_put(b, "density_outer", vc->rho_outer);
	if (!isfinite(vc->sigma_input))
		return;
	vv_put(b, "sigma_input", vc->sigma_input);
	vv_put(b, "sigma_over_input", b->sigma / vc->sigma_input);
	vv_put(b, "sigma_over_input_err", b->sigma_err / vc->sigma_input);
	const struct vv_item *rho = vv_get(b, "density"), *R = vv_get(b, "radius_equivalent");
	if (!strcmp(vc->method, "oscillation") && rho && R)
		vv_put(b, "period_input", vv_eq12_period(vc->sigma_input, rho->v + vc->rho_outer, R->v));
}
