/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The particle renderer (render.c: geometry, colours, drawing; render_io.c: the
   command line, errors, the PNG and the frame file for figures/frame.gp). */
#ifndef RENDER_H
#define RENDER_H

#include <stddef.h>

#include "data.h"

#define PROG "render"

/* a field of the snapshot, seen through data_snap */
typedef struct {
	const char *name;
	int ncomp;       /* components per point */
	int is_vector;   /* more than one component: shown by its magnitude */
	const double *v; /* n * ncomp values */
} Field;

/* the image: RGBA, rows bottom-up as GL leaves them */
typedef struct {
	unsigned char *px;
	int w, h;
} Image;

typedef struct {
	unsigned char r, g, b;
} RGB;

/* a colour map: stops at t in [0, 1] */
typedef struct {
	double t;
	RGB c;
} Stop;

typedef struct {
	const char *in, *out, *field, *frame;
	int coolwarm;
	int has_range;
	double lo, hi;
	int has_view;
	double vx0, vy0, vx1, vy1;
	int W, H;      /* 0: automatic */
	double radius; /* 0: automatic */
	double vscale; /* 0: no arrows */
} Opts;

/* print PROG: message and exit 1 (removing a half-written output) or 2 */
void render_fail(const char *fmt, ...) __attribute__((format(printf, 1, 2), noreturn));
void render_usage_error(const char *fmt, ...) __attribute__((format(printf, 1, 2), noreturn));
void *render_xmalloc(size_t n, size_t size);
void render_parse_args(int argc, char **argv, Opts *o);
/* the bottom-up RGBA image as an RGB PNG; 0, or -1 with a message on stderr */
int render_write_png(const char *path, const Image *im);
/* the frame file of --frame; 0, or 1 with a message on stderr */
int render_write_frame(const Opts *o, const struct data_snap *s, const Field *fval, const Stop *cm, int ncm,
		       const double view[4], int pw, int ph, double lo, double hi);

#endif
