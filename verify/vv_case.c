/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Benchmarks as data: the [verify] section of a case file (read here with libinih;
   the solver skips it), the list of solver runs it implies, and the makefile
   fragment that runs them. A key `ci_<key>` replaces <key> in the CI subset. */
#include <errno.h>
#include <ini.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "sim.h"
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
	{ "galilean", T_WORD, F(galilean), 0, 0, "variant that must stay with realisation 1 at least as long as realisation 2 does (Galilean invariance)" },
	{ "known", T_KNOWN, F(known), 0, 0, "CHECK TEXT: why CHECK is known to fail (repeatable; shown with the failure)" },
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
	{ "sigma_input", T_NUM, F(sigma_input), 0, 1e9, "another code's runs: the sigma it was given (docs/foreign.md)" },
	{ "rho_outer", T_NUM, F(rho_outer), 0, 1e9, "another code's drop: the density of the fluid around it (default 0)" },
};
#define NVKEYS (sizeof vkeys / sizeof vkeys[0])

struct vctx {
	struct vv_case *vc;
	int pass;                  /* 0: plain keys; 1: ci_ keys (CI subset only) */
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
			} else if (!strchr(s, '=') || w->nsets == VV_MAX_SETS || strlen(s) >= 128 || strpbrk(s, "'\"$")) {
				return vfail(x, key, "'%s': expected NAME key=value ... (commas inside a value)", value);
			} else {
				strcpy(w->sets[w->nsets++], s);
			}
		}
		if (!tok)
			return vfail(x, key, "'%s': expected NAME key=value ...", value);
		vc->nvariants++;
		return 1;
	}
	case T_INT: case T_NUM: case T_VEC2: case T_RADII: {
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
		return 1;  /* the solver's keys: case_load checks them */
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

int vv_case_load(struct vv_case *vc, const char *path, const char *subset, struct mpf_error *err)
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
	int st = case_load(&vc->c, path, NULL, 0, err);
	if (st)
		return st;
	vc->realisations = 1;
	vc->sigma_input = NAN;
	vc->t_end = vc->c.t_end;
	vc->snapshot_every = vc->c.snapshot_every;
	struct vctx x = { .vc = vc };
	unsigned char given[NVKEYS];
	/* the [verify] section: the file read once, with the solver's guards, and parsed
	   from that text (twice for the CI subset, whose ci_ keys override) */
	char why[300];
	char *text = case_read_file(path, why, sizeof why);
	if (!text)
		return mpf_fail(err, MPF_EIO, "%s", why);
	for (x.pass = 0; x.pass <= (strcmp(subset, "ci") == 0); x.pass++) {
		int rc = ini_parse_string(text, vhandler, &x);
		if (rc) {
			free(text);
			return mpf_fail(err, MPF_EINPUT, "%s:%d: %s", path, rc,
					x.have_msg ? x.msg : "syntax error");
		}
		if (x.pass == 0)
			memcpy(given, x.given, sizeof given);
	}
	free(text);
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
	if (vc->c.end_watch && (!(vc->avg_window > 0) || fabs(vc->avg_window - vc->c.end_window) > 1e-12 * vc->c.end_window))
		return mpf_fail(err, MPF_EINPUT, "%s: [verify] key 'avg_window' (%g) must equal the case's end_window (%g): "
				"the run ends at the end of its averaging window", path, vc->avg_window, vc->c.end_window);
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
			return mpf_fail(err, MPF_EINPUT, "%s: [verify] key 'galilean': no variant '%s'", path, vc->galilean);
	}
	return MPF_OK;
}

/* The shortest decimal that reads back as the same double. */
static const char *num(char *buf, double v)
{
	for (int p = 6; p <= 17; p++) {
		snprintf(buf, 32, "%.*g", p, v);
		if (strtod(buf, NULL) == v)
			break;
	}
	return buf;
}

static void run_sets(struct vv_run *r, const struct vv_case *vc, double radius, int seed)
{
	char a[32], b[32], c[32];
	r->nsets = 0;
	snprintf(r->sets[r->nsets++], 160, "perturb=%s", num(a, vc->perturb));
	snprintf(r->sets[r->nsets++], 160, "seed=%d", seed);
	if (isfinite(radius))
		snprintf(r->sets[r->nsets++], 160, "fluid_disk=%s,%s,%s", num(a, vc->c.fluid_disk.v[0][0]),
			 num(b, vc->c.fluid_disk.v[0][1]), num(c, radius));
	if (vc->t_end != vc->c.t_end)
		snprintf(r->sets[r->nsets++], 160, "t_end=%s", num(a, vc->t_end));
	if (vc->snapshot_every != vc->c.snapshot_every)
		snprintf(r->sets[r->nsets++], 160, "snapshot_every=%s", num(a, vc->snapshot_every));
}

int vv_case_runs(const struct vv_case *vc, const char *root, struct vv_run *runs, int *nruns,
		 struct mpf_error *err)
{
	char tsuf[32] = "";
	if (vc->t_end != vc->c.t_end)
		snprintf(tsuf, sizeof tsuf, "_t%g", vc->t_end);
	int n = 0, nr = vc->nradii ? vc->nradii : 1, first = vc->first_seed > 0 ? vc->first_seed : 1;
	for (int i = 0; i < nr; i++)
		for (int k = 1; k <= vc->realisations; k++, n++) {
			struct vv_run *r = &runs[n];
			memset(r, 0, sizeof *r);
			r->radius = vc->nradii ? vc->radii[i] : NAN;
			r->k = k;
			r->seed = first + k - 1;
			char rad[40] = "";
			if (vc->nradii)
				snprintf(rad, sizeof rad, "R%g_", r->radius);
			snprintf(r->variant, sizeof r->variant, "%ss%d%s", rad, r->seed, tsuf);
			run_sets(r, vc, r->radius, r->seed);
		}
	/* the variants copy realisation 1 of the case's own seeds; another set of seeds
	   (vv --first-seed, for the error-bar study) has none */
	for (int v = 0; v < (first == 1 ? vc->nvariants : 0); v++, n++) {
		struct vv_run *r = &runs[n];
		memset(r, 0, sizeof *r);
		r->radius = vc->nradii ? vc->radii[0] : NAN;
		r->seed = 1;
		r->k = 1;
		r->extra = v + 1;
		snprintf(r->variant, sizeof r->variant, "%s_s1%s", vc->variant[v].name, tsuf);
		run_sets(r, vc, r->radius, 1);
		for (int s = 0; s < vc->variant[v].nsets; s++)
			snprintf(r->sets[r->nsets++], 160, "%s", vc->variant[v].sets[s]);
	}
	for (int i = 0; i < n; i++)
		if ((size_t)snprintf(runs[i].dir, sizeof runs[i].dir, "%s/%s/%s", root, vc->name, runs[i].variant) >=
		    sizeof runs[i].dir)
			return mpf_fail(err, MPF_EINPUT, "%s: run folder name too long", vc->path);
	*nruns = n;
	return MPF_OK;
}

/* Write text to path unless the file already holds exactly that text, so that make
   re-runs a solver run only when its resolved parameters change. */
static int write_if_changed(const char *path, const char *text, struct mpf_error *err)
{
	FILE *f = fopen(path, "r");
	if (f) {
		size_t n = strlen(text), same = 1, got = 0;
		int ch;
		while ((ch = fgetc(f)) != EOF && same)
			same = got < n && text[got++] == ch;
		fclose(f);
		if (same && got == n)
			return MPF_OK;
	}
	f = fopen(path, "w");
	if (!f || fputs(text, f) < 0 || fclose(f))
		return mpf_fail(err, MPF_EIO, "%s: cannot write the run stamp", path);
	return MPF_OK;
}

struct planned {
	char target[700], stamp[700], cmd[2600];
	double cost;               /* particle-steps expected, for the progress lines */
	double longest;            /* particle-steps to t_end, to start the longest runs first */
	int ci;                    /* case index */
};

static int cost_desc(const void *a, const void *b)
{
	const struct planned *p = a, *q = b;
	if (p->longest != q->longest)
		return (p->longest < q->longest) - (p->longest > q->longest);
	return (p->cost < q->cost) - (p->cost > q->cost);
}

/* The resolved parameters of a run (case_write) and its particle count. */
static int plan_one(const struct vv_case *vc, const struct vv_run *r, const char *stampdir,
		    struct planned *p, struct mpf_error *err)
{
	const char *sets[VV_MAX_SETS + 4];
	for (int s = 0; s < r->nsets; s++)
		sets[s] = r->sets[s];
	struct case_params c;
	case_defaults(&c);
	int st = case_load(&c, vc->path, sets, r->nsets, err);
	struct sim s;
	if (!st)
		st = sim_init(&s, &c, err);
	if (st) {
		sim_free(&s);
		char m[sizeof err->msg];
		snprintf(m, sizeof m, "%s", err->msg);
		snprintf(err->msg, sizeof err->msg, "%.200s (run %.60s): %.700s", vc->path, r->variant, m);
		return st;
	}
	/* a run with an adaptive end is costed at its shortest, settle_until + 2 windows
	   (most static runs end there), and started in the order of its longest, t_end: a
	   run that may take long (the rise) must not be left to the end of make -j */
	double t_run = c.end_watch ? fmin(c.t_end, c.settle_until + 2 * c.end_window) : c.t_end;
	p->cost = (double)s.P.nf * (double)lround(t_run / c.dt);
	p->longest = (double)s.P.nf * (double)lround(c.t_end / c.dt);
	sim_free(&s);
	int n = snprintf(p->cmd, sizeof p->cmd, "OMP_NUM_THREADS=1 $(B)/mpf %s --out %s --quiet", vc->path, r->dir);
	for (int k = 0; k < r->nsets; k++)
		n += snprintf(p->cmd + n, sizeof p->cmd - n, " --set '%s'", r->sets[k]);
	snprintf(p->target, sizeof p->target, "%s/run.json", r->dir);
	snprintf(p->stamp, sizeof p->stamp, "%s/%s/%s.cmd", stampdir, vc->name, r->variant);
	char dir[700];
	snprintf(dir, sizeof dir, "%s/%s", stampdir, vc->name);
	if (vv_mkdirs(dir))
		return mpf_fail(err, MPF_EIO, "%s: cannot create folder", dir);
	char *text = NULL;
	size_t len = 0;
	FILE *m = open_memstream(&text, &len);
	if (!m)
		return mpf_fail(err, MPF_ENOMEM, "out of memory");
	fprintf(m, "%s\n", p->cmd);
	case_write(&c, m);
	fclose(m);
	st = write_if_changed(p->stamp, text, err);
	free(text);
	return st;
}

int vv_plan(FILE *f, struct vv_case *cases, int ncases, const char *root, const char *stampdir,
	    struct mpf_error *err)
{
	struct planned *p = calloc((size_t)ncases * VV_MAX_RUNS, sizeof *p);
	struct vv_run *runs = calloc(VV_MAX_RUNS, sizeof *runs);
	int np = 0, st = MPF_OK;
	if (!p || !runs) {
		st = mpf_fail(err, MPF_ENOMEM, "out of memory");
		goto done;
	}
	fprintf(f, "# Generated by vv plan (subset %s): one target per solver run, do not edit.\n"
		"# A run's .cmd stamp holds its command and resolved parameters; it changes only when\n"
		"# they do, so make re-runs only what changed. mpf's exit 3 (run failed, output kept)\n"
		"# is the judge's to report. $(RUN), empty by default, is a launcher put before each\n"
		"# run (make -j64 verify RUN='srun -n1'); it is not part of the stamp.\n", ncases ? cases[0].subset : "?");
	/* progress: vv-progress, an order-only prerequisite of every run, notes the
	   pending runs before the first starts; each run prints a line when it ends */
	fprintf(f, "VV_PLAN_FILE := $(lastword $(MAKEFILE_LIST))\nVV_PROGRESS ?= $(B)/progress-%s\n"
		".PHONY: vv-progress\nvv-progress:\n\t@B=$(B) sh verify/progress.sh start $(VV_PLAN_FILE) "
		"$(VV_PROGRESS) $(MAKECMDGOALS)\n", ncases ? cases[0].subset : "x");
	for (int c = 0; c < ncases; c++) {
		int nr;
		if ((st = vv_case_runs(&cases[c], root, runs, &nr, err)))
			goto done;
		fprintf(f, "\nVV_RUNS_%s :=", cases[c].name);
		for (int r = 0; r < nr; r++, np++) {
			p[np].ci = c;
			if ((st = plan_one(&cases[c], &runs[r], stampdir, &p[np], err)))
				goto done;
			fprintf(f, " \\\n  %s", p[np].target);
		}
		fprintf(f, "\n.PHONY: verify-%s\nverify-%s: $(B)/vv $(VV_RUNS_%s)\n"
			"\t$(B)/vv judge %s --runs %s --out $(O)/results-%s.json --subset %s\n",
			cases[c].name, cases[c].name, cases[c].name, cases[c].path, root, cases[c].name,
			cases[c].subset);
	}
	qsort(p, np, sizeof *p, cost_desc);
	fprintf(f, "\n# All runs, the longest first (particle-steps to t_end), so that make -j packs them well.\nVV_RUNS :=");
	for (int i = 0; i < np; i++)
		fprintf(f, " \\\n  %s", p[i].target);
	fprintf(f, "\n");
	for (int i = 0; i < np; i++) {
		char dir[700];
		snprintf(dir, sizeof dir, "%.*s", (int)(strlen(p[i].target) - strlen("/run.json")), p[i].target);
		/* $(RUN) goes into the recipe only, after the environment: the stamps stay
		   as they were, so a launcher (or its introduction) re-runs nothing */
		const char *mpf = strstr(p[i].cmd, "$(B)/mpf");
		/* vv-progress (order-only, Makefile) notes the pending runs first; each run
		   then prints a progress line (verify/progress.sh) */
		fprintf(f, "\n# %.6g particle-steps\n%s: %s $(B)/mpf | vv-progress\n\t@rm -rf %s\n"
			"\t%.*s$(RUN) %s || [ $$? -eq 3 ]\n\t@sh verify/progress.sh done $(VV_PROGRESS) %.6g %.*s\n",
			p[i].cost, p[i].target, p[i].stamp, dir, (int)(mpf - p[i].cmd), p[i].cmd, mpf, p[i].cost,
			(int)(strlen(dir) - strlen(root) - 1), dir + strlen(root) + 1);
	}
done:
	free(p);
	free(runs);
	return st;
}
