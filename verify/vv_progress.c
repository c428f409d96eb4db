/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The progress of make verify: the plan's costs as data, and the progress lines.
   vv plan writes, beside its makefile fragment, a CSV of the runs it planned
   (run,target,stamp,particle_steps); vv progress reads it through data/:
     start  before the first run (the fragment's vv-progress target): which runs are
            pending (run.json missing or older than its parameter stamp), their number
            and particle-steps, into a state file (a CSV, one row per event)
     done   after each run: its row appended to the state (the planned cost and the
            particle-steps its run.json says it took), then a line with the runs done, the
            share of the particle-steps, the time spent and an estimate of the time left.
   The estimate is by particle-steps. A run with an adaptive end is planned at its
   shortest; the rise takes five to seven times that. So the runs of a case still to come
   are expected to take what the finished runs of the same case took per planned
   particle-step (none finished: as planned). */
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "output.h"
#include "vv.h"

static const char state_header[] = "event,time,runs,particle_steps,run,actual,wall_s";

int vv_plan_costs_write(const char *path, const char *subset, const struct vv_plan_cost *rows, int n,
			struct mpf_error *err)
{
	char dir[4096];
	snprintf(dir, sizeof dir, "%s", path);
	char *slash = strrchr(dir, '/');
	if (slash && slash != dir) {
		*slash = 0;
		if (vv_mkdirs(dir))
			return mpf_fail(err, MPF_EIO, "%s: cannot create folder: %s", dir, strerror(errno));
	}
	struct output_file o;
	int st = output_open(&o, path, err);
	if (st)
		return st;
	/* particle-steps are whole numbers (fluid particles x steps): written exactly */
	fprintf(o.f,
		"# vv plan (subset %s): the runs and their expected cost in particle-steps, for vv progress\n"
		"run,target,stamp,particle_steps\n",
		subset);
	for (int i = 0; i < n; i++)
		fprintf(o.f, "%s,%s,%s,%.17g\n", rows[i].run, rows[i].target, rows[i].stamp, rows[i].cost);
	return output_commit(&o, err);
}

/* The case of a run, "capillary_rise" of "capillary_rise/s1". */
static void case_of(const char *run, char *name, size_t size)
{
	size_t n = strcspn(run, "/");
	snprintf(name, size, "%.*s", (int)(n < size ? n : size - 1), run);
}

/* The columns of the plan's CSV, -1 when one is missing. */
struct costs {
	struct data_text t;
	int run, target, stamp, cost;
};

static int costs_read(const char *path, struct costs *c, struct mpf_error *err)
{
	int st = data_text_read(path, &c->t, err);
	if (st)
		return st;
	c->run = data_text_col(&c->t, "run");
	c->target = data_text_col(&c->t, "target");
	c->stamp = data_text_col(&c->t, "stamp");
	c->cost = data_text_col(&c->t, "particle_steps");
	if (c->run < 0 || c->target < 0 || c->stamp < 0 || c->cost < 0) {
		data_text_free(&c->t);
		return mpf_fail(err, MPF_EINPUT, "%s: not a plan's costs (run,target,stamp,particle_steps)", path);
	}
	return MPF_OK;
}

/* Whether make would run target: it is missing, or its stamp is newer (make's test,
   to the nanosecond). */
static int pending(const char *target, const char *stamp)
{
	struct stat t, s;
	if (stat(target, &t))
		return 1;
	if (stat(stamp, &s))
		return 0;
	return s.st_mtim.tv_sec > t.st_mtim.tv_sec ||
	       (s.st_mtim.tv_sec == t.st_mtim.tv_sec && s.st_mtim.tv_nsec > t.st_mtim.tv_nsec);
}

/* Whether make's goals count the run: verify-<case> goals restrict the count to those
   cases; verify or gate-ci, or no verify-<case> goal, counts every run. */
static int wanted(const char *run, char *const *goals, int ngoals)
{
	int only = 0;
	for (int g = 0; g < ngoals; g++) {
		if (!strcmp(goals[g], "verify") || !strcmp(goals[g], "gate-ci"))
			return 1;
		if (strncmp(goals[g], "verify-", 7))
			continue;
		only = 1;
		size_t n = strlen(goals[g] + 7);
		if (!strncmp(run, goals[g] + 7, n) && run[n] == '/')
			return 1;
	}
	return !only;
}

/* What a case's runs planned and took: pending at the start (runs, particle-steps), and
   finished since. */
struct case_count {
	char name[64];
	long runs;
	double pending, planned_done, actual_done;
};

/* The count of a case, added when new; NULL when VV_PROGRESS_CASES are counted already. */
static struct case_count *case_count_of(struct case_count *cc, int *n, const char *name)
{
	for (int k = 0; k < *n; k++)
		if (!strcmp(cc[k].name, name))
			return &cc[k];
	if (*n == VV_PROGRESS_CASES)
		return NULL;
	struct case_count *x = &cc[(*n)++];
	memset(x, 0, sizeof *x);
	snprintf(x->name, sizeof x->name, "%s", name);
	return x;
}

int vv_progress_start(const char *costs, const char *state, char *const *goals, int ngoals, long now, FILE *out,
		      struct mpf_error *err)
{
	struct costs c;
	int st = costs_read(costs, &c, err);
	if (st)
		return st;
	long n = 0;
	double total = 0;
	struct case_count cc[VV_PROGRESS_CASES];
	int nc = 0;
	for (size_t i = 0; i < c.t.n; i++) {
		const char *run = data_text_get(&c.t, i, c.run);
		if (wanted(run, goals, ngoals) &&
		    pending(data_text_get(&c.t, i, c.target), data_text_get(&c.t, i, c.stamp))) {
			double cost = data_text_num(&c.t, i, c.cost);
			n++;
			total += cost;
			char name[64];
			case_of(run, name, sizeof name);
			struct case_count *x = case_count_of(cc, &nc, name);
			if (x)
				x->runs++, x->pending += cost;
		}
	}
	data_text_free(&c.t);
	struct output_file o;
	if ((st = output_open(&o, state, err)))
		return st;
	fprintf(o.f,
		"# vv progress: the pending runs of %s (in all, then by case), then one row per finished run\n%s\n"
		"start,%ld,%ld,%.17g,,,\n",
		costs, state_header, now, n, total);
	for (int k = 0; k < nc; k++)
		fprintf(o.f, "case,%ld,%ld,%.17g,%s,,\n", now, cc[k].runs, cc[k].pending, cc[k].name);
	if ((st = output_commit(&o, err)))
		return st;
	if (n > 0)
		fprintf(out, "verify: %ld solver runs to do, %.3g particle-steps\n", n, total);
	return MPF_OK;
}

void vv_progress_line(const struct vv_progress *p, long now, const char *run, FILE *out)
{
	long spent = now - p->t0;
	double done = p->done;
	/* the rest at the finished runs' own wall time per particle-step, shared by the jobs
	   make runs at once (the runs still going count as not begun); without their times,
	   at the pace so far */
	double left = p->timed_steps > 0 && p->timed_wall > 0
			      ? (p->total - done) * p->timed_wall / p->timed_steps / (p->jobs > 1 ? p->jobs : 1)
		      : done > 0 ? spent * (p->total - done) / done
				 : 0;
	/* the costs of the runs sum to the total to round-off: past the last run, or
	   after a run the start did not count, nothing is left */
	if (left < 0 || p->ndone >= p->runs)
		left = 0;
	if (done > p->total)
		done = p->total;
	fprintf(out, "verify: %ld of %ld runs done, %.0f%% of the particle-steps, %ld s spent, about %ld s left (%s)\n",
		p->ndone, p->runs, p->total > 0 ? 100 * done / p->total : 100, spent, (long)left, run);
}

int vv_progress_read(const char *state, struct vv_progress *p, struct mpf_error *err)
{
	struct data_text t;
	memset(p, 0, sizeof *p);
	int st = data_text_read(state, &t, err);
	if (st)
		return st;
	int ev = data_text_col(&t, "event"), tm = data_text_col(&t, "time"), nr = data_text_col(&t, "runs"),
	    cost = data_text_col(&t, "particle_steps"), run = data_text_col(&t, "run"),
	    act = data_text_col(&t, "actual"), wall = data_text_col(&t, "wall_s");
	int started = 0, nc = 0, bycase = 0;
	struct case_count cc[VV_PROGRESS_CASES];
	double planned_total = NAN, planned_done = 0;
	for (size_t i = 0; i < t.n; i++) {
		const char *e = data_text_get(&t, i, ev);
		const char *r = run >= 0 ? data_text_get(&t, i, run) : "";
		char name[64];
		case_of(r, name, sizeof name);
		if (!strcmp(e, "start")) { /* a later start begins the count again */
			memset(p, 0, sizeof *p);
			p->t0 = (long)data_text_num(&t, i, tm);
			p->runs = (long)data_text_num(&t, i, nr);
			planned_total = data_text_num(&t, i, cost);
			planned_done = 0;
			nc = bycase = 0;
			started = 1;
		} else if (!strcmp(e, "case")) {
			struct case_count *x = case_count_of(cc, &nc, r);
			if (x)
				x->pending += data_text_num(&t, i, cost);
			bycase = 1;
		} else if (!strcmp(e, "done")) {
			double planned = data_text_num(&t, i, cost),
			       measured = act >= 0 ? data_text_num(&t, i, act) : NAN;
			double actual = measured > 0 ? measured : planned; /* no run.json to say: as planned */
			double w = wall >= 0 ? data_text_num(&t, i, wall) : NAN;
			p->ndone++;
			p->done += actual;
			if (w > 0 && measured > 0)
				p->timed_steps += actual, p->timed_wall += w;
			planned_done += planned;
			struct case_count *x = case_count_of(cc, &nc, name);
			if (x)
				x->planned_done += planned, x->actual_done += actual;
		}
	}
	data_text_free(&t);
	if (!started || !isfinite(planned_total))
		return mpf_fail(err, MPF_EINPUT, "%s: no start row (%s)", state, state_header);
	/* what is left: each case's planned rest at the rate its finished runs took */
	double left = 0;
	if (bycase)
		for (int k = 0; k < nc; k++) {
			double rest = cc[k].pending - cc[k].planned_done, rate = 1;
			if (cc[k].planned_done > 0)
				rate = cc[k].actual_done / cc[k].planned_done;
			if (rest > 0)
				left += rest * rate;
		}
	else if (planned_total > planned_done)
		left = planned_total - planned_done; /* a state without case rows */
	p->total = p->done + left;
	return MPF_OK;
}

/* The particle-steps a finished run took, fluid particles x steps, and its wall time,
   from its run.json; NaN when it does not say. */
static void actual_cost(const char *target, double *steps, double *wall)
{
	struct data_run r;
	struct mpf_error e = { 0 };
	*steps = *wall = NAN;
	if (data_run_read(target, &r, &e) || r.fluid <= 0 || r.steps <= 0)
		return;
	*steps = (double)r.fluid * (double)r.steps;
	if (r.wall_s > 0)
		*wall = r.wall_s;
}

int vv_progress_done(const char *costs, const char *state, const char *run, long now, int jobs, FILE *out,
		     struct mpf_error *err)
{
	struct costs c;
	int st = costs_read(costs, &c, err);
	if (st)
		return st;
	double cost = NAN, actual = NAN, wall = NAN;
	for (size_t i = 0; i < c.t.n && isnan(cost); i++)
		if (!strcmp(data_text_get(&c.t, i, c.run), run)) {
			cost = data_text_num(&c.t, i, c.cost);
			actual_cost(data_text_get(&c.t, i, c.target), &actual, &wall);
		}
	data_text_free(&c.t);
	if (!isfinite(cost))
		return mpf_fail(err, MPF_EINPUT, "%s: no run %s", costs, run);
	/* one short line appended: runs that end together (make -j) do not mix their rows */
	FILE *f = fopen(state, "a");
	if (!f || fprintf(f, "done,%ld,,%.17g,%s,%.17g,%.17g\n", now, cost, run, actual, wall) < 0 || fclose(f))
		return mpf_fail(err, MPF_EIO, "%s: cannot append: %s", state, strerror(errno));
	struct vv_progress p;
	if ((st = vv_progress_read(state, &p, err)))
		return st;
	p.jobs = jobs;
	vv_progress_line(&p, now, run, out);
	return MPF_OK;
}

/* The runs make runs at once: -jN of MAKEFLAGS, at most the processors there are (-j
   alone: all of them); 1 outside make or without -j. */
static int make_jobs(void)
{
	const char *m = getenv("MAKEFLAGS");
	long cpus = sysconf(_SC_NPROCESSORS_ONLN), j = 1;
	if (cpus < 1)
		cpus = 1;
	for (const char *p = m ? strstr(m, "-j") : NULL; p; p = strstr(p + 2, "-j")) {
		if (p != m && p[-1] != ' ')
			continue;
		char *end;
		long v = strtol(p + 2, &end, 10);
		j = end == p + 2 ? cpus : v;
		break;
	}
	return (int)(j < 1 ? 1 : j > cpus ? cpus : j);
}

int vv_progress_main(int argc, char **argv)
{
	const char *use = "usage: vv progress start COSTS STATE [GOAL...] | vv progress done COSTS STATE RUN\n";
	if (argc < 5 || (strcmp(argv[2], "start") && strcmp(argv[2], "done")) ||
	    (!strcmp(argv[2], "done") && argc != 6)) {
		fputs(use, stderr);
		return 2;
	}
	struct mpf_error err = { 0 };
	struct stat s;
	long now = (long)time(NULL);
	int st;
	if (!strcmp(argv[2], "start"))
		st = vv_progress_start(argv[3], argv[4], argv + 5, argc - 5, now, stdout, &err);
	else if (stat(argv[4], &s))
		return 0; /* no state: the run was made outside make verify */
	else
		st = vv_progress_done(argv[3], argv[4], argv[5], now, make_jobs(), stdout, &err);
	/* a progress line that cannot be made must not fail the run it reports */
	if (st)
		fprintf(stderr, "vv progress: %s\n", err.msg);
	return 0;
}
