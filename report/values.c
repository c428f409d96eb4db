/* SPDX-License-Identifier: GPL-3.0-or-later */
/* report-values: the numbers of the report and the data of its figures, taken from
   OUT/results.json (written by `vv judge`), the run folders OUT/runs/<case>/<variant>/
   and reference/table1.ini. Writes
     OUT/report/values.tex          \newcommand macros and table rows for report/report.tex
     OUT/figures/data/select.csv    which run folders and snapshots the figures use (key,value)
     OUT/figures/data/NAME.gp        scalars for the gnuplot scripts (have_* flags for missing)
     OUT/figures/data/NAME.dat, .csv columns for the gnuplot scripts
     OUT/figures/data/fig1.vtk      the initial droplet thinned for the velocity arrows
   Anything missing (no results.json, a key absent or null, no run folder) becomes
   "n/a" or a have_* = 0 flag and a visible note: the report must build from any state.
   It runs once per build of the figures and the report (make figures, make report, make
   verify), before figures/figures.sh and report/build.sh, which read what it wrote.
   Usage: report-values [--out DIR] [--table FILE]; DIR defaults to $REPORT_OUT or "out".
   --glance and --reproduction print, instead, the README's block and the study's study.tex.
   This file is the command; values.h says which file does what. */
#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "output.h"
#include "values.h"

static void usage(FILE *f)
{
	fputs("usage: report-values [--out DIR] [--table FILE]\n"
	      "       report-values --glance [--gate FILE] [--paper FILE]\n"
	      "       report-values --reproduction ADOPTION.csv\n"
	      "Reads DIR/results.json, DIR/runs/<case>/<variant>/ and the Table 1 file (default\n"
	      "reference/table1.ini) and writes DIR/report/values.tex (LaTeX macros) and\n"
	      "DIR/figures/data/ (select.csv, *.gp, *.dat, fig1.vtk; what was there is removed) for\n"
	      "figures/figures.sh; run it before figures.sh and report/build.sh.\n"
	      "DIR defaults to $REPORT_OUT, else 'out'. Missing inputs become n/a, never an error.\n"
	      "--glance prints the README's result at a glance, a Markdown block, from the recorded\n"
	      "values of the gate file (default reference/gate.ini) and the paper's (reference/paper.ini).\n"
	      "--reproduction prints study.tex, the section \"Reproducing the paper\": the reproduction\n"
	      "study's table and conclusions from ADOPTION.csv (vv adopt) and the amplitude/ and settling/\n"
	      "experiments beside it (make study).\n",
	      f);
}

int main(int argc, char **argv)
{
	static struct ctx c;
	const char *out = getenv("REPORT_OUT");
	const char *table = "reference/table1.ini";
	const char *gate = "reference/gate.ini", *paper = "reference/paper.ini";
	int glance = 0;
	const char *repro = NULL;
	for (int i = 1; i < argc; i++) {
		if (strcmp(argv[i], "--out") == 0 && i + 1 < argc)
			out = argv[++i];
		else if (strcmp(argv[i], "--glance") == 0)
			glance = 1;
		else if (strcmp(argv[i], "--reproduction") == 0 && i + 1 < argc)
			repro = argv[++i];
		else if (strcmp(argv[i], "--gate") == 0 && i + 1 < argc)
			gate = argv[++i];
		else if (strcmp(argv[i], "--paper") == 0 && i + 1 < argc)
			paper = argv[++i];
		else if (strcmp(argv[i], "--table") == 0 && i + 1 < argc)
			table = argv[++i];
		else if (strcmp(argv[i], "--help") == 0 || strcmp(argv[i], "-h") == 0) {
			usage(stdout);
			return 0;
		} else {
			fprintf(stderr, "report-values: unknown argument '%s'\n", argv[i]);
			usage(stderr);
			return 1;
		}
	}
	if (glance)
		return write_glance(stdout, gate, paper);
	if (repro)
		return write_reproduction(stdout, repro);
	sfmt(c.out, sizeof c.out, "%s", out && *out ? out : "out");
	sfmt(c.table, sizeof c.table, "%s", table);
	sfmt(c.data, sizeof c.data, "%s/figures/data", c.out);
	sfmt(c.rep, sizeof c.rep, "%s/report", c.out);
	if (output_mkdirs(c.data) || output_mkdirs(c.rep)) {
		fprintf(stderr, "report-values: cannot create %s or %s: %s\n", c.data, c.rep, strerror(errno));
		return 1;
	}
	/* the data of a figure that cannot be made now must not survive from an earlier run */
	int nold;
	char **old = list_dir(c.data, &nold);
	for (int i = 0; i < nold; i++) {
		char f[PATHLEN + 80];
		sfmt(f, sizeof f, "%s/%s", c.data, old[i]);
		unlink(f);
	}
	free_list(old, nold);

	char p[PATHLEN + 16];
	struct mpf_error err = { 0 };
	sfmt(p, sizeof p, "%s/results.json", c.out);
	if (!exists(p))
		sfmt(c.res_status, sizeof c.res_status, "%s is missing", p);
	else if (data_json_read(p, &c.res, &err))
		sfmt(c.res_status, sizeof c.res_status, "%s", err.msg);
	else
		sfmt(c.res_status, sizeof c.res_status, "read from %s", p);
	if (!c.res)
		fprintf(stderr, "report-values: %s: the report shows n/a\n", c.res_status);

	c.have_table1 = load_case(c.table, &c.table1) == 0;
	pick_run(c.out, BENCH[0], 0, c.dir_drop, sizeof c.dir_drop);
	pick_run(c.out, BENCH[1], 1, c.dir_press, sizeof c.dir_press);
	pick_run(c.out, BENCH[2], 0, c.dir_rise, sizeof c.dir_rise);
	/* Table 1 "as the case says": the droplet run's resolved keys, else any run's */
	const char *dirs[3] = { c.dir_drop, c.dir_press, c.dir_rise };
	for (int i = 0; i < 3 && !c.have_case; i++)
		if (dirs[i][0]) {
			sfmt(p, sizeof p, "%s/case.txt", dirs[i]);
			c.have_case = load_case(p, &c.casekv) == 0;
		}

	write_select(&c);
	write_plot_data(&c);
	write_values(&c);
	write_peers(&c);
	json_object_put(c.res);
	return 0;
}
