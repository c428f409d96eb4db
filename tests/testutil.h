/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Helpers shared by the solver tests: build a simulation from case text. */
#ifndef TESTUTIL_H
#define TESTUTIL_H

#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "precond.h"
#include "scene.h"
#include "sim.h"
#include "surface.h"

/* Table 1 of the seed, as in reference/table1.ini (tests must not depend on the
   working directory, so the values are repeated here; test_case checks the file). */
#define TABLE1                                                                                    \
	"dt = 0.001\nl0 = 0.01\nmass = 0.0001\nmu = 1.0e-10\nre = 0.015\nres = 0.032\na = 0.01\n" \
	"table1_kappa = 100\ntable1_lambda = 10000\n"

/* A temporary folder for a test group (cmocka group setup / teardown) and files in it. */
static inline char *tmp_dir(void)
{
	static char d[64];
	return d;
}

static inline int tmp_setup(void **state)
{
	(void)state;
	snprintf(tmp_dir(), 64, "/tmp/mpf_test_XXXXXX");
	return mkdtemp(tmp_dir()) ? 0 : -1;
}

static inline int tmp_teardown(void **state)
{
	(void)state;
	char cmd[128];
	snprintf(cmd, sizeof cmd, "rm -rf %s", tmp_dir());
	return system(cmd);
}

static inline const char *tmp_write(const char *name, const char *text)
{
	static char path[256];
	snprintf(path, sizeof path, "%s/%s", tmp_dir(), name);
	FILE *f = fopen(path, "w");
	assert_non_null(f);
	fputs(text, f);
	fclose(f);
	return path;
}

static inline void sim_from_text(struct sim *s, const char *text)
{
	struct case_params c;
	struct mpf_error err = { 0 };
	case_defaults(&c);
	int st = case_load_string(&c, text, "test", &err);
	if (st)
		fail_msg("case: %s", err.msg);
	st = sim_init(s, &c, &err);
	if (st)
		fail_msg("sim_init: %s", err.msg);
}

static inline void sim_refresh_or_fail(struct sim *s)
{
	struct mpf_error err = { 0 };
	if (sim_refresh(s, &err))
		fail_msg("sim_refresh: %s", err.msg);
}

/* docs/model.md: the many-body model's frozen-lattice surface energy of a flat face (self
   excluded), the sigma every comparison model is calibrated to in the tests. */
#define SIGMA_MANYBODY 0.076

/* Set a pair model's strength so that its frozen flat-face surface energy is sigma
   (pair_strength = sigma / gamma_1), and refresh the fields. */
static inline void sim_calibrate_pair(struct sim *s, double sigma)
{
	double g1 = surface_pair_lattice_gamma(s);
	if (!(g1 > 0))
		fail_msg("lattice gamma %g of %s", g1, s->st->name);
	s->c.pair_strength = sigma / g1;
	sim_refresh_or_fail(s);
}

#define assert_close(a, b, tol)                                                                               \
	do {                                                                                                  \
		double a_ = (a), b_ = (b);                                                                    \
		if (!(fabs(a_ - b_) <= (tol)))                                                                \
			fail_msg("%s = %.17g, %s = %.17g, |diff| %.3g > %.3g", #a, a_, #b, b_, fabs(a_ - b_), \
				 (double)(tol));                                                              \
	} while (0)

#endif
