/* SPDX-License-Identifier: GPL-3.0-or-later */
/* report-values, LaTeX tables: sigma, checks, runs, Table 1, variants, benchmark
   details. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "latex.h"
#include "values.h"

/* One row of page one's sigma table: sigma +- its standard error, the spread and the
   number of realisations, the scatter against the within-run errors, the theory (the
   reconstructed face's surface stress, which every stress route measures, and sigma's
   ratio to it), the paper's value and the band ("--" where the paper has no value: the
   film). */
void sigma_row(FILE *f, const struct ctx *c, int b)
{
	fprintf(f, "%s & ", BENCH_TITLE[b]);
	tex_num(f, c->sigma[b], 4);
	if (isfinite(c->sigma[b])) { /* a missing error shows as "+- n/a" */
		fputs(" $\\pm$ ", f);
		tex_num(f, c->sigma_err[b], 2);
	}
	fputs(" & ", f);
	tex_num(f, c->sigma_spread[b], 2);
	if (c->nreal[b] >= 0)
		fprintf(f, " (%d)", c->nreal[b]);
	fputs(" & ", f);
	tex_num(f, c->scatter[b], 2);
	fputs(" & ", f);
	if (isfinite(c->theory_stress)) {
		tex_num(f, c->theory_stress, 3);
		if (isfinite(c->sigma[b]) && c->theory_stress > 0)
			fprintf(f, " ($\\times$%.2f)", c->sigma[b] / c->theory_stress);
	} else
		fputs("--", f);
	fputs(" & ", f);
	double s = c->sigma[b];
	if (!isfinite(c->paper[b]))
		fputs("-- & --", f);
	else {
		tex_num(f, c->paper[b], 3);
		fputs(" & ", f);
		if (!isfinite(s))
			fputs("\\textcolor{red}{n/a}", f);
		else if (in_band(c, b) == 1)
			fputs("\\textcolor{okgreen}{yes}", f);
		else
			fputs("\\textcolor{red}{no}", f);
	}
	fputs(" \\\\\n", f);
}

/* What a check tests, from results.json if it says, else from its name. */
static const char *check_doc(const char *name, struct json_object *c)
{
	static const char *const keys[] = { "what", "doc", "description", "test", "tests", NULL };
	for (const char *const *k = keys; *k; k++) {
		const char *s = jstr(jkey(c, *k));
		if (s)
			return s;
	}
	static const struct {
		const char *part, *doc;
	} known[] = {
		{ "es_localised",
		  "the surface energy sits on the surface layer (share of E_s near the free surface, Fig. 5)" },
		{ "energy_budget", "E_total = E_mech + dissipated stays at its initial value (no energy created)" },
		{ "emech", "the mechanical energy never rises (the paper's claim of section 2.1)" },
		{ "angular_momentum", "angular momentum conserved to the solver residual" },
		{ "kernel", "lattice constants and operators of the kernels (N0, M0, Ns0) as pinned in docs/model.md" },
		{ "cluster", "no particle clustering: smallest pair distance at least 0.5 l0 throughout" },
		{ "dmin", "smallest pair distance relative to l0" },
		{ "momentum", "linear and angular momentum conserved to the solver residual" },
		{ "conservation", "momentum and energy budget conserved (E_kin + E_P + E_s + E_g + dissipated)" },
		{ "energy", "the mechanical energy does not grow (thermodynamic consistency)" },
		{ "es_final", "surface energy of the final state against the frozen-lattice estimate" },
		{ "galilean",
		  "Galilean invariance: a translated run stays with realisation 1 as long as realisation 2 (perturbed by 1e-9 l0) does" },
		{ "converge", "the implicit solve reached its tolerance" },
		{ "status", "every run finished" },
		{ "runs", "every run finished" },
		{ "band", "sigma inside the reproduction band" },
		{ "error_bars",
		  "the realisations scatter as their within-run errors say: pooled sqrt(chi2 / dof) within a factor of the limit either way" },
		{ "ratio", "agreement of the sigma estimates (max / min)" },
		{ "intercept", "the Young-Laplace intercept is zero within its error" },
		{ "period", "oscillation period measured and finite" },
		{ "equilibrium", "an equilibrium was reached for the time averages" },
		{ "sigma", "a sigma estimate exists and is finite" },
	};
	for (size_t i = 0; i < sizeof known / sizeof known[0]; i++)
		if (strstr(name, known[i].part))
			return known[i].doc;
	return NULL;
}

void write_checks(FILE *f, const struct ctx *c)
{
	struct json_object *ck = jkey(c->res, "checks");
	int n = 0, nfail = 0;
	macro_begin(f, "CheckRows");
	if (ck && json_object_is_type(ck, json_type_object)) {
		json_object_object_foreach(ck, name, o)
		{
			int pass = jbool(jkey(o, "pass"));
			int upper = jbool(jkey(o, "upper"));
			const char *cmp = jstr(jkey(o, "comparison")); /* "value <= limit" */
			if (upper < 0 && cmp)
				upper = strstr(cmp, "<") ? 1 : strstr(cmp, ">") ? 0 : -1;
			n++;
			nfail += pass != 1;
			fputs("\\textbf{", f);
			tex_text(f, name);
			fputs("} & ", f);
			tex_json(f, jkey(o, "value"));
			double sd = jnum(jkey(o, "spread"));
			if (isfinite(sd) && sd > 0) {
				fputs(" $\\pm$ ", f);
				tex_num(f, sd, 2);
			}
			fputs(" & ", f);
			fputs(upper == 1 ? "$\\le$ " : upper == 0 ? "$\\ge$ " : "", f);
			tex_json(f, jkey(o, "limit"));
			fputs(" & ", f);
			fputs(pass == 1   ? "\\textcolor{okgreen}{\\textbf{pass}}"
			      : pass == 0 ? "\\textcolor{red}{\\textbf{FAIL}}"
					  : "\\textcolor{red}{n/a}",
			      f);
			fputs(" \\\\*\n\\multicolumn{4}{@{}p{0.95\\linewidth}@{}}{\\small\\quad ", f);
			const char *doc = check_doc(name, o);
			fputs("\\emph{Tests:} ", f);
			tex_text(f, doc ? doc : "(not described in results.json)");
			fputs(". \\emph{Reason:} ", f);
			tex_text(f, jstr(jkey(o, "reason")) ? jstr(jkey(o, "reason")) : "none given");
			struct json_object *known = jkey(o, "known");
			if (known) {
				fputs(" \\emph{Known:} ", f);
				tex_json(f, known);
			}
			fputs("} \\\\[2pt]\n", f);
		}
	}
	if (!n) {
		fputs("\\multicolumn{4}{@{}l}{\\textcolor{red}{No checks in results.json (", f);
		tex_text(f, c->res_status);
		fputs(").}} \\\\\n", f);
	}
	macro_end(f);
	fprintf(f, "\\newcommand\\NChecks{%d}\n\\newcommand\\NChecksFailed{%d}\n", n, nfail);
}

/* One row of the run table: name, particles, steps, wall time, status (red when
   red_failed and not "ok"), then suffix. Returns the wall time, 0 if missing. */
static double run_row(FILE *f, const char *name, struct json_object *o, const char *suffix, int red_failed)
{
	double w = jnum(jkey(o, "wall_s"));
	tex_text(f, name);
	fputs(" & ", f);
	tex_json(f, jkey(o, "particles"));
	fputs(" & ", f);
	tex_json(f, jkey(o, "steps"));
	fputs(" & ", f);
	tex_num(f, w, 3);
	fputs(" & ", f);
	const char *st = jstr(jkey(o, "status"));
	if (red_failed && st && strcmp(st, "ok")) {
		fputs("\\textcolor{red}{", f);
		tex_text(f, st);
		fputs("}", f);
	} else
		tex_json(f, jkey(o, "status"));
	fprintf(f, "%s \\\\\n", suffix);
	return isfinite(w) ? w : 0;
}

/* "runs": {"<case>/<variant>": {...}}; else the run.json files of OUT/runs. */
void write_runs(FILE *f, const struct ctx *c)
{
	struct json_object *runs = jkey(c->res, "runs");
	double total = 0;
	int n = 0;
	macro_begin(f, "RunRows");
	if (runs && json_object_is_type(runs, json_type_object)) {
		json_object_object_foreach(runs, name, o)
		{
			total += run_row(f, name, o, "", 1);
			n++;
		}
	} else {
		char base[PATHLEN];
		sfmt(base, sizeof base, "%s/runs", c->out);
		int nc;
		char **cases = list_dir(base, &nc);
		for (int i = 0; i < nc; i++) {
			char cd[PATHLEN];
			sfmt(cd, sizeof cd, "%s/%s", base, cases[i]);
			int nv;
			char **v = list_dir(cd, &nv);
			for (int k = 0; k < nv; k++) {
				char p[PATHLEN + 64], name[PATHLEN];
				sfmt(p, sizeof p, "%s/%s/run.json", cd, v[k]);
				struct json_object *o;
				struct mpf_error err = { 0 };
				if (!exists(p) || said(data_json_read(p, &o, &err), &err))
					continue;
				sfmt(name, sizeof name, "%s/%s", cases[i], v[k]);
				total += run_row(f, name, o, " (run.json)", 0);
				n++;
				json_object_put(o);
			}
			free_list(v, nv);
		}
		free_list(cases, nc);
	}
	if (!n)
		fputs("\\multicolumn{5}{@{}l}{No runs found.} \\\\\n", f);
	macro_end(f);
	fprintf(f, "\\newcommand\\NRuns{%d}\n", n);
	macro_num(f, "WallTotal", total, 4);
}

/* Table 1 as printed (seed section 3), as reference/table1.ini has it, as the case ran. */
void write_table1(FILE *f, const struct ctx *c)
{
	static const struct {
		const char *key, *printed, *symbol, *unit;
	} row[] = {
		{ "dt", "Time step $\\Delta t$ = 0.001", "$\\Delta t$", "s" },
		{ "l0", "Particle spacing $l_0$ = 0.01", "$l_0$", "m" },
		{ "mass", "Mass $m$ = 0.0001", "$m$", "kg (per unit depth)" },
		{ "mu", "Viscosity $\\mu$ = $1.0\\times10^{-10}$", "$\\mu$", "Pa\\,s" },
		{ "re", "Effective radius $r_e$ = 0.015", "$r_e$", "m" },
		{ "table1_kappa", "Bulk viscosity $\\kappa$ = 100", "$\\kappa$", "bulk modulus (times the strain)" },
		{ "table1_lambda", "Bulk modulus $\\lambda$ = 10000", "$\\lambda$",
		  "bulk viscosity (times the strain rate)" },
		{ "res", "Effective radius $r_{es}$ = 0.032", "$r_{es}$", "m" },
		{ "a", "Coefficient $a$ = 0.01", "$a$", "surface-tension coefficient, Eq.~(8)" },
	};
	macro_begin(f, "TableOneRows");
	for (size_t i = 0; i < sizeof row / sizeof row[0]; i++) {
		fprintf(f, "%s & \\texttt{", row[i].printed);
		tex_text(f, row[i].key);
		fputs("} = ", f);
		tex_value(f, c->have_table1 ? data_case_get(&c->table1, row[i].key) : NULL);
		fputs(" & ", f);
		const char *key = row[i].key;
		if (strcmp(key, "table1_kappa") == 0)
			key = "kappa";
		else if (strcmp(key, "table1_lambda") == 0)
			key = "lambda";
		fprintf(f, "%s = ", row[i].symbol);
		tex_value(f, c->have_case ? data_case_get(&c->casekv, key) : NULL);
		fprintf(f, " & %s \\\\\n", row[i].unit);
	}
	macro_end(f);

	const char *rt = c->have_table1 ? data_case_get(&c->table1, "reading") : NULL;
	const char *rc = c->have_case ? data_case_get(&c->casekv, "reading") : NULL;
	const char *rd = rc ? rc : rt;
	double tk = c->have_table1 && data_case_get(&c->table1, "table1_kappa")
			    ? atof(data_case_get(&c->table1, "table1_kappa"))
			    : 100;
	double tl = c->have_table1 && data_case_get(&c->table1, "table1_lambda")
			    ? atof(data_case_get(&c->table1, "table1_lambda"))
			    : 10000;
	double kc = c->have_case && data_case_get(&c->casekv, "kappa") ? atof(data_case_get(&c->casekv, "kappa")) : NAN;
	double lc = c->have_case && data_case_get(&c->casekv, "lambda") ? atof(data_case_get(&c->casekv, "lambda"))
									: NAN;
	const char *dts = c->have_case ? data_case_get(&c->casekv, "dt") : NULL;
	if (!dts && c->have_table1)
		dts = data_case_get(&c->table1, "dt");
	double dt = dts ? atof(dts) : 0.001; /* Table 1 */
	macro_begin(f, "ReadingText");
	if (rd && strcmp(rd, "N") == 0)
		fprintf(f,
			"Reading~N (names kept): the bulk modulus is $\\kappa = %g$ (multiplies the strain) and the "
			"bulk viscosity is $\\lambda = %g$ (multiplies the strain rate), per docs/model.md; "
			"$\\kappa\\,\\Delta t = %g$.",
			tl, tk, tl * dt);
	else if (rd && strcmp(rd, "S") == 0)
		fprintf(f,
			"Reading~S (symbols kept): $\\kappa = %g$ is the bulk modulus and $\\lambda = %g$ the bulk "
			"viscosity, per docs/model.md; $\\kappa\\,\\Delta t = %g$.",
			tk, tl, tk * dt);
	else
		fputs("\\textcolor{red}{The reading (N or S) is not stated in table1.ini nor in a case.txt.}", f);
	fputs(" \\texttt{reference/table1.ini} says \\texttt{reading = ", f);
	tex_text(f, rt);
	fputs("}; the droplet run's \\texttt{case.txt} says \\texttt{reading = ", f);
	tex_text(f, rc);
	fputs("}, \\texttt{kappa = ", f);
	tex_text(f, c->have_case ? data_case_get(&c->casekv, "kappa") : NULL);
	fputs("}, \\texttt{lambda = ", f);
	tex_text(f, c->have_case ? data_case_get(&c->casekv, "lambda") : NULL);
	fputs("}.", f);
	if (rd && isfinite(kc) && isfinite(lc)) {
		int n = strcmp(rd, "N") == 0;
		double ek = n ? tl : tk, el = n ? tk : tl;
		if (kc != ek || lc != el)
			fputs(" \\textcolor{red}{The case overrides the reading's pair.}", f);
	}
	macro_end(f);

	static const char *const choice[] = { "integrator",     "strain_clip",   "ps_clip",          "ns0_self",
					      "viscosity",      "normalisation", "surface_model",    "linear_solver",
					      "preconditioner", "tolerance",     "surface_threshold" };
	macro_begin(f, "ChoiceRows");
	for (size_t i = 0; i < sizeof choice / sizeof choice[0]; i++) {
		fputs("\\texttt{", f);
		tex_text(f, choice[i]);
		fputs("} & ", f);
		tex_value(f, c->have_case ? data_case_get(&c->casekv, choice[i]) : NULL);
		fputs(" \\\\\n", f);
	}
	macro_end(f);
}

/* The [choice] variants: results.json "variants" or "study", in whatever shape. */
void write_variants(FILE *f, const struct ctx *c)
{
	struct json_object *v = jkey(c->res, "variants");
	const char *from = "variants";
	if (!v) {
		v = jkey(c->res, "study");
		from = "study";
	}
	int n = 0;
	macro_begin(f, "VariantRows");
	if (v && json_object_is_type(v, json_type_object)) {
		json_object_object_foreach(v, name, o)
		{
			fputs("\\textbf{", f);
			tex_text(f, name);
			fputs("} & ", f);
			tex_json(f, o);
			fputs(" \\\\\n", f);
			n++;
		}
	} else if (v && json_object_is_type(v, json_type_array)) {
		size_t len = json_object_array_length(v);
		for (size_t i = 0; i < len; i++) {
			struct json_object *o = json_object_array_get_idx(v, i);
			const char *name = jstr(jkey(o, "name"));
			fputs("\\textbf{", f);
			if (name)
				tex_text(f, name);
			else
				fprintf(f, "%zu", i + 1);
			fputs("} & ", f);
			tex_json(f, o);
			fputs(" \\\\\n", f);
			n++;
		}
	}
	/* else the study's table (verify/study/study.sh table OUT): one line per run,
	   experiment,variant,quantity,value,... */
	static const char *const study_csv[] = { "study/study.csv", "study.csv" };
	for (size_t k = 0; !n && k < sizeof study_csv / sizeof study_csv[0]; k++) {
		char path[PATHLEN + 32], line[2048], head[2048] = "";
		sfmt(path, sizeof path, "%s/%s", c->out, study_csv[k]);
		FILE *in = fopen(path, "r");
		if (!in)
			continue;
		char *hv[32];
		int nh = 0;
		if (fgets(head, sizeof head, in)) {
			char *save = NULL;
			for (char *t = strtok_r(head, ",\r\n", &save); t && nh < 32; t = strtok_r(NULL, ",\r\n", &save))
				hv[nh++] = t;
		}
		while (nh >= 2 && fgets(line, sizeof line, in)) {
			char *fv[32], *p = line;
			int nf = 0;
			line[strcspn(line, "\r\n")] = 0;
			while (nf < 32) {
				fv[nf++] = p;
				char *comma = strchr(p, ',');
				if (!comma)
					break;
				*comma = 0;
				p = comma + 1;
			}
			if (nf < 2)
				continue;
			fputs("\\textbf{", f);
			tex_text(f, fv[0]);
			fputs(": ", f);
			tex_text(f, fv[1]);
			fputs("} & ", f);
			for (int i = 2; i < nf && i < nh; i++) {
				fputs(i > 2 ? "; " : "", f);
				tex_text(f, hv[i]);
				fputs(" = ", f);
				tex_value(f, fv[i]);
			}
			fputs(" \\\\\n", f);
			n++;
		}
		fclose(in);
		from = study_csv[k];
	}
	macro_end(f);
	fprintf(f, "\\newcommand\\NVariants{%d}\n", n);
	macro_text(f, "VariantsFrom", n ? from : "");
}

/* Every value results.json gives per benchmark (whatever its keys), and the caveats. */
void write_bench_details(FILE *f, const struct ctx *c)
{
	macro_begin(f, "BenchDetails");
	int any = 0;
	for (int b = 0; b < NBENCH; b++) {
		struct json_object *o = bench(c, b);
		fputs("\\multicolumn{2}{@{}l}{\\textbf{", f);
		tex_text(f, BENCH[b]);
		fputs("}} \\\\*\n", f);
		if (!o || !json_object_is_type(o, json_type_object)) {
			fputs("\\multicolumn{2}{@{}l}{\\quad n/a: not in results.json} \\\\\n", f);
			continue;
		}
		json_object_object_foreach(o, key, v)
		{
			fputs("\\quad \\texttt{", f);
			tex_text(f, key);
			fputs("} & ", f);
			tex_json(f, v);
			fputs(" \\\\\n", f);
			any = 1;
		}
	}
	macro_end(f);
	fprintf(f, "\\newcommand\\HaveBenchDetails{%d}\n", any);
	macro_begin(f, "Caveats");
	int nc = 0;
	for (int b = 0; b < NBENCH; b++) {
		const char *cv = jstr(jkey(bench(c, b), "caveat"));
		if (!cv)
			continue;
		fputs(nc++ ? "\n" : "\\begin{itemize}\\setlength\\itemsep{0pt}\n", f);
		fputs("\\item ", f);
		tex_text(f, BENCH[b]);
		fputs(": ", f);
		tex_text(f, cv);
	}
	if (nc)
		fputs("\n\\end{itemize}", f);
	macro_end(f);
	fprintf(f, "\\newcommand\\NCaveats{%d}\n", nc);
}
