/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Are the errors of record right? Over the realisations, the observed scatter should
   match the reported error within a factor of about 1.5.

   Input: G results.json files, each the judgement of an independent set of K
   realisations of the same subset (disjoint seeds: `make study-error-bars` judges seeds
   1-3, 4-6 and 7-9). For every estimate q (each benchmark's sigma and, where the judge
   gives one, its sigma_energy) with values x_g and reported standard errors e_g:
     chi2_q = sum_g (x_g - xbar)^2 / mean_g(e_g^2),   dof_q = G - 1,
   xbar the plain mean. This sets the observed scatter of independent estimates against
   the error one estimate reports. The mean of e_g^2 rather than each e_g is used
   because each e_g is itself an estimate: a set whose realisations happen to agree
   would otherwise weigh its own value alone.
   Expectation when the errors are right: if each e_g^2 is the unbiased sd^2 / K of its
   set's K realisations, chi2_q / dof_q is F-distributed with (G - 1, nu = G (K - 1))
   degrees of freedom, of mean nu / (nu - 2) (1.5 for G = K = 3), not 1. So the ratio
   of an estimate is sqrt((chi2_q / dof_q) / (nu / (nu - 2))), and the pooled ratio
   sqrt(sum chi2_q / sum dof_q nu_q / (nu_q - 2)); it must lie within VV_ERRBAR_FACTOR
   either way. K is the length of the benchmark's sigma_realisations. Errors that take
   the within-run error where it is larger (sqrt(max(sd^2, rms se^2) / K)) or that
   include a lack of fit no seed changes (the Laplace line's Birge factor) are larger
   than sd / sqrt(K), and give a ratio below 1. Few sets make a noisy ratio: each row
   also gives the 5th and 95th percentiles of the ratio that right errors of the same
   design (G sets of K normal realisations, each reporting sd / sqrt(K)) give, from
   20,000 draws of a fixed generator (vv_coverage_range). The rule was fixed before the
   sets 4-6 and 7-9 were judged. */
#include <json-c/json.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "data.h"
#include "vv.h"

double vv_coverage_expect(int g, int k)
{
	int nu = g * (k - 1);
	return nu > 2 ? (double)nu / (nu - 2) : NAN;
}

double vv_coverage_chi2(const double *x, const double *e, int g, int *dof, double *mean, double *sd, double *rms)
{
	double m = 0.0, e2 = 0.0;
	for (int i = 0; i < g; i++) {
		m += x[i];
		e2 += e[i] * e[i];
	}
	m /= g;
	e2 /= g;
	double c = 0.0;
	for (int i = 0; i < g; i++)
		c += (x[i] - m) * (x[i] - m);
	*dof = g - 1;
	if (mean)
		*mean = m;
	if (sd)
		*sd = g > 1 ? sqrt(c / (g - 1)) : NAN;
	if (rms)
		*rms = sqrt(e2);
	return g > 1 && e2 > 0.0 ? c / e2 : NAN;
}

/* about normal: the sum of 12 uniforms of a 64-bit LCG, minus 6 */
static double normal(unsigned long long *r)
{
	double u = 0;
	for (int k = 0; k < 12; k++) {
		*r = *r * 6364136223846793005ULL + 1442695040888963407ULL;
		u += (double)(*r >> 11) / 9007199254740992.0;
	}
	return u - 6.0;
}

static int cmp(const void *a, const void *b)
{
	double x = *(const double *)a, y = *(const double *)b;
	return (x > y) - (x < y);
}

int vv_coverage_range(int g, const int *k, int q, double *lo, double *hi)
{
	enum { DRAWS = 20000 };
	double *r = malloc(DRAWS * sizeof *r);
	if (!r || g < 2 || g > VV_COVERAGE_MAX || q < 1) {
		free(r);
		return -1;
	}
	unsigned long long st = 20261217;
	for (int d = 0; d < DRAWS; d++) {
		double chi2 = 0, expect = 0;
		for (int j = 0; j < q; j++) {
			double x[VV_COVERAGE_MAX], e[VV_COVERAGE_MAX];
			for (int s = 0; s < g; s++) {
				double y[VV_MAX_REAL], m = 0, v = 0;
				for (int i = 0; i < k[j]; i++)
					m += (y[i] = normal(&st)) / k[j];
				for (int i = 0; i < k[j]; i++)
					v += (y[i] - m) * (y[i] - m) / (k[j] - 1);
				x[s] = m;
				e[s] = sqrt(v / k[j]);
			}
			int dof;
			chi2 += vv_coverage_chi2(x, e, g, &dof, NULL, NULL, NULL);
			expect += dof * vv_coverage_expect(g, k[j]);
		}
		r[d] = sqrt(chi2 / expect);
	}
	qsort(r, DRAWS, sizeof *r, cmp);
	*lo = r[DRAWS / 20];
	*hi = r[DRAWS - DRAWS / 20 - 1];
	free(r);
	return 0;
}

static int realisations(struct json_object *o)
{
	struct json_object *a;
	if (!json_object_object_get_ex(o, "sigma_realisations", &a) || !json_object_is_type(a, json_type_array))
		return 0;
	return (int)json_object_array_length(a);
}

static int num(struct json_object *o, const char *key, double *v)
{
	struct json_object *j;
	if (!json_object_object_get_ex(o, key, &j) || !j)
		return 0;
	if (!json_object_is_type(j, json_type_double) && !json_object_is_type(j, json_type_int))
		return 0;
	*v = json_object_get_double(j);
	return isfinite(*v);
}

int vv_coverage(const char *const *paths, int ng, FILE *out, double *pooled, struct mpf_error *err)
{
	if (ng < 2 || ng > VV_COVERAGE_MAX)
		return mpf_fail(err, MPF_EINPUT, "coverage needs 2 to %d results files, got %d", VV_COVERAGE_MAX, ng);
	struct json_object *res[VV_COVERAGE_MAX] = { 0 };
	int st = MPF_OK;
	for (int g = 0; g < ng && !st; g++)
		st = data_json_read(paths[g], &res[g], err);
	struct json_object *b0 = NULL, *sub0 = NULL;
	if (!st && (!json_object_object_get_ex(res[0], "benchmarks", &b0) || !b0))
		st = mpf_fail(err, MPF_EIO, "%s: no key 'benchmarks'", paths[0]);
	if (!st)
		json_object_object_get_ex(res[0], "subset", &sub0);
	for (int g = 1; g < ng && !st; g++) {
		struct json_object *sub;
		if (json_object_object_get_ex(res[g], "subset", &sub) && sub0 &&
		    strcmp(json_object_get_string(sub), json_object_get_string(sub0)))
			st = mpf_fail(err, MPF_EIO, "%s: key 'subset' is '%s', %s's is '%s'", paths[g],
				      json_object_get_string(sub), paths[0], json_object_get_string(sub0));
	}
	double chi2_all = 0.0, expect_all = 0.0;
	int dof_all = 0, kq[VV_COVERAGE_MAX * 4], nq = 0;
	if (!st) {
		fprintf(out,
			"estimate,sets,realisations,mean,sd_between_sets,rms_reported_error,ratio,chi2,dof,expected_chi2_per_dof,limit,ratio_p5_if_right,ratio_p95_if_right\n");
		static const char *const keys[][2] = { { "sigma", "sigma_err" },
						       { "sigma_energy", "sigma_energy_err" } };
		json_object_object_foreach(b0, name, v0)
		{
			(void)v0;
			for (int k = 0; k < 2 && !st; k++) {
				double x[VV_COVERAGE_MAX], e[VV_COVERAGE_MAX];
				int have = 0, kmin = 0;
				for (int g = 0; g < ng && !st; g++) {
					struct json_object *b, *o;
					if (!json_object_object_get_ex(res[g], "benchmarks", &b) || !b ||
					    !json_object_object_get_ex(b, name, &o) || !o) {
						st = mpf_fail(err, MPF_EIO, "%s: no benchmark '%s' (it is in %s)",
							      paths[g], name, paths[0]);
						break;
					}
					int hx = num(o, keys[k][0], &x[g]), he = num(o, keys[k][1], &e[g]);
					if (g == 0 && !hx)
						break; /* this benchmark has no such estimate */
					if (!hx || !he || e[g] <= 0.0) {
						st = mpf_fail(
							err, MPF_EIO,
							"%s: benchmark '%s': key '%s' or '%s' missing, not a number or not positive",
							paths[g], name, keys[k][0], keys[k][1]);
						break;
					}
					int kr = realisations(o);
					kmin = g == 0 || kr < kmin ? kr : kmin;
					have++;
				}
				if (st || have < ng)
					continue;
				int dof;
				double m, sd, rms;
				double c = vv_coverage_chi2(x, e, ng, &dof, &m, &sd, &rms),
				       ex = vv_coverage_expect(ng, kmin);
				if (!isfinite(ex)) {
					st = mpf_fail(
						err, MPF_EIO,
						"%s: benchmark '%s': %d realisations per set, too few for the expectation (G (K - 1) > 2)",
						paths[0], name, kmin);
					break;
				}
				double lo = NAN, hi = NAN;
				if (vv_coverage_range(ng, &kmin, 1, &lo, &hi)) {
					st = mpf_fail(err, MPF_ENOMEM, "coverage: out of memory");
					break;
				}
				fprintf(out, "%s.%s,%d,%d,%.6g,%.4g,%.4g,%.3f,%.3f,%d,%.3f,,%.3f,%.3f\n", name,
					keys[k][0], ng, kmin, m, sd, rms, sqrt(c / dof / ex), c, dof, ex, lo, hi);
				if (nq < VV_COVERAGE_MAX * 4)
					kq[nq++] = kmin;
				chi2_all += c;
				dof_all += dof;
				expect_all += dof * ex;
			}
		}
	}
	for (int g = 0; g < ng; g++)
		json_object_put(res[g]);
	if (st)
		return st;
	if (!dof_all)
		return mpf_fail(err, MPF_EIO, "%s: no benchmark with sigma and sigma_err", paths[0]);
	*pooled = sqrt(chi2_all / expect_all);
	double lo, hi;
	if (vv_coverage_range(ng, kq, nq, &lo, &hi))
		return mpf_fail(err, MPF_ENOMEM, "coverage: out of memory");
	fprintf(out, "pooled,%d,,,,,%.3f,%.3f,%d,%.3f,%g,%.3f,%.3f\n", ng, *pooled, chi2_all, dof_all,
		expect_all / dof_all, VV_ERRBAR_FACTOR, lo, hi);
	return MPF_OK;
}
