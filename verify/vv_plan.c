/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The solver runs a benchmark implies (vv_case_runs: radii, realisations, variants) and
   the makefile fragment that runs them (vv plan), with a stamp of each run's resolved
   parameters. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "sim.h"
#include "vv.h"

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

int vv_case_runs(const struct vv_case *vc, const char *root, struct vv_run *runs, int *nruns, struct mpf_error *err)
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
	char run[200], target[700], stamp[700], cmd[2600]; /* run: case/variant */
	double cost;                                       /* particle-steps expected, for the progress lines */
	double longest; /* particle-steps to t_end, to start the longest runs first */
	int ci;         /* case index */
};

static int cost_desc(const void *a, const void *b)
{
	const struct planned *p = a, *q = b;
	if (p->longest != q->longest)
		return (p->longest < q->longest) - (p->longest > q->longest);
	return (p->cost < q->cost) - (p->cost > q->cost);
}

/* The resolved parameters of a run (case_write) and its particle count. */
static int plan_one(const struct vv_case *vc, const struct vv_run *r, const char *stampdir, struct planned *p,
		    struct mpf_error *err)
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
	snprintf(p->run, sizeof p->run, "%s/%s", vc->name, r->variant);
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

int vv_plan(FILE *f, struct vv_case *cases, int ncases, const char *root, const char *stampdir, const char *costs,
	    struct mpf_error *err)
{
	struct planned *p = calloc((size_t)ncases * VV_MAX_RUNS, sizeof *p);
	struct vv_run *runs = calloc(VV_MAX_RUNS, sizeof *runs);
	struct vv_plan_cost *pc = calloc((size_t)ncases * VV_MAX_RUNS, sizeof *pc);
	int np = 0, st = MPF_OK;
	if (!p || !runs || !pc) {
		st = mpf_fail(err, MPF_ENOMEM, "out of memory");
		goto done;
	}
	fprintf(f,
		"# Generated by vv plan (subset %s): one target per solver run, do not edit.\n"
		"# A run's .cmd stamp holds its command and resolved parameters; it changes only when\n"
		"# they do, so make re-runs only what changed. mpf's exit 3 (run failed, output kept)\n"
		"# is the judge's to report. $(RUN), empty by default, is a launcher put before each\n"
		"# run (make -j64 verify RUN='srun -n1'); it is not part of the stamp.\n",
		ncases ? cases[0].subset : "?");
	/* progress: vv-progress, an order-only prerequisite of every run, notes the
	   pending runs before the first starts; each run prints a line when it ends. Both
	   read the runs' costs from the plan's CSV (vv progress, verify/vv_progress.c). */
	fprintf(f,
		"VV_PLAN_COSTS := %s\nVV_PROGRESS ?= $(B)/progress-%s\n"
		".PHONY: vv-progress\nvv-progress:\n\t@$(B)/vv progress start $(VV_PLAN_COSTS) "
		"$(VV_PROGRESS) $(MAKECMDGOALS)\n",
		costs, ncases ? cases[0].subset : "x");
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
		fprintf(f,
			"\n.PHONY: verify-%s\nverify-%s: $(B)/vv $(VV_RUNS_%s)\n"
			"\t$(B)/vv judge %s --runs %s --out $(O)/results-%s.json --subset %s\n",
			cases[c].name, cases[c].name, cases[c].name, cases[c].path, root, cases[c].name,
			cases[c].subset);
	}
	qsort(p, np, sizeof *p, cost_desc);
	fprintf(f,
		"\n# All runs, the longest first (particle-steps to t_end), so that make -j packs them well.\nVV_RUNS :=");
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
		   then prints a progress line (vv progress done) */
		fprintf(f,
			"\n%s: %s $(B)/mpf | vv-progress\n\t@rm -rf %s\n"
			"\t%.*s$(RUN) %s || [ $$? -eq 3 ]\n\t@$(B)/vv progress done $(VV_PLAN_COSTS) $(VV_PROGRESS) %s\n",
			p[i].target, p[i].stamp, dir, (int)(mpf - p[i].cmd), p[i].cmd, mpf, p[i].run);
		pc[i] = (struct vv_plan_cost){ p[i].run, p[i].target, p[i].stamp, p[i].cost };
	}
	st = vv_plan_costs_write(costs, ncases ? cases[0].subset : "x", pc, np, err);
done:
	free(p);
	free(runs);
	free(pc);
	return st;
}
