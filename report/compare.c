/* SPDX-License-Identifier: GPL-3.0-or-later */
/* report-values, page one: the consistency gate, what each benchmark matches
   of the paper and what it does not, and the numbers of the error-bar paragraph. Every
   number is results.json's; a missing one prints as n/a. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "latex.h"
#include "values.h"

/* " (+12 % from the paper: matches within 10 %)" style verdict of one of results.json's
   paper_match entries (vv judge: ours against the paper's, within [band] match_rel) */
static void against(FILE *f, struct json_object *m)
{
	double off = jnum(jkey(m, "off"));
	int ok = jbool(jkey(m, "matches"));
	if (!isfinite(off) || ok < 0) {
		fputs(" (n/a)", f);
		return;
	}
	fprintf(f, " (%+.0f\\,\\%%: %s)", 100 * off,
		ok ? "\\textcolor{okgreen}{matches within 10\\,\\%}" : "\\textcolor{red}{does not match}");
}

/* "inside" / "outside" the reproduction band (vv judge), or nothing when sigma is missing */
static void band(FILE *f, const struct ctx *c, int b)
{
	int in = in_band(c, b);
	if (in >= 0)
		fprintf(f, ", %s the band", in ? "inside" : "outside");
}

/* What each of the paper's benchmarks gave against the paper, said once: on page one
   (an item each) and under its figure. */
void say_drop(FILE *f, const struct ctx *c)
{
	struct json_object *d = bench(c, B_DROP), *m = jkey(jkey(d, "paper_match"), "period");
	double sp = c->paper[B_DROP];
	fputs("period ", f);
	tex_pm(f, jnum(jkey(d, "period")), jnum(jkey(d, "period_err")), 4);
	fputs("~s (damping rate ", f);
	tex_num(f, jnum(jkey(d, "gamma")), 3);
	fputs("~1/s, fit over $t \\in [$", f);
	tex_num(f, jnum(jkey(d, "fit_t0")), 3);
	fputs(", ", f);
	tex_num(f, jnum(jkey(d, "fit_t1")), 3);
	fputs("$]$~s); the paper's $\\sigma = ", f);
	tex_in_math(f, "%g", sp);
	fputs("$ implies by Eq.~(12) a period $2\\pi\\sqrt{\\rho R^3 / (6 \\cdot ", f);
	tex_in_math(f, "%g", sp);
	fputs(")} = $ ", f);
	tex_num(f, jnum(jkey(m, "paper")), 3);
	fputs("~s for $\\rho = $ ", f);
	tex_num(f, jnum(jkey(d, "density")), 3);
	fputs("~kg/m$^2$ and $R = $ ", f);
	tex_num(f, jnum(jkey(d, "radius_equivalent")), 3);
	fputs("~m (ours)", f);
	against(f, m);
	fputs("; our $\\sigma = $ ", f);
	tex_pm(f, c->sigma[B_DROP], c->sigma_err[B_DROP], 4);
	fputs("~N/m", f);
	band(f, c, B_DROP);
}

void say_pressure(FILE *f, const struct ctx *c)
{
	struct json_object *p = bench(c, B_PRESS);
	fputs("the mechanical (virial) interior pressure, the measure of record, gives $\\sigma = $ ", f);
	tex_pm(f, c->sigma[B_PRESS], c->sigma_err[B_PRESS], 4);
	fputs("~N/m with intercept ", f);
	tex_pm(f, jnum(jkey(p, "intercept")), jnum(jkey(p, "intercept_err")), 3);
	fputs("~N/m", f);
	band(f, c, B_PRESS);
	double r = jnum(jkey(p, "sigma_over_paper"));
	if (isfinite(r))
		fprintf(f, " (%.2f times the paper's)", r);
	fputs("; the paper's Eq.~(6) pressure, shown beside it, gives $\\sigma = $ ", f);
	tex_pm(f, jnum(jkey(p, "sigma_eq6")), jnum(jkey(p, "sigma_eq6_err")), 4);
	fputs("~N/m with intercept ", f);
	tex_pm(f, jnum(jkey(p, "intercept_eq6")), jnum(jkey(p, "intercept_eq6_err")), 3);
	fputs("~N/m; the paper has $\\sigma = ", f);
	tex_in_math(f, "%g", c->paper[B_PRESS]);
	fputs("$~N/m through the origin. ", f);
	double q = jnum(jkey(p, "eq6_over_mech"));
	if (isfinite(q))
		fprintf(f, "Eq.~(6) reads %.2f times the mechanical slope: ", q);
	else
		fputs("Why Eq.~(6) reads high: ", f);
	fputs("in the disordered bulk of a relaxed drop the many-body force does not vanish, and Eq.~(6) omits "
	      "the tension it carries (reproduction study)",
	      f);
}

void say_rise(FILE *f, const struct ctx *c)
{
	struct json_object *r = bench(c, B_RISE), *pm = jkey(r, "paper_match");
	fputs("$h_1 - h_2 = $ ", f);
	tex_num(f, jnum(jkey(r, "h1_minus_h2")), 3);
	fputs("~m (spread ", f);
	tex_num(f, jnum(jkey(r, "h1_minus_h2_spread")), 2);
	fputs(") against the paper's ", f);
	tex_num(f, jnum(jkey(r, "paper_h1_minus_h2")), 3);
	fputs("~m", f);
	against(f, jkey(pm, "h1_minus_h2"));
	double rate = jnum(jkey(r, "h_rate_second_half"));
	if (jbool(jkey(check(c, "capillary_rise.equilibrium"), "pass")) == 0 && isfinite(rate)) {
		fputs(", but not settled: it still rose by ", f);
		tex_num(f, rate, 2);
		fputs("~m/s over the second half of the run, so this match depends on when the run stops", f);
	}
	fputs("; with the half-gap radii of complete wetting Eq.~(14) gives $\\sigma_\\mathrm{half\\,gaps} = $ ", f);
	tex_num(f, jnum(jkey(r, "sigma_half_gaps")), 3);
	fputs("~N/m (the paper's $\\sigma = ", f);
	tex_in_math(f, "%g", c->paper[B_RISE]);
	fputs("$ rests on $R_1 = ", f);
	tex_in_math(f, "%g", jnum(jkey(r, "paper_r1")));
	fputs("$, $R_2 = ", f);
	tex_in_math(f, "%g", jnum(jkey(r, "paper_r2")));
	fputs("$~m)", f);
	against(f, jkey(pm, "sigma_half_gaps"));
	fputs("; the fitted radii $R_1 = $ ", f);
	tex_num(f, jnum(jkey(r, "r1")), 3);
	fputs(", $R_2 = $ ", f);
	tex_num(f, jnum(jkey(r, "r2")), 3);
	fputs("~m give $\\sigma = $ ", f);
	tex_pm(f, c->sigma[B_RISE], c->sigma_err[B_RISE], 4);
	fputs("~N/m", f);
	band(f, c, B_RISE);
}

static void item(FILE *f, const struct ctx *c, const char *title, void (*say)(FILE *, const struct ctx *))
{
	fprintf(f, "\\item \\textbf{%s:} ", title);
	say(f, c);
	fputs(".\n", f);
}

static void film_item(FILE *f, const struct ctx *c)
{
	struct json_object *o = bench(c, B_FILM);
	double s = c->sigma[B_FILM], E = jnum(jkey(o, "surface_energy"));
	struct press_fit m, e;
	press_measures(c, &m, &e);
	fputs("\\item \\textbf{Flat film} (no paper value): surface stress "
	      "$\\int (p_{yy} - p_{xx})\\,dA / (2 L_x) = $ ",
	      f);
	tex_pm(f, s, c->sigma_err[B_FILM], 4);
	fputs("~N/m against the surface energy $(E_s + E_P)/(2 L_x) = $ ", f);
	double Ee = jnum(jkey(o, "sigma_energy_err"));
	if (isfinite(Ee))
		tex_pm(f, E, Ee, 4);
	else
		tex_num(f, E, 4);
	fputs("~N/m", f);
	if (isfinite(s) && isfinite(E) && E != 0)
		fprintf(f, " (stress / energy %.2f)", s / E);
	struct json_object *po = bench(c, B_PRESS);
	double pe = jnum(jkey(po, "sigma_energy")), pee = jnum(jkey(po, "sigma_energy_err"));
	if (isfinite(pe)) {
		fputs("; the drops' energy per length, $(E_s + E_P)/(2\\pi R)$ taken to $1/R = 0$, is ", f);
		tex_pm(f, pe, pee, 4);
		fputs("~N/m", f);
	}
	fputs(". A liquid's surface has stress equal to energy. Here the energy route agrees across geometries "
	      "while the stress depends on how many particles each face froze with "
	      "(Fig.~\\ref{fig:film-history}): the stress-route $\\sigma$s are not one material constant",
	      f);
	if (isfinite(s) && isfinite(m.sigma) && s > 0)
		fprintf(f, "; the capillary pressure's mechanical $\\sigma$ is %.2f times the film stress",
			m.sigma / s);
	fputs(".\n", f);
}

/* The gate's consistency part as results.json gives it; the ratio recomputed from the
   sigmas only to show it when results.json has no verdict. */
static void consistency(FILE *f, const struct ctx *c)
{
	struct json_object *g = jpath(c->res, "gate.consistency");
	const char *list = jstr(jkey(g, "benchmarks"));
	int pass = jbool(jkey(g, "pass")), enf = jbool(jkey(g, "enforced"));
	double ratio = jnum(jkey(g, "ratio")), limit = jnum(jkey(g, "limit"));
	const char *src = "results.json";
	if (!isfinite(ratio)) {
		double lo = INFINITY, hi = -INFINITY;
		int n = 0, all = 1;
		for (int b = 0; b < NBENCH; b++)
			if (listed(list, BENCH[b])) {
				all &= isfinite(c->sigma[b]);
				lo = fmin(lo, c->sigma[b]);
				hi = fmax(hi, c->sigma[b]);
				n++;
			}
		ratio = all && n > 1 && lo > 0 ? hi / lo : NAN;
		src = g ? "results.json gives none; computed here from the sigmas"
			: "results.json has no consistency verdict; computed here from the sigmas";
	}
	int measured = jbool(jkey(g, "measured"));
	if (measured == 0)
		src = "not measured in this subset";
	macro_text(f, "ConsistState", measured == 0 ? "none" : state(pass));
	macro_text(f, "ConsistVerdict",
		   measured == 0 ? "NOT MEASURED in this subset"
		   : pass == 1   ? "PASS"
		   : pass == 0   ? "FAIL"
				 : "NO VERDICT");
	macro_text(f, "ConsistEnforced", enf == 1 ? "enforced" : enf == 0 ? "not enforced" : "enforcement not stated");
	macro_num(f, "ConsistRatio", ratio, 3);
	macro_num(f, "ConsistLimit", limit, 3);
	macro_text(f, "ConsistSource", src);
	macro_begin(f, "ConsistBenchmarks");
	int k = 0;
	for (int b = 0; b < NBENCH; b++)
		if (listed(list, BENCH[b])) {
			fputs(k++ ? ", " : "", f);
			tex_text(f, BENCH[b]);
		}
	macro_end(f);
	macro_begin(f, "ConsistFailures");
	struct json_object *a = jkey(g, "failures");
	size_t n = a && json_object_is_type(a, json_type_array) ? json_object_array_length(a) : 0;
	for (size_t i = 0; i < n; i++) {
		fputs(i ? "; " : " Missing: ", f);
		tex_json(f, json_object_array_get_idx(a, i));
	}
	double wf = jnum(jkey(g, "ratio_with_film_stress"));
	if (isfinite(wf)) {
		fputs(" With the film's surface stress beside them (a stress, not the surface energy): ", f);
		tex_num(f, wf, 3);
		fputs(".", f);
	}
	const char *subs = jstr(jkey(g, "subsets"));
	if (subs && *subs) {
		fputs(" Measured faithfully in the subsets: ", f);
		tex_text(f, subs);
		fputs(".", f);
	}
	macro_end(f);
	/* the energy route of film and drops: one material constant, a two-sample test */
	struct json_object *e = jpath(c->res, "gate.consistency_energy");
	int epass = jbool(jkey(e, "pass")), emeas = jbool(jkey(e, "measured")), eenf = jbool(jkey(e, "enforced"));
	macro_text(f, "EnergyState", emeas == 1 ? state(epass) : "none");
	macro_text(f, "EnergyVerdict", emeas != 1 ? "NOT MEASURED" : epass == 1 ? "PASS" : "FAIL");
	macro_text(f, "EnergyEnforced", eenf == 1 ? "enforced" : eenf == 0 ? "not enforced" : "enforcement not stated");
	macro_begin(f, "EnergyNote");
	const char *note = jstr(jkey(e, "note"));
	if (note && *note)
		tex_text(f, note);
	else
		fputs("results.json gives no energy-route test.", f);
	macro_end(f);
	/* the energy routes against the potential's own surface energy */
	struct json_object *t = jpath(c->res, "gate.theory"), *th = jkey(c->res, "theory");
	int tpass = jbool(jkey(t, "pass")), tmeas = jbool(jkey(t, "measured")), tenf = jbool(jkey(t, "enforced"));
	macro_text(f, "TheoryState", tmeas == 1 ? state(tpass) : "none");
	macro_text(f, "TheoryVerdict", tmeas != 1 ? "NOT MEASURED" : tpass == 1 ? "PASS" : "FAIL");
	macro_text(f, "TheoryEnforced", tenf == 1 ? "enforced" : tenf == 0 ? "not enforced" : "enforcement not stated");
	macro_begin(f, "TheoryNote");
	double te = jnum(jkey(th, "energy")), ts = jnum(jkey(th, "stress"));
	if (isfinite(te)) {
		fputs("its reconstructed flat face ", f);
		tex_pm(f, te, jnum(jkey(th, "energy_se")), 5);
		fputs(" (surface energy; surface stress ", f);
		tex_pm(f, ts, jnum(jkey(th, "stress_se")), 4);
		fprintf(f, ", %.0f starts). ", jnum(jkey(th, "starts")));
	}
	const char *tn = jstr(jkey(t, "note"));
	if (tn && *tn)
		tex_text(f, tn);
	else if (!isfinite(te))
		fputs("results.json gives no theory reference.", f);
	macro_end(f);
}

/* " & " and a number: a cell of a table row */
static void cell(FILE *f, double v, int digits)
{
	fputs(" & ", f);
	tex_num(f, v, digits);
}

/* The errors of record against the scatter between independent sets of realisations
   (make study-error-bars, vv coverage: OUT/study/error_bars/coverage.csv): a table and
   the pooled verdict, or "not yet run". */
static void coverage(FILE *f, const struct ctx *c)
{
	char p[PATHLEN + 64];
	sfmt(p, sizeof p, "%s/study/error_bars/coverage.csv", c->out);
	struct data_text t = { 0 };
	struct mpf_error e = { 0 };
	int have = exists(p) && !data_text_read(p, &t, &e);
	int ce = data_text_col(&t, "estimate"), cm = data_text_col(&t, "mean"),
	    cs = data_text_col(&t, "sd_between_sets"), cr = data_text_col(&t, "rms_reported_error"),
	    cq = data_text_col(&t, "ratio"), cg = data_text_col(&t, "sets"), cl = data_text_col(&t, "limit"),
	    c5 = data_text_col(&t, "ratio_p5_if_right"), c95 = data_text_col(&t, "ratio_p95_if_right");
	have = have && ce >= 0 && cq >= 0 && t.n;
	/* the pooled row (t.n if none) and its verdict */
	size_t pooled = 0;
	while (have && pooled < t.n && strcmp(data_text_get(&t, pooled, ce), "pooled"))
		pooled++;
	double q = data_text_num(&t, pooled, cq), lim = data_text_num(&t, pooled, cl);
	int pass = q <= lim && q >= 1 / lim;
	macro_begin(f, "ErrBarCoverage");
	if (!have) {
		fputs("Not yet run (\\texttt{make -j2 study-error-bars}", f);
		if (exists(p)) {
			fputs(": ", f);
			tex_text(f, e.msg[0] ? e.msg : "coverage.csv has no rows or no columns estimate and ratio");
		}
		fputs(").", f);
	} else {
		fputs("\\par\\begin{tabular}{@{}lrrrrr@{}}\\toprule estimate & mean & sd between sets & rms error reported & "
		      "ratio & right errors: 90\\,\\% \\\\\\midrule\n",
		      f);
		for (size_t i = 0; i < t.n; i++) {
			if (i == pooled)
				continue;
			fputs("\\texttt{", f);
			tex_text(f, data_text_get(&t, i, ce));
			fputs("}", f);
			cell(f, data_text_num(&t, i, cm), 4);
			cell(f, data_text_num(&t, i, cs), 2);
			cell(f, data_text_num(&t, i, cr), 2);
			cell(f, data_text_num(&t, i, cq), 2);
			cell(f, data_text_num(&t, i, c5), 2);
			fputs("--", f);
			tex_num(f, data_text_num(&t, i, c95), 2);
			fputs(" \\\\\n", f);
		}
		fputs("\\bottomrule\\end{tabular}\\par ", f);
		if (pooled < t.n) {
			fputs("Pooled over the estimates, from ", f);
			tex_text(f, data_text_get(&t, pooled, cg));
			fputs(" sets, the sets scatter ", f);
			tex_num(f, q, 2);
			fputs(" times the errors they report (right errors of this design give ", f);
			tex_num(f, data_text_num(&t, pooled, c5), 2);
			fputs(" to ", f);
			tex_num(f, data_text_num(&t, pooled, c95), 2);
			fputs(" in 90\\,\\% of cases; limit: a factor ", f);
			tex_num(f, lim, 2);
			fprintf(f, " either way): %s.", pass ? "\\textcolor{okgreen}{pass}" : "\\textcolor{red}{fail}");
		}
		/* the estimates whose ratio alone lies outside the range right errors give */
		for (int side = 0; side < 2; side++) {
			fputs(side ? " Above the 95th percentile (errors too small): "
				   : " Below the 5th percentile (errors larger than the scatter): ",
			      f);
			int n = 0;
			for (size_t i = 0; i < t.n; i++) {
				double qi = data_text_num(&t, i, cq), lo = data_text_num(&t, i, c5),
				       hi = data_text_num(&t, i, c95);
				if (i == pooled || !(side ? qi > hi : qi < lo))
					continue;
				fputs(n++ ? ", " : "", f);
				fputs("\\texttt{", f);
				tex_text(f, data_text_get(&t, i, ce));
				fputs("} (", f);
				tex_num(f, qi, 2);
				fputs(")", f);
			}
			fputs(n ? "." : "none.", f);
		}
	}
	macro_end(f);
	/* page one: the pooled verdict in a line */
	macro_begin(f, "ErrBarCoverageShort");
	if (!have || pooled >= t.n)
		fputs("not yet run (\\texttt{make -j2 study-error-bars}).", f);
	else {
		fputs("the sets scatter ", f);
		tex_num(f, q, 2);
		fputs(" times the errors they report (limit: a factor ", f);
		tex_num(f, lim, 2);
		fprintf(f, " either way), %s.",
			pass    ? "\\textcolor{okgreen}{pass}"
			: q < 1 ? "\\textcolor{red}{fail}: errors larger than the scatter"
				: "\\textcolor{red}{fail}: errors smaller than the scatter");
	}
	macro_end(f);
	data_text_free(&t);
}

/* The pooled check of the error bars (verify/vv.c, all.error_bars) and its inputs. */
static void error_bars(FILE *f, const struct ctx *c)
{
	/* the key has a dot: jkey, not jpath */
	struct json_object *ck = check(c, "all.error_bars"), *eb = jkey(c->res, "error_bars");
	macro_num(f, "ErrBarValue", jnum(jkey(ck, "value")), 3);
	macro_num(f, "ErrBarLimit", jnum(jkey(ck, "limit")), 3);
	macro_text(f, "ErrBarState", state(jbool(jkey(ck, "pass"))));
	macro_num(f, "ErrBarRatio", jnum(jkey(eb, "ratio")), 3);
	double dof = jnum(jkey(eb, "dof"));
	fprintf(f, "\\newcommand\\ErrBarDof{%d}\n", isfinite(dof) ? (int)dof : 0);
	macro_num(f, "ErrBarNoise", jnum(jkey(eb, "noise")), 2);
	coverage(f, c);
}

void write_compare(FILE *f, struct ctx *c)
{
	macro_begin(f, "PaperComparison");
	if (!c->res) {
		fputs("n/a (", f);
		tex_text(f, c->res_status);
		fputs(").", f);
	} else {
		fputs("\\begin{itemize}\\setlength\\itemsep{0pt}\n", f);
		item(f, c, "Droplet oscillation", say_drop);
		item(f, c, "Capillary pressure", say_pressure);
		item(f, c, "Capillary rise", say_rise);
		film_item(f, c);
		fputs("\\end{itemize}", f);
	}
	macro_end(f);
	consistency(f, c);
	error_bars(f, c);
}
