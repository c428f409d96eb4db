/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The data library (data/): what the solver writes, the library reads back exactly,
   and a malformed file of each kind gives one error naming the file and the line.
   "Exactly": every number read is the double its text denotes, so printing it again
   in the writer's format gives the writer's text (solver/output.c: %.12g for
   series.csv and positions, %.10g for snapshot fields and velocities). */
#include "data.h"
#include "diagnostics.h"
#include "output.h"
#include "testutil.h"

#define DROP TABLE1 "name = roundtrip\nfluid_disk = 0 0 0.03\nstrain_rate = 0.5\nt_end = 0.004\n"

/* The double that a number printed with fmt reads back as. */
static double printed(const char *fmt, double v)
{
	char b[64];
	snprintf(b, sizeof b, fmt, v);
	return strtod(b, NULL);
}

static char *slurp(const char *path)
{
	FILE *f = fopen(path, "r");
	assert_non_null(f);
	static char b[1 << 16];
	size_t n = fread(b, 1, sizeof b - 1, f);
	b[n] = 0;
	fclose(f);
	return b;
}

/* series.csv: output_series_header and _row, read back and written again with the
   writer's format, is the same text; a few columns against the diagnostics. */
static void test_series_roundtrip(void **state)
{
	(void)state;
	struct sim s;
	sim_from_text(&s, DROP);
	struct mpf_error err = { 0 };
	char path[256];
	snprintf(path, sizeof path, "%s/series.csv", tmp_dir());
	FILE *f = fopen(path, "w");
	assert_non_null(f);
	output_series_header(f);
	double t[4], ekin[4];
	long nint[4];
	for (int k = 0; k < 4; k++) {
		struct diag d;
		sim_diagnose(&s, &d);
		t[k] = d.t, ekin[k] = d.ekin, nint[k] = d.n_int;
		output_series_row(f, &d);
		assert_int_equal(sim_step(&s, &err), MPF_OK);
	}
	fclose(f);
	sim_free(&s);

	struct data_series q;
	assert_int_equal(data_series_read(path, &q, &err), MPF_OK);
	assert_int_equal(q.n, 4);
	for (int k = 0; k < 4; k++) {
		assert_true(data_series_col(&q, "t")[k] == printed("%.12g", t[k]));
		assert_true(data_series_col(&q, "ekin")[k] == printed("%.12g", ekin[k]));
		assert_true(data_series_col(&q, "n_int")[k] == (double)nint[k]);
	}
	char again[1 << 16];
	size_t len = 0;
	for (size_t c = 0; c < q.ncol; c++)
		len += snprintf(again + len, sizeof again - len, "%s%s", c ? "," : "", q.name[c]);
	len += snprintf(again + len, sizeof again - len, "\n");
	for (size_t r = 0; r < q.n; r++) {
		for (size_t c = 0; c < q.ncol; c++)
			len += snprintf(again + len, sizeof again - len, "%s%.12g", c ? "," : "", q.col[c][r]);
		len += snprintf(again + len, sizeof again - len, "\n");
	}
	assert_string_equal(again, slurp(path));
	assert_null(data_series_col(&q, "no_such_column"));
	data_series_free(&q);
}

/* A snapshot: output_vtk, read back, equals the particles to the printed digits. */
static void test_snapshot_roundtrip(void **state)
{
	(void)state;
	struct sim s;
	sim_from_text(&s, DROP);
	struct mpf_error err = { 0 };
	for (int k = 0; k < 3; k++)
		assert_int_equal(sim_step(&s, &err), MPF_OK);
	char path[256];
	snprintf(path, sizeof path, "%s/snap_000003.vtk", tmp_dir());
	assert_int_equal(output_vtk(&s, path, &err), MPF_OK);

	struct data_snap v;
	assert_int_equal(data_snap_read(path, &v, &err), MPF_OK);
	const struct particles *P = &s.P;
	assert_int_equal(v.n, P->n);
	assert_true(v.t == printed("%.6f", s.t));
	assert_true(data_snap_time(path) == v.t);
	assert_int_equal(v.step, s.step);
	const double *type = data_snap_field(&v, "type", 1), *sf = data_snap_field(&v, "surface", 1);
	const double *p = data_snap_field(&v, "pressure", 1), *es = data_snap_field(&v, "e_s", 1);
	const double *u = data_snap_field(&v, "velocity", 3);
	assert_true(type && sf && p && es && u);
	assert_null(data_snap_field(&v, "velocity", 1));
	for (size_t i = 0; i < P->n; i++) {
		assert_true(v.x[i] == printed("%.12g", P->x[i]) && v.y[i] == printed("%.12g", P->y[i]));
		assert_true(type[i] == P->type[i] && sf[i] == P->surface[i]);
		assert_true(p[i] == printed("%.10g", P->p[i]) && es[i] == printed("%.10g", P->es[i]));
		assert_true(u[3 * i] == printed("%.10g", P->u[i]) && u[3 * i + 1] == printed("%.10g", P->v[i]));
		assert_true(u[3 * i + 2] == 0);
	}
	/* written back through the data layer (what report-values writes for Fig. 1) and read
	   again: the same points, fields, time and step, to the bit */
	char path2[256];
	snprintf(path2, sizeof path2, "%s/copy.vtk", tmp_dir());
	assert_int_equal(data_snap_write(path2, &v, "a copy", &err), MPF_OK);
	struct data_snap w;
	assert_int_equal(data_snap_read(path2, &w, &err), MPF_OK);
	assert_int_equal(w.n, v.n);
	assert_int_equal(w.nfield, v.nfield);
	assert_true(w.t == v.t && w.step == v.step);
	for (size_t i = 0; i < v.n; i++)
		assert_true(w.x[i] == v.x[i] && w.y[i] == v.y[i]);
	for (int k = 0; k < v.nfield; k++) {
		assert_string_equal(w.fname[k], v.fname[k]);
		assert_int_equal(w.ncomp[k], v.ncomp[k]);
		for (size_t i = 0; i < v.n * (size_t)v.ncomp[k]; i++)
			assert_true(w.f[k][i] == v.f[k][i]);
	}
	data_snap_free(&w);
	assert_int_not_equal(data_snap_write(path2, &v, "two\nlines", &err), MPF_OK);
	data_snap_free(&v);
	sim_free(&s);

	char **paths;
	size_t n;
	tmp_write("snap_000001.vtk", "");
	tmp_write("snapshot.txt", "");
	assert_int_equal(data_snap_list(tmp_dir(), &paths, &n, &err), MPF_OK);
	assert_int_equal(n, 2);
	assert_non_null(strstr(paths[0], "snap_000001.vtk"));
	assert_non_null(strstr(paths[1], "snap_000003.vtk"));
	data_paths_free(paths, n);
}

/* run.json as mpf writes it (solver/mpf.c), against the run's other files: the mpf of
   this build folder (BUILDDIR), so that make test-sanitize runs the sanitized one. */
static void test_run_roundtrip(void **state)
{
	(void)state;
	const char *mpf = BUILDDIR "/mpf";
	FILE *x = fopen(mpf, "r");
	if (!x)
		skip(); /* `make test` builds it first */
	fclose(x);
	char cmd[1024], dir[256], path[300];
	const char *ini = tmp_write("drop.ini", DROP);
	snprintf(dir, sizeof dir, "%s/run", tmp_dir());
	snprintf(cmd, sizeof cmd, "OMP_NUM_THREADS=1 %s %s --out %s --quiet", mpf, ini, dir);
	assert_int_equal(system(cmd), 0);

	struct mpf_error err = { 0 };
	struct data_run r;
	snprintf(path, sizeof path, "%s/run.json", dir);
	assert_int_equal(data_run_read(path, &r, &err), MPF_OK);
	assert_string_equal(r.status, "ok");
	assert_string_equal(r.name, "roundtrip");
	assert_string_equal(r.message, "");
	assert_true(isfinite(r.wall_s) && r.wall_s >= 0);
	assert_string_equal(r.end, "t_end"); /* no end_watch: the run went to t_end */
	assert_true(isnan(r.t_settled));

	struct data_snap v;
	snprintf(path, sizeof path, "%s/final.vtk", dir);
	assert_int_equal(data_snap_read(path, &v, &err), MPF_OK);
	assert_int_equal(r.particles, v.n);
	assert_int_equal(r.steps, v.step);
	assert_true(fabs(r.t - v.t) <= 5e-7); /* the title has %.6f, run.json %.9g */
	long fluid = 0;
	for (size_t i = 0; i < v.n; i++)
		fluid += data_snap_field(&v, "type", 1)[i] == 0;
	assert_int_equal(r.fluid, fluid);
	data_snap_free(&v);

	struct data_series q;
	snprintf(path, sizeof path, "%s/series.csv", dir);
	assert_int_equal(data_series_read(path, &q, &err), MPF_OK);
	assert_true(q.n >= 2 && fabs(data_series_col(&q, "t")[q.n - 1] - r.t) < 1e-12);
	data_series_free(&q);

	struct data_case dc;
	snprintf(path, sizeof path, "%s/case.txt", dir);
	assert_int_equal(data_case_read(path, &dc, &err), MPF_OK);
	assert_string_equal(data_case_get(&dc, "name"), "roundtrip");
	assert_true(dc.c.t_end == 0.004 && dc.c.fluid_disk.n == 1 && dc.c.fluid_disk.v[0][2] == 0.03);
}

/* A case file through solver/case.c: the text of the given keys as case_write has it. */
static void test_case_file(void **state)
{
	(void)state;
	struct mpf_error err = { 0 };
	struct data_case dc;
	const char *p = tmp_write("table1.ini", "# Table 1\ndt = 0.001\nmu = 1.0e-10\nre = 0.015\nreading = N\n");
	assert_int_equal(data_case_read(p, &dc, &err), MPF_OK);
	assert_int_equal(dc.n, 4);
	assert_string_equal(data_case_get(&dc, "mu"), "1e-10");
	assert_string_equal(data_case_get(&dc, "re"), "0.014999999999999999"); /* %.17g */
	assert_string_equal(data_case_get(&dc, "reading"), "N");
	assert_null(data_case_get(&dc, "strain_clip")); /* not given: no default shown */
	assert_true(dc.c.re == 0.015);
}

static void expect_error(int st, const struct mpf_error *err, const char *path, const char *where)
{
	char want[320];
	snprintf(want, sizeof want, "%s%s", path, where);
	assert_int_not_equal(st, MPF_OK);
	if (!strstr(err->msg, want))
		fail_msg("message '%s' does not name '%s'", err->msg, want);
}

/* One malformed file of each kind: the message names the file and the line. */
static void test_malformed(void **state)
{
	(void)state;
	struct mpf_error err = { 0 };
	struct data_series q;
	const char *p = tmp_write("bad.csv", "t,ekin\n0,1\n0.01,x\n");
	expect_error(data_series_read(p, &q, &err), &err, p, ":3: column 2 (ekin) is not a number");
	memset(&err, 0, sizeof err);
	p = tmp_write("short.csv", "t,ekin,es\n0,1,2\n0.01,1\n");
	expect_error(data_series_read(p, &q, &err), &err, p, ":3: 2 values, the header has 3 columns");
	memset(&err, 0, sizeof err);
	p = tmp_write("empty.csv", "");
	expect_error(data_series_read(p, &q, &err), &err, p, ": empty file");
	/* the judge's tables: comments, and text cells as NaN */
	memset(&err, 0, sizeof err);
	p = tmp_write("table.csv", "# a comment\nrun,t,h1\ns1,0.5,nan\ns2,0.6\n");
	assert_int_equal(data_table_read(p, &q, &err), MPF_OK);
	assert_int_equal(q.n, 2);
	assert_true(isnan(data_series_col(&q, "run")[0]) && data_series_col(&q, "t")[1] == 0.6);
	assert_true(isnan(data_series_col(&q, "h1")[0]) && isnan(data_series_col(&q, "h1")[1]));
	data_series_free(&q);

	struct data_snap v;
	memset(&err, 0, sizeof err);
	p = tmp_write("bad.vtk", "# vtk DataFile Version 3.0\nmpf snapshot t=0.5 step=5\nASCII\nDATASET POLYDATA\n"
				 "POINTS 2 double\n0 0 0\n0.01 zero 0\n");
	expect_error(data_snap_read(p, &v, &err), &err, p, ":7: POINTS: 'zero' is not a number");
	memset(&err, 0, sizeof err);
	p = tmp_write("cut.vtk",
		      "# vtk DataFile Version 3.0\nmpf snapshot t=0.5 step=5\nASCII\nDATASET POLYDATA\n"
		      "POINTS 2 double\n0 0 0\n0.01 0 0\nPOINT_DATA 2\nSCALARS type int 1\nLOOKUP_TABLE default\n0\n");
	expect_error(data_snap_read(p, &v, &err), &err, p, ":12: SCALARS type: end of file after 1 of 2 values");
	memset(&err, 0, sizeof err);
	p = tmp_write("text.vtk", "hello\n");
	expect_error(data_snap_read(p, &v, &err), &err, p, ":1: not a legacy VTK file");

	struct data_run r;
	memset(&err, 0, sizeof err);
	p = tmp_write("run.json", "{\n  \"status\": \"ok\",\n  \"wall_s\": 1.5,\n  \"steps\": 5 6\n}\n");
	expect_error(data_run_read(p, &r, &err), &err, p, ":4: unreadable JSON");
	memset(&err, 0, sizeof err);
	p = tmp_write("cut.json", "{\n  \"status\": \"ok\",\n");
	expect_error(data_run_read(p, &r, &err), &err, p, ":3: unreadable JSON");
	memset(&err, 0, sizeof err);
	p = tmp_write("missing.json", "{}");
	remove(p);
	expect_error(data_run_read(p, &r, &err), &err, p, ": cannot open");

	struct data_case dc;
	memset(&err, 0, sizeof err);
	p = tmp_write("bad.ini", "dt = 0.001\nl0 = fast\n");
	expect_error(data_case_read(p, &dc, &err), &err, p, ":2:");
}

/* results.json's numbers: %.10g, null for NaN and Inf; read back to the same values. */
static void test_json(void **state)
{
	(void)state;
	struct mpf_error err = { 0 };
	struct json_object *o = json_object_new_object(), *back;
	data_json_add(o, "sigma", data_json_num(0.1 / 3));
	data_json_add(o, "missing", data_json_num(NAN));
	data_json_add(o, "radii", data_json_nums((double[]){ 0.05, INFINITY, 1e-300 }, 3));
	data_json_add(o, "reason", json_object_new_string("a \"quote\", a/slash, σ ≤ κ"));
	char path[256];
	snprintf(path, sizeof path, "%s/results.json", tmp_dir());
	assert_int_equal(data_json_write(path, o, &err), MPF_OK);
	json_object_put(o);
	char *text = slurp(path);
	assert_non_null(strstr(text, "\"sigma\": 0.03333333333,"));
	assert_non_null(strstr(text, "\"missing\": null"));
	assert_non_null(strstr(text, "a/slash"));
	assert_int_equal(data_json_read(path, &back, &err), MPF_OK);
	struct json_object *v;
	assert_true(json_object_object_get_ex(back, "sigma", &v) && json_object_get_double(v) == 0.03333333333);
	assert_true(json_object_object_get_ex(back, "radii", &v) && json_object_array_length(v) == 3);
	assert_true(json_object_get_double(json_object_array_get_idx(v, 2)) == 1e-300);
	assert_null(json_object_array_get_idx(v, 1));
	assert_true(json_object_object_get_ex(back, "reason", &v));
	assert_string_equal(json_object_get_string(v), "a \"quote\", a/slash, σ ≤ κ");
	json_object_put(back);
}

/* Tables with text cells (the study's methods.csv): read, written and read again is
   the same text; the first comment line is kept; a number reads as its double, a word
   or "nan" as NaN; a short row is padded, a long one names its line unless the last
   column is named "NAME...", which takes the rest of the row. */
static void test_text_roundtrip(void **state)
{
	(void)state;
	struct mpf_error err = { 0 };
	const char *text = "# SYNTHETIC test data\n"
			   "experiment,model,status,cause,dt,sigma\n"
			   "dt,manybody,ok,none,0.001,0.0412\n"
			   "\n"
			   "dt,pairwise,failed,clustering,0.004,nan\n"
			   "bulk,csf,ok,none,1e-300,\n";
	const char *p = tmp_write("methods.csv", text);
	struct data_text t, u;
	assert_int_equal(data_text_read(p, &t, &err), MPF_OK);
	assert_int_equal(t.n, 3);
	assert_int_equal(t.ncol, 6);
	assert_string_equal(t.comment, "SYNTHETIC test data");
	int model = data_text_col(&t, "model"), dt = data_text_col(&t, "dt"), sigma = data_text_col(&t, "sigma");
	assert_int_equal(model, 1);
	assert_int_equal(data_text_col(&t, "wall_s"), -1);
	assert_string_equal(data_text_get(&t, 1, model), "pairwise");
	assert_string_equal(data_text_get(&t, 1, data_text_col(&t, "cause")), "clustering");
	assert_string_equal(data_text_get(&t, 0, -1), "");
	assert_string_equal(data_text_get(&t, 7, model), "");
	assert_true(data_text_num(&t, 0, dt) == 0.001 && data_text_num(&t, 2, dt) == 1e-300);
	assert_true(data_text_num(&t, 0, sigma) == 0.0412);
	assert_true(isnan(data_text_num(&t, 1, sigma)) && isnan(data_text_num(&t, 2, sigma)));
	assert_true(isnan(data_text_num(&t, 0, model)));
	char q[256];
	snprintf(q, sizeof q, "%s/again.csv", tmp_dir());
	assert_int_equal(data_text_write(q, &t, &err), MPF_OK);
	assert_string_equal(slurp(q), "# SYNTHETIC test data\n"
				      "experiment,model,status,cause,dt,sigma\n"
				      "dt,manybody,ok,none,0.001,0.0412\n"
				      "dt,pairwise,failed,clustering,0.004,nan\n"
				      "bulk,csf,ok,none,1e-300,\n");
	assert_int_equal(data_text_read(q, &u, &err), MPF_OK);
	assert_int_equal(u.n, t.n);
	for (size_t i = 0; i < t.n * t.ncol; i++)
		assert_string_equal(u.cell[i], t.cell[i]);
	data_text_free(&u);
	/* a comma in a cell cannot be written */
	free(t.cell[1]);
	t.cell[1] = strdup("many,body");
	assert_int_equal(data_text_write(q, &t, &err), MPF_EINPUT);
	assert_non_null(strstr(err.msg, "row 1, column model"));
	data_text_free(&t);

	memset(&err, 0, sizeof err);
	p = tmp_write("short.csv", "model,status,cause\npairwise,failed\n");
	assert_int_equal(data_text_read(p, &t, &err), MPF_OK);
	assert_string_equal(data_text_get(&t, 0, 2), "");
	data_text_free(&t);
	p = tmp_write("long.csv", "model,status\npairwise,ok\ntm,failed,nan\n");
	expect_error(data_text_read(p, &t, &err), &err, p, ":3: more cells than the header's 2 columns");
	memset(&err, 0, sizeof err);
	/* a last column "NAME..." takes the rest of a row (settling.csv's R:P pairs) */
	p = tmp_write("rest.csv", "window_end,measure,P_in_R...\n2,Eq6,0.1:0.2,0.2:0.3,0.3:0.4\n4,virial\n");
	assert_int_equal(data_text_read(p, &t, &err), MPF_OK);
	assert_int_equal(t.n, 2);
	assert_int_equal(t.ncol, 3);
	assert_string_equal(data_text_get(&t, 0, 1), "Eq6");
	assert_string_equal(data_text_get(&t, 0, 2), "0.1:0.2,0.2:0.3,0.3:0.4");
	assert_string_equal(data_text_get(&t, 1, 2), "");
	data_text_free(&t);
	p = tmp_write("none.csv", "# only a comment\n");
	expect_error(data_text_read(p, &t, &err), &err, p, ": empty file");
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test_setup_teardown(test_series_roundtrip, tmp_setup, tmp_teardown),
		cmocka_unit_test_setup_teardown(test_snapshot_roundtrip, tmp_setup, tmp_teardown),
		cmocka_unit_test_setup_teardown(test_run_roundtrip, tmp_setup, tmp_teardown),
		cmocka_unit_test_setup_teardown(test_case_file, tmp_setup, tmp_teardown),
		cmocka_unit_test_setup_teardown(test_malformed, tmp_setup, tmp_teardown),
		cmocka_unit_test_setup_teardown(test_json, tmp_setup, tmp_teardown),
		cmocka_unit_test_setup_teardown(test_text_roundtrip, tmp_setup, tmp_teardown),
	};
	return cmocka_run_group_tests(tests, NULL, NULL);
}
