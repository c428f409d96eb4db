/* SPDX-License-Identifier: GPL-3.0-or-later */
/* report-values (the files of report/): the numbers of the report and the data of its figures.
   values.c is the command; the work is split by what it does: selecting runs and data
   (select.c), writing figure data (figdata.c), writing values.tex (tex.c) and its tables
   (tables.c), composing sentences (sentences.c), on common pieces (common.c) and LaTeX's
   text, numbers and macros (latex.c, latex.h). The files are read through libdata
   (data/data.h). */
#ifndef REPORT_VALUES_H
#define REPORT_VALUES_H

#include <stddef.h>
#include <stdio.h>

#include "data.h"

#define PI      3.14159265358979323846
#define PATHLEN 1024

/* The benchmarks of results.json (the case files verify/<name>.ini): the paper's three
   and the flat film, which has no paper value. */
#define NBENCH 4
enum { B_DROP, B_PRESS, B_RISE, B_FILM };
/* The paper's values (seed section 3; NaN for the film) and the reproduction band of
   the brief; the paper's capillary-rise lengths (section 3.3, Fig. 8). */
extern const char *const BENCH[NBENCH];
extern const char *const BENCH_TITLE[NBENCH];

/* What the tool reads and what it found. */
struct ctx {
	char out[PATHLEN], table[PATHLEN], data[PATHLEN], rep[PATHLEN];
	struct json_object *res; /* NULL when results.json is missing or unreadable */
	char res_status[512];
	char dir_drop[PATHLEN], dir_press[PATHLEN], dir_rise[PATHLEN];
	struct data_case table1, casekv;
	int have_table1, have_case;
	double sigma[NBENCH], sigma_err[NBENCH], sigma_spread[NBENCH], paper[NBENCH];
	int nreal[NBENCH];                        /* realisations behind each sigma */
	double scatter[NBENCH];                   /* sqrt(scatter_chi2 / scatter_dof) */
	double theory_stress, theory_stress_se;   /* results.json theory: the face's surface stress */
	char fit_source[128], circle_source[128]; /* where the fitted curves came from */
};

/* --- paths, JSON access, data files (common.c) --- */
int sfmt(char *dst, size_t cap, const char *fmt, ...) __attribute__((format(printf, 3, 4)));
int exists(const char *path);
FILE *open_out(const char *dir, const char *name);
char **list_dir(const char *dir, int *n);
void free_list(char **v, int n);
struct json_object *jkey(struct json_object *o, const char *key);
struct json_object *jpath(struct json_object *o, const char *path);
double jnum(struct json_object *o);
int jbool(struct json_object *o);
const char *jstr(struct json_object *o);
int jnums(struct json_object *o, double *v, int cap);
int said(int st, const struct mpf_error *err);
int load_series(const char *path, struct data_series *s);
int load_table(const char *path, struct data_series *s);
int load_snap(const char *path, struct data_snap *s);
int load_case(const char *path, struct data_case *dc);
void gp_num(FILE *f, const char *name, double v);
struct json_object *bench(const struct ctx *c, int b);
/* results.json's check NAME ("capillary_rise.equilibrium"), or NULL */
struct json_object *check(const struct ctx *c, const char *name);
/* The capillary pressure's two measures: the mechanical (virial) pressure of record and
   the paper's Eq. (6), whichever keys results.json uses for them. */
struct press_fit {
	double sigma, sigma_err, intercept, intercept_err;
};
void press_measures(const struct ctx *c, struct press_fit *mech, struct press_fit *eq6);
/* rho0 = m / l0^2 of the case as run (else table1.ini), NaN if neither says */
double density(const struct ctx *c);
int in_band(const struct ctx *c, int b);
/* name is a word of the blank-separated list (NULL list: every name is) */
int listed(const char *list, const char *name);

/* --- values.tex: page one's values, then every section's writer (tex.c) --- */
void write_values(struct ctx *c);

/* --- selecting runs and data (select.c) --- */
void pick_run(const char *out, const char *cas, int want_largest, char *dir, size_t cap);
void write_select(struct ctx *c);

/* --- figure data (figdata.c) --- */
void write_plot_data(struct ctx *c);

/* --- LaTeX tables (tables.c) --- */
void sigma_row(FILE *f, const struct ctx *c, int b);
void write_checks(FILE *f, const struct ctx *c);
void write_runs(FILE *f, const struct ctx *c);
void write_variants(FILE *f, const struct ctx *c);
void write_bench_details(FILE *f, const struct ctx *c);
void write_table1(FILE *f, const struct ctx *c);

/* --- sentences (sentences.c) --- */
void write_sentences(FILE *f, struct ctx *c);

/* --- the study's sections, "Where methods fail" and "Speed against accuracy", from
   OUT/study/methods.csv and calibration.csv (study.c) --- */
void write_study(FILE *f, struct ctx *c);

/* --- study.tex, the reproduction study's table and conclusions, from OUT/study/adoption.csv
   (vv adopt) and the amplitude/ and settling/ experiments beside it (reproduction.c): 0, or 1
   with a message on stderr --- */
int write_reproduction(FILE *f, const char *adoption);

/* --- another code judged (peers.c): OUT/peers/ (make peers) into OUT/report/peers.tex,
   the report's section, and OUT/peers/peers.csv, the numbers --- */
void write_peers(struct ctx *c);

/* --- page one: against the paper, the consistency gate, the error bars (compare.c) --- */
void write_compare(FILE *f, struct ctx *c);
/* each paper benchmark against the paper, said once (compare.c): page one and the captions */
void say_drop(FILE *f, const struct ctx *c);
void say_pressure(FILE *f, const struct ctx *c);
void say_rise(FILE *f, const struct ctx *c);

/* --- the README's result at a glance, from the recorded gate and the paper (glance.c):
   a Markdown block on f; 0, or 1 with a message on stderr --- */
int write_glance(FILE *f, const char *gate_path, const char *paper_path);

#endif
