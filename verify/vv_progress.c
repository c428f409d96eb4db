/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The progress of make verify: the plan's costs as data, and the progress lines.
   vv plan writes, beside its makefile fragment, a CSV of the runs it planned
   (run,target,stamp,particle_steps); vv progress reads it through data/:
     start  before the first run (the fragment's vv-progress target): which runs are
            pending (run.json missing or older than its parameter stamp), their number
            and particle-steps, into a state file (a CSV, one row per event)
     done   after each run: its row appended to the state, then a line with the runs
            done, the share of the particle-steps, the time spent and an estimate of the
            time left (by particle-steps). */
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>

#include "output.h"
#include "vv.h"

static const char state_header[] = "event,time,runs,particle_steps,run";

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

int vv_progress_start(const char *costs, const char *state, char *const *goals, int ngoals, long now, FILE *out,
		      struct mpf_error *err)
{
	struct costs c;
	int st = costs_read(costs, &c, err);
	if (st)
		return st;
	long n = 0;
	double total = 0;
	for (size_t i = 0; i < c.t.n; i++) {
		const char *run = data_text_get(&c.t, i, c.run);
		if (wanted(run, goals, ngoals) &&
		    pending(data_text_get(&c.t, i, c.target), data_text_get(&c.t, i, c.stamp))) {
			n++;
			total += data_text_num(&c.t, i, c.cost);
		}
	}
	data_text_free(&c.t);
	struct output_file o;
	if ((st = output_open(&o, state, err)))
		return st;
	fprintf(o.f, "# vv progress: the pending runs of %s, then one row per finished run\n%s\nstart,%ld,%ld,%.17g,\n",
		costs, state_header, now, n, total);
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
	double left = done > 0 ? spent * (p->total - done) / done : 0;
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
	    cost = data_text_col(&t, "particle_steps");
	int started = 0;
	for (size_t i = 0; i < t.n; i++) {
		const char *e = data_text_get(&t, i, ev);
		if (!strcmp(e, "start")) { /* a later start begins the count again */
			memset(p, 0, sizeof *p);
			p->t0 = (long)data_text_num(&t, i, tm);
			p->runs = (long)data_text_num(&t, i, nr);
			p->total = data_text_num(&t, i, cost);
			started = 1;
		} else if (!strcmp(e, "done")) {
			p->ndone++;
			p->done += data_text_num(&t, i, cost);
		}
	}
	data_text_free(&t);
	if (!started || !isfinite(p->total))
		return mpf_fail(err, MPF_EINPUT, "%s: no start row (%s)", state, state_header);
	return MPF_OK;
}

int vv_progress_done(const char *costs, const char *state, const char *run, long now, FILE *out, struct mpf_error *err)
{
	struct costs c;
	int st = costs_read(costs, &c, err);
	if (st)
		return st;
	double cost = NAN;
	for (size_t i = 0; i < c.t.n && isnan(cost); i++)
		if (!strcmp(data_text_get(&c.t, i, c.run), run))
			cost = data_text_num(&c.t, i, c.cost);
	data_text_free(&c.t);
	if (!isfinite(cost))
		return mpf_fail(err, MPF_EINPUT, "%s: no run %s", costs, run);
	/* one short line appended: runs that end together (make -j) do not mix their rows */
	FILE *f = fopen(state, "a");
	if (!f || fprintf(f, "done,%ld,,%.17g,%s\n", now, cost, run) < 0 || fclose(f))
		return mpf_fail(err, MPF_EIO, "%s: cannot append: %s", state, strerror(errno));
	struct vv_progress p;
	if ((st = vv_progress_read(state, &p, err)))
		return st;
	vv_progress_line(&p, now, run, out);
	return MPF_OK;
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
		st = vv_progress_done(argv[3], argv[4], argv[5], now, stdout, &err);
	/* a progress line that cannot be made must not fail the run it reports */
	if (st)
		fprintf(stderr, "vv progress: %s\n", err.msg);
	return 0;
}
