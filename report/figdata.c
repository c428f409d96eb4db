/* SPDX-License-Identifier: GPL-3.0-or-later */
/* report-values, figure data: the scalars and columns the gnuplot scripts read
   (figures/data/NAME.gp, .dat, .csv), from results.json and the judge's tables. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "values.h"

/* the gnuplot scalars and columns */
/* The judge's figure data OUT/data/<data_name><suffix>: <bench><suffix> if there,
   else the first file (in name order) ending in suffix; "" if none. */
static void judge_data(const char *out, const char *benchname, const char *suffix, char *path, size_t cap)
{
	char dir[PATHLEN];
	sfmt(dir, sizeof dir, "%s/data", out);
	sfmt(path, cap, "%s/%s%s", dir, benchname, suffix);
	if (exists(path))
		return;
	path[0] = 0;
	int n;
	char **v = list_dir(dir, &n);
	size_t ls = strlen(suffix);
	for (int i = 0; i < n && !path[0]; i++) {
		size_t l = strlen(v[i]);
		if (l > ls && strcmp(v[i] + l - ls, suffix) == 0)
			sfmt(path, cap, "%s/%s", dir, v[i]);
	}
	free_list(v, n);
}

/* The first local maximum of y (a crest of the fitted curve), NaN if none. */
static double first_crest(const double *t, const double *y, int n)
{
	for (int i = 1; i + 1 < n; i++)
		if (isfinite(y[i - 1]) && isfinite(y[i]) && isfinite(y[i + 1]) && y[i] >= y[i - 1] && y[i] > y[i + 1])
			return t[i];
	return NAN;
}

void write_plot_data(struct ctx *c)
{
	struct json_object *d = bench(c, 0), *p = bench(c, 1), *r = bench(c, 2);
	/* Fig. 3: the fitted curve over its window, sampled from the parameters when
	   results.json has them (c + A exp(-gamma t) cos(omega t + phi)), else the judge's
	   own curve (out/data/droplet_oscillation_rx.csv, column fit_rx). */
	double fc = jnum(jkey(d, "c")), fA = jnum(jkey(d, "A")), fg = jnum(jkey(d, "gamma"));
	double fw = jnum(jkey(d, "omega")), fphi = jnum(jkey(d, "phi"));
	double t0 = jnum(jkey(d, "fit_t0")), t1 = jnum(jkey(d, "fit_t1"));
	double win[2];
	if ((!isfinite(t0) || !isfinite(t1)) &&
	    jnums(jpath(c->res, "subset_detail.droplet_oscillation.fit_window"), win, 2) == 2)
		t0 = win[0], t1 = win[1];
	int have_fit = 0;
	double crest = NAN;
	char csv[PATHLEN + 32];
	judge_data(c->out, BENCH[0], "_rx.csv", csv, sizeof csv);
	FILE *f = open_out(c->data, "droplet_fit.csv");
	if (f) {
		fputs("t,fit\n", f); /* t [s], fitted x radius [m]; comma-separated like series.csv */
		struct data_series s;
		if (isfinite(fc) && isfinite(fA) && isfinite(fg) && isfinite(fw) && isfinite(fphi) && isfinite(t0) &&
		    isfinite(t1) && t1 > t0) {
			double tt[401], yy[401];
			for (int i = 0; i <= 400; i++) {
				tt[i] = t0 + (t1 - t0) * i / 400;
				yy[i] = fc + fA * exp(-fg * tt[i]) * cos(fw * tt[i] + fphi);
				fprintf(f, "%.10g,%.10g\n", tt[i], yy[i]);
			}
			have_fit = 1;
			crest = first_crest(tt, yy, 401);
			sfmt(c->fit_source, sizeof c->fit_source, "the fit parameters of results.json");
		} else if (load_table(csv, &s) == 0) {
			const double *t = data_series_col(&s, "t"), *y = data_series_col(&s, "fit_rx");
			for (size_t i = 0; t && y && i < s.n; i++)
				if (isfinite(t[i]) && isfinite(y[i])) {
					fprintf(f, "%.10g,%.10g\n", t[i], y[i]);
					have_fit = 1;
				}
			if (t && y)
				crest = first_crest(t, y, (int)s.n);
			if (have_fit)
				sfmt(c->fit_source, sizeof c->fit_source, "the judge's fitted curve (%s)",
				     csv + strlen(c->out) + 1);
			data_series_free(&s);
		}
		fclose(f);
	}
	f = open_out(c->data, "droplet.gp");
	if (f) {
		fputs("# written by report-values from results.json: the damped-sinusoid fit\n", f);
		fprintf(f, "have_fit = %d\n", have_fit);
		gp_num(f, "fit_t0", t0);
		gp_num(f, "fit_t1", t1);
		gp_num(f, "fit_period", jnum(jkey(d, "period")));
		gp_num(f, "crest", crest);
		gp_num(f, "R", jnum(jkey(d, "radius_equivalent")));
		/* Eq. (12) with the paper's sigma (vv judge) */
		gp_num(f, "sigma_paper", c->paper[B_DROP]);
		gp_num(f, "tau_paper", jnum(jkey(d, "paper_period")));
		fclose(f);
	}
	f = open_out(c->data, "capillary_pressure.dat");
	int npts = 0;
	if (f) {
		double R[64], P[64], E[64], M[64], ME[64];
		int n = jnums(jkey(p, "radii"), R, 64), np = jnums(jkey(p, "p_in"), P, 64);
		int ne = jnums(jkey(p, "p_in_err"), E, 64), nm = jnums(jkey(p, "p_mech"), M, 64);
		int nme = jnums(jkey(p, "p_mech_err"), ME, 64);
		/* p_in: Eq. (6); p_mech: the mechanical (virial) pressure of record; NaN when absent */
		fputs("# 1/R [1/m]  P_in Eq. (6) [N/m]  its error [N/m]  R [m]  P_mech [N/m]  its error [N/m]\n", f);
		for (int i = 0; i < n; i++) {
			double pi = i < np ? P[i] : NAN, pmi = i < nm ? M[i] : NAN;
			if (isfinite(R[i]) && R[i] > 0 && (isfinite(pi) || isfinite(pmi))) {
				fprintf(f, "%.10g %.10g %.10g %.10g %.10g %.10g\n", 1 / R[i], pi,
					i < ne && isfinite(E[i]) ? E[i] : 0.0, R[i], pmi,
					i < nme && isfinite(ME[i]) ? ME[i] : 0.0);
				npts++;
			}
		}
		fclose(f);
	}
	f = open_out(c->data, "capillary_pressure.gp");
	if (f) {
		struct press_fit m, e6;
		press_measures(c, &m, &e6);
		fputs("# written by report-values from results.json: the Young-Laplace fits of the\n"
		      "# mechanical pressure (the measure of record) and of Eq. (6)\n",
		      f);
		fprintf(f, "npts = %d\n", npts);
		gp_num(f, "sigma_mech", m.sigma);
		gp_num(f, "intercept_mech", m.intercept);
		gp_num(f, "sigma_eq6", e6.sigma);
		gp_num(f, "intercept_eq6", e6.intercept);
		gp_num(f, "sigma_paper", c->paper[B_PRESS]);
		fclose(f);
	}
	/* Fig. 8: the circles of the judge's last fit of the first realisation
	   (data/capillary_rise_menisci.csv: run,t,h1,h2,r1,r2,xc1,yc1,xc2,yc2,...) */
	double cx[3] = { NAN, NAN, NAN }, cy[3] = { NAN, NAN, NAN }, cr[3] = { NAN, NAN, NAN },
	       ch[3] = { NAN, NAN, NAN };
	judge_data(c->out, BENCH[2], "_menisci.csv", csv, sizeof csv);
	struct data_series m;
	if (load_table(csv, &m) == 0) {
		/* the rows of the first run come first; the run column is text (NaN here), so
		   take the last row before the time goes back */
		const double *t = data_series_col(&m, "t");
		int last = 0;
		while (t && (size_t)last + 1 < m.n && t[last + 1] > t[last])
			last++;
		static const char *const col[4][3] = {
			{ "xc1", "xc2" }, { "yc1", "yc2" }, { "r1", "r2" }, { "h1", "h2" }
		};
		double *dst[4] = { cx, cy, cr, ch };
		for (int a = 0; a < 4; a++)
			for (int k = 1; k <= 2; k++) {
				const double *v = data_series_col(&m, col[a][k - 1]);
				if (v)
					dst[a][k] = v[last];
			}
		sfmt(c->circle_source, sizeof c->circle_source, "the judge's last circle fit (%s)",
		     csv + strlen(c->out) + 1);
		data_series_free(&m);
	}
	f = open_out(c->data, "capillary_rise.gp");
	if (f) {
		fputs("# written by report-values: the fitted menisci (data/capillary_rise_menisci.csv)\n", f);
		for (int k = 1; k <= 2; k++) {
			char name[16];
			sfmt(name, sizeof name, "c%d_x", k);
			gp_num(f, name, cx[k]);
			sfmt(name, sizeof name, "c%d_y", k);
			gp_num(f, name, cy[k]);
			sfmt(name, sizeof name, "c%d_r", k);
			gp_num(f, name, cr[k]);
			sfmt(name, sizeof name, "h%d", k);
			gp_num(f, name, ch[k]);
		}
		gp_num(f, "dh", jnum(jkey(r, "h1_minus_h2")));
		/* the history figure: the creep rate over the second half, the averaging window */
		gp_num(f, "rate", jnum(jkey(r, "h_rate_second_half")));
		gp_num(f, "avg_window", jnum(jkey(r, "avg_window")));
		gp_num(f, "dh_paper", jnum(jkey(r, "paper_h1_minus_h2")));
		fclose(f);
	}
	/* the film's states figure: its averaging window and number of realisations */
	struct json_object *fm = bench(c, 3);
	f = open_out(c->data, "film.gp");
	if (f) {
		fputs("# written by report-values: the film's averaging window and realisations (results.json)\n", f);
		gp_num(f, "avg_window", jnum(jkey(fm, "avg_window")));
		double real[64];
		int nreal = jnums(jkey(fm, "sigma_realisations"), real, 64);
		gp_num(f, "nreal", nreal > 0 ? nreal : NAN);
		gp_num(f, "sigma_energy", jnum(jkey(fm, "sigma_energy")));
		fclose(f);
	}
}
