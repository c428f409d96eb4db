/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The V&V harness: cases are data (a case file's [verify] section), one
   generic runner plans the solver runs as make targets, and one judge reads the run
   folders, estimates sigma with the benchmark's method, runs the checks and applies
   the gate. Library functions return MPF_OK or an MPF_E* code with a message in a
   struct mpf_error (solver/status.h); only verify/vv.c's main() and the commands it
   hands over to (the *_main functions) print and decide exit statuses. */
#ifndef VV_H
#define VV_H

#include <stddef.h>
#include <stdio.h>

#include "case.h"
#include "data.h"
#include "equilibrium.h"
#include "status.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

#define VV_MAX_RADII    16
#define VV_MAX_REAL     12
#define VV_MAX_VARIANTS 4
#define VV_MAX_SETS     12
#define VV_MAX_RUNS     (VV_MAX_RADII * VV_MAX_REAL + VV_MAX_VARIANTS)

/* An extra run beside the realisations: a name and case overrides. */
struct vv_variant {
	char name[32];
	char sets[VV_MAX_SETS][128];
	int nsets;
};

/* A benchmark: the solver's case plus the harness's [verify] section. */
struct vv_case {
	char path[512], name[64]; /* case file, benchmark name (the file's stem) */
	char subset[8];           /* "full" or "ci" */
	char subsets[32];         /* the subsets this benchmark belongs to ("full ci") */
	char method[32];          /* analysis, from the registry (vv_method_find) */
	char data_name[64];       /* stem of the figure-data files in out/data */
	char checks[256];         /* names of the checks that apply, blank separated */
	char galilean[32];        /* extra variant whose sigma must equal realisation 1's */
	char known[8][256];       /* "check text": why a check is known to fail */
	int nknown;
	int realisations;
	int first_seed;             /* realisation k has seed first_seed + k - 1 (vv --first-seed; 1) */
	double perturb;             /* round-off perturbation of the sites, units of l0 */
	double radii[VV_MAX_RADII]; /* disk radii (fluid_disk = cx cy R); none: one run */
	int nradii;
	double t_end;                                   /* of the runs (default: the case's t_end) */
	double snapshot_every;                          /* of the runs (default: the case's snapshot_every) */
	double fit_t0, fit_t1;                          /* oscillation: fit window */
	double avg_window;                              /* static benchmarks: average over the last avg_window */
	double inner_gap[2], outer_gap[2], wall_margin; /* menisci */
	/* another code's runs (docs/foreign.md): the sigma it was given (NaN: none) and the
	   density of the fluid around its drop (0: a free drop, as the suite's) */
	double sigma_input, rho_outer;
	struct vv_variant variant[VV_MAX_VARIANTS];
	int nvariants;
	struct case_params c; /* the solver's reading of the same file */
};

/* One solver run: its folder and command, and what its run.json says. */
struct vv_run {
	char variant[96], dir[640];
	double radius;                   /* NAN when the case has no radii */
	int seed, extra;                 /* extra: 1 + index of the variant, 0 for a realisation */
	int k;                           /* realisation 1..K (a variant: 1, the realisation it copies) */
	char sets[VV_MAX_SETS + 5][160]; /* run_sets: up to 5, then the variant's */
	int nsets;
	int found, ok;    /* run.json read; status ok and t reached t_end (or settled) */
	int settled_end;  /* ended by the solver's equilibrium rule (end_watch) */
	double t_settled; /* then the start of its averaging window */
	double wall_s, t;
	long particles, fluid, steps;
	char message[256];
};

/* --- cases (vv_case.c) and plans (vv_plan.c) --- */
/* The case file and its [verify] section for the subset ("full" or "ci"); an error
   names the file (and its line and key where it has them). */
int vv_case_load(struct vv_case *vc, const char *path, const char *subset, struct mpf_error *err);
/* The same from the file's text (tests, make fuzz); name stands for the file: in
   messages, and includes resolve from its folder. */
int vv_case_load_text(struct vv_case *vc, const char *text, const char *name, const char *subset,
		      struct mpf_error *err);
int vv_case_has_check(const struct vv_case *vc, const char *check);
/* Whether word is one of the blank-separated words of list (NULL list: no). */
int vv_word_in(const char *list, const char *word);
/* Whether the case's [verify] subsets name the subset it was loaded for. */
int vv_case_in_subset(const struct vv_case *vc);
/* The runs of a case, in a fixed order: radius-major, then realisation; extras last. */
int vv_case_runs(const struct vv_case *vc, const char *root, struct vv_run *runs, int *nruns, struct mpf_error *err);
/* A makefile fragment with one target per run (stamps of the resolved parameters go
   to stampdir, rewritten only when they change) and one target per benchmark; the
   runs' costs go to the CSV costs (vv_plan_costs_write), which the fragment's progress
   lines read. */
int vv_plan(FILE *f, struct vv_case *cases, int ncases, const char *root, const char *stampdir, const char *costs,
	    struct mpf_error *err);

/* --- the progress of make verify (vv_progress.c) --- */
/* One planned run: case/variant, its run.json and its parameter stamp, and the
   particle-steps it is expected to cost. */
struct vv_plan_cost {
	const char *run, *target, *stamp;
	double cost;
};
/* The plan's CSV (run,target,stamp,particle_steps), written atomically. */
int vv_plan_costs_write(const char *path, const char *subset, const struct vv_plan_cost *rows, int n,
			struct mpf_error *err);
/* What the state file says: the start's time, pending runs and their particle-steps,
   the runs done since and their particle-steps. */
/* the cases a progress count keeps apart */
#define VV_PROGRESS_CASES 32
/* total: the particle-steps expected in all (those done, and the rest at each case's rate
   so far, verify/vv_progress.c); done: those the finished runs took; timed_steps and
   timed_wall: the particle-steps and wall time of the finished runs whose run.json gives
   both; jobs: the runs make runs at once */
struct vv_progress {
	long t0, runs, ndone;
	double total, done, timed_steps, timed_wall;
	int jobs;
};
/* start: the pending runs of the plan costs that make's goals count (verify-<case>:
   that case's runs only) into a new state file; "verify: N solver runs to do, ..."
   when there are any. */
int vv_progress_start(const char *costs, const char *state, char *const *goals, int ngoals, long now, FILE *out,
		      struct mpf_error *err);
/* done: run's cost from the plan and what its run.json says it took (particle-steps,
   wall time) appended to the state, then its progress line; jobs: the runs make runs at
   once (vv progress done reads -jN from MAKEFLAGS). */
int vv_progress_done(const char *costs, const char *state, const char *run, long now, int jobs, FILE *out,
		     struct mpf_error *err);
int vv_progress_read(const char *state, struct vv_progress *p, struct mpf_error *err);
/* "verify: K of N runs done, P% of the particle-steps, S s spent, about L s left (run)" */
void vv_progress_line(const struct vv_progress *p, long now, const char *run, FILE *out);
/* --- what the runs cost (vv_cost.c) --- */
/* The Markdown table of the runs root/<case>/<variant>/run.json: particles, steps,
   particle-steps (fluid particles x steps, to 3 digits), wall time and microseconds per
   particle-step, the most particle-steps first, then the totals. */
int vv_cost_table(const char *root, FILE *out, struct mpf_error *err);
/* The member key (object.member for a nested one) of the JSON file path, as the file
   writes it, and a newline; MPF_EINPUT when there is none. */
int vv_field(const char *path, const char *key, FILE *out, struct mpf_error *err);
/* vv cost [RUNS], vv field FILE KEY: the commands (field: exit 1 when the key is absent) */
int vv_cost_main(int argc, char **argv);
int vv_field_main(int argc, char **argv);

/* vv progress start|done ...: the command (exit 0 unless the usage is wrong: a
   progress line that cannot be made says why on stderr and fails no run) */
int vv_progress_main(int argc, char **argv);

/* --- run folders (vv_io.c); the files themselves are read by data/ (data.h) --- */
/* run.json into r (found, ok: status ok and t reached t_end, or the t_end of the run's own
   settings, a variant's); an error names the file */
int vv_run_read(struct vv_run *r, double t_end, struct mpf_error *err);
/* mkdir -p; 0 or -1 with errno */
int vv_mkdirs(const char *path);
/* whether dir/name is a regular file */
int vv_has_file(const char *dir, const char *name);
/* dir/case.txt, the run's own case */
int vv_case_read(const char *dir, struct data_case *dc, struct mpf_error *err);
/* a drop's radius sqrt(N l0^2 / pi): N fluid particles from dir/run.json, l0 from its case */
int vv_drop_radius(const char *dir, double *R, struct mpf_error *err);

/* --- results --- */
/* Named values of a benchmark, kept in insertion order for results.json. */
struct vv_item {
	char key[40];
	int kind; /* 0 number, 1 array, 2 string */
	double v, *a;
	size_t n;
	char *s;
};
struct vv_bench {
	char name[64], method[32];
	/* mean over the realisations, its standard error (vv_combine), sd over realisations */
	double sigma, sigma_err, sigma_spread;
	/* what a redraw of the realisations (another seed set, or a change of round-off)
	   moves sigma by: its standard error and degrees of freedom (INFINITY when the
	   within-run errors are the larger); the regression gate's (vv_gate.c) */
	double redraw_se, redraw_dof;
	/* the realisations' scatter against their within-run errors: chi-square and its
	   degrees of freedom (0: not available), pooled over groups (radii) */
	double scatter_chi2;
	int scatter_dof;
	double sigma_k[VV_MAX_REAL];
	int nk;
	double *run_sigma; /* per run (NAN where a run gives none) */
	char summary[512]; /* the one-line summary after the name */
	struct vv_item *it;
	size_t nit, cap;
};
int vv_put(struct vv_bench *b, const char *key, double v);
int vv_put_array(struct vv_bench *b, const char *key, const double *a, size_t n);
int vv_put_text(struct vv_bench *b, const char *key, const char *fmt, ...) __attribute__((format(printf, 3, 4)));
const struct vv_item *vv_get(const struct vv_bench *b, const char *key);
void vv_bench_free(struct vv_bench *b);
/* sigma = mean of sigma_k, sigma_spread = their sd (0 for one) */
void vv_bench_realisations(struct vv_bench *b);

struct vv_check {
	char name[96];
	int pass, upper;         /* upper: pass when value <= limit (else value >= limit) */
	int count;               /* value counts realisations, radii or runs: failing, it is
					  recorded as "fail" and held to failing (vv_gate.c) */
	double value, limit, sd; /* sd over realisations (0 when deterministic) */
	char reason[768];
};
struct vv_checks {
	struct vv_check *c;
	size_t n, cap;
};
/* The Galilean check's value from the times at which the translated copy and
   realisation 2 part from realisation 1 (INFINITY: never within the run; NaN: no
   run): t_perturbed / t_translated, 0 when the copy never parts; it passes at most 1. */
double vv_galilean_value(double t_translated, double t_perturbed);
/* Add a check; pass is decided here from value, limit and upper (NaN fails). */
struct vv_check *vv_check_add(struct vv_checks *ck, const char *name, double value, double sd, double limit, int upper,
			      const char *fmt, ...) __attribute__((format(printf, 7, 8)));

/* --- the error model and shared pieces of the methods (vv_stats.c) --- */
/* The equilibrium rule of the static benchmarks, fixed before any sigma was
   looked at: over the averaging window, the drift (least-squares slope times the
   window) of the observable is at most VV_DRIFT_SE of its own standard errors (not
   detectable in the noise) or at most VV_DRIFT_REL of the mean (negligible). For
   samples spread evenly over the window the drift's standard error is sqrt(12) times
   that of the mean, correlation included (the same block factor scales both). */
#define VV_DRIFT_SE  EQ_DRIFT_SE /* solver/equilibrium.h: the one rule */
#define VV_DRIFT_REL EQ_DRIFT_REL
struct vv_mean {
	double mean, se, sd, erms, chi2; /* erms: rms of the within-run errors */
	int n, dof;
};
/* x_k with within-run errors e_k (NaN: none): se = sqrt(max(sd^2, erms^2) / n);
   chi2 = sum (x_k - mean)^2 / e_k^2 with n - 1 dof (NaN unless every e_k is known). */
void vv_combine(const double *x, const double *e, int n, struct vv_mean *m);
void vv_put_mean(struct vv_bench *b, const struct vv_mean *m);
/* The degrees of freedom of m's standard error: n - 1 where the realisations' scatter
   decides it, INFINITY where their within-run errors do (NaN without data). */
double vv_mean_dof(const struct vv_mean *m);
/* KEY_redraw_se and KEY_redraw_dof: what a redraw moves another estimate (sigma_energy) by */
int vv_put_redraw(struct vv_bench *b, const char *key, double se, double dof);
/* The equilibrium rule's verdict: the rule as text, the check <case>.equilibrium
   (nbad of n units did not meet it) and a caveat when any did not. */
void vv_equilibrium_report(const struct vv_case *vc, struct vv_bench *b, struct vv_checks *ck, const char *what,
			   const char *units, int nbad, int n);
double vv_mean(const double *a, int n, double *sd);
/* Indices [i0, i1) of the samples with t in [t0, t1]. */
void vv_window(const double *t, size_t n, double t0, double t1, size_t *i0, size_t *i1);
/* Least-squares slope of y(t) times the span of t (NaN for fewer than 3 samples). */
double vv_drift(const double *t, const double *y, size_t n);
int vv_settled(double drift, double se, double mean);
/* Statistical inefficiency g = 1 + 2 sum_k rho_k of a series (residuals of a fit):
   the factor by which correlation inflates a variance computed as if white. */
double vv_inefficiency(const double *r, size_t n);
/* A time average over [t0, t1]: mean, block-averaged standard error, drift, settled. */
struct vv_tavg {
	double mean, se, drift;
	size_t n;
	int settled;
};
int vv_time_average(const double *t, const double *y, size_t n, double t0, double t1, struct vv_tavg *a);
/* dir/series.csv with the columns named in cols (an error naming a missing one, or fewer
   than min_rows rows: 2 or 0); vv_series_cols: of a run, at least two rows */
int vv_series_read(const char *dir, struct data_series *s, const char *const *names, const double **cols, int ncols,
		   size_t min_rows, struct mpf_error *err);
/* series.csv's columns by name; a name with a leading '?' is optional (NULL when the
   file has no such column: another code's runs lack the suite's own energies) */
int vv_series_cols(const struct vv_run *r, struct data_series *s, const char *const *names, const double **cols,
		   int ncols, struct mpf_error *err);
FILE *vv_data_open(const char *datadir, const char *name, const char *suffix, struct mpf_error *err);

/* --- the benchmark methods (vv_bench.c), a registry like the solver's models --- */
struct vv_method {
	const char *name, *doc;
	int (*judge)(const struct vv_case *vc, struct vv_run *runs, int nruns, const char *datadir, struct vv_bench *b,
		     struct vv_checks *ck, struct mpf_error *err);
};
const struct vv_method *vv_method_find(const char *name);
/* One run's x radius y(t) fitted over [t0, t1] as the oscillation benchmark does:
   sigma and its error (fit covariance inflated by the residuals' inefficiency), the
   period; returns the fit's status (FIT_* of fit.h, 0 ok). */
int vv_oscillation_fit(const double *t, const double *y, size_t n, double t0, double t1, double rho, double R,
		       double *sigma, double *err, double *period);
int vv_judge_oscillation(const struct vv_case *vc, struct vv_run *runs, int nruns, const char *datadir,
			 struct vv_bench *b, struct vv_checks *ck, struct mpf_error *err);
/* fit_line (fit.h) weighted by w = 1/sd^2, its errors scaled by sqrt(chi2/dof) where that
   exceeds 1 (the Birge ratio: a lack of fit the weights do not know); the capillary
   pressure's line and the methods study's bulk lines */
struct fit_line;
int vv_fit_line_birge(const double *x, const double *y, const double *w, size_t n, struct fit_line *fl);
int vv_judge_laplace(const struct vv_case *vc, struct vv_run *runs, int nruns, const char *datadir, struct vv_bench *b,
		     struct vv_checks *ck, struct mpf_error *err);
int vv_judge_menisci(const struct vv_case *vc, struct vv_run *runs, int nruns, const char *datadir, struct vv_bench *b,
		     struct vv_checks *ck, struct mpf_error *err);
int vv_judge_film(const struct vv_case *vc, struct vv_run *runs, int nruns, const char *datadir, struct vv_bench *b,
		  struct vv_checks *ck, struct mpf_error *err);

/* Pure pieces, unit-tested in tests/test_vv.c. */
/* Eq. (12) generalised to mode n = 2 in 2D: sigma = rho R^3 (omega^2 + gamma^2) / 6,
   the error propagated from the (uncorrelated) errors of omega and gamma. */
/* Eq. (12), mode 2 in 2D: sigma from omega_0^2, and the undamped period 2 pi / omega_0
   of a given sigma (NaN unless sigma, rho and R are positive) */
double vv_eq12_sigma(double omega0_sq, double rho, double R);
double vv_eq12_period(double sigma, double rho, double R);
void vv_sigma_oscillation(double rho, double R, double omega, double err_omega, double gamma, double err_gamma,
			  double *sigma, double *err);
/* Largest rise of e above its running minimum (0 for a non-increasing e). */
double vv_max_rise(const double *e, size_t n);
/* Largest |de/dt| by forward differences. */
double vv_max_rate(const double *t, const double *e, size_t n);
/* Largest |a_i - a_0|. */
double vv_max_drift(const double *a, size_t n);

/* --- another code's runs (vv_peer.c, docs/foreign.md) --- */
/* Snapshot types of a foreign run: the benchmark's fluid, walls, another fluid (the
   phase around a two-phase code's drop: not part of the benchmark's fluid) */
enum { VV_PEER_FLUID = 0, VV_PEER_WALL = 1, VV_PEER_OTHER = 2 };
/* The free-surface and interior flags of a snapshot's points by the solver's rule
   (sim_flags_of on rho_s of the case's kernel), for the points of the case's fluid and
   walls; 0 elsewhere. surface and interior (NULL: not wanted) hold s->n each, as 0 or 1
   (the snapshot fields' representation). */
int vv_peer_flags(const struct vv_case *vc, const struct data_snap *s, const double *type, double *surface,
		  double *interior, struct mpf_error *err);
/* Makes a foreign run folder a suite run folder: checks what the case's method needs
   (an error names the missing file or field), writes series.csv from the snapshots
   with the solver's own functions, and takes particles and fluid from them. A folder of
   the suite's own solver (with mpf's case.txt) is left as it is. */
int vv_peer_derive(const struct vv_case *vc, struct vv_run *r, struct mpf_error *err);
/* What a foreign judgement adds (nothing for the suite's own runs): the input sigma and
   the ratio to it, the period the input implies (oscillation), the routes that are not
   applicable. */
void vv_peer_report(const struct vv_case *vc, const struct vv_run *runs, int nruns, struct vv_bench *b);

/* --- checks from the solver library and the run folders (vv_check.c) --- */
int vv_check_case(const struct vv_case *vc, struct vv_run *runs, int nruns, const struct vv_bench *b,
		  const char *datadir, struct vv_checks *ck, struct mpf_error *err);

/* --- the reference tables (vv_table.c) and the gate (vv_gate.c) --- */
#define VV_MAX_ENTRIES 256
struct vv_table { /* "[section] key = value" of a reference file */
	int n;
	char sec[VV_MAX_ENTRIES][32], key[VV_MAX_ENTRIES][64], val[VV_MAX_ENTRIES][128];
};
/* A reference file (a file named gate.ini: only the gate's keys); an error names the
   file (and its line where it has one). */
int vv_table_load(struct vv_table *t, const char *path, struct mpf_error *err);
/* The same from the file's text (tests, make fuzz); name stands for the file. */
int vv_table_load_text(struct vv_table *t, const char *text, const char *name, struct mpf_error *err);
const char *vv_table_get(const struct vv_table *t, const char *sec, const char *key);
double vv_table_num(const struct vv_table *t, const char *sec, const char *key);

/* The realisations' scatter against their within-run errors, pooled: within this
   factor either way the error bars are called right. */
#define VV_ERRBAR_FACTOR 1.5
/* One estimate line of the regression gate: a gate line, or one reported beside the
   gate because a redraw alone moves it by more than max_rel (vv_gate.c). */
struct vv_line {
	char name[96];
	int gate, pass;
	double value, recorded, diff, tol; /* tol = k(nu) sqrt(se_rec^2 + se_new^2) */
	double se_rec, se_new, nu, k;
};
#define VV_MAX_LINES 32
struct vv_gate {
	int regression_pass, reproduction_pass;
	/* the reproduction's max/min of the listed sigmas (NaN: none) and whether every
	   listed sigma lies in the band and that ratio within its limit */
	double reproduction_ratio;
	int band_pass, ratio_pass;
	struct vv_line lines[VV_MAX_LINES];
	int nlines;
	/* consistency measured in this subset ([consistency] subsets); the film's stress
	   beside the three, as surface stress: max/min with it */
	int consistency_measured;
	double consistency_ratio_with_film_stress;
	/* the energy route of film and drops, one material constant: a two-sample test */
	int energy_pass, energy_enforced, energy_measured;
	double energy_a, energy_b, energy_se_a, energy_se_b, energy_diff, energy_tol, energy_nu, energy_k;
	char energy_names[2][64];
	char energy_note[256];
	/* the energy routes against the potential's own surface energy (gate.ini
	   [theory]): a two-sample test per benchmark; the stress routes reported beside */
	int theory_pass, theory_enforced, theory_measured, ntheory;
	struct vv_theory_line {
		char name[64];
		double value, se, diff, tol, nu, k;
		int pass;
	} theory_lines[4];
	int nstress;
	struct vv_stress_line {
		char name[64];
		double ratio;
	} stress_lines[8];
	char theory_note[512];
	/* consistency: the sigmas of gate.ini's [consistency] benchmarks agree,
	   max/min <= max_over_min; enforced when gate.ini says so */
	int consistency_pass, consistency_enforced, nconsist;
	double consistency_ratio, consistency_limit;
	char consist[8][160];
	char failures[64][256];
	int nfail;
	char reasons[16][256];
	int nreason;
	char verdict[32];
	int regression_enforced, reproduction_enforced; /* gate.ini's "enforced" keys */
};
/* sigma lies in paper.ini's reproduction band [sigma_min, sigma_max] (0 when not finite) */
int vv_in_band(const struct vv_table *paper, double sigma);
/* Regression against [expected.<subset>] of gate.ini; reproduction against paper.ini's
   band for the benchmarks gate.ini lists. Missing expected values fail ("not recorded"). */
int vv_gate_apply(const struct vv_table *gate, const struct vv_table *paper, const char *subset,
		  const struct vv_bench *b, int nb, const struct vv_checks *ck, struct vv_gate *g,
		  struct mpf_error *err);
/* The two-sided critical value at level alpha for nu degrees of freedom (Student's t;
   the normal quantile for nu = INFINITY), and the Welch-Satterthwaite degrees of
   freedom of se_a^2 + se_b^2. */
double vv_gate_k(double alpha, double nu);
double vv_gate_welch(double se_a, double nu_a, double se_b, double nu_b);
/* The potential's own surface energy and stress, computed from a benchmark's case by
   the formulas alone (solver/theory.h): the reconstructed (10) face, the minimum of
   E_s + E_P over every particle position from `starts` random starts, its mean and
   standard error (sd / sqrt(starts), starts - 1 degrees of freedom); beside it the
   frozen (10) face and the continuum half-plane. */
struct vv_theory {
	int computed, starts;
	double energy, energy_sd, energy_se, energy_nu;
	double stress, stress_sd, stress_se;
	double frozen_energy, frozen_stress, continuum;
	char source[160]; /* the case file it was computed from */
	char formula[256];
};
/* from the case parameters c; source names the case file in t->source */
int vv_theory_compute(const struct case_params *c, const char *source, int starts, struct vv_theory *t,
		      struct mpf_error *err);
/* gate.ini [theory]: each listed benchmark's energy route (sigma_energy, with its error of
   record and its redraw degrees of freedom) against t->energy:
   |difference| <= k sqrt(se^2 + se_theory^2), k at the [regression] level alpha for the
   Welch degrees of freedom; every benchmark's sigma (a stress route) is reported as a
   ratio to t->stress. Fills g's theory fields; measured when the subset is listed. */
void vv_gate_theory(const struct vv_table *gate, const char *subset, const struct vv_bench *b, int nb,
		    const struct vv_theory *t, struct vv_gate *g);
/* Expected values as gate.ini lines, tolerances by gate.ini's [regression] rule. */
int vv_gate_record(FILE *f, const struct vv_table *gate, const char *subset, const struct vv_bench *b, int nb,
		   const struct vv_checks *ck);

/* --- one study row (vv_row.c): a run folder's verdict and measures, for out/study --- */
#define VV_ROW_ENERGY_BOUND 1.0 /* energy created, in units of E_kin(0) + sigma L (vv_row.c) */
#define VV_ROW_DMIN_BOUND   0.5 /* clustering: a pair closer than this, in l0 */
struct vv_row_opts {
	const char *measure;   /* film | laplace | period | none */
	double window;         /* film, laplace: average over the last window [s] */
	double fit_t0, fit_t1; /* period: fit window [s] */
	double uref;           /* momentum: reference speed [m/s] (0: no momentum columns) */
	double esigma;         /* energy: the sigma of the scene's reference energy (0: E(0)) */
};
extern const char vv_row_header[];
/* vv methods: OUT/methods/<run>/row.csv into OUT/methods.csv (verify/vv_methods.c), the
   theory reference from `starts` starts of the minimiser (below 2: none, the columns NaN),
   Table 1's l0 and res from the table file table1 (reference/table1.ini); the rows written
   in *nrows */
extern const char vv_methods_header[];
/* the 0-based field of a row.csv line (OUT/methods/NAME/row.csv) by its column's name, -1
   if none */
int vv_methods_row_column(const char *name);
int vv_methods_collect(const char *out, const char *table1, int starts, size_t *nrows, struct mpf_error *err);
/* the command vv methods (vv --help); its exit status */
int vv_methods_main(int argc, char **argv);
int vv_row(const char *dir, const struct vv_row_opts *o, FILE *out, struct mpf_error *err);

/* --- the reproduction study's rows and the adoption rule (vv_adopt.c) --- */
#define VV_ADOPT_RISE 0.01 /* the budget: E_mech + dissipated rises by less than this of E_mech(0) */
extern const char vv_variant_header[];
/* The study.csv row of the variant folder dir (dir/film, dir/drop) named name and run
   with settings, to out. */
int vv_variant_row(const char *dir, const char *name, const char *settings, FILE *out, struct mpf_error *err);
/* study.csv with the adoption rule's verdicts (the columns vv_adopt_columns) to out;
   the rows written in *nrows. */
extern const char *const vv_adopt_columns[];
int vv_adopt(const char *study, const char *out, size_t *nrows, struct mpf_error *err);
/* the commands vv variant and vv adopt (arguments from argv[2]): messages, exit status */
int vv_variant_main(int argc, char **argv);
int vv_adopt_main(int argc, char **argv);

/* --- the states of the study's films and drops (vv_states.c) --- */
/* DIR/film_states.csv (film) or DIR/drop_states.csv from the run folders in DIR, the
   summary of the table into DIR/film_states.txt or drop_states.txt and to summary; the
   run folders read in *nruns. */
int vv_states(const char *dir, int film, FILE *summary, size_t *nruns, struct mpf_error *err);
/* the command vv states (arguments from argv[2]): messages, exit status */
int vv_states_main(int argc, char **argv);

/* --- the settling protocol's studies (vv_settling.c) --- */
/* OUT/settling.csv (also to echo) from the capillary-pressure runs dirs: sigma by the
   line P_in = sigma / R + c per averaging window and pressure (folders without series.csv
   left out). */
int vv_settling(const char *out, const char *const *dirs, int ndirs, FILE *echo, struct mpf_error *err);
/* OUT/protocol.csv, the long run longdir and the protocol runs dirs over the last 1.0 of
   each, and the comparison into OUT/protocol.txt and to summary. */
int vv_protocol(const char *out, const char *longdir, const char *const *dirs, int ndirs, FILE *summary,
		struct mpf_error *err);
/* the commands vv settling and vv protocol (argv[1] names which): messages, exit status */
int vv_settling_main(int argc, char **argv);

/* --- are the errors of record right? (vv_coverage.c) --- */
#define VV_COVERAGE_MAX 16
/* sum_g (x_g - mean)^2 / mean(e_g^2) over g sets; dof = g - 1 (NaN for g < 2); mean,
   sd (of the x_g) and rms (of the e_g) when not NULL. vv_coverage_expect:
   its expectation per dof when each e_g^2 is sd^2 / k of k realisations: nu / (nu - 2),
   nu = g (k - 1) (NaN for nu <= 2) */
double vv_coverage_expect(int g, int k);
double vv_coverage_chi2(const double *x, const double *e, int g, int *dof, double *mean, double *sd, double *rms);
/* The 5th and 95th percentiles of the pooled ratio when the errors are right: q
   estimates, each of g sets of k[j] normal realisations reporting sd / sqrt(k[j]);
   20,000 draws of a fixed generator. 0, or -1 (out of memory, g or q out of range). */
int vv_coverage_range(int g, const int *k, int q, double *lo, double *hi);
/* Reads g results.json files (independent sets of realisations), writes one CSV row per
   estimate and a pooled row to out; *pooled = sqrt(sum chi2 / sum dof expect). */
int vv_coverage(const char *const *paths, int g, FILE *out, double *pooled, struct mpf_error *err);

/* results.json (vv_results.c): the benchmarks, checks, gate, theory, runs and provenance;
   vv_paper_match adds sigma_over_paper and paper_match to a benchmark's object (our
   quantities against the paper's, within paper.ini's [band] match_rel). */
int vv_write_results(const char *path, struct vv_case *vc, int nc, struct vv_run (*runs)[VV_MAX_RUNS], const int *nruns,
		     const struct vv_bench *b, const struct vv_checks *ck, const struct vv_gate *g,
		     const struct vv_theory *th, const struct vv_table *paper, const struct vv_table *gate,
		     struct mpf_error *err);
void vv_paper_match(struct json_object *j, const struct vv_bench *b, const struct vv_table *paper);
/* the realisations' scatter against their within-run errors pooled over the benchmarks:
   sqrt(chi2 / dof) (NaN without any), dof in *dof */
double vv_errbar_pool(const struct vv_bench *b, int nc, int *dof);

/* vv calibrate (vv_calib.c): the methods study's calibration arithmetic and lookups */
int vv_calibrate_main(int argc, char **argv);

/* vv stats (vv_benchstats.c): the benchmark scripts' medians, ratios, radius and scaling;
   vv_median sorts v */
double vv_median(double *v, size_t n);
int vv_stats_main(int argc, char **argv);

#endif
