/* SPDX-License-Identifier: GPL-3.0-or-later */
/* report-values, "Where methods fail": the momentum, the time step (the stability map)
   and the kernel radius, typeset from analysis.json (`vv study`) and the rows it names
   (study.h); the bulk pressure, the calibration and the failures are in study.c. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <json-c/json.h>

#include "latex.h"
#include "study.h"

/* ------------------------------------------------------------------ 2. momentum */

void study_momentum(FILE *f, struct study *s)
{
	struct json_object *mo = jkey(s->a, "momentum"), *models = jkey(mo, "models");
	size_t nm = study_len(models), nall = study_len(jkey(mo, "rows"));
	FILE *dat = nall ? open_out(s->c->data, "fail_momentum.dat") : NULL;
	FILE *gp = nall ? open_out(s->c->data, "fail_momentum.gp") : NULL;
	if (dat)
		fputs("# written by report-values from the momentum runs' series.csv: a block per (model, scene)\n"
		      "# t [s]  |P(t) - P(0)| [kg/s] (points where it is 0 are left out: log scale)\n",
		      dat);
	int nblock = 0;
	macro_begin(f, "MomentumRows");
	for (size_t m = 0; m < nm; m++) {
		struct json_object *e = study_at(models, m), *sc = jkey(e, "scenes");
		const char *model = jstr(jkey(e, "model"));
		study_title(f, model);
		for (size_t k = 0; k < study_len(sc); k++) {
			struct json_object *c = study_at(sc, k), *drift = jkey(c, "drift");
			const struct vv_study_run *r = study_row(s, jkey(c, "row"));
			if (!r)
				fputs(" & -- & --", f);
			else if (!r->ran) {
				fputs(" & \\multicolumn{2}{l}{\\textcolor{red}{failed (", f);
				study_cause(f, r->cause);
				fputs(")}}", f);
			} else {
				fputs(" & ", f);
				tex_num(f, r->mom_drift, 2);
				fputs(" & ", f);
				tex_num(f, r->com_dev, 2);
				if (!r->ok) {
					fputs(" \\textcolor{red}{(failed: ", f);
					study_cause(f, r->cause);
					fputs(")}", f);
				}
			}
			if (dat && study_len(drift)) {
				for (size_t i = 0; i < study_len(drift); i++) {
					double p[2];
					jnums(study_at(drift, i), p, 2);
					fprintf(dat, "%.10g %.10g\n", p[0], p[1]);
				}
				fputs("\n\n", dat);
				nblock++;
				if (gp) {
					study_gp_str(gp, "model", nblock, model);
					study_gp_str(gp, "scene", nblock, r->scene);
					fprintf(gp, "mcol%d = %d\n", nblock,
						json_object_get_int(jkey(e, "model_index")) + 1);
				}
			}
		}
		fputs(" \\\\\n", f);
	}
	if (!nall)
		fputs("\\multicolumn{5}{@{}l}{no rows of experiment \\texttt{momentum} in methods.csv} \\\\\n", f);
	macro_end(f);
	if (gp) {
		fprintf(gp, "# written by report-values: the blocks of fail_momentum.dat\nnblock = %d\n", nblock);
		fclose(gp);
	}
	if (dat) {
		fclose(dat);
		if (!nblock)
			study_remove_data(s, "fail_momentum.dat");
	}

	/* per scene: the largest and smallest drift, and how far above the many-body model */
	macro_begin(f, "MomentumSentence");
	if (!nall)
		fputs("No momentum rows.", f);
	struct json_object *scenes = jkey(mo, "scenes");
	for (size_t k = 0; k < study_len(scenes); k++) {
		struct json_object *e = study_at(scenes, k);
		const struct vv_study_run *hi = study_row(s, jkey(e, "largest")),
					  *lo = study_row(s, jkey(e, "smallest")),
					  *chi = study_row(s, jkey(e, "com_furthest"));
		if (!hi)
			continue;
		fputs(k == 0 ? "In the oscillating drop" : " In the translating drop", f);
		fputs(" the largest momentum drift $\\max|P(t) - P(0)|/(M U)$ is ", f);
		tex_num(f, hi->mom_drift, 2);
		fputs(" (", f);
		study_title(f, hi->model);
		fputs("), the smallest ", f);
		tex_num(f, lo->mom_drift, 2);
		fputs(" (", f);
		study_title(f, lo->model);
		fputs(")", f);
		double orders = jnum(jkey(e, "orders_above_manybody"));
		if (isfinite(orders)) {
			fputs("; the largest is ", f);
			tex_num(f, orders, 2);
			fputs(" orders of magnitude above the many-body model's", f);
		}
		if (chi) {
			fputs("; the centre of mass strays furthest from its straight line with the ", f);
			study_title(f, chi->model);
			fputs(" model (", f);
			tex_num(f, chi->com_dev, 2);
			fputs("~$l_0$)", f);
		}
		fputs(".", f);
	}
	struct json_object *failed = jkey(mo, "failed");
	for (size_t i = 0; i < study_len(failed); i++) {
		const struct vv_study_run *r = study_row(s, study_at(failed, i));
		if (!r)
			continue;
		fputs(i ? "; " : " Failed: ", f);
		study_title(f, r->model);
		fputs(", ", f);
		tex_text(f, r->scene);
		fputs(" (", f);
		study_cause(f, r->cause);
		fputs(")", f);
	}
	if (study_len(failed))
		fputs(".", f);
	macro_end(f);
}

/* ------------------------------------------------------------------ 3. time step */

void study_timestep(FILE *f, struct study *s)
{
	struct json_object *d = jkey(s->a, "dt"), *groups = jkey(d, "groups");
	size_t ng = study_len(groups);
	double dtcap = jnum(jkey(d, "capillary_limit"));
	macro_num(f, "DtCap", dtcap, 3);
	macro_num(f, "DtRho", jnum(jkey(d, "density")), 3);
	macro_num(f, "DtLzero", jnum(jkey(d, "l0")), 3);
	FILE *dat = ng ? open_out(s->c->data, "fail_dt.dat") : NULL;
	FILE *gp = ng ? open_out(s->c->data, "fail_dt.gp") : NULL;
	if (dat)
		fputs("# written by report-values from study/methods.csv (experiment dt)\n"
		      "# dt [s]  row (model, integrator)  ok (1) or failed (0)  cause\n",
		      dat);
	macro_begin(f, "DtRows");
	for (size_t g = 0; g < ng; g++) {
		struct json_object *e = study_at(groups, g), *rows = jkey(e, "rows");
		const char *gm = jstr(jkey(e, "model")), *gi = jstr(jkey(e, "integrator"));
		for (size_t i = 0; i < study_len(rows) && dat; i++) {
			const struct vv_study_run *r = study_row(s, study_at(rows, i));
			if (r)
				fprintf(dat, "%.10g %zu %d %s\n", r->dt, g + 1, r->ok,
					r->ok         ? "ok"
					: r->cause[0] ? r->cause
						      : "?");
		}
		if (gp) {
			char lab[80];
			sfmt(lab, sizeof lab, "%s / %s", gm, gi);
			study_gp_str(gp, "group", (int)g + 1, lab);
		}
		const struct vv_study_run *fr = study_row(s, jkey(e, "failed_row"));
		study_title(f, gm);
		fputs(" & ", f);
		tex_text(f, gi);
		fputs(" & ", f);
		tex_num(f, jnum(jkey(e, "passed_largest")), 3);
		fputs(" & ", f);
		if (fr) {
			tex_num(f, fr->dt, 3);
			fputs(" (", f);
			study_cause(f, fr->cause);
			fputs(")", f);
		} else
			fputs("none", f);
		fputs(" & ", f);
		tex_num(f, jnum(jkey(e, "passed_over_limit")), 3);
		fputs(" \\\\\n", f);
	}
	if (!ng)
		fputs("\\multicolumn{5}{@{}l}{no rows of experiment \\texttt{dt} in methods.csv} \\\\\n", f);
	macro_end(f);
	if (gp) {
		fprintf(gp, "# written by report-values: the rows of the stability map\nngroup = %zu\n", ng);
		gp_num(gp, "dtcap", dtcap);
		fclose(gp);
	}
	if (dat)
		fclose(dat);

	macro_begin(f, "DtSentence");
	if (!ng)
		fputs("No time-step rows.", f);
	for (size_t g = 0; g < ng; g++) {
		struct json_object *e = study_at(groups, g);
		double pass = jnum(jkey(e, "passed_largest"));
		const struct vv_study_run *fr = study_row(s, jkey(e, "failed_row"));
		fputs(g ? " " : "", f);
		fputs("The ", f);
		study_title(f, jstr(jkey(e, "model")));
		fputs(" model with the ", f);
		tex_text(f, jstr(jkey(e, "integrator")));
		fputs(" integrator ", f);
		if (isfinite(pass)) {
			fputs("passes up to $\\Delta t = $ ", f);
			tex_num(f, pass, 3);
			fputs("~s", f);
			if (isfinite(dtcap)) {
				fputs(" (", f);
				tex_num(f, jnum(jkey(e, "passed_over_limit")), 3);
				fputs(" times the capillary limit)", f);
			}
		} else
			fputs("passes at no time step", f);
		if (fr) {
			fputs(" and fails first at ", f);
			tex_num(f, fr->dt, 3);
			fputs("~s (", f);
			study_cause(f, fr->cause);
			fputs(")", f);
			if (jbool(jkey(e, "larger_passed")) == 1)
				fputs(", although a larger step passed", f);
		} else
			fputs(" and fails at none of the steps tried", f);
		fputs(".", f);
	}
	macro_end(f);
}

/* ------------------------------------------------------------------ 4. kernel radius */

void study_kernel(FILE *f, struct study *s)
{
	struct json_object *k = jkey(s->a, "kernel"), *rows = jkey(k, "rows");
	size_t n = study_len(rows);
	double re = jnum(jkey(k, "re")), resp = jnum(jkey(k, "res_paper"));
	macro_num(f, "KernelRe", re, 3);
	FILE *dat = n ? open_out(s->c->data, "fail_kernel.dat") : NULL;
	if (dat) {
		fputs("# written by report-values from study/methods.csv (experiment kernel, film, manybody)\n"
		      "# r_es [m]  sigma [N/m]  its error  nn_spread  dmin [l0]  ok (1) or failed (0)\n",
		      dat);
		for (size_t i = 0; i < n; i++) {
			const struct vv_study_run *r = study_row(s, jkey(study_at(rows, i), "row"));
			if (r)
				fprintf(dat, "%.10g %.10g %.10g %.10g %.10g %d\n", r->res, r->sigma,
					isfinite(r->sigma_err) ? r->sigma_err : 0.0, r->nn_spread, r->dmin, r->ok);
		}
		fclose(dat);
		FILE *gp = open_out(s->c->data, "fail_kernel.gp");
		if (gp) {
			fputs("# written by report-values: Table 1's r_e and the paper's r_es\n", gp);
			gp_num(gp, "re", re);
			gp_num(gp, "res_paper", resp);
			fclose(gp);
		}
	}
	macro_begin(f, "KernelRows");
	for (size_t i = 0; i < n; i++) {
		const struct vv_study_run *r = study_row(s, jkey(study_at(rows, i), "row"));
		const char *rel = jstr(jkey(study_at(rows, i), "against_re"));
		if (!r)
			continue;
		tex_num(f, r->res, 3);
		fputs(vv_study_is(rel, "<") ? " ($< r_e$)" : vv_study_is(rel, "=") ? " ($= r_e$)" : "", f);
		fputs(" & ", f);
		if (r->ok)
			fputs("ok", f);
		else {
			fputs("\\textcolor{red}{failed (", f);
			study_cause(f, r->cause);
			fputs(")}", f);
		}
		fputs(" & ", f);
		tex_pm(f, r->sigma, r->sigma_err, 3);
		fputs(" & ", f);
		tex_num(f, r->nn_spread, 2);
		fputs(" & ", f);
		tex_num(f, r->dmin, 2);
		fputs(" \\\\\n", f);
	}
	if (!n)
		fputs("\\multicolumn{5}{@{}l}{no rows of experiment \\texttt{kernel} in methods.csv} \\\\\n", f);
	macro_end(f);

	/* below r_e against at or above it: failures, dmin, nn_spread, sigma */
	macro_begin(f, "KernelSentence");
	size_t nb = (size_t)json_object_get_int64(jkey(k, "below"));
	struct json_object *bf = jkey(k, "below_failed_rows");
	size_t nbf = study_len(bf);
	if (!n)
		fputs("No kernel-radius rows.", f);
	else if (!isfinite(re))
		fputs("Table~1's $r_e$ is not known here (reference/table1.ini), so runs below it cannot be told.", f);
	else if (!nb)
		fputs("No run had $r_{es} \\le r_e$.", f);
	else {
		fputs("With $r_{es} \\le r_e = $ ", f);
		tex_num(f, re, 3);
		fprintf(f, "~m, %zu of %zu run%s failed%s", nbf, nb, nb > 1 ? "s" : "", nbf ? " (" : "");
		for (size_t i = 0; i < nbf; i++) {
			const struct vv_study_run *r = study_row(s, study_at(bf, i));
			if (!r)
				continue;
			fputs(i ? ", " : "", f);
			study_cause(f, r->cause);
			if (isfinite(r->t_fail)) {
				fputs(" at $t = $ ", f);
				tex_num(f, r->t_fail, 3);
				fputs("~s", f);
			}
		}
		fputs(nbf ? ")" : "", f);
		fputs(nb > 1 ? "; their smallest pair distance is " : "; its smallest pair distance is ", f);
		tex_num(f, jnum(jkey(k, "below_dmin")), 2);
		fputs(nb > 1 ? "~$l_0$ and their largest nearest-neighbour spread "
			     : "~$l_0$ and its nearest-neighbour spread ",
		      f);
		tex_num(f, jnum(jkey(k, "below_nn_spread")), 2);
		fputs(", against ", f);
		tex_num(f, jnum(jkey(k, "above_dmin")), 2);
		fputs("~$l_0$ and ", f);
		tex_num(f, jnum(jkey(k, "above_nn_spread")), 2);
		fputs(" for $r_{es} > r_e$.", f);
	}
	const struct vv_study_run *paper = study_row(s, jkey(k, "paper_row"));
	if (paper && jbool(jkey(k, "paper_ok")) == 1) {
		fputs(" Where the film ran with $r_{es} > r_e$ its $\\sigma$ is ", f);
		tex_num(f, jnum(jkey(k, "above_over_paper_lo")), 3);
		fputs(" to ", f);
		tex_num(f, jnum(jkey(k, "above_over_paper_hi")), 3);
		fputs(" times that at the paper's $r_{es} = $ ", f);
		tex_num(f, resp, 3);
		fputs("~m (", f);
		tex_pm(f, paper->sigma, paper->sigma_err, 3);
		fputs("~N/m).", f);
	}
	macro_end(f);
}
