/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The one table of case keys (case.h) and what it drives: the defaults, a key's value
   read and checked (case_key_set, for the reader case.c), the cross-key checks, --help
   and case_write. */
#include "case.h"
#include "case_keys.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum ktype { K_DOUBLE, K_INT, K_LONG, K_ENUM, K_VEC, K_SHAPE, K_STRING };

static const char *const yesno[] = { "no", "yes", NULL };
static const char *const readings[] = { "N", "S", NULL };
static const char *const integrators[] = { "symplectic", "implicit_strain", "full_implicit", NULL };
static const char *const viscosities[] = { "central", "vector", NULL };
static const char *const norms[] = { "M0", "N0", NULL };
static const char *const solvers[] = { "cr", "cg", NULL };
static const char *const preconds[] = { "woodbury", "block_jacobi", "none", "woodbury_amg", "auto", NULL };
static const char *const factors[] = { "simplicial", "supernodal", "auto", NULL };
static const char *const hessians[] = { "analytic", "fd", NULL };
static const char *const newtons[] = { "full", "linear", NULL };
static const char *const watches[] = { "none", "p_mech", "stress", "level", NULL };

#define POS           1  /* lower bound is strict: value > lo */
#define MAX_RADIUS_L0 32 /* r_e / l0 and r_es / l0 at most */
#define OFF(f)        offsetof(struct case_params, f)

struct key {
	const char *name;
	enum ktype type;
	size_t off;
	int count; /* numbers per value for K_VEC / K_SHAPE */
	double lo, hi;
	int strict;
	const char *const *enums;
	int required;
	const char *doc;
};

static const struct key keys[] = {
	{ "name", K_STRING, OFF(name), 1, 0, 0, 0, NULL, 0, "case name, for titles" },
	/* Table 1 */
	{ "dt", K_DOUBLE, OFF(dt), 1, 0, 1, POS, NULL, 1, "time step [s] (Table 1: 0.001)" },
	{ "l0", K_DOUBLE, OFF(l0), 1, 0, 1, POS, NULL, 1, "particle spacing [m] (Table 1: 0.01)" },
	{ "mass", K_DOUBLE, OFF(mass), 1, 0, 1e10, POS, NULL, 1, "particle mass [kg]; rho0 = mass / l0^2" },
	{ "mu", K_DOUBLE, OFF(mu), 1, 0, 1e10, 0, NULL, 0, "shear viscosity [Pa s]" },
	{ "re", K_DOUBLE, OFF(re), 1, 0, 1, POS, NULL, 1, "radius of the pressure and viscosity kernel, Eq. (3)" },
	{ "res", K_DOUBLE, OFF(res), 1, 0, 1, POS, NULL, 1, "radius of the surface-tension kernel, Eq. (7)" },
	{ "a", K_DOUBLE, OFF(a), 1, 0, 1e10, 0, NULL, 1, "surface-tension coefficient of Eq. (8)" },
	{ "table1_kappa", K_DOUBLE, OFF(table1_kappa), 1, 0, 1e12, 0, NULL, 0,
	  "value printed on Table 1's kappa row (100)" },
	{ "table1_lambda", K_DOUBLE, OFF(table1_lambda), 1, 0, 1e12, 0, NULL, 0,
	  "value printed on Table 1's lambda row (10000)" },
	{ "reading", K_ENUM, OFF(reading), 1, 0, 0, 0, readings, 0,
	  "[choice] N: names kept (kappa = table1_lambda, lambda = table1_kappa); S: symbols kept" },
	{ "kappa", K_DOUBLE, OFF(kappa), 1, 0, 1e12, 0, NULL, 0, "bulk modulus (overrides the reading)" },
	{ "lambda", K_DOUBLE, OFF(lambda), 1, 0, 1e12, 0, NULL, 0, "bulk viscosity (overrides the reading)" },
	/* [choice]s */
	{ "integrator", K_ENUM, OFF(integrator), 1, 0, 0, 0, integrators, 0,
	  "[choice] symplectic | implicit_strain (Gauss-Newton) | full_implicit" },
	{ "strain_clip", K_ENUM, OFF(strain_clip), 1, 0, 0, 0, yesno, 0,
	  "[choice] clip the strain to compression, kappa max(eps,0)" },
	{ "ps_clip", K_ENUM, OFF(ps_clip), 1, 0, 0, 0, yesno, 0, "[choice] tension-only surface pressure, P_s <= 0" },
	{ "ns0_self", K_ENUM, OFF(ns0_self), 1, 0, 0, 0, yesno, 0, "[choice] count the self term in rho_s and Ns0" },
	{ "viscosity", K_ENUM, OFF(viscosity), 1, 0, 0, 0, viscosities, 0,
	  "[choice] shear viscosity: central pairwise | vector Laplacian" },
	{ "normalisation", K_ENUM, OFF(normalisation), 1, 0, 0, 0, norms, 0,
	  "[choice] operator normalisation: M0 (exact) | N0 (paper's literal w = W/N0)" },
	{ "surface_model", K_STRING, OFF(surface_model), 1, 0, 0, 0, NULL, 0,
	  "surface-tension model from the registry (mpf --models)" },
	{ "pair_strength", K_DOUBLE, OFF(pair_strength), 1, 0, 1e12, 0, NULL, 0,
	  "pairwise: C of T = -C (r - l0)(r - res) [force/length^2]; tm: s of T = -s cos(3 pi r / (2 res)) [force]; "
	  "needed by both (mpf CASE --lattice-gamma: sigma per unit strength)" },
	{ "csf_sigma", K_DOUBLE, OFF(csf_sigma), 1, 0, 1e12, 0, NULL, 0,
	  "csf: surface tension sigma of F_i = sigma kappa_i n_i V (needed by csf)" },
	{ "csf_threshold", K_DOUBLE, OFF(csf_threshold), 1, 0, 1e6, POS, NULL, 0,
	  "csf: a particle's normal is valid where |n| > csf_threshold / res (default 0.2: the two outer layers of a lattice face)" },
	{ "linear_solver", K_ENUM, OFF(linear_solver), 1, 0, 0, 0, solvers, 0,
	  "cr (conjugate residual) | cg (conjugate gradient)" },
	{ "preconditioner", K_ENUM, OFF(preconditioner), 1, 0, 0, 0, preconds, 0,
	  "woodbury (exact A0^-1 by CHOLMOD) | woodbury_amg (the same, S^-1 by BoomerAMG-CG) | auto (by N) | block_jacobi (2x2) | none" },
	{ "factorisation", K_ENUM, OFF(factorisation), 1, 0, 0, 0, factors, 0,
	  "woodbury: CHOLMOD simplicial LDL' (no BLAS) | supernodal LL' (BLAS) | auto (supernodal from 10^4 particles with OpenBLAS)" },
	{ "refactor_iterations", K_INT, OFF(refactor_iterations), 1, 0, 1e7, 0, NULL, 0,
	  "symplectic step, woodbury: keep the factor while a solve takes at most this many iterations (0: a new factor every step; an older one costs ~100 times the iterations)" },
	{ "tolerance", K_DOUBLE, OFF(tolerance), 1, 0, 1e-2, POS, NULL, 0, "relative residual of the implicit solve" },
	{ "max_iterations", K_INT, OFF(max_iterations), 1, 1, 1e7, 0, NULL, 0,
	  "iteration limit of the implicit solve" },
	{ "newton_max", K_INT, OFF(newton_max), 1, 1, 100, 0, NULL, 0,
	  "full_implicit: Newton steps per time step at most" },
	{ "newton_tol", K_DOUBLE, OFF(newton_tol), 1, 0, 1, POS, NULL, 0, "full_implicit: Newton relative tolerance" },
	{ "newton_eta", K_DOUBLE, OFF(newton_eta), 1, 0, 1, 0, NULL, 0,
	  "full_implicit: largest forcing term of the inexact Newton steps (Eisenstat-Walker); 0: every linear solve to 0.1 newton_tol" },
	{ "newton", K_ENUM, OFF(newton), 1, 0, 0, 0, newtons, 0,
	  "full_implicit: full (inexact Newton to newton_tol) | linear (linearly implicit: one Newton step solved to newton_tol of |b|, another while the residual exceeds newton_accept)" },
	{ "newton_accept", K_DOUBLE, OFF(newton_accept), 1, 0, 1, POS, NULL, 0,
	  "newton = linear: the end-of-step relative residual above which another Newton step is taken" },
	{ "hessian", K_ENUM, OFF(hessian), 1, 0, 0, 0, hessians, 0,
	  "full_implicit: Hessian-vector products analytic (two linear pair sweeps) | fd (central differences of the force)" },
	{ "settle_rate", K_DOUBLE, OFF(settle_rate), 1, 0, 1e6, 0, NULL, 0,
	  "settling drag rate c [1/s]: a force -c m u on every fluid particle while t < settle_until" },
	{ "settle_until", K_DOUBLE, OFF(settle_until), 1, 0, 1e9, 0, NULL, 0,
	  "end of the settling phase [s] (0: none); the drag vanishes at rest, so the equilibrium is the model's" },
	{ "settle_lambda", K_DOUBLE, OFF(settle_lambda), 1, 0, 1e12, 0, NULL, 0,
	  "bulk viscosity while t < settle_until (0: lambda): a lower one lets the particles rearrange sooner" },
	{ "skin", K_DOUBLE, OFF(skin), 1, 0, 10, 0, NULL, 0,
	  "Verlet skin of the neighbour list [l0]: rebuilt when a particle has moved skin / 2 (0: every step)" },
	/* physics */
	{ "gravity", K_VEC, OFF(gravity), 2, -1e6, 1e6, 0, NULL, 0, "gravity vector gx gy [m/s^2]" },
	/* geometry */
	{ "fluid_disk", K_SHAPE, OFF(fluid_disk), 3, -1e6, 1e6, 0, NULL, 0,
	  "cx cy R: lattice sites inside the disk are fluid (repeatable)" },
	{ "fluid_rect", K_SHAPE, OFF(fluid_rect), 4, -1e6, 1e6, 0, NULL, 0,
	  "x0 y0 x1 y1: sites in [x0,x1) x [y0,y1) are fluid (repeatable)" },
	{ "wall_rect", K_SHAPE, OFF(wall_rect), 4, -1e6, 1e6, 0, NULL, 0,
	  "x0 y0 x1 y1: sites in the rectangle are fixed wall (repeatable; wins over fluid)" },
	{ "lattice_origin", K_VEC, OFF(lattice_origin), 2, -1e6, 1e6, 0, NULL, 0,
	  "a site of the square lattice, in units of l0" },
	{ "lattice_angle", K_DOUBLE, OFF(lattice_angle), 1, -360, 360, 0, NULL, 0,
	  "rotate the lattice by this angle [degrees] about the origin (e.g. 45: a film along (11))" },
	{ "periodic_x", K_VEC, OFF(periodic_x), 2, -1e6, 1e6, 0, NULL, 0, "x0 x1: periodic in x with period x1 - x0" },
	{ "domain", K_VEC, OFF(domain), 4, -1e6, 1e6, 0, NULL, 0,
	  "x0 y0 x1 y1: a particle outside stops the run (default: initial extent + 100%)" },
	/* initial state */
	{ "strain_rate", K_DOUBLE, OFF(strain_rate), 1, -1e6, 1e6, 0, NULL, 0,
	  "initial u = rate (x - xc, -(y - yc)) about the fluid centroid" },
	{ "omega", K_DOUBLE, OFF(omega), 1, -1e6, 1e6, 0, NULL, 0,
	  "initial rigid rotation rate about the fluid centroid" },
	{ "translate", K_VEC, OFF(translate), 2, -1e6, 1e6, 0, NULL, 0,
	  "initial uniform velocity ux uy, added to the above" },
	{ "jitter", K_DOUBLE, OFF(jitter), 1, 0, 0.5, 0, NULL, 0,
	  "random displacement of fluid sites, uniform in [-j, j] l0 per axis" },
	{ "perturb", K_DOUBLE, OFF(perturb), 1, 0, 0.5, 0, NULL, 0,
	  "like jitter, for round-off-level realisations (e.g. 1e-9)" },
	{ "seed", K_LONG, OFF(seed), 1, 0, 9.2e18, 0, NULL, 0, "seed of jitter and perturb" },
	/* run */
	{ "t_end", K_DOUBLE, OFF(t_end), 1, 0, 1e9, POS, NULL, 1, "end time [s]" },
	{ "output_every", K_DOUBLE, OFF(output_every), 1, 0, 1e9, POS, NULL, 0, "interval of series.csv rows [s]" },
	{ "snapshot_every", K_DOUBLE, OFF(snapshot_every), 1, 0, 1e9, 0, NULL, 0,
	  "interval of VTK snapshots [s]; 0: initial and final only" },
	{ "end_watch", K_ENUM, OFF(end_watch), 1, 0, 0, 0, watches, 0,
	  "adaptive end of a static run: none (run to t_end) | p_mech (interior mechanical pressure) | "
	  "stress (int p_yy - p_xx dA, a film's surface stress) | level (the fluid level of one column "
	  "of end_columns minus the other's, a capillary rise's h1 - h2): the run ends once the equilibrium rule "
	  "(solver/equilibrium.h) has held over end_window after first holding; t_end is then the longest run" },
	{ "end_window", K_DOUBLE, OFF(end_window), 1, 0, 1e9, 0, NULL, 0,
	  "the averaging window of end_watch [s]; windows start at or after settle_until" },
	{ "end_columns", K_VEC, OFF(end_columns), 4, -1e6, 1e6, 0, NULL, 0,
	  "a0 a1 b0 b1: end_watch = level's columns x in [a0, a1) and [b0, b1); the level of a column "
	  "is the area of its fluid above end_level_above over its width" },
	{ "end_level_above", K_DOUBLE, OFF(end_level_above), 1, -1e6, 1e6, 0, NULL, 0,
	  "end_watch = level: the height the levels are measured from (below both columns' free surfaces) [m]" },
	{ "surface_threshold", K_DOUBLE, OFF(surface_threshold), 1, 0, 1, POS, NULL, 0,
	  "a fluid particle with rho_s < threshold rho0 is a free-surface particle" },
};

#define NKEYS (sizeof keys / sizeof keys[0])

/* the reader's per-key state (case.c: parse_ctx's cleared) is sized as given */
_Static_assert(NKEYS <= sizeof((struct case_params *)0)->given, "more keys than case_params.given holds");

const char *case_integrator_name(int integ)
{
	return integ >= 0 && integ < 3 ? integrators[integ] : "?";
}

void case_defaults(struct case_params *c)
{
	memset(c, 0, sizeof *c);
	strcpy(c->name, "case");
	strcpy(c->surface_model, "manybody");
	/* csf: |n| > 0.2 / res. On a frozen flat face |n| res is 1.06, 0.60, 0.065 on the
	   three outermost layers and 0 below; a disordered bulk (jitter 0.02 / 0.1 l0) has
	   |n| res up to 0.04 / 0.15 (tests/test_surface_models.c). 0.2 keeps the two outer
	   layers and no bulk noise; Morris's (2000, two-phase) 0.01, as recalled, would
	   give the noise of a jittered bulk a normal and a curvature. */
	c->csf_threshold = 0.2;
	c->reading = READING_N;
	c->integrator = INTEG_SYMPLECTIC;
	c->strain_clip = 1;
	c->ps_clip = 0;
	c->ns0_self = 0;
	c->viscosity = VISC_CENTRAL;
	c->normalisation = 0;
	c->linear_solver = LINSOLVE_CR;
	c->preconditioner = PRECOND_WOODBURY;
	c->factorisation = FACTOR_AUTO;
	c->refactor_iterations = 0;
	/* docs/model.md asks for 1e-10 or better. Momentum changes only through the residual,
	   and the change accumulates over the steps: conserving it to 1e-10 over 1e2 to
	   1e4 steps needs about 1e-12 per step. The Woodbury solve reaches ~1e-19 in its
	   second iteration, so this costs at most one iteration. */
	c->tolerance = 1e-12;
	c->max_iterations = 20000;
	/* the first step from the lattice needs the most (R = 0.1: over 3); later ones 1-3 */
	c->newton_max = 10;
	c->newton_tol = 1e-6;
	/* Measured on the R = 0.3 drop (integrator_full.c): Newton contracts the residual
	   by only ~50 in its first step (the strain clip and the r_e cut-off make the
	   force piecewise smooth), so solving that step's linear system to 1e-7 is wasted */
	c->newton_eta = 0.1;
	c->newton = NEWTON_FULL;
	c->newton_accept = 1e-2;
	c->skin = 0.0;
	c->hessian = HESSIAN_ANALYTIC;
	c->output_every = 0.01;
	/* Frozen flat surface (tests/test_surface.c): the outermost layer has rho_s =
	   0.624 rho0, the second 0.896 rho0; 0.75 separates them. */
	c->surface_threshold = 0.75;
	c->seed = 1;
}

static const struct key *key_find(const char *name)
{
	for (size_t k = 0; k < NKEYS; k++)
		if (strcmp(keys[k].name, name) == 0)
			return &keys[k];
	return NULL;
}

const char *case_enum_name(const char *key, int value)
{
	const struct key *k = key_find(key);
	if (!k || k->type != K_ENUM || value < 0)
		return "?";
	for (int e = 0; k->enums[e]; e++)
		if (e == value)
			return k->enums[e];
	return "?";
}

static int parse_numbers(const char *s, double *out, int count)
{
	const char *p = s;
	for (int i = 0; i < count; i++) {
		while (isspace((unsigned char)*p) || *p == ',')
			p++;
		if (!*p)
			return 0;
		char *end;
		errno = 0;
		double v = strtod(p, &end);
		if (end == p || errno == ERANGE || !isfinite(v))
			return 0;
		out[i] = v;
		p = end;
	}
	while (isspace((unsigned char)*p))
		p++;
	return *p == '\0';
}

/* A refused value: why into msg (the detail of "key 'NAME': ..."), and 0 */
static int key_refused(char msg[CASE_KEY_MSG], const char *fmt, const char *detail)
{
	snprintf(msg, CASE_KEY_MSG, fmt, detail);
	return 0;
}

int case_key_set(struct case_params *c, const char *name, const char *value, unsigned char *cleared,
		 char msg[CASE_KEY_MSG])
{
	const struct key *k = key_find(name);
	if (!k)
		return key_refused(msg, "unknown key%s (see mpf --help for the keys)", "");
	char *base = (char *)c + k->off;
	double v[4];
	switch (k->type) {
	case K_STRING: {
		/* refused, not cut: a cut value could end in a blank, which case_write then
		   writes and the parser trims (make fuzz found it with a 182-character name) */
		size_t cap = k->off == OFF(name) ? sizeof c->name : 32;
		if (strlen(value) >= cap) {
			char d[96];
			snprintf(d, sizeof d, "value too long (%zu characters; at most %zu)", strlen(value), cap - 1);
			return key_refused(msg, "%s", d);
		}
		snprintf(base, cap, "%s", value);
		break;
	}
	case K_ENUM: {
		int found = -1;
		for (int e = 0; k->enums[e]; e++)
			if (strcmp(k->enums[e], value) == 0)
				found = e;
		if (found < 0 && k->enums == yesno) {
			if (!strcmp(value, "true") || !strcmp(value, "1") || !strcmp(value, "on"))
				found = 1;
			if (!strcmp(value, "false") || !strcmp(value, "0") || !strcmp(value, "off"))
				found = 0;
		}
		if (found < 0) {
			char opts[200] = "";
			for (int e = 0; k->enums[e]; e++) {
				strncat(opts, e ? " | " : "", sizeof opts - strlen(opts) - 1);
				strncat(opts, k->enums[e], sizeof opts - strlen(opts) - 1);
			}
			char d[400];
			snprintf(d, sizeof d, "'%s' is not one of %s", value, opts);
			return key_refused(msg, "%s", d);
		}
		*(int *)base = found;
		break;
	}
	case K_DOUBLE:
	case K_INT:
	case K_LONG:
	case K_VEC:
	case K_SHAPE: {
		int cnt = (k->type == K_VEC || k->type == K_SHAPE) ? k->count : 1;
		if (!parse_numbers(value, v, cnt)) {
			char d[400];
			snprintf(d, sizeof d, "'%s' is not %d number%s", value, cnt, cnt > 1 ? "s" : "");
			return key_refused(msg, "%s", d);
		}
		for (int i = 0; i < cnt; i++) {
			int bad = k->strict ? !(v[i] > k->lo) : !(v[i] >= k->lo);
			bad |= v[i] > k->hi;
			if (k->type != K_DOUBLE && k->type != K_VEC && k->type != K_SHAPE && v[i] != floor(v[i]))
				bad = 1;
			if (bad) {
				char d[400];
				snprintf(d, sizeof d, "%s out of range (%s %g .. %g%s)", value,
					 k->strict ? "must be >" : "must be in", k->lo, k->hi,
					 k->type == K_INT || k->type == K_LONG ? ", whole" : "");
				return key_refused(msg, "%s", d);
			}
		}
		if (k->type == K_DOUBLE)
			*(double *)base = v[0];
		else if (k->type == K_INT)
			*(int *)base = (int)v[0];
		else if (k->type == K_LONG)
			*(long *)base = (long)v[0];
		else if (k->type == K_VEC)
			memcpy(base, v, cnt * sizeof(double));
		else {
			struct case_shapes *s = (struct case_shapes *)base;
			size_t idx = (size_t)(k - keys);
			if (cleared && !cleared[idx]) {
				s->n = 0;
				cleared[idx] = 1;
			}
			if (s->n >= CASE_MAX_SHAPES)
				return key_refused(msg, "more than %s shapes", "16");
			memcpy(s->v[s->n++], v, cnt * sizeof(double));
		}
		break;
	}
	}
	c->given[k - keys] = 1;
	return 1;
}

static int given(const struct case_params *c, const char *name)
{
	const struct key *k = key_find(name);
	return k && c->given[k - keys];
}

int case_finish(struct case_params *c, const char *name, struct mpf_error *err)
{
	for (size_t k = 0; k < NKEYS; k++)
		if (keys[k].required && !c->given[k])
			return mpf_fail(err, MPF_EINPUT, "%s: missing required key '%s' (%s)", name, keys[k].name,
					keys[k].doc);
	if (!given(c, "kappa") || !given(c, "lambda")) {
		if (!given(c, "table1_kappa") || !given(c, "table1_lambda"))
			return mpf_fail(err, MPF_EINPUT,
					"%s: missing key 'table1_kappa'/'table1_lambda' (or both 'kappa' and 'lambda')",
					name);
		/* docs/model.md, Table 1 as read: reading N keeps the names (bulk modulus 10000),
		   reading S keeps the symbols (kappa = 100). */
		double kap = c->reading == READING_N ? c->table1_lambda : c->table1_kappa;
		double lam = c->reading == READING_N ? c->table1_kappa : c->table1_lambda;
		if (!given(c, "kappa"))
			c->kappa = kap;
		if (!given(c, "lambda"))
			c->lambda = lam;
	}
	if (c->fluid_disk.n + c->fluid_rect.n == 0)
		return mpf_fail(err, MPF_EINPUT, "%s: no fluid: give at least one 'fluid_disk' or 'fluid_rect'", name);
	if (c->res < c->re && c->a > 0)
		fprintf(stderr, "%s: warning: res = %g < re = %g; the paper requires res > re (section 3)\n", name,
			c->res, c->re);
	if (given(c, "periodic_x") && !(c->periodic_x[1] > c->periodic_x[0]))
		return mpf_fail(err, MPF_EINPUT, "%s: key 'periodic_x': need x1 > x0", name);
	if (given(c, "domain") && !(c->domain[2] > c->domain[0] && c->domain[3] > c->domain[1]))
		return mpf_fail(err, MPF_EINPUT, "%s: key 'domain': need x1 > x0 and y1 > y0", name);
	/* the adaptive end needs a window of at least three samples that fits in the run twice */
	if (c->end_watch && !(c->end_window >= 2 * c->output_every && c->settle_until + 2 * c->end_window <= c->t_end))
		return mpf_fail(err, MPF_EINPUT,
				"%s: key 'end_window': with end_watch = %s it needs 2 output_every <= "
				"end_window and settle_until + 2 end_window <= t_end (here %g, %g, %g)",
				name, watches[c->end_watch], c->end_window, c->settle_until, c->t_end);
	/* the kernels' radii in spacings: their lattice sums and every particle's neighbour
	   list grow as (r / l0)^2; Table 1 has 1.5 and 3.2. Far beyond (l0 overridden while
	   r_e and r_es stay absolute) a run would take hours before its first step. */
	if (c->l0 > 0 && (c->re / c->l0 > MAX_RADIUS_L0 || c->res / c->l0 > MAX_RADIUS_L0))
		return mpf_fail(err, MPF_EINPUT,
				"%s: key 'l0': r_e = %g and r_es = %g are %.3g and %.3g spacings l0 = %g; "
				"at most %d are allowed (Table 1: 1.5 and 3.2; r_e and r_es do not scale with l0)",
				name, c->re, c->res, c->re / c->l0, c->res / c->l0, c->l0, MAX_RADIUS_L0);
	if (c->end_watch == 3 && !(given(c, "end_columns") && given(c, "end_level_above") &&
				   c->end_columns[1] > c->end_columns[0] && c->end_columns[3] > c->end_columns[2]))
		return mpf_fail(err, MPF_EINPUT,
				"%s: key 'end_columns': end_watch = level needs end_columns = a0 a1 b0 b1 "
				"(a1 > a0, b1 > b0) and end_level_above",
				name);
	return MPF_OK;
}

void case_print_keys(FILE *f)
{
	for (size_t k = 0; k < NKEYS; k++) {
		const struct key *q = &keys[k];
		char type[160];
		if (q->type == K_ENUM) {
			type[0] = 0;
			for (int e = 0; q->enums[e]; e++) {
				strcat(type, e ? "|" : "");
				strcat(type, q->enums[e]);
			}
		} else if (q->type == K_VEC || q->type == K_SHAPE) {
			snprintf(type, sizeof type, "%d numbers", q->count);
		} else {
			snprintf(type, sizeof type, "%s", q->type == K_STRING ? "text" : "number");
		}
		fprintf(f, "  %-18s %-28s %s%s\n", q->name, type, q->doc, q->required ? " (required)" : "");
	}
}

void case_write(const struct case_params *c, FILE *f)
{
	for (size_t k = 0; k < NKEYS; k++) {
		const struct key *q = &keys[k];
		const char *base = (const char *)c + q->off;
		switch (q->type) {
		case K_STRING: fprintf(f, "%s = %s\n", q->name, base); break;
		case K_ENUM: fprintf(f, "%s = %s\n", q->name, q->enums[*(const int *)base]); break;
		case K_DOUBLE: fprintf(f, "%s = %.17g\n", q->name, *(const double *)base); break;
		case K_INT: fprintf(f, "%s = %d\n", q->name, *(const int *)base); break;
		case K_LONG: fprintf(f, "%s = %ld\n", q->name, *(const long *)base); break;
		case K_VEC: {
			const double *v = (const double *)base;
			if (!c->given[k])
				break;
			fprintf(f, "%s =", q->name);
			for (int i = 0; i < q->count; i++)
				fprintf(f, " %.17g", v[i]);
			fprintf(f, "\n");
			break;
		}
		case K_SHAPE: {
			const struct case_shapes *s = (const struct case_shapes *)base;
			for (int n = 0; n < s->n; n++) {
				fprintf(f, "%s =", q->name);
				for (int i = 0; i < q->count; i++)
					fprintf(f, " %.17g", s->v[n][i]);
				fprintf(f, "\n");
			}
			break;
		}
		}
	}
}

int case_given(const struct case_params *c, const char *key)
{
	return given(c, key);
}
