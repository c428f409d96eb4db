/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Cell-list neighbours equal brute-force neighbours, periodic case included. */
#include <stdlib.h>

#include "testutil.h"

static int cmp_entry(const void *a, const void *b)
{
	return *(const int *)a - *(const int *)b;
}

/* Compare as sets per particle: same j, and the same separation for each j. */
static void compare(const struct nlist *a, const struct nlist *b, size_t n)
{
	assert_int_equal(a->start[n], b->start[n]);
	for (size_t i = 0; i < n; i++) {
		size_t na = a->start[i + 1] - a->start[i], nb = b->start[i + 1] - b->start[i];
		assert_int_equal(na, nb);
		int *ja = malloc(na * sizeof(int) + 1), *jb = malloc(nb * sizeof(int) + 1);
		memcpy(ja, a->j + a->start[i], na * sizeof(int));
		memcpy(jb, b->j + b->start[i], nb * sizeof(int));
		qsort(ja, na, sizeof(int), cmp_entry);
		qsort(jb, nb, sizeof(int), cmp_entry);
		assert_memory_equal(ja, jb, na * sizeof(int));
		for (size_t e = a->start[i]; e < a->start[i + 1]; e++)
			for (size_t f = b->start[i]; f < b->start[i + 1]; f++)
				if (a->j[e] == b->j[f]) {
					assert_close(a->dx[e], b->dx[f], 0);
					assert_close(a->dy[e], b->dy[f], 0);
				}
		free(ja);
		free(jb);
	}
}

static void check(const char *geometry)
{
	struct sim s;
	char text[1024];
	snprintf(text, sizeof text, "%s%s\njitter = 0.3\nt_end = 1\n", TABLE1, geometry);
	sim_from_text(&s, text);
	struct nlist brute;
	nlist_init(&brute);
	struct mpf_error err = { 0 };
	for (int pass = 0; pass < 2; pass++) {
		/* second pass: scramble positions to exercise far cells and the seam */
		if (pass)
			for (size_t i = 0; i < s.P.nf; i++) {
				s.P.x[i] += 0.004 * scene_uniform(3, 0, i);
				s.P.y[i] += 0.004 * scene_uniform(3, 1, i);
				if (s.pb.on && s.P.x[i] < s.pb.x0)
					s.P.x[i] += s.pb.lx;
				if (s.pb.on && s.P.x[i] >= s.pb.x0 + s.pb.lx)
					s.P.x[i] -= s.pb.lx;
			}
		assert_int_equal(nlist_build(&s.nl, &s.P, 0.032, &s.pb, &err), 0);
		assert_int_equal(nlist_build_brute(&brute, &s.P, 0.032, &s.pb, &err), 0);
		compare(&s.nl, &brute, s.P.n);
	}
	nlist_free(&brute);
	sim_free(&s);
}

static void test_free_drop(void **state)
{
	(void)state;
	check("fluid_disk = 0.003 0.001 0.1");
}

static void test_walls(void **state)
{
	(void)state;
	check("fluid_rect = 0 0.04 0.2 0.15\nwall_rect = -0.04 0 0.24 0.04");
}

/* The period 0.2 spans 6 cells of 0.032 (a cell is 0.0333): pairs across x = 0 / 0.2. */
static void test_periodic(void **state)
{
	(void)state;
	check("fluid_rect = 0 0.04 0.2 0.12\nwall_rect = 0 0 0.2 0.04\nperiodic_x = 0 0.2");
	struct sim s;
	sim_from_text(&s, TABLE1 "fluid_rect = 0 0 0.2 0.1\nperiodic_x = 0 0.2\nt_end = 1\n");
	/* on the periodic lattice every particle is bulk in x: a row has full counts */
	for (size_t i = 0; i < s.P.nf; i++)
		if (fabs(s.P.y[i] - 0.05) < 1e-9)
			assert_close(s.P.nd[i], s.k.N0, 1e-13 * s.k.N0);
	sim_free(&s);
}

/* Too short a period is an error, not a silent double count. */
static void test_short_period(void **state)
{
	(void)state;
	struct case_params c;
	struct mpf_error err = { 0 };
	case_defaults(&c);
	assert_int_equal(
		case_load_string(&c, TABLE1 "fluid_rect = 0 0 0.08 0.1\nperiodic_x = 0 0.08\nt_end = 1\n", "t", &err),
		0);
	struct sim s;
	assert_int_not_equal(sim_init(&s, &c, &err), 0);
	assert_non_null(strstr(err.msg, "periodic"));
	sim_free(&s);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_free_drop),
		cmocka_unit_test(test_walls),
		cmocka_unit_test(test_periodic),
		cmocka_unit_test(test_short_period),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
