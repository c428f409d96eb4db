/* SPDX-License-Identifier: GPL-3.0-or-later */
/* results.json, as vv judge writes it: the subset, each benchmark's estimates and what
   they are against the paper, the checks, the gate's tests with their lines, the theory
   reference, the runs and the provenance. */
#include <math.h>
#include <omp.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "vv.h"

double vv_errbar_pool(const struct vv_bench *b, int nc, int *dof)
{
	double chi2 = 0;
	*dof = 0;
	for (int c = 0; c < nc; c++)
		if (b[c].scatter_dof > 0 && isfinite(b[c].scatter_chi2)) {
			chi2 += b[c].scatter_chi2;
			*dof += b[c].scatter_dof;
		}
	return *dof ? sqrt(chi2 / *dof) : NAN;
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

/* One of our quantities against the paper's, which the paper gives without an error:
   ours / paper - 1 and whether it is within [band] match_rel (the 10 % by which the band
   widens the paper's sigmas). */
static void match_one(struct json_object *m, const char *key, double ours, double ref, const struct vv_table *paper)
{
	double tol = vv_table_num(paper, "band", "match_rel");
	double off = isfinite(ours) && isfinite(ref) && ref != 0 ? ours / ref - 1 : NAN;
	struct json_object *x = data_json_add_object(m, key);
	data_json_add_num(x, "ours", ours);
	data_json_add_num(x, "paper", ref);
	data_json_add_num(x, "off", off);
	data_json_add(x, "matches", isfinite(off) && isfinite(tol) ? json_object_new_boolean(fabs(off) <= tol) : NULL);
}

/* "sigma_over_paper" and "paper_match": the drop's period against the one the paper's
   sigma implies, each length the paper gives against ours of the same name, the rise's
   sigma from the half-gap radii against the paper's sigma */
void vv_paper_match(struct json_object *j, const struct vv_bench *b, const struct vv_table *paper)
{
	double ps = vv_table_num(paper, b->name, "sigma");
	if (!isfinite(ps))
		return; /* a benchmark the paper does not have (the film) */
	data_json_add_num(j, "sigma_over_paper", ps != 0 ? b->sigma / ps : NAN);
	struct json_object *m = json_object_new_object();
	if (strcmp(b->method, "oscillation") == 0)
		match_one(m, "period", item_num(b, "period"),
			  vv_eq12_period(ps, item_num(b, "density"), item_num(b, "radius_equivalent")), paper);
	for (int e = 0; e < paper->n; e++)
		if (strcmp(paper->sec[e], b->name) == 0 && strcmp(paper->key[e], "sigma") && vv_get(b, paper->key[e]))
			match_one(m, paper->key[e], item_num(b, paper->key[e]), atof(paper->val[e]), paper);
	if (vv_get(b, "sigma_half_gaps"))
		match_one(m, "sigma_half_gaps", item_num(b, "sigma_half_gaps"), ps, paper);
	if (json_object_object_length(m))
		data_json_add(j, "paper_match", m);
	else
		json_object_put(m);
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
	data_json_add_num(j, "scatter_ratio",
			  b->scatter_dof > 0 && b->scatter_chi2 >= 0 ? sqrt(b->scatter_chi2 / b->scatter_dof) : NAN);
	for (int e = 0; e < paper->n; e++)
		if (strcmp(paper->sec[e], b->name) == 0) {
			char key[96];
			snprintf(key, sizeof key, "paper_%s", paper->key[e]);
			data_json_add_num(j, key, atof(paper->val[e]));
			/* the period the paper's sigma implies by Eq. (12) for this drop */
			if (strcmp(paper->key[e], "sigma") == 0 && strcmp(b->method, "oscillation") == 0)
				data_json_add_num(j, "paper_period",
						  vv_eq12_period(atof(paper->val[e]), item_num(b, "density"),
								 item_num(b, "radius_equivalent")));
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
	vv_paper_match(j, b, paper);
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

int vv_write_results(const char *path, struct vv_case *vc, int nc, struct vv_run (*runs)[VV_MAX_RUNS], const int *nruns,
		     const struct vv_bench *b, const struct vv_checks *ck, const struct vv_gate *g,
		     const struct vv_theory *th, const struct vv_table *paper, const struct vv_table *gate,
		     struct mpf_error *err)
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
	/* the check all.error_bars' inputs: the pooled sqrt(chi2 / dof), known to about
	   1 / sqrt(2 dof) of itself */
	int edof;
	double eratio = vv_errbar_pool(b, nc, &edof);
	o = data_json_add_object(top, "error_bars");
	data_json_add_num(o, "ratio", eratio);
	data_json_add_num(o, "dof", edof);
	data_json_add_num(o, "noise", edof ? 1 / sqrt(2.0 * edof) : NAN);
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
		data_json_add_num(y, "dof", l->nu); /* null: infinite */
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
	data_json_add_nums(
		o, "band",
		(double[]){ vv_table_num(paper, "band", "sigma_min"), vv_table_num(paper, "band", "sigma_max") }, 2);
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
