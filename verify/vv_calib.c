/* SPDX-License-Identifier: GPL-3.0-or-later */
/* vv calibrate: the arithmetic and the lookups of the methods study's calibration
   (verify/study/methods.sh orchestrates the runs between them), cells found by their
   column's name:
     combine ROWS...           the mean and standard error of sigma over a film's
                               realisations (rows of OUT/methods/NAME/row.csv), by
                               vv_combine's rule: sqrt(max(sd^2, mean err^2) / n)
     strength TARGET GAMMA     the lattice's first guess, TARGET / gamma_1
     secant S1 SIGMA1 TARGET   sigma is linear in the strength while the arrangement
                               holds: S1 TARGET / SIGMA1
     cell FILE COLUMN [MODEL]  calibration.csv's COLUMN in MODEL's row (the first row
                               without MODEL)
     last ROWS COLUMN          COLUMN of the last row of a row file */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "data.h"
#include "vv.h"

#define MAX_ROWS 64

/* field k of a CSV line (no quoting: a cell holds no comma) into out */
static int field(const char *line, int k, char *out, size_t cap)
{
	const char *p = line;
	for (int i = 0; i < k && p; i++)
		if ((p = strchr(p, ',')))
			p++;
	if (!p)
		return -1;
	size_t n = strcspn(p, ",\n");
	snprintf(out, cap, "%.*s", (int)(n < cap ? n : cap - 1), p);
	return 0;
}

static int usage_error(const char *what)
{
	fprintf(stderr, "vv calibrate: %s (see vv --help)\n", what);
	return 2;
}

static int combine(int argc, char **argv)
{
	int cs = vv_methods_row_column("sigma"), ce = vv_methods_row_column("sigma_err"), n = 0;
	double x[MAX_ROWS], e[MAX_ROWS];
	for (int a = 0; a < argc; a++) {
		FILE *f = fopen(argv[a], "r");
		if (!f) {
			fprintf(stderr, "vv calibrate: %s: cannot read\n", argv[a]);
			return 2;
		}
		char line[8192], c[64];
		for (int ln = 1; fgets(line, sizeof line, f); ln++) {
			if (line[0] == '#' || line[0] == '\n')
				continue;
			if (n == MAX_ROWS || field(line, cs, c, sizeof c)) {
				fprintf(stderr, "vv calibrate: %s:%d: %s\n", argv[a], ln,
					n == MAX_ROWS ? "too many rows" : "no sigma cell");
				fclose(f);
				return 2;
			}
			x[n] = data_cell_num(c);
			e[n++] = field(line, ce, c, sizeof c) ? NAN : data_cell_num(c);
		}
		fclose(f);
	}
	struct vv_mean m;
	vv_combine(x, e, n, &m);
	printf("%.6g %.3g\n", m.mean, m.se);
	return isfinite(m.mean) ? 0 : 1;
}

/* the cell of COLUMN in the first data row whose model is MODEL (any row: NULL) */
static int cell(const char *path, const char *column, const char *model)
{
	struct data_text t;
	struct mpf_error err = { 0 };
	if (data_text_read(path, &t, &err)) {
		fprintf(stderr, "vv calibrate: %s\n", err.msg);
		return 2;
	}
	int c = data_text_col(&t, column), cm = data_text_col(&t, "model"), st = 1;
	if (c < 0)
		fprintf(stderr, "vv calibrate: %s: no column '%s'\n", path, column);
	for (size_t i = 0; c >= 0 && i < t.n && st; i++)
		if (!model || !strcmp(data_text_get(&t, i, cm), model)) {
			printf("%s\n", data_text_get(&t, i, c));
			st = 0;
		}
	if (c >= 0 && st)
		fprintf(stderr, "vv calibrate: %s: no row of model '%s'\n", path, model ? model : "");
	data_text_free(&t);
	return st;
}

static int last(const char *path, const char *column)
{
	int k = vv_methods_row_column(column);
	if (k < 0)
		return usage_error("no such column of a row");
	FILE *f = fopen(path, "r");
	if (!f) {
		fprintf(stderr, "vv calibrate: %s: cannot read\n", path);
		return 2;
	}
	char line[8192], prev[8192] = "", c[256];
	while (fgets(line, sizeof line, f))
		if (line[0] != '#' && line[0] != '\n')
			snprintf(prev, sizeof prev, "%s", line);
	fclose(f);
	if (!prev[0] || field(prev, k, c, sizeof c)) {
		fprintf(stderr, "vv calibrate: %s: no row with a '%s' cell\n", path, column);
		return 1;
	}
	printf("%s\n", c);
	return 0;
}

int vv_calibrate_main(int argc, char **argv)
{
	const char *w = argc > 2 ? argv[2] : "";
	if (!strcmp(w, "combine") && argc > 3)
		return combine(argc - 3, argv + 3);
	if ((!strcmp(w, "strength") && argc == 5) || (!strcmp(w, "secant") && argc == 6)) {
		double a = data_cell_num(argv[3]), b = data_cell_num(argv[4]),
		       c = argc == 6 ? data_cell_num(argv[5]) : 1;
		double s = argc == 6 ? a * c / b : a / b;
		if (!isfinite(s))
			return usage_error("the strength is not a finite number");
		printf("%.6g\n", s);
		return 0;
	}
	if (!strcmp(w, "cell") && (argc == 5 || argc == 6))
		return cell(argv[3], argv[4], argc == 6 ? argv[5] : NULL);
	if (!strcmp(w, "last") && argc == 5)
		return last(argv[3], argv[4]);
	return usage_error("expected combine ROWS..., strength TARGET GAMMA, secant S1 SIGMA1 TARGET, "
			   "cell FILE COLUMN [MODEL] or last ROWS COLUMN");
}
