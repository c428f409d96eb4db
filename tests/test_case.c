/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Case files: bad input gives a clear message naming file, line and key, and a
   non-zero status, never a crash; includes and overrides work; reference/table1.ini
   is Table 1 of the seed. */
#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>

#include "testutil.h"


/* Load and expect failure with every fragment in the message. */
static void expect_error(const char *text, const char *const *frags)
{
	struct case_params c;
	struct mpf_error err = { 0 };
	case_defaults(&c);
	const char *path = tmp_write("bad.ini", text);
	assert_int_not_equal(case_load(&c, path, NULL, 0, &err), 0);
	for (int i = 0; frags[i]; i++)
		if (!strstr(err.msg, frags[i]))
			fail_msg("message '%s' lacks '%s'", err.msg, frags[i]);
}

static void test_bad_files(void **state)
{
	(void)state;
	expect_error(TABLE1 "fluid_disk = 0 0 0.1\nt_end = 1\nbogus = 3\n",
		     (const char *[]){ "bad.ini:12:", "'bogus'", "unknown key", NULL });
	expect_error("dt = 0.001x\n", (const char *[]){ "bad.ini:1:", "'dt'", "not 1 number", NULL });
	expect_error("l0 = 0.01\ndt = -0.001\n", (const char *[]){ "bad.ini:2:", "'dt'", "out of range", NULL });
	expect_error("reading = Q\n", (const char *[]){ "bad.ini:1:", "'reading'", "N | S", NULL });
	expect_error("fluid_disk = 0 0\n", (const char *[]){ "'fluid_disk'", "3 numbers", NULL });
	expect_error("this is not a pair\n", (const char *[]){ "bad.ini:1:", "syntax", NULL });
	expect_error("[solver]\ndt = 1\n", (const char *[]){ "bad.ini:2:", "section", NULL });
	expect_error(TABLE1 "t_end = 1\n", (const char *[]){ "no fluid", NULL });
	expect_error("dt = 0.001\n", (const char *[]){ "missing required key", NULL });
	/* kernel radii far beyond the spacing (l0 overridden, r_e and r_es absolute) are
	   refused at once, naming the key and the ratios */
	expect_error(TABLE1 "fluid_disk = 0 0 0.1\nt_end = 1\nl0 = 1e-6\n",
		     (const char *[]){ "'l0'", "1.5e+04", "3.2e+04", "at most 32", NULL });
	/* the level watch needs its columns, each of positive width */
	expect_error(TABLE1 "fluid_disk = 0 0 0.1\nt_end = 3\nend_watch = level\nend_window = 1\n",
		     (const char *[]){ "'end_columns'", "end_level_above", NULL });
	expect_error(TABLE1 "fluid_disk = 0 0 0.1\nt_end = 3\nend_watch = level\nend_window = 1\n"
			    "end_columns = 0 0.1 0.3 0.2\nend_level_above = 0\n",
		     (const char *[]){ "'end_columns'", "b1 > b0", NULL });
	/* a text value that does not fit is refused, not cut (a cut one may end in a blank,
	   and case_write's text then parses to another case: make fuzz) */
	char longname[200];
	memset(longname, 'x', sizeof longname);
	memcpy(longname, "name = ", 7);
	memcpy(longname + 133, " t = \n", 7);
	longname[140] = '\0';
	expect_error(longname, (const char *[]){ "bad.ini:1:", "'name'", "too long", "at most 127", NULL });
	expect_error("surface_model = manybody_with_a_very_long_suffix_xyz\n",
		     (const char *[]){ "bad.ini:1:", "'surface_model'", "too long", "at most 31", NULL });
	expect_error("include = nowhere.ini\n",
		     (const char *[]){ "bad.ini:1:", "'include'", "nowhere.ini", "cannot open", NULL });
	struct case_params c;
	struct mpf_error err = { 0 };
	case_defaults(&c);
	assert_int_not_equal(case_load(&c, "/nonexistent/case.ini", NULL, 0, &err), 0);
	assert_non_null(strstr(err.msg, "/nonexistent/case.ini"));
}

static void test_include_and_override(void **state)
{
	(void)state;
	tmp_write("t1.ini", TABLE1 "reading = N\n");
	const char *path = tmp_write("case.ini", "include = t1.ini\nfluid_disk = 0 0 0.1\nfluid_disk = 1 0 0.2\n"
						 "t_end = 2\n[verify]\nanything = goes here\n");
	struct case_params c;
	struct mpf_error err = { 0 };
	case_defaults(&c);
	const char *sets[] = { "dt=0.0005", "fluid_disk = 0 0 0.3", "reading=S" };
	assert_int_equal(case_load(&c, path, sets, 3, &err), 0);
	assert_close(c.dt, 0.0005, 0);
	assert_int_equal(c.fluid_disk.n, 1); /* the first --set replaces the list */
	assert_close(c.fluid_disk.v[0][2], 0.3, 0);
	/* reading S keeps Table 1's symbols: kappa = 100, lambda = 10000 */
	assert_close(c.kappa, 100, 0);
	assert_close(c.lambda, 10000, 0);
	case_defaults(&c);
	assert_int_equal(case_load(&c, path, NULL, 0, &err), 0);
	assert_int_equal(c.fluid_disk.n, 2);
	assert_close(c.kappa, 10000, 0); /* reading N: bulk modulus 10000 */
	assert_close(c.lambda, 100, 0);
	const char *bad[] = { "dt=abc" };
	case_defaults(&c);
	assert_int_not_equal(case_load(&c, path, bad, 1, &err), 0);
	assert_non_null(strstr(err.msg, "--set 'dt=abc'"));
}

/* reference/table1.ini holds Table 1 of the seed (section 3) and nothing else. */
static void test_table1_file(void **state)
{
	(void)state;
	char text[256];
	snprintf(text, sizeof text, "include = %s/reference/table1.ini\nfluid_disk = 0 0 0.1\nt_end = 1\n", SRCDIR);
	const char *path = tmp_write("t.ini", text);
	struct case_params c;
	struct mpf_error err = { 0 };
	case_defaults(&c);
	assert_int_equal(case_load(&c, path, NULL, 0, &err), 0);
	assert_close(c.dt, 0.001, 0);
	assert_close(c.l0, 0.01, 0);
	assert_close(c.mass, 0.0001, 0);
	assert_close(c.mu, 1e-10, 0);
	assert_close(c.re, 0.015, 0);
	assert_close(c.res, 0.032, 0);
	assert_close(c.a, 0.01, 0);
	assert_close(c.table1_kappa, 100, 0);
	assert_close(c.table1_lambda, 10000, 0);
}

/* Includes of special files are refused at once, naming file, line and key.
   alarm: if a regression blocks again, the suite dies instead of hanging. */
static void test_include_fifo(void **state)
{
	(void)state;
	char fifo[300];
	snprintf(fifo, sizeof fifo, "%s/pipe.ini", tmp_dir());
	assert_int_equal(mkfifo(fifo, 0600), 0);
	alarm(10);
	expect_error("dt = 0.001\ninclude = pipe.ini\n",
		     (const char *[]){ "bad.ini:2:", "key 'include'", "pipe.ini", "not a regular file", "FIFO", NULL });
	/* the same file named on the command line */
	struct case_params c;
	struct mpf_error err = { 0 };
	case_defaults(&c);
	assert_int_not_equal(case_load(&c, fifo, NULL, 0, &err), 0);
	assert_non_null(strstr(err.msg, "not a regular file"));
	alarm(0);
}

static void test_include_dev_zero(void **state)
{
	(void)state;
	alarm(10);
	expect_error(TABLE1 "include = /dev/zero\n",
		     (const char *[]){ "bad.ini:10:", "key 'include'", "/dev/zero", "not a regular file", NULL });
	alarm(0);
}

/* a file larger than any case file is refused before it is parsed */
static void test_include_too_large(void **state)
{
	(void)state;
	char path[300];
	snprintf(path, sizeof path, "%s/huge.ini", tmp_dir());
	FILE *f = fopen(path, "w");
	assert_non_null(f);
	for (long n = 0; n <= CASE_MAX_BYTES; n += 20)
		fputs("# a comment line...\n", f);
	fclose(f);
	expect_error("include = huge.ini\n", (const char *[]){ "bad.ini:1:", "key 'include'", "larger than", NULL });
}

static void test_include_cycle(void **state)
{
	(void)state;
	tmp_write("loop_a.ini", "include = loop_b.ini\n");
	tmp_write("loop_b.ini", "dt = 0.001\ninclude = loop_a.ini\n");
	expect_error("include = loop_a.ini\n",
		     (const char *[]){ "key 'include'", "nested too deeply", "included from", "bad.ini:1)", NULL });
}

/* libinih would split a long line and read the rest as further lines: refused */
static void test_long_line(void **state)
{
	(void)state;
	size_t n = 100000;
	char *text = malloc(n + 16);
	assert_non_null(text);
	strcpy(text, "dt = 0.001\nname = ");
	size_t k = strlen(text);
	memset(text + k, 'x', n - k);
	strcpy(text + n, "\n");
	expect_error(text, (const char *[]){ "bad.ini:2:", "key 'name'", "longer than", NULL });
	free(text);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_bad_files),        cmocka_unit_test(test_include_and_override),
		cmocka_unit_test(test_table1_file),      cmocka_unit_test(test_include_fifo),
		cmocka_unit_test(test_include_dev_zero), cmocka_unit_test(test_include_too_large),
		cmocka_unit_test(test_include_cycle),    cmocka_unit_test(test_long_line),
	};
	return cmocka_run_group_tests(tests, tmp_setup, tmp_teardown);
}
