/* SPDX-License-Identifier: GPL-3.0-or-later */
/* vv stats: the benchmark scripts' statistics (verify/bench.sh, bench_scale.sh), which
   only run the solver and print:
     median [FILE]       the median of the numbers of FILE (standard input: -), one a line
     ratio FILE_A FILE_B the median over the lines of A's number over B's (interleaved
                         rounds: the ratio measured side by side)
     radius CASE N       the radius of a disk of N particles at CASE's l0: l0 sqrt(N / pi)
     t-end CASE STEPS    the end time of STEPS steps at CASE's dt
     scale TABLE         bench_scale's table (N us_simplicial us_supernodal us_amg ...):
                         the growth of each cost per decade of N between neighbouring rows,
                         and the N where AMG becomes cheaper than the faster CHOLMOD
                         factorisation (log-linear between the bracketing rows) */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "data.h"
#include "vv.h"

#define MAXV 4096

static int cmp_double(const void *a, const void *b)
{
	double x = *(const double *)a, y = *(const double *)b;
	return (x > y) - (x < y);
}

double vv_median(double *v, size_t n)
{
	if (!n)
		return NAN;
	qsort(v, n, sizeof *v, cmp_double);
	return n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

/* the numbers of a file, one a line (blank lines skipped; "-": standard input) */
static int numbers(const char *path, double *v, size_t *n)
{
	FILE *f = strcmp(path, "-") ? fopen(path, "r") : stdin;
	if (!f) {
		fprintf(stderr, "vv stats: %s: cannot read\n", path);
		return 2;
	}
	char line[256];
	int st = 0;
	for (int ln = 1; fgets(line, sizeof line, f) && !st; ln++) {
		char *end;
		if (line[strspn(line, " \t\r\n")] == 0)
			continue;
		double x = strtod(line, &end);
		if (end == line || end[strspn(end, " \t\r\n")] != 0 || *n == MAXV) {
			fprintf(stderr, "vv stats: %s:%d: not one number a line\n", path, ln);
			st = 2;
		} else
			v[(*n)++] = x;
	}
	if (f != stdin)
		fclose(f);
	return st;
}

/* growth per decade, "-" where a cost is missing */
static void growth(double a, double b, double d)
{
	if (isnan(a) || isnan(b) || b <= 0)
		fputs("-", stdout);
	else
		printf("%.2f", pow(a / b, 1 / d));
}

static int scale(const char *path)
{
	FILE *f = fopen(path, "r");
	if (!f) {
		fprintf(stderr, "vv stats: %s: cannot read\n", path);
		return 2;
	}
	double row[64][4];
	int nr = 0;
	char line[1024];
	while (nr < 64 && fgets(line, sizeof line, f))
		if (line[0] != '#' &&
		    sscanf(line, "%lf %lf %lf %lf", &row[nr][0], &row[nr][1], &row[nr][2], &row[nr][3]) == 4)
			nr++;
	fclose(f);
	static const char *const name[3] = { "simplicial", "supernodal", "amg" };
	for (int i = 1; i < nr; i++) {
		double d = log10(row[i][0] / row[i - 1][0]);
		printf("growth per decade, N = %.10g to %.10g:", row[i - 1][0], row[i][0]);
		for (int k = 1; k <= 3; k++) {
			printf(" %s ", name[k - 1]);
			growth(row[i][k], row[i - 1][k], d);
			fputs(k < 3 ? "," : "\n", stdout);
		}
	}
	/* the crossover: AMG against the cheaper factorisation */
	double pn = NAN, pd = NAN;
	for (int i = 0; i < nr; i++) {
		double a = row[i][1], b = row[i][2];
		double c = isnan(b) || (!isnan(a) && a <= b) ? a : b;
		if (isnan(row[i][3]) || isnan(c)) {
			puts("crossover: not measured (amg or both CHOLMOD factorisations left out)");
			return 0;
		}
		double dd = row[i][3] - c;
		if (i > 0 && pd > 0 && dd <= 0) {
			double r = log(row[i][0] / pn) * pd / (pd - dd);
			printf("crossover: N = %.0f (AMG cheaper from there on)\n", pn * exp(r));
			return 0;
		}
		pn = row[i][0], pd = dd;
	}
	puts("crossover: none in the measured range (CHOLMOD cheaper throughout)");
	return 0;
}

/* a case file through the solver's parser; its error said on stderr */
static int read_case(const char *path, struct data_case *dc)
{
	struct mpf_error err = { 0 };
	if (!data_case_read(path, dc, &err))
		return 0;
	fprintf(stderr, "vv stats: %s\n", err.msg);
	return 1;
}

int vv_stats_main(int argc, char **argv)
{
	static double a[MAXV], b[MAXV];
	size_t na = 0, nb = 0;
	const char *w = argc > 2 ? argv[2] : "";
	if (!strcmp(w, "median") && argc <= 4) {
		int st = numbers(argc == 4 ? argv[3] : "-", a, &na);
		if (st)
			return st;
		if (!na) {
			fprintf(stderr, "vv stats median: no numbers\n");
			return 1;
		}
		printf("%.10g\n", vv_median(a, na));
		return 0;
	}
	if (!strcmp(w, "ratio") && argc == 5) {
		int st = numbers(argv[3], a, &na);
		if (!st)
			st = numbers(argv[4], b, &nb);
		if (st)
			return st;
		if (!na || na != nb) {
			fprintf(stderr, "vv stats ratio: %s and %s have %zu and %zu numbers\n", argv[3], argv[4], na,
				nb);
			return 1;
		}
		for (size_t i = 0; i < na; i++)
			a[i] /= b[i];
		printf("%.10g\n", vv_median(a, na));
		return 0;
	}
	struct data_case dc;
	if (!strcmp(w, "radius") && argc == 5) {
		if (read_case(argv[3], &dc))
			return 2;
		double n = atof(argv[4]), l0 = dc.c.l0;
		if (!(n > 0) || !(l0 > 0)) {
			fprintf(stderr, "vv stats radius: N = '%s' and the case's l0 = %g must be positive\n", argv[4],
				l0);
			return 2;
		}
		printf("%.6f\n", l0 * sqrt(n / 3.14159265358979323846));
		return 0;
	}
	if (!strcmp(w, "t-end") && argc == 5) {
		if (read_case(argv[3], &dc))
			return 2;
		char *end;
		long steps = strtol(argv[4], &end, 10);
		if (*end || steps < 1) {
			fprintf(stderr, "vv stats t-end: STEPS = '%s' must be a positive whole number\n", argv[4]);
			return 2;
		}
		printf("%.10g\n", (double)steps * dc.c.dt);
		return 0;
	}
	if (!strcmp(w, "scale") && argc == 4)
		return scale(argv[3]);
	fprintf(stderr, "vv stats: expected median [FILE], ratio FILE_A FILE_B, radius CASE N, t-end CASE STEPS or "
			"scale TABLE "
			"(see vv --help)\n");
	return 2;
}
