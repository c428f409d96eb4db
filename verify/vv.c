/* SPDX-License-Identifier: GPL-3.0-or-later */
/* vv: plan and judge the paper's benchmarks. The only place that prints
   usage and decides exit statuses: 0 ok, 1 the regression gate failed, 2 usage or
   input/output error. */
#include <errno.h>
#include <math.h>
#include <omp.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "output.h"
#include "vv.h"

#define MAX_CASES 16

static void usage(FILE *f)
{
	fprintf(f,
		"usage: vv plan CASE... [--subset full|ci] [--runs DIR] [--stamps DIR]\n"
		"       vv judge CASE... [--subset full|ci] [--runs DIR] [--out FILE] [--paper FILE]\n"
		"                [--gate FILE] [--record FILE]\n"
		"       (plan and judge: [--first-seed N] [--realisations K], seeds N..N+K-1 instead of the\n"
		"       case's 1..K; another first seed plans and judges no variants)\n"
		"       vv row RUN_DIR [--measure film|laplace|period|none] [--window W] [--fit T0 T1]\n"
		"                [--uref U] [--esigma S] | vv row --header\n"
		"       vv coverage RESULTS.json RESULTS.json... [--out FILE.csv]\n"
		"       vv methods OUT [--starts N | --no-theory]\n"
		"       vv peer CASE... [--runs DIR] [--out FILE]\n"
		"plan   prints a makefile fragment: one target per solver run (DIR/<case>/<variant>/run.json,\n"
		"       default DIR out/runs; stamps of the resolved parameters in build/stamps) and one\n"
		"       target verify-<case> per benchmark.\n"
		"judge  reads the run folders, estimates sigma per benchmark, runs the checks, applies the\n"
		"       gate (reference/gate.ini, reference/paper.ini), writes FILE (default out/results.json)\n"
		"       and figure data in its folder's data/; --record writes the expected values of this\n"
		"       run, gate.ini style, to a file.\n"
		"row    one CSV row of the methods study for one run folder: verdict (ok, or\n"
		"       failed with its cause: nan, escape, solver, clustering (a pair closer than 0.5 l0),\n"
		"       energy (E_total rose by more than E_kin(0) + S L, L the surface length; without\n"
		"       --esigma |E_kin + E_s + E_P| at t = 0)) and measures: sigma\n"
		"       by --measure (film stress, laplace R P_mech, period fit of rx over [T0, T1]) with\n"
		"       its error, averaged over the last W s; cost; dmin; nearest-neighbour spread;\n"
		"       momentum drift against the speed U; area ratio; P_mech. --header: the columns.\n"
		"coverage  are the errors of record right? Each RESULTS.json is the judgement of an\n"
		"       independent set of realisations (disjoint seeds, one subset). Per estimate (each\n"
		"       benchmark's sigma and sigma_energy): the scatter between the sets against the\n"
		"       errors they report, chi2 = sum (x - mean)^2 / mean(err^2) over G - 1 dof, ratio\n"
		"       sqrt(chi2 / dof / E), E = nu / (nu - 2), nu = G (K - 1), its expectation for right\n"
		"       errors of K realisations a set (verify/vv_coverage.c); the pooled ratio, over every\n"
		"       estimate, must lie within a factor %g either way. A CSV table to stdout\n"
		"       (and to FILE with --out), the verdict to stderr; exit 1 when it fails.\n"
		"methods  the methods study's rows (OUT/methods/*/row.csv) into OUT/methods.csv: each row's\n"
		"       error with the realisations' scatter, the film reference sigma_ref and err_ref,\n"
		"       and the theory reference of the run's own case (the reconstructed face's surface\n"
		"       stress and energy, solver/theory.c, from N starts of the minimiser, default 6)\n"
		"       with err_theory = |sigma / stress - 1| (verify/vv_methods.c); --no-theory leaves\n"
		"       those columns nan.\n"
		"peer   judges another code's runs (docs/foreign.md): each run folder DIR/<case>/s<k> brings\n"
		"       run.json and snapshots; series.csv is derived from them by the solver's functions, then\n"
		"       judged as judge does (the gate is not applied: nothing is recorded for another code).\n"
		"       A folder of mpf's own (with its case.txt) is judged as it is, beside them.\n"
		"Exit status: 0 ok, 1 the regression gate (coverage: the pooled ratio) failed, 2 usage\n"
		"or input/output error.\n", VV_ERRBAR_FACTOR);
}

static void provenance(struct json_object *o)
{
	char commit[64] = "unknown", dirty[8] = "";
	FILE *p = popen("git rev-parse HEAD 2>/dev/null", "r");
	if (p) {
		if (!fgets(commit, sizeof commit, p))
			snprintf(commit, sizeof commit, "unknown");
		commit[strcspn(commit, "\n")] = 0;
		pclose(p);
	}
	p = popen("git status --porcelain --untracked-files=no 2>/dev/null | head -1", "r");
	if (p) {
		if (fgets(dirty, sizeof dirty, p))
			snprintf(dirty, sizeof dirty, "yes");
		pclose(p);
	}
	char date[32];
	time_t now = time(NULL);
	strftime(date, sizeof date, "%Y-%m-%dT%H:%M:%SZ", gmtime(&now));
	struct json_object *j = data_json_add_object(o, "provenance");
	data_json_add_str(j, "commit", commit);
	data_json_add_bool(j, "uncommitted_changes", dirty[0] != 0);
#ifdef __clang__
	data_json_add_str(j, "compiler", "clang " __clang_version__);
#else
	data_json_add_str(j, "compiler", "gcc " __VERSION__);
#endif
	data_json_add_str(j, "date", date);
	data_json_add_num(j, "cores", omp_get_num_procs());
}

static double item_num(const struct vv_bench *b, const char *key)
{
	const struct vv_item *it = vv_get(b, key);
	return it && it->kind == 0 ? it->v : NAN;
}

static void write_bench(struct json_object *o, const struct vv_bench *b, const struct vv_table *paper)
{
	struct json_object *j = data_json_add_object(o, b->name);
	data_json_add_str(j, "method", b->method);
	data_json_add_num(j, "sigma", b->sigma);
	data_json_add_num(j, "sigma_err", b->sigma_err);
	data_json_add_num(j, "sigma_spread", b->sigma_spread);
	data_json_add_nums(j, "sigma_realisations", b->sigma_k, b->nk);
	/* the realisations' scatter against their within-run errors */
	data_json_add_num(j, "scatter_chi2", b->scatter_chi2);
	data_json_add_num(j, "scatter_dof", b->scatter_dof);
	for (int e = 0; e < paper->n; e++)
		if (strcmp(paper->sec[e], b->name) == 0) {
			char key[96];
			snprintf(key, sizeof key, "paper_%s", paper->key[e]);
			data_json_add_num(j, key, atof(paper->val[e]));
			/* the period the paper's sigma implies by Eq. (12) for this drop */
			if (strcmp(paper->key[e], "sigma") == 0 && strcmp(b->method, "oscillation") == 0)
				data_json_add_num(j, "paper_period", vv_eq12_period(atof(paper->val[e]),
						  item_num(b, "density"), item_num(b, "radius_equivalent")));
		}
	for (size_t i = 0; i < b->nit; i++) {
		const struct vv_item *it = &b->it[i];
		if (it->kind == 0)
			data_json_add_num(j, it->key, it->v);
		else if (it->kind == 1)
			data_json_add_nums(j, it->key, it->a, it->n);
		else
			data_json_add_str(j, it->key, it->s);
	}
	data_json_add_str(j, "summary", b->summary);
}

/* One of the gate's tests in results.json: its verdict, whether it is enforced and
   measured in this subset, and gate.ini's benchmarks for it (section sec). */
static struct json_object *gate_test(struct json_object *gj, const char *name, int pass, int enforced, int measured,
				     const struct vv_table *gate, const char *sec)
{
	struct json_object *o = data_json_add_object(gj, name);
	data_json_add_bool(o, "pass", pass);
	data_json_add_bool(o, "enforced", enforced);
	data_json_add_bool(o, "measured", measured);
	data_json_add_str(o, "benchmarks", vv_table_get(gate, sec, "benchmarks"));
	return o;
}

static int write_results(const char *path, struct vv_case *vc, int nc, struct vv_run (*runs)[VV_MAX_RUNS],
			 const int *nruns, const struct vv_bench *b, const struct vv_checks *ck,
			 const struct vv_gate *g, const struct vv_theory *th, const struct vv_table *paper,
			 const struct vv_table *gate, struct mpf_error *err)
{
	struct json_object *top = json_object_new_object(), *o, *x;
	data_json_add_str(top, "subset", vc[0].subset);
	o = data_json_add_object(top, "subset_detail");
	for (int c = 0; c < nc; c++) {
		x = data_json_add_object(o, vc[c].name);
		data_json_add_nums(x, "radii", vc[c].radii, vc[c].nradii);
		data_json_add_num(x, "t_end", vc[c].t_end);
		data_json_add_num(x, "realisations", vc[c].realisations);
		if (!strcmp(vc[c].method, "oscillation"))
			data_json_add_nums(x, "fit_window", (double[]){ vc[c].fit_t0, vc[c].fit_t1 }, 2);
	}
	o = data_json_add_object(top, "benchmarks");
	for (int c = 0; c < nc; c++)
		write_bench(o, &b[c], paper);
	o = data_json_add_object(top, "checks");
	for (size_t i = 0; i < ck->n; i++) {
		const struct vv_check *k = &ck->c[i];
		x = data_json_add_object(o, k->name);
		data_json_add_bool(x, "pass", k->pass);
		data_json_add_num(x, "value", k->value);
		data_json_add_str(x, "comparison", k->upper ? "value <= limit" : "value >= limit");
		data_json_add_num(x, "limit", k->limit);
		data_json_add_num(x, "spread", k->sd);
		data_json_add_str(x, "reason", k->reason);
	}
	struct json_object *gj = data_json_add_object(top, "gate");
	o = data_json_add_object(gj, "regression");
	data_json_add_bool(o, "pass", g->regression_pass);
	data_json_add_bool(o, "enforced", g->regression_enforced);
	x = data_json_add_array(o, "failures");
	for (int i = 0; i < g->nfail; i++)
		data_json_add_str(x, NULL, g->failures[i]);
	/* every estimate line: a gate line, or reported beside the gate (vv_gate.c) */
	data_json_add_num(o, "alpha", vv_table_num(gate, "regression", "alpha"));
	data_json_add_num(o, "max_rel", vv_table_num(gate, "regression", "max_rel"));
	x = data_json_add_array(o, "lines");
	for (int i = 0; i < g->nlines; i++) {
		const struct vv_line *l = &g->lines[i];
		struct json_object *y = json_object_new_object();
		data_json_add_str(y, "name", l->name);
		data_json_add_str(y, "role", l->gate ? "gate" : "report");
		data_json_add_bool(y, "pass", l->pass);
		data_json_add_num(y, "value", l->value);
		data_json_add_num(y, "recorded", l->recorded);
		data_json_add_num(y, "difference", l->diff);
		data_json_add_num(y, "tolerance", l->tol);
		data_json_add_num(y, "se_recorded", l->se_rec);
		data_json_add_num(y, "se_new", l->se_new);
		data_json_add_num(y, "dof", l->nu);   /* null: infinite */
		data_json_add_num(y, "k", l->k);
		data_json_add(x, NULL, y);
	}
	/* consistency: max/min of gate.ini's [consistency] sigmas, where the subset measures them */
	o = gate_test(gj, "consistency", g->consistency_pass, g->consistency_enforced, g->consistency_measured, gate,
		      "consistency");
	data_json_add_str(o, "subsets", vv_table_get(gate, "consistency", "subsets"));
	data_json_add_num(o, "ratio", g->consistency_ratio);
	data_json_add_num(o, "ratio_with_film_stress", g->consistency_ratio_with_film_stress);
	data_json_add_num(o, "limit", g->consistency_limit);
	x = data_json_add_array(o, "failures");
	for (int i = 0; i < g->nconsist; i++)
		data_json_add_str(x, NULL, g->consist[i]);
	/* the energy route of film and drops: one material constant */
	o = gate_test(gj, "consistency_energy", g->energy_pass, g->energy_enforced, g->energy_measured, gate,
		      "consistency_energy");
	data_json_add_nums(o, "values", (double[]){ g->energy_a, g->energy_b }, 2);
	data_json_add_nums(o, "errors", (double[]){ g->energy_se_a, g->energy_se_b }, 2);
	data_json_add_num(o, "difference", g->energy_diff);
	data_json_add_num(o, "tolerance", g->energy_tol);
	data_json_add_num(o, "dof", g->energy_nu);
	data_json_add_num(o, "k", g->energy_k);
	data_json_add_str(o, "note", g->energy_note);
	/* the theory reference and the energy routes held to it */
	if (th->computed) {
		o = data_json_add_object(top, "theory");
		data_json_add_str(o, "source", th->source);
		data_json_add_str(o, "formula", th->formula);
		data_json_add_num(o, "energy", th->energy);
		data_json_add_num(o, "energy_sd", th->energy_sd);
		data_json_add_num(o, "energy_se", th->energy_se);
		data_json_add_num(o, "energy_dof", th->energy_nu);
		data_json_add_num(o, "stress", th->stress);
		data_json_add_num(o, "stress_sd", th->stress_sd);
		data_json_add_num(o, "stress_se", th->stress_se);
		data_json_add_num(o, "starts", th->starts);
		data_json_add_num(o, "frozen_10_energy", th->frozen_energy);
		data_json_add_num(o, "frozen_10_stress", th->frozen_stress);
		data_json_add_num(o, "continuum", th->continuum);
	}
	o = gate_test(gj, "theory", g->theory_pass, g->theory_enforced, g->theory_measured, gate, "theory");
	data_json_add_str(o, "note", g->theory_note);
	x = data_json_add_array(o, "energy_routes");
	for (int i = 0; i < g->ntheory; i++) {
		const struct vv_theory_line *l = &g->theory_lines[i];
		struct json_object *y = json_object_new_object();
		data_json_add_str(y, "name", l->name);
		data_json_add_bool(y, "pass", l->pass);
		data_json_add_num(y, "value", l->value);
		data_json_add_num(y, "error", l->se);
		data_json_add_num(y, "difference", l->diff);
		data_json_add_num(y, "tolerance", l->tol);
		data_json_add_num(y, "dof", l->nu);
		data_json_add_num(y, "k", l->k);
		data_json_add(x, NULL, y);
	}
	x = data_json_add_object(o, "stress_ratios");
	for (int i = 0; i < g->nstress; i++)
		data_json_add_num(x, g->stress_lines[i].name, g->stress_lines[i].ratio);
	o = data_json_add_object(gj, "reproduction");
	data_json_add_bool(o, "pass", g->reproduction_pass);
	data_json_add_bool(o, "enforced", g->reproduction_enforced);
	data_json_add_str(o, "verdict", g->verdict);
	data_json_add_nums(o, "band", (double[]){ vv_table_num(paper, "band", "sigma_min"),
						 vv_table_num(paper, "band", "sigma_max") }, 2);
	data_json_add_num(o, "max_over_min_limit", vv_table_num(paper, "band", "max_over_min"));
	data_json_add_num(o, "ratio", g->reproduction_ratio);
	data_json_add_bool(o, "ratio_pass", g->ratio_pass);
	data_json_add_bool(o, "band_pass", g->band_pass);
	/* each judged sigma against the band, listed or not */
	x = data_json_add_object(o, "in_band");
	for (int c = 0; c < nc; c++)
		if (isfinite(b[c].sigma))
			data_json_add_bool(x, b[c].name, vv_in_band(paper, b[c].sigma));
	data_json_add_str(o, "benchmarks", vv_table_get(gate, "reproduction", "benchmarks"));
	x = data_json_add_object(o, "sigmas");
	for (int c = 0; c < nc; c++)
		data_json_add_num(x, b[c].name, b[c].sigma);
	x = data_json_add_array(o, "reasons");
	for (int i = 0; i < g->nreason; i++)
		data_json_add_str(x, NULL, g->reasons[i]);
	o = data_json_add_object(top, "runs");
	for (int c = 0; c < nc; c++)
		for (int r = 0; r < nruns[c]; r++) {
			const struct vv_run *u = &runs[c][r];
			char key[160];
			snprintf(key, sizeof key, "%s/%s", vc[c].name, u->variant);
			x = data_json_add_object(o, key);
			data_json_add_str(x, "status", !u->found ? "missing" : u->ok ? "ok" : "failed");
			data_json_add_num(x, "wall_s", u->wall_s);
			data_json_add_num(x, "particles", u->particles);
			data_json_add_num(x, "fluid", u->fluid);
			data_json_add_num(x, "steps", u->steps);
			data_json_add_num(x, "t", u->t);
			if (u->message[0])
				data_json_add_str(x, "message", u->message);
		}
	provenance(top);
	int st = data_json_write(path, top, err);
	json_object_put(top);
	return st;
}

static void print_summary(const struct vv_case *vc, int nc, struct vv_run (*runs)[VV_MAX_RUNS], const int *nruns,
			  const struct vv_bench *b, const struct vv_checks *ck, const struct vv_gate *g,
			  const struct vv_theory *th, const struct vv_table *paper, int peer)
{
	printf("vv judge: subset %s:", vc[0].subset);
	for (int c = 0; c < nc; c++) {
		printf(" %s (%d realisation%s, t_end %g", vc[c].name, vc[c].realisations, vc[c].realisations > 1 ? "s" : "",
		       vc[c].t_end);
		for (int i = 0; i < vc[c].nradii; i++)
			printf("%s%g", i ? " " : ", R ", vc[c].radii[i]);
		printf(")%s", c + 1 < nc ? ";" : "\n");
	}
	for (int c = 0; c < nc; c++) {
		printf("%-20s sigma %.4f +- %.4f (spread %.4f over %d; paper %.3f)  %s", b[c].name, b[c].sigma,
		       b[c].sigma_err, b[c].sigma_spread, b[c].nk, vv_table_num(paper, b[c].name, "sigma"), b[c].summary);
		for (int e = 0, k = 0; e < paper->n; e++)
			if (!strcmp(paper->sec[e], b[c].name) && strcmp(paper->key[e], "sigma"))
				printf("%s%s %s", k++ ? ", " : "; paper: ", paper->key[e], paper->val[e]);
		printf("\n");
	}
	int nrun = 0, nok = 0;
	double wall = 0, longest = 0;
	for (int c = 0; c < nc; c++)
		for (int r = 0; r < nruns[c]; r++, nrun++) {
			nok += runs[c][r].ok;
			wall += runs[c][r].found ? runs[c][r].wall_s : 0;
			longest = fmax(longest, runs[c][r].found ? runs[c][r].wall_s : 0);
		}
	printf("runs: %d of %d ok, solver wall time %.0f s summed, longest %.0f s\n", nok, nrun, wall, longest);
	int pass = 0;
	for (size_t i = 0; i < ck->n; i++)
		pass += ck->c[i].pass;
	printf("checks: %d of %zu pass\n", pass, ck->n);
	for (size_t i = 0; i < ck->n; i++)
		if (!ck->c[i].pass)
			printf("  FAIL %s = %.4g (%s %g): %s\n", ck->c[i].name, ck->c[i].value, ck->c[i].upper ? "<=" : ">=",
			       ck->c[i].limit, ck->c[i].reason);
	if (peer) {
		printf("gate: %s\n", g->verdict);
		return;
	}
	printf("gate: regression (%s) %s", g->regression_enforced ? "enforced" : "not enforced",
	       g->regression_pass ? "PASS" : "FAIL");
	for (int i = 0; i < g->nfail; i++)
		printf("%s%s", i ? "; " : ": ", g->failures[i]);
	for (int i = 0; i < g->nlines; i++) {
		const struct vv_line *l = &g->lines[i];
		printf("\n  %-6s %-34s %.6g against %.6g: %+.2g, allowed %.2g (%.1f%%) %s", l->gate ? "gate" : "report",
		       l->name, l->value, l->recorded, l->diff, l->tol, 100 * l->tol / fabs(l->recorded),
		       l->gate ? (l->pass ? "pass" : "FAIL") : (l->pass ? "(within)" : "(outside)"));
	}
	if (g->consistency_measured) {
		printf("\ngate: consistency (%s) %s: max/min of the sigmas %.3f (limit %g; with the film's stress %.3f)",
		       g->consistency_enforced ? "enforced" : "not enforced", g->consistency_pass ? "PASS" : "FAIL",
		       g->consistency_ratio, g->consistency_limit, g->consistency_ratio_with_film_stress);
		for (int i = 0; i < g->nconsist; i++)
			printf("; %s", g->consist[i]);
	} else {
		printf("\ngate: consistency of the paper's benchmarks: not measured faithfully in this subset");
	}
	if (g->energy_measured)
		printf("\ngate: energy route of %s and %s (%s) %s: %s", g->energy_names[0], g->energy_names[1],
		       g->energy_enforced ? "enforced" : "not enforced", g->energy_pass ? "PASS" : "FAIL", g->energy_note);
	if (g->theory_measured) {
		printf("\ngate: energy routes against the theory reference (%s) %s: %s",
		       g->theory_enforced ? "enforced" : "not enforced", g->theory_pass ? "PASS" : "FAIL", g->theory_note);
		if (th->computed) {
			printf("\n  theory: energy %.5f +- %.5f, stress %.4f +- %.4f (%d starts); sigma / stress:",
			       th->energy, th->energy_se, th->stress, th->stress_se, th->starts);
			for (int i = 0; i < g->nstress; i++)
				printf(" %s %.3f", g->stress_lines[i].name, g->stress_lines[i].ratio);
		}
	}
	printf("\ngate: reproduction (%s) %s", g->reproduction_enforced ? "enforced" : "not enforced", g->verdict);
	for (int i = 0; i < g->nreason; i++)
		printf("%s%s", i ? "; " : ": ", g->reasons[i]);
	printf("\n");
}

static int row_main(int argc, char **argv)
{
	struct vv_row_opts o = { "none", 0.0, NAN, NAN, 0.0, 0.0 };
	const char *dir = NULL;
	for (int i = 2; i < argc; i++) {
		char *end = NULL;
		if (!strcmp(argv[i], "--header")) {
			printf("%s\n", vv_row_header);
			return 0;
		} else if (!strcmp(argv[i], "--measure") && i + 1 < argc) {
			o.measure = argv[++i];
		} else if (!strcmp(argv[i], "--window") && i + 1 < argc) {
			o.window = strtod(argv[++i], &end);
		} else if (!strcmp(argv[i], "--esigma") && i + 1 < argc) {
			o.esigma = strtod(argv[++i], &end);
		} else if (!strcmp(argv[i], "--uref") && i + 1 < argc) {
			o.uref = strtod(argv[++i], &end);
		} else if (!strcmp(argv[i], "--fit") && i + 2 < argc) {
			o.fit_t0 = strtod(argv[++i], &end);
			if (*end == '\0')
				o.fit_t1 = strtod(argv[++i], &end);
		} else if (argv[i][0] != '-' && !dir) {
			dir = argv[i];
		} else {
			fprintf(stderr, "vv row: bad option '%s' (see vv --help)\n", argv[i]);
			return 2;
		}
		if (end && *end != '\0') {
			fprintf(stderr, "vv row: '%s' is not a number\n", argv[i]);
			return 2;
		}
	}
	if (!dir) {
		fprintf(stderr, "vv row: no run folder (see vv --help)\n");
		return 2;
	}
	struct mpf_error err = { 0 };
	if (vv_row(dir, &o, stdout, &err)) {
		fprintf(stderr, "vv row: %s\n", err.msg);
		return 2;
	}
	return 0;
}

static int coverage_main(int argc, char **argv)
{
	const char *paths[VV_COVERAGE_MAX], *csv = NULL;
	int ng = 0;
	for (int i = 2; i < argc; i++) {
		if (!strcmp(argv[i], "--out") && i + 1 < argc)
			csv = argv[++i];
		else if (argv[i][0] == '-') {
			fprintf(stderr, "vv coverage: unknown option '%s' (vv --help)\n", argv[i]);
			return 2;
		} else if (ng < VV_COVERAGE_MAX)
			paths[ng++] = argv[i];
		else {
			fprintf(stderr, "vv coverage: at most %d results files\n", VV_COVERAGE_MAX);
			return 2;
		}
	}
	struct mpf_error err = { 0 };
	char *buf = NULL;
	size_t len = 0;
	FILE *m = open_memstream(&buf, &len);
	double pooled = NAN;
	int st = m ? vv_coverage(paths, ng, m, &pooled, &err) : mpf_fail(&err, MPF_ENOMEM, "out of memory");
	if (m)
		fclose(m);
	if (st) {
		fprintf(stderr, "vv coverage: %s\n", err.msg);
		free(buf);
		return 2;
	}
	fputs(buf, stdout);
	if (csv) {
		/* written atomically, as mpf writes its files */
		struct output_file o;
		if (output_open(&o, csv, &err) || (fputs(buf, o.f), output_commit(&o, &err))) {
			fprintf(stderr, "vv coverage: %s\n", err.msg);
			free(buf);
			return 2;
		}
	}
	free(buf);
	int pass = pooled <= VV_ERRBAR_FACTOR && pooled >= 1.0 / VV_ERRBAR_FACTOR;
	fprintf(stderr, "vv coverage: %d sets: the sets scatter %.2f times the errors they report (1 when right; limit: a factor %g either way): %s\n",
		ng, pooled, VV_ERRBAR_FACTOR, pass ? "PASS" : "FAIL");
	return pass ? 0 : 1;
}

int main(int argc, char **argv)
{
	if (argc < 2 || !strcmp(argv[1], "--help") || !strcmp(argv[1], "-h")) {
		usage(argc < 2 ? stderr : stdout);
		return argc < 2 ? 2 : 0;
	}
	if (!strcmp(argv[1], "row"))
		return row_main(argc, argv);
	if (!strcmp(argv[1], "coverage"))
		return coverage_main(argc, argv);
	if (!strcmp(argv[1], "methods")) {
		int starts = 6;
		const char *dir = NULL;
		for (int i = 2; i < argc; i++)
			if (!strcmp(argv[i], "--no-theory"))
				starts = 0;
			else if (!strcmp(argv[i], "--starts") && i + 1 < argc) {
				char *end;
				long v = strtol(argv[++i], &end, 10);
				if (*end || v < 2 || v > 64) {
					fprintf(stderr, "vv methods: --starts '%s': expected 2 to 64\n", argv[i]);
					return 2;
				}
				starts = (int)v;
			} else if (argv[i][0] != '-' && !dir)
				dir = argv[i];
			else {
				fprintf(stderr, "vv methods: bad option '%s' (see vv --help)\n", argv[i]);
				return 2;
			}
		if (!dir) {
			fprintf(stderr, "vv methods: which folder? (vv methods OUT)\n");
			return 2;
		}
		size_t rows = 0;
		struct mpf_error err = { 0 };
		if (vv_methods_collect(dir, starts, &rows, &err)) {
			fprintf(stderr, "%s\n", err.msg);
			return 2;
		}
		fprintf(stderr, "methods: %s/methods.csv (%zu rows)\n", dir, rows);
		return 0;
	}
	int plan = !strcmp(argv[1], "plan"), peer = !strcmp(argv[1], "peer");
	if (!plan && !peer && strcmp(argv[1], "judge")) {
		fprintf(stderr, "vv: unknown command '%s' (plan, judge, peer, row, coverage or methods)\n", argv[1]);
		return 2;
	}
	const char *files[MAX_CASES], *subset = "full", *root = "out/runs", *stamps = "build/stamps";
	const char *out = "out/results.json", *paper_path = "reference/paper.ini", *gate_path = "reference/gate.ini";
	const char *record = NULL, *first_s = NULL, *real_s = NULL;
	int nc = 0;
	for (int i = 2; i < argc; i++) {
		const char **opt = !strcmp(argv[i], "--subset") ? &subset : !strcmp(argv[i], "--runs") ? &root
			: !strcmp(argv[i], "--stamps") ? &stamps : !strcmp(argv[i], "--out") ? &out
			: !strcmp(argv[i], "--paper") ? &paper_path : !strcmp(argv[i], "--gate") ? &gate_path
			: !strcmp(argv[i], "--record") ? &record : !strcmp(argv[i], "--first-seed") ? &first_s
			: !strcmp(argv[i], "--realisations") ? &real_s : NULL;
		if (opt && i + 1 < argc)
			*opt = argv[++i];
		else if (argv[i][0] == '-' || nc == MAX_CASES) {
			fprintf(stderr, "vv: bad option '%s' or more than %d cases (see vv --help)\n", argv[i], MAX_CASES);
			return 2;
		} else
			files[nc++] = argv[i];
	}
	if (!nc) {
		fprintf(stderr, "vv: no case files\n");
		return 2;
	}
	long first = 1, nreal = 0;
	char *end;
	if (first_s && ((first = strtol(first_s, &end, 10)) < 1 || first > 1000000 || *end || end == first_s)) {
		fprintf(stderr, "vv: --first-seed '%s': not an integer from 1 to 1000000\n", first_s);
		return 2;
	}
	if (real_s && ((nreal = strtol(real_s, &end, 10)) < 1 || nreal > VV_MAX_REAL || *end || end == real_s)) {
		fprintf(stderr, "vv: --realisations '%s': not an integer from 1 to %d\n", real_s, VV_MAX_REAL);
		return 2;
	}
	struct mpf_error err = { 0 };
	struct vv_case *vc = calloc(MAX_CASES, sizeof *vc);
	struct vv_run (*runs)[VV_MAX_RUNS] = calloc(MAX_CASES, sizeof *runs);
	struct vv_bench *b = calloc(MAX_CASES, sizeof *b);
	struct vv_checks ck = { 0 };
	struct vv_table *paper = calloc(1, sizeof *paper), *gate = calloc(1, sizeof *gate);
	int nruns[MAX_CASES], rc = 2;
	if (!vc || !runs || !b || !paper || !gate) {
		fprintf(stderr, "vv: out of memory\n");
		goto done;
	}
	/* the benchmarks of this subset; a case file whose [verify] subsets leave it out is
	   skipped (the capillary rise is not in the CI subset) */
	int kept = 0;
	for (int c = 0; c < nc; c++) {
		if (vv_case_load(&vc[kept], files[c], subset, &err))
			goto fail;
		vc[kept].first_seed = (int)first;
		if (nreal)
			vc[kept].realisations = (int)nreal;
		kept += vv_case_in_subset(&vc[kept]);
	}
	nc = kept;
	if (plan) {
		rc = vv_plan(stdout, vc, nc, root, stamps, &err) ? 2 : 0;
		if (rc)
			goto fail;
		goto done;
	}
	if (vv_table_load(paper, paper_path, &err) || vv_table_load(gate, gate_path, &err))
		goto fail;
	char datadir[600];
	snprintf(datadir, sizeof datadir, "%s", out);
	char *slash = strrchr(datadir, '/');
	snprintf(slash ? slash + 1 : datadir, sizeof datadir - (slash ? (size_t)(slash + 1 - datadir) : 0), "data");
	if (vv_mkdirs(datadir)) {
		fprintf(stderr, "vv: cannot create %s: %s\n", datadir, strerror(errno));
		goto done;
	}
	for (int c = 0; c < nc; c++) {
		if (vv_case_runs(&vc[c], root, runs[c], &nruns[c], &err))
			goto fail;
		for (int r = 0; r < nruns[c]; r++) {
			struct mpf_error e2 = { 0 };
			if (vv_run_read(&runs[c][r], vc[c].t_end, &e2))
				snprintf(runs[c][r].message, sizeof runs[c][r].message, "%.255s", e2.msg);
			if (peer && vv_peer_derive(&vc[c], &runs[c][r], &err))
				goto fail;
		}
		snprintf(b[c].name, sizeof b[c].name, "%s", vc[c].name);
		snprintf(b[c].method, sizeof b[c].method, "%s", vc[c].method);
		if (!(b[c].run_sigma = calloc(nruns[c], sizeof(double)))) {
			fprintf(stderr, "vv: out of memory\n");
			goto done;
		}
		if (vv_method_find(vc[c].method)->judge(&vc[c], runs[c], nruns[c], datadir, &b[c], &ck, &err) ||
		    vv_check_case(&vc[c], runs[c], nruns[c], &b[c], datadir, &ck, &err))
			goto fail;
		if (peer)
			vv_peer_report(&vc[c], runs[c], nruns[c], &b[c]);
	}
	/* Are the error bars right? Pooled over every benchmark (and radius), the
	   realisations' scatter about their mean against their within-run errors: the
	   ratio sqrt(chi2 / dof) is 1 when the within-run errors describe the scatter, and
	   must lie within a factor VV_ERRBAR_FACTOR. */
	{
		double chi2 = 0;
		int dof = 0;
		for (int c = 0; c < nc; c++)
			if (b[c].scatter_dof > 0 && isfinite(b[c].scatter_chi2)) {
				chi2 += b[c].scatter_chi2;
				dof += b[c].scatter_dof;
			}
		double ratio = dof ? sqrt(chi2 / dof) : NAN;
		/* sd: sqrt(chi2 / dof) is known to about 1 / sqrt(2 dof) of itself */
		double q = fmax(ratio, 1.0 / ratio);
		/* another code's single realisations have no scatter to hold their errors to */
		if (!peer || dof)
			vv_check_add(&ck, "all.error_bars", q, dof ? q / sqrt(2.0 * dof) : 0.0, VV_ERRBAR_FACTOR, 1,
				     "pooled over %d degrees of freedom, the realisations scatter %.2f times what "
				     "their within-run errors predict (1 when right; limit: a factor %g either way)",
				     dof, ratio, VV_ERRBAR_FACTOR);
	}
	struct vv_gate g = { 0 };
	if (peer)
		snprintf(g.verdict, sizeof g.verdict, "not applied");
	else if (vv_gate_apply(gate, paper, subset, b, nc, &ck, &g, &err))
		goto fail;
	/* the theory reference, from the first of [theory]'s benchmarks in this run */
	struct vv_theory th = { 0 };
	if (!peer && vv_word_in(vv_table_get(gate, "theory", "subsets"), subset)) {
		const char *tl = vv_table_get(gate, "theory", "benchmarks");
		double ns = vv_table_num(gate, "theory", "starts");
		for (int c = 0; c < nc && !th.computed; c++)
			if (vv_word_in(tl, vc[c].name)) {
				struct mpf_error te = { 0 };
				fprintf(stderr, "vv judge: the theory reference from %s (%g starts, a few seconds each) ...\n",
					vc[c].path, ns);
				if (!(ns >= 2 && ns <= 64) || vv_theory_compute(&vc[c].c, vc[c].path, (int)ns, &th, &te))
					fprintf(stderr, "vv: theory: %s\n", te.msg[0] ? te.msg : "gate.ini [theory] starts must be 2 to 64");
			}
	}
	if (!peer)
		vv_gate_theory(gate, subset, b, nc, &th, &g);
	if (write_results(out, vc, nc, runs, nruns, b, &ck, &g, &th, paper, gate, &err)) {
		fprintf(stderr, "vv: %s\n", err.msg);
		goto done;
	}
	print_summary(vc, nc, runs, nruns, b, &ck, &g, &th, paper, peer);
	if (record) {
		FILE *f = fopen(record, "w");
		if (!f || vv_gate_record(f, gate, subset, b, nc, &ck) || fclose(f)) {
			fprintf(stderr, "vv: cannot record to %s (and gate.ini needs k_sd, rel_floor)\n", record);
			goto done;
		}
		printf("expected values recorded in %s\n", record);
	}
	rc = (g.regression_enforced && !g.regression_pass) || (g.reproduction_enforced && !g.reproduction_pass) ||
	     (g.consistency_enforced && g.consistency_measured && !g.consistency_pass) ||
	     (g.energy_enforced && g.energy_measured && !g.energy_pass) ||
	     (g.theory_enforced && g.theory_measured && !g.theory_pass);
	goto done;
fail:
	fprintf(stderr, "vv: %s\n", err.msg);
	rc = 2;
done:
	for (int c = 0; c < nc && b; c++)
		vv_bench_free(&b[c]);
	free(ck.c);
	free(vc);
	free(runs);
	free(b);
	free(paper);
	free(gate);
	return rc;
}
