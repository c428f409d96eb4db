/* SPDX-License-Identifier: GPL-3.0-or-later */
/* vv study (verify/vv_study.c, vv_study_speed.c) on a small methods.csv whose answers
   are known: the bulk line fit and its intercept verdict, the Laplace ratio, the
   shrinkage ranking, the stability map against the capillary limit, Richardson's order,
   the Pareto front and the cheapest run within 5 %; a malformed file fails naming its
   line and leaves no analysis behind. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include <json-c/json.h>

#include "testutil.h"
#include "vv_study.h"

#define HEAD                                                                                                       \
	"experiment,scene,model,integrator,l0,dt,res,R,status,cause,t_fail,sigma,sigma_err,wall_s,particle_steps," \
	"dmin,nn_spread,mom_drift,com_dev,area_ratio,p_int,p_int_err,p_eq6,err_theory,err_ref,dir\n"
/* experiment, scene, model, integrator, l0, dt, res, R, status, cause, t_fail */
#define ROW(e, s, m, i, l0, dt, res, R, st, c) e "," s "," m "," i "," l0 "," dt "," res "," R "," st "," c ",nan,"

static struct json_object *get(struct json_object *o, const char *path)
{
	char buf[256];
	snprintf(buf, sizeof buf, "%s", path);
	char *save = NULL;
	for (char *k = strtok_r(buf, ".", &save); k && o; k = strtok_r(NULL, ".", &save)) {
		char *end;
		long i = strtol(k, &end, 10);
		if (*end == 0 && json_object_is_type(o, json_type_array))
			o = json_object_array_get_idx(o, (size_t)i);
		else if (!json_object_object_get_ex(o, k, &o))
			return NULL;
	}
	return o;
}

static double num(struct json_object *o, const char *path)
{
	struct json_object *v = get(o, path);
	return v ? json_object_get_double(v) : NAN;
}

static void test_study_analysis(void **state)
{
	(void)state;
	char dir[300];
	snprintf(dir, sizeof dir, "%s/study", tmp_dir());
	mkdir(dir, 0755);
	/* the pairwise drops on P = 0.088 / R + 0.35 exactly, the many-body ones on
	   P = 0.1 / R; the resolution sweep sigma = 0.1 + 2 l0^1.5 */
	tmp_write("study/calibration.csv", "model,target,target_err\nmanybody,0.1,0.001\n");
	tmp_write(
		"study/methods.csv",
		HEAD
			/* 0 */ ROW("bulk", "drop_rest", "pairwise", "symplectic", "0.01", "0.001", "0.032", "0.1",
				    "ok", "none") "nan,nan,10,1e5,0.9,0.02,nan,nan,0.97,1.23,0.01,nan,nan,nan,\n"
		/* 1 */ ROW("bulk", "drop_rest", "pairwise", "symplectic", "0.01", "0.001", "0.032", "0.2", "ok",
			    "none") "nan,nan,10,1e5,0.9,0.02,nan,nan,0.95,0.79,0.01,nan,nan,nan,\n"
		/* 2 */ ROW("bulk", "drop_rest", "pairwise", "symplectic", "0.01", "0.001", "0.032", "0.4", "ok",
			    "none") "nan,nan,10,1e5,0.9,0.02,nan,nan,0.90,0.57,0.01,0.8,nan,nan,\n"
		/* 3 */ ROW("bulk", "drop_rest", "manybody", "symplectic", "0.01", "0.001", "0.032", "0.1", "ok",
			    "none") "nan,nan,10,1e5,0.9,0.02,nan,nan,0.99,1.0,0.01,nan,nan,nan,\n"
		/* 4 */ ROW("bulk", "drop_rest", "manybody", "symplectic", "0.01", "0.001", "0.032", "0.2", "ok",
			    "none") "nan,nan,10,1e5,0.9,0.02,nan,nan,0.98,0.5,0.01,nan,nan,nan,\n"
		/* 5 */ ROW("bulk", "drop_rest", "manybody", "symplectic", "0.01", "0.001", "0.032", "0.4", "failed",
			    "nan") "nan,nan,10,1e5,nan,nan,nan,nan,nan,nan,nan,nan,nan,nan,\n"
		/* 6-8: the stability map, l0 = 0.01 */
		ROW("dt", "film", "manybody", "symplectic", "0.01", "0.001", "0.032", "nan", "ok", "none") "0.1,0.001,10,1e5,0.9,0.02,nan,nan,nan,nan,nan,nan,nan,nan,\n" ROW(
			"dt", "film", "manybody", "symplectic", "0.01", "0.004", "0.032", "nan", "failed",
			"energy") "0.1,0.001,10,1e5,0.9,0.02,nan,nan,nan,nan,nan,nan,nan,nan,\n" ROW("dt", "film",
												     "manybody",
												     "symplectic",
												     "0.01", "0.002",
												     "0.032", "nan",
												     "ok",
												     "none") "0.1,0.001,10,1e5,0.9,0.02,nan,nan,nan,nan,nan,nan,nan,nan,\n"
		/* 9-12: the resolution sweep, with the cost and error the front is made of */
		ROW("resolution", "film", "manybody", "symplectic", "0.04", "0.001", "0.032", "nan", "ok", "none") "0.116,0.001,1,1e3,0.9,0.02,nan,nan,nan,nan,nan,nan,0.16,0.1,\n" ROW(
			"resolution", "film", "manybody", "symplectic", "0.02", "0.001", "0.032", "nan", "ok",
			"none") "0.10565685,0.001,8,1e4,0.9,0.02,nan,nan,nan,nan,nan,nan,0.05,0.1,\n" ROW("resolution",
													  "film",
													  "manybody",
													  "symplectic",
													  "0.005",
													  "0.001",
													  "0.032",
													  "nan", "ok",
													  "none") "0.10070711,0.001,512,1e6,0.9,0.02,nan,nan,nan,nan,nan,nan,0.08,0.1,\n" ROW("resolution",
																							      "film",
																							      "manybody",
																							      "symplectic",
																							      "0.01",
																							      "0.001",
																							      "0.032",
																							      "nan",
																							      "ok",
																							      "none") "0.102,0.001,64,1e5,0.9,0.02,nan,nan,nan,nan,nan,nan,0.01,0.1,\n");
	const char *table = tmp_write("table1.ini", TABLE1);
	struct mpf_error err = { 0 };
	assert_int_equal(vv_study_write(dir, table, &err), MPF_OK);
	char path[400];
	snprintf(path, sizeof path, "%s/analysis.json", dir);
	struct json_object *a = NULL;
	assert_int_equal(data_json_read(path, &a, &err), MPF_OK);
	assert_int_equal(json_object_get_int(get(a, "runs")), 13);
	assert_true(fabs(num(a, "target") - 0.1) < 1e-12);

	/* bulk: the models in the paper's order (many-body first), the exact line, the
	   intercept 0.35 many standard errors from zero; the many-body drop of R = 0.4 failed */
	assert_string_equal(json_object_get_string(get(a, "bulk.models.0.model")), "manybody");
	assert_string_equal(json_object_get_string(get(a, "bulk.models.1.model")), "pairwise");
	assert_true(fabs(num(a, "bulk.models.1.slope") - 0.088) < 1e-9);
	assert_true(fabs(num(a, "bulk.models.1.intercept") - 0.35) < 1e-9);
	assert_string_equal(json_object_get_string(get(a, "bulk.models.1.intercept_verdict")), "bulk");
	assert_true(fabs(num(a, "bulk.models.0.slope") - 0.1) < 1e-9);
	assert_string_equal(json_object_get_string(get(a, "bulk.models.0.intercept_verdict")), "none");
	assert_int_equal(json_object_get_int(get(a, "bulk.models.0.n")), 2);
	assert_int_equal(json_object_get_int(get(a, "bulk.models.0.failed")), 1);
	assert_int_equal(json_object_get_int(get(a, "bulk.failed.0")), 5);
	/* P R / sigma at R = 0.4: 0.57 * 0.4 / 0.1 */
	assert_true(fabs(num(a, "bulk.models.1.laplace_ratio.2") - 2.28) < 1e-9);
	assert_true(fabs(num(a, "bulk.models.1.eq6_laplace_ratio") - 3.2) < 1e-9);
	assert_string_equal(json_object_get_string(get(a, "bulk.shrank_most")), "pairwise");
	assert_string_equal(json_object_get_string(get(a, "bulk.shrank_least")), "manybody");

	/* the stability map: passes up to 0.002, fails first at 0.004; the capillary limit
	   sqrt(rho l0^3 / (2 pi sigma)) with rho = m / l0^2 = 1 */
	double cap = sqrt(1e-6 / (2 * 3.14159265358979323846 * 0.1));
	assert_true(fabs(num(a, "dt.capillary_limit") - cap) < 1e-12);
	assert_true(fabs(num(a, "dt.groups.0.passed_largest") - 0.002) < 1e-15);
	assert_true(fabs(num(a, "dt.groups.0.failed_smallest") - 0.004) < 1e-15);
	assert_int_equal(json_object_get_int(get(a, "dt.groups.0.failed_row")), 7);
	assert_false(json_object_get_boolean(get(a, "dt.groups.0.larger_passed")));

	/* Richardson over the three finest levels of sigma = 0.1 + 2 l0^1.5 */
	assert_true(fabs(num(a, "resolution.scenes.0.order_richardson") - 1.5) < 1e-4);
	assert_true(fabs(num(a, "resolution.scenes.0.sigma_inf") - 0.1) < 1e-7);
	assert_true(json_object_get_boolean(get(a, "resolution.scenes.0.monotone")));
	assert_int_equal(json_object_get_int(get(a, "resolution.scenes.0.converging.0")), 11); /* finest first */

	/* the front by cost: 1 s (0.16), 8 s (0.05), 64 s (0.01) on it, 512 s (0.08) not;
	   the paper's setting (l0 = 0.01, dt = 0.001, r_es = 0.032) is on it */
	assert_int_equal(json_object_get_int(get(a, "accuracy.pareto")), 3);
	assert_int_equal(json_object_get_int(get(a, "accuracy.paper_on_front")), 1);
	assert_int_equal(json_object_get_int(get(a, "accuracy.smallest")), 2);
	assert_false(json_object_get_boolean(get(a, "accuracy.points.3.pareto")));
	/* within 5 % of the finest sigma 0.10070711 (512 s): the stability map's films (0.7 %,
	   10 s) and l0 = 0.02 (4.9 %, 8 s), the cheapest, 64 times cheaper; l0 = 0.04 is 15 % off */
	assert_int_equal(json_object_get_int(get(a, "accuracy.cheapest.0.converged")), 11);
	assert_int_equal(json_object_get_int(get(a, "accuracy.cheapest.0.best")), 10);
	assert_true(fabs(num(a, "accuracy.cheapest.0.speedup") - 64) < 1e-9);
	json_object_put(a);

	/* a malformed row: the error names the file's line, and the old analysis is gone */
	tmp_write("study/methods.csv",
		  HEAD "bulk,drop_rest,manybody,a,b,c,d,e,f,g,h,i,j,k,l,m,n,o,p,q,r,s,t,u,v,w,x,y\n");
	assert_int_not_equal(vv_study_write(dir, table, &err), MPF_OK);
	assert_non_null(strstr(err.msg, "methods.csv:2:"));
	FILE *f = fopen(path, "r");
	assert_null(f);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_study_analysis),
	};
	return cmocka_run_group_tests(tests, tmp_setup, tmp_teardown);
}
