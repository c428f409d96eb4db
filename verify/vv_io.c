/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The judge's reading of run.json; a run folder's files (a file's presence, the case,
   a drop's radius); the small containers of benchmark values and checks. The files are
   parsed by data/ (data.h). */
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

#include <sys/stat.h>
#include <unistd.h>

#include "output.h"
#include "vv.h"

int vv_mkdirs(const char *path)
{
	return output_mkdirs(path);
}

/* --- run.json (data_run_read) and what the judge makes of it --- */
int vv_run_read(struct vv_run *r, double t_end, struct mpf_error *err)
{
	/* the run's own t_end where its settings give one (a variant's t_end=, the last
	   of them as the solver takes it) */
	for (int k = 0; k < r->nsets; k++)
		if (!strncmp(r->sets[k], "t_end=", 6)) {
			char *end;
			double v = strtod(r->sets[k] + 6, &end);
			if (end != r->sets[k] + 6 && !*end && v > 0)
				t_end = v;
		}
	char path[700];
	snprintf(path, sizeof path, "%s/run.json", r->dir);
	r->found = r->ok = 0;
	if (access(path, F_OK) != 0)
		return mpf_fail(err, MPF_EIO, "%s: missing (run it with make verify)", path);
	struct data_run d;
	r->found = 1;
	int st = data_run_read(path, &d, err);
	r->wall_s = d.wall_s;
	r->t = d.t;
	r->particles = d.particles;
	r->fluid = d.fluid;
	r->steps = d.steps;
	snprintf(r->message, sizeof r->message, "%s", d.message);
	/* a run with an adaptive end (end_watch) is complete when it settled before t_end */
	r->settled_end = strcmp(d.end, "settled") == 0;
	r->t_settled = d.t_settled;
	r->ok = !st && strcmp(d.status, "ok") == 0 &&
		(fabs(r->t - t_end) < 1e-6 * t_end || (r->settled_end && r->t < t_end));
	return st;
}

int vv_has_file(const char *dir, const char *name)
{
	char path[1200];
	struct stat sb;
	snprintf(path, sizeof path, "%s/%s", dir, name);
	return stat(path, &sb) == 0 && S_ISREG(sb.st_mode);
}

int vv_case_read(const char *dir, struct data_case *dc, struct mpf_error *err)
{
	char path[1200];
	snprintf(path, sizeof path, "%s/case.txt", dir);
	return data_case_read(path, dc, err);
}

int vv_drop_radius(const char *dir, double *R, struct mpf_error *err)
{
	char path[1200];
	struct data_run run;
	struct data_case dc;
	snprintf(path, sizeof path, "%s/run.json", dir);
	int st = data_run_read(path, &run, err);
	if (st || (st = vv_case_read(dir, &dc, err)))
		return st;
	*R = sqrt(run.fluid * (dc.c.l0 * dc.c.l0) / M_PI);
	return MPF_OK;
}

/* --- benchmark values and checks --- */
static struct vv_item *item_new(struct vv_bench *b, const char *key)
{
	if (b->nit == b->cap) {
		size_t cap = b->cap ? 2 * b->cap : 32;
		struct vv_item *it = realloc(b->it, cap * sizeof *it);
		if (!it)
			return NULL;
		b->it = it;
		b->cap = cap;
	}
	struct vv_item *it = &b->it[b->nit++];
	memset(it, 0, sizeof *it);
	snprintf(it->key, sizeof it->key, "%s", key);
	return it;
}

int vv_put(struct vv_bench *b, const char *key, double v)
{
	struct vv_item *it = item_new(b, key);
	if (!it)
		return MPF_ENOMEM;
	it->v = v;
	return MPF_OK;
}

int vv_put_array(struct vv_bench *b, const char *key, const double *a, size_t n)
{
	struct vv_item *it = item_new(b, key);
	if (!it || !(it->a = malloc((n ? n : 1) * sizeof(double))))
		return MPF_ENOMEM;
	it->kind = 1;
	it->n = n;
	memcpy(it->a, a, n * sizeof(double));
	return MPF_OK;
}

int vv_put_text(struct vv_bench *b, const char *key, const char *fmt, ...)
{
	struct vv_item *it = item_new(b, key);
	if (!it)
		return MPF_ENOMEM;
	va_list ap, aq;
	va_start(ap, fmt);
	va_copy(aq, ap);
	int len = vsnprintf(NULL, 0, fmt, ap);
	va_end(ap);
	it->kind = 2;
	if (len < 0 || !(it->s = malloc((size_t)len + 1))) {
		va_end(aq);
		return MPF_ENOMEM;
	}
	vsnprintf(it->s, (size_t)len + 1, fmt, aq);
	va_end(aq);
	return MPF_OK;
}

const struct vv_item *vv_get(const struct vv_bench *b, const char *key)
{
	for (size_t i = 0; i < b->nit; i++)
		if (strcmp(b->it[i].key, key) == 0)
			return &b->it[i];
	return NULL;
}

void vv_bench_free(struct vv_bench *b)
{
	for (size_t i = 0; i < b->nit; i++) {
		free(b->it[i].a);
		free(b->it[i].s);
	}
	free(b->it);
	free(b->run_sigma);
	memset(b, 0, sizeof *b);
}

void vv_bench_realisations(struct vv_bench *b)
{
	double s = 0, q = 0;
	int n = 0;
	for (int k = 0; k < b->nk; k++)
		if (isfinite(b->sigma_k[k])) {
			s += b->sigma_k[k];
			n++;
		}
	b->sigma = n ? s / n : NAN;
	for (int k = 0; k < b->nk; k++)
		if (isfinite(b->sigma_k[k]))
			q += (b->sigma_k[k] - b->sigma) * (b->sigma_k[k] - b->sigma);
	b->sigma_spread = n > 1 ? sqrt(q / (n - 1)) : n ? 0.0 : NAN;
}

struct vv_check *vv_check_add(struct vv_checks *ck, const char *name, double value, double sd, double limit, int upper,
			      const char *fmt, ...)
{
	if (ck->n == ck->cap) {
		size_t cap = ck->cap ? 2 * ck->cap : 32;
		struct vv_check *c = realloc(ck->c, cap * sizeof *c);
		if (!c)
			return NULL;
		ck->c = c;
		ck->cap = cap;
	}
	struct vv_check *c = &ck->c[ck->n++];
	memset(c, 0, sizeof *c);
	snprintf(c->name, sizeof c->name, "%s", name);
	c->value = value;
	c->sd = sd;
	c->limit = limit;
	c->upper = upper;
	c->pass = upper ? value <= limit : value >= limit; /* NaN fails either way */
	va_list ap;
	va_start(ap, fmt);
	vsnprintf(c->reason, sizeof c->reason, fmt, ap);
	va_end(ap);
	return c;
}
