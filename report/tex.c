/* SPDX-License-Identifier: GPL-3.0-or-later */
/* report-values, values.tex itself: page one's values (provenance, the gate's verdicts
   and estimate lines, the sigmas), then every section's writer (write_values). */
#include <math.h>
#include <string.h>

#include "latex.h"
#include "values.h"

/* what results.json says of a gate's enforcement */
static const char *enforced(int b)
{
	return b > 0 ? "enforced" : b == 0 ? "not enforced" : "enforcement not stated";
}

/* A list as one small inline paragraph "a; b; c.", so that page one keeps it: past
   LIST_MAX items the rest is counted (results.json has them all). */
#define LIST_MAX 10
/* The regression gate's estimate lines as results.json gives them: which gate and which
   are reported beside the gate (a redraw alone moves them by more than max_rel), each
   with the recorded value, the new one and the tolerance; a table body for page one. */
static void gate_lines(FILE *f, struct json_object *rg)
{
	struct json_object *a = jkey(rg, "lines");
	size_t n = a && json_object_is_type(a, json_type_array) ? json_object_array_length(a) : 0;
	macro_num(f, "GateMaxRel", 100 * jnum(jkey(rg, "max_rel")), 2);
	macro_begin(f, "GateLines");
	if (!n)
		fputs("\\multicolumn{6}{@{}l}{results.json lists no estimate lines.}\\tabularnewline\n", f);
	for (size_t i = 0; i < n; i++) {
		struct json_object *l = json_object_array_get_idx(a, i);
		const char *role = jstr(jkey(l, "role"));
		int gate = role && !strcmp(role, "gate"), pass = jbool(jkey(l, "pass"));
		double rec = jnum(jkey(l, "recorded")), tol = jnum(jkey(l, "tolerance"));
		fputs("\\texttt{", f);
		tex_json(f, jkey(l, "name"));
		fputs("} & ", f);
		fputs(gate ? "gate" : "reported", f);
		fputs(" & ", f);
		tex_num(f, jnum(jkey(l, "value")), 4);
		fputs(" & ", f);
		tex_num(f, rec, 4);
		fputs(" & ", f);
		tex_num(f, tol, 2);
		fprintf(f, " (%.1f\\%%) & ", isfinite(tol / rec) ? 100 * fabs(tol / rec) : NAN);
		if (gate)
			fputs(pass ? "\\textcolor{okgreen}{pass}" : "\\textcolor{red}{\\textbf{FAIL}}", f);
		else
			fputs(pass ? "(within)" : "(outside)", f);
		fputs("\\tabularnewline\n", f);
	}
	macro_end(f);
}

static void write_list(FILE *f, const char *name, struct json_object *a, const char *empty)
{
	macro_begin(f, name);
	size_t n = a && json_object_is_type(a, json_type_array) ? json_object_array_length(a) : 0;
	if (n > 6)
		fprintf(f, "(%zu) ", n);
	for (size_t i = 0; i < n && i < LIST_MAX; i++) {
		fputs(i ? "; " : "", f);
		tex_json(f, json_object_array_get_idx(a, i));
	}
	if (n > LIST_MAX)
		fprintf(f, "; \\ldots{} and %zu more (all in results.json)", n - LIST_MAX);
	fputs(n ? "." : empty, f);
	macro_end(f);
}

void write_values(struct ctx *c)
{
	FILE *f = open_out(c->rep, "values.tex");
	if (!f)
		return;
	fputs("% written by report-values from results.json, the run folders and table1.ini\n", f);
	macro_text(f, "ResultsStatus", c->res_status);
	fprintf(f, "\\newcommand\\HaveResults{%d}\n", c->res ? 1 : 0);
	struct json_object *pv = jkey(c->res, "provenance");
	macro_begin(f, "Commit");
	tex_json(f, jkey(pv, "commit"));
	if (jbool(jkey(pv, "uncommitted_changes")) == 1)
		fputs(" (with uncommitted changes)", f);
	macro_end(f);
	macro_begin(f, "Compiler");
	tex_json(f, jkey(pv, "compiler"));
	macro_end(f);
	macro_begin(f, "RunDate");
	tex_json(f, jkey(pv, "date"));
	macro_end(f);
	macro_begin(f, "Cores");
	tex_json(f, jkey(pv, "cores"));
	macro_end(f);
	macro_begin(f, "Subset");
	tex_json(f, jkey(c->res, "subset"));
	macro_end(f);

	struct json_object *g = jkey(c->res, "gate");
	struct json_object *rp = jkey(g, "reproduction"), *rg = jkey(g, "regression");
	const char *verdict = jstr(jkey(rp, "verdict"));
	int rpass = jbool(jkey(rp, "pass"));
	if (rpass < 0 && verdict)
		rpass = strcmp(verdict, "REPRODUCED") == 0;
	macro_text(f, "ReproVerdict",
		   verdict      ? verdict
		   : rpass == 1 ? "REPRODUCED"
		   : rpass == 0 ? "NOT REPRODUCED"
				: "NO VERDICT");
	macro_text(f, "ReproState", state(rpass));
	write_list(f, "ReproReasons", jkey(rp, "reasons"), "none given.");
	int gpass = jbool(jkey(rg, "pass"));
	macro_text(f, "GateState", state(gpass));
	write_list(f, "GateFailures", jkey(rg, "failures"), gpass == 1 ? "none." : "none listed.");
	gate_lines(f, rg);

	/* the four sigmas; the reproduction's agreement over the benchmarks it lists */
	const char *rlist = jstr(jkey(rp, "benchmarks"));
	int nsig = 0, nrep = 0;
	for (int b = 0; b < NBENCH; b++) {
		struct json_object *o = bench(c, b);
		c->sigma[b] = jnum(jkey(o, "sigma"));
		c->sigma_err[b] = jnum(jkey(o, "sigma_err"));
		c->sigma_spread[b] = jnum(jkey(o, "sigma_spread"));
		struct json_object *k = jkey(o, "sigma_realisations");
		c->nreal[b] = k && json_object_is_type(k, json_type_array) ? (int)json_object_array_length(k) : -1;
		c->scatter[b] = jnum(jkey(o, "scatter_ratio"));
		/* the paper's values come from results.json (vv judge reads reference/paper.ini) */
		c->paper[b] = jnum(jkey(o, "paper_sigma"));
		/* without a list in results.json: the benchmarks with a paper value */
		if (rlist ? !listed(rlist, BENCH[b]) : !isfinite(c->paper[b]))
			continue;
		nrep++;
		if (isfinite(c->sigma[b]))
			nsig++;
	}
	c->theory_stress = jnum(jpath(c->res, "theory.stress"));
	c->theory_stress_se = jnum(jpath(c->res, "theory.stress_se"));
	macro_begin(f, "SigmaRows");
	for (int b = 0; b < NBENCH; b++)
		sigma_row(f, c, b);
	macro_end(f);
	/* the reproduction's ratio and verdicts, as vv judge wrote them */
	double ratio = nsig == nrep && nsig > 1 ? jnum(jkey(rp, "ratio")) : NAN;
	fprintf(f, "\\newcommand\\NRepro{%d}\n", nrep);
	macro_num(f, "SigmaRatio", ratio, 3);
	macro_text(f, "SigmaRatioState", state(isfinite(ratio) ? jbool(jkey(rp, "ratio_pass")) : -1));
	macro_text(f, "BandState", state(nsig == nrep && nrep ? jbool(jkey(rp, "band_pass")) : -1));
	double lo = NAN, hi = NAN;
	double band[2];
	if (jnums(jkey(rp, "band"), band, 2) == 2)
		lo = band[0], hi = band[1];
	macro_num(f, "BandLo", lo, 3);
	macro_num(f, "BandHi", hi, 3);
	macro_num(f, "RatioMax", jnum(jkey(rp, "max_over_min_limit")), 3);
	macro_text(f, "GateEnforced", enforced(jbool(jkey(rg, "enforced"))));
	macro_text(f, "ReproEnforced", enforced(jbool(jkey(rp, "enforced"))));

	write_table1(f, c);
	write_checks(f, c);
	write_runs(f, c);
	write_variants(f, c);
	write_bench_details(f, c);
	write_sentences(f, c);
	write_compare(f, c);
	write_study(f, c);
	fclose(f);
}
