/* SPDX-License-Identifier: GPL-3.0-or-later */
/* vv settling OUT DIR... and vv protocol OUT LONG DIR...: the two studies of the settling
   protocol of the static benchmarks (make study-settling, make study-protocol), each run
   folder read through data/.
   settling: how the capillary-pressure sigma moves with the averaging window. For the
     windows [t1 - 1, t1], t1 = 2, 4, 6, 8, and the pressures p_int (Eq. (6)) and pm_int
     (the virial): each run's mean pressure over the window, at R = sqrt(N l0^2 / pi) with
     N from run.json and l0 from the run's case.txt; the runs grouped by R to three
     decimals (one group per nominal radius), the mean over a group's runs, and the
     unweighted line P_in = sigma / R + c through the groups (fit_line, unit weights, so
     that two radii make a line). One row per window and pressure with two radii or more,
     with P_in R per radius, into OUT/settling.csv and to stdout; folders without
     series.csv, and runs without a sample in a window, are left out of it. A run's mean
     and radius enter to six digits.
   protocol: does the protocol change the equilibrium it reaches? For the long run LONG
     (without the protocol) and each protocol run DIR, over the last 1.0 of the run: the
     mean of pm_int, its standard error from 10 consecutive blocks of the window's samples
     (sqrt(sum (block mean - mean)^2 / 90)) and its drift (vv_drift), one row each into
     OUT/protocol.csv (LONG as long_t<its end>, DIR as protocol_<its name>); then from the
     table as written the summary line into OUT/protocol.txt and to stdout: the protocol
     runs' mean and sd, the long run's value and se, and their difference in units of
     sqrt(sd^2 + sd^2 / n + se_long^2) (a protocol run's scatter about the mean, the
     mean's own error and the long run's).
   Windows include their ends to within 1e-9 (vv_window). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "fit.h"
#include "output.h"
#include "vv.h"

#define NBLOCKS 10

static const double window_end[] = { 2, 4, 6, 8 };
#define NWIN (sizeof window_end / sizeof window_end[0])
static const char *const pressure[] = { "p_int", "pm_int" }, *const measure[] = { "Eq6", "virial" };
#define NP 2

/* v as printf's fmt writes it, read back */
static double as_written(const char *fmt, double v)
{
	char b[64];
	snprintf(b, sizeof b, fmt, v);
	return strtod(b, NULL);
}

/* one run's mean pressure over one window, at its radius */
struct point {
	double R, p;
	char line[64]; /* "R p" to six digits: the order of runs of one radius */
};
struct points {
	struct point *p;
	size_t n;
};

static int cmp_point(const void *a, const void *b)
{
	const struct point *x = a, *y = b;
	if (x->R != y->R)
		return x->R < y->R ? -1 : 1;
	return strcmp(x->line, y->line);
}

/* The means of one run folder over every window and pressure into pts. */
static int settling_run(const char *dir, struct points *pts, struct mpf_error *err)
{
	double R;
	int st = vv_drop_radius(dir, &R, err);
	if (st)
		return st;
	struct data_series s;
	const char *names[] = { "t", pressure[0], pressure[1] };
	const double *col[1 + NP];
	if ((st = vv_series_read(dir, &s, names, col, 1 + NP, 0, err)))
		return st;
	for (size_t w = 0; w < NWIN; w++) {
		size_t i0, i1;
		vv_window(col[0], s.n, window_end[w] - 1, window_end[w], &i0, &i1);
		for (int c = 0; c < NP && i1 > i0; c++) {
			struct points *q = &pts[w * NP + c];
			struct point *pt = &q->p[q->n++];
			pt->R = as_written("%.6g", R);
			pt->p = as_written("%.6g", vv_mean(col[1 + c] + i0, (int)(i1 - i0), NULL));
			snprintf(pt->line, sizeof pt->line, "%.6g %.6g", R, pt->p);
		}
	}
	data_series_free(&s);
	return MPF_OK;
}

/* The row of one window and pressure: the groups' means and the line through them. */
static int settling_row(FILE *f, double t1, const char *what, struct points *q, struct mpf_error *err)
{
	qsort(q->p, q->n, sizeof *q->p, cmp_point);
	size_t n = q->n + 1, m = 0;
	double *x = malloc(5 * n * sizeof *x), *y = x + n, *w = y + n, *Rg = w + n, *grp = Rg + n;
	if (!x)
		return mpf_fail(err, MPF_ENOMEM, "out of memory");
	for (size_t i = 0, k; i < q->n; i += k, m++) {
		Rg[m] = as_written("%.3f", q->p[i].R);
		for (k = 0; i + k < q->n && as_written("%.3f", q->p[i + k].R) == Rg[m]; k++)
			grp[k] = q->p[i + k].p;
		y[m] = vv_mean(grp, (int)k, NULL);
		x[m] = 1 / Rg[m];
		w[m] = 1;
	}
	struct fit_line fl;
	if (m >= 2 && fit_line(x, y, w, m, &fl) == FIT_SUCCESS) {
		fprintf(f, "%g,%s,%.4f,%.4f", t1, what, fl.slope, fl.intercept);
		for (size_t g = 0; g < m; g++)
			fprintf(f, ",%.3f:%.4f", Rg[g], y[g] * Rg[g]);
		fputc('\n', f);
	}
	free(x);
	return MPF_OK;
}

/* text to path and to echo */
static int write_both(const char *path, const char *text, FILE *echo, struct mpf_error *err)
{
	struct output_file o;
	int st = output_open(&o, path, err);
	if (st)
		return st;
	fputs(text, o.f);
	if (echo)
		fputs(text, echo);
	return output_commit(&o, err);
}

int vv_settling(const char *out, const char *const *dirs, int ndirs, FILE *echo, struct mpf_error *err)
{
	struct points pts[NWIN * NP] = { { 0 } };
	char *buf = NULL, path[1200];
	size_t len = 0;
	int st = MPF_OK;
	for (size_t j = 0; j < NWIN * NP && !st; j++)
		if (!(pts[j].p = malloc(((size_t)ndirs + 1) * sizeof *pts[j].p)))
			st = mpf_fail(err, MPF_ENOMEM, "out of memory");
	for (int i = 0; i < ndirs && !st; i++)
		if (vv_has_file(dirs[i], "series.csv"))
			st = settling_run(dirs[i], pts, err);
	FILE *f = st ? NULL : open_memstream(&buf, &len);
	if (!st && !f)
		st = mpf_fail(err, MPF_ENOMEM, "out of memory");
	if (f) {
		fputs("window_end,measure,sigma,intercept,R,P_in_R...\n", f);
		for (size_t w = 0; w < NWIN && !st; w++)
			for (int c = 0; c < NP && !st; c++)
				st = settling_row(f, window_end[w], measure[c], &pts[w * NP + c], err);
		fclose(f);
	}
	snprintf(path, sizeof path, "%s/settling.csv", out);
	if (!st)
		st = write_both(path, buf, echo, err);
	free(buf);
	for (size_t j = 0; j < NWIN * NP; j++)
		free(pts[j].p);
	return st;
}

/* One run's pm_int over the last 1.0: the run's end, the mean, the se of 10 blocks, the drift. */
static int protocol_stat(const char *dir, double *t1, double *mean, double *se, double *drift, struct mpf_error *err)
{
	struct data_series s;
	const char *names[] = { "t", "pm_int" };
	const double *col[2];
	int st = vv_series_read(dir, &s, names, col, 2, 2, err);
	if (st)
		return st;
	size_t i0, i1;
	*t1 = col[0][s.n - 1];
	vv_window(col[0], s.n, *t1 - 1, *t1, &i0, &i1);
	size_t k = i1 - i0;
	const double *t = col[0] + i0, *y = col[1] + i0;
	if (k < NBLOCKS) {
		data_series_free(&s);
		return mpf_fail(err, MPF_EINPUT, "%s/series.csv: fewer than %d samples in the last 1.0", dir, NBLOCKS);
	}
	*mean = vv_mean(y, (int)k, NULL);
	double q = 0;
	for (size_t b = 0, i = 0; b < NBLOCKS; b++) {
		size_t i_end = i; /* block b: the samples i with floor(i NBLOCKS / k) = b */
		while (i_end < k && i_end * NBLOCKS / k == b)
			i_end++;
		double bm = vv_mean(y + i, (int)(i_end - i), NULL) - *mean;
		q += bm * bm;
		i = i_end;
	}
	*se = sqrt(q / (NBLOCKS * (NBLOCKS - 1)));
	*drift = vv_drift(t, y, k);
	data_series_free(&s);
	return MPF_OK;
}

int vv_protocol(const char *out, const char *longdir, const char *const *dirs, int ndirs, FILE *summary,
		struct mpf_error *err)
{
	double *p = malloc(((size_t)ndirs + 1) * sizeof *p), t1 = NAN, m = NAN, se = NAN, drift = NAN, L = NAN,
	       Ls = NAN, Lt = NAN;
	if (!p)
		return mpf_fail(err, MPF_ENOMEM, "out of memory");
	char path[1200];
	snprintf(path, sizeof path, "%s/protocol.csv", out);
	struct output_file o;
	int st = output_open(&o, path, err);
	if (!st) {
		fputs("run,p_mech,se,drift_over_window\n", o.f);
		for (int i = -1; i < ndirs && !st; i++) {
			const char *dir = i < 0 ? longdir : dirs[i], *b = strrchr(dir, '/');
			if ((st = protocol_stat(dir, &t1, &m, &se, &drift, err)))
				break;
			if (i < 0) {
				fprintf(o.f, "long_t%g", t1);
				Lt = t1;
				L = as_written("%.6g", m);
				Ls = as_written("%.3g", se);
			} else {
				fprintf(o.f, "protocol_%s", b ? b + 1 : dir);
				p[i] = as_written("%.6g", m);
			}
			fprintf(o.f, ",%.6g,%.3g,%.3g\n", m, se, drift);
		}
		if (st)
			output_discard(&o);
		else
			st = output_commit(&o, err);
	}
	if (!st) {
		double sd, pm = vv_mean(p, ndirs, &sd);
		char *line = NULL;
		size_t len = 0;
		FILE *f = open_memstream(&line, &len);
		if (!f)
			st = mpf_fail(err, MPF_ENOMEM, "out of memory");
		else {
			fprintf(f,
				"protocol (%d runs): p_mech %.4f, sd %.4f; long run without it (t = %g): %.4f +- %.4f; "
				"difference %.4f = %.1f combined sd\n",
				ndirs, pm, sd, Lt, L, Ls, L - pm, (L - pm) / sqrt(sd * sd + sd * sd / ndirs + Ls * Ls));
			fclose(f);
			snprintf(path, sizeof path, "%s/protocol.txt", out);
			st = write_both(path, line, summary, err);
		}
		free(line);
	}
	free(p);
	return st;
}

/* vv settling OUT DIR... | vv protocol OUT LONG DIR...: 0, or 2 with the message */
int vv_settling_main(int argc, char **argv)
{
	int protocol = !strcmp(argv[1], "protocol");
	if (argc < (protocol ? 5 : 3)) {
		fprintf(stderr, protocol ? "vv protocol: expected a folder, the long run and the protocol's runs "
					   "(vv protocol OUT LONG DIR...)\n"
					 : "vv settling: expected a folder and run folders (vv settling OUT DIR...)\n");
		return 2;
	}
	struct mpf_error err = { 0 };
	const char *const *dirs = (const char *const *)argv + (protocol ? 4 : 3);
	int n = argc - (protocol ? 4 : 3);
	if (protocol ? vv_protocol(argv[2], argv[3], dirs, n, stdout, &err)
		     : vv_settling(argv[2], dirs, n, stdout, &err)) {
		fprintf(stderr, "vv %s: %s\n", argv[1], err.msg);
		return 2;
	}
	return 0;
}
