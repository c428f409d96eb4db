/* SPDX-License-Identifier: GPL-3.0-or-later */
/* report-values, another code judged: the section "Another code judged" from what make
   peers leaves in OUT/peers/ (peers/peers.sh): results.json, where vv peer judged PySPH's
   oscillating drop (docs/foreign.md) and the suite's drop of the same size, and each
   run's run.json (threads, the code's name). Writes
   OUT/report/peers.tex, which report.tex inputs, and OUT/peers/peers.csv, one row per
   code with the cost per period. Without OUT/peers/results.json the section says how to
   make it. */
#include <math.h>
#include <string.h>

#include "latex.h"
#include "values.h"

/* One code's drop: its judgement and its run. */
struct peer {
	const char *label, *json, *bench;
	int have;
	double sigma, sigma_err, period, period_err, t, wall, particles, fluid, steps, threads;
	char code[160];
};

static void peer_read(const char *dir, struct peer *p)
{
	char path[PATHLEN + 64], key[128];
	struct json_object *o = NULL, *rj = NULL;
	struct mpf_error err = { 0 };
	sfmt(path, sizeof path, "%s/%s", dir, p->json);
	if (exists(path))
		data_json_read(path, &o, &err);
	struct json_object *b = jkey(jkey(o, "benchmarks"), p->bench);
	p->have = b != NULL;
	sfmt(key, sizeof key, "%s/s1", p->bench);
	struct json_object *r = jkey(jkey(o, "runs"), key);
	p->sigma = jnum(jkey(b, "sigma"));
	p->sigma_err = jnum(jkey(b, "sigma_err"));
	p->period = jnum(jkey(b, "period"));
	p->period_err = jnum(jkey(b, "period_err"));
	p->t = jnum(jkey(r, "t"));
	p->wall = jnum(jkey(r, "wall_s"));
	p->particles = jnum(jkey(r, "particles"));
	p->fluid = jnum(jkey(r, "fluid"));
	p->steps = jnum(jkey(r, "steps"));
	sfmt(path, sizeof path, "%s/runs/%s/run.json", dir, key);
	if (exists(path) && !data_json_read(path, &rj, &err)) {
		p->threads = jnum(jkey(rj, "threads"));
		const char *code = jstr(jkey(rj, "code"));
		sfmt(p->code, sizeof p->code, "%s", code ? code : "");
	} else {
		p->threads = NAN;
	}
	json_object_put(rj);
	json_object_put(o);
}

/* the cost of a run: per particle-step [us], and per period of its drop [s] */
static double us_per_step(const struct peer *p)
{
	return 1e6 * p->wall / (p->particles * p->steps);
}

static double wall_per_period(const struct peer *p)
{
	return p->wall * p->period / p->t;
}

/* the realisations' scatter of the period; one realisation has none (its fit's error is
   in sigma's) */
static double period_err(const struct peer *p)
{
	return p->period_err > 0 ? p->period_err : NAN;
}

/* one cell of a table row: " & " and the number */
static void cell(FILE *f, double v, int digits)
{
	fputs(" & ", f);
	tex_num(f, v, digits);
}

static void row(FILE *f, const struct peer *p)
{
	tex_text(f, p->label);
	cell(f, p->particles, 6);
	fputs(" (", f);
	tex_num(f, p->fluid, 6);
	fputc(')', f);
	cell(f, p->threads, 2);
	cell(f, p->steps, 6);
	cell(f, p->wall, 4);
	cell(f, us_per_step(p), 3);
	fputs(" & ", f);
	tex_pm(f, p->period, period_err(p), 4);
	cell(f, p->t / p->period, 3);
	cell(f, wall_per_period(p), 4);
	fputs(" \\\\\n", f);
}

static void write_csv(const char *dir, const struct peer *p, int n, double sigma_input)
{
	FILE *f = open_out(dir, "peers.csv");
	if (!f)
		return;
	fputs("# make peers: each code's drop and its judgement and cost (report/peers.c)\n"
	      "code,particles,fluid,threads,steps,t,wall_s,us_per_particle_step,period,period_err,periods,"
	      "wall_per_period,sigma,sigma_err,sigma_input\n",
	      f);
	for (int i = 0; i < n; i++)
		fprintf(f, "%s,%.0f,%.0f,%g,%.0f,%.6g,%.6g,%.4g,%.6g,%.3g,%.4g,%.4g,%.6g,%.3g,%.6g\n", p[i].label,
			p[i].particles, p[i].fluid, p[i].threads, p[i].steps, p[i].t, p[i].wall, us_per_step(&p[i]),
			p[i].period, p[i].period_err, p[i].t / p[i].period, wall_per_period(&p[i]), p[i].sigma,
			p[i].sigma_err, i == 0 ? sigma_input : NAN);
	fclose(f);
}

void write_peers(struct ctx *c)
{
	FILE *f = open_out(c->rep, "peers.tex");
	if (!f)
		return;
	char dir[PATHLEN + 16], path[PATHLEN + 32];
	sfmt(dir, sizeof dir, "%s/peers", c->out);
	struct peer p[2] = { { .label = "PySPH", .json = "results.json", .bench = "pysph_drop" },
			     { .label = "this suite", .json = "results.json", .bench = "suite_drop" } };
	peer_read(dir, &p[0]);
	peer_read(dir, &p[1]);
	fputs("% written by report-values from OUT/peers/ (make peers, report/peers.c)\n", f);
	if (!p[0].have) {
		sfmt(path, sizeof path, "%s/results.json", dir);
		fputs("\\textcolor{red}{Not yet run:} there is no \\texttt{", f);
		tex_text(f, path);
		fputs("}. \\texttt{make peers} installs PySPH (Debian's \\texttt{python3-pysph}), runs its "
		      "bundled oscillating drop and the suite's drop of the same size, and judges PySPH's "
		      "run with the oscillation benchmark (\\texttt{docs/foreign.md}).\n",
		      f);
		fclose(f);
		return;
	}
	struct json_object *o = NULL;
	struct mpf_error err = { 0 };
	sfmt(path, sizeof path, "%s/results.json", dir);
	data_json_read(path, &o, &err);
	struct json_object *b = jpath(o, "benchmarks.pysph_drop");
	double sin = jnum(jkey(b, "sigma_input")), ratio = jnum(jkey(b, "sigma_over_input"));
	double ratio_err = jnum(jkey(b, "sigma_over_input_err")), tin = jnum(jkey(b, "period_input"));
	double rho = jnum(jkey(b, "density")), rho_out = jnum(jkey(b, "density_outer"));
	double win[2] = { NAN, NAN };
	jnums(jpath(o, "subset_detail.pysph_drop.fit_window"), win, 2);
	write_csv(dir, p, 2, sin);
	fputs("The harness judges another code's runs with the judge of its own "
	      "(\\texttt{docs/foreign.md}): ",
	      f);
	tex_text(f, p[0].code[0] ? p[0].code : "PySPH");
	fputs("'s bundled oscillating drop (\\texttt{pysph/\\allowbreak{}examples/\\allowbreak{}surface\\_tension/"
	      "\\allowbreak{}oscillating\\_rod.py}, scheme \\texttt{morris}), ",
	      f);
	tex_num(f, p[0].particles, 6);
	fputs(" particles of which ", f);
	tex_num(f, p[0].fluid, 6);
	fputs(" in the drop, in a fluid of the same density, converted by \\texttt{peers/\\allowbreak{}"
	      "pysph\\_adapter.py} (PySPH's own reader) and judged by \\texttt{vv peer} with the oscillation "
	      "benchmark's damped-sinusoid fit of the drop's $x$ radius over $t \\in [",
	      f);
	tex_in_math(f, "%g", win[0]);
	fputs(", ", f);
	tex_in_math(f, "%g", win[1]);
	fputs("]$. Its period is ", f);
	tex_pm(f, p[0].period, period_err(&p[0]), 4);
	fputs("~s, against ", f);
	tex_num(f, tin, 4);
	fputs("~s for its input $\\sigma = ", f);
	tex_in_math(f, "%g", sin);
	fputs("$ (Eq.~(12) with the inertia $\\rho + \\rho_\\mathrm{out} = ", f);
	tex_in_math(f, "%g", rho + (isfinite(rho_out) ? rho_out : 0));
	fputs("$ of a drop in a fluid). From the period, PySPH's $\\sigma = $ ", f);
	tex_pm(f, p[0].sigma, p[0].sigma_err, 4);
	fputs(" (the fit's error, inflated by its residuals' correlation, as for the suite's realisations): ", f);
	tex_pm(f, ratio, ratio_err, 3);
	fputs(" times its input", f);
	if (isfinite(ratio) && isfinite(ratio_err) && ratio_err > 0) {
		fputs(", ", f);
		tex_num(f, fabs(ratio - 1) / ratio_err, 2);
		fputs(" standard errors from it", f);
	}
	fputs(". The energy route is not applicable: it needs the suite's potential.\n\n", f);
	fputs("\\begin{center}\\small\\begin{tabular}{lrrrrrrrr}\n\\hline\ncode & particles (drop) & threads & steps & "
	      "wall [s] & $\\mu$s per particle-step & period [s] & periods & wall per period [s] \\\\\n\\hline\n",
	      f);
	row(f, &p[0]);
	if (p[1].have)
		row(f, &p[1]);
	fputs("\\hline\n\\end{tabular}\\end{center}\n", f);
	if (p[1].have) {
		fputs("Measured side by side in one \\texttt{make peers} run (one after the other, on a shared "
		      "machine: the times are indicative), each on ",
		      f);
		tex_num(f, p[0].threads, 2);
		fputs(" thread(s), the suite's drop (\\texttt{peers/\\allowbreak{}suite\\_drop.ini}: the "
		      "benchmark's scene at $R = 24\\,l_0$, free) costs ",
		      f);
		tex_num(f, wall_per_period(&p[1]), 3);
		fputs("~s of wall time per period of its drop, PySPH ", f);
		tex_num(f, wall_per_period(&p[0]), 3);
		fputs("~s, ", f);
		tex_num(f, wall_per_period(&p[0]) / wall_per_period(&p[1]), 3);
		fputs(" times as much; per particle-step PySPH costs ", f);
		tex_num(f, us_per_step(&p[0]) / us_per_step(&p[1]), 3);
		fputs(" times the suite's, and it moves ", f);
		tex_num(f, p[0].particles / p[1].particles, 3);
		fputs(" times the particles (the fluid around its drop, and the walls).\n", f);
	} else {
		fputs("\\textcolor{red}{The suite's drop of the same size is missing} (\\texttt{suite\\_drop} in "
		      "\\texttt{results.json}): no cost comparison.\n",
		      f);
	}
	json_object_put(o);
	fclose(f);
}
