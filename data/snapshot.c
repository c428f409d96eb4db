/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Legacy VTK ASCII POLYDATA snapshots as solver/output.c writes them. A small lexer
   keeps the line of every token, so that a bad file is refused with "path:line: what". */
#include <ctype.h>
#include <dirent.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "data.h"
#include "output.h"

#define MAXPOINTS (1L << 28)

struct lex {
	const char *path;
	char *buf, *p;
	long line; /* line of the next character */
	struct mpf_error *err;
};

static char *tok(struct lex *L, long *line)
{
	while (*L->p && isspace((unsigned char)*L->p))
		if (*L->p++ == '\n')
			L->line++;
	if (!*L->p)
		return NULL;
	char *t = L->p;
	*line = L->line;
	while (*L->p && !isspace((unsigned char)*L->p))
		L->p++;
	if (*L->p) {
		if (*L->p == '\n')
			L->line++;
		*L->p++ = 0;
	}
	return t;
}

/* The line of the next token without taking it; 0 at the end of the file. */
static long peek_line(const struct lex *L, const char **t)
{
	const char *p = L->p;
	long line = L->line;
	while (*p && isspace((unsigned char)*p))
		if (*p++ == '\n')
			line++;
	*t = p;
	return *p ? line : 0;
}

static char *need(struct lex *L, const char *what, long *line)
{
	char *t = tok(L, line);
	if (!t)
		mpf_fail(L->err, MPF_EIO, "%s:%ld: unexpected end of file, expected %s", L->path, L->line, what);
	return t;
}

static int count(struct lex *L, const char *what, long max, long *v)
{
	long line;
	char *t = need(L, what, &line), *end;
	if (!t)
		return MPF_EIO;
	*v = strtol(t, &end, 10);
	if (end == t || *end || *v < 0 || *v > max)
		return mpf_fail(L->err, MPF_EIO, "%s:%ld: '%.40s' is not %s", L->path, line, t, what);
	return MPF_OK;
}

static int numbers(struct lex *L, double *dst, size_t n, int finite, const char *sect)
{
	for (size_t i = 0; i < n; i++) {
		long line;
		char *t = tok(L, &line), *end;
		if (!t)
			return mpf_fail(L->err, MPF_EIO, "%s:%ld: %s: end of file after %zu of %zu values", L->path,
					L->line, sect, i, n);
		double v = strtod(t, &end);
		if (end == t || *end)
			return mpf_fail(L->err, MPF_EIO, "%s:%ld: %s: '%.40s' is not a number", L->path, line, sect, t);
		if (finite && !isfinite(v))
			return mpf_fail(L->err, MPF_EIO, "%s:%ld: %s: a coordinate is %s", L->path, line, sect, t);
		if (dst)
			dst[i] = v;
	}
	return MPF_OK;
}

/* "key=<number>" in the title, at its start or after a blank */
static double title_value(const char *title, const char *key)
{
	size_t k = strlen(key);
	for (const char *p = title; (p = strstr(p, key)); p++)
		if (p == title || p[-1] == ' ') {
			char *end;
			double v = strtod(p + k, &end);
			if (end != p + k)
				return v;
		}
	return NAN;
}

static int field(struct lex *L, struct data_snap *s, const char *kw, long kwline)
{
	long line;
	char *name = need(L, "a field name", &line), sect[64];
	if (!name || !need(L, "a data type", &line))
		return MPF_EIO;
	snprintf(sect, sizeof sect, "%s %.31s", kw, name);
	long nc = 3;
	if (kw[0] == 'S') {
		const char *t;
		nc = 1;
		if (peek_line(L, &t) == kwline && count(L, "a number of components (1 to 4)", 4, &nc))
			return MPF_EIO;
		if (nc < 1)
			return mpf_fail(L->err, MPF_EIO, "%s:%ld: %s: zero components", L->path, kwline, sect);
		if (peek_line(L, &t) && strncmp(t, "LOOKUP_TABLE", 12) == 0 && isspace((unsigned char)t[12])) {
			tok(L, &line);
			if (!need(L, "a lookup table name", &line))
				return MPF_EIO;
		}
	}
	if (s->nfield == DATA_SNAP_FIELDS)
		return mpf_fail(L->err, MPF_EIO, "%s:%ld: more than %d fields", L->path, kwline, DATA_SNAP_FIELDS);
	double *v = malloc((s->n ? s->n : 1) * (size_t)nc * sizeof *v);
	if (!v)
		return mpf_fail(L->err, MPF_ENOMEM, "%s: out of memory", L->path);
	int k = s->nfield++;
	s->f[k] = v;
	s->ncomp[k] = (int)nc;
	snprintf(s->fname[k], sizeof s->fname[0], "%s", name);
	return numbers(L, v, s->n * (size_t)nc, 0, sect);
}

static int cells(struct lex *L, const char *kw, long npts)
{
	long nc, size, used = 0, k, id, line;
	if (count(L, "a number of cells", MAXPOINTS, &nc) || count(L, "a cell list size", 4 * MAXPOINTS, &size))
		return MPF_EIO;
	for (long c = 0; c < nc; c++) {
		char *t = need(L, "a cell size", &line), *end;
		if (!t)
			return MPF_EIO;
		k = strtol(t, &end, 10);
		if (end == t || *end || k < 0 || k > size - used - 1)
			return mpf_fail(L->err, MPF_EIO, "%s:%ld: %s: bad cell size '%.40s' (cell %ld)", L->path, line,
					kw, t, c + 1);
		for (long j = 0; j < k; j++) {
			if (!(t = need(L, "a point index", &line)))
				return MPF_EIO;
			id = strtol(t, &end, 10);
			if (end == t || *end || id < 0 || id >= npts)
				return mpf_fail(L->err, MPF_EIO, "%s:%ld: %s: bad point index '%.40s' (%ld points)",
						L->path, line, kw, t, npts);
		}
		used += k + 1;
	}
	if (used != size)
		return mpf_fail(L->err, MPF_EIO, "%s:%ld: %s: the cells have %ld entries, the header says %ld", L->path,
				L->line, kw, used, size);
	return MPF_OK;
}

static int parse(struct lex *L, struct data_snap *s)
{
	char *nl = strchr(L->buf, '\n');
	if (strncmp(L->buf, "# vtk DataFile Version", 22) != 0)
		return mpf_fail(L->err, MPF_EIO, "%s:1: not a legacy VTK file (no '# vtk DataFile Version')", L->path);
	if (!nl)
		return mpf_fail(L->err, MPF_EIO, "%s:1: unexpected end of file, expected the title line", L->path);
	char *title = nl + 1, *tl = strchr(title, '\n');
	if (!tl)
		return mpf_fail(L->err, MPF_EIO, "%s:2: unexpected end of file, expected ASCII", L->path);
	*tl = 0;
	s->t = title_value(title, "t=");
	double step = title_value(title, "step=");
	s->step = isfinite(step) && fabs(step) < 1e15 ? (long)step : -1;
	L->p = tl + 1;
	L->line = 3;
	long line, npts = -1, n;
	int dataset = 0, pointdata = 0;
	char *t = need(L, "ASCII", &line);
	if (!t)
		return MPF_EIO;
	if (strcmp(t, "ASCII") != 0)
		return mpf_fail(L->err, MPF_EIO, "%s:%ld: expected ASCII, got '%.40s'", L->path, line, t);
	while ((t = tok(L, &line))) {
		if (strcmp(t, "DATASET") == 0) {
			if (!(t = need(L, "a dataset type", &line)))
				return MPF_EIO;
			if (strcmp(t, "POLYDATA") != 0)
				return mpf_fail(L->err, MPF_EIO, "%s:%ld: dataset '%.40s', expected POLYDATA", L->path,
						line, t);
			dataset = 1;
		} else if (strcmp(t, "POINTS") == 0) {
			if (!dataset || npts >= 0)
				return mpf_fail(L->err, MPF_EIO, "%s:%ld: POINTS %s", L->path, line,
						dataset ? "a second time" : "before DATASET");
			if (count(L, "a number of points", MAXPOINTS, &npts) || !need(L, "a data type", &line))
				return MPF_EIO;
			double *p = malloc(((size_t)npts * 3 + 1) * sizeof *p);
			s->x = malloc(((size_t)npts + 1) * sizeof *s->x);
			s->y = malloc(((size_t)npts + 1) * sizeof *s->y);
			if (!p || !s->x || !s->y) {
				free(p);
				return mpf_fail(L->err, MPF_ENOMEM, "%s: out of memory", L->path);
			}
			int st = numbers(L, p, (size_t)npts * 3, 1, "POINTS");
			for (long i = 0; !st && i < npts; i++) {
				s->x[i] = p[3 * i];
				s->y[i] = p[3 * i + 1];
			}
			free(p);
			if (st)
				return st;
			s->n = (size_t)npts;
		} else if (strcmp(t, "VERTICES") == 0 || strcmp(t, "LINES") == 0 || strcmp(t, "POLYGONS") == 0) {
			if (npts < 0)
				return mpf_fail(L->err, MPF_EIO, "%s:%ld: %s before POINTS", L->path, line, t);
			char kw[16];
			snprintf(kw, sizeof kw, "%s", t);
			if (cells(L, kw, npts))
				return MPF_EIO;
		} else if (strcmp(t, "POINT_DATA") == 0) {
			if (npts < 0)
				return mpf_fail(L->err, MPF_EIO, "%s:%ld: POINT_DATA before POINTS", L->path, line);
			if (count(L, "a number of points", MAXPOINTS, &n))
				return MPF_EIO;
			if (n != npts)
				return mpf_fail(L->err, MPF_EIO, "%s:%ld: POINT_DATA %ld, but %ld POINTS", L->path,
						line, n, npts);
			pointdata = 1;
		} else if (strcmp(t, "SCALARS") == 0 || strcmp(t, "VECTORS") == 0) {
			if (!pointdata)
				return mpf_fail(L->err, MPF_EIO, "%s:%ld: %s outside POINT_DATA", L->path, line, t);
			if (field(L, s, t[0] == 'S' ? "SCALARS" : "VECTORS", line))
				return MPF_EIO;
		} else
			return mpf_fail(L->err, MPF_EIO,
					"%s:%ld: unexpected '%.40s' (not a keyword of the "
					"snapshots, or too many values in the section before)",
					L->path, line, t);
	}
	if (npts <= 0)
		return mpf_fail(L->err, MPF_EIO, "%s:%ld: %s", L->path, L->line,
				npts < 0 ? "no POINTS in the file" : "the file has no points");
	return MPF_OK;
}

static char *slurp(const char *path, struct mpf_error *err)
{
	FILE *f = fopen(path, "rb");
	if (!f) {
		mpf_fail(err, MPF_EIO, "%s: cannot open", path);
		return NULL;
	}
	size_t len = 0, cap = 1 << 16;
	char *b = malloc(cap);
	while (b) {
		len += fread(b + len, 1, cap - 1 - len, f);
		if (len < cap - 1)
			break;
		char *w = realloc(b, cap *= 2);
		if (!w)
			free(b);
		b = w;
	}
	if (!b)
		mpf_fail(err, MPF_ENOMEM, "%s: out of memory", path);
	else if (ferror(f)) {
		mpf_fail(err, MPF_EIO, "%s: read error", path);
		free(b);
		b = NULL;
	} else
		b[len] = 0;
	fclose(f);
	return b;
}

int data_snap_read(const char *path, struct data_snap *s, struct mpf_error *err)
{
	memset(s, 0, sizeof *s);
	s->t = NAN;
	s->step = -1;
	struct lex L = { .path = path, .line = 1, .err = err };
	if (!(L.buf = slurp(path, err)))
		return MPF_EIO;
	int st = L.buf[0] ? parse(&L, s) : mpf_fail(err, MPF_EIO, "%s:1: empty file", path);
	free(L.buf);
	if (st) {
		data_snap_free(s);
		s->t = NAN;
	}
	return st;
}

const double *data_snap_field(const struct data_snap *s, const char *name, int ncomp)
{
	for (int k = 0; k < s->nfield; k++)
		if (s->ncomp[k] == ncomp && strcmp(s->fname[k], name) == 0)
			return s->f[k];
	return NULL;
}

void data_snap_free(struct data_snap *s)
{
	free(s->x);
	free(s->y);
	for (int k = 0; k < s->nfield; k++)
		free(s->f[k]);
	memset(s, 0, sizeof *s);
}

double data_snap_time(const char *path)
{
	FILE *f = fopen(path, "r");
	if (!f)
		return NAN;
	char line[512] = "";
	double t = NAN;
	if (fgets(line, sizeof line, f) && fgets(line, sizeof line, f))
		t = title_value(line, "t=");
	fclose(f);
	return t;
}

static int str_cmp(const void *a, const void *b)
{
	return strcmp(*(char *const *)a, *(char *const *)b);
}

int data_snap_list(const char *dir, char ***paths, size_t *n, struct mpf_error *err)
{
	*paths = NULL;
	*n = 0;
	DIR *d = opendir(dir);
	if (!d)
		return mpf_fail(err, MPF_EIO, "%s: cannot open folder", dir);
	struct dirent *e;
	size_t cap = 0;
	int st = MPF_OK;
	while (!st && (e = readdir(d))) {
		size_t len = strlen(e->d_name);
		if (strncmp(e->d_name, "snap_", 5) || len < 9 || strcmp(e->d_name + len - 4, ".vtk"))
			continue;
		if (*n == cap) {
			cap = cap ? 2 * cap : 64;
			char **p = realloc(*paths, cap * sizeof *p);
			if (!p) {
				st = mpf_fail(err, MPF_ENOMEM, "%s: out of memory", dir);
				break;
			}
			*paths = p;
		}
		size_t need_ = strlen(dir) + len + 2;
		if (!((*paths)[*n] = malloc(need_)))
			st = mpf_fail(err, MPF_ENOMEM, "%s: out of memory", dir);
		else
			snprintf((*paths)[(*n)++], need_, "%s/%s", dir, e->d_name);
	}
	closedir(d);
	if (st) {
		data_paths_free(*paths, *n);
		*paths = NULL;
		*n = 0;
		return st;
	}
	/* snap_NNNNNN.vtk: the zero-padded step number sorts as text */
	if (*n)
		qsort(*paths, *n, sizeof **paths, str_cmp);
	return MPF_OK;
}

void data_paths_free(char **paths, size_t n)
{
	for (size_t k = 0; k < n; k++)
		free(paths[k]);
	free(paths);
}

int data_snap_write(const char *path, const struct data_snap *s, const char *title, struct mpf_error *err)
{
	if (strchr(title, '\n'))
		return mpf_fail(err, MPF_EINPUT, "%s: a VTK title is one line", path);
	struct output_file o;
	int st = output_open(&o, path, err);
	if (st)
		return st;
	FILE *f = o.f;
	fprintf(f, "# vtk DataFile Version 3.0\n%s", title);
	if (isfinite(s->t))
		fprintf(f, " t=%.10g", s->t);
	if (s->step >= 0)
		fprintf(f, " step=%ld", s->step);
	fprintf(f, "\nASCII\nDATASET POLYDATA\nPOINTS %zu double\n", s->n);
	for (size_t i = 0; i < s->n; i++)
		fprintf(f, "%.12g %.12g 0\n", s->x[i], s->y[i]);
	fprintf(f, "VERTICES %zu %zu\n", s->n, 2 * s->n);
	for (size_t i = 0; i < s->n; i++)
		fprintf(f, "1 %zu\n", i);
	if (s->nfield > 0)
		fprintf(f, "POINT_DATA %zu\n", s->n);
	for (int k = 0; k < s->nfield; k++) {
		int nc = s->ncomp[k];
		if (nc == 3)
			fprintf(f, "VECTORS %s double\n", s->fname[k]);
		else
			fprintf(f, "SCALARS %s double %d\nLOOKUP_TABLE default\n", s->fname[k], nc);
		for (size_t i = 0; i < s->n; i++)
			for (int c = 0; c < nc; c++)
				fprintf(f, "%.10g%c", s->f[k][i * nc + c], c == nc - 1 ? '\n' : ' ');
	}
	return output_commit(&o, err);
}
