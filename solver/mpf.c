/* SPDX-License-Identifier: GPL-3.0-or-later */
/* mpf: run one case of the MPF particle solver with a surface-tension model.
   The only place that prints usage and decides exit statuses. */
#include <errno.h>
#include <math.h>
#include <omp.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "amg.h"
#include "output.h"
#include "precond.h"
#include "equilibrium.h"
#include "diagnostics.h"
#include "integrator.h"
#include "sim.h"
#include "surface.h"
#include "theory.h"

#define MAX_SETS 64

static void usage(FILE *f)
{
	fprintf(f,
		"usage: mpf CASE --out DIR [--set key=value ...] [--quiet]\n"
		"       mpf CASE --lattice-gamma [--set key=value ...]\n"
		"       mpf CASE --theory [--csv | --readings [--paper FILE]] [--set key=value ...]\n"
		"       mpf --help | --models | --keys\n"
		"\n"
		"Runs one case of the 2D MPF implicit particle method (Kondo) with a surface-\n"
		"tension model, as pinned in docs/model.md, and writes into DIR:\n"
		"  series.csv   a header line, then one row per output_every: t, ekin, ep (strain\n"
		"               energy), es (surface energy), eg (gravity energy), dissipated (so\n"
		"               far), px, py, lz (momenta), rx = 2 sqrt(<(x-xc)^2>), iters (mean\n"
		"               linear-solver iterations per step), rx_edge, ry_edge (half extents),\n"
		"               xc, yc, vmax, dmin (smallest pair distance / l0), p_int, p_layer,\n"
		"               p_all (mean Eq. (6) pressure: interior, near-surface, all fluid),\n"
		"               resid, pixx, piyy, pixy (area-integrated pressure tensor: kinetic\n"
		"               + pair virial of the surface and Eq. (6) forces), pm_int (mean\n"
		"               mechanical pressure of the interior particles, from the virial),\n"
		"               ry = 2 sqrt(<(y-yc)^2>) (a drop's area is pi (rx^2 + ry^2) / 4),\n"
		"               emech, etotal (= emech + dissipated), n_int, n_surf\n"
		"  snap_NNNNNN.vtk  particle snapshots (fields type, surface, interior, pressure,\n"
		"               eps, rho_s, p_s, e_s, p_mech, velocity) in legacy VTK (ParaView)\n"
		"               every snapshot_every, and always initial.vtk and final.vtk (also written after a failure)\n"
		"  run.json     status, message, wall time, particles, steps, lattice constants,\n"
		"               share of time in neighbour search, forces and the implicit solve\n"
		"  case.txt     every case key as resolved\n"
		"Each file is written as NAME.tmpPID and renamed when complete; series.csv,\n"
		"final.vtk and run.json (written last) appear only when the run ends.\n"
		"\n"
		"Options:\n"
		"  --out DIR         output folder (created)\n"
		"  --set key=value   override a case key (repeatable; for a repeatable shape key\n"
		"                    the first --set replaces the file's list)\n"
		"  --quiet           no progress line (it is shown only when stderr is a terminal)\n"
		"  --models          list the surface-tension models\n"
		"  --keys            list the case keys\n"
		"  --lattice-gamma   print (alone on stdout) gamma_1, the sigma of a flat (10) face\n"
		"                    of the frozen square lattice at unit strength: the surface\n"
		"                    energy per length at pair_strength = 1 (pairwise, tm), the\n"
		"                    colour jump a face carries at csf_sigma = 1 (csf); strength =\n"
		"                    sigma / gamma_1 calibrates the model; runs nothing\n"
		"  --theory          print the sigma each model's formulas imply (docs/theory.md):\n"
		"                    continuum, frozen (10) and (11) faces, relaxed and\n"
		"                    reconstructed (10) faces, each with its formula; no dynamics;\n"
		"                    --csv: model,reference,sigma lines only, for scripts\n"
		"  --readings        with --theory: the many-body model's sigma under each open\n"
		"                    reading of the seed; --paper FILE ([band], e.g.\n"
		"                    reference/paper.ini) marks the values inside the paper's band\n"
		"Threads: one unless OMP_NUM_THREADS is set; results are identical for any\n"
		"thread count. The implicit solve is dominated by a serial sparse Cholesky\n"
		"factorisation, and on a shared 2-core machine OpenMP barriers lose more than\n"
		"threads gain (measured: a unit test took 55 s on 2 threads, 1.5 s on 1).\n"
		"Exit status: 0 success, 1 usage, 2 bad case, 3 run failed (NaN, no convergence,\n"
		"particle out of the domain; output up to the failure is kept).\n"
		"\nCase keys (file lines 'key = value', '#' comments, 'include = FILE'):\n");
	case_print_keys(f);
}

static void json_string(FILE *f, const char *s)
{
	fputc('"', f);
	for (; *s; s++) {
		if (*s == '"' || *s == '\\')
			fprintf(f, "\\%c", *s);
		else if ((unsigned char)*s < 0x20)
			fprintf(f, "\\u%04x", *s);
		else
			fputc(*s, f);
	}
	fputc('"', f);
}

struct run_end {
	const char *watch; /* end_watch, NULL: none */
	int settled;
	double t_settled; /* start of the averaging window */
};

static void write_run_json(const char *dir, const struct sim *s, const char *casefile, int status, const char *msg,
			   double wall, double dt_limit, const struct run_end *re)
{
	char path[4096];
	snprintf(path, sizeof path, "%s/run.json", dir);
	struct output_file o;
	if (output_open(&o, path, NULL))
		return;
	FILE *f = o.f;
	double tot = s->tm.neighbour + s->tm.forces + s->tm.solve;
	fprintf(f, "{\n  \"case\": ");
	json_string(f, casefile);
	fprintf(f, ",\n  \"name\": ");
	json_string(f, s->c.name);
	fprintf(f, ",\n  \"status\": \"%s\",\n  \"message\": ", status ? "failed" : "ok");
	json_string(f, msg);
	fprintf(f,
		",\n  \"wall_s\": %.4f,\n  \"particles\": %zu,\n  \"fluid\": %zu,\n  \"steps\": %ld,\n"
		"  \"t\": %.9g,\n  \"threads\": %d,\n",
		wall, s->P.n, s->P.nf, s->step, s->t, omp_get_max_threads());
	if (re->watch) {
		fprintf(f, "  \"end_watch\": \"%s\",\n  \"end\": \"%s\",\n  \"t_settled\": ", re->watch,
			re->settled ? "settled" : "t_end");
		if (isfinite(re->t_settled))
			fprintf(f, "%.9g,\n", re->t_settled);
		else
			fprintf(f, "null,\n");
	} else
		fprintf(f, "  \"end\": \"t_end\",\n");
	fprintf(f, "  \"us_per_particle_step\": %.5g,\n  \"mean_iterations\": %.5g,\n",
		s->step ? 1e6 * tot / ((double)s->step * s->P.nf) : 0.0,
		s->step ? (double)s->iters_total / s->step : 0.0);
	fprintf(f, "  \"time_share\": {\"neighbour\": %.4f, \"forces\": %.4f, \"solve\": %.4f},\n",
		tot > 0 ? s->tm.neighbour / tot : 0, tot > 0 ? s->tm.forces / tot : 0, tot > 0 ? s->tm.solve / tot : 0);
	{
		/* milliseconds per step of each part (struct timing) */
		double k = s->step ? 1e3 / s->step : 0.0,
		       pre = s->tm.assembly + s->tm.analysis + s->tm.factorisation + s->tm.triangular;
		fprintf(f,
			"  \"ms_per_step\": {\"total\": %.4g, \"neighbour_search\": %.4g, \"fields\": %.4g, "
			"\"forces\": %.4g, \"assembly\": %.4g, \"analysis\": %.4g, \"factorisation\": %.4g, "
			"\"triangular_solves\": %.4g, \"krylov\": %.4g},\n",
			k * tot, k * s->tm.search, k * (s->tm.neighbour - s->tm.search), k * s->tm.forces,
			k * s->tm.assembly, k * s->tm.analysis, k * s->tm.factorisation, k * s->tm.triangular,
			k * (s->tm.solve - pre));
		fprintf(f, "  \"neighbour_builds\": %ld,\n", s->nl.builds);
	}
	fprintf(f, "  \"preconditioner\": \"%s\",\n", precond_name(s->precond));
	fprintf(f, "  \"preconditioner_factorisations\": %ld,\n", woodbury_factorisations(s->pc));
	fprintf(f, "  \"factorisation\": \"%s\",\n  \"blas\": \"%s\",\n", precond_factor_name(s->precond, s->factor),
		precond_blas());
	fprintf(f, "  \"inner_iterations\": %.4g,\n", woodbury_inner_iterations(s->pc));
	if (s->c.integrator == INTEG_FULL_IMPLICIT)
		fprintf(f,
			"  \"newton\": \"%s\",\n  \"newton_steps_per_step\": %.5g,\n  \"newton_residual_max\": %.4g,\n",
			s->c.newton == NEWTON_LINEAR ? "linear" : "full",
			s->step ? (double)s->newton_total / s->step : 0.0, s->residual_max);
	fprintf(f,
		"  \"N0\": %.12g,\n  \"M0\": %.12g,\n  \"Ns0\": %.12g,\n  \"Cn\": %.12g,\n"
		"  \"kappa\": %.12g,\n  \"lambda\": %.12g,\n  \"rho0\": %.12g,\n  \"dt_limit_surface\": %.6g,\n",
		s->k.N0, s->k.M0, s->k.Ns0, s->k.Cn, s->c.kappa, s->c.lambda, s->k.rho0, dt_limit);
	fprintf(f, "  \"integrator\": \"%s\",\n  \"surface_model\": \"%s\",\n  \"linear_solver\": \"%s\"\n}\n",
		s->integ ? s->integ->name : "?", s->st ? s->st->name : "?", s->ls ? s->ls->name : "?");
	output_commit(&o, NULL);
}

int main(int argc, char **argv)
{
	const char *casefile = NULL, *out = NULL;
	const char *sets[MAX_SETS];
	int nsets = 0, quiet = 0, lattice_gamma = 0, theory = 0, readings = 0, csv = 0;
	const char *paper = NULL;
	for (int i = 1; i < argc; i++) {
		if (!strcmp(argv[i], "--help") || !strcmp(argv[i], "-h")) {
			usage(stdout);
			return 0;
		} else if (!strcmp(argv[i], "--models")) {
			for (const struct surface_model *const *m = surface_model_list(); *m; m++)
				printf("%-12s %s\n", (*m)->name, (*m)->doc);
			return 0;
		} else if (!strcmp(argv[i], "--keys")) {
			case_print_keys(stdout);
			return 0;
		} else if (!strcmp(argv[i], "--out") && i + 1 < argc) {
			out = argv[++i];
		} else if (!strcmp(argv[i], "--set") && i + 1 < argc) {
			if (nsets == MAX_SETS) {
				fprintf(stderr, "mpf: at most %d --set options\n", MAX_SETS);
				return 1;
			}
			sets[nsets++] = argv[++i];
		} else if (!strcmp(argv[i], "--quiet")) {
			quiet = 1;
		} else if (!strcmp(argv[i], "--lattice-gamma")) {
			lattice_gamma = 1;
		} else if (!strcmp(argv[i], "--theory")) {
			theory = 1;
		} else if (!strcmp(argv[i], "--readings")) {
			readings = 1;
		} else if (!strcmp(argv[i], "--csv")) {
			csv = 1;
		} else if (!strcmp(argv[i], "--paper") && i + 1 < argc) {
			paper = argv[++i];
		} else if (argv[i][0] == '-') {
			fprintf(stderr, "mpf: unknown or incomplete option '%s' (see mpf --help)\n", argv[i]);
			return 1;
		} else if (!casefile) {
			casefile = argv[i];
		} else {
			fprintf(stderr, "mpf: more than one case file ('%s', '%s')\n", casefile, argv[i]);
			return 1;
		}
	}
	if (!casefile || (!out && !lattice_gamma && !theory)) {
		fprintf(stderr, "mpf: need a case file and --out DIR (see mpf --help)\n");
		return 1;
	}
	if (!getenv("OMP_NUM_THREADS"))
		omp_set_num_threads(1);
	struct mpf_error err = { 0 };
	struct case_params c;
	case_defaults(&c);
	if (case_load(&c, casefile, sets, nsets, &err)) {
		fprintf(stderr, "mpf: %s\n", err.msg);
		return 2;
	}
	if (lattice_gamma) {
		double g;
		if (surface_lattice_gamma(&c, &g, &err)) {
			fprintf(stderr, "mpf: %s: %s\n", casefile, err.msg);
			return 2;
		}
		printf("%.17g\n", g);
		return 0;
	}
	if (theory) {
		double band[2];
		if ((paper && theory_band_load(paper, band, &err)) || theory_print(stdout, &c, csv, &err) ||
		    (readings && !csv && theory_print_readings(stdout, &c, paper ? band : NULL, &err))) {
			fprintf(stderr, "mpf: %s: %s\n", casefile, err.msg);
			/* a bad case or band file, else a computation that failed (as a run's) */
			return err.code == MPF_EINPUT || err.code == MPF_EIO ? 2 : 3;
		}
		return 0;
	}
	struct sim s;
	double w0 = omp_get_wtime();
	if (sim_init(&s, &c, &err)) {
		fprintf(stderr, "mpf: %s: %s\n", casefile, err.msg);
		sim_free(&s);
		amg_stop();
		return 2;
	}
	/* hypre needs MPI; start it only for a run that uses it (MPI_Init is ~0.4 s) */
	if (s.precond == PRECOND_WOODBURY_AMG && amg_start(&err)) {
		fprintf(stderr, "mpf: %s\n", err.msg);
		sim_free(&s);
		amg_stop();
		return 2;
	}
	if (output_mkdirs(out)) {
		fprintf(stderr, "mpf: cannot create output folder '%s': %s\n", out, strerror(errno));
		sim_free(&s);
		amg_stop();
		return 2;
	}
	char path[4096];
	snprintf(path, sizeof path, "%s/case.txt", out);
	struct output_file cf;
	if (output_open(&cf, path, NULL) == MPF_OK) {
		case_write(&s.c, cf.f);
		output_commit(&cf, NULL);
	}
	double dtl = s.st->dt_limit(&s);
	if (c.dt > dtl)
		fprintf(stderr, "mpf: warning: dt = %g exceeds the surface model's explicit limit %.3g\n", c.dt, dtl);
	/* series.csv.tmpPID while the run goes on; series.csv, final.vtk and last run.json
	   (the make target) appear only at its end, so a killed run is redone by make */
	snprintf(path, sizeof path, "%s/series.csv", out);
	struct output_file so;
	if (output_open(&so, path, &err)) {
		fprintf(stderr, "mpf: %s\n", err.msg);
		sim_free(&s);
		amg_stop();
		return 2;
	}
	FILE *series = so.f;
	output_series_header(series);
	struct diag d;
	sim_diagnose(&s, &d);
	d.iters = 0;
	output_series_row(series, &d);
	snprintf(path, sizeof path, "%s/initial.vtk", out);
	int st = output_vtk(&s, path, &err);

	long nsteps = lround(c.t_end / c.dt);
	long out_every = lround(c.output_every / c.dt), snap_every = lround(c.snapshot_every / c.dt);
	if (out_every < 1)
		out_every = 1;
	/* the adaptive end of a static run (solver/equilibrium.h), fed with every series row */
	struct eq_end ee;
	int watch = c.end_watch, ended = 0;
	if (watch && eq_end_init(&ee, c.end_window, out_every * c.dt, c.settle_until)) {
		fprintf(stderr, "mpf: %s: end_window %g is shorter than three output rows\n", casefile, c.end_window);
		st = MPF_EINPUT;
	}
	int progress = !quiet && isatty(2);
	long iters_at_row = 0;
	double last_progress = 0.0;
	for (long k = 1; k <= nsteps && !st; k++) {
		st = sim_step(&s, &err);
		if (st)
			break;
		if (k % out_every == 0 || k == nsteps) {
			sim_diagnose(&s, &d);
			long since = k % out_every == 0 ? out_every : k % out_every;
			d.iters = (double)(s.iters_total - iters_at_row) / since;
			iters_at_row = s.iters_total;
			output_series_row(series, &d);
			if (watch) {
				double y = watch == 1   ? d.pm_int
					   : watch == 2 ? d.piyy - d.pixx
							: sim_level_difference(&s, c.end_columns, c.end_level_above);
				int e = eq_end_push(&ee, d.t, y);
				if (e < 0)
					st = mpf_fail(&err, MPF_ENOMEM, "out of memory (end_watch)");
				ended = e > 0;
			}
		}
		if (snap_every > 0 && k % snap_every == 0) {
			snprintf(path, sizeof path, "%s/snap_%06ld.vtk", out, k);
			double vir[3];
			sim_fields(&s, vir);
			st = output_vtk(&s, path, &err);
		}
		double now = omp_get_wtime();
		if (progress && (now - last_progress > 0.5 || k == nsteps)) {
			double el = now - w0, eta = el / k * (nsteps - k);
			fprintf(stderr, "\r%s: t = %.3f / %.3f  step %ld / %ld  iters %d  %.0f s, eta %.0f s   ",
				c.name, s.t, c.t_end, k, nsteps, s.lres.iterations, el, eta);
			last_progress = now;
		}
		if (ended)
			break;
	}
	if (progress)
		fprintf(stderr, "\n");
	struct mpf_error e1 = { 0 };
	if (output_commit(&so, &e1))
		fprintf(stderr, "mpf: %s\n", e1.msg);
	/* the final state, after a failure too: it shows where the run broke */
	double vir[3];
	sim_fields(&s, vir);
	snprintf(path, sizeof path, "%s/final.vtk", out);
	struct mpf_error e2 = { 0 };
	output_vtk(&s, path, &e2);
	double wall = omp_get_wtime() - w0;
	/* how the run ended: at t_end, or settled by end_watch (its averaging window) */
	struct run_end re = { .watch = watch ? case_enum_name("end_watch", watch) : NULL,
			      .settled = ended,
			      .t_settled = watch && ended ? ee.t_settled : NAN };
	write_run_json(out, &s, casefile, st, st ? err.msg : "", wall, dtl, &re);
	if (watch)
		eq_end_free(&ee);
	if (st)
		fprintf(stderr, "mpf: %s: run failed: %s\n", casefile, err.msg);
	sim_free(&s);
	amg_stop();
	return st ? 3 : 0;
}
