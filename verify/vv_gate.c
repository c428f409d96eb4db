/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The gate of `make verify` (reference/gate.ini): a regression part, enforced, that
   holds every gate line at its recorded value and reports the lines a redraw of the
   realisations moves by more than max_rel; two consistency parts (the paper's three
   benchmarks where the subset measures them faithfully, and the energy route of film
   and drops); and a reproduction part, reported, that compares the three sigmas with
   the paper's band (reference/paper.ini). */
#include <gsl/gsl_cdf.h>
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

#include "vv.h"

static void __attribute__((format(printf, 2, 3))) add_failure(struct vv_gate *g, const char *fmt, ...)
{
	if (g->nfail == 64)
		return;
	va_list ap;
	va_start(ap, fmt);
	vsnprintf(g->failures[g->nfail++], sizeof g->failures[0], fmt, ap);
	va_end(ap);
}

/* "v tol", "pass" or "fail": value within tol of v (NaN matches a recorded nan), passing,
   or still failing. "fail" is recorded for a failing check whose value counts
   realisations, radii or runs (vv_check.count): such a value moves by whole
   realisations when chaos redraws them (the CI rise's equilibrium count went from 3 of 3
   to 2 of 3 under a harmless rebuild), so a tolerance on it says no more than its verdict
   does. The line can still fail: when every realisation passes the check. */
static void regress(struct vv_gate *g, const char *sec, const struct vv_table *gate, const char *name, double value,
		    int pass)
{
	const char *e = vv_table_get(gate, sec, name);
	if (!e) {
		add_failure(g, "%s: not recorded", name);
		return;
	}
	if (strcmp(e, "pass") == 0) {
		if (!pass)
			add_failure(g, "%s = %.6g fails its check (recorded passing)", name, value);
		return;
	}
	if (strncmp(e, "fail", 4) == 0 && (!e[4] || e[4] == ' ' || e[4] == '\t')) { /* a comment may follow */
		if (pass)
			add_failure(g, "%s = %.6g passes its check (recorded failing): record it afresh", name, value);
		return;
	}
	double v, tol;
	if (sscanf(e, "%lf %lf", &v, &tol) != 2) {
		add_failure(g, "%s: expected value '%s' is not 'pass', 'fail' or 'value tolerance'", name, e);
		return;
	}
	if (isnan(v) ? !isnan(value) : !(fabs(value - v) <= tol))
		add_failure(g, "%s = %.6g outside the recorded %.6g +- %.3g", name, value, v, tol);
}

/* The two-sided critical value of a difference of two estimates at level alpha:
   Student's t with nu degrees of freedom (the normal quantile for nu = INFINITY).
   alpha = 0.0027 is the normal distribution's three standard errors. */
double vv_gate_k(double alpha, double nu)
{
	if (!(alpha > 0 && alpha < 1) || !(nu > 0))
		return NAN;
	return isfinite(nu) ? gsl_cdf_tdist_Qinv(alpha / 2, nu) : gsl_cdf_ugaussian_Qinv(alpha / 2);
}

/* Welch-Satterthwaite: the degrees of freedom of se_a^2 + se_b^2 (INFINITY for either
   infinite contributes nothing) */
double vv_gate_welch(double se_a, double nu_a, double se_b, double nu_b)
{
	double a = se_a * se_a, b = se_b * se_b;
	if (!(nu_a > 0) || !(nu_b > 0) || !isfinite(a) || !isfinite(b))
		return NAN;
	double den = (isfinite(nu_a) ? a * a / nu_a : 0) + (isfinite(nu_b) ? b * b / nu_b : 0);
	return den > 0 ? (a + b) * (a + b) / den : INFINITY;
}

int vv_in_band(const struct vv_table *paper, double sigma)
{
	return isfinite(sigma) && sigma >= vv_table_num(paper, "band", "sigma_min") &&
	       sigma <= vv_table_num(paper, "band", "sigma_max");
}

/* Two independent draws a and b of one quantity (a run and its record, or two
   estimates of one constant): they may differ by tol = k sqrt(se_a^2 + se_b^2), k the
   quantile at alpha for the Welch degrees of freedom nu of the two. */
static double two_draws_tol(double alpha, double se_a, double nu_a, double se_b, double nu_b, double *nu, double *k)
{
	*nu = vv_gate_welch(se_a, nu_a, se_b, nu_b);
	*k = vv_gate_k(alpha, *nu);
	return *k * sqrt(se_a * se_a + se_b * se_b);
}

static double parse_dof(const char *w)
{
	if (!strcmp(w, "inf"))
		return INFINITY;
	char *end;
	double v = strtod(w, &end);
	return *end || end == w ? NAN : v;
}

/* An estimate line "value se nu role": the recorded value, its redraw standard error
   and degrees of freedom, and whether it gates ("gate") or is reported ("report").
   The new run is a second draw: tol = k(nu) sqrt(se_rec^2 + se_new^2), nu by
   Welch-Satterthwaite from both. */
static void regress_estimate(struct vv_gate *g, const char *sec, const struct vv_table *gate, const char *name,
			     double value, double se_new, double nu_new, double alpha)
{
	const char *e = vv_table_get(gate, sec, name);
	if (!e) {
		add_failure(g, "%s: not recorded", name);
		return;
	}
	double v, se;
	char dof[32], role[16];
	if (sscanf(e, "%lf %lf %31s %15s", &v, &se, dof, role) != 4 ||
	    (strcmp(role, "gate") && strcmp(role, "report"))) {
		add_failure(g, "%s: expected value '%s' is not 'value se dof gate|report' (record it afresh)", name, e);
		return;
	}
	if (g->nlines == VV_MAX_LINES)
		return;
	struct vv_line *l = &g->lines[g->nlines++];
	snprintf(l->name, sizeof l->name, "%s", name);
	l->gate = strcmp(role, "gate") == 0;
	l->value = value;
	l->recorded = v;
	l->se_rec = se;
	l->se_new = se_new;
	l->tol = two_draws_tol(alpha, se, parse_dof(dof), se_new, nu_new, &l->nu, &l->k);
	l->diff = value - v;
	l->pass = fabs(l->diff) <= l->tol;
	if (l->gate && !l->pass)
		add_failure(g, "%s = %.6g outside the recorded %.6g +- %.3g (k = %.2f, nu = %.3g)", name, value, v,
			    l->tol, l->k, l->nu);
}

/* the redraw error of a benchmark's sigma, or of the estimate KEY (sigma_energy) */
static void redraw_of(const struct vv_bench *b, const char *key, double *se, double *nu)
{
	char k[48];
	*se = NAN;
	*nu = NAN;
	if (!strcmp(key, "sigma")) {
		*se = b->redraw_se;
		*nu = b->redraw_dof;
	} else {
		snprintf(k, sizeof k, "%s_redraw_se", key);
		const struct vv_item *a = vv_get(b, k);
		snprintf(k, sizeof k, "%s_redraw_dof", key);
		const struct vv_item *d = vv_get(b, k);
		*se = a ? a->v : NAN;
		*nu = d ? d->v : NAN;
	}
	if (!(*se > 0)) {
		/* a method that gives no redraw error: its error of record, the scatter's dof */
		char ek[48];
		snprintf(ek, sizeof ek, "%s_err", key);
		const struct vv_item *e = vv_get(b, ek);
		*se = !strcmp(key, "sigma") ? b->sigma_err : e ? e->v : NAN;
		*nu = b->nk > 1 ? b->nk - 1 : NAN;
	}
	if (!(*nu > 0) && b->nk > 1)
		*nu = b->nk - 1;
}

static const struct vv_bench *bench_named(const struct vv_bench *b, int nb, const char *name)
{
	for (int i = 0; i < nb; i++)
		if (strcmp(b[i].name, name) == 0)
			return &b[i];
	return NULL;
}

int vv_gate_apply(const struct vv_table *gate, const struct vv_table *paper, const char *subset,
		  const struct vv_bench *b, int nb, const struct vv_checks *ck, struct vv_gate *g,
		  struct mpf_error *err)
{
	memset(g, 0, sizeof *g);
	char sec[32], name[128];
	snprintf(sec, sizeof sec, "expected.%s", subset);
	double alpha = vv_table_num(gate, "regression", "alpha");
	if (!(alpha > 0 && alpha < 1))
		return mpf_fail(err, MPF_EINPUT, "gate: need [regression] alpha in (0, 1) in gate.ini");
	for (int i = 0; i < nb; i++) {
		double se, nu;
		snprintf(name, sizeof name, "%s.sigma", b[i].name);
		redraw_of(&b[i], "sigma", &se, &nu);
		regress_estimate(g, sec, gate, name, b[i].sigma, se, nu, alpha);
		/* the energy route, where a benchmark has one (film, capillary pressure) */
		const struct vv_item *sen = vv_get(&b[i], "sigma_energy");
		if (sen) {
			snprintf(name, sizeof name, "%s.sigma_energy", b[i].name);
			redraw_of(&b[i], "sigma_energy", &se, &nu);
			regress_estimate(g, sec, gate, name, sen->v, se, nu, alpha);
		}
	}
	/* A pooled check (all.*) was recorded over every benchmark of the section: compare it
	   only when each benchmark with a recorded sigma was judged in this run, so that
	   `make verify-<case>` is not failed by a pool of one case. */
	int whole = 1;
	for (int e = 0; e < gate->n; e++) {
		size_t l = strlen(gate->key[e]);
		if (strcmp(gate->sec[e], sec) || l < 7 || strcmp(gate->key[e] + l - 6, ".sigma"))
			continue;
		int seen = 0;
		for (int i = 0; i < nb; i++)
			seen |= strlen(b[i].name) == l - 6 && strncmp(gate->key[e], b[i].name, l - 6) == 0;
		whole &= seen;
	}
	for (size_t i = 0; i < ck->n; i++)
		if (whole || strncmp(ck->c[i].name, "all.", 4) != 0)
			regress(g, sec, gate, ck->c[i].name, ck->c[i].value, ck->c[i].pass);
	/* a recorded value of a judged benchmark that nothing produced any more */
	for (int e = 0; e < gate->n; e++) {
		if (strcmp(gate->sec[e], sec))
			continue;
		int judged = 0, found = 0;
		for (int i = 0; i < nb; i++) {
			size_t n = strlen(b[i].name);
			judged |= strncmp(gate->key[e], b[i].name, n) == 0 && gate->key[e][n] == '.';
			snprintf(name, sizeof name, "%s.sigma", b[i].name);
			found |= strcmp(gate->key[e], name) == 0;
			snprintf(name, sizeof name, "%s.sigma_energy", b[i].name);
			found |= strcmp(gate->key[e], name) == 0 && vv_get(&b[i], "sigma_energy");
		}
		for (size_t i = 0; i < ck->n; i++)
			found |= strcmp(gate->key[e], ck->c[i].name) == 0;
		if (judged && !found)
			add_failure(g, "%s: recorded but no longer produced", gate->key[e]);
	}
	g->regression_pass = g->nfail == 0;

	/* reproduction: each listed sigma in the band and max/min within the ratio */
	double lo = vv_table_num(paper, "band", "sigma_min"), hi = vv_table_num(paper, "band", "sigma_max");
	double ratio = vv_table_num(paper, "band", "max_over_min");
	const char *list = vv_table_get(gate, "reproduction", "benchmarks");
	if (!list || isnan(lo) || isnan(hi) || isnan(ratio))
		return mpf_fail(err, MPF_EINPUT,
				"gate: need [reproduction] benchmarks in gate.ini and [band] "
				"sigma_min, sigma_max, max_over_min in paper.ini");
	char buf[256];
	snprintf(buf, sizeof buf, "%s", list);
	double smin = INFINITY, smax = -INFINITY;
	int band_ok = 1;
	for (char *w = strtok(buf, " \t"); w; w = strtok(NULL, " \t")) {
		const struct vv_bench *x = bench_named(b, nb, w);
		band_ok &= x && vv_in_band(paper, x->sigma);
		char *r = g->nreason < 16 ? g->reasons[g->nreason] : NULL;
		size_t len = sizeof g->reasons[0];
		if (!r)
			break;
		if (!x)
			snprintf(r, len, "%s: not judged in this run", w), g->nreason++;
		else if (!isfinite(x->sigma))
			snprintf(r, len, "%s: no sigma", w), g->nreason++;
		else if (!vv_in_band(paper, x->sigma))
			snprintf(r, len, "%s: sigma %.4f outside [%g, %g]", w, x->sigma, lo, hi), g->nreason++;
		const struct vv_item *cv = x ? vv_get(x, "caveat") : NULL;
		if (cv && g->nreason < 16)
			snprintf(g->reasons[g->nreason++], len, "%s: %s", w, cv->s);
		if (x && isfinite(x->sigma)) {
			smin = fmin(smin, x->sigma);
			smax = fmax(smax, x->sigma);
		}
	}
	g->reproduction_ratio = smax >= smin && smin > 0 ? smax / smin : NAN;
	g->ratio_pass = g->reproduction_ratio <= ratio;
	g->band_pass = band_ok;
	if (smax / smin > ratio && g->nreason < 16)
		snprintf(g->reasons[g->nreason++], sizeof g->reasons[0], "max/min of the sigmas %.3f > %g", smax / smin,
			 ratio);
	g->reproduction_pass = g->nreason == 0;

	/* consistency: the listed sigmas agree with each other (whatever the paper says),
	   judged in the subsets that measure each of them faithfully */
	const char *clist = vv_table_get(gate, "consistency", "benchmarks");
	g->consistency_limit = vv_table_num(gate, "consistency", "max_over_min");
	g->consistency_ratio = g->consistency_ratio_with_film_stress = NAN;
	g->consistency_pass = 1;
	g->consistency_measured = vv_word_in(vv_table_get(gate, "consistency", "subsets"), subset);
	if (clist && isfinite(g->consistency_limit) && g->consistency_measured) {
		snprintf(buf, sizeof buf, "%s", clist);
		double cmin = INFINITY, cmax = -INFINITY;
		for (char *w = strtok(buf, " \t"); w; w = strtok(NULL, " \t")) {
			const struct vv_bench *x = bench_named(b, nb, w);
			if (!x || !isfinite(x->sigma)) {
				if (g->nconsist < 8)
					snprintf(g->consist[g->nconsist++], sizeof g->consist[0], "%s: %s", w,
						 x ? "no sigma" : "not judged in this run");
				g->consistency_pass = 0;
				continue;
			}
			/* a sigma at or below zero is no surface tension (a rise that did not rise):
			   it fails the test and stays out of the ratio, whose sign it would flip */
			if (!(x->sigma > 0)) {
				if (g->nconsist < 8)
					snprintf(g->consist[g->nconsist++], sizeof g->consist[0],
						 "%s: sigma %.4g is not positive", w, x->sigma);
				g->consistency_pass = 0;
				continue;
			}
			cmin = fmin(cmin, x->sigma);
			cmax = fmax(cmax, x->sigma);
		}
		g->consistency_ratio = cmax >= cmin ? cmax / cmin : NAN;
		if (!(g->consistency_ratio <= g->consistency_limit))
			g->consistency_pass = 0;
		/* the film's surface stress beside them: a stress, not the surface energy */
		const struct vv_bench *fs = bench_named(b, nb, "film");
		if (fs && isfinite(fs->sigma) && isfinite(g->consistency_ratio))
			g->consistency_ratio_with_film_stress = fmax(cmax, fs->sigma) / fmin(cmin, fs->sigma);
	}
	const char *ce = vv_table_get(gate, "consistency", "enforced");
	g->consistency_enforced = ce && strcmp(ce, "yes") == 0;

	/* the energy route of two benchmarks (film, drops), one material constant: a
	   two-sample test at the regression gate's level, with each estimate's error of
	   record (the drops' Birge-scaled: the Laplace line's lack of fit is part of its
	   uncertainty here, unlike in a redraw) and the redraw degrees of freedom */
	const char *elist = vv_table_get(gate, "consistency_energy", "benchmarks");
	const char *ee = vv_table_get(gate, "consistency_energy", "enforced");
	g->energy_enforced = ee && strcmp(ee, "yes") == 0;
	g->energy_measured = vv_word_in(vv_table_get(gate, "consistency_energy", "subsets"), subset);
	g->energy_pass = 1;
	g->energy_a = g->energy_b = g->energy_diff = g->energy_tol = g->energy_nu = g->energy_k = NAN;
	g->energy_se_a = g->energy_se_b = NAN;
	if (elist && g->energy_measured) {
		char eb[128];
		snprintf(eb, sizeof eb, "%s", elist);
		const struct vv_bench *x[2] = { NULL, NULL };
		int n = 0;
		for (char *w = strtok(eb, " \t"); w && n < 2; w = strtok(NULL, " \t"), n++) {
			snprintf(g->energy_names[n], sizeof g->energy_names[n], "%s", w);
			x[n] = bench_named(b, nb, w);
		}
		double v[2] = { NAN, NAN }, e[2] = { NAN, NAN }, nu[2] = { NAN, NAN };
		for (int k = 0; k < 2; k++) {
			const struct vv_item *a = x[k] ? vv_get(x[k], "sigma_energy") : NULL;
			const struct vv_item *ae = x[k] ? vv_get(x[k], "sigma_energy_err") : NULL;
			double se;
			if (x[k])
				redraw_of(x[k], "sigma_energy", &se, &nu[k]);
			v[k] = a ? a->v : NAN;
			e[k] = ae ? ae->v : NAN;
		}
		if (n != 2) {
			snprintf(g->energy_note, sizeof g->energy_note,
				 "gate.ini [consistency_energy] names %d benchmarks, "
				 "not 2",
				 n);
			g->energy_pass = 0;
		} else if (!x[0] || !x[1]) {
			/* a judge of some of the case files (make verify-film): not measured here */
			snprintf(g->energy_note, sizeof g->energy_note, "%s and %s: not both judged in this run",
				 g->energy_names[0], g->energy_names[1]);
			g->energy_measured = 0;
		} else {
			g->energy_a = v[0];
			g->energy_b = v[1];
			g->energy_se_a = e[0];
			g->energy_se_b = e[1];
			g->energy_diff = v[0] - v[1];
			g->energy_tol = two_draws_tol(alpha, e[0], nu[0], e[1], nu[1], &g->energy_nu, &g->energy_k);
			g->energy_pass = fabs(g->energy_diff) <= g->energy_tol;
			snprintf(g->energy_note, sizeof g->energy_note,
				 "%s %.5f +- %.5f, %s %.5f +- %.5f: difference %.2g against %.2g (k = %.2f, nu = %.3g)",
				 g->energy_names[0], v[0], e[0], g->energy_names[1], v[1], e[1], g->energy_diff,
				 g->energy_tol, g->energy_k, g->energy_nu);
		}
	}
	const char *re = vv_table_get(gate, "regression", "enforced"),
		   *pe = vv_table_get(gate, "reproduction", "enforced");
	/* enforced unless said otherwise: "yes", or a list of the subsets whose record is current */
	g->regression_enforced = !re || !strcmp(re, "yes") || vv_word_in(re, subset);
	g->reproduction_enforced = pe && strcmp(pe, "yes") == 0;
	snprintf(g->verdict, sizeof g->verdict, "%s", g->reproduction_pass ? "REPRODUCED" : "NOT REPRODUCED");
	return MPF_OK;
}

void vv_gate_theory(const struct vv_table *gate, const char *subset, const struct vv_bench *b, int nb,
		    const struct vv_theory *t, struct vv_gate *g)
{
	const char *list = vv_table_get(gate, "theory", "benchmarks"), *en = vv_table_get(gate, "theory", "enforced");
	double alpha = vv_table_num(gate, "regression", "alpha");
	g->theory_enforced = en && strcmp(en, "yes") == 0;
	g->theory_measured = list && vv_word_in(vv_table_get(gate, "theory", "subsets"), subset);
	g->theory_pass = 1;
	g->ntheory = g->nstress = 0;
	g->theory_note[0] = '\0';
	if (!g->theory_measured)
		return;
	/* none of the listed benchmarks judged here (make verify-droplet_oscillation): the
	   test is not measured, and the judge had no case to compute the reference from */
	int any = 0;
	char lb[256];
	snprintf(lb, sizeof lb, "%s", list);
	for (char *w = strtok(lb, " \t"); w; w = strtok(NULL, " \t"))
		any |= bench_named(b, nb, w) != NULL;
	if (!any) {
		g->theory_measured = 0;
		snprintf(g->theory_note, sizeof g->theory_note, "%s: not judged in this run", list);
		return;
	}
	if (!t || !t->computed || !isfinite(t->energy)) {
		g->theory_pass = 0;
		snprintf(g->theory_note, sizeof g->theory_note, "the theory reference was not computed");
		return;
	}
	char buf[256];
	size_t at = 0;
	snprintf(buf, sizeof buf, "%s", list);
	for (char *w = strtok(buf, " \t"); w && g->ntheory < 4; w = strtok(NULL, " \t")) {
		const struct vv_bench *x = bench_named(b, nb, w);
		const struct vv_item *v = x ? vv_get(x, "sigma_energy") : NULL,
				     *e = x ? vv_get(x, "sigma_energy_err") : NULL;
		if (!v || !e) {
			/* a benchmark left out of this judge (make verify-film) is not held here;
			   one judged without an energy route fails */
			g->theory_pass &= !x;
			if (at < sizeof g->theory_note)
				at += (size_t)snprintf(g->theory_note + at, sizeof g->theory_note - at, "%s%s: %s",
						       at ? "; " : "", w,
						       x ? "no energy route" : "not judged in this run");
			continue;
		}
		struct vv_theory_line *l = &g->theory_lines[g->ntheory++];
		snprintf(l->name, sizeof l->name, "%s", w);
		double se, nu;
		redraw_of(x, "sigma_energy", &se, &nu);
		l->value = v->v;
		l->se = e->v;
		l->diff = l->value - t->energy;
		l->tol = two_draws_tol(alpha, l->se, nu, t->energy_se, t->energy_nu, &l->nu, &l->k);
		l->pass = fabs(l->diff) <= l->tol;
		g->theory_pass &= l->pass;
		if (at < sizeof g->theory_note)
			at += (size_t)snprintf(g->theory_note + at, sizeof g->theory_note - at,
					       "%s%s %.5f +- %.5f: %+.2g against %.2g (k = %.2f, nu = %.3g)",
					       at ? "; " : "", w, l->value, l->se, l->diff, l->tol, l->k, l->nu);
	}
	if (!g->ntheory && g->theory_pass)
		g->theory_measured = 0; /* none of them judged here */
	/* the stress routes: every benchmark's sigma against the face's surface stress */
	for (int i = 0; i < nb && g->nstress < 8; i++)
		if (isfinite(b[i].sigma)) {
			struct vv_stress_line *s = &g->stress_lines[g->nstress++];
			snprintf(s->name, sizeof s->name, "%s", b[i].name);
			s->ratio = b[i].sigma / t->stress;
		}
}

/* One recorded estimate: its value, its redraw standard error and degrees of freedom,
   and its role. A line gates when a redraw alone (a second draw with the same error)
   would be allowed less than max_rel of the value, k(2 nu) sqrt(2) se <= max_rel |v|;
   otherwise it is reported beside the gate, and the comment says why. */
static void record_estimate(FILE *f, const char *bench, const char *key, double v, double se, double nu, double alpha,
			    double mrel)
{
	double tol = vv_gate_k(alpha, 2 * nu) * sqrt(2.0) * se;
	int gates = isfinite(tol) && tol <= mrel * fabs(v);
	char dof[32];
	if (isinf(nu))
		snprintf(dof, sizeof dof, "inf");
	else
		snprintf(dof, sizeof dof, "%.4g", nu);
	fprintf(f, "%s.%s = %.6g %.3g %s %s  # a redraw is allowed %.2g (%.1f%%)%s\n", bench, key, v, se, dof,
		gates ? "gate" : "report", tol, 100 * tol / fabs(v),
		gates ? "" : ": above max_rel, reported beside the gate");
}

int vv_gate_record(FILE *f, const struct vv_table *gate, const char *subset, const struct vv_bench *b, int nb,
		   const struct vv_checks *ck)
{
	double k = vv_table_num(gate, "regression", "k_sd"), rel = vv_table_num(gate, "regression", "rel_floor");
	double alpha = vv_table_num(gate, "regression", "alpha"), mrel = vv_table_num(gate, "regression", "max_rel");
	if (isnan(k) || isnan(rel) || isnan(alpha) || isnan(mrel))
		return MPF_EINPUT;
	fprintf(f, "[expected.%s]\n", subset);
	/* sigma, and the energy route where a benchmark has one, by the same rule */
	for (int i = 0; i < nb; i++) {
		double se, nu;
		redraw_of(&b[i], "sigma", &se, &nu);
		record_estimate(f, b[i].name, "sigma", b[i].sigma, se, nu, alpha, mrel);
		if (vv_get(&b[i], "sigma_energy")) {
			redraw_of(&b[i], "sigma_energy", &se, &nu);
			record_estimate(f, b[i].name, "sigma_energy", vv_get(&b[i], "sigma_energy")->v, se, nu, alpha,
					mrel);
		}
	}
	for (size_t i = 0; i < ck->n; i++) {
		const struct vv_check *c = &ck->c[i];
		if (c->pass)
			fprintf(f, "%s = pass\n", c->name);
		else if (c->count)
			fprintf(f, "%s = fail  # value %.6g, a count: held to failing\n", c->name, c->value);
		else
			fprintf(f, "%s = %.6g %.3g\n", c->name, c->value, fmax(k * c->sd, rel * fabs(c->value)));
	}
	return MPF_OK;
}
