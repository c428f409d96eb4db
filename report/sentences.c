/* SPDX-License-Identifier: GPL-3.0-or-later */
/* report-values, sentences: the generated prose of the report (what was measured,
   how it compares, energy and momentum of the droplet run). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "latex.h"
#include "values.h"
#include "vv.h"

/* Sentences about the figures, driven by the data. */
void write_sentences(FILE *f, struct ctx *c)
{
	macro_begin(f, "DropletSentence");
	fputs("Our fitted ", f);
	say_drop(f, c);
	fputs(".", f);
	macro_end(f);

	macro_begin(f, "PressureSentence");
	fputs("Here ", f);
	say_pressure(f, c);
	fputs(".", f);
	/* does P_mech R follow the surface's density (the radii in the order of density)? */
	double falls = jnum(jkey(bench(c, B_PRESS), "p_mech_R_falls_with_density"));
	if (isfinite(falls)) {
		fputs(" Ordered by their surface particles per length (Fig.~\\ref{fig:surface-density}), the radii's "
		      "$P_\\mathrm{mech} R$ ",
		      f);
		if (falls > 0)
			fputs("fall monotonically: a drop's stress follows the density its surface froze with.", f);
		else
			fputs("are not monotone in it here, unlike the runs of record (\\texttt{docs/findings.md}).",
			      f);
	}
	macro_end(f);

	macro_begin(f, "RiseSentence");
	fputs("Averaged over the window of the equilibrium rule, our ", f);
	say_rise(f, c);
	fputs(".", f);
	macro_end(f);

	/* the film's realisations: stress against energy, and the drops' energy route */
	struct json_object *fm = bench(c, B_FILM);
	double fs[64], fe[64], pe[32], pr[32];
	int nk = jnums(jkey(fm, "sigma_realisations"), fs, 64), ne = jnums(jkey(fm, "surface_energy_k"), fe, 64);
	macro_begin(f, "FilmSentence");
	if (nk > 0 && ne == nk) {
		fputs("Stress / energy of the realisations here: ", f);
		for (int k = 0; k < nk; k++) {
			fputs(k ? ", " : "", f);
			tex_num(f, fs[k], 3);
			fputs(" / ", f);
			tex_num(f, fe[k], 3);
		}
		fputs("~N/m.", f);
		int nr = jnums(jkey(bench(c, B_PRESS), "surface_energy_per_length"), pe, 32);
		if (jnums(jkey(bench(c, B_PRESS), "radii"), pr, 32) == nr && nr > 0) {
			fputs(" The drops of the capillary-pressure benchmark have $(E_s + E_P)/(2\\pi R) = $ ", f);
			for (int i = 0; i < nr; i++) {
				fputs(i ? (i + 1 < nr ? ", " : " and ") : "", f);
				tex_num(f, pe[i], 3);
			}
			fputs("~N/m at $R = $ ", f);
			for (int i = 0; i < nr; i++) {
				fputs(i ? (i + 1 < nr ? ", " : " and ") : "", f);
				tex_num(f, pr[i], 2);
			}
			fputs("~m, against their mechanical $P_\\mathrm{in} R$ of Fig.~\\ref{fig:pressure}.", f);
		}
	} else
		fputs("results.json has no film realisations with their energies.", f);
	macro_end(f);

	/* energy and momentum of the droplet run, from its series.csv */
	char path[PATHLEN + 16];
	sfmt(path, sizeof path, "%s/series.csv", c->dir_drop);
	struct data_series s;
	macro_begin(f, "EnergySentence");
	if (c->dir_drop[0] && load_series(path, &s) == 0) {
		const double *t = data_series_col(&s, "t"), *et = data_series_col(&s, "etotal"),
			     *em = data_series_col(&s, "emech");
		const double *px = data_series_col(&s, "px"), *py = data_series_col(&s, "py"),
			     *lz = data_series_col(&s, "lz");
		int n = s.n;
		if (t && et && n > 1) {
			/* the rise above the running minimum, as the energy checks measure it */
			double rise = vv_max_rise(et, (size_t)n);
			fputs("From $t = 0$ to ", f);
			tex_num(f, t[n - 1], 3);
			fputs("~s the total energy $E_\\mathrm{kin} + E_P + E_s + E_g + $ dissipated went from ", f);
			tex_num(f, et[0], 5);
			fputs(" to ", f);
			tex_num(f, et[n - 1], 5);
			fputs("~J/m (", f);
			tex_num(f, 100 * (et[n - 1] - et[0]) / fabs(et[0]), 3);
			fputs("\\,\\%; largest rise above its running minimum ", f);
			tex_num(f, rise, 3);
			fputs("~J/m)", f);
			if (em) {
				double erise = vv_max_rise(em, (size_t)n);
				fputs("; the mechanical energy rose by at most ", f);
				tex_num(f, erise, 3);
				fputs("~J/m above its running minimum", f);
			}
			fputs(".", f);
		} else
			fputs("The droplet's series.csv has no energy columns.", f);
		if (px && py && lz) {
			double mp = 0, ml = 0;
			for (int i = 0; i < n; i++) {
				mp = fmax(mp, fmax(fabs(px[i]), fabs(py[i])));
				ml = fmax(ml, fabs(lz[i]));
			}
			fputs(" The largest $|p_x|, |p_y|$ was ", f);
			tex_num(f, mp, 3);
			fputs("~kg/s and the largest $|L_z|$ ", f);
			tex_num(f, ml, 3);
			fputs("~kg\\,m/s (per unit depth).", f);
		}
		data_series_free(&s);
	} else
		fputs("No droplet-oscillation series.csv was found.", f);
	macro_end(f);
	macro_text(f, "FitSource",
		   c->fit_source[0] ? c->fit_source
				    : "none (results.json has no fit parameters and out/data no fitted curve)");
	macro_text(f, "CircleSource",
		   c->circle_source[0] ? c->circle_source : "none (no circle fits in results.json or out/data)");
	macro_text(f, "DropDir", c->dir_drop[0] ? c->dir_drop + strlen(c->out) + 1 : "none");
	macro_text(f, "PressDir", c->dir_press[0] ? c->dir_press + strlen(c->out) + 1 : "none");
	macro_text(f, "RiseDir", c->dir_rise[0] ? c->dir_rise + strlen(c->out) + 1 : "none");
}
