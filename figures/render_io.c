/* SPDX-License-Identifier: GPL-3.0-or-later */
/* render_io.c - the renderer's command line, errors, PNG writer and frame file. */
#include <png.h>

#include <errno.h>
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "render.h"

/* ------------------------------------------------------------------------ */
/* errors                                                                    */
/* ------------------------------------------------------------------------ */

/* The output file, removed if we fail after having started writing it. */
static const char *g_out_partial = NULL;

void render_fail(const char *fmt, ...)
{
	va_list ap;
	fprintf(stderr, PROG ": ");
	va_start(ap, fmt);
	vfprintf(stderr, fmt, ap);
	va_end(ap);
	fputc('\n', stderr);
	if (g_out_partial)
		remove(g_out_partial);
	exit(1);
}

void render_usage_error(const char *fmt, ...)
{
	va_list ap;
	fprintf(stderr, PROG ": ");
	va_start(ap, fmt);
	vfprintf(stderr, fmt, ap);
	va_end(ap);
	fprintf(stderr, "\nTry '" PROG " --help'.\n");
	exit(2);
}

void *render_xmalloc(size_t n, size_t size)
{
	if (n == 0)
		n = 1;
	if (size != 0 && n > SIZE_MAX / size)
		render_fail("out of memory (%zu x %zu bytes)", n, size);
	void *p = malloc(n * size);
	if (!p)
		render_fail("out of memory (%zu x %zu bytes)", n, size);
	return p;
}

static int parse_double(const char *s, double *v)
{
	char *end;
	errno = 0;
	double d = strtod(s, &end);
	if (end == s || *end != '\0')
		return 0;
	if (errno == ERANGE && (d == HUGE_VAL || d == -HUGE_VAL))
		return 0;
	*v = d;
	return 1;
}

static int parse_long(const char *s, long *v)
{
	char *end;
	errno = 0;
	long l = strtol(s, &end, 10);
	if (end == s || *end != '\0' || errno == ERANGE)
		return 0;
	*v = l;
	return 1;
}

/* ------------------------------------------------------------------------ */
/* options                                                                   */
/* ------------------------------------------------------------------------ */


static void help(void)
{
	printf("Usage: " PROG " IN.vtk OUT.png [options]\n"
	       "Render a 2D particle snapshot (legacy VTK ASCII POLYDATA) to a PNG image.\n"
	       "\n"
	       "Each point is drawn as a filled disk, off screen with OSMesa, seen through an\n"
	       "orthographic view of the plane with the aspect ratio preserved, on white. The\n"
	       "image is the view box and nothing else: figures/frame.gp (gnuplot) draws the\n"
	       "axes, labels, colour bar and title around it, from the file --frame writes.\n"
	       "The same input and options give a byte-identical PNG (for a given Mesa driver\n"
	       "and zlib: llvmpipe and softpipe rasterise edges differently).\n"
	       "\n"
	       "Options:\n"
	       "  --field NAME|type   colour by particle type (default: 'type': fluid (0)\n"
	       "                      blue, wall (1) red) or by the scalar field NAME, with a\n"
	       "                      colour map and walls grey. A VECTORS field NAME is\n"
	       "                      shown by its magnitude.\n"
	       "  --range LO HI       colour map range (default: min..max of the non-wall\n"
	       "                      particles; -m..m with m = max |value| for coolwarm)\n"
	       "  --cmap viridis|coolwarm   colour map (default viridis)\n"
	       "  --view X0 Y0 X1 Y1  the box of the plane to show, in data units (default:\n"
	       "                      bounding box of the points plus a 5%% margin, at\n"
	       "                      least 1.5 disk radii); it is\n"
	       "                      widened if needed to fit the image's aspect ratio\n"
	       "  --size W [H]        image size in pixels, 16..8192 (default width 800);\n"
	       "                      without H (or with H = 0) the height follows the\n"
	       "                      aspect ratio of the view\n"
	       "  --radius R          disk radius in data units (default: half the median\n"
	       "                      nearest-neighbour distance); disks are at least 1 px\n"
	       "  --vectors SCALE     draw velocity arrows (VECTORS velocity) of length\n"
	       "                      SCALE*|u| in data units\n"
	       "  --frame FILE        write gnuplot assignments for figures/frame.gp: the\n"
	       "                      image, its view box, the snapshot time and, with a\n"
	       "                      field, its name, range and colour map as a palette\n"
	       "  -h, --help          show this help\n"
	       "\n"
	       "Values that are not finite are drawn magenta. Errors are reported on stderr,\n"
	       "with file and line for malformed input; the exit status is then 1 (2 for a\n"
	       "bad command line).\n");
}

static double arg_num(int argc, char **argv, int *i, const char *opt)
{
	double v;
	if (*i + 1 >= argc)
		render_usage_error("%s needs a number", opt);
	(*i)++;
	if (!parse_double(argv[*i], &v) || !isfinite(v))
		render_usage_error("%s: '%s' is not a finite number", opt, argv[*i]);
	return v;
}

static int arg_int(int argc, char **argv, int *i, const char *opt, int lo, int hi)
{
	long v;
	if (*i + 1 >= argc)
		render_usage_error("%s needs an integer", opt);
	(*i)++;
	if (!parse_long(argv[*i], &v) || v < lo || v > hi)
		render_usage_error("%s: '%s' is not an integer in %d..%d", opt, argv[*i], lo, hi);
	return (int)v;
}

void render_parse_args(int argc, char **argv, Opts *o)
{
	memset(o, 0, sizeof *o);
	o->field = "type";
	int npos = 0;
	for (int i = 1; i < argc; i++) {
		const char *a = argv[i];
		if (strcmp(a, "-h") == 0 || strcmp(a, "--help") == 0) {
			help();
			exit(0);
		} else if (strcmp(a, "--field") == 0) {
			if (i + 1 >= argc || !argv[i + 1][0])
				render_usage_error("--field needs a name");
			o->field = argv[++i];
		} else if (strcmp(a, "--range") == 0) {
			o->lo = arg_num(argc, argv, &i, a);
			o->hi = arg_num(argc, argv, &i, a);
			if (!(o->hi > o->lo) || !isfinite(o->hi - o->lo))
				render_usage_error("--range: need LO < HI (and a finite HI - LO)");
			o->has_range = 1;
		} else if (strcmp(a, "--view") == 0) {
			o->vx0 = arg_num(argc, argv, &i, a);
			o->vy0 = arg_num(argc, argv, &i, a);
			o->vx1 = arg_num(argc, argv, &i, a);
			o->vy1 = arg_num(argc, argv, &i, a);
			if (!(o->vx1 > o->vx0 && o->vy1 > o->vy0))
				render_usage_error("--view: need X0 < X1 and Y0 < Y1");
			if (!isfinite(o->vx1 - o->vx0) || !isfinite(o->vy1 - o->vy0))
				render_usage_error("--view: box too large");
			o->has_view = 1;
		} else if (strcmp(a, "--size") == 0) {
			o->W = arg_int(argc, argv, &i, a, 16, 8192);
			long h;
			o->H = 0;
			if (i + 1 < argc && parse_long(argv[i + 1], &h)) {
				i++;
				if (h != 0 && (h < 16 || h > 8192))
					render_usage_error("--size: height '%s' is not in 16..8192 (or 0)", argv[i]);
				o->H = (int)h;
			}
		} else if (strcmp(a, "--radius") == 0) {
			o->radius = arg_num(argc, argv, &i, a);
			if (!(o->radius > 0))
				render_usage_error("--radius must be positive");
		} else if (strcmp(a, "--vectors") == 0) {
			o->vscale = arg_num(argc, argv, &i, a);
			if (!(o->vscale > 0))
				render_usage_error("--vectors: SCALE must be positive");
		} else if (strcmp(a, "--frame") == 0) {
			if (i + 1 >= argc || !argv[i + 1][0])
				render_usage_error("--frame needs a file name");
			o->frame = argv[++i];
		} else if (strcmp(a, "--cmap") == 0) {
			if (i + 1 >= argc)
				render_usage_error("--cmap needs viridis or coolwarm");
			i++;
			if (strcmp(argv[i], "viridis") == 0)
				o->coolwarm = 0;
			else if (strcmp(argv[i], "coolwarm") == 0)
				o->coolwarm = 1;
			else
				render_usage_error("--cmap: unknown colour map '%s' (viridis or "
						   "coolwarm)",
						   argv[i]);
		} else if (a[0] == '-' && a[1] == '-') {
			render_usage_error("unknown option '%s'", a);
		} else {
			if (npos == 0)
				o->in = a;
			else if (npos == 1)
				o->out = a;
			else
				render_usage_error("unexpected argument '%s'", a);
			npos++;
		}
	}
	if (npos < 2)
		render_usage_error("need an input VTK file and an output PNG file");
}

/* ------------------------------------------------------------------------ */
/* PNG                                                                       */
/* ------------------------------------------------------------------------ */

static void png_fail(png_structp png, png_const_charp msg)
{
	fprintf(stderr, PROG ": libpng: %s\n", msg);
	png_longjmp(png, 1);
}

static void png_warn(png_structp png, png_const_charp msg)
{
	(void)png;
	fprintf(stderr, PROG ": libpng warning: %s\n", msg);
}

/* Write the bottom-up RGBA image as an RGB PNG, top row first. */
int render_write_png(const char *path, const Image *im)
{
	size_t stride = (size_t)im->w * 3;
	unsigned char *rgb = render_xmalloc((size_t)im->h, stride);
	png_bytep *rows = render_xmalloc((size_t)im->h, sizeof *rows);
	for (int y = 0; y < im->h; y++) {
		const unsigned char *src = im->px + 4 * (size_t)(im->h - 1 - y) * im->w;
		unsigned char *dst = rgb + (size_t)y * stride;
		for (int x = 0; x < im->w; x++) {
			dst[3 * x] = src[4 * x];
			dst[3 * x + 1] = src[4 * x + 1];
			dst[3 * x + 2] = src[4 * x + 2];
		}
		rows[y] = dst;
	}
	FILE *fp = fopen(path, "wb");
	if (!fp) {
		fprintf(stderr, PROG ": %s: cannot write: %s\n", path, strerror(errno));
		free(rows);
		free(rgb);
		return -1;
	}
	g_out_partial = path;
	png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, NULL, png_fail, png_warn);
	png_infop info = png ? png_create_info_struct(png) : NULL;
	if (!png || !info) {
		fprintf(stderr, PROG ": libpng: cannot initialise\n");
		png_destroy_write_struct(png ? &png : NULL, NULL);
		fclose(fp);
		remove(path);
		free(rows);
		free(rgb);
		return -1;
	}
	if (setjmp(png_jmpbuf(png))) {
		png_destroy_write_struct(&png, &info);
		fclose(fp);
		remove(path);
		free(rows);
		free(rgb);
		return -1;
	}
	png_init_io(png, fp);
	png_set_IHDR(png, info, (png_uint_32)im->w, (png_uint_32)im->h, 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
		     PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
	png_set_compression_level(png, 6); /* fixed, so the bytes are too */
	png_write_info(png, info);
	png_write_image(png, rows);
	png_write_end(png, NULL);
	png_destroy_write_struct(&png, &info);
	free(rows);
	free(rgb);
	if (fflush(fp) != 0 || ferror(fp)) {
		fprintf(stderr, PROG ": %s: write error: %s\n", path, strerror(errno));
		fclose(fp);
		remove(path);
		return -1;
	}
	if (fclose(fp) != 0) {
		fprintf(stderr, PROG ": %s: write error: %s\n", path, strerror(errno));
		remove(path);
		return -1;
	}
	g_out_partial = NULL;
	return 0;
}

/* ------------------------------------------------------------------------ */
/* the frame: what figures/frame.gp needs to draw the axes around the image  */
/* ------------------------------------------------------------------------ */

/* A text in gnuplot single quotes ('' is a quote). */
static void gp_string(FILE *f, const char *s)
{
	fputc('\'', f);
	for (; *s; s++) {
		if (*s == '\'')
			fputc('\'', f);
		fputc(*s, f);
	}
	fputc('\'', f);
}

int render_write_frame(const Opts *o, const struct data_snap *s, const Field *fval, const Stop *cm, int ncm,
		       const double view[4], int pw, int ph, double lo, double hi)
{
	FILE *f = fopen(o->frame, "w");
	if (!f) {
		fprintf(stderr, PROG ": %s: cannot write: %s\n", o->frame, strerror(errno));
		return 1;
	}
	fprintf(f, "# written by render for figures/frame.gp: the picture and its axes\nimage = ");
	gp_string(f, o->out);
	/* %.17g: the axes must meet the picture's edges to the last bit */
	fprintf(f, "\nx0 = %.17g\ny0 = %.17g\nx1 = %.17g\ny1 = %.17g\npw = %d\nph = %d\n", view[0], view[1], view[2],
		view[3], pw, ph);
	fprintf(f, "have_time = %d\ntime = %.17g\n", isfinite(s->t) ? 1 : 0, isfinite(s->t) ? s->t : 0.0);
	fprintf(f, "have_field = %d\n", fval ? 1 : 0);
	if (fval) {
		char lab[48];
		snprintf(lab, sizeof lab, fval->is_vector ? "|%s|" : "%s", fval->name);
		fputs("field = ", f);
		gp_string(f, lab);
		fprintf(f, "\nlo = %.17g\nhi = %.17g\n", lo, hi);
		/* the colour map the disks were drawn with, as a gnuplot palette */
		fputs("palette = \"", f);
		for (int k = 0; k < ncm; k++)
			fprintf(f, "%s%g '#%02x%02x%02x'", k ? ", " : "", cm[k].t, cm[k].c.r, cm[k].c.g, cm[k].c.b);
		fputs("\"\n", f);
	}
	if (fclose(f) != 0) {
		fprintf(stderr, PROG ": %s: write error\n", o->frame);
		return 1;
	}
	return 0;
}
