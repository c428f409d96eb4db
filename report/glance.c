/* SPDX-License-Identifier: GPL-3.0-or-later */
/* report-values --glance: the README's "result at a glance", a Markdown block made from
   the values the gate has recorded (reference/gate.ini, [expected.ci] and [expected.full])
   and the paper's (reference/paper.ini), so that no number of it is typed by hand.
   `make readme` puts it between the README's glance markers (report/readme.sh);
   tests/readme_check.sh fails when the committed block differs from this output.
   A recorded line is "<bench>.sigma = VALUE ..." (or .sigma_energy): only VALUE, the first
   number, is read, whatever follows it. The verdicts are the gate's own (vv_gate_apply on
   the recorded sigmas), not computed a second time here. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "values.h"
#include "vv.h"

#define GLANCE_MAX 16

/* Plain-text titles of the estimates; an estimate not listed shows by its name. */
static const struct {
	const char *key, *title;
} TITLES[] = {
	{ "droplet_oscillation.sigma", "droplet oscillation: period, Eq. (12)" },
	{ "capillary_pressure.sigma", "capillary pressure: mechanical interior pressure against 1/R, Eq. (13)" },
	{ "capillary_rise.sigma", "capillary rise: fitted menisci, Eq. (14)" },
	{ "film.sigma", "flat film: surface stress (not in the paper)" },
	{ "capillary_pressure.sigma_energy", "capillary pressure: surface energy per length at 1/R = 0" },
	{ "film.sigma_energy", "flat film: surface energy per length" },
};

static const char *title(const char *key)
{
	for (size_t i = 0; i < sizeof TITLES / sizeof TITLES[0]; i++)
		if (strcmp(TITLES[i].key, key) == 0)
			return TITLES[i].title;
	return key;
}

static int add_name(char names[][64], int n, const char *name, size_t len)
{
	for (int i = 0; i < n; i++)
		if (strlen(names[i]) == len && strncmp(names[i], name, len) == 0)
			return n;
	if (n == GLANCE_MAX || len >= 64)
		return n;
	sfmt(names[n], 64, "%.*s", (int)len, name);
	return n + 1;
}

/* The benchmarks with a recorded sigma in either subset: those of gate.ini's
   [consistency] list first, in its order (the paper's), then any other. */
static int bench_names(const struct vv_table *gate, char names[][64])
{
	int n = 0;
	const char *list = vv_table_get(gate, "consistency", "benchmarks");
	char buf[256];
	sfmt(buf, sizeof buf, "%s", list ? list : "");
	for (char *w = strtok(buf, " \t"); w; w = strtok(NULL, " \t")) {
		char key[96];
		sfmt(key, sizeof key, "%s.sigma", w);
		(void)key; /* the paper's benchmarks are rows whether recorded or not */
		n = add_name(names, n, w, strlen(w));
	}
	for (int e = 0; e < gate->n; e++) {
		const char *k = gate->key[e];
		size_t l = strlen(k);
		if (strncmp(gate->sec[e], "expected.", 9) == 0 && l > 6 && strcmp(k + l - 6, ".sigma") == 0)
			n = add_name(names, n, k, l - 6);
	}
	return n;
}

/* The gate applied to one subset's recorded sigmas (no checks): its reproduction verdict
   and consistency ratio. Returns 0, or -1 with err set. */
static int subset_gate(const struct vv_table *gate, const struct vv_table *paper, const char *subset, char names[][64],
		       int nb, struct vv_gate *g, struct mpf_error *err)
{
	struct vv_bench b[GLANCE_MAX];
	char sec[32];
	memset(b, 0, sizeof b);
	sfmt(sec, sizeof sec, "expected.%s", subset);
	for (int i = 0; i < nb; i++) {
		char key[96];
		sfmt(b[i].name, sizeof b[i].name, "%s", names[i]);
		sfmt(key, sizeof key, "%s.sigma", names[i]);
		b[i].sigma = vv_table_num(gate, sec, key);
		sfmt(key, sizeof key, "%s.sigma_energy", names[i]);
		double se = vv_table_num(gate, sec, key);
		if (isfinite(se) && vv_put(&b[i], "sigma_energy", se)) {
			mpf_fail(err, MPF_ENOMEM, "out of memory");
			return -1;
		}
	}
	struct vv_checks none = { 0 };
	int st = vv_gate_apply(gate, paper, subset, b, nb, &none, g, err);
	for (int i = 0; i < nb; i++)
		vv_bench_free(&b[i]);
	return st ? -1 : 0;
}

/* a measured value keeps its trailing zeros (0.100, not 0.1: measured to three digits);
   a quoted one (the paper's) is printed as quoted */
static void cell(FILE *f, double v, int digits, int measured, const char *missing)
{
	if (isfinite(v))
		fprintf(f, measured ? " %#.*g N/m |" : " %.*g N/m |", digits, v);
	else
		fprintf(f, " %s |", missing);
}

int write_glance(FILE *f, const char *gate_path, const char *paper_path)
{
	static struct vv_table gate, paper;
	static struct vv_gate g[2];
	static const char *const SUBSET[2] = { "ci", "full" }, *const SUBSET_TITLE[2] = { "CI subset", "full verify" };
	struct mpf_error err = { 0 };
	if (vv_table_load(&gate, gate_path, &err) || vv_table_load(&paper, paper_path, &err)) {
		fprintf(stderr, "report-values --glance: %s\n", err.msg);
		return 1;
	}
	char names[GLANCE_MAX][64];
	int nb = bench_names(&gate, names);
	for (int s = 0; s < 2; s++)
		if (subset_gate(&gate, &paper, SUBSET[s], names, nb, &g[s], &err)) {
			fprintf(stderr, "report-values --glance: %s\n", err.msg);
			return 1;
		}

	fprintf(f, "<!-- made by `make readme` from reference/gate.ini (the recorded values) and "
		   "reference/paper.ini: do not edit by hand -->\n");
	double lo = vv_table_num(&paper, "band", "sigma_min"), hi = vv_table_num(&paper, "band", "sigma_max");
	double ratio = vv_table_num(&paper, "band", "max_over_min");
	if (strcmp(g[0].verdict, g[1].verdict) == 0)
		fprintf(f, "**Reproduction: %s** in the CI subset and in the full verify", g[0].verdict);
	else
		fprintf(f, "**Reproduction: %s** in the CI subset, **%s** in the full verify", g[0].verdict,
			g[1].verdict);
	fprintf(f,
		" (the test: the sigma of each of the paper's benchmarks within %g to %g N/m, and their "
		"max/min at most %g).\n",
		lo, hi, ratio);
	const char *clist = vv_table_get(&gate, "consistency", "benchmarks");
	int nc = 0;
	char buf[256];
	sfmt(buf, sizeof buf, "%s", clist ? clist : "");
	for (char *w = strtok(buf, " \t"); w; w = strtok(NULL, " \t"))
		nc++;
	fprintf(f, "The consistency of the paper's %d benchmarks (max/min at most %g):", nc, g[0].consistency_limit);
	for (int s = 0; s < 2; s++) {
		fprintf(f, "%s", s ? ";" : "");
		if (!g[s].consistency_measured)
			fprintf(f, " not measured faithfully in the %s", SUBSET_TITLE[s]);
		else if (isfinite(g[s].consistency_ratio))
			fprintf(f, " %.3g in the %s", g[s].consistency_ratio, SUBSET_TITLE[s]);
		else
			fprintf(f, " not recorded for the %s", SUBSET_TITLE[s]);
	}
	fprintf(f, ".\n\n");

	fprintf(f, "| estimate of sigma | %s | %s | paper |\n|---|---|---|---|\n", SUBSET_TITLE[0], SUBSET_TITLE[1]);
	/* the stress routes first, then the energy routes; 3 significant digits for the
	   first (their standard errors are 1% to 15%), 4 for the second (0.3% to 0.9%) */
	static const char *const ROUTE[2] = { "sigma", "sigma_energy" };
	for (int r = 0; r < 2; r++)
		for (int i = 0; i < nb; i++) {
			char key[96];
			sfmt(key, sizeof key, "%s.%s", names[i], ROUTE[r]);
			double v[2];
			for (int s = 0; s < 2; s++) {
				char sec[32];
				sfmt(sec, sizeof sec, "expected.%s", SUBSET[s]);
				v[s] = vv_table_num(&gate, sec, key);
			}
			if (!isfinite(v[0]) && !isfinite(v[1]) && !(r == 0 && i < nc))
				continue;
			fprintf(f, "| %s |", title(key));
			for (int s = 0; s < 2; s++)
				cell(f, v[s], r ? 4 : 3, 1, "not recorded");
			/* the paper gives no energy route */
			cell(f, r ? NAN : vv_table_num(&paper, names[i], "sigma"), 3, 0, "n/a");
			fputc('\n', f);
		}
	return ferror(f) ? 1 : 0;
}
