/* SPDX-License-Identifier: GPL-3.0-or-later */
/* vv states film|drop DIR: the states that films and drops end in (docs/findings.md),
   one row per run folder, each folder read through data/ with the lengths of its own
   case (case.txt), and a summary of the rows.
   film: each DIR/<protocol>_s<seed> (make study-film-states) gives its surface stress
     (int p_yy - p_xx dA) / (2 L_x) and surface energy (E_s + E_P) / (2 L_x), L_x the
     width of the case's periodic_x, averaged over [1.5, 2.5] (the window of make verify)
     and over the last 1.0 of the run, and the number of surface particles (mpf's
     `surface` flag) on each face of final.vtk, the faces split at the particles' mean y;
     the summary, one line per protocol: the last 1.0's stress (mean, sd, se) and energy
     (mean, sd) over the runs and how many faces had each surface count (in increasing
     count).
   drop: each DIR/R<R>_s<seed> (make study-drop-states) gives, over the last 1.0 like the
     judge, the surface particles n_surf, n_surf / (2 pi R), P_mech R and
     (E_s + E_P) / (2 pi R), R = sqrt(N l0^2 / pi) with N from run.json and l0 from the
     case; the summary, one line per surface count: if the stress follows the surface's
     density, P_mech R falls as the count rises.
   The summary is computed from the table as written (its six digits), so that it can be
   recomputed from the CSV alone; its lines are sorted. Windows include their ends to
   within 1e-9 (vv_window). */
#include <glob.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "output.h"
#include "vv.h"

/* The run folders DIR/PATTERN (in the glob's order) that hold every one of the files
   named (NULL-ended): g keeps the names, *dirs (malloc'd) points at those kept. */
static int run_dirs(const char *dir, const char *pattern, const char *const *need, glob_t *g, char ***dirs, size_t *n,
		    struct mpf_error *err)
{
	char pat[1200];
	snprintf(pat, sizeof pat, "%s/%s", dir, pattern);
	*n = 0;
	*dirs = NULL;
	int gr = glob(pat, 0, NULL, g);
	if (gr == GLOB_NOMATCH)
		g->gl_pathc = 0;
	else if (gr)
		return mpf_fail(err, MPF_EIO, "%s: cannot list", pat);
	if (!(*dirs = malloc((g->gl_pathc + 1) * sizeof **dirs))) {
		if (g->gl_pathc)
			globfree(g);
		return mpf_fail(err, MPF_ENOMEM, "out of memory");
	}
	for (size_t i = 0; i < g->gl_pathc; i++) {
		int all = 1;
		for (int j = 0; need[j] && all; j++)
			all = vv_has_file(g->gl_pathv[i], need[j]);
		if (all)
			(*dirs)[(*n)++] = g->gl_pathv[i];
	}
	return MPF_OK;
}

static const char *base(const char *path)
{
	const char *s = strrchr(path, '/');
	return s ? s + 1 : path;
}

/* a number as the tables write it (%.6g), "nan" where there is none */
static void cell(FILE *f, const char *sep, double v, int ok)
{
	if (ok)
		fprintf(f, "%s%.6g", sep, v);
	else
		fprintf(f, "%snan", sep);
}

/* The film's stress and energy per length averaged over [t0, t1]; 0 when no sample lies in it. */
static int film_window(const double *const *col, size_t n, double Lx, double t0, double t1, double *stress,
		       double *energy)
{
	size_t i0, i1;
	vv_window(col[0], n, t0, t1, &i0, &i1);
	double s = 0, e = 0;
	for (size_t i = i0; i < i1; i++) {
		s += (col[2][i] - col[1][i]) / (2 * Lx);
		e += (col[3][i] + col[4][i]) / (2 * Lx);
	}
	*stress = s / (double)(i1 - i0);
	*energy = e / (double)(i1 - i0);
	return i1 > i0;
}

/* The surface particles of a snapshot above and below the particles' mean y. */
static int faces(const char *dir, int *top, int *bottom, struct mpf_error *err)
{
	char path[1200];
	snprintf(path, sizeof path, "%s/final.vtk", dir);
	struct data_snap sn;
	int st = data_snap_read(path, &sn, err);
	if (st)
		return st;
	const double *surf = data_snap_field(&sn, "surface", 1);
	if (!surf || !sn.n) {
		data_snap_free(&sn);
		return mpf_fail(err, MPF_EINPUT, "%s: no particles with a 'surface' field", path);
	}
	double my = 0;
	for (size_t i = 0; i < sn.n; i++)
		my += sn.y[i];
	my /= (double)sn.n;
	*top = *bottom = 0;
	for (size_t i = 0; i < sn.n; i++)
		if (surf[i] == 1) {
			if (sn.y[i] > my)
				++*top;
			else
				++*bottom;
		}
	data_snap_free(&sn);
	return MPF_OK;
}

static int film_row(const char *dir, FILE *f, struct mpf_error *err)
{
	struct data_case dc;
	int st = vv_case_read(dir, &dc, err);
	if (st)
		return st;
	double Lx = dc.c.periodic_x[1] - dc.c.periodic_x[0];
	if (!(Lx > 0))
		return mpf_fail(err, MPF_EINPUT, "%s/case.txt: not a periodic film (no periodic_x)", dir);
	int top = 0, bottom = 0;
	if ((st = faces(dir, &top, &bottom, err)))
		return st;
	struct data_series s;
	const char *names[] = { "t", "pixx", "piyy", "es", "ep" };
	const double *col[5];
	if ((st = vv_series_read(dir, &s, names, col, 5, 2, err)))
		return st;
	double t_end = col[0][s.n - 1], s25, e25, sl, el;
	int ok25 = film_window(col, s.n, Lx, 1.5, 2.5, &s25, &e25);
	int okl = film_window(col, s.n, Lx, t_end - 1, t_end, &sl, &el);
	data_series_free(&s);
	const char *b = base(dir), *us = strstr(b, "_s");
	for (const char *p = us; p; p = strstr(p + 1, "_s"))
		us = p; /* the protocol is the name up to its last "_s", the seed after it */
	fprintf(f, "%.*s,%s", (int)(us - b), b, us + 2);
	cell(f, ",", t_end, 1);
	cell(f, ",", s25, ok25);
	cell(f, ",", e25, ok25);
	cell(f, ",", sl, okl);
	cell(f, ",", el, okl);
	fprintf(f, ",%d,%d\n", top, bottom);
	return MPF_OK;
}

static int drop_row(const char *dir, FILE *f, struct mpf_error *err)
{
	double R;
	int st = vv_drop_radius(dir, &R, err);
	if (st)
		return st;
	double L = 2 * M_PI * R;
	struct data_series s;
	const char *names[] = { "t", "n_surf", "pm_int", "es", "ep" };
	const double *col[5];
	if ((st = vv_series_read(dir, &s, names, col, 5, 2, err)))
		return st;
	size_t i0, i1;
	double t1 = col[0][s.n - 1], a = 0, b = 0, c = 0;
	vv_window(col[0], s.n, t1 - 1, t1, &i0, &i1);
	for (size_t i = i0; i < i1; i++) {
		a += col[1][i];
		b += col[2][i];
		c += col[3][i] + col[4][i];
	}
	double k = (double)(i1 - i0);
	data_series_free(&s);
	fprintf(f, "%s,%.6g,%.6g,%.6g,%.6g\n", base(dir), a / k, a / k / L, b / k * R, c / k / L);
	return MPF_OK;
}

static int cmp_str(const void *a, const void *b)
{
	return strcmp(*(char *const *)a, *(char *const *)b);
}

static int cmp_num(const void *a, const void *b)
{
	double x = atof(*(char *const *)a), y = atof(*(char *const *)b);
	return x < y ? -1 : x > y;
}

/* mean and sd of column c over the rows r of t whose cell in column key is k */
static double group_mean(const struct data_text *t, int key, const char *k, int c, int *n, double *sd)
{
	double s = 0, q = 0;
	*n = 0;
	for (size_t r = 0; r < t->n; r++)
		if (!strcmp(data_text_get(t, r, key), k)) {
			double v = data_text_num(t, r, c);
			s += v;
			q += v * v;
			++*n;
		}
	double m = s / *n;
	*sd = *n > 1 ? sqrt((q - *n * m * m) / (*n - 1)) : 0;
	return m;
}

/* One summary line of the group k (a protocol, or a surface count) of t, malloc'd. */
static char *summary_line(const struct data_text *t, int film, const char *k, const char **fc, size_t nfc)
{
	int key = data_text_col(t, film ? "protocol" : "n_surf"), n;
	double sd, sde, m = group_mean(t, key, k, data_text_col(t, film ? "stress_last1" : "p_mech_R"), &n, &sd);
	double e = group_mean(t, key, k, data_text_col(t, film ? "energy_last1" : "energy_per_length"), &n, &sde);
	char *buf = NULL;
	size_t len = 0;
	FILE *f = open_memstream(&buf, &len);
	if (!f)
		return NULL;
	if (film) {
		fprintf(f,
			"%s (%d runs): stress over the last 1.0 %.4f, sd %.4f, se %.4f; energy %.5f, sd %.5f; faces:",
			k, n, m, sd, sd / sqrt(n), e, sde);
		int ft = data_text_col(t, "surface_top"), fb = data_text_col(t, "surface_bottom");
		for (size_t j = 0; j < nfc; j++) {
			int c = 0;
			for (size_t r = 0; r < t->n; r++)
				if (!strcmp(data_text_get(t, r, key), k))
					c += !strcmp(data_text_get(t, r, ft), fc[j]) +
					     !strcmp(data_text_get(t, r, fb), fc[j]);
			if (c)
				fprintf(f, " %d with %s surface particles", c, fc[j]);
		}
	} else {
		/* the surface per length of the group's last row */
		double d = NAN;
		for (size_t r = 0; r < t->n; r++)
			if (!strcmp(data_text_get(t, r, key), k))
				d = data_text_num_named(t, r, "surface_per_length");
		fprintf(f, "n_surf %s (%.2f /m, %d runs): P_mech R %.4f, sd %.4f; energy per length %.5f", k, d, n, m,
			sd, e);
	}
	fclose(f);
	return buf;
}

/* The first row of each distinct cell of column c, the cells in *cells (their count returned). */
static size_t distinct(const struct data_text *t, int c, const char **cells)
{
	size_t n = 0;
	for (size_t r = 0; r < t->n; r++) {
		const char *x = data_text_get(t, r, c);
		size_t j = 0;
		while (j < n && strcmp(cells[j], x))
			j++;
		if (j == n)
			cells[n++] = x;
	}
	return n;
}

/* The summary lines of the table at path (film or drop), sorted, to the file txt and to out. */
static int summarise(const char *path, const char *txt, int film, FILE *out, struct mpf_error *err)
{
	struct data_text t;
	int st = data_text_read(path, &t, err);
	if (st)
		return st;
	const char **keys = calloc(t.n + 1, sizeof *keys), **fc = calloc(2 * t.n + 1, sizeof *fc);
	char **line = calloc(t.n + 1, sizeof *line);
	size_t ng = 0, nfc = 0;
	if (!keys || !fc || !line) {
		st = mpf_fail(err, MPF_ENOMEM, "out of memory");
		goto done;
	}
	ng = distinct(&t, data_text_col(&t, film ? "protocol" : "n_surf"), keys);
	if (film) { /* the faces' surface counts, in increasing count */
		nfc = distinct(&t, data_text_col(&t, "surface_top"), fc);
		const char **more = fc + nfc;
		size_t nb = distinct(&t, data_text_col(&t, "surface_bottom"), more);
		for (size_t j = 0; j < nb; j++) {
			size_t i = 0;
			while (i < nfc && strcmp(fc[i], more[j]))
				i++;
			if (i == nfc)
				fc[nfc++] = more[j];
		}
		qsort(fc, nfc, sizeof *fc, cmp_num);
	}
	for (size_t i = 0; i < ng; i++)
		if (!(line[i] = summary_line(&t, film, keys[i], fc, nfc))) {
			st = mpf_fail(err, MPF_ENOMEM, "out of memory");
			goto done;
		}
	qsort(line, ng, sizeof *line, cmp_str);
	struct output_file o;
	if ((st = output_open(&o, txt, err)))
		goto done;
	for (size_t i = 0; i < ng; i++) {
		fprintf(o.f, "%s\n", line[i]);
		fprintf(out, "%s\n", line[i]);
	}
	st = output_commit(&o, err);
done:
	for (size_t i = 0; line && i < ng; i++)
		free(line[i]);
	free(line);
	free(fc);
	free(keys);
	data_text_free(&t);
	return st;
}

int vv_states(const char *dir, int film, FILE *summary, size_t *nruns, struct mpf_error *err)
{
	static const char *const need_film[] = { "run.json", "series.csv", "final.vtk", NULL };
	static const char *const need_drop[] = { "run.json", "series.csv", NULL };
	const char *what = film ? "film_states" : "drop_states";
	glob_t g;
	char **dirs;
	size_t n;
	int st = run_dirs(dir, film ? "*_s*" : "R*_s*", film ? need_film : need_drop, &g, &dirs, &n, err);
	if (st)
		return st;
	char path[1200], txt[1200];
	snprintf(path, sizeof path, "%s/%s.csv", dir, what);
	snprintf(txt, sizeof txt, "%s/%s.txt", dir, what);
	struct output_file o;
	if (!(st = output_open(&o, path, err))) {
		fputs(film ? "protocol,seed,t_end,stress_1.5_2.5,energy_1.5_2.5,stress_last1,energy_last1,"
			     "surface_top,surface_bottom\n"
			   : "run,n_surf,surface_per_length,p_mech_R,energy_per_length\n",
		      o.f);
		for (size_t i = 0; i < n && !st; i++)
			st = film ? film_row(dirs[i], o.f, err) : drop_row(dirs[i], o.f, err);
		if (st)
			output_discard(&o);
		else
			st = output_commit(&o, err);
	}
	free(dirs);
	if (g.gl_pathc)
		globfree(&g);
	if (nruns)
		*nruns = n;
	return st ? st : summarise(path, txt, film, summary, err);
}

/* vv states film|drop DIR: the summary to stdout; 0, or 2 with the message */
int vv_states_main(int argc, char **argv)
{
	if (argc != 4 || (strcmp(argv[2], "film") && strcmp(argv[2], "drop"))) {
		fprintf(stderr, "vv states: expected film or drop and a folder (vv states film|drop DIR)\n");
		return 2;
	}
	struct mpf_error err = { 0 };
	if (vv_states(argv[3], !strcmp(argv[2], "film"), stdout, NULL, &err)) {
		fprintf(stderr, "vv states: %s\n", err.msg);
		return 2;
	}
	return 0;
}
