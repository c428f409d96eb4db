/*
 * render.c - off-screen renderer of 2D particle snapshots.
 *
 * Reads a legacy VTK ASCII file (POLYDATA, as written by the solver), draws
 * every particle as a filled disk with OSMesa (legacy GL 1.x, orthographic
 * projection) into an RGBA buffer, adds a scale bar, the snapshot time, an
 * optional title and, when a scalar field is shown, a colour bar, and writes
 * the result as an 8-bit RGB PNG with libpng.  The output depends only on the
 * input and the options: no time stamp or other varying chunk is written.
 *
 * Text uses a small bitmap font defined below (5x7 cell plus 2 rows of
 * descender), blitted into the buffer at twice its size.
 *
 * Run `render --help` for the command line.
 */
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <png.h>

#include <ctype.h>
#include <errno.h>
#include <float.h>
#include <limits.h>
#include <math.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "data.h"

#define PROG "render"
#define PI 3.14159265358979323846

/* ------------------------------------------------------------------------ */
/* errors                                                                    */
/* ------------------------------------------------------------------------ */

/* The output file, removed if we fail after having started writing it. */
static const char *g_out_partial = NULL;

static void fail(const char *fmt, ...)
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

static void usage_error(const char *fmt, ...)
{
    va_list ap;
    fprintf(stderr, PROG ": ");
    va_start(ap, fmt);
    vfprintf(stderr, fmt, ap);
    va_end(ap);
    fprintf(stderr, "\nTry '" PROG " --help'.\n");
    exit(2);
}

static void *xmalloc(size_t n, size_t size)
{
    if (n == 0)
        n = 1;
    if (size != 0 && n > SIZE_MAX / size)
        fail("out of memory (%zu x %zu bytes)", n, size);
    void *p = malloc(n * size);
    if (!p)
        fail("out of memory (%zu x %zu bytes)", n, size);
    return p;
}

/* ------------------------------------------------------------------------ */
/* the snapshot (read by data/snapshot.c)                                    */
/* ------------------------------------------------------------------------ */

typedef struct {
    const char *name;
    int ncomp;      /* components per point */
    int is_vector;  /* more than one component: shown by its magnitude */
    const double *v;      /* n * ncomp values */
} Field;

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
    double c = (wx > 0 && wy > 0) ? sqrt(wx * wy / (double)n)
                                  : fmax(wx, wy) / (double)n;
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
    long *start = xmalloc(ncell + 1, sizeof *start);
    long *cellof = xmalloc((size_t)n, sizeof *cellof);
    long *order = xmalloc((size_t)n, sizeof *order);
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
        long *fill = xmalloc(ncell, sizeof *fill);
        memcpy(fill, start, ncell * sizeof *fill);
        for (long i = 0; i < n; i++)
            order[fill[cellof[i]]++] = i;
        free(fill);
    }
    double *dist = xmalloc((size_t)n, sizeof *dist);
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
/* bitmap font: 5 columns x 9 rows (rows 0-6 above the baseline, 7-8 below)  */
/* missing rows are blank                                                    */
/* ------------------------------------------------------------------------ */

#define FW 5
#define FH 9
#define FSCALE 2
#define FADV ((FW + 1) * FSCALE)   /* advance per character, pixels */
#define FLINE (FH * FSCALE)        /* text cell height, pixels */
#define FCAP (7 * FSCALE)          /* cap height, pixels */

static const char *const FONT[95][FH] = {
    [' ' - 32] = {NULL},
    ['!' - 32] = {"..#..", "..#..", "..#..", "..#..", "..#..", ".....", "..#.."},
    ['"' - 32] = {".#.#.", ".#.#.", ".#.#."},
    ['#' - 32] = {".#.#.", ".#.#.", "#####", ".#.#.", "#####", ".#.#.", ".#.#."},
    ['$' - 32] = {"..#..", ".####", "#.#..", ".###.", "..#.#", "####.", "..#.."},
    ['%' - 32] = {"##...", "##..#", "...#.", "..#..", ".#...", "#..##", "...##"},
    ['&' - 32] = {".##..", "#..#.", "#.#..", ".#...", "#.#.#", "#..#.", ".##.#"},
    ['\'' - 32] = {"..#..", "..#..", ".#..."},
    ['(' - 32] = {"...#.", "..#..", ".#...", ".#...", ".#...", "..#..", "...#."},
    [')' - 32] = {".#...", "..#..", "...#.", "...#.", "...#.", "..#..", ".#..."},
    ['*' - 32] = {".....", "..#..", "#.#.#", ".###.", "#.#.#", "..#..", "....."},
    ['+' - 32] = {".....", "..#..", "..#..", "#####", "..#..", "..#..", "....."},
    [',' - 32] = {".....", ".....", ".....", ".....", ".....", ".##..", "..#..", ".#..."},
    ['-' - 32] = {".....", ".....", ".....", "#####", ".....", ".....", "....."},
    ['.' - 32] = {".....", ".....", ".....", ".....", ".....", ".##..", ".##.."},
    ['/' - 32] = {"....#", "....#", "...#.", "..#..", ".#...", "#....", "#...."},
    ['0' - 32] = {".###.", "#...#", "#..##", "#.#.#", "##..#", "#...#", ".###."},
    ['1' - 32] = {"..#..", ".##..", "..#..", "..#..", "..#..", "..#..", ".###."},
    ['2' - 32] = {".###.", "#...#", "....#", "...#.", "..#..", ".#...", "#####"},
    ['3' - 32] = {"#####", "...#.", "..#..", "...#.", "....#", "#...#", ".###."},
    ['4' - 32] = {"...#.", "..##.", ".#.#.", "#..#.", "#####", "...#.", "...#."},
    ['5' - 32] = {"#####", "#....", "####.", "....#", "....#", "#...#", ".###."},
    ['6' - 32] = {"..##.", ".#...", "#....", "####.", "#...#", "#...#", ".###."},
    ['7' - 32] = {"#####", "....#", "...#.", "..#..", ".#...", ".#...", ".#..."},
    ['8' - 32] = {".###.", "#...#", "#...#", ".###.", "#...#", "#...#", ".###."},
    ['9' - 32] = {".###.", "#...#", "#...#", ".####", "....#", "...#.", ".##.."},
    [':' - 32] = {".....", ".##..", ".##..", ".....", ".##..", ".##..", "....."},
    [';' - 32] = {".....", ".##..", ".##..", ".....", ".##..", "..#..", ".#..."},
    ['<' - 32] = {"...#.", "..#..", ".#...", "#....", ".#...", "..#..", "...#."},
    ['=' - 32] = {".....", ".....", "#####", ".....", "#####", ".....", "....."},
    ['>' - 32] = {".#...", "..#..", "...#.", "....#", "...#.", "..#..", ".#..."},
    ['?' - 32] = {".###.", "#...#", "....#", "...#.", "..#..", ".....", "..#.."},
    ['@' - 32] = {".###.", "#...#", "....#", ".##.#", "#.#.#", "#.#.#", ".###."},
    ['A' - 32] = {".###.", "#...#", "#...#", "#####", "#...#", "#...#", "#...#"},
    ['B' - 32] = {"####.", "#...#", "#...#", "####.", "#...#", "#...#", "####."},
    ['C' - 32] = {".###.", "#...#", "#....", "#....", "#....", "#...#", ".###."},
    ['D' - 32] = {"###..", "#..#.", "#...#", "#...#", "#...#", "#..#.", "###.."},
    ['E' - 32] = {"#####", "#....", "#....", "####.", "#....", "#....", "#####"},
    ['F' - 32] = {"#####", "#....", "#....", "####.", "#....", "#....", "#...."},
    ['G' - 32] = {".###.", "#...#", "#....", "#.###", "#...#", "#...#", ".####"},
    ['H' - 32] = {"#...#", "#...#", "#...#", "#####", "#...#", "#...#", "#...#"},
    ['I' - 32] = {".###.", "..#..", "..#..", "..#..", "..#..", "..#..", ".###."},
    ['J' - 32] = {"..###", "...#.", "...#.", "...#.", "...#.", "#..#.", ".##.."},
    ['K' - 32] = {"#...#", "#..#.", "#.#..", "##...", "#.#..", "#..#.", "#...#"},
    ['L' - 32] = {"#....", "#....", "#....", "#....", "#....", "#....", "#####"},
    ['M' - 32] = {"#...#", "##.##", "#.#.#", "#.#.#", "#...#", "#...#", "#...#"},
    ['N' - 32] = {"#...#", "#...#", "##..#", "#.#.#", "#..##", "#...#", "#...#"},
    ['O' - 32] = {".###.", "#...#", "#...#", "#...#", "#...#", "#...#", ".###."},
    ['P' - 32] = {"####.", "#...#", "#...#", "####.", "#....", "#....", "#...."},
    ['Q' - 32] = {".###.", "#...#", "#...#", "#...#", "#.#.#", "#..#.", ".##.#"},
    ['R' - 32] = {"####.", "#...#", "#...#", "####.", "#.#..", "#..#.", "#...#"},
    ['S' - 32] = {".####", "#....", "#....", ".###.", "....#", "....#", "####."},
    ['T' - 32] = {"#####", "..#..", "..#..", "..#..", "..#..", "..#..", "..#.."},
    ['U' - 32] = {"#...#", "#...#", "#...#", "#...#", "#...#", "#...#", ".###."},
    ['V' - 32] = {"#...#", "#...#", "#...#", "#...#", "#...#", ".#.#.", "..#.."},
    ['W' - 32] = {"#...#", "#...#", "#...#", "#.#.#", "#.#.#", "#.#.#", ".#.#."},
    ['X' - 32] = {"#...#", "#...#", ".#.#.", "..#..", ".#.#.", "#...#", "#...#"},
    ['Y' - 32] = {"#...#", "#...#", ".#.#.", "..#..", "..#..", "..#..", "..#.."},
    ['Z' - 32] = {"#####", "....#", "...#.", "..#..", ".#...", "#....", "#####"},
    ['[' - 32] = {".###.", ".#...", ".#...", ".#...", ".#...", ".#...", ".###."},
    ['\\' - 32] = {"#....", "#....", ".#...", "..#..", "...#.", "....#", "....#"},
    [']' - 32] = {".###.", "...#.", "...#.", "...#.", "...#.", "...#.", ".###."},
    ['^' - 32] = {"..#..", ".#.#.", "#...#"},
    ['_' - 32] = {".....", ".....", ".....", ".....", ".....", ".....", ".....", "#####"},
    ['`' - 32] = {".#...", "..#.."},
    ['a' - 32] = {".....", ".....", ".###.", "....#", ".####", "#...#", ".####"},
    ['b' - 32] = {"#....", "#....", "#.##.", "##..#", "#...#", "#...#", "####."},
    ['c' - 32] = {".....", ".....", ".###.", "#....", "#....", "#...#", ".###."},
    ['d' - 32] = {"....#", "....#", ".##.#", "#..##", "#...#", "#...#", ".####"},
    ['e' - 32] = {".....", ".....", ".###.", "#...#", "#####", "#....", ".###."},
    ['f' - 32] = {"..##.", ".#..#", ".#...", "###..", ".#...", ".#...", ".#..."},
    ['g' - 32] = {".....", ".....", ".####", "#...#", "#...#", "#...#", ".####", "....#", ".###."},
    ['h' - 32] = {"#....", "#....", "#.##.", "##..#", "#...#", "#...#", "#...#"},
    ['i' - 32] = {"..#..", ".....", ".##..", "..#..", "..#..", "..#..", ".###."},
    ['j' - 32] = {"...#.", ".....", "..##.", "...#.", "...#.", "...#.", "...#.", "#..#.", ".##.."},
    ['k' - 32] = {"#....", "#....", "#..#.", "#.#..", "##...", "#.#..", "#..#."},
    ['l' - 32] = {".##..", "..#..", "..#..", "..#..", "..#..", "..#..", ".###."},
    ['m' - 32] = {".....", ".....", "##.#.", "#.#.#", "#.#.#", "#.#.#", "#.#.#"},
    ['n' - 32] = {".....", ".....", "#.##.", "##..#", "#...#", "#...#", "#...#"},
    ['o' - 32] = {".....", ".....", ".###.", "#...#", "#...#", "#...#", ".###."},
    ['p' - 32] = {".....", ".....", "####.", "#...#", "#...#", "#...#", "####.", "#....", "#...."},
    ['q' - 32] = {".....", ".....", ".####", "#...#", "#...#", "#...#", ".####", "....#", "....#"},
    ['r' - 32] = {".....", ".....", "#.##.", "##..#", "#....", "#....", "#...."},
    ['s' - 32] = {".....", ".....", ".####", "#....", ".###.", "....#", "####."},
    ['t' - 32] = {".#...", ".#...", "###..", ".#...", ".#...", ".#..#", "..##."},
    ['u' - 32] = {".....", ".....", "#...#", "#...#", "#...#", "#..##", ".##.#"},
    ['v' - 32] = {".....", ".....", "#...#", "#...#", "#...#", ".#.#.", "..#.."},
    ['w' - 32] = {".....", ".....", "#...#", "#...#", "#.#.#", "#.#.#", ".#.#."},
    ['x' - 32] = {".....", ".....", "#...#", ".#.#.", "..#..", ".#.#.", "#...#"},
    ['y' - 32] = {".....", ".....", "#...#", "#...#", "#...#", "#...#", ".####", "....#", ".###."},
    ['z' - 32] = {".....", ".....", "#####", "...#.", "..#..", ".#...", "#####"},
    ['{' - 32] = {"...##", "..#..", "..#..", ".#...", "..#..", "..#..", "...##"},
    ['|' - 32] = {"..#..", "..#..", "..#..", "..#..", "..#..", "..#..", "..#..", "..#.."},
    ['}' - 32] = {"##...", "..#..", "..#..", "...#.", "..#..", "..#..", "##..."},
    ['~' - 32] = {".....", ".....", ".#...", "#.#.#", "...#."},
};

/* ------------------------------------------------------------------------ */
/* the image: RGBA, rows bottom-up as GL leaves them; overlay helpers take    */
/* top-down coordinates                                                      */
/* ------------------------------------------------------------------------ */

typedef struct {
    unsigned char *px;
    int w, h;
} Image;

typedef struct {
    unsigned char r, g, b;
} RGB;

static const RGB BLACK = {0, 0, 0};

static void put(Image *im, int x, int y, RGB c)
{
    if (x < 0 || y < 0 || x >= im->w || y >= im->h)
        return;
    unsigned char *p = im->px + 4 * ((size_t)(im->h - 1 - y) * im->w + x);
    p[0] = c.r;
    p[1] = c.g;
    p[2] = c.b;
    p[3] = 255;
}

static void fill_rect(Image *im, int x0, int y0, int w, int h, RGB c)
{
    for (int y = y0; y < y0 + h; y++)
        for (int x = x0; x < x0 + w; x++)
            put(im, x, y, c);
}

static void rect_outline(Image *im, int x0, int y0, int w, int h, RGB c)
{
    fill_rect(im, x0, y0, w, 1, c);
    fill_rect(im, x0, y0 + h - 1, w, 1, c);
    fill_rect(im, x0, y0, 1, h, c);
    fill_rect(im, x0 + w - 1, y0, 1, h, c);
}

static int text_width(const char *s)
{
    size_t n = strlen(s);
    return n ? (int)n * FADV - FSCALE : 0;
}

/* Draw s with its top-left corner at (x, y) (top of the cap height). */
static void draw_text(Image *im, int x, int y, const char *s, RGB c)
{
    for (; *s; s++, x += FADV) {
        unsigned char ch = (unsigned char)*s;
        if (ch < 32 || ch > 126)
            ch = '?';
        const char *const *g = FONT[ch - 32];
        for (int r = 0; r < FH; r++) {
            if (!g[r])
                continue;
            for (int col = 0; col < FW && g[r][col]; col++)
                if (g[r][col] == '#')
                    fill_rect(im, x + col * FSCALE, y + r * FSCALE, FSCALE,
                              FSCALE, c);
        }
    }
}

/* ------------------------------------------------------------------------ */
/* colours                                                                   */
/* ------------------------------------------------------------------------ */

typedef struct {
    double t;
    RGB c;
} Stop;

/* viridis, sampled at nine points */
static const Stop VIRIDIS[] = {
    {0.000, {68, 1, 84}},    {0.125, {72, 40, 120}},  {0.250, {62, 73, 137}},
    {0.375, {49, 104, 142}}, {0.500, {38, 130, 142}}, {0.625, {31, 158, 137}},
    {0.750, {53, 183, 121}}, {0.875, {110, 206, 88}}, {1.000, {253, 231, 37}},
};
/* a diverging blue - grey - red map (Moreland's cool-warm, five points) */
static const Stop COOLWARM[] = {
    {0.00, {59, 76, 192}},   {0.25, {141, 176, 254}}, {0.50, {221, 221, 221}},
    {0.75, {244, 154, 123}}, {1.00, {180, 4, 38}},
};

static const RGB COL_FLUID = {40, 90, 220};
static const RGB COL_WALL = {215, 35, 35};
static const RGB COL_WALL_GREY = {150, 150, 150};
static const RGB COL_OTHER[] = {{40, 160, 60}, {240, 150, 20}, {140, 60, 170}};
static const RGB COL_NONFINITE = {255, 0, 255};
static const RGB COL_FRAME = {120, 120, 120};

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
/* numbers for labels                                                        */
/* ------------------------------------------------------------------------ */

/* a round number (1, 2 or 5 times a power of ten) near x > 0 */
static double nice(double x)
{
    if (!(x > DBL_MIN) || !isfinite(x))
        return x;
    double e = floor(log10(x)), p = pow(10, e), f = x / p;
    double nf = f < 1.5 ? 1 : f < 3.5 ? 2 : f < 7.5 ? 5 : 10;
    return nf * p;
}

static void fmt_tick(char *buf, size_t cap, double v, double step, double amax)
{
    if (fabs(v) < step * 1e-6)
        v = 0.0;
    if (amax >= 1e5 || step < 1e-4) {
        /* enough significant digits to tell neighbouring ticks apart */
        int prec = (int)ceil(log10(amax / step) - 1e-9) + 1;
        prec = prec < 3 ? 3 : prec > 15 ? 15 : prec;
        snprintf(buf, cap, "%.*g", prec, v);
    } else {
        int dec = step >= 1 ? 0 : (int)ceil(-log10(step) - 1e-9);
        if (dec > 6)
            dec = 6;
        snprintf(buf, cap, "%.*f", dec, v);
    }
}

/* Ticks at the multiples of step within [lo, hi]; at most 16. */
static int make_ticks(double lo, double hi, double step, double val[16],
                      char lab[16][32])
{
    double amax = fmax(fabs(lo), fabs(hi));
    if (!(step > 0) || !isfinite(step) || !isfinite(lo / step))
        return 0;
    double t0 = ceil(lo / step - 1e-9) * step;
    int n = 0;
    for (int k = 0; k < 16; k++) {
        double t = t0 + k * step;
        if (t > hi + 1e-9 * step)
            break;
        val[n] = t;
        fmt_tick(lab[n], 32, t, step, amax);
        n++;
    }
    return n;
}

/* ------------------------------------------------------------------------ */
/* options                                                                   */
/* ------------------------------------------------------------------------ */

typedef struct {
    const char *in, *out, *field, *title;
    int coolwarm;
    int has_range;
    double lo, hi;
    int has_view;
    double vx0, vy0, vx1, vy1;
    int W, H;          /* 0: automatic */
    double radius;     /* 0: automatic */
    double vscale;     /* 0: no arrows */
} Opts;

static void help(void)
{
    printf(
"Usage: " PROG " IN.vtk OUT.png [options]\n"
"Render a 2D particle snapshot (legacy VTK ASCII POLYDATA) to a PNG image.\n"
"\n"
"Each point is drawn as a filled disk, off screen with OSMesa, seen through an\n"
"orthographic view of the plane with the aspect ratio preserved, on white.\n"
"A scale bar and the time (t=... from the VTK title line) are drawn below the\n"
"plot.  The same input and options give a byte-identical PNG (for a given\n"
"Mesa driver and zlib: llvmpipe and softpipe rasterise edges differently).\n"
"\n"
"Options:\n"
"  --field NAME|type   colour by particle type (default: 'type': fluid (0)\n"
"                      blue, wall (1) red) or by the scalar field NAME, with a\n"
"                      colour map, walls grey and a colour bar. A VECTORS\n"
"                      field NAME is shown by its magnitude.\n"
"  --range LO HI       colour map range (default: min..max of the non-wall\n"
"                      particles; -m..m with m = max |value| for coolwarm)\n"
"  --cmap viridis|coolwarm   colour map (default viridis)\n"
"  --view X0 Y0 X1 Y1  the box of the plane to show, in data units (default:\n"
"                      bounding box of the points plus a 5%% margin, at\n"
"                      least 1.5 disk radii); it is\n"
"                      widened if needed to fit the image's aspect ratio\n"
"  --size W [H]        image size in pixels, 32..8192 (default width 800);\n"
"                      without H (or with H = 0) the height follows the\n"
"                      aspect ratio of the view\n"
"  --radius R          disk radius in data units (default: half the median\n"
"                      nearest-neighbour distance); disks are at least 1 px\n"
"  --vectors SCALE     draw velocity arrows (VECTORS velocity) of length\n"
"                      SCALE*|u| in data units\n"
"  --title TEXT        a title above the plot (ASCII)\n"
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
        usage_error("%s needs a number", opt);
    (*i)++;
    if (!parse_double(argv[*i], &v) || !isfinite(v))
        usage_error("%s: '%s' is not a finite number", opt, argv[*i]);
    return v;
}

static int arg_int(int argc, char **argv, int *i, const char *opt, int lo,
                   int hi)
{
    long v;
    if (*i + 1 >= argc)
        usage_error("%s needs an integer", opt);
    (*i)++;
    if (!parse_long(argv[*i], &v) || v < lo || v > hi)
        usage_error("%s: '%s' is not an integer in %d..%d", opt, argv[*i], lo,
                    hi);
    return (int)v;
}

static void parse_args(int argc, char **argv, Opts *o)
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
                usage_error("--field needs a name");
            o->field = argv[++i];
        } else if (strcmp(a, "--range") == 0) {
            o->lo = arg_num(argc, argv, &i, a);
            o->hi = arg_num(argc, argv, &i, a);
            if (!(o->hi > o->lo) || !isfinite(o->hi - o->lo))
                usage_error("--range: need LO < HI (and a finite HI - LO)");
            o->has_range = 1;
        } else if (strcmp(a, "--view") == 0) {
            o->vx0 = arg_num(argc, argv, &i, a);
            o->vy0 = arg_num(argc, argv, &i, a);
            o->vx1 = arg_num(argc, argv, &i, a);
            o->vy1 = arg_num(argc, argv, &i, a);
            if (!(o->vx1 > o->vx0 && o->vy1 > o->vy0))
                usage_error("--view: need X0 < X1 and Y0 < Y1");
            if (!isfinite(o->vx1 - o->vx0) || !isfinite(o->vy1 - o->vy0))
                usage_error("--view: box too large");
            o->has_view = 1;
        } else if (strcmp(a, "--size") == 0) {
            o->W = arg_int(argc, argv, &i, a, 32, 8192);
            long h;
            o->H = 0;
            if (i + 1 < argc && parse_long(argv[i + 1], &h)) {
                i++;
                if (h != 0 && (h < 32 || h > 8192))
                    usage_error("--size: height '%s' is not in 32..8192 (or 0)",
                                argv[i]);
                o->H = (int)h;
            }
        } else if (strcmp(a, "--radius") == 0) {
            o->radius = arg_num(argc, argv, &i, a);
            if (!(o->radius > 0))
                usage_error("--radius must be positive");
        } else if (strcmp(a, "--vectors") == 0) {
            o->vscale = arg_num(argc, argv, &i, a);
            if (!(o->vscale > 0))
                usage_error("--vectors: SCALE must be positive");
        } else if (strcmp(a, "--title") == 0) {
            if (i + 1 >= argc)
                usage_error("--title needs a text");
            o->title = argv[++i];
        } else if (strcmp(a, "--cmap") == 0) {
            if (i + 1 >= argc)
                usage_error("--cmap needs viridis or coolwarm");
            i++;
            if (strcmp(argv[i], "viridis") == 0)
                o->coolwarm = 0;
            else if (strcmp(argv[i], "coolwarm") == 0)
                o->coolwarm = 1;
            else
                usage_error("--cmap: unknown colour map '%s' (viridis or "
                            "coolwarm)", argv[i]);
        } else if (a[0] == '-' && a[1] == '-') {
            usage_error("unknown option '%s'", a);
        } else {
            if (npos == 0)
                o->in = a;
            else if (npos == 1)
                o->out = a;
            else
                usage_error("unexpected argument '%s'", a);
            npos++;
        }
    }
    if (npos < 2)
        usage_error("need an input VTK file and an output PNG file");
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
static int write_png(const char *path, const Image *im)
{
    size_t stride = (size_t)im->w * 3;
    unsigned char *rgb = xmalloc((size_t)im->h, stride);
    png_bytep *rows = xmalloc((size_t)im->h, sizeof *rows);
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
    png_structp png =
        png_create_write_struct(PNG_LIBPNG_VER_STRING, NULL, png_fail, png_warn);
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
    png_set_IHDR(png, info, (png_uint_32)im->w, (png_uint_32)im->h, 8,
                 PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
                 PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_set_compression_level(png, 6);   /* fixed, so the bytes are too */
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
/* drawing                                                                   */
/* ------------------------------------------------------------------------ */

#define BATCH 2048   /* disks per glDrawArrays */

/* Vertices (and, for the disks, triangle indices) waiting to be drawn. */
typedef struct {
    GLfloat *xy;
    GLubyte *rgba;
    GLuint *idx;    /* NULL: draw the vertices in order */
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
    parse_args(argc, argv, &o);

    struct data_snap s;
    struct mpf_error rerr = {0};
    if (data_snap_read(o.in, &s, &rerr))
        fail("%s", rerr.msg);
    const long n = (long)s.n;

    /* ---- what to colour by ---- */
    Field ftype_, fval_, fvel_;
    const Field *ftype = get_field(&s, "type", &ftype_) ? &ftype_ : NULL;
    int by_type = strcmp(o.field, "type") == 0;
    if (by_type && !ftype)
        fprintf(stderr, PROG ": %s: warning: no 'type' field; all particles "
                        "drawn as fluid\n", o.in);
    const Field *fval = NULL;
    if (!by_type) {
        fval = get_field(&s, o.field, &fval_) ? &fval_ : NULL;
        if (!fval) {
            fprintf(stderr, PROG ": %s: no field '%s'; the file has:", o.in,
                    o.field);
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
            fail("%s: --vectors needs a VECTORS velocity field", o.in);
    }
    double *val = NULL;
    int *is_wall = xmalloc((size_t)n, sizeof *is_wall);
    for (long i = 0; i < n; i++)
        is_wall[i] = ftype && fabs(ftype->v[i * ftype->ncomp] - 1) < 0.5;
    double lo = 0, hi = 1;
    if (fval) {
        val = xmalloc((size_t)n, sizeof *val);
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
            if (!(hi - lo > 1e-12 * fmax(fabs(lo), fabs(hi))) ||
                !isfinite(hi - lo)) {
                double d = fabs(lo) > 0 ? 0.05 * fabs(lo) : 1;
                if (!isfinite(d))
                    d = 1;
                lo -= d;
                hi += d;
                if (!isfinite(hi - lo))
                    fail("%s: field '%s' has values too large to map", o.in,
                         o.field);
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
        fail("%s: coordinates span too large a range", o.in);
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
    if (!(vx1 > vx0 && vy1 > vy0) || !isfinite(vx1 - vx0) ||
        !isfinite(vy1 - vy0))
        fail("%s: cannot make a view box from these coordinates", o.in);

    /* ---- layout (pixels, top-down) ---- */
    const int pad = 10;
    char tick_lab[16][32];
    double tick_val[16];
    int nticks = 0, barw = 16, ticklen = 5;
    double tick_step = 1;
    char fname_lab[48];
    int right = pad;
    if (fval) {
        tick_step = nice((hi - lo) / 5);
        nticks = make_ticks(lo, hi, tick_step, tick_val, tick_lab);
        snprintf(fname_lab, sizeof fname_lab, fval->is_vector ? "|%s|" : "%s",
                 fval->name);
        int lw = 0;
        for (int k = 0; k < nticks; k++)
            if (text_width(tick_lab[k]) > lw)
                lw = text_width(tick_lab[k]);
        int need = barw + ticklen + 4 + lw;
        int nw = text_width(fname_lab);
        if (nw > 400)
            nw = 400;
        right = 2 * pad + (need > nw ? need : nw) + pad;
    }
    const int left = pad;
    const int top = o.title ? pad + FLINE + 4 : pad;
    const int bottom = pad + FLINE + pad;
    int W, H, pw, ph;
    double vw = vx1 - vx0, vh = vy1 - vy0;
    W = o.W ? o.W : 800;
    pw = W - left - right;
    const int minph = fval ? 100 : 16;   /* room for a colour bar */
    if (pw < 16)
        fail("image width %d too small for the plot (need at least %d)", W,
             left + right + 16);
    if (o.H) {
        H = o.H;
        ph = H - top - bottom;
        if (ph < minph)
            fail("image height %d too small for the plot (need at least %d)",
                 H, top + bottom + minph);
    } else {
        double fph = pw * (vh / vw);
        /* at most 4 times as tall as wide, and within 8192 pixels */
        int maxph = 8192 - top - bottom;
        if (maxph > 4 * W)
            maxph = 4 * W;
        ph = fph > maxph ? maxph : fph < minph ? minph : (int)lround(fph);
        H = ph + top + bottom;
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
    const double ppu = pw / vw;   /* pixels per data unit */
    const int plot_x = left, plot_y = top;

    /* ---- GL ---- */
    Image im;
    im.w = W;
    im.h = H;
    im.px = xmalloc((size_t)W * H, 4);
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
    if (!ctx)
        fail("cannot create an OSMesa context");
    if (!OSMesaMakeCurrent(ctx, im.px, GL_UNSIGNED_BYTE, W, H))
        fail("OSMesaMakeCurrent failed for a %dx%d buffer", W, H);
    {
        GLint mw = 0, mh = 0;
        OSMesaGetIntegerv(OSMESA_MAX_WIDTH, &mw);
        OSMesaGetIntegerv(OSMESA_MAX_HEIGHT, &mh);
        if ((mw > 0 && W > mw) || (mh > 0 && H > mh))
            fail("image %dx%d larger than OSMesa allows (%dx%d)", W, H, mw, mh);
    }
    glDisable(GL_DITHER);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    glDisable(GL_LIGHTING);
    glShadeModel(GL_FLAT);
    glClearColor(1, 1, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    /* GL's y runs upwards: the plot's bottom edge is at H - top - ph */
    int gl_y = H - plot_y - ph;
    glViewport(plot_x, gl_y, pw, ph);
    glScissor(plot_x, gl_y, pw, ph);
    glEnable(GL_SCISSOR_TEST);
    /* coordinates relative to the view centre keep float precision */
    const double cx = 0.5 * (vx0 + vx1), cy = 0.5 * (vy0 + vy1);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-0.5 * vw, 0.5 * vw, -0.5 * vh, 0.5 * vh, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);

    double rd = r * ppu < 1.0 ? 1.0 / ppu : r;   /* at least one pixel */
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
    b.xy = xmalloc((size_t)b.cap * 2, sizeof *b.xy);
    b.rgba = xmalloc((size_t)b.cap * 4, sizeof *b.rgba);
    b.idx = xmalloc((size_t)BATCH * seg * 3, sizeof *b.idx);
    /* disks of at most three pixels across: square points of that size
       look the same and are much cheaper */
    int as_points = rpx < 1.5;
    if (as_points) {
        free(b.idx);
        b.idx = NULL;
        glPointSize(rpx < 1.25 ? 2.0f : 3.0f);   /* rpx >= 1 */
    }
    const Stop *cm = o.coolwarm ? COOLWARM : VIRIDIS;
    int ncm = o.coolwarm ? (int)(sizeof COOLWARM / sizeof *COOLWARM)
                         : (int)(sizeof VIRIDIS / sizeof *VIRIDIS);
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
            if (fmax(x0, x1) < -0.5 * vw || fmin(x0, x1) > 0.5 * vw ||
                fmax(y0, y1) < -0.5 * vh || fmin(y0, y1) > 0.5 * vh)
                continue;
            double h = 0.3 * len, dx = -ux / len * h, dy = -uy / len * h;
            if (b.cap - b.nv < 6)
                batch_flush(&b, GL_LINES);
            batch_vertex(&b, GL_LINES, x0, y0, BLACK);
            batch_vertex(&b, GL_LINES, x1, y1, BLACK);
            batch_vertex(&b, GL_LINES, x1, y1, BLACK);
            batch_vertex(&b, GL_LINES, x1 + ca * dx - sa * dy,
                         y1 + sa * dx + ca * dy, BLACK);
            batch_vertex(&b, GL_LINES, x1, y1, BLACK);
            batch_vertex(&b, GL_LINES, x1 + ca * dx + sa * dy,
                         y1 - sa * dx + ca * dy, BLACK);
        }
        batch_flush(&b, GL_LINES);
    }
    glFinish();
    GLenum err = glGetError();
    if (err != GL_NO_ERROR)
        fail("OpenGL error 0x%04x while drawing", (unsigned)err);
    free(b.xy);
    free(b.rgba);

    /* ---- overlays, drawn into the buffer directly ---- */
    rect_outline(&im, plot_x - 1, plot_y - 1, pw + 2, ph + 2, COL_FRAME);

    if (o.title) {
        int tw = text_width(o.title);
        int tx = plot_x + (pw - tw) / 2;
        if (tx < pad)
            tx = pad;
        draw_text(&im, tx, pad, o.title, BLACK);
    }

    /* scale bar, bottom left: a round length near a fifth of the view */
    {
        double L = nice(vw / 5);
        int len = (int)lround(L * ppu);
        char lab[32];
        snprintf(lab, sizeof lab, "%g", L);
        int y = plot_y + ph + pad;             /* top of the text row */
        int ymid = y + FCAP / 2;
        fill_rect(&im, plot_x, ymid - 1, len, 3, BLACK);
        fill_rect(&im, plot_x, ymid - 5, 2, 11, BLACK);
        fill_rect(&im, plot_x + len - 2, ymid - 5, 2, 11, BLACK);
        draw_text(&im, plot_x + len + 8, y, lab, BLACK);
    }
    /* time, bottom right */
    if (isfinite(s.t)) {
        char lab[64];
        snprintf(lab, sizeof lab, "t=%g", s.t);
        draw_text(&im, plot_x + pw - text_width(lab), plot_y + ph + pad, lab,
                  BLACK);
    }
    /* colour bar, right */
    if (fval) {
        int bx = plot_x + pw + 2 * pad;
        int by = plot_y + FLINE + 12;
        int bh = ph - FLINE - 12 - FCAP / 2;
        if (bh < 8)
            bh = 8;
        /* fewer ticks if the labels would crowd (coarser labels are no
           wider than the ones the layout was made for) */
        while (nticks > 2 && tick_step / (hi - lo) * bh < FLINE + 6) {
            tick_step = nice(2 * tick_step);
            nticks = make_ticks(lo, hi, tick_step, tick_val, tick_lab);
        }
        draw_text(&im, bx, plot_y, fname_lab, BLACK);
        for (int yy = 0; yy < bh; yy++) {
            double t = 1.0 - (yy + 0.5) / bh;
            fill_rect(&im, bx, by + yy, barw, 1, cmap_eval(cm, ncm, t));
        }
        rect_outline(&im, bx - 1, by - 1, barw + 2, bh + 2, BLACK);
        for (int k = 0; k < nticks; k++) {
            double t = (tick_val[k] - lo) / (hi - lo);
            int ty = by + (int)lround((1.0 - t) * (bh - 1));
            fill_rect(&im, bx + barw, ty, ticklen, 1, BLACK);
            draw_text(&im, bx + barw + ticklen + 4, ty - FCAP / 2,
                      tick_lab[k], BLACK);
        }
    }

    int rc = write_png(o.out, &im) == 0 ? 0 : 1;
    OSMesaDestroyContext(ctx);
    free(im.px);
    free(val);
    free(is_wall);
    data_snap_free(&s);
    return rc;
}
