/* SPDX-License-Identifier: GPL-3.0-or-later */
/* report-values, the study's two sections: "Where methods fail" (here: the bulk pressure,
   the calibration, the failures; study_fail.c: momentum, time step, kernel radius) and
   "Speed against accuracy" (study_speed.c), typeset from OUT/study/analysis.json (`vv study`)
   and the OUT/study/methods.csv rows it names. Writes the macros of both sections into
   values.tex (tables, and conclusion sentences whose numbers and comparisons the
   analysis gives) and the figures' data into OUT/figures/data/fail_*.{dat,gp} and
   speed_*.{dat,gp}. Without methods.csv every macro says so and no figure data is
   written (the report reads "Not yet run"); without an analysis of these rows the
   status says to run vv study. A file whose first line is a comment saying SYNTHETIC
   (tests/study_fixture.sh) is flagged: the report prints a warning. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <json-c/json.h>

#include "latex.h"
#include "study.h"

static void fail_list(FILE *f, const struct study *s, struct json_object *rows, const char *what)
{
	size_t n = study_len(rows);
	for (size_t i = 0; i < n; i++) {
		const struct vv_study_run *r = study_row(s, study_at(rows, i));
		if (!r)
			continue;
		fputs(i ? "; " : " Failed: ", f);
		study_title(f, r->model);
		fprintf(f, " at %s = ", what);
		tex_num(f, !strcmp(what, "$R$") ? r->R : r->dt, 3);
		fputs(" (", f);
		study_cause(f, r->cause);
		if (isfinite(r->t_fail)) {
			fputs(", $t = $ ", f);
			tex_num(f, r->t_fail, 3);
			fputs("~s", f);
		}
		fputs(")", f);
	}
	if (n)
		fputs(".", f);
}

/* ------------------------------------------------------------------ 1. bulk pressure */

static void bulk(FILE *f, struct study *s)
{
	struct json_object *b = jkey(s->a, "bulk"), *models = jkey(b, "models");
	size_t nall = study_len(jkey(b, "rows")), nm = study_len(models);
	double radii[16];
	int nr = jnums(jkey(b, "radii"), radii, 16);
	macro_begin(f, "BulkRadii");
	for (int k = 0; k < nr; k++) {
		fputs(k ? ", " : "", f);
		tex_num(f, radii[k], 3);
	}
	macro_end(f);

	FILE *dat = nall ? open_out(s->c->data, "fail_bulk.dat") : NULL;
	FILE *gp = nall ? open_out(s->c->data, "fail_bulk.gp") : NULL;
	FILE *adat = nall ? open_out(s->c->data, "fail_area.dat") : NULL;
	FILE *agp = nall ? open_out(s->c->data, "fail_area.gp") : NULL;
	if (dat)
		fputs("# written by report-values from study/methods.csv (experiment bulk): per model a block\n"
		      "# 1/R [1/m]  P_int [N/m]  its error [N/m]  R [m]\n",
		      dat);
	if (adat)
		fputs("# written by report-values from the largest bulk drop's series.csv per model: a block each\n"
		      "# t [s]  area(t)/area(0) = (rx^2 + ry^2)/(rx0^2 + ry0^2)\n",
		      adat);
	int nb = 0, na = 0;
	macro_begin(f, "BulkRows");
	for (size_t m = 0; m < nm; m++) {
		struct json_object *e = study_at(models, m), *pts = jkey(e, "points"), *area = jkey(e, "area");
		const char *model = jstr(jkey(e, "model"));
		size_t k = study_len(pts);
		for (size_t i = 0; i < k && dat; i++) {
			double p[4];
			jnums(study_at(pts, i), p, 4);
			fprintf(dat, "%.10g %.10g %.10g %.10g\n", p[0], p[1], isfinite(p[2]) ? p[2] : 0.0, p[3]);
		}
		if (k && dat) {
			fputs("\n\n", dat);
			nb++;
			if (gp) {
				study_gp_str(gp, "model", nb, model);
				char nm2[32];
				sfmt(nm2, sizeof nm2, "slope%d", nb);
				gp_num(gp, nm2, jnum(jkey(e, "slope")));
				sfmt(nm2, sizeof nm2, "icpt%d", nb);
				gp_num(gp, nm2, jnum(jkey(e, "intercept")));
			}
		}
		study_title(f, model);
		fputs(" & ", f);
		tex_pm(f, jnum(jkey(e, "slope")), jnum(jkey(e, "slope_err")), 3);
		fputs(" & ", f);
		tex_pm(f, jnum(jkey(e, "intercept")), jnum(jkey(e, "intercept_err")), 3);
		fputs(" & ", f);
		struct json_object *ratio = jkey(e, "laplace_ratio");
		for (int q = 0; q < nr; q++) {
			double x = jnum(study_at(ratio, (size_t)q));
			fputs(q ? ", " : "", f);
			if (isfinite(x))
				tex_num(f, x, 3);
			else
				fputs("--", f);
		}
		fputs(" & ", f);
		tex_num(f, jnum(jkey(e, "area_min")), 3);
		fprintf(f, " & %d of %zu \\\\\n", json_object_get_int(jkey(e, "failed")), study_len(jkey(e, "rows")));

		if (adat && study_len(area)) {
			for (size_t i = 0; i < study_len(area); i++) {
				double p[2];
				jnums(study_at(area, i), p, 2);
				fprintf(adat, "%.10g %.10g\n", p[0], p[1]);
			}
			fputs("\n\n", adat);
			na++;
			if (agp) {
				study_gp_str(agp, "model", na, model);
				fprintf(agp, "R%d = %.10g\n", na, jnum(jkey(e, "area_R")));
			}
		}
	}
	if (!nall)
		fputs("\\multicolumn{6}{@{}l}{no rows of experiment \\texttt{bulk} in methods.csv} \\\\\n", f);
	macro_end(f);
	if (gp) {
		fprintf(gp,
			"# written by report-values: the weighted least-squares lines P = slope/R + icpt\nnb = %d\n",
			nb);
		gp_num(gp, "target", jnum(jkey(s->a, "target")));
		fclose(gp);
	}
	if (agp) {
		fprintf(agp, "na = %d\n", na);
		fclose(agp);
	}
	if (dat)
		fclose(dat);
	if (adat)
		fclose(adat);
	if (nb == 0) /* no points: no figure (figures.sh tests the file) */
		study_remove_data(s, "fail_bulk.dat");
	if (na == 0)
		study_remove_data(s, "fail_area.dat");

	/* the conclusion: slope against the target, intercept in standard errors, shrinkage */
	macro_begin(f, "BulkSentence");
	if (!nall)
		fputs("No bulk rows.", f);
	for (size_t m = 0; m < nm; m++) {
		struct json_object *e = study_at(models, m);
		double slope = jnum(jkey(e, "slope")), ratio = jnum(jkey(e, "slope_over_target"));
		if (!isfinite(slope))
			continue;
		fputs("The ", f);
		study_title(f, jstr(jkey(e, "model")));
		fputs(" model's slope is ", f);
		tex_pm(f, slope, jnum(jkey(e, "slope_err")), 3);
		fputs("~N/m", f);
		if (isfinite(ratio)) {
			fputs(" (", f);
			tex_num(f, ratio, 3);
			fputs(" times the target)", f);
		}
		fputs(" and its intercept ", f);
		tex_pm(f, jnum(jkey(e, "intercept")), jnum(jkey(e, "intercept_err")), 3);
		fputs("~N/m", f);
		const char *v = jstr(jkey(e, "intercept_verdict"));
		if (v && v[0]) {
			fputs(", ", f);
			tex_num(f, jnum(jkey(e, "intercept_z")), 2);
			fprintf(f, " standard errors from zero (%s)",
				!strcmp(v, "bulk")       ? "a bulk pressure the Laplace law does not have"
				: !strcmp(v, "marginal") ? "marginal"
							 : "consistent with none");
		}
		fprintf(f, "%s. ",
			json_object_get_int(jkey(e, "n")) == 2
				? "; from two radii only, so its errors are the weights' alone"
				: "");
	}
	int said_eq6 = 0;
	for (size_t m = 0; m < nm; m++) {
		struct json_object *e = study_at(models, m);
		double x = jnum(jkey(e, "eq6_laplace_ratio"));
		if (!isfinite(x))
			continue;
		fputs(said_eq6++ ? "; " : "The fluid's own (Eq.~(6)) interior pressure at the largest radius is ", f);
		tex_num(f, x, 3);
		fputs(" times the Laplace value with the ", f);
		study_title(f, jstr(jkey(e, "model")));
		fputs(" model", f);
	}
	if (said_eq6)
		fputs(". ", f);
	const char *most = jstr(jkey(b, "shrank_most")), *least = jstr(jkey(b, "shrank_least"));
	if (most && most[0] && least && least[0]) {
		double amin_lo = NAN, amin_hi = NAN;
		for (size_t m = 0; m < nm; m++) {
			const char *model = jstr(jkey(study_at(models, m), "model"));
			if (vv_study_is(model, most))
				amin_lo = jnum(jkey(study_at(models, m), "area_min"));
			if (vv_study_is(model, least))
				amin_hi = jnum(jkey(study_at(models, m), "area_min"));
		}
		fputs("The drops shrank most with the ", f);
		study_title(f, most);
		fputs(" model (smallest area ", f);
		tex_num(f, amin_lo, 3);
		fputs(" of the initial) and least with the ", f);
		study_title(f, least);
		fputs(" model (", f);
		tex_num(f, amin_hi, 3);
		fputs(").", f);
	}
	fail_list(f, s, jkey(b, "failed"), "$R$");
	macro_end(f);
}

/* ------------------------------------------------------------------ calibration */

static void calibration(FILE *f, struct study *s)
{
	macro_begin(f, "CalibrationRows");
	const struct data_text *t = &s->st.cal;
	for (size_t i = 0; s->st.have_cal && i < t->n; i++) {
		study_title(f, data_text_get_named(t, i, "model"));
		fputs(" & ", f);
		tex_num(f, data_text_num_named(t, i, "strength_lattice"), 3);
		fputs(" & ", f);
		tex_pm(f, data_text_num_named(t, i, "sigma_trial"), data_text_num_named(t, i, "sigma_trial_err"), 4);
		fputs(" & ", f);
		tex_num(f, data_text_num_named(t, i, "strength"), 4);
		fputs(" & ", f);
		tex_pm(f, data_text_num_named(t, i, "sigma"), data_text_num_named(t, i, "sigma_err"), 4);
		fputs(" \\\\\n", f);
	}
	if (!s->st.have_cal)
		fputs("\\multicolumn{5}{@{}l}{no study/calibration.csv} \\\\\n", f);
	macro_end(f);
	macro_begin(f, "CalibrationTarget");
	tex_pm(f, jnum(jkey(s->a, "target")), jnum(jkey(s->a, "target_err")), 4);
	macro_end(f);
}

/* ------------------------------------------------------------------ overall failures */

static void failures(FILE *f, struct study *s)
{
	struct json_object *fa = jkey(s->a, "failures"), *models = jkey(fa, "models");
	int64_t nf = json_object_get_int64(jkey(fa, "failed"));
	macro_begin(f, "FailSummary");
	fprintf(f, "Of the %zu runs of methods.csv, %lld failed", s->st.n, (long long)nf);
	fputs(nf ? ": " : ".", f);
	for (size_t m = 0; m < study_len(models); m++) {
		struct json_object *e = study_at(models, m), *causes = jkey(e, "causes");
		fputs(m ? "; " : "", f);
		study_title(f, jstr(jkey(e, "model")));
		fprintf(f, " %d (", json_object_get_int(jkey(e, "failed")));
		for (size_t k = 0; k < study_len(causes); k++) {
			const struct vv_study_run *r = study_row(s, jkey(study_at(causes, k), "row"));
			fputs(k ? ", " : "", f);
			fprintf(f, "%d in ", json_object_get_int(jkey(study_at(causes, k), "count")));
			tex_text(f, r ? r->experiment : "");
			fputs(" by ", f);
			study_cause(f, r ? r->cause : "");
		}
		fputs(")", f);
	}
	fputs(nf ? "." : "", f);
	macro_end(f);
}

/* ------------------------------------------------------------------ the sections */

void write_study(FILE *f, struct ctx *c)
{
	struct study s = { .c = c };
	struct mpf_error err = { 0 };
	char dir[PATHLEN + 16], p[PATHLEN + 32], ap[PATHLEN + 32];
	sfmt(dir, sizeof dir, "%s/study", c->out);
	sfmt(p, sizeof p, "%s/methods.csv", dir);
	sfmt(ap, sizeof ap, "%s/analysis.json", dir);
	int have = exists(p);
	int bad = have && vv_study_load(&s.st, dir, NULL, &err);
	if (bad)
		fprintf(stderr, "report-values: %s\n", err.msg);
	/* the analysis of these rows: vv study writes it (figures/figures.sh runs it) */
	char why[PATHLEN + 128] = "";
	if (have && !bad) {
		if (!exists(ap))
			sfmt(why, sizeof why, "%s is missing: run vv study %s", ap, dir);
		else if (data_json_read(ap, &s.a, &err))
			sfmt(why, sizeof why, "%s", err.msg);
		else if (json_object_get_int64(jkey(s.a, "runs")) != (int64_t)s.st.n)
			sfmt(why, sizeof why, "%s is not the analysis of these %zu rows: run vv study %s", ap, s.st.n,
			     dir);
		if (why[0])
			fprintf(stderr, "report-values: %s\n", why);
	}
	int ok = have && !bad && !why[0];
	fprintf(f, "\\newcommand\\HaveMethods{%d}\n", ok ? 1 : 0);
	macro_begin(f, "MethodsStatus");
	if (!have) {
		tex_text(f, p);
		fputs(" is missing", f);
	} else if (bad)
		tex_text(f, err.msg);
	else if (why[0])
		tex_text(f, why);
	else {
		fprintf(f, "%zu runs read from ", s.st.n);
		tex_text(f, p);
	}
	macro_end(f);
	fprintf(f, "\\newcommand\\StudySynthetic{%d}\n", ok && jbool(jkey(s.a, "synthetic")) == 1 ? 1 : 0);
	if (ok) {
		calibration(f, &s);
		failures(f, &s);
		bulk(f, &s);
		study_momentum(f, &s);
		study_timestep(f, &s);
		study_kernel(f, &s);
		study_resolution(f, &s);
		study_accuracy(f, &s);
	}
	json_object_put(s.a);
	if (have && !bad)
		vv_study_free(&s.st);
}
