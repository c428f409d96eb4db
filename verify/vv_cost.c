/* SPDX-License-Identifier: GPL-3.0-or-later */
/* What the solver runs cost, from their run.json through data/: vv cost, the Markdown
   table of docs/performance.md (What a verify costs), and vv field, one member of a
   run.json for the benchmark scripts (verify/bench_lib.sh). */
#include <glob.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "vv.h"

struct cost_row {
	char line[400];
	double ps; /* particle-steps as the table shows them, to 3 digits */
};

/* the most particle-steps first; equal ones by the line, the later name first */
static int row_desc(const void *a, const void *b)
{
	const struct cost_row *p = a, *q = b;
	if (p->ps != q->ps)
		return (p->ps < q->ps) - (p->ps > q->ps);
	return -strcmp(p->line, q->line);
}

int vv_cost_table(const char *root, FILE *out, struct mpf_error *err)
{
	char pat[4096];
	snprintf(pat, sizeof pat, "%s/*/*/run.json", root);
	glob_t g;
	int gr = glob(pat, 0, NULL, &g);
	if (gr && gr != GLOB_NOMATCH)
		return mpf_fail(err, MPF_EIO, "%s: cannot list the run folders", root);
	size_t n = gr ? 0 : g.gl_pathc, k = 0;
	struct cost_row *r = calloc(n ? n : 1, sizeof *r);
	if (!r) {
		globfree(&g);
		return mpf_fail(err, MPF_ENOMEM, "out of memory");
	}
	double ps_sum = 0, wall_sum = 0;
	int st = MPF_OK;
	for (size_t i = 0; i < n && !st; i++) {
		struct data_run u;
		if ((st = data_run_read(g.gl_pathv[i], &u, err)))
			break;
		/* case/variant: the path between root/ and /run.json */
		const char *run = g.gl_pathv[i] + strlen(root) + 1;
		int len = (int)(strlen(run) - strlen("/run.json"));
		double ps = (double)u.fluid * (double)u.steps, w = isfinite(u.wall_s) ? u.wall_s : 0;
		char num[32];
		snprintf(num, sizeof num, "%.3g", ps);
		r[k].ps = strtod(num, NULL);
		snprintf(r[k++].line, sizeof r[0].line, "| %.*s | %ld | %ld | %s | %.0f | %.1f |", len, run, u.fluid,
			 u.steps, num, w, ps > 0 ? 1e6 * w / ps : 0.0);
		ps_sum += ps;
		wall_sum += w;
	}
	globfree(&g);
	if (!st) {
		qsort(r, k, sizeof *r, row_desc);
		fputs("| run | particles | steps | particle-steps | wall [s] | us per particle-step |\n"
		      "|---|---|---|---|---|---|\n",
		      out);
		for (size_t i = 0; i < k; i++)
			fprintf(out, "%s\n", r[i].line);
		fprintf(out, "| **%zu runs** | | | **%.3g** | **%.0f** (summed) | |\n", k, ps_sum, wall_sum);
	}
	free(r);
	return st;
}

int vv_field(const char *path, const char *key, FILE *out, struct mpf_error *err)
{
	struct json_object *o;
	int st = data_json_read(path, &o, err);
	if (st)
		return st;
	struct json_object *v = data_json_get(o, key);
	/* a number as the file writes it (json-c keeps the text it parsed) */
	if (v)
		fprintf(out, "%s\n", json_object_get_string(v));
	else
		st = mpf_fail(err, MPF_EINPUT, "%s: no %s", path, key);
	json_object_put(o);
	return st;
}

int vv_cost_main(int argc, char **argv)
{
	if (argc > 3 || (argc == 3 && argv[2][0] == '-')) {
		fputs("usage: vv cost [RUNS]\n", stderr);
		return 2;
	}
	struct mpf_error err = { 0 };
	if (vv_cost_table(argc == 3 ? argv[2] : "out/runs", stdout, &err)) {
		fprintf(stderr, "vv cost: %s\n", err.msg);
		return 2;
	}
	return 0;
}

int vv_field_main(int argc, char **argv)
{
	if (argc != 4) {
		fputs("usage: vv field FILE KEY (KEY: a member, or object.member)\n", stderr);
		return 2;
	}
	struct mpf_error err = { 0 };
	int st = vv_field(argv[2], argv[3], stdout, &err);
	if (st)
		fprintf(stderr, "vv field: %s\n", err.msg);
	return st == MPF_EINPUT ? 1 : st ? 2 : 0;
}
