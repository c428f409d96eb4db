/* SPDX-License-Identifier: GPL-3.0-or-later */
/* CSV tables whose cells may be text (the study's methods.csv and calibration.csv:
   model names, statuses, causes beside numbers). Unlike data_table_read, which reads
   text as NaN, every cell is kept as written; data_text_num reads one as a number. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "data.h"

/* append one malloc'd copy of s to *v (length *n) */
static int push(char ***v, size_t *n, size_t *cap, const char *s)
{
	if (*n == *cap) {
		size_t c = *cap ? 2 * *cap : 64;
		char **w = realloc(*v, c * sizeof *w);
		if (!w)
			return MPF_ENOMEM;
		*v = w;
		*cap = c;
	}
	char *d = strdup(s);
	if (!d)
		return MPF_ENOMEM;
	(*v)[(*n)++] = d;
	return MPF_OK;
}

/* Split line at commas in place into cells; returns their count (at most max + 1, so
   that one too many is seen). */
static size_t split(char *line, char **cells, size_t max)
{
	size_t k = 0;
	char *p = line;
	for (;;) {
		if (k <= max)
			cells[k] = p;
		k++;
		char *comma = strchr(p, ',');
		if (!comma || k > max)
			break;
		*comma = 0;
		p = comma + 1;
	}
	return k;
}

int data_text_read(const char *path, struct data_text *t, struct mpf_error *err)
{
	memset(t, 0, sizeof *t);
	FILE *f = fopen(path, "r");
	if (!f)
		return mpf_fail(err, MPF_EIO, "%s: cannot open", path);
	char *line = NULL, **cells = NULL;
	size_t cap = 0, ncap = 0, ccap = 0;
	int st = MPF_OK;
	long lineno = 0;
	while (!st && getline(&line, &cap, f) >= 0) {
		lineno++;
		line[strcspn(line, "\r\n")] = 0;
		if (line[0] == '#') {
			if (!t->comment[0]) { /* the first comment line is kept (e.g. "synthetic") */
				const char *c = line + 1;
				c += strspn(c, " \t");
				snprintf(t->comment, sizeof t->comment, "%s", c);
			}
			continue;
		}
		if (line[0] == 0)
			continue;
		if (!t->name) {
			char **hc = malloc((strlen(line) + 2) * sizeof *hc);
			if (!hc) {
				st = mpf_fail(err, MPF_ENOMEM, "%s: out of memory", path);
				break;
			}
			size_t k = split(line, hc, strlen(line) + 1);
			for (size_t c = 0; c < k && !st; c++) {
				if (!hc[c][0])
					st = mpf_fail(err, MPF_EIO, "%s:%ld: column %zu has no name", path, lineno,
						      c + 1);
				else if (push(&t->name, &t->ncol, &ncap, hc[c]))
					st = mpf_fail(err, MPF_ENOMEM, "%s: out of memory", path);
			}
			free(hc);
			if (!st && !(cells = malloc((t->ncol + 1) * sizeof *cells)))
				st = mpf_fail(err, MPF_ENOMEM, "%s: out of memory", path);
			continue;
		}
		/* a last column named "NAME..." holds the rest of the row */
		const char *last = t->name[t->ncol - 1];
		size_t ll = strlen(last);
		int rest = ll > 3 && !strcmp(last + ll - 3, "...");
		size_t k = split(line, cells, rest ? t->ncol - 1 : t->ncol);
		if (k > t->ncol) {
			st = mpf_fail(err, MPF_EIO, "%s:%ld: more cells than the header's %zu columns", path, lineno,
				      t->ncol);
			break;
		}
		size_t ncell = t->n * t->ncol;
		for (size_t c = 0; c < t->ncol && !st; c++) /* a short row is padded with "" */
			if (push(&t->cell, &ncell, &ccap, c < k ? cells[c] : ""))
				st = mpf_fail(err, MPF_ENOMEM, "%s: out of memory", path);
		t->n++;
	}
	if (!st && !t->name)
		st = mpf_fail(err, MPF_EIO, "%s: empty file (no header line)", path);
	free(line);
	free(cells);
	fclose(f);
	if (st)
		data_text_free(t);
	return st;
}

int data_text_write(const char *path, const struct data_text *t, struct mpf_error *err)
{
	for (size_t i = 0; i < t->n * t->ncol; i++)
		if (strpbrk(t->cell[i], ",\r\n"))
			return mpf_fail(err, MPF_EINPUT, "%s: row %zu, column %s: a cell holds a comma or a line break",
					path, i / t->ncol + 1, t->name[i % t->ncol]);
	FILE *f = fopen(path, "w");
	if (!f)
		return mpf_fail(err, MPF_EIO, "%s: cannot write", path);
	if (t->comment[0])
		fprintf(f, "# %s\n", t->comment);
	for (size_t c = 0; c < t->ncol; c++)
		fprintf(f, "%s%s", c ? "," : "", t->name[c]);
	fputc('\n', f);
	for (size_t r = 0; r < t->n; r++)
		for (size_t c = 0; c < t->ncol; c++)
			fprintf(f, "%s%s", t->cell[r * t->ncol + c], c + 1 < t->ncol ? "," : "\n");
	if (fclose(f))
		return mpf_fail(err, MPF_EIO, "%s: write failed", path);
	return MPF_OK;
}

int data_text_col(const struct data_text *t, const char *name)
{
	for (size_t c = 0; c < t->ncol; c++)
		if (strcmp(t->name[c], name) == 0)
			return (int)c;
	return -1;
}

const char *data_text_get(const struct data_text *t, size_t row, int col)
{
	if (col < 0 || (size_t)col >= t->ncol || row >= t->n)
		return "";
	return t->cell[row * t->ncol + (size_t)col];
}

double data_cell_num(const char *s)
{
	char *end;
	double v = strtod(s, &end);
	return end != s && *end == 0 ? v : NAN;
}

double data_text_num(const struct data_text *t, size_t row, int col)
{
	return data_cell_num(data_text_get(t, row, col));
}

const char *data_text_get_named(const struct data_text *t, size_t row, const char *name)
{
	return data_text_get(t, row, data_text_col(t, name));
}

double data_text_num_named(const struct data_text *t, size_t row, const char *name)
{
	return data_text_num(t, row, data_text_col(t, name));
}

void data_text_free(struct data_text *t)
{
	for (size_t i = 0; i < t->n * t->ncol && t->cell; i++)
		free(t->cell[i]);
	for (size_t c = 0; c < t->ncol && t->name; c++)
		free(t->name[c]);
	free(t->cell);
	free(t->name);
	memset(t, 0, sizeof *t);
}
