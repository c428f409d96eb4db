/* SPDX-License-Identifier: GPL-3.0-or-later */
/* report-values, LaTeX (latex.c): text and numbers made safe for LaTeX, and the macros
   of values.tex, for every section's writer. */
#ifndef REPORT_LATEX_H
#define REPORT_LATEX_H

#include <stdio.h>

struct json_object;

void tex_text(FILE *f, const char *s);
void tex_in_math(FILE *f, const char *fmt, double v);
void tex_num(FILE *f, double v, int digits);
void tex_pm(FILE *f, double v, double e, int digits);
void tex_value(FILE *f, const char *s);
void tex_json(FILE *f, struct json_object *o);
void macro_begin(FILE *f, const char *name);
void macro_end(FILE *f);
void macro_text(FILE *f, const char *name, const char *s);
void macro_num(FILE *f, const char *name, double v, int digits);
/* "pass", "fail" or "unknown" (1, 0, -1), the states report.tex's \Verdict tests */
const char *state(int b);

#endif
