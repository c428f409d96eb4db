/* SPDX-License-Identifier: GPL-3.0-or-later */
/* study.tex, the report's "Reproducing the paper" section: the reproduction study's
   table and its conclusions, typeset from OUT/study/adoption.csv (study.csv with the
   adoption rule's verdicts, `vv adopt`; verify/vv_adopt.c) and, beside it, the
   experiments of hypotheses 6 and 5 when they have run (amplitude/amplitude.csv,
   settling/settling.csv). Every number is read from those files: the table's cells as
   they are written, the conclusions' to three digits, "n/a" for a row not run. */
#include <math.h>
#include <string.h>

#include "values.h"

/* the last row of variant v, -1 if none */
static long row_of(const struct data_text *t, const char *v)
{
	int c = data_text_col(t, "variant");
	long r = -1;
	for (size_t i = 0; i < t->n; i++)
		if (!strcmp(data_text_get(t, i, c), v))
			r = (long)i;
	return r;
}

/* the cell of variant v in column col to three digits, "n/a" when v was not run */
static const char *g(const struct data_text *t, const char *v, const char *col, char *buf, size_t cap)
{
	long r = row_of(t, v);
	if (r < 0)
		return "n/a";
	snprintf(buf, cap, "%.3g", data_text_num_named(t, (size_t)r, col));
	return buf;
}

/* whether variant v ran: "not run", "fails" or "runs" */
static const char *ran(const struct data_text *t, const char *v)
{
	long r = row_of(t, v);
	return r < 0 ? "not run" : strcmp(data_text_get_named(t, (size_t)r, "state"), "fails") ? "runs" : "fails";
}

/* The table: a row per variant, its cells as study.csv has them, the budget verdict of vv adopt. */
static void table(FILE *f, const struct data_text *t)
{
	fputs("\\begin{table}[H]\\centering\\footnotesize\n"
	      "\\caption{Reproduction study: each row a reading or [choice] of docs/model.md (settings in\n"
	      "\\texttt{out/study/study.csv}). Film: flat periodic (10) film, 5 time units; drop: the\n"
	      "$R=0.1$ drop at rest, 4 time units; values averaged over the last 1.0. ``budget ok'':\n"
	      "E$_\\mathrm{mech}$ + dissipated never rose by more than 1\\% of E$_\\mathrm{mech}(0)$ in\n"
	      "either run; dmin in $l_0$ (film/drop); rise: largest rise over E$_\\mathrm{mech}(0)$\n"
	      "(film/drop). The paper's sigma: 0.037 to 0.044.}\n"
	      "\\begin{tabular}{lrrrrrlll}\\toprule\n"
	      "variant & \\multicolumn{2}{c}{film} & \\multicolumn{3}{c}{drop $P R$} & budget & dmin & rise\\\\\n"
	      " & energy & stress & Eq.~(6) & virial & layer & ok & & \\\\\\midrule\n",
	      f);
	static const char *const cols[] = { "film_energy",      "film_stress",     "drop_p_int_R", "drop_p_mech_R",
					    "drop_p_layer_R",   "budget_ok",       "film_dmin",    "drop_dmin",
					    "film_energy_rise", "drop_energy_rise" };
	int c[10], cv = data_text_col(t, "variant"), cs = data_text_col(t, "state");
	for (int k = 0; k < 10; k++)
		c[k] = data_text_col(t, cols[k]);
	for (size_t r = 0; r < t->n; r++) {
		for (const char *p = data_text_get(t, r, cv); *p; p++) /* its underscores escaped */
			if (*p == '_')
				fputs("\\_", f);
			else
				fputc(*p, f);
		if (!strcmp(data_text_get(t, r, cs), "fails"))
			fputs(" (run failed)", f);
		for (int k = 0; k < 6; k++)
			fprintf(f, " & %s", data_text_get(t, r, c[k]));
		fprintf(f, " & %s/%s & %s/%s \\\\\n", data_text_get(t, r, c[6]), data_text_get(t, r, c[7]),
			data_text_get(t, r, c[8]), data_text_get(t, r, c[9]));
	}
	fputs("\\bottomrule\\end{tabular}\\end{table}\n", f);
}

/* The conclusions, citing rows. */
static void conclusions(FILE *f, const struct data_text *t)
{
	char b[12][32];
#define G(k, v, col) g(t, v, col, b[k], sizeof b[k])
	fputs("\\paragraph{Conclusions.}\n", f);
	fprintf(f,
		"(1) Surface stress is not surface energy: the relaxed film of the default reading has a surface "
		"energy of %s but a surface stress of %s per unit length (row default). ",
		G(0, "default", "film_energy"), G(1, "default", "film_stress"));
	long d = row_of(t, "default");
	char pct[32] = "n/a";
	if (d >= 0)
		snprintf(pct, sizeof pct, "%.0f", data_text_num_named(t, (size_t)d, "virial_vs_film_pct"));
	fprintf(f,
		"(2) The paper's capillary measure, the interior mean of the Eq.~(6) pressure, overstates the "
		"mechanical pressure of a relaxed drop: at $R=0.1$, $P R$ is %s from Eq.~(6) but %s from the virial. In "
		"the disordered bulk of a relaxed drop the many-body force does not vanish (the wide $W_s$ kernel sees a "
		"density deficit where the short $W$ kernel sees compression), so Eq.~(6) omits a tension carried by "
		"$P_s$; the mechanical value agrees with the film stress to within %s\\%%. ",
		G(0, "default", "drop_p_int_R"), G(1, "default", "drop_p_mech_R"), pct);
	fprintf(f,
		"(3) The energy created by the explicit strain term (budget rise %s and %s of $E_\\mathrm{mech}(0)$, "
		"film and drop) falls to %s and %s at $\\Delta t/4$ (row dt\\_quarter) and vanishes with the "
		"full-implicit step (row full\\_implicit: %s and %s), which leaves the sigma measures where they were "
		"(film stress %s, drop %s and %s): the time integrator fixes the energy claim but not sigma. ",
		G(0, "default", "film_energy_rise"), G(1, "default", "drop_energy_rise"),
		G(2, "dt_quarter", "film_energy_rise"), G(3, "dt_quarter", "drop_energy_rise"),
		G(4, "full_implicit", "film_energy_rise"), G(5, "full_implicit", "drop_energy_rise"),
		G(6, "full_implicit", "film_stress"), G(7, "full_implicit", "drop_p_int_R"),
		G(8, "full_implicit", "drop_p_mech_R"));
	fprintf(f,
		"(4) The literal normalisation $w=W/N_0$ scales the reported Eq.~(6) pressure by $N_0/M_0=0.414$ "
		"(drop %s against a virial %s) and multiplies the energy creation (rise %s). ",
		G(0, "literal_N0", "drop_p_int_R"), G(1, "literal_N0", "drop_p_mech_R"),
		G(2, "literal_N0", "film_energy_rise"));
	fprintf(f,
		"(5) Reading S clusters under the symplectic step (dmin %s and %s $l_0$) and, full-implicit, does "
		"not cluster (%s, %s) but its drops cannot settle: the compression relaxes on $\\lambda/\\kappa = 100$ "
		"time units, so their Eq.~(6) pressure (%s) is mostly bulk-viscous. ",
		G(0, "reading_S", "film_dmin"), G(1, "reading_S", "drop_dmin"), G(2, "reading_S_full", "film_dmin"),
		G(3, "reading_S_full", "drop_dmin"), G(4, "reading_S_full", "drop_p_int_R"));
	fprintf(f,
		"(6) A disordered start (row jitter) changes nothing (%s, %s, %s); the self term scales every "
		"measure by about $(9.68/10.68)^2$ (film stress %s). ",
		G(0, "jitter", "film_stress"), G(1, "jitter", "drop_p_int_R"), G(2, "jitter", "drop_p_mech_R"),
		G(3, "self_term", "film_stress"));
	fprintf(f,
		"(7) Where it breaks: at $\\Delta t = 0.002$ the default %s but creates %s and %s times "
		"$E_\\mathrm{mech}(0)$ and its film stress falls to %s; at $\\Delta t = 0.004$ it %s, and so does the "
		"full-implicit step (%s: the indefinite Newton system defeats CR); $r_{es} = 0.012 < r_e$ %s (the "
		"surface model's explicit limit falls below $\\Delta t$), as the paper warns; a wider $r_{es} = 0.045$ "
		"%s (film stress %s, drop virial %s). ",
		ran(t, "dt_double"), G(0, "dt_double", "film_energy_rise"), G(1, "dt_double", "drop_energy_rise"),
		G(2, "dt_double", "film_stress"), ran(t, "dt_x4"), ran(t, "full_implicit_dt_x4"),
		ran(t, "res_below_re"), ran(t, "res_wide"), G(3, "res_wide", "film_stress"),
		G(4, "res_wide", "drop_p_mech_R"));
#undef G
	fputs("No reading or convention tested brings the mechanically consistent measures (film stress, drop "
	      "virial) into the paper's 0.037--0.044: they stay near 0.1, two to three times the paper's values.\n",
	      f);
}

/* Hypothesis 6: sigma against the strain rate, one realisation each. */
static void amplitude(FILE *f, const char *path)
{
	struct data_text t;
	struct mpf_error err = { 0 };
	if (!exists(path) || said(data_text_read(path, &t, &err), &err))
		return;
	int cr = data_text_col(&t, "strain_rate"), cs = data_text_col(&t, "sigma"), cp = data_text_col(&t, "period");
	int n = 0;
	for (size_t r = 0; r < t.n; r++) {
		if (!*data_text_get(&t, r, cs))
			continue;
		fprintf(f, "%s%.3g at strain rate %s (period %.3g)",
			n++ ? ", " : "\\par (8) Amplitude (hypothesis 6): the oscillation gives sigma ",
			data_text_num(&t, r, cs), data_text_get(&t, r, cr), data_text_num(&t, r, cp));
	}
	if (n)
		fputs(", one realisation each, fit over $[3, 6]$: no trend beyond the realisation spread, so small "
		      "amplitude does not bring the period towards the 2.0 that the paper's 0.044 implies.\n",
		      f);
	data_text_free(&t);
}

/* the cell of column col in the row of window w and measure m, NaN if none */
static double settled(const struct data_text *t, const char *w, const char *m, const char *col)
{
	int cw = data_text_col(t, "window_end"), cm = data_text_col(t, "measure");
	double v = NAN;
	for (size_t r = 0; r < t->n; r++)
		if (!strcmp(data_text_get(t, r, cw), w) && !strcmp(data_text_get(t, r, cm), m))
			v = data_text_num_named(t, r, col);
	return v;
}

/* Hypothesis 5: the capillary-pressure sigma against the averaging window. */
static void settling(FILE *f, const char *path)
{
	struct data_text t;
	struct mpf_error err = { 0 };
	if (!exists(path) || said(data_text_read(path, &t, &err), &err))
		return;
	int cw = data_text_col(&t, "window_end");
	for (size_t r = 0; r < t.n; r++) {
		const char *w = data_text_get(&t, r, cw);
		size_t q = 0;
		while (q < r && strcmp(data_text_get(&t, q, cw), w))
			q++;
		if (q < r)
			continue; /* each window once, in the order of the file */
		long end = (long)data_text_num(&t, r, cw);
		fprintf(f, "%s$[%ld, %ld]$: %.3g, intercept %.3g (Eq.~(6)); %.3g, intercept %.3g (virial)",
			r ? "; "
			  : "\\par (9) Settling (hypothesis 5): the capillary-pressure sigma of the full run against "
			    "the averaging window (unweighted line over all radii and realisations): ",
			end - 1, end, settled(&t, w, "Eq6", "sigma"), settled(&t, w, "Eq6", "intercept"),
			settled(&t, w, "virial", "sigma"), settled(&t, w, "virial", "intercept"));
	}
	if (t.n)
		fputs(".\n", f);
	data_text_free(&t);
}

int write_reproduction(FILE *f, const char *adoption)
{
	struct data_text t;
	struct mpf_error err = { 0 };
	if (data_text_read(adoption, &t, &err)) {
		fprintf(stderr, "report-values: %s\n", err.msg);
		return 1;
	}
	table(f, &t);
	conclusions(f, &t);
	data_text_free(&t);
	/* the experiments beside adoption.csv, in its folder */
	char dir[PATHLEN], path[PATHLEN + 32];
	const char *slash = strrchr(adoption, '/');
	if (slash)
		sfmt(dir, sizeof dir, "%.*s", (int)(slash - adoption), adoption);
	else
		sfmt(dir, sizeof dir, ".");
	sfmt(path, sizeof path, "%s/amplitude/amplitude.csv", dir);
	amplitude(f, path);
	sfmt(path, sizeof path, "%s/settling/settling.csv", dir);
	settling(f, path);
	return 0;
}
