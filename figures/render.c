/* SPDX-License-Identifier: GPL-3.0-or-later */
/*
 * render.c - off-screen renderer of 2D particle snapshots.
 *
 * Reads a snapshot (legacy VTK, through data/snapshot.c), draws every particle
 * as a filled disk with OSMesa (legacy GL 1.x, orthographic projection) into an
 * RGBA buffer of exactly the view box, optionally with velocity arrows, and
 * writes it as an 8-bit RGB PNG with libpng. Axes, labels, the colour bar and
 * the title are gnuplot's (figures/frame.gp): --frame writes the view box, the
 * colour range and the colour map for it. The output depends only on the input
 * and the options: no time stamp or other varying chunk is written.
 *
 * Run `render --help` for the command line.
 */

#include <GL/gl.h>
#include <GL/osmesa.h>

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "render.h"

#define PI 3.14159265358979323846

/* ------------------------------------------------------------------------ */
/* the snapshot (read by data/snapshot.c)                                    */
/* ------------------------------------------------------------------------ */


/* The field NAME of the snapshot into f; 0 if there is none. */
static int get_field(const struct data_snap *s, const char *name, Field *f)
{
	for (int k = 0; k < s->nfield; k++)
		if (strcmp(s->fname[k], name) == 0) {
			f->name = s->fname[k];
			f->ncomp = s->ncomp[k];
			f->is_vector = s->ncomp[k] > 1;
			f->v = s->f[k];
			return 1;
		}
	return 0;
}

/* ------------------------------------------------------------------------ */
/* spacing: median nearest-neighbour distance, with a uniform grid           */
/* ------------------------------------------------------------------------ */

static int cmp_double(const void *a, const void *b)
{
	double x = *(const double *)a, y = *(const double *)b;
	return (x > y) - (x < y);
}

static double median_nn(const double *x, const double *y, long n)
{
	if (n < 2)
		return 0;
	double x0 = x[0], x1 = x[0], y0 = y[0], y1 = y[0];
	for (long i = 1; i < n; i++) {
		x0 = fmin(x0, x[i]);
		x1 = fmax(x1, x[i]);
		y0 = fmin(y0, y[i]);
		y1 = fmax(y1, y[i]);
	}
	double wx = x1 - x0, wy = y1 - y0;
	double c = (wx > 0 && wy > 0) ? sqrt(wx * wy / (double)n) : fmax(wx, wy) / (double)n;
	if (!(c > 0) || !isfinite(c))
		return 0;
	long nx, ny;
	for (;;) {
		double fx = floor(wx / c) + 1, fy = floor(wy / c) + 1;
		if (fx * fy <= 4.0 * (double)n + 16) {
			nx = (long)fx;
			ny = (long)fy;
			break;
		}
		c *= 1.5;
	}
	size_t ncell = (size_t)nx * (size_t)ny;
	long *start = render_xmalloc(ncell + 1, sizeof *start);
	long *cellof = render_xmalloc((size_t)n, sizeof *cellof);
	long *order = render_xmalloc((size_t)n, sizeof *order);
	memset(start, 0, (ncell + 1) * sizeof *start);
	for (long i = 0; i < n; i++) {
		long cx = (long)((x[i] - x0) / c), cy = (long)((y[i] - y0) / c);
		cx = cx < 0 ? 0 : cx >= nx ? nx - 1 : cx;
		cy = cy < 0 ? 0 : cy >= ny ? ny - 1 : cy;
		cellof[i] = cy * nx + cx;
		start[cellof[i] + 1]++;
	}
	for (size_t k = 0; k < ncell; k++)
		start[k + 1] += start[k];
	{
		long *fill = render_xmalloc(ncell, sizeof *fill);
		memcpy(fill, start, ncell * sizeof *fill);
		for (long i = 0; i < n; i++)
			order[fill[cellof[i]]++] = i;
		free(fill);
	}
	double *dist = render_xmalloc((size_t)n, sizeof *dist);
	long m = 0;
	long rmax = nx > ny ? nx : ny;
	for (long i = 0; i < n; i++) {
		long cx = cellof[i] % nx, cy = cellof[i] / nx;
		double best = INFINITY;
		for (long r = 0; r <= rmax; r++) {
			for (long dy = -r; dy <= r; dy++) {
				long yy = cy + dy;
				if (yy < 0 || yy >= ny)
					continue;
				long step = (dy == -r || dy == r) ? 1 : 2 * r;
				for (long dx = -r; dx <= r; dx += step) {
					long xx = cx + dx;
					if (xx < 0 || xx >= nx)
						continue;
					long k = yy * nx + xx;
					for (long q = start[k]; q < start[k + 1]; q++) {
						long j = order[q];
						double ddx = x[j] - x[i], ddy = y[j] - y[i];
						double d2 = ddx * ddx + ddy * ddy;
						if (d2 > 0 && d2 < best)
							best = d2;
					}
				}
			}
			if (best <= (double)r * c * (double)r * c)
				break;
		}
		if (isfinite(best))
			dist[m++] = sqrt(best);
	}
	double med = 0;
	if (m > 0) {
		qsort(dist, (size_t)m, sizeof *dist, cmp_double);
		med = (m % 2) ? dist[m / 2] : 0.5 * (dist[m / 2 - 1] + dist[m / 2]);
	}
	free(dist);
	free(order);
	free(cellof);
	free(start);
	return med;
}

/* ------------------------------------------------------------------------ */
/* the image: RGBA, rows bottom-up as GL leaves them                         */
/* ------------------------------------------------------------------------ */


static const RGB BLACK = { 0, 0, 0 };

/* ------------------------------------------------------------------------ */
/* colours                                                                   */
/* ------------------------------------------------------------------------ */


/* viridis, sampled at nine points */
static const Stop VIRIDIS[] = {
	{ 0.000, { 68, 1, 84 } },    { 0.125, { 72, 40, 120 } },  { 0.250, { 62, 73, 137 } },
	{ 0.375, { 49, 104, 142 } }, { 0.500, { 38, 130, 142 } }, { 0.625, { 31, 158, 137 } },
	{ 0.750, { 53, 183, 121 } }, { 0.875, { 110, 206, 88 } }, { 1.000, { 253, 231, 37 } },
};
/* a diverging blue - grey - red map (Moreland's cool-warm, five points) */
static const Stop COOLWARM[] = {
	{ 0.00, { 59, 76, 192 } },   { 0.25, { 141, 176, 254 } }, { 0.50, { 221, 221, 221 } },
	{ 0.75, { 244, 154, 123 } }, { 1.00, { 180, 4, 38 } },
};

static const RGB COL_FLUID = { 40, 90, 220 };
static const RGB COL_WALL = { 215, 35, 35 };
static const RGB COL_WALL_GREY = { 150, 150, 150 };
static const RGB COL_OTHER[] = { { 40, 160, 60 }, { 240, 150, 20 }, { 140, 60, 170 } };
static const RGB COL_NONFINITE = { 255, 0, 255 };

static RGB cmap_eval(const Stop *st, int n, double t)
{
	if (!(t > 0))
		t = 0;
	if (t > 1)
		t = 1;
	int i = 0;
	while (i < n - 2 && t > st[i + 1].t)
		i++;
	double a = (t - st[i].t) / (st[i + 1].t - st[i].t);
	RGB c;
	c.r = (unsigned char)lround(st[i].c.r + a * (st[i + 1].c.r - st[i].c.r));
	c.g = (unsigned char)lround(st[i].c.g + a * (st[i + 1].c.g - st[i].c.g));
	c.b = (unsigned char)lround(st[i].c.b + a * (st[i + 1].c.b - st[i].c.b));
	return c;
}

static RGB type_colour(double t)
{
	if (!isfinite(t))
		return COL_NONFINITE;
	if (fabs(t) > 1e6)
		return COL_WALL_GREY;
	long k = lround(t);
	if (k == 0)
		return COL_FLUID;
	if (k == 1)
		return COL_WALL;
	if (k >= 2 && k <= 4)
		return COL_OTHER[k - 2];
	return COL_WALL_GREY;
}

/* ------------------------------------------------------------------------ */
/* drawing                                                                   */
/* ------------------------------------------------------------------------ */

#define BATCH 2048 /* disks per glDrawArrays */

/* Vertices (and, for the disks, triangle indices) waiting to be drawn. */
typedef struct {
	GLfloat *xy;
	GLubyte *rgba;
	GLuint *idx; /* NULL: draw the vertices in order */
	int nv, cap, ni;
} Batch;

static void batch_flush(Batch *b, GLenum mode)
{
	if (b->nv == 0)
		return;
	glVertexPointer(2, GL_FLOAT, 0, b->xy);
	glColorPointer(4, GL_UNSIGNED_BYTE, 0, b->rgba);
	if (b->idx)
		glDrawElements(mode, b->ni, GL_UNSIGNED_INT, b->idx);
	else
		glDrawArrays(mode, 0, b->nv);
	b->nv = 0;
	b->ni = 0;
}

static void batch_vertex(Batch *b, GLenum mode, double x, double y, RGB c)
{
	if (b->nv == b->cap)
		batch_flush(b, mode);
	b->xy[2 * b->nv] = (GLfloat)x;
	b->xy[2 * b->nv + 1] = (GLfloat)y;
	b->rgba[4 * b->nv] = c.r;
	b->rgba[4 * b->nv + 1] = c.g;
	b->rgba[4 * b->nv + 2] = c.b;
	b->rgba[4 * b->nv + 3] = 255;
	b->nv++;
}

int main(int argc, char **argv)
{
	Opts o;
	render_parse_args(argc, argv, &o);

	struct data_snap s;
	struct mpf_error rerr = { 0 };
	if (data_snap_read(o.in, &s, &rerr))
		render_fail("%s", rerr.msg);
	const long n = (long)s.n;

	/* ---- what to colour by ---- */
	Field ftype_, fval_, fvel_;
	const Field *ftype = get_field(&s, "type", &ftype_) ? &ftype_ : NULL;
	int by_type = strcmp(o.field, "type") == 0;
	if (by_type && !ftype)
		fprintf(stderr,
			PROG ": %s: warning: no 'type' field; all particles "
			     "drawn as fluid\n",
			o.in);
	const Field *fval = NULL;
	if (!by_type) {
		fval = get_field(&s, o.field, &fval_) ? &fval_ : NULL;
		if (!fval) {
			fprintf(stderr, PROG ": %s: no field '%s'; the file has:", o.in, o.field);
			for (int i = 0; i < s.nfield; i++)
				fprintf(stderr, " %s", s.fname[i]);
			fprintf(stderr, s.nfield ? "\n" : " no point fields\n");
			return 1;
		}
	}
	const Field *fvel = NULL;
	if (o.vscale > 0) {
		fvel = get_field(&s, "velocity", &fvel_) ? &fvel_ : NULL;
		if (!fvel || fvel->ncomp < 2)
			render_fail("%s: --vectors needs a VECTORS velocity field", o.in);
	}
	double *val = NULL;
	int *is_wall = render_xmalloc((size_t)n, sizeof *is_wall);
	for (long i = 0; i < n; i++)
		is_wall[i] = ftype && fabs(ftype->v[i * ftype->ncomp] - 1) < 0.5;
	double lo = 0, hi = 1;
	if (fval) {
		val = render_xmalloc((size_t)n, sizeof *val);
		for (long i = 0; i < n; i++) {
			const double *p = fval->v + (size_t)i * fval->ncomp;
			if (fval->is_vector) {
				double m2 = 0;
				for (int k = 0; k < fval->ncomp; k++)
					m2 += p[k] * p[k];
				val[i] = sqrt(m2);
			} else {
				val[i] = p[0];
			}
		}
		if (o.has_range) {
			lo = o.lo;
			hi = o.hi;
		} else {
			/* over the non-wall particles, or all if there are only walls */
			int any = 0;
			for (int pass = 0; pass < 2 && !any; pass++)
				for (long i = 0; i < n; i++) {
					if ((pass == 0 && is_wall[i]) || !isfinite(val[i]))
						continue;
					if (!any) {
						lo = hi = val[i];
						any = 1;
					} else {
						lo = fmin(lo, val[i]);
						hi = fmax(hi, val[i]);
					}
				}
			if (!any) {
				lo = 0;
				hi = 1;
			}
			if (o.coolwarm) {
				double m = fmax(fabs(lo), fabs(hi));
				lo = -m;
				hi = m;
			}
			if (!(hi - lo > 1e-12 * fmax(fabs(lo), fabs(hi))) || !isfinite(hi - lo)) {
				double d = fabs(lo) > 0 ? 0.05 * fabs(lo) : 1;
				if (!isfinite(d))
					d = 1;
				lo -= d;
				hi += d;
				if (!isfinite(hi - lo))
					render_fail("%s: field '%s' has values too large to map", o.in, o.field);
			}
		}
	}

	/* ---- geometry: spacing, radius, view ---- */
	double bx0 = s.x[0], bx1 = s.x[0], by0 = s.y[0], by1 = s.y[0];
	for (long i = 1; i < n; i++) {
		bx0 = fmin(bx0, s.x[i]);
		bx1 = fmax(bx1, s.x[i]);
		by0 = fmin(by0, s.y[i]);
		by1 = fmax(by1, s.y[i]);
	}
	if (!isfinite(bx1 - bx0) || !isfinite(by1 - by0))
		render_fail("%s: coordinates span too large a range", o.in);
	double ext = fmax(bx1 - bx0, by1 - by0);
	double r = o.radius;
	if (r <= 0) {
		double sp = median_nn(s.x, s.y, n);
		if (!(sp > 0))
			sp = ext > 0 ? ext / 100 : fmax(1e-3 * fmax(fabs(bx0), fabs(by0)), 1e-3);
		r = 0.5 * sp;
	}
	double vx0, vy0, vx1, vy1;
	if (o.has_view) {
		vx0 = o.vx0;
		vy0 = o.vy0;
		vx1 = o.vx1;
		vy1 = o.vy1;
	} else {
		double mx = fmax(0.05 * (bx1 - bx0), 1.5 * r);
		double my = fmax(0.05 * (by1 - by0), 1.5 * r);
		vx0 = bx0 - mx;
		vx1 = bx1 + mx;
		vy0 = by0 - my;
		vy1 = by1 + my;
	}
	if (!(vx1 > vx0 && vy1 > vy0) || !isfinite(vx1 - vx0) || !isfinite(vy1 - vy0))
		render_fail("%s: cannot make a view box from these coordinates", o.in);

	/* ---- size (pixels): the image is the view box ---- */
	int W, H, pw, ph;
	double vw = vx1 - vx0, vh = vy1 - vy0;
	W = pw = o.W ? o.W : 800;
	if (o.H) {
		H = ph = o.H;
	} else {
		double fph = pw * (vh / vw);
		/* at most 4 times as tall as wide, and within 8192 pixels */
		int maxph = 8192 < 4 * W ? 8192 : 4 * W;
		ph = fph > maxph ? maxph : fph < 16 ? 16 : (int)lround(fph);
		H = ph;
	}
	/* widen the view to the plot's aspect ratio, about its centre */
	{
		double cx = 0.5 * (vx0 + vx1), cy = 0.5 * (vy0 + vy1);
		double a = (double)pw / ph;
		if (vw / vh < a)
			vw = vh * a;
		else
			vh = vw / a;
		vx0 = cx - 0.5 * vw;
		vx1 = cx + 0.5 * vw;
		vy0 = cy - 0.5 * vh;
		vy1 = cy + 0.5 * vh;
	}
	const double ppu = pw / vw; /* pixels per data unit */

	/* ---- GL ---- */
	Image im;
	im.w = W;
	im.h = H;
	im.px = render_xmalloc((size_t)W * H, 4);
	OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
	if (!ctx)
		render_fail("cannot create an OSMesa context");
	if (!OSMesaMakeCurrent(ctx, im.px, GL_UNSIGNED_BYTE, W, H))
		render_fail("OSMesaMakeCurrent failed for a %dx%d buffer", W, H);
	{
		GLint mw = 0, mh = 0;
		OSMesaGetIntegerv(OSMESA_MAX_WIDTH, &mw);
		OSMesaGetIntegerv(OSMESA_MAX_HEIGHT, &mh);
		if ((mw > 0 && W > mw) || (mh > 0 && H > mh))
			render_fail("image %dx%d larger than OSMesa allows (%dx%d)", W, H, mw, mh);
	}
	glDisable(GL_DITHER);
	glDisable(GL_DEPTH_TEST);
	glDisable(GL_BLEND);
	glDisable(GL_LIGHTING);
	glShadeModel(GL_FLAT);
	glClearColor(1, 1, 1, 1);
	glClear(GL_COLOR_BUFFER_BIT);
	glViewport(0, 0, pw, ph);
	/* coordinates relative to the view centre keep float precision */
	const double cx = 0.5 * (vx0 + vx1), cy = 0.5 * (vy0 + vy1);
	glMatrixMode(GL_PROJECTION);
	glLoadIdentity();
	glOrtho(-0.5 * vw, 0.5 * vw, -0.5 * vh, 0.5 * vh, -1, 1);
	glMatrixMode(GL_MODELVIEW);
	glLoadIdentity();
	glEnableClientState(GL_VERTEX_ARRAY);
	glEnableClientState(GL_COLOR_ARRAY);

	double rd = r * ppu < 1.0 ? 1.0 / ppu : r; /* at least one pixel */
	/* segments: enough for a round outline at this size in pixels */
	double rpx = rd * ppu;
	int seg = rpx < 2 ? 8 : rpx < 10 ? 16 : rpx < 40 ? 24 : 48;
	double cs[49], sn[49];
	for (int k = 0; k <= seg; k++) {
		double a = 2 * PI * k / seg;
		cs[k] = rd * cos(a);
		sn[k] = rd * sin(a);
	}
	/* each disk is a fan of seg triangles around its centre, drawn as
       indexed triangles so that many disks go in one call */
	Batch b;
	b.cap = BATCH * (seg + 1);
	b.nv = b.ni = 0;
	b.xy = render_xmalloc((size_t)b.cap * 2, sizeof *b.xy);
	b.rgba = render_xmalloc((size_t)b.cap * 4, sizeof *b.rgba);
	b.idx = render_xmalloc((size_t)BATCH * seg * 3, sizeof *b.idx);
	/* disks of at most three pixels across: square points of that size
       look the same and are much cheaper */
	int as_points = rpx < 1.5;
	if (as_points) {
		free(b.idx);
		b.idx = NULL;
		glPointSize(rpx < 1.25 ? 2.0f : 3.0f); /* rpx >= 1 */
	}
	const Stop *cm = o.coolwarm ? COOLWARM : VIRIDIS;
	int ncm = o.coolwarm ? (int)(sizeof COOLWARM / sizeof *COOLWARM) : (int)(sizeof VIRIDIS / sizeof *VIRIDIS);
	for (long i = 0; i < n; i++) {
		double px = s.x[i], py = s.y[i];
		if (px + rd < vx0 || px - rd > vx1 || py + rd < vy0 || py - rd > vy1)
			continue;
		RGB c;
		if (by_type)
			c = ftype ? type_colour(ftype->v[i * ftype->ncomp]) : COL_FLUID;
		else if (is_wall[i])
			c = COL_WALL_GREY;
		else if (!isfinite(val[i]))
			c = COL_NONFINITE;
		else
			c = cmap_eval(cm, ncm, (val[i] - lo) / (hi - lo));
		px -= cx;
		py -= cy;
		if (as_points) {
			batch_vertex(&b, GL_POINTS, px, py, c);
			continue;
		}
		if (b.cap - b.nv < seg + 1)
			batch_flush(&b, GL_TRIANGLES);
		GLuint c0 = (GLuint)b.nv;
		batch_vertex(&b, GL_TRIANGLES, px, py, c);
		for (int k = 0; k < seg; k++) {
			batch_vertex(&b, GL_TRIANGLES, px + cs[k], py + sn[k], c);
			b.idx[b.ni++] = c0;
			b.idx[b.ni++] = c0 + 1 + (GLuint)k;
			b.idx[b.ni++] = c0 + 1 + (GLuint)((k + 1) % seg);
		}
	}
	batch_flush(&b, as_points ? GL_POINTS : GL_TRIANGLES);
	free(b.idx);
	b.idx = NULL;

	if (fvel) {
		const double ca = cos(25 * PI / 180), sa = sin(25 * PI / 180);
		glLineWidth(1);
		for (long i = 0; i < n; i++) {
			const double *u = fvel->v + (size_t)i * fvel->ncomp;
			double ux = u[0] * o.vscale, uy = u[1] * o.vscale;
			double len = sqrt(ux * ux + uy * uy);
			if (!isfinite(len) || len * ppu < 0.5)
				continue;
			double x0 = s.x[i] - cx, y0 = s.y[i] - cy;
			double x1 = x0 + ux, y1 = y0 + uy;
			if (fmax(x0, x1) < -0.5 * vw || fmin(x0, x1) > 0.5 * vw || fmax(y0, y1) < -0.5 * vh ||
			    fmin(y0, y1) > 0.5 * vh)
				continue;
			double h = 0.3 * len, dx = -ux / len * h, dy = -uy / len * h;
			if (b.cap - b.nv < 6)
				batch_flush(&b, GL_LINES);
			batch_vertex(&b, GL_LINES, x0, y0, BLACK);
			batch_vertex(&b, GL_LINES, x1, y1, BLACK);
			batch_vertex(&b, GL_LINES, x1, y1, BLACK);
			batch_vertex(&b, GL_LINES, x1 + ca * dx - sa * dy, y1 + sa * dx + ca * dy, BLACK);
			batch_vertex(&b, GL_LINES, x1, y1, BLACK);
			batch_vertex(&b, GL_LINES, x1 + ca * dx + sa * dy, y1 - sa * dx + ca * dy, BLACK);
		}
		batch_flush(&b, GL_LINES);
	}
	glFinish();
	GLenum err = glGetError();
	if (err != GL_NO_ERROR)
		render_fail("OpenGL error 0x%04x while drawing", (unsigned)err);
	free(b.xy);
	free(b.rgba);

	int rc = render_write_png(o.out, &im) == 0 ? 0 : 1;
	if (rc == 0 && o.frame)
		rc = render_write_frame(&o, &s, fval, cm, ncm, (double[4]){ vx0, vy0, vx1, vy1 }, pw, ph, lo, hi);
	OSMesaDestroyContext(ctx);
	free(im.px);
	free(val);
	free(is_wall);
	data_snap_free(&s);
	return rc;
}
