/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The suite's data files, read and written in one place: what the solver
   writes (series.csv, legacy VTK snapshots, run.json, case.txt and case files) is read
   here by the harness (verify/), the renderer (figures/) and the report tool (report/);
   results.json is written here with json-c. The data flow is solver -> data -> verify
   -> figures/report: this library links libsolver (case parser, status codes) and
   nothing of verify/, figures/ or report/. Functions return MPF_OK or an MPF_E* code
   with a message in struct mpf_error that names the file and, for bad content, the
   line ("path:line: ..."); none prints or exits (house rule 7). */
#ifndef DATA_H
#define DATA_H

#include <stddef.h>
#include <stdio.h>

#include <json-c/json.h>

#include "case.h"
#include "status.h"

/* --- series.csv (solver/output.c): a header of column names, then rows of numbers --- */
struct data_series {
	size_t n, ncol, cap; /* rows, columns, allocated rows */
	char (*name)[24];    /* column names, in file order */
	double **col;        /* col[c][row] */
};
/* Strict: every cell a number (nan and inf included), as many as the header has. */
int data_series_read(const char *path, struct data_series *s, struct mpf_error *err);
/* The harness's figure tables (out/data/NAME.csv): '#' comment lines and blank lines
   are skipped, a cell that is not a number (a run name) reads as NaN, a short row is
   padded with NaN. The header rule and the error messages are those of series.csv. */
int data_table_read(const char *path, struct data_series *s, struct mpf_error *err);
const double *data_series_col(const struct data_series *s, const char *name);
void data_series_free(struct data_series *s);

/* --- CSV tables with text cells (the study's methods.csv, calibration.csv): a header
   of names, then rows of comma-separated cells kept as text (no quoting: a cell holds
   no comma). '#' lines and blank lines are skipped; the first '#' line is kept in
   comment (a fixture says "SYNTHETIC" there). A short row is padded with "", a long
   one is an error naming the line, unless the last column's name ends in "..." (the
   study's settling.csv, "P_in_R..."): that cell holds the rest of the row, commas and
   all (such a table is read, not written). --- */
struct data_text {
	size_t n, ncol;    /* rows, columns */
	char **name;       /* column names */
	char **cell;       /* cell[row * ncol + column] */
	char comment[256]; /* the first comment line without '#', "" if none */
};
int data_text_read(const char *path, struct data_text *t, struct mpf_error *err);
/* The comment line (if any), the header and the rows; a cell with a comma is an error. */
int data_text_write(const char *path, const struct data_text *t, struct mpf_error *err);
int data_text_col(const struct data_text *t, const char *name); /* -1 if none */
/* The cell's text, "" for col < 0 or out of range; as a number, NaN if it is not one. */
const char *data_text_get(const struct data_text *t, size_t row, int col);
double data_text_num(const struct data_text *t, size_t row, int col);
/* The same by the column's name ("" and NaN when there is no such column). */
const char *data_text_get_named(const struct data_text *t, size_t row, const char *name);
double data_text_num_named(const struct data_text *t, size_t row, const char *name);
/* A cell's text as a number: NaN unless the whole text is one. */
double data_cell_num(const char *s);
void data_text_free(struct data_text *t);

/* --- legacy VTK ASCII POLYDATA snapshots (solver/output.c output_vtk): POINTS,
   VERTICES, POINT_DATA with SCALARS (1 to 4 components, LOOKUP_TABLE) and VECTORS --- */
#define DATA_SNAP_FIELDS 24
struct data_snap {
	double t;      /* from the title line "... t=<t> step=<n> ...", NaN if none */
	long step;     /* -1 if none */
	size_t n;      /* points */
	double *x, *y; /* positions (z is dropped: the solver is 2D) */
	int nfield;
	char fname[DATA_SNAP_FIELDS][32];
	int ncomp[DATA_SNAP_FIELDS]; /* 1 for SCALARS, 3 for VECTORS */
	double *f[DATA_SNAP_FIELDS]; /* f[k][i * ncomp + c] */
};
int data_snap_read(const char *path, struct data_snap *s, struct mpf_error *err);
/* Write s as legacy VTK (POINTS at %.12g, VERTICES, each field as SCALARS or VECTORS at
   %.10g, the digits of output_vtk),
   atomically; title is the file's second line (one line, no newline), t and step go
   into it when they are set, as output_vtk writes them, so that data_snap_read gets them back. */
int data_snap_write(const char *path, const struct data_snap *s, const char *title, struct mpf_error *err);
/* A field by name with ncomp components (1: scalar, 3: vector), NULL if none. */
const double *data_snap_field(const struct data_snap *s, const char *name, int ncomp);
void data_snap_free(struct data_snap *s);
/* The time of a snapshot from its title line alone (fast, for listing), NaN if none. */
double data_snap_time(const char *path);
/* Paths of dir/snap_*.vtk in time order (malloc'd array of malloc'd strings). */
int data_snap_list(const char *dir, char ***paths, size_t *n, struct mpf_error *err);
void data_paths_free(char **paths, size_t n);

/* --- run.json (solver/mpf.c): what ran, how it ended, how long it took. A key that
   is absent reads as "" / NaN / 0 (the caller decides); bad JSON is an error. --- */
struct data_run {
	char name[128], status[16]; /* status "ok" or "failed" */
	char message[256];
	char end[16];                 /* "t_end", or "settled" by end_watch; empty when absent */
	double wall_s, t;             /* NaN when absent */
	double t_settled;             /* start of the averaging window of a settled end (NaN) */
	long particles, fluid, steps; /* 0 when absent */
};
int data_run_read(const char *path, struct data_run *r, struct mpf_error *err);

/* --- case files through the solver's one parser (solver/case.c) --- */
#define DATA_CASE_KEYS 96
struct data_case {
	struct case_params c; /* as case_parse reads it (case_finish is not applied) */
	int n;                /* the keys the file gives, as case_write renders them */
	char key[DATA_CASE_KEYS][32], val[DATA_CASE_KEYS][160];
};
int data_case_read(const char *path, struct data_case *dc, struct mpf_error *err);
/* The text of a key the file gives ("0.001", "symplectic"), NULL if it does not. */
const char *data_case_get(const struct data_case *dc, const char *key);

/* --- JSON with json-c --- */
/* A number as the suite writes it, %.10g, or null when not finite. */
struct json_object *data_json_num(double v);
struct json_object *data_json_nums(const double *v, size_t n);
/* Add to an object (key) or append to an array (key NULL); v is taken over. */
void data_json_add(struct json_object *o, const char *key, struct json_object *v);
void data_json_add_num(struct json_object *o, const char *key, double v);
void data_json_add_nums(struct json_object *o, const char *key, const double *v, size_t n);
void data_json_add_str(struct json_object *o, const char *key, const char *s);
void data_json_add_bool(struct json_object *o, const char *key, int b);
/* A new object or array added under key; returned for filling. */
struct json_object *data_json_add_object(struct json_object *o, const char *key);
struct json_object *data_json_add_array(struct json_object *o, const char *key);
/* Write pretty-printed (two blanks per level), a newline at the end. */
int data_json_write(const char *path, struct json_object *o, struct mpf_error *err);
/* Read a JSON object; *o is NULL on error. */
int data_json_read(const char *path, struct json_object **o, struct mpf_error *err);
/* The member at a dotted path of keys ("ms_per_step.total"; keys hold no dot), NULL
   when a key is missing or a step is not an object. */
struct json_object *data_json_get(struct json_object *o, const char *path);

#endif
