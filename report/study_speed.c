/* SPDX-License-Identifier: GPL-3.0-or-later */
/* report-values, "Speed against accuracy": the resolution study and the cost against
   the error, typeset from analysis.json (`vv study`: the orders of convergence, the
   points, the Pareto front, the cheapest runs) and the rows it names (study.h). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <json-c/json.h>

#include "latex.h"
#include "study.h"


/* ------------------------------------------------------------------ 5. resolution */

void study_resolution(FILE *f, struct study *s)
{
	struct json_object *scenes = jkey(jkey(s->a, "resolution"), "scenes");
	size_t ns = study_len(scenes);
	FILE *dat = ns ? open_out(s->c->data, "speed_resolution.dat") : NULL;
	FILE *gp = ns ? open_out(s->c->data, "speed_resolution.gp") : NULL;
	if (dat)
		fputs("# written by report-values from study/methods.csv (experiment resolution, manybody):\n"
		      "# a block per scene: l0 [m]  sigma [N/m]  its error  wall [s]  particle-steps\n",
		      dat);
	int nblock = 0;
	macro_begin(f, "ResolutionRows");
	for (size_t k = 0; k < ns; k++) {
		struct json_object *e = study_at(scenes, k), *rows = jkey(e, "rows"),
				   *us = jkey(e, "us_per_particle_step");
		const char *sc = jstr(jkey(e, "scene"));
		size_t na = study_len(rows);
		for (size_t i = 0; i < na; i++) {
			const struct vv_study_run *r = study_row(s, study_at(rows, i));
			if (!r)
				continue;
			tex_text(f, sc);
			fputs(" & ", f);
			tex_num(f, r->l0, 3);
			fputs(" & ", f);
			if (r->ok)
				tex_pm(f, r->sigma, r->sigma_err, 4);
			else {
				fputs("\\textcolor{red}{failed (", f);
				study_cause(f, r->cause);
				fputs(")}", f);
			}
			fputs(" & ", f);
			tex_num(f, r->wall_s, 3);
			fputs(" & ", f);
			tex_num(f, r->psteps, 3);
			fputs(" & ", f);
			tex_num(f, jnum(study_at(us, i)), 3);
			fputs(" \\\\\n", f);
		}
		struct json_object *conv = jkey(e, "converging");
		for (size_t i = 0; i < study_len(conv) && dat; i++) {
			const struct vv_study_run *r = study_row(s, study_at(conv, i));
			if (r)
				fprintf(dat, "%.10g %.10g %.10g %.10g %.10g\n", r->l0, r->sigma,
					isfinite(r->sigma_err) ? r->sigma_err : 0.0, r->wall_s, r->psteps);
		}
		if (k + 1 < ns && na)
			fputs("\\midrule\n", f);
		if (study_len(conv) && dat) {
			fputs("\n\n", dat);
			nblock++;
			if (gp)
				study_gp_str(gp, "scene", nblock, sc);
		}
	}
	if (!ns)
		fputs("\\multicolumn{6}{@{}l}{no rows of experiment \\texttt{resolution} in methods.csv} \\\\\n", f);
	macro_end(f);
	if (gp) {
		fprintf(gp, "# written by report-values: the scenes of speed_resolution.dat\nnscene = %d\n", nblock);
		fclose(gp);
	}
	if (dat)
		fclose(dat);

	macro_begin(f, "OrderRows");
	for (size_t k = 0; k < ns; k++) {
		struct json_object *e = study_at(scenes, k);
		tex_text(f, jstr(jkey(e, "scene")));
		fputs(" & ", f);
		tex_pm(f, jnum(jkey(e, "order_fit")), jnum(jkey(e, "order_fit_err")), 3);
		fputs(" & ", f);
		tex_num(f, jnum(jkey(e, "order_richardson")), 3);
		fputs(" & ", f);
		tex_num(f, jnum(jkey(e, "sigma_inf")), 4);
		fputs(" \\\\\n", f);
	}
	if (!ns)
		fputs("\\multicolumn{4}{@{}l}{no resolution rows} \\\\\n", f);
	macro_end(f);

	macro_begin(f, "ResolutionSentence");
	if (!ns)
		fputs("No resolution rows.", f);
	for (size_t k = 0; k < ns; k++) {
		struct json_object *e = study_at(scenes, k), *conv = jkey(e, "converging");
		size_t n = study_len(conv);
		const struct vv_study_run *fine = study_row(s, study_at(conv, 0)),
					  *coarse = study_row(s, study_at(conv, n - 1));
		if (n < 2 || !fine || !coarse)
			continue;
		int monotone = jbool(jkey(e, "monotone")) == 1;
		double p_rich = jnum(jkey(e, "order_richardson")), p_fit = jnum(jkey(e, "order_fit"));
		fputs(k ? " " : "", f);
		fputs("In the ", f);
		tex_text(f, jstr(jkey(e, "scene")));
		fputs(" scene $\\sigma$ goes from ", f);
		tex_num(f, coarse->sigma, 4);
		fputs(" at $l_0 = $ ", f);
		tex_num(f, coarse->l0, 3);
		fputs(" to ", f);
		tex_num(f, fine->sigma, 4);
		fputs(" at ", f);
		tex_num(f, fine->l0, 3);
		fputs("~m", f);
		if (!monotone && json_object_get_int(jkey(e, "steps")) >= 2)
			fputs(", not monotonically: outside the asymptotic range, so no order of convergence is "
			      "claimed",
			      f);
		if (isfinite(p_rich)) {
			fputs("; the three finest levels give order $p = $ ", f);
			tex_num(f, p_rich, 3);
			fputs(" and $\\sigma_\\infty = $ ", f);
			tex_num(f, jnum(jkey(e, "sigma_inf")), 4);
			fputs("~N/m", f);
		}
		if (isfinite(p_fit)) {
			fputs(" (the log-log fit against the finest level: ", f);
			tex_num(f, p_fit, 3);
			fputs(monotone ? ")" : ", which means nothing there)", f);
		}
		fputs("; the finest run took ", f);
		tex_num(f, fine->wall_s, 3);
		fputs("~s for ", f);
		tex_num(f, fine->psteps, 3);
		fputs(" particle-steps.", f);
	}
	macro_end(f);
}

/* ------------------------------------------------------------------ 6. speed against accuracy */

static void points(struct study *s, struct json_object *pts)
{
	size_t np = study_len(pts);
	FILE *dat = open_out(s->c->data, "speed_accuracy.dat");
	FILE *gp = open_out(s->c->data, "speed_accuracy.gp");
	FILE *par = open_out(s->c->data, "speed_pareto.dat");
	FILE *pap = open_out(s->c->data, "speed_paper.dat");
	int nb = 0;
	if (dat)
		fputs("# written by report-values from study/methods.csv: rows with a theory reference, a block\n"
		      "# per model: wall [s]  |sigma/sigma_th - 1|  scene  |sigma/sigma_ref - 1| (film-relative)\n",
		      dat);
	struct json_object *models = jkey(s->a, "models");
	for (size_t m = 0; m < study_len(models) && dat && gp; m++) {
		const char *model = jstr(study_at(models, m));
		int any = 0;
		for (size_t k = 0; k < np; k++) {
			struct json_object *e = study_at(pts, k);
			const struct vv_study_run *r = study_row(s, jkey(e, "row"));
			double err = jnum(jkey(e, "err_theory"));
			if (r && vv_study_is(r->model, model) && err > 0) {
				fprintf(dat, "%.10g %.10g %s %.10g\n", jnum(jkey(e, "wall_s")), err, r->scene,
					jnum(jkey(e, "err_ref")));
				any = 1;
			}
		}
		if (any) {
			fputs("\n\n", dat);
			study_gp_str(gp, "model", ++nb, model);
		}
	}
	if (gp) {
		fprintf(gp, "# written by report-values: the blocks of speed_accuracy.dat\nnmodel = %d\n", nb);
		fclose(gp);
	}
	if (par)
		fputs("# the Pareto front (cheapest for a given error): wall [s]  error\n", par);
	if (pap)
		fputs("# the paper's setting (manybody, Table 1's l0, dt, r_es): wall [s]  error  scene\n", pap);
	for (size_t k = 0; k < np; k++) {
		struct json_object *e = study_at(pts, k);
		const struct vv_study_run *r = study_row(s, jkey(e, "row"));
		double w = jnum(jkey(e, "wall_s")), err = jnum(jkey(e, "err_theory"));
		if (par && jbool(jkey(e, "pareto")) == 1)
			fprintf(par, "%.10g %.10g\n", w, err);
		if (pap && r && jbool(jkey(e, "paper")) == 1 && err > 0)
			fprintf(pap, "%.10g %.10g %s\n", w, err, r->scene);
	}
	if (dat)
		fclose(dat);
	if (par)
		fclose(par);
	if (pap)
		fclose(pap);
}

void study_accuracy(FILE *f, struct study *s)
{
	struct json_object *acc = jkey(s->a, "accuracy"), *pts = jkey(acc, "points");
	size_t np = study_len(pts);
	if (json_object_get_int(jkey(acc, "positive")) > 0)
		points(s, pts);
	fprintf(f, "\\newcommand\\AccuracyN{%zu}\n", np);

	/* per scene: the cheapest run within the analysis' margin of the converged sigma */
	double within = jnum(jkey(acc, "within"));
	struct json_object *ch = jkey(acc, "cheapest");
	macro_begin(f, "CheapestRows");
	char sentence[4096] = "";
	size_t sl = 0;
	for (size_t k = 0; k < study_len(ch); k++) {
		struct json_object *e = study_at(ch, k);
		const char *sc = jstr(jkey(e, "scene"));
		const struct vv_study_run *conv = study_row(s, jkey(e, "converged")),
					  *best = study_row(s, jkey(e, "best"));
		if (!conv)
			continue;
		tex_text(f, sc);
		fputs(" & ", f);
		tex_num(f, conv->sigma, 4);
		fputs(" ($l_0 = $ ", f);
		tex_num(f, conv->l0, 3);
		fputs(", ", f);
		tex_num(f, conv->wall_s, 3);
		fputs("~s) & ", f);
		if (best) {
			study_title(f, best->model);
			fputs(", ", f);
			tex_text(f, best->integrator);
			fputs(", $l_0 = $ ", f);
			tex_num(f, best->l0, 3);
			fputs(", $\\Delta t = $ ", f);
			tex_num(f, best->dt, 3);
			fputs(", $r_{es} = $ ", f);
			tex_num(f, best->res, 3);
			fputs(" & ", f);
			tex_num(f, best->sigma, 4);
			fputs(" (", f);
			tex_num(f, jnum(jkey(e, "best_off_percent")), 2);
			fputs("\\,\\%) & ", f);
			tex_num(f, best->wall_s, 3);
			if (jbool(jkey(e, "best_is_converged")) == 1)
				sl += (size_t)sfmt(
					sentence + sl, sizeof sentence - sl,
					"%sfor %s only the converged run itself is within %g\\,\\%% (%.3g~s)",
					sl ? "; " : "", sc, 100 * within, best->wall_s);
			else
				sl += (size_t)sfmt(
					sentence + sl, sizeof sentence - sl,
					"%sfor %s the cheapest run within %g\\,\\%% costs %.3g~s, %.3g times less "
					"than the converged one",
					sl ? "; " : "", sc, 100 * within, best->wall_s, jnum(jkey(e, "speedup")));
			if (sl >= sizeof sentence)
				sl = sizeof sentence - 1;
		} else
			fputs("none within 5\\,\\% & -- & --", f);
		fputs(" \\\\\n", f);
	}
	if (!study_len(ch))
		fputs("\\multicolumn{5}{@{}l}{no resolution rows of the many-body model: no converged $\\sigma$} \\\\\n",
		      f);
	macro_end(f);

	macro_begin(f, "AccuracySentence");
	if (!np)
		fputs("No run has a theory reference (\\texttt{make study-methods} writes it).", f);
	else {
		int paper_on = json_object_get_int(jkey(acc, "paper_on_front"));
		fprintf(f, "Of the %zu settings, %d are on the Pareto front", np,
			json_object_get_int(jkey(acc, "pareto")));
		if (paper_on >= 0)
			fprintf(f, "; the paper's setting %s on it", paper_on ? "is" : "is not");
		struct json_object *lo = study_at(pts, (size_t)json_object_get_int64(jkey(acc, "smallest")));
		const struct vv_study_run *r = study_row(s, jkey(lo, "row"));
		fputs("; the smallest error, ", f);
		tex_num(f, jnum(jkey(lo, "err_theory")), 2);
		fputs(", is the ", f);
		study_title(f, r ? r->model : "");
		fputs(" model's in the ", f);
		tex_text(f, r ? r->scene : "");
		fputs(" scene at ", f);
		tex_num(f, jnum(jkey(lo, "wall_s")), 3);
		fputs("~s (against its film, ", f);
		tex_num(f, jnum(jkey(lo, "err_ref")), 2);
		fputs(").", f);
	}
	if (sentence[0]) {
		fputs(" Against the converged $\\sigma$: ", f);
		/* the sentence holds scene names: escape them as text, keep its TeX */
		for (const char *p = sentence; *p; p++)
			if (*p == '_')
				fputs("\\_", f);
			else
				fputc(*p, f);
		fputs(".", f);
	}
	macro_end(f);
}
