/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Output files: series.csv (one row per output interval), legacy-VTK particle
   snapshots (ParaView, figures/render), and run.json (what ran, how long). */
#ifndef MPF_OUTPUT_H
#define MPF_OUTPUT_H

#include <stdio.h>

#include "status.h"

struct diag;
struct sim;

/* A file written atomically: the text goes to a temporary file beside it
   (PATH.tmpPID, same folder, so that rename does not cross file systems) and is
   renamed over PATH on commit. A reader, or make, sees the whole file or none: an
   interrupted run leaves only the temporary file. */
struct output_file {
	FILE *f;
	char path[4096], tmp[4128];
};
int output_open(struct output_file *o, const char *path, struct mpf_error *err);
/* Close and rename; on a write error the temporary file is removed. */
int output_commit(struct output_file *o, struct mpf_error *err);
/* Close and remove the temporary file (safe on an unopened one). */
void output_discard(struct output_file *o);

void output_series_header(FILE *f);
void output_series_row(FILE *f, const struct diag *d);
/* Fields: type, surface, interior, pressure, eps, rho_s, p_s, e_s, velocity. */
/* mkdir -p: 0, or -1 with errno set. */
int output_mkdirs(const char *path);
int output_vtk(const struct sim *s, const char *path, struct mpf_error *err);

#endif
