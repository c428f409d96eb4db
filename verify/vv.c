/* SPDX-License-Identifier: GPL-3.0-or-later */
/* vv: plan and judge the paper's benchmarks. The only place that prints
   usage and decides exit statuses: 0 ok, 1 the regression gate failed, 2 usage or
   input/output error. */
#include <errno.h>
#include <math.h>
#include <omp.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "output.h"
#include "vv.h"
#include "vv_study.h"

#define MAX_CASES 16

static void usage(FILE *f)
{
	fprintf(f,
		"usage: vv plan CASE... [--subset full|ci] [--runs DIR] [--stamps DIR] [--costs FILE]\n"
		"       vv judge CASE... [--subset full|ci] [--runs DIR] [--out FILE] [--paper FILE]\n"
		"                [--gate FILE] [--record FILE]\n"
		"       (plan and judge: [--first-seed N] [--realisations K], seeds N..N+K-1 instead of the\n"
		"       case's 1..K; another first seed plans and judges no variants)\n"
		"       vv row RUN_DIR [--measure film|laplace|period|none] [--window W] [--fit T0 T1]\n"
		"                [--uref U] [--esigma S] | vv row --header\n"
		"       vv coverage RESULTS.json RESULTS.json... [--out FILE.csv]\n"
		"       vv methods OUT [--starts N | --no-theory] [--table1 FILE]\n"
		"       vv study OUT [--table FILE]\n"
		"       vv calibrate combine ROWS... | strength TARGET GAMMA | secant S1 SIGMA1 TARGET |\n"
		"                cell FILE COLUMN [MODEL] | last ROWS COLUMN\n"
		"       vv stats median [FILE] | ratio FILE_A FILE_B | radius CASE N | t-end CASE STEPS |\n"
		"                scale TABLE\n"
		"       vv states film|drop DIR | vv variant DIR NAME SETTINGS | vv variant --header\n"
		"       vv adopt STUDY.csv OUT.csv\n"
		"       vv settling OUT DIR... | vv protocol OUT LONG DIR...\n"
		"       vv progress start COSTS STATE [GOAL...] | vv progress done COSTS STATE RUN\n"
		"       vv cost [RUNS] | vv field FILE KEY\n"
		"       vv peer CASE... [--runs DIR] [--out FILE]\n"
		"plan   prints a makefile fragment: one target per solver run (DIR/<case>/<variant>/run.json,\n"
		"       default DIR out/runs; stamps of the resolved parameters in build/stamps) and one\n"
		"       target verify-<case> per benchmark; writes the runs' costs in particle-steps to\n"
		"       FILE (CSV run,target,stamp,particle_steps; default STAMPS/plan-<subset>.csv, with\n"
		"       -s<N> and -r<K> for --first-seed N and --realisations K).\n"
		"progress  make verify's progress lines, from the plan's COSTS (verify/vv_progress.c):\n"
		"       start notes the pending runs (of the goals' cases for verify-<case>) in STATE,\n"
		"       done adds RUN (case/variant) and prints the runs done and the time left.\n"
		"cost   a Markdown table of the runs RUNS/<case>/<variant>/run.json (default out/runs):\n"
		"       particles, steps, particle-steps, wall time, us per particle-step, and totals.\n"
		"field  the member KEY (object.member when nested) of the JSON file FILE, as written\n"
		"       (verify/bench_lib.sh reads run.json with it); exit 1 when there is none.\n"
		"judge  reads the run folders, estimates sigma per benchmark, runs the checks, applies the\n"
		"       gate (reference/gate.ini, reference/paper.ini), writes FILE (default out/results.json)\n"
		"       and figure data in its folder's data/; --record writes the expected values of this\n"
		"       run, gate.ini style, to a file.\n"
		"row    one CSV row of the methods study for one run folder: verdict (ok, or\n"
		"       failed with its cause: nan, escape, solver, clustering (a pair closer than 0.5 l0),\n"
		"       energy (E_total rose by more than E_kin(0) + S L, L the surface length; without\n"
		"       --esigma |E_kin + E_s + E_P| at t = 0)) and measures: sigma\n"
		"       by --measure (film stress, laplace R P_mech, period fit of rx over [T0, T1]) with\n"
		"       its error, averaged over the last W s; cost; dmin; nearest-neighbour spread;\n"
		"       momentum drift against the speed U; area ratio; P_mech. --header: the columns.\n"
		"coverage  are the errors of record right? Each RESULTS.json is the judgement of an\n"
		"       independent set of realisations (disjoint seeds, one subset). Per estimate (each\n"
		"       benchmark's sigma and sigma_energy): the scatter between the sets against the\n"
		"       errors they report, chi2 = sum (x - mean)^2 / mean(err^2) over G - 1 dof, ratio\n"
		"       sqrt(chi2 / dof / E), E = nu / (nu - 2), nu = G (K - 1), its expectation for right\n"
		"       errors of K realisations a set (verify/vv_coverage.c); the pooled ratio, over every\n"
		"       estimate, must lie within a factor %g either way. A CSV table to stdout\n"
		"       (and to FILE with --out), the verdict to stderr; exit 1 when it fails.\n"
		"methods  the methods study's rows (OUT/methods/*/row.csv) into OUT/methods.csv: each row's\n"
		"       error with the realisations' scatter, the film reference sigma_ref and err_ref,\n"
		"       and the theory reference of the run's own case (the reconstructed face's surface\n"
		"       stress and energy, solver/theory.c, from N starts of the minimiser, default 6)\n"
		"       with err_theory = |sigma / stress - 1| (verify/vv_methods.c); --no-theory leaves\n"
		"       those columns nan. The runs at Table 1's l0 and res (--table1, default\n"
		"       reference/table1.ini) repeat as the resolution experiment's rows.\n"
		"calibrate  the methods study's calibration (verify/vv_calib.c): the mean and standard\n"
		"       error of sigma over a film's realisations (row.csv lines, vv_combine's rule), the\n"
		"       lattice's first guess TARGET / GAMMA, the secant step S1 TARGET / SIGMA1, a cell of\n"
		"       calibration.csv by column and model, a cell of a row file's last row by column.\n"
		"stats  the benchmark scripts' statistics (verify/vv_benchstats.c): the median of a file's\n"
		"       numbers (- or none: standard input), the median of the per-line ratios of two files,\n"
		"       the radius l0 sqrt(N / pi) of N particles at CASE's l0, the end time of STEPS\n"
		"       steps at CASE's dt, and bench_scale's growth\n"
		"       per decade and AMG crossover from its TABLE.\n"
		"study  the methods study's analysis (verify/vv_study.c), OUT/methods.csv,\n"
		"       OUT/calibration.csv and the rows' series.csv into OUT/analysis.json: the bulk\n"
		"       pressure's line fits, momentum drifts, the stability map against the capillary\n"
		"       limit, the kernel radius, the orders of convergence, the Pareto front and the\n"
		"       cheapest run within 5%% of the converged sigma, each row named by its index in\n"
		"       methods.csv; Table 1 (default reference/table1.ini) gives r_e, the paper's setting\n"
		"       and the density m / l0^2. The report typesets the file.\n"
		"states  the study's film or drop states (make study-film-states, study-drop-states): one row per\n"
		"       run folder of DIR (film: DIR/<protocol>_s<seed>, stress and energy per length L_x of its\n"
		"       case over [1.5, 2.5] and the last 1.0, surface particles per face of final.vtk; drop:\n"
		"       DIR/R<R>_s<seed>, n_surf, P_mech R and energy per length over the last 1.0, R from N and\n"
		"       the case's l0) into DIR/film_states.csv or drop_states.csv, and a summary per protocol or\n"
		"       surface count into the .txt beside it and to stdout (verify/vv_states.c).\n"
		"variant  one row of the reproduction study's study.csv (make study) for the variant folder DIR\n"
		"       (DIR/film, DIR/drop): the film's energy and stress per length, the drop's P R (Eq. (6),\n"
		"       virial, layer), each run's energy rise and dmin, over the last 1.0; --header: the columns.\n"
		"adopt  study.csv with docs/model.md's adoption rule per variant (state, budget_ok: rise below\n"
		"       1%% of E_mech(0) in both runs, no_clustering: dmin >= 0.5 l0 in both, candidate) and the\n"
		"       drop's virial against the film's stress in percent, into OUT.csv (verify/vv_adopt.c);\n"
		"       report-values --reproduction OUT.csv typesets it.\n"
		"settling  sigma of the capillary pressure against the averaging window (make study-settling):\n"
		"       per window [t1 - 1, t1], t1 = 2, 4, 6, 8, and pressure (Eq. (6), virial) the runs DIR\n"
		"       (R from N and the case's l0) averaged per radius and the line P_in = sigma / R + c,\n"
		"       into OUT/settling.csv and to stdout (verify/vv_settling.c).\n"
		"protocol  the long run LONG without the settling protocol against the protocol's runs DIR\n"
		"       (make study-protocol): per run P_mech over the last 1.0, its se of 10 blocks and its\n"
		"       drift into OUT/protocol.csv; the difference in combined sd into OUT/protocol.txt and\n"
		"       to stdout.\n"
		"peer   judges another code's runs (docs/foreign.md): each run folder DIR/<case>/s<k> brings\n"
		"       run.json and snapshots; series.csv is derived from them by the solver's functions, then\n"
		"       judged as judge does (the gate is not applied: nothing is recorded for another code).\n"
		"       A folder of mpf's own (with its case.txt) is judged as it is, beside them.\n"
		"Exit status: 0 ok, 1 the regression gate (coverage: the pooled ratio) failed, 2 usage\n"
		"or input/output error.\n",
		VV_ERRBAR_FACTOR);
}

static void print_summary(const struct vv_case *vc, int nc, struct vv_run (*runs)[VV_MAX_RUNS], const int *nruns,
			  const struct vv_bench *b, const struct vv_checks *ck, const struct vv_gate *g,
			  const struct vv_theory *th, const struct vv_table *paper, int peer)
{
	printf("vv judge: subset %s:", vc[0].subset);
	for (int c = 0; c < nc; c++) {
		printf(" %s (%d realisation%s, t_end %g", vc[c].name, vc[c].realisations,
		       vc[c].realisations > 1 ? "s" : "", vc[c].t_end);
		for (int i = 0; i < vc[c].nradii; i++)
			printf("%s%g", i ? " " : ", R ", vc[c].radii[i]);
		printf(")%s", c + 1 < nc ? ";" : "\n");
	}
	for (int c = 0; c < nc; c++) {
		printf("%-20s sigma %.4f +- %.4f (spread %.4f over %d; paper %.3f)  %s", b[c].name, b[c].sigma,
		       b[c].sigma_err, b[c].sigma_spread, b[c].nk, vv_table_num(paper, b[c].name, "sigma"),
		       b[c].summary);
		for (int e = 0, k = 0; e < paper->n; e++)
			if (!strcmp(paper->sec[e], b[c].name) && strcmp(paper->key[e], "sigma"))
				printf("%s%s %s", k++ ? ", " : "; paper: ", paper->key[e], paper->val[e]);
		printf("\n");
	}
	int nrun = 0, nok = 0;
	double wall = 0, longest = 0;
	for (int c = 0; c < nc; c++)
		for (int r = 0; r < nruns[c]; r++, nrun++) {
			nok += runs[c][r].ok;
			wall += runs[c][r].found ? runs[c][r].wall_s : 0;
			longest = fmax(longest, runs[c][r].found ? runs[c][r].wall_s : 0);
		}
	printf("runs: %d of %d ok, solver wall time %.0f s summed, longest %.0f s\n", nok, nrun, wall, longest);
	int pass = 0;
	for (size_t i = 0; i < ck->n; i++)
		pass += ck->c[i].pass;
	printf("checks: %d of %zu pass\n", pass, ck->n);
	for (size_t i = 0; i < ck->n; i++)
		if (!ck->c[i].pass)
			printf("  FAIL %s = %.4g (%s %g): %s\n", ck->c[i].name, ck->c[i].value,
			       ck->c[i].upper ? "<=" : ">=", ck->c[i].limit, ck->c[i].reason);
	if (peer) {
		printf("gate: %s\n", g->verdict);
		return;
	}
	printf("gate: regression (%s) %s", g->regression_enforced ? "enforced" : "not enforced",
	       g->regression_pass ? "PASS" : "FAIL");
	for (int i = 0; i < g->nfail; i++)
		printf("%s%s", i ? "; " : ": ", g->failures[i]);
	for (int i = 0; i < g->nlines; i++) {
		const struct vv_line *l = &g->lines[i];
		printf("\n  %-6s %-34s %.6g against %.6g: %+.2g, allowed %.2g (%.1f%%) %s", l->gate ? "gate" : "report",
		       l->name, l->value, l->recorded, l->diff, l->tol, 100 * l->tol / fabs(l->recorded),
		       l->gate ? (l->pass ? "pass" : "FAIL") : (l->pass ? "(within)" : "(outside)"));
	}
	if (g->consistency_measured) {
		printf("\ngate: consistency (%s) %s: max/min of the sigmas %.3f (limit %g; with the film's stress %.3f)",
		       g->consistency_enforced ? "enforced" : "not enforced", g->consistency_pass ? "PASS" : "FAIL",
		       g->consistency_ratio, g->consistency_limit, g->consistency_ratio_with_film_stress);
		for (int i = 0; i < g->nconsist; i++)
			printf("; %s", g->consist[i]);
	} else {
		printf("\ngate: consistency of the paper's benchmarks: not measured faithfully in this subset");
	}
	if (g->energy_measured)
		printf("\ngate: energy route of %s and %s (%s) %s: %s", g->energy_names[0], g->energy_names[1],
		       g->energy_enforced ? "enforced" : "not enforced", g->energy_pass ? "PASS" : "FAIL",
		       g->energy_note);
	if (g->theory_measured) {
		printf("\ngate: energy routes against the theory reference (%s) %s: %s",
		       g->theory_enforced ? "enforced" : "not enforced", g->theory_pass ? "PASS" : "FAIL",
		       g->theory_note);
		if (th->computed) {
			printf("\n  theory: energy %.5f +- %.5f, stress %.4f +- %.4f (%d starts); sigma / stress:",
			       th->energy, th->energy_se, th->stress, th->stress_se, th->starts);
			for (int i = 0; i < g->nstress; i++)
				printf(" %s %.3f", g->stress_lines[i].name, g->stress_lines[i].ratio);
		}
	}
	printf("\ngate: reproduction (%s) %s", g->reproduction_enforced ? "enforced" : "not enforced", g->verdict);
	for (int i = 0; i < g->nreason; i++)
		printf("%s%s", i ? "; " : ": ", g->reasons[i]);
	printf("\n");
}

static int row_main(int argc, char **argv)
{
	struct vv_row_opts o = { "none", 0.0, NAN, NAN, 0.0, 0.0 };
	const char *dir = NULL;
	for (int i = 2; i < argc; i++) {
		char *end = NULL;
		if (!strcmp(argv[i], "--header")) {
			printf("%s\n", vv_row_header);
			return 0;
		} else if (!strcmp(argv[i], "--measure") && i + 1 < argc) {
			o.measure = argv[++i];
		} else if (!strcmp(argv[i], "--window") && i + 1 < argc) {
			o.window = strtod(argv[++i], &end);
		} else if (!strcmp(argv[i], "--esigma") && i + 1 < argc) {
			o.esigma = strtod(argv[++i], &end);
		} else if (!strcmp(argv[i], "--uref") && i + 1 < argc) {
			o.uref = strtod(argv[++i], &end);
		} else if (!strcmp(argv[i], "--fit") && i + 2 < argc) {
			o.fit_t0 = strtod(argv[++i], &end);
			if (*end == '\0')
				o.fit_t1 = strtod(argv[++i], &end);
		} else if (argv[i][0] != '-' && !dir) {
			dir = argv[i];
		} else {
			fprintf(stderr, "vv row: bad option '%s' (see vv --help)\n", argv[i]);
			return 2;
		}
		if (end && *end != '\0') {
			fprintf(stderr, "vv row: '%s' is not a number\n", argv[i]);
			return 2;
		}
	}
	if (!dir) {
		fprintf(stderr, "vv row: no run folder (see vv --help)\n");
		return 2;
	}
	struct mpf_error err = { 0 };
	if (vv_row(dir, &o, stdout, &err)) {
		fprintf(stderr, "vv row: %s\n", err.msg);
		return 2;
	}
	return 0;
}

static int coverage_main(int argc, char **argv)
{
	const char *paths[VV_COVERAGE_MAX], *csv = NULL;
	int ng = 0;
	for (int i = 2; i < argc; i++) {
		if (!strcmp(argv[i], "--out") && i + 1 < argc)
			csv = argv[++i];
		else if (argv[i][0] == '-') {
			fprintf(stderr, "vv coverage: unknown option '%s' (vv --help)\n", argv[i]);
			return 2;
		} else if (ng < VV_COVERAGE_MAX)
			paths[ng++] = argv[i];
		else {
			fprintf(stderr, "vv coverage: at most %d results files\n", VV_COVERAGE_MAX);
			return 2;
		}
	}
	struct mpf_error err = { 0 };
	char *buf = NULL;
	size_t len = 0;
	FILE *m = open_memstream(&buf, &len);
	double pooled = NAN;
	int st = m ? vv_coverage(paths, ng, m, &pooled, &err) : mpf_fail(&err, MPF_ENOMEM, "out of memory");
	if (m)
		fclose(m);
	if (st) {
		fprintf(stderr, "vv coverage: %s\n", err.msg);
		free(buf);
		return 2;
	}
	fputs(buf, stdout);
	if (csv) {
		/* written atomically, as mpf writes its files */
		struct output_file o;
		if (output_open(&o, csv, &err) || (fputs(buf, o.f), output_commit(&o, &err))) {
			fprintf(stderr, "vv coverage: %s\n", err.msg);
			free(buf);
			return 2;
		}
	}
	free(buf);
	int pass = pooled <= VV_ERRBAR_FACTOR && pooled >= 1.0 / VV_ERRBAR_FACTOR;
	fprintf(stderr,
		"vv coverage: %d sets: the sets scatter %.2f times the errors they report (1 when right; limit: a factor %g either way): %s\n",
		ng, pooled, VV_ERRBAR_FACTOR, pass ? "PASS" : "FAIL");
	return pass ? 0 : 1;
}

int main(int argc, char **argv)
{
	if (argc < 2 || !strcmp(argv[1], "--help") || !strcmp(argv[1], "-h")) {
		usage(argc < 2 ? stderr : stdout);
		return argc < 2 ? 2 : 0;
	}
	if (!strcmp(argv[1], "row"))
		return row_main(argc, argv);
	if (!strcmp(argv[1], "coverage"))
		return coverage_main(argc, argv);
	if (!strcmp(argv[1], "study"))
		return vv_study_main(argc, argv);
	if (!strcmp(argv[1], "calibrate"))
		return vv_calibrate_main(argc, argv);
	if (!strcmp(argv[1], "stats"))
		return vv_stats_main(argc, argv);
	if (!strcmp(argv[1], "states"))
		return vv_states_main(argc, argv);
	if (!strcmp(argv[1], "variant"))
		return vv_variant_main(argc, argv);
	if (!strcmp(argv[1], "adopt"))
		return vv_adopt_main(argc, argv);
	if (!strcmp(argv[1], "settling") || !strcmp(argv[1], "protocol"))
		return vv_settling_main(argc, argv);
	if (!strcmp(argv[1], "methods"))
		return vv_methods_main(argc, argv);
	if (!strcmp(argv[1], "progress"))
		return vv_progress_main(argc, argv);
	if (!strcmp(argv[1], "cost"))
		return vv_cost_main(argc, argv);
	if (!strcmp(argv[1], "field"))
		return vv_field_main(argc, argv);
	int plan = !strcmp(argv[1], "plan"), peer = !strcmp(argv[1], "peer");
	if (!plan && !peer && strcmp(argv[1], "judge")) {
		fprintf(stderr,
			"vv: unknown command '%s' (plan, judge, peer, row, coverage, methods, study, calibrate, stats, states, variant, adopt, settling, protocol, progress, cost or field)\n",
			argv[1]);
		return 2;
	}
	const char *files[MAX_CASES], *subset = "full", *root = "out/runs", *stamps = "build/stamps";
	const char *out = "out/results.json", *paper_path = "reference/paper.ini", *gate_path = "reference/gate.ini";
	const char *record = NULL, *first_s = NULL, *real_s = NULL, *costs = NULL;
	int nc = 0;
	for (int i = 2; i < argc; i++) {
		const char **opt = !strcmp(argv[i], "--subset")         ? &subset
				   : !strcmp(argv[i], "--runs")         ? &root
				   : !strcmp(argv[i], "--stamps")       ? &stamps
				   : !strcmp(argv[i], "--out")          ? &out
				   : !strcmp(argv[i], "--paper")        ? &paper_path
				   : !strcmp(argv[i], "--gate")         ? &gate_path
				   : !strcmp(argv[i], "--record")       ? &record
				   : !strcmp(argv[i], "--first-seed")   ? &first_s
				   : !strcmp(argv[i], "--realisations") ? &real_s
				   : !strcmp(argv[i], "--costs")        ? &costs
									: NULL;
		if (opt && i + 1 < argc)
			*opt = argv[++i];
		else if (argv[i][0] == '-' || nc == MAX_CASES) {
			fprintf(stderr, "vv: bad option '%s' or more than %d cases (see vv --help)\n", argv[i],
				MAX_CASES);
			return 2;
		} else
			files[nc++] = argv[i];
	}
	if (!nc) {
		fprintf(stderr, "vv: no case files\n");
		return 2;
	}
	long first = 1, nreal = 0;
	char *end;
	if (first_s && ((first = strtol(first_s, &end, 10)) < 1 || first > 1000000 || *end || end == first_s)) {
		fprintf(stderr, "vv: --first-seed '%s': not an integer from 1 to 1000000\n", first_s);
		return 2;
	}
	if (real_s && ((nreal = strtol(real_s, &end, 10)) < 1 || nreal > VV_MAX_REAL || *end || end == real_s)) {
		fprintf(stderr, "vv: --realisations '%s': not an integer from 1 to %d\n", real_s, VV_MAX_REAL);
		return 2;
	}
	struct mpf_error err = { 0 };
	struct vv_case *vc = calloc(MAX_CASES, sizeof *vc);
	struct vv_run(*runs)[VV_MAX_RUNS] = calloc(MAX_CASES, sizeof *runs);
	struct vv_bench *b = calloc(MAX_CASES, sizeof *b);
	struct vv_checks ck = { 0 };
	struct vv_table *paper = calloc(1, sizeof *paper), *gate = calloc(1, sizeof *gate);
	int nruns[MAX_CASES], rc = 2;
	if (!vc || !runs || !b || !paper || !gate) {
		fprintf(stderr, "vv: out of memory\n");
		goto done;
	}
	/* the benchmarks of this subset; a case file whose [verify] subsets leave it out is
	   skipped (the capillary rise is not in the CI subset) */
	int kept = 0;
	for (int c = 0; c < nc; c++) {
		if (vv_case_load(&vc[kept], files[c], subset, &err))
			goto fail;
		vc[kept].first_seed = (int)first;
		if (nreal)
			vc[kept].realisations = (int)nreal;
		kept += vv_case_in_subset(&vc[kept]);
	}
	nc = kept;
	if (plan) {
		/* the default names the plan: subset, and first seed and realisations if given */
		char dflt[700];
		snprintf(dflt, sizeof dflt, "%s/plan-%s%s%s%s%s.csv", stamps, subset, first_s ? "-s" : "",
			 first_s ? first_s : "", real_s ? "-r" : "", real_s ? real_s : "");
		rc = vv_plan(stdout, vc, nc, root, stamps, costs ? costs : dflt, &err) ? 2 : 0;
		if (rc)
			goto fail;
		goto done;
	}
	if (vv_table_load(paper, paper_path, &err) || vv_table_load(gate, gate_path, &err))
		goto fail;
	char datadir[600];
	snprintf(datadir, sizeof datadir, "%s", out);
	char *slash = strrchr(datadir, '/');
	snprintf(slash ? slash + 1 : datadir, sizeof datadir - (slash ? (size_t)(slash + 1 - datadir) : 0), "data");
	if (vv_mkdirs(datadir)) {
		fprintf(stderr, "vv: cannot create %s: %s\n", datadir, strerror(errno));
		goto done;
	}
	for (int c = 0; c < nc; c++) {
		if (vv_case_runs(&vc[c], root, runs[c], &nruns[c], &err))
			goto fail;
		for (int r = 0; r < nruns[c]; r++) {
			struct mpf_error e2 = { 0 };
			if (vv_run_read(&runs[c][r], vc[c].t_end, &e2))
				snprintf(runs[c][r].message, sizeof runs[c][r].message, "%.255s", e2.msg);
			if (peer && vv_peer_derive(&vc[c], &runs[c][r], &err))
				goto fail;
		}
		snprintf(b[c].name, sizeof b[c].name, "%s", vc[c].name);
		snprintf(b[c].method, sizeof b[c].method, "%s", vc[c].method);
		if (!(b[c].run_sigma = calloc(nruns[c], sizeof(double)))) {
			fprintf(stderr, "vv: out of memory\n");
			goto done;
		}
		if (vv_method_find(vc[c].method)->judge(&vc[c], runs[c], nruns[c], datadir, &b[c], &ck, &err) ||
		    vv_check_case(&vc[c], runs[c], nruns[c], &b[c], datadir, &ck, &err))
			goto fail;
		if (peer)
			vv_peer_report(&vc[c], runs[c], nruns[c], &b[c]);
	}
	/* Are the error bars right? Pooled over every benchmark (and radius), the
	   realisations' scatter about their mean against their within-run errors: the
	   ratio sqrt(chi2 / dof) is 1 when the within-run errors describe the scatter, and
	   must lie within a factor VV_ERRBAR_FACTOR. */
	{
		int dof;
		double ratio = vv_errbar_pool(b, nc, &dof);
		/* sd: sqrt(chi2 / dof) is known to about 1 / sqrt(2 dof) of itself */
		double q = fmax(ratio, 1.0 / ratio);
		/* another code's single realisations have no scatter to hold their errors to */
		if (!peer || dof)
			vv_check_add(&ck, "all.error_bars", q, dof ? q / sqrt(2.0 * dof) : 0.0, VV_ERRBAR_FACTOR, 1,
				     "pooled over %d degrees of freedom, the realisations scatter %.2f times what "
				     "their within-run errors predict (1 when right; limit: a factor %g either way)",
				     dof, ratio, VV_ERRBAR_FACTOR);
	}
	struct vv_gate g = { 0 };
	if (peer)
		snprintf(g.verdict, sizeof g.verdict, "not applied");
	else if (vv_gate_apply(gate, paper, subset, b, nc, &ck, &g, &err))
		goto fail;
	/* the theory reference, from the first of [theory]'s benchmarks in this run */
	struct vv_theory th = { 0 };
	if (!peer && vv_word_in(vv_table_get(gate, "theory", "subsets"), subset)) {
		const char *tl = vv_table_get(gate, "theory", "benchmarks");
		double ns = vv_table_num(gate, "theory", "starts");
		for (int c = 0; c < nc && !th.computed; c++)
			if (vv_word_in(tl, vc[c].name)) {
				struct mpf_error te = { 0 };
				fprintf(stderr,
					"vv judge: the theory reference from %s (%g starts, a few seconds each) ...\n",
					vc[c].path, ns);
				if (!(ns >= 2 && ns <= 64) ||
				    vv_theory_compute(&vc[c].c, vc[c].path, (int)ns, &th, &te))
					fprintf(stderr, "vv: theory: %s\n",
						te.msg[0] ? te.msg : "gate.ini [theory] starts must be 2 to 64");
			}
	}
	if (!peer)
		vv_gate_theory(gate, subset, b, nc, &th, &g);
	if (vv_write_results(out, vc, nc, runs, nruns, b, &ck, &g, &th, paper, gate, &err)) {
		fprintf(stderr, "vv: %s\n", err.msg);
		goto done;
	}
	print_summary(vc, nc, runs, nruns, b, &ck, &g, &th, paper, peer);
	if (record) {
		FILE *f = fopen(record, "w");
		if (!f || vv_gate_record(f, gate, subset, b, nc, &ck) || fclose(f)) {
			fprintf(stderr, "vv: cannot record to %s (and gate.ini needs k_sd, rel_floor)\n", record);
			goto done;
		}
		printf("expected values recorded in %s\n", record);
	}
	rc = (g.regression_enforced && !g.regression_pass) || (g.reproduction_enforced && !g.reproduction_pass) ||
	     (g.consistency_enforced && g.consistency_measured && !g.consistency_pass) ||
	     (g.energy_enforced && g.energy_measured && !g.energy_pass) ||
	     (g.theory_enforced && g.theory_measured && !g.theory_pass);
	goto done;
fail:
	fprintf(stderr, "vv: %s\n", err.msg);
	rc = 2;
done:
	for (int c = 0; c < nc && b; c++)
		vv_bench_free(&b[c]);
	free(ck.c);
	free(vc);
	free(runs);
	free(b);
	free(paper);
	free(gate);
	return rc;
}
