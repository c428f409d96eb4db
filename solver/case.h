/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Case files: plain `key = value` text read with libinih (house rule 5). One
   table of keys (case_keys.c) drives parsing, defaults, validation and --help. Keys in
   a `[verify]` section belong to the V&V harness and are skipped here. */
#ifndef MPF_CASE_H
#define MPF_CASE_H

#include <stddef.h>
#include <stdio.h>

#include "status.h"

#define CASE_MAX_SHAPES 16
/* A case file is a regular file of at most CASE_MAX_BYTES (real ones are about 2 kB),
   with lines of at most CASE_MAX_LINE characters (libinih's line buffer, 200, less the
   newline and its terminator). */
#define CASE_MAX_BYTES (1 << 20)
#define CASE_MAX_LINE  198

enum case_reading { READING_N = 0, READING_S = 1 };
enum case_integrator { INTEG_SYMPLECTIC = 0, INTEG_IMPLICIT_STRAIN = 1, INTEG_FULL_IMPLICIT = 2 };
enum case_viscosity { VISC_CENTRAL = 0, VISC_VECTOR = 1 };
enum case_solver { LINSOLVE_CR = 0, LINSOLVE_CG = 1 };
enum case_precond {
	PRECOND_WOODBURY = 0,
	PRECOND_BLOCK_JACOBI = 1,
	PRECOND_NONE = 2,
	PRECOND_WOODBURY_AMG = 3,
	PRECOND_AUTO = 4
};
/* CHOLMOD's factorisation of alpha I + C C^T (precond.h: factor_resolve) */
enum case_factor { FACTOR_SIMPLICIAL = 0, FACTOR_SUPERNODAL = 1, FACTOR_AUTO = 2 };
enum case_hessian { HESSIAN_ANALYTIC = 0, HESSIAN_FD = 1 };
/* full_implicit: Newton to newton_tol, or the linearly implicit step (integrator_full.c) */
enum case_newton { NEWTON_FULL = 0, NEWTON_LINEAR = 1 };

struct case_shapes {
	int n;
	double v[CASE_MAX_SHAPES][4];
};

struct case_params {
	char name[128];
	/* Table 1 of the seed paper */
	double dt, l0, mass, mu, re, res, a;
	double table1_kappa, table1_lambda; /* the printed pair: kappa 100, lambda 10000 */
	int reading;                        /* which label of the pair is right: docs/model.md */
	double kappa, lambda;               /* resolved (or set explicitly) */
	/* [choice]s of docs/model.md */
	int integrator, strain_clip, ps_clip, ns0_self, viscosity, normalisation;
	char surface_model[32];
	/* comparison surface models (docs/model.md, "Comparison models") */
	double pair_strength; /* pairwise: C [force / length^2]; tm: s [force] */
	double csf_sigma;     /* csf: surface tension sigma [force] (2D: energy per length) */
	double csf_threshold; /* csf: a normal is valid where |n| > csf_threshold / res */
	/* linear solver */
	int linear_solver, preconditioner, factorisation, max_iterations, refactor_iterations;
	double tolerance;
	/* physics */
	double gravity[2];
	/* geometry */
	struct case_shapes fluid_disk, fluid_rect, wall_rect;
	double lattice_origin[2];
	double lattice_angle; /* degrees: the lattice is rotated about the origin */
	double periodic_x[2]; /* x0 x1; periodic when x1 > x0 */
	double domain[4];     /* x0 y0 x1 y1; default from the initial extent */
	/* initial state */
	double strain_rate, omega, translate[2];
	double jitter, perturb; /* in units of l0 */
	long seed;
	/* run and output */
	double t_end, output_every, snapshot_every, surface_threshold;
	int end_watch;          /* adaptive end (solver/equilibrium.h): 0 none, 1 p_mech, 2 stress, 3 level */
	double end_window;      /* its averaging window [s] */
	double end_columns[4];  /* level: the columns [a0, a1) and [b0, b1) in x */
	double end_level_above; /* level: the height levels are measured from [m] */
	/* the [choice] full-implicit Newton settings */
	int newton_max, hessian, newton;
	double skin;                      /* Verlet skin of the neighbour list, units of l0 */
	double settle_rate, settle_until; /* settling drag rate [1/s] and its end time [s] */
	double settle_lambda;             /* bulk viscosity while settling (0: lambda) */
	double newton_tol, newton_eta, newton_accept;
	/* bookkeeping: which keys were given */
	unsigned char given[128];
};

/* Defaults only; the case file supplies the rest. */
void case_defaults(struct case_params *c);

/* Parse a case file (following `include = FILE`, relative to the including
   file), then the overrides "key=value" in order. Errors name file, line, key. */
int case_load(struct case_params *c, const char *path, const char *const *overrides, int noverrides,
	      struct mpf_error *err);

/* Parse a string as case text (for tests); name is used in messages. */
int case_load_string(struct case_params *c, const char *text, const char *name, struct mpf_error *err);

/* The text of a case file, NUL-terminated, to be freed; or NULL with the reason in
   why: not a regular file (a FIFO, a device, a directory), larger than
   CASE_MAX_BYTES, holding a NUL byte, or unreadable. Never blocks on a FIFO. */
char *case_read_file(const char *path, char *why, size_t whylen);

/* libinih reads a line in pieces of CASE_MAX_LINE characters and takes the rest of a
   longer line for further lines (in a comment's tail, a key); refuse such a line
   instead: an error "NAME:LINE: key 'KEY': line longer than ..." (the key, if the line
   has one). The case reader checks its texts so; other readers of ini text should. */
int case_check_lines(const char *text, const char *name, struct mpf_error *err);

/* Check required keys and cross-key constraints, resolve kappa/lambda from the reading. */
int case_finish(struct case_params *c, const char *name, struct mpf_error *err);

/* Print the key table for --help. */
void case_print_keys(FILE *f);

/* Write the resolved parameters as "key = value" lines (for provenance). */
void case_write(const struct case_params *c, FILE *f);

const char *case_integrator_name(int integ);
/* The name of value `value` of the enumerated key `key` ("?" if none), as case files
   spell it: the one table of names (precond_name and factor_name use it). */
const char *case_enum_name(const char *key, int value);

/* Whether the case text gave the key (1) or it holds its default (0). */
int case_given(const struct case_params *c, const char *key);

/* Parse a case file like case_load, without the overrides and without case_finish:
   for readers of a part of a case (reference/table1.ini) or a run's case.txt. */
int case_parse(struct case_params *c, const char *path, struct mpf_error *err);

#endif
