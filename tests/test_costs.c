/* SPDX-License-Identifier: GPL-3.0-or-later */
/* What runs cost, as data: the plan's costs CSV and make verify's progress lines
   (verify/vv_progress.c), the cost table of run.json files and one member of a run.json
   (verify/vv_cost.c), on small fixtures whose answers are worked out by hand. */
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include "testutil.h"
#include "vv.h"

/* A file under the test folder with its modification time set to sec + nsec. */
static const char *file_at(const char *name, const char *text, long sec, long nsec)
{
	const char *p = tmp_write(name, text);
	struct timespec ts[2] = { { sec, nsec }, { sec, nsec } };
	assert_int_equal(utimensat(AT_FDCWD, p, ts, 0), 0);
	return p;
}

static char *path_of(const char *name)
{
	static char p[4][256];
	static int k;
	k = (k + 1) % 4;
	snprintf(p[k], sizeof p[k], "%s/%s", tmp_dir(), name);
	return p[k];
}

/* The costs go out exactly and come back through data/ as written. */
static void test_plan_costs(void **state)
{
	(void)state;
	struct vv_plan_cost rows[2] = { { "rise/s1", "out/runs/rise/s1/run.json", "st/rise/s1.cmd", 60076800 },
					{ "film/s2", "out/runs/film/s2/run.json", "st/film/s2.cmd", 3600000 } };
	struct mpf_error err = { 0 };
	char *p = path_of("sub/plan.csv"); /* its folder is made */
	assert_int_equal(vv_plan_costs_write(p, "full", rows, 2, &err), MPF_OK);
	struct data_text t;
	assert_int_equal(data_text_read(p, &t, &err), MPF_OK);
	assert_int_equal(t.n, 2);
	assert_string_equal(data_text_get(&t, 1, data_text_col(&t, "run")), "film/s2");
	assert_string_equal(data_text_get(&t, 0, data_text_col(&t, "stamp")), "st/rise/s1.cmd");
	assert_string_equal(data_text_get(&t, 0, data_text_col(&t, "particle_steps")), "60076800");
	assert_true(strstr(t.comment, "subset full") != NULL);
	data_text_free(&t);
}

/* Three planned runs: a/s1 has no run.json, a/s2's run.json is newer than its stamp,
   b/s1's stamp is newer than its run.json by 1 ns. Pending: a/s1 (100) and b/s1 (300). */
static const char *three_runs(void)
{
	file_at("a2.json", "{}", 2000, 0);
	file_at("a2.cmd", "x", 1000, 0);
	file_at("b1.json", "{}", 2000, 5);
	file_at("b1.cmd", "x", 2000, 6);
	file_at("a1.cmd", "x", 1000, 0);
	char text[2048];
	snprintf(text, sizeof text,
		 "# a plan\nrun,target,stamp,particle_steps\na/s1,%s,%s,100\na/s2,%s,%s,200\nb/s1,%s,%s,300\n",
		 path_of("a1.json"), path_of("a1.cmd"), path_of("a2.json"), path_of("a2.cmd"), path_of("b1.json"),
		 path_of("b1.cmd"));
	return tmp_write("costs.csv", text);
}

/* start with goals: its line, and the state it leaves */
static void start(const char *costs, char *const *goals, int ng, const char *want_line, long want_runs,
		  double want_total)
{
	char *buf = NULL, costs_copy[256];
	size_t len = 0;
	snprintf(costs_copy, sizeof costs_copy, "%s", costs);
	FILE *m = open_memstream(&buf, &len);
	struct mpf_error err = { 0 };
	assert_int_equal(vv_progress_start(costs_copy, path_of("state.csv"), goals, ng, 5000, m, &err), MPF_OK);
	fclose(m);
	assert_string_equal(buf, want_line);
	free(buf);
	struct vv_progress p;
	assert_int_equal(vv_progress_read(path_of("state.csv"), &p, &err), MPF_OK);
	assert_int_equal(p.t0, 5000);
	assert_int_equal(p.runs, want_runs);
	assert_true(p.total == want_total);
	assert_int_equal(p.ndone, 0);
}

static void test_progress_start(void **state)
{
	(void)state;
	const char *costs = three_runs();
	start(costs, NULL, 0, "verify: 2 solver runs to do, 400 particle-steps\n", 2, 400);
	start(costs, (char *[]){ "verify" }, 1, "verify: 2 solver runs to do, 400 particle-steps\n", 2, 400);
	start(costs, (char *[]){ "verify-a" }, 1, "verify: 1 solver runs to do, 100 particle-steps\n", 1, 100);
	start(costs, (char *[]){ "verify-b", "verify-a" }, 2, "verify: 2 solver runs to do, 400 particle-steps\n", 2,
	      400);
	/* verify or gate-ci among the goals: every run */
	start(costs, (char *[]){ "verify-b", "gate-ci" }, 2, "verify: 2 solver runs to do, 400 particle-steps\n", 2,
	      400);
	/* a goal names a case, not a prefix of one; nothing pending: no line */
	start(costs, (char *[]){ "verify-" }, 1, "", 0, 0);
	start(costs, (char *[]){ "verify-c" }, 1, "", 0, 0);
	/* other goals do not restrict */
	start(costs, (char *[]){ "study-error-bars" }, 1, "verify: 2 solver runs to do, 400 particle-steps\n", 2, 400);
}

static void line_is(const struct vv_progress *p, long now, const char *want)
{
	char *buf = NULL;
	size_t len = 0;
	FILE *m = open_memstream(&buf, &len);
	vv_progress_line(p, now, "x/s1", m);
	fclose(m);
	assert_string_equal(buf, want);
	free(buf);
}

/* left = spent (total - done) / done, in whole seconds (cut, not rounded) */
static void test_progress_line(void **state)
{
	(void)state;
	struct vv_progress p = { .t0 = 1000, .runs = 4, .ndone = 1, .total = 400, .done = 100 };
	line_is(&p, 1010, "verify: 1 of 4 runs done, 25% of the particle-steps, 10 s spent, about 30 s left (x/s1)\n");
	p = (struct vv_progress){ .t0 = 1000, .runs = 4, .ndone = 3, .total = 300, .done = 290 };
	line_is(&p, 1029, "verify: 3 of 4 runs done, 97% of the particle-steps, 29 s spent, about 1 s left (x/s1)\n");
	p.done = 200;
	line_is(&p, 1013, "verify: 3 of 4 runs done, 67% of the particle-steps, 13 s spent, about 6 s left (x/s1)\n");
	/* the runs sum past the total: 100%, and nothing left before the last run either */
	p = (struct vv_progress){ .t0 = 1000, .runs = 4, .ndone = 3, .total = 300, .done = 301 };
	line_is(&p, 1050, "verify: 3 of 4 runs done, 100% of the particle-steps, 50 s spent, about 0 s left (x/s1)\n");
	/* the last run: 0 s left though its cost was short of the total */
	p = (struct vv_progress){ .t0 = 1000, .runs = 2, .ndone = 2, .total = 300, .done = 200 };
	line_is(&p, 1020, "verify: 2 of 2 runs done, 67% of the particle-steps, 20 s spent, about 0 s left (x/s1)\n");
	/* a start that counted nothing */
	p = (struct vv_progress){ .t0 = 1000, .runs = 0, .ndone = 1, .total = 0, .done = 100 };
	line_is(&p, 1007, "verify: 1 of 0 runs done, 100% of the particle-steps, 7 s spent, about 0 s left (x/s1)\n");
}

static void test_progress_done(void **state)
{
	(void)state;
	const char *c = three_runs();
	char costs[256];
	snprintf(costs, sizeof costs, "%s", c);
	char *st = path_of("state.csv");
	struct mpf_error err = { 0 };
	char *buf = NULL;
	size_t len = 0;
	FILE *m = open_memstream(&buf, &len);
	assert_int_equal(vv_progress_start(costs, st, NULL, 0, 5000, m, &err), MPF_OK);
	assert_int_equal(vv_progress_done(costs, st, "b/s1", 5030, 1, m, &err), MPF_OK);
	/* a run the start did not count (make re-ran it for its solver) counts all the same */
	assert_int_equal(vv_progress_done(costs, st, "a/s2", 5040, 1, m, &err), MPF_OK);
	assert_int_equal(vv_progress_done(costs, st, "a/s1", 5050, 1, m, &err), MPF_OK);
	fclose(m);
	assert_string_equal(
		buf, "verify: 2 solver runs to do, 400 particle-steps\n"
		     "verify: 1 of 2 runs done, 75% of the particle-steps, 30 s spent, about 10 s left (b/s1)\n"
		     "verify: 2 of 2 runs done, 100% of the particle-steps, 40 s spent, about 0 s left (a/s2)\n"
		     "verify: 3 of 2 runs done, 100% of the particle-steps, 50 s spent, about 0 s left (a/s1)\n");
	free(buf);
	struct vv_progress p;
	assert_int_equal(vv_progress_read(st, &p, &err), MPF_OK);
	assert_int_equal(p.ndone, 3);
	assert_true(p.done == 600);
	/* a state without the actual column or case rows (written before they were): the
	   planned costs, as then */
	const char *old = tmp_write("old.csv",
				    "event,time,runs,particle_steps,run\nstart,100,2,300,\ndone,110,,100,a/s1\n");
	assert_int_equal(vv_progress_read(old, &p, &err), MPF_OK);
	assert_true(p.done == 100 && p.total == 300);
	/* a run the plan does not have, a state without a start */
	FILE *null = fopen("/dev/null", "w");
	assert_int_equal(vv_progress_done(costs, st, "c/s1", 5060, 1, null, &err), MPF_EINPUT);
	assert_true(strstr(err.msg, "no run c/s1") != NULL);
	const char *bad = tmp_write("bad.csv", "event,time,runs,particle_steps,run\ndone,1,,5,a/s1\n");
	err = (struct mpf_error){ 0 };
	assert_int_equal(vv_progress_read(bad, &p, &err), MPF_EINPUT);
	assert_true(strstr(err.msg, "no start row") != NULL);
	err = (struct mpf_error){ 0 };
	assert_int_equal(vv_progress_start(bad, st, NULL, 0, 1, null, &err), MPF_EINPUT);
	assert_true(strstr(err.msg, "not a plan's costs") != NULL);
	fclose(null);
}

static void run_json(const char *dir, long fluid, long steps, const char *wall)
{
	char p[160], text[256];
	snprintf(p, sizeof p, "%s/runs/%s", tmp_dir(), dir);
	assert_int_equal(vv_mkdirs(p), 0);
	snprintf(p, sizeof p, "runs/%s/run.json", dir);
	snprintf(text, sizeof text,
		 "{\n  \"status\": \"ok\",\n  \"wall_s\": %s,\n  \"fluid\": %ld,\n  \"steps\": %ld,\n"
		 "  \"ms_per_step\": {\"total\": 21.870, \"forces\": 4.71}\n}\n",
		 wall, fluid, steps);
	tmp_write(p, text);
}

/* Rows by particle-steps as shown (3 digits), equal ones the later name first. */
/* A case whose finished run took five times its planned particle-steps (an adaptive end
   planned at its shortest): its run still to come is expected to take five times too, the
   other case's as planned. r/s1 done at 5050 with 10 x 50 = 500 against 100 planned, in
   40 s: done 500, left 5 x 100 + 50 = 550, 500 / 1050 = 48%; the rest at r/s1's 40 / 500 s
   per particle-step, 44 s on one job, 22 s on two (not 50 s x 550 / 500 = 55 s, the pace
   so far, which counts none of the runs still going). */
static void test_progress_rate(void **state)
{
	(void)state;
	char text[1024];
	snprintf(text, sizeof text, "run,target,stamp,particle_steps\nr/s1,%s,%s,100\nr/s2,%s,%s,100\nq/s1,%s,%s,50\n",
		 path_of("r1.json"), path_of("r1.cmd"), path_of("r2.json"), path_of("r2.cmd"), path_of("q1.json"),
		 path_of("q1.cmd"));
	char costs[256], st[256];
	snprintf(costs, sizeof costs, "%s", tmp_write("rate.csv", text));
	snprintf(st, sizeof st, "%s", path_of("rate_state.csv"));
	struct mpf_error err = { 0 };
	char *buf = NULL;
	size_t len = 0;
	FILE *m = open_memstream(&buf, &len);
	assert_int_equal(vv_progress_start(costs, st, NULL, 0, 5000, m, &err), MPF_OK);
	tmp_write("r1.json", "{\"status\": \"ok\", \"fluid\": 10, \"steps\": 50, \"wall_s\": 40}");
	assert_int_equal(vv_progress_done(costs, st, "r/s1", 5050, 2, m, &err), MPF_OK);
	fclose(m);
	assert_string_equal(
		buf, "verify: 3 solver runs to do, 250 particle-steps\n"
		     "verify: 1 of 3 runs done, 48% of the particle-steps, 50 s spent, about 22 s left (r/s1)\n");
	free(buf);
	struct vv_progress p;
	assert_int_equal(vv_progress_read(st, &p, &err), MPF_OK);
	assert_true(p.done == 500 && p.total == 1050 && p.timed_wall == 40 && p.timed_steps == 500);
	p.jobs = 1;
	line_is(&p, 5050, "verify: 1 of 3 runs done, 48% of the particle-steps, 50 s spent, about 44 s left (x/s1)\n");
}

static void test_cost_table(void **state)
{
	(void)state;
	run_json("drop/s1", 2809, 5000, "292.4");   /* 1.4045e7 -> 1.4e+07 */
	run_json("drop/s2", 2800, 5000, "286.6");   /* 1.4e7: equal as shown */
	run_json("film/s1", 1200, 3000, "65.9381"); /* 3.6e6, 18.3 us */
	run_json("rise/s1", 4480, 13410, "1443.2"); /* 6.00768e7 */
	char root[256], *buf = NULL;
	size_t len = 0;
	snprintf(root, sizeof root, "%s/runs", tmp_dir());
	FILE *m = open_memstream(&buf, &len);
	struct mpf_error err = { 0 };
	assert_int_equal(vv_cost_table(root, m, &err), MPF_OK);
	fclose(m);
	assert_string_equal(buf, "| run | particles | steps | particle-steps | wall [s] | us per particle-step |\n"
				 "|---|---|---|---|---|---|\n"
				 "| rise/s1 | 4480 | 13410 | 6.01e+07 | 1443 | 24.0 |\n"
				 "| drop/s2 | 2800 | 5000 | 1.4e+07 | 287 | 20.5 |\n"
				 "| drop/s1 | 2809 | 5000 | 1.4e+07 | 292 | 20.8 |\n"
				 "| film/s1 | 1200 | 3000 | 3.6e+06 | 66 | 18.3 |\n"
				 "| **4 runs** | | | **9.17e+07** | **2088** (summed) | |\n");
	free(buf);
	/* no runs: the header and zero totals; a broken run.json names itself */
	snprintf(root, sizeof root, "%s/none", tmp_dir());
	buf = NULL;
	m = open_memstream(&buf, &len);
	assert_int_equal(vv_cost_table(root, m, &err), MPF_OK);
	fclose(m);
	assert_true(strstr(buf, "| **0 runs** | | | **0** | **0** (summed) | |\n") != NULL);
	free(buf);
	tmp_write("runs/film/s1/run.json", "{\"fluid\": ");
	snprintf(root, sizeof root, "%s/runs", tmp_dir());
	FILE *null = fopen("/dev/null", "w");
	assert_int_equal(vv_cost_table(root, null, &err), MPF_EIO);
	assert_true(strstr(err.msg, "film/s1/run.json:1: unreadable JSON") != NULL);
	fclose(null);
}

/* A member as the file writes it (trailing zero kept), nested by object.member. */
static void test_field(void **state)
{
	(void)state;
	run_json("drop/s1", 2809, 5000, "292.40");
	char p[256], *buf = NULL;
	size_t len = 0;
	snprintf(p, sizeof p, "%s/runs/drop/s1/run.json", tmp_dir());
	FILE *m = open_memstream(&buf, &len);
	struct mpf_error err = { 0 };
	assert_int_equal(vv_field(p, "wall_s", m, &err), MPF_OK);
	assert_int_equal(vv_field(p, "ms_per_step.total", m, &err), MPF_OK);
	assert_int_equal(vv_field(p, "fluid", m, &err), MPF_OK);
	assert_int_equal(vv_field(p, "ms_per_step.krylov", m, &err), MPF_EINPUT);
	assert_true(strstr(err.msg, "run.json: no ms_per_step.krylov") != NULL);
	assert_int_equal(vv_field(p, "wall_s.total", m, &err), MPF_EINPUT);
	assert_int_equal(vv_field(p, "total", m, &err), MPF_EINPUT);
	fclose(m);
	assert_string_equal(buf, "292.40\n21.870\n2809\n");
	free(buf);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test_setup_teardown(test_plan_costs, tmp_setup, tmp_teardown),
		cmocka_unit_test_setup_teardown(test_progress_start, tmp_setup, tmp_teardown),
		cmocka_unit_test(test_progress_line),
		cmocka_unit_test_setup_teardown(test_progress_done, tmp_setup, tmp_teardown),
		cmocka_unit_test_setup_teardown(test_progress_rate, tmp_setup, tmp_teardown),
		cmocka_unit_test_setup_teardown(test_cost_table, tmp_setup, tmp_teardown),
		cmocka_unit_test_setup_teardown(test_field, tmp_setup, tmp_teardown),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
