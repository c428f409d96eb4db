/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Benchmarks as data: the [verify] section of a case file (read here with libinih;
   the solver skips it) and its checks; the solver runs it implies and the makefile
   fragment that runs them are vv_plan.c's. A key `ci_<key>` replaces <key> in the CI
   subset. */
#include <errno.h>
#include <ini.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "vv.h"

enum vtype { T_WORD, T_WORDS, T_INT, T_NUM, T_VEC2, T_RADII, T_KNOWN, T_VARIANT };

struct vkey {
	const char *name;
	enum vtype type;
	size_t off, size;
	double lo, hi;
	const char *doc;
};

#define F(f) offsetof(struct vv_case, f), sizeof(((struct vv_case *)0)->f)
static const struct vkey vkeys[] = {
	{ "method", T_WORD, F(method), 0, 0, "analysis: oscillation | laplace | menisci | film" },
	{ "data_name", T_WORD, F(data_name), 0, 0, "stem of the figure-data files (default: the case name)" },
	{ "checks", T_WORDS, F(checks), 0, 0, "checks that apply: kernel clustering conservation es_final" },
	{ "galilean", T_WORD, F(galilean), 0, 0,
	  "variant that must stay with realisation 1 at least as long as realisation 2 does (Galilean invariance)" },
	{ "known", T_KNOWN, F(known), 0, 0,
	  "CHECK TEXT: why CHECK is known to fail (repeatable; shown with the failure)" },
	{ "realisations", T_INT, F(realisations), 1, VV_MAX_REAL, "runs per radius, seeds 1..K" },
	{ "perturb", T_NUM, F(perturb), 0, 0.5, "perturbation of the initial sites, units of l0" },
	{ "radii", T_RADII, F(radii), 1e-6, 1e3, "disk radii, one run set each (fluid_disk = cx cy R)" },
	{ "t_end", T_NUM, F(t_end), 1e-9, 1e9, "end time of the runs (default: the case's)" },
	{ "snapshot_every", T_NUM, F(snapshot_every), 0, 1e9, "snapshot interval of the runs (default: the case's)" },
	{ "fit_t0", T_NUM, F(fit_t0), 0, 1e9, "start of the fit window" },
	{ "fit_t1", T_NUM, F(fit_t1), 0, 1e9, "end of the fit window" },
	{ "avg_window", T_NUM, F(avg_window), 1e-9, 1e9, "length of the time average" },
	{ "inner_gap", T_VEC2, F(inner_gap), -1e6, 1e6, "x0 x1 of the fluid in the inner gap" },
	{ "outer_gap", T_VEC2, F(outer_gap), -1e6, 1e6, "x0 x1 of the fluid in the outer gap" },
	{ "wall_margin", T_NUM, F(wall_margin), 0, 1e6, "meniscus points at least this far from the walls" },
	{ "variant", T_VARIANT, F(variant), 0, 0, "NAME key=value ...: an extra run (seed 1)" },
	{ "subsets", T_WORDS, F(subsets), 0, 0, "the subsets that run this benchmark (default: full ci)" },
	{ "sigma_input", T_NUM, F(sigma_input), 0, 1e9,
	  "another code's runs: the sigma it was given (docs/foreign.md)" },
	{ "rho_outer", T_NUM, F(rho_outer), 0, 1e9,
	  "another code's drop: the density of the fluid around it (default 0)" },
};
#define NVKEYS (sizeof vkeys / sizeof vkeys[0])

struct vctx {
	struct vv_case *vc;
	int pass; /* 0: plain keys; 1: ci_ keys (CI subset only) */
	int have_msg;
	char msg[600];
	unsigned char given[NVKEYS];
};

static int vfail(struct vctx *x, const char *key, const char *fmt, const char *detail)
{
	if (!x->have_msg) {
		char d[400];
		snprintf(d, sizeof d, fmt, detail);
		snprintf(x->msg, sizeof x->msg, "[verify] key '%s': %s", key, d);
		x->have_msg = 1;
	}
	return 0;
}

static int parse_nums(const char *s, double *out, int max, int *n)
{
	*n = 0;
	for (const char *p = s;;) {
		while (*p == ' ' || *p == '\t' || *p == ',')
			p++;
		if (!*p)
			return 1;
		char *end;
		errno = 0;
		double v = strtod(p, &end);
		if (end == p || errno || !isfinite(v) || *n == max)
			return 0;
		out[(*n)++] = v;
		p = end;
	}
}

static int set_vkey(struct vctx *x, const struct vkey *k, const char *key, const char *value)
{
	struct vv_case *vc = x->vc;
	char *base = (char *)vc + k->off;
	double v[VV_MAX_RADII];
	int n;
	switch (k->type) {
	case T_WORD:
		if (strlen(value) >= k->size || strpbrk(value, " \t'\"$"))
			return vfail(x, key, "'%s' is not one word (or too long)", value);
		strcpy(base, value);
		return 1;
	case T_WORDS:
		if (strlen(value) >= k->size || strpbrk(value, "'\"$"))
			return vfail(x, key, "'%s' is too long or quoted", value);
		strcpy(base, value);
		return 1;
	case T_KNOWN:
		if (vc->nknown == 8 || strlen(value) >= 256)
			return vfail(x, key, "more than 8 entries or longer than 255 characters%s", "");
		strcpy(vc->known[vc->nknown++], value);
		return 1;
	case T_VARIANT: {
		if (vc->nvariants == VV_MAX_VARIANTS)
			return vfail(x, key, "more than %s variants", "4");
		struct vv_variant *w = &vc->variant[vc->nvariants];
		memset(w, 0, sizeof *w);
		char buf[512];
		snprintf(buf, sizeof buf, "%s", value);
		int tok = 0;
		for (char *s = strtok(buf, " \t"); s; s = strtok(NULL, " \t"), tok++) {
			if (tok == 0) {
				if (strchr(s, '=') || strlen(s) >= sizeof w->name)
					return vfail(x, key, "'%s': expected NAME key=value ...", value);
				strcpy(w->name, s);
			} else if (!strchr(s, '=') || w->nsets == VV_MAX_SETS || strlen(s) >= 128 ||
				   strpbrk(s, "'\"$")) {
				return vfail(x, key, "'%s': expected NAME key=value ... (commas inside a value)",
					     value);
			} else {
				strcpy(w->sets[w->nsets++], s);
			}
		}
		if (!tok)
			return vfail(x, key, "'%s': expected NAME key=value ...", value);
		vc->nvariants++;
		return 1;
	}
	case T_INT:
	case T_NUM:
	case T_VEC2:
	case T_RADII: {
		int want = k->type == T_VEC2 ? 2 : k->type == T_RADII ? 0 : 1;
		if (!parse_nums(value, v, k->type == T_RADII ? VV_MAX_RADII : 2, &n) || (want && n != want) || n == 0)
			return vfail(x, key, "'%s' is not the right count of numbers", value);
		for (int i = 0; i < n; i++)
			if (v[i] < k->lo || v[i] > k->hi || (k->type == T_INT && v[i] != floor(v[i])))
				return vfail(x, key, "'%s' out of range", value);
		if (k->type == T_INT)
			*(int *)base = (int)v[0];
		else if (k->type == T_NUM)
			*(double *)base = v[0];
		else
			memcpy(base, v, n * sizeof(double));
		if (k->type == T_RADII)
			vc->nradii = n;
		return 1;
	}
	}
	return 0;
}

static int vhandler(void *user, const char *section, const char *name, const char *value)
{
	struct vctx *x = user;
	if (strcmp(section, "verify") != 0)
		return 1; /* the solver's keys: case_load checks them */
	int ci = strncmp(name, "ci_", 3) == 0;
	const char *key = ci ? name + 3 : name;
	for (size_t i = 0; i < NVKEYS; i++) {
		if (strcmp(vkeys[i].name, key) != 0)
			continue;
		if (ci && (vkeys[i].type == T_KNOWN || vkeys[i].type == T_VARIANT))
			return vfail(x, name, "a repeatable key has no CI form%s", "");
		if (ci != x->pass) {
			/* not applied in this pass, but checked: parse into a scratch copy */
			struct vv_case *scratch = malloc(sizeof *scratch);
			if (!scratch)
				return vfail(x, name, "out of memory%s", "");
			*scratch = *x->vc;
			struct vctx y = *x;
			y.vc = scratch;
			int ok = set_vkey(&y, &vkeys[i], name, value);
			free(scratch);
			if (!ok) {
				x->have_msg = y.have_msg;
				memcpy(x->msg, y.msg, sizeof x->msg);
			}
			return ok;
		}
		x->given[i] = 1;
		return set_vkey(x, &vkeys[i], name, value);
	}
	return vfail(x, name, "unknown key%s (see verify/vv_case.c for the keys)", "");
}

int vv_word_in(const char *list, const char *word)
{
	size_t n = strlen(word);
	for (const char *p = list; n && p && (p = strstr(p, word)); p += n)
		if ((p == list || p[-1] == ' ' || p[-1] == '\t') && (!p[n] || p[n] == ' ' || p[n] == '\t'))
			return 1;
	return 0;
}

int vv_case_in_subset(const struct vv_case *vc)
{
	return vv_word_in(vc->subsets, vc->subset);
}

int vv_case_has_check(const struct vv_case *vc, const char *check)
{
	return vv_word_in(vc->checks, check);
}

/* The [verify] section from the case's text: parsed twice for the CI subset, whose ci_
   keys override; given: the plain keys given */
static int read_verify(struct vv_case *vc, const char *text, const char *path, unsigned char given[NVKEYS],
		       struct mpf_error *err)
{
	struct vctx x = { .vc = vc };
	for (x.pass = 0; x.pass <= (strcmp(vc->subset, "ci") == 0); x.pass++) {
		int rc = ini_parse_string(text, vhandler, &x);
		if (rc)
			return mpf_fail(err, MPF_EINPUT, "%s:%d: %s", path, rc, x.have_msg ? x.msg : "syntax error");
		if (x.pass == 0)
			memcpy(given, x.given, NVKEYS);
	}
	return MPF_OK;
}

/* What the [verify] keys must satisfy together and with the case. */
static int check_verify(struct vv_case *vc, const char *path, const unsigned char given[NVKEYS], struct mpf_error *err)
{
	if (!given[0])
		return mpf_fail(err, MPF_EINPUT, "%s: [verify] needs the key 'method'", path);
	if (!vv_method_find(vc->method))
		return mpf_fail(err, MPF_EINPUT, "%s: [verify] key 'method': unknown method '%s'", path, vc->method);
	/* the keys each method reads */
	static const char *const needs[][2] = { { "oscillation", "fit_t0 fit_t1" },
						{ "laplace", "radii avg_window" },
						{ "menisci", "inner_gap outer_gap wall_margin avg_window" },
						{ "film", "avg_window" } };
	for (size_t m = 0; m < sizeof needs / sizeof needs[0]; m++)
		for (size_t i = 0; i < NVKEYS && !strcmp(needs[m][0], vc->method); i++) {
			size_t len = strlen(vkeys[i].name);
			const char *p = strstr(needs[m][1], vkeys[i].name);
			if (p && (p[len] == ' ' || !p[len]) && !given[i])
				return mpf_fail(err, MPF_EINPUT, "%s: [verify] method '%s' needs the key '%s'", path,
						vc->method, vkeys[i].name);
		}
	if (vc->c.end_watch &&
	    (!(vc->avg_window > 0) || fabs(vc->avg_window - vc->c.end_window) > 1e-12 * vc->c.end_window))
		return mpf_fail(err, MPF_EINPUT,
				"%s: [verify] key 'avg_window' (%g) must equal the case's end_window (%g): "
				"the run ends at the end of its averaging window",
				path, vc->avg_window, vc->c.end_window);
	if (!vc->subsets[0])
		snprintf(vc->subsets, sizeof vc->subsets, "full ci");
	for (const char *p = vc->subsets; *p;) {
		size_t n = strcspn(p, " \t");
		if (n && !(n == 4 && !strncmp(p, "full", 4)) && !(n == 2 && !strncmp(p, "ci", 2)))
			return mpf_fail(err, MPF_EINPUT, "%s: [verify] key 'subsets': '%.*s' is not full or ci", path,
					(int)n, p);
		p += n + strspn(p + n, " \t");
	}
	if (!vc->data_name[0])
		snprintf(vc->data_name, sizeof vc->data_name, "%s", vc->name);
	if (vc->nradii && vc->c.fluid_disk.n != 1)
		return mpf_fail(err, MPF_EINPUT, "%s: [verify] key 'radii' needs exactly one fluid_disk", path);
	if (vc->galilean[0]) {
		int found = 0;
		for (int i = 0; i < vc->nvariants; i++)
			found |= strcmp(vc->variant[i].name, vc->galilean) == 0;
		if (!found)
			return mpf_fail(err, MPF_EINPUT, "%s: [verify] key 'galilean': no variant '%s'", path,
					vc->galilean);
	}
	return MPF_OK;
}

/* vv_case_load and vv_case_load_text: the case and its [verify] section from one text,
   the file's (read once, with the solver's guards) when text is NULL */
static int case_from(struct vv_case *vc, const char *path, const char *text, const char *subset, struct mpf_error *err)
{
	memset(vc, 0, sizeof *vc);
	if (strcmp(subset, "full") && strcmp(subset, "ci"))
		return mpf_fail(err, MPF_EINPUT, "--subset '%s': expected full or ci", subset);
	snprintf(vc->subset, sizeof vc->subset, "%s", subset);
	snprintf(vc->path, sizeof vc->path, "%s", path);
	const char *base = strrchr(path, '/');
	base = base ? base + 1 : path;
	snprintf(vc->name, sizeof vc->name, "%.*s", (int)strcspn(base, "."), base);
	case_defaults(&vc->c);
	char *own = NULL;
	if (!text) {
		char why[300];
		text = own = case_read_file(path, why, sizeof why);
		if (!text)
			return mpf_fail(err, MPF_EINPUT, "%s", why);
	}
	unsigned char given[NVKEYS];
	int st = case_load_string(&vc->c, text, path, err);
	if (!st) {
		vc->realisations = 1;
		vc->sigma_input = NAN;
		vc->t_end = vc->c.t_end;
		vc->snapshot_every = vc->c.snapshot_every;
		st = read_verify(vc, text, path, given, err);
	}
	free(own);
	return st ? st : check_verify(vc, path, given, err);
}

int vv_case_load(struct vv_case *vc, const char *path, const char *subset, struct mpf_error *err)
{
	return case_from(vc, path, NULL, subset, err);
}

int vv_case_load_text(struct vv_case *vc, const char *text, const char *name, const char *subset, struct mpf_error *err)
{
	return case_from(vc, name, text, subset, err);
}
