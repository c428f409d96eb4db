/* SPDX-License-Identifier: GPL-3.0-or-later */
/* report-values, the study's two sections (study.c and study_fail.c: "Where methods
   fail"; study_speed.c: "Speed against accuracy"; study_util.c: what they share): the
   typesetting of OUT/study/analysis.json, which `vv study` computes (verify/vv_study.c),
   and of the methods.csv rows it names, read by the harness's own loader. Nothing here
   computes a number. */
#ifndef REPORT_STUDY_H
#define REPORT_STUDY_H

#include <stdio.h>

#include "values.h"
#include "vv_study.h"

struct study {
	struct ctx *c;
	struct vv_study st;    /* the rows */
	struct json_object *a; /* analysis.json */
};

void study_title(FILE *f, const char *model);
void study_cause(FILE *f, const char *c);
void study_gp_str(FILE *f, const char *name, int k, const char *s);
/* the row an analysis entry names (NULL when null or out of range) */
const struct vv_study_run *study_row(const struct study *s, struct json_object *o);
size_t study_len(struct json_object *a);
struct json_object *study_at(struct json_object *a, size_t i);

void study_remove_data(const struct study *s, const char *name); /* a figure's file that has no points */

void study_momentum(FILE *f, struct study *s); /* study_fail.c */
void study_timestep(FILE *f, struct study *s);
void study_kernel(FILE *f, struct study *s);
void study_resolution(FILE *f, struct study *s); /* study_speed.c */
void study_accuracy(FILE *f, struct study *s);

#endif
