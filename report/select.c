/* SPDX-License-Identifier: GPL-3.0-or-later */
/* report-values, selecting runs and data: which run folder and which snapshots each
   figure uses (select.csv), the thinned droplet of Fig. 1 and the menisci of Fig. 8. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "values.h"

/* ------------------------------------------------------------------ run folders */

struct snaps {
	int n;
	char **path;
	double *t;
};

static void snaps_free(struct snaps *s)
{
	free_list(s->path, s->n);
	free(s->t);
	memset(s, 0, sizeof *s);
}

/* initial.vtk (t = 0), the snap_*.vtk in time order, and final.vtk if it is later. */
static void snaps_list(const char *dir, struct snaps *s)
{
	memset(s, 0, sizeof *s);
	int n;
	char **names = list_dir(dir, &n);
	s->path = calloc((size_t)n + 3, sizeof *s->path);
	s->t = calloc((size_t)n + 3, sizeof *s->t);
	if (!s->path || !s->t) {
		free_list(names, n);
		return;
	}
	char p[PATHLEN];
	sfmt(p, sizeof p, "%s/initial.vtk", dir);
	if (exists(p)) {
		s->path[s->n] = strdup(p);
		s->t[s->n++] = 0;
	}
	for (int i = 0; i < n; i++) {
		size_t len = strlen(names[i]);
		if (strncmp(names[i], "snap_", 5) || len < 9 || strcmp(names[i] + len - 4, ".vtk"))
			continue;
		sfmt(p, sizeof p, "%s/%s", dir, names[i]);
		double t = data_snap_time(p);
		if (!isfinite(t) || (s->n && t <= s->t[s->n - 1]))
			continue; /* names are zero-padded steps: sorted by name is by time */
		s->path[s->n] = strdup(p);
		s->t[s->n++] = t;
	}
	sfmt(p, sizeof p, "%s/final.vtk", dir);
	double t = data_snap_time(p);
	if (isfinite(t) && (!s->n || t > s->t[s->n - 1])) {
		s->path[s->n] = strdup(p);
		s->t[s->n++] = t;
	}
	free_list(names, n);
}

/* The radius in a variant name "R<r>_...", NaN if none. */
static double variant_radius(const char *v)
{
	if (v[0] != 'R')
		return NAN;
	char *end;
	double r = strtod(v + 1, &end);
	return end != v + 1 && (*end == '_' || *end == 0) ? r : NAN;
}

/* Realisation 1 of the plain runs: a name "s1", "s1_..." or "R<r>_s1..." */
static int is_first_realisation(const char *v)
{
	const char *p = v;
	if (isfinite(variant_radius(v)))
		p = strchr(v, '_') + 1;
	return p[0] == 's' && p[1] == '1' && (p[2] == 0 || p[2] == '_');
}

/* The run folder a figure uses: realisation 1 (of the largest radius if want_largest),
   else the first folder in name order that has a series.csv. "" if none. */
void pick_run(const char *out, const char *cas, int want_largest, char *dir, size_t cap)
{
	char base[PATHLEN];
	sfmt(base, sizeof base, "%s/runs/%s", out, cas);
	int n;
	char **v = list_dir(base, &n);
	int best = -1, any = -1;
	double rbest = -1;
	for (int i = 0; i < n; i++) {
		char p[PATHLEN];
		sfmt(p, sizeof p, "%s/%s/series.csv", base, v[i]);
		if (!exists(p))
			sfmt(p, sizeof p, "%s/%s/final.vtk", base, v[i]);
		if (!exists(p))
			continue;
		if (any < 0)
			any = i;
		if (!is_first_realisation(v[i]))
			continue;
		double r = variant_radius(v[i]);
		if (best < 0 || (want_largest && isfinite(r) && r > rbest)) {
			best = i;
			rbest = isfinite(r) ? r : rbest;
		}
	}
	if (best < 0)
		best = any;
	dir[0] = 0;
	if (best >= 0)
		sfmt(dir, cap, "%s/%s", base, v[best]);
	free_list(v, n);
}

/* Indices of the snapshots nearest to t0 + k (t1 - t0) / (m - 1), k = 0..m-1, without
   repeats; returns how many. */
static int pick_times(const struct snaps *s, double t0, double t1, int m, int *idx)
{
	int k = 0;
	for (int j = 0; j < m && s->n; j++) {
		double target = m > 1 ? t0 + j * (t1 - t0) / (m - 1) : t0;
		int best = 0;
		for (int i = 1; i < s->n; i++)
			if (fabs(s->t[i] - target) < fabs(s->t[best] - target))
				best = i;
		if (k == 0 || best != idx[k - 1])
			idx[k++] = best;
	}
	return k;
}

/* select.csv: the folders and snapshots the figures use, as key,value rows that
   figures/figures.sh looks up (a key is missing when its figure has nothing to show);
   fig1.vtk; menisci data. */
void write_select(struct ctx *c)
{
	FILE *f = open_out(c->data, "select.csv");
	if (!f)
		return;
	fputs("# written by report-values: the run folders and snapshots of the figures (a list's items are\n"
	      "# separated by blanks: figures.sh takes paths without blanks)\nkey,value\n",
	      f);
	fprintf(f, "drop_dir,%s\npress_dir,%s\nrise_dir,%s\n", c->dir_drop, c->dir_press, c->dir_rise);

	/* Fig. 2: nine snapshots over one period from t = 0 (the fitted period, else
	   Eq. (12) with the paper's sigma). */
	struct snaps s;
	snaps_list(c->dir_drop, &s);
	double T = jnum(jpath(bench(c, 0), "period"));
	const char *Tsrc = "the fitted period";
	if (!isfinite(T) || T <= 0) {
		T = jnum(jpath(bench(c, 0), "paper_period"));
		Tsrc = "no fitted period: Eq. (12) with the paper's sigma";
	}
	int idx[16], m = s.n ? pick_times(&s, 0, T, 9, idx) : 0;
	double ext = 0;
	fputs("fig2_snaps,", f);
	for (int k = 0; k < m; k++) {
		fprintf(f, "%s%s", k ? " " : "", s.path[idx[k]]);
		struct data_snap p;
		if (load_snap(s.path[idx[k]], &p) == 0) {
			double xc = 0, yc = 0;
			for (size_t i = 0; i < p.n; i++) {
				xc += p.x[i];
				yc += p.y[i];
			}
			xc /= p.n;
			yc /= p.n;
			for (size_t i = 0; i < p.n; i++) {
				ext = fmax(ext, fabs(p.x[i] - xc));
				ext = fmax(ext, fabs(p.y[i] - yc));
			}
			data_snap_free(&p);
		}
	}
	fprintf(f, "\nfig2_period,%.4g\nfig2_period_source,%s\n", T, Tsrc);
	ext = ext > 0 ? 1.06 * ext + 0.01 : 0.4;
	fprintf(f, "fig2_view,%.6g %.6g %.6g %.6g\n", -ext, -ext, ext, ext);
	snaps_free(&s);

	/* Fig. 1: the initial droplet thinned to every other lattice site, so that the
	   arrows can be seen. */
	char p[PATHLEN];
	sfmt(p, sizeof p, "%s/initial.vtk", c->dir_drop);
	struct data_snap in;
	if (c->dir_drop[0] && load_snap(p, &in) == 0 && data_snap_field(&in, "velocity", 3)) {
		const double *u = data_snap_field(&in, "velocity", 3), *ty = data_snap_field(&in, "type", 1);
		double l0 = 0.01, xmin = in.x[0], ymin = in.y[0], umax = 0, ext1 = 0;
		const char *l0s = c->have_case ? data_case_get(&c->casekv, "l0") : NULL;
		if (l0s)
			l0 = atof(l0s);
		for (size_t i = 0; i < in.n; i++) {
			xmin = fmin(xmin, in.x[i]);
			ymin = fmin(ymin, in.y[i]);
		}
		int keep = 0;
		char *sel = calloc((size_t)in.n, 1);
		for (size_t i = 0; sel && i < in.n; i++) {
			long ix = lround((in.x[i] - xmin) / l0), iy = lround((in.y[i] - ymin) / l0);
			if (ix % 2 == 0 && iy % 2 == 0) {
				sel[i] = 1;
				keep++;
			}
			umax = fmax(umax, hypot(u[3 * i], u[3 * i + 1]));
			ext1 = fmax(ext1, fmax(fabs(in.x[i]), fabs(in.y[i])));
		}
		/* the kept sites as a snapshot of their own, written through the data layer */
		size_t nk = (size_t)keep ? (size_t)keep : 1;
		struct data_snap out = { .t = 0.0,
					 .step = -1,
					 .n = (size_t)keep,
					 .nfield = 2,
					 .fname = { "type", "velocity" },
					 .ncomp = { 1, 3 } };
		out.x = malloc(nk * sizeof *out.x);
		out.y = malloc(nk * sizeof *out.y);
		out.f[0] = malloc(nk * sizeof *out.f[0]);
		out.f[1] = malloc(3 * nk * sizeof *out.f[1]);
		int wrote = 0;
		if (sel && out.x && out.y && out.f[0] && out.f[1]) {
			size_t k = 0;
			for (size_t i = 0; i < in.n; i++)
				if (sel[i]) {
					out.x[k] = in.x[i];
					out.y[k] = in.y[i];
					out.f[0][k] = ty ? ty[i] : 0;
					out.f[1][3 * k] = u[3 * i];
					out.f[1][3 * k + 1] = u[3 * i + 1];
					out.f[1][3 * k + 2] = 0;
					k++;
				}
			char vp[PATHLEN], title[PATHLEN + 64];
			struct mpf_error we = { 0 };
			sfmt(vp, sizeof vp, "%s/fig1.vtk", c->data);
			sfmt(title, sizeof title, "fig1: every other site of %s", p);
			if (data_snap_write(vp, &out, title, &we))
				fprintf(stderr, "report-values: %s\n", we.msg);
			else
				wrote = 1;
		}
		free(out.x);
		free(out.y);
		free(out.f[0]);
		free(out.f[1]);
		if (wrote) {
			/* the longest arrow about 1.8 l0 long, the scale rounded down to 1, 2 or 5
			   times a power of ten so that the title can say it plainly */
			double scale = umax > 0 ? 1.8 * l0 / umax : 1;
			double dec = pow(10, floor(log10(scale))), mant = scale / dec;
			scale = (mant >= 5 ? 5 : mant >= 2 ? 2 : 1) * dec;
			fprintf(f, "fig1_scale,%.3g\nfig1_umax,%.6g\nfig1_view,%.6g %.6g %.6g %.6g\nfig1_radius,%.6g\n",
				scale, umax, -ext1 - 3 * l0, -ext1 - 3 * l0, ext1 + 3 * l0, ext1 + 3 * l0, 0.3 * l0);
		}
		free(sel);
		data_snap_free(&in);
	}

	/* Fig. 7: six snapshots from t = 0 to equilibrium, the last snapshot (the run ends by
	   its equilibrium rule). Fig. 8: the last one. */
	snaps_list(c->dir_rise, &s);
	double teq = s.n ? s.t[s.n - 1] : 0;
	m = s.n ? pick_times(&s, 0, teq, 6, idx) : 0;
	fputs("fig7_snaps,", f);
	for (int k = 0; k < m; k++)
		fprintf(f, "%s%s", k ? " " : "", s.path[idx[k]]);
	fputc('\n', f);
	fclose(f);

	/* Fig. 8 data: surface particles and walls of the last snapshot. */
	struct data_snap last;
	if (s.n && load_snap(s.path[s.n - 1], &last) == 0) {
		const double *ty = data_snap_field(&last, "type", 1), *sf = data_snap_field(&last, "surface", 1);
		FILE *a = open_out(c->data, "menisci_surface.dat"), *w = open_out(c->data, "menisci_walls.dat");
		if (a && w) {
			fprintf(a, "# x [m]  y [m]: surface fluid particles of %s (t = %g)\n", s.path[s.n - 1], last.t);
			fputs("# x [m]  y [m]: wall particles\n", w);
			for (size_t i = 0; i < last.n; i++) {
				int wall = ty && ty[i] > 0.5;
				if (wall)
					fprintf(w, "%.8g %.8g\n", last.x[i], last.y[i]);
				else if (sf && sf[i] > 0.5)
					fprintf(a, "%.8g %.8g\n", last.x[i], last.y[i]);
			}
		}
		if (a)
			fclose(a);
		if (w)
			fclose(w);
		data_snap_free(&last);
	}
	snaps_free(&s);
}
