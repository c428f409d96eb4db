/* SPDX-License-Identifier: GPL-3.0-or-later */
/* series.csv and the harness's CSV tables: a header line of names, rows of numbers. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "data.h"

static int add_column(struct data_series *s, const char *name)
{
	char(*nm)[24] = realloc(s->name, (s->ncol + 1) * sizeof *nm);
	if (!nm)
		return MPF_ENOMEM;
	s->name = nm;
	double **col = realloc(s->col, (s->ncol + 1) * sizeof *col);
	if (!col)
		return MPF_ENOMEM;
	s->col = col;
	snprintf(s->name[s->ncol], sizeof s->name[0], "%s", name);
	s->col[s->ncol++] = NULL;
	return MPF_OK;
}

static int grow(struct data_series *s)
{
	if (s->n < s->cap)
		return MPF_OK;
	size_t cap = s->cap ? 2 * s->cap : 1024;
	for (size_t c = 0; c < s->ncol; c++) {
		double *w = realloc(s->col[c], cap * sizeof *w);
		if (!w)
			return MPF_ENOMEM;
		s->col[c] = w;
	}
	s->cap = cap;
	return MPF_OK;
}

/* One data row into row s->n. Strict: each cell is one number and the row has exactly
   ncol cells. Table mode: what is not a number is NaN, missing cells are NaN. */
static int parse_row(struct data_series *s, char *p, int table, const char *path, long lineno, struct mpf_error *err)
{
	for (size_t c = 0; c < s->ncol; c++) {
		char *end;
		double v = strtod(p, &end);
		if (table) {
			s->col[c][s->n] = end == p ? NAN : v;
			char *comma = strchr(p, ',');
			p = comma ? comma + 1 : p + strlen(p);
			continue;
		}
		if (end == p || (*end != ',' && *end != 0))
			return mpf_fail(err, MPF_EIO, "%s:%ld: column %zu (%s) is not a number", path, lineno, c + 1,
					s->name[c]);
		if (*end == 0 && c + 1 < s->ncol)
			return mpf_fail(err, MPF_EIO, "%s:%ld: %zu values, the header has %zu columns", path, lineno,
					c + 1, s->ncol);
		if (*end == ',' && c + 1 == s->ncol)
			return mpf_fail(err, MPF_EIO, "%s:%ld: more values than the header's %zu columns", path, lineno,
					s->ncol);
		s->col[c][s->n] = v;
		p = end + 1;
	}
	s->n++;
	return MPF_OK;
}

static int read_csv(const char *path, struct data_series *s, int table, struct mpf_error *err)
{
	memset(s, 0, sizeof *s);
	FILE *f = fopen(path, "r");
	if (!f)
		return mpf_fail(err, MPF_EIO, "%s: cannot open", path);
	char *line = NULL;
	size_t cap = 0;
	int st = MPF_OK, header = 0;
	long lineno = 0;
	while (!st && getline(&line, &cap, f) >= 0) {
		lineno++;
		line[strcspn(line, "\r\n")] = 0; /* a CRLF file reads as an LF one */
		if (table && (line[0] == '#' || line[0] == 0))
			continue;
		if (!header) {
			char *save = NULL;
			for (char *t = strtok_r(line, ",", &save); t && !st; t = strtok_r(NULL, ",", &save))
				st = add_column(s, t);
			if (!st && s->ncol == 0)
				st = mpf_fail(err, MPF_EIO, "%s:%ld: no column names", path, lineno);
			header = 1;
			continue;
		}
		if ((st = grow(s)))
			mpf_fail(err, st, "%s: out of memory", path);
		else
			st = parse_row(s, line, table, path, lineno, err);
	}
	if (!st && !header)
		st = mpf_fail(err, MPF_EIO, "%s: empty file (no header line)", path);
	free(line);
	fclose(f);
	if (st)
		data_series_free(s);
	return st;
}

int data_series_read(const char *path, struct data_series *s, struct mpf_error *err)
{
	return read_csv(path, s, 0, err);
}

int data_table_read(const char *path, struct data_series *s, struct mpf_error *err)
{
	return read_csv(path, s, 1, err);
}

const double *data_series_col(const struct data_series *s, const char *name)
{
	for (size_t c = 0; c < s->ncol; c++)
		if (strcmp(s->name[c], name) == 0)
			return s->col[c];
	return NULL;
}

void data_series_free(struct data_series *s)
{
	for (size_t c = 0; c < s->ncol && s->col; c++)
		free(s->col[c]);
	free(s->col);
	free(s->name);
	memset(s, 0, sizeof *s);
}
