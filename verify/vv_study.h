/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The methods study's analysis (`vv study DIR`): from DIR/methods.csv (one row per solver
   run, `vv methods`), DIR/calibration.csv and the series.csv of the run folders the rows
   name, every fit, ratio, front and verdict of the report's "Where methods fail" and
   "Speed against accuracy" sections, written to DIR/analysis.json. The report typesets
   that file and the rows; it computes nothing. The rows are read by one loader, here,
   for both. */
#ifndef VV_STUDY_H
#define VV_STUDY_H

#include <stddef.h>

#include "data.h"

#define VV_STUDY_MAXG   32   /* models, scenes, (model, integrator) groups */
#define VV_STUDY_WITHIN 0.05 /* accurate enough: within 5 % of the converged sigma */

/* the models in the paper's order (the many-body model, then its comparisons): the rows'
   other models follow them in file order */
#define VV_STUDY_NKNOWN 4
extern const char *const vv_study_known[VV_STUDY_NKNOWN];

struct vv_study_run {
	const char *experiment, *scene, *model, *integrator, *status, *cause, *measure, *dir;
	double l0, dt, res, R, t_fail, sigma, sigma_err, sigma_ref, wall_s, psteps;
	double err_theory, err_ref; /* vv methods: |sigma / theory_stress - 1|, |sigma / sigma_ref - 1| */
	double dmin, nn_spread, energy_rise, mom_drift, com_dev, area_ratio, p_int, p_int_err;
	double p_eq6; /* the interior's Eq. (6) pressure: the fluid's own (NaN if absent) */
	int ok;
	int ran; /* reached t_end: ok, or failed only after the fact (energy,
					 clustering), so its measures exist and say how it failed */
};

struct vv_study {
	char dir[1024];
	struct data_text t, cal;
	int have_cal, synthetic;
	struct vv_study_run *r;
	size_t n;
	const char *model[VV_STUDY_MAXG]; /* the known models in their order, then the others */
	int nmodel;
	double target, target_err;      /* the many-body film's sigma (calibration.csv) */
	double rho, re, l0p, dtp, resp; /* Table 1: density m / l0^2, r_e, the paper's setting */
};

/* The rows of DIR/methods.csv, DIR/calibration.csv and Table 1 (table: its file). */
int vv_study_load(struct vv_study *st, const char *dir, const char *table, struct mpf_error *err);
void vv_study_free(struct vv_study *st);
/* The analysis into DIR/analysis.json; vv_study_main is `vv study`. */
int vv_study_write(const char *dir, const char *table, struct mpf_error *err);
int vv_study_main(int argc, char **argv);

/* what the analysis' sections share (vv_study.c) */
int vv_study_is(const char *a, const char *b);
int vv_study_close(double a, double b);
size_t vv_study_pick(const struct vv_study *st, const char *exp, const char *scene, const char *model, size_t *out,
		     size_t cap);
void vv_study_sort(const struct vv_study *st, size_t *v, size_t n, size_t offset);
#define VV_STUDY_SORT(st, v, n, field) vv_study_sort(st, v, n, offsetof(struct vv_study_run, field))
int vv_study_scenes(const struct vv_study *st, const char *exp, const char **sc);
int vv_study_series(const struct vv_study *st, size_t row, struct data_series *s);
struct json_object *vv_study_rows(struct json_object *o, const char *key, const size_t *v, size_t n);

/* the sections (vv_study.c: failures, bulk, momentum; vv_study_speed.c: the rest) */
void vv_study_failures(const struct vv_study *st, struct json_object *o);
void vv_study_bulk(const struct vv_study *st, struct json_object *o);
void vv_study_momentum(const struct vv_study *st, struct json_object *o);
void vv_study_timestep(const struct vv_study *st, struct json_object *o);
void vv_study_kernel(const struct vv_study *st, struct json_object *o);
void vv_study_resolution(const struct vv_study *st, struct json_object *o);
void vv_study_accuracy(const struct vv_study *st, struct json_object *o);

#endif
