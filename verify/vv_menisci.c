/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Capillary rise (seed section 3.3): circles fitted to the free-surface particles of
   each meniscus in the snapshots of the last avg_window; Eq. (14):
   rho g (h1 - h2) = sigma (1/R1 - 1/R2). A realisation's sigma is the mean over its
   snapshots, with the block-averaged standard error; the equilibrium rule (vv.h) is
   checked on h1 - h2 in every realisation; sigma and its error over the realisations
   by vv_combine. Another code's snapshots (docs/foreign.md) bring no surface flags: they
   are found by the solver's rule (vv_peer_flags). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "fit.h"
#include "vv.h"

struct meniscus {
	struct fit_circle fc;
	double apex, centre; /* lowest (or highest) point of the circle; surface height at mid-gap */
	int st;
};

static void meniscus_fit(const struct data_snap *s, const double *type, const double *surf, const double *gap,
			 double margin, double l0, struct meniscus *m, FILE *pts, int tag)
{
	size_t n = 0, nc = 0;
	double *x = malloc(s->n * sizeof(double)), *y = malloc(s->n * sizeof(double)), mid = 0.5 * (gap[0] + gap[1]);
	double ym = 0, yc = 0;
	m->st = FIT_ENOMEM;
	m->apex = m->centre = NAN;
	if (!x || !y)
		goto done;
	for (size_t i = 0; i < s->n; i++)
		if (type[i] == 0 && surf[i] != 0 && s->x[i] >= gap[0] + margin && s->x[i] <= gap[1] - margin) {
			x[n] = s->x[i];
			y[n] = s->y[i];
			ym += y[n];
			if (fabs(x[n] - mid) <= l0) {
				yc += y[n];
				nc++;
			}
			if (pts)
				fprintf(pts, "%d,%.9g,%.9g\n", tag, x[n], y[n]);
			n++;
		}
	m->centre = nc ? yc / nc : NAN;
	m->st = n >= 4 ? fit_circle(x, y, n, &m->fc) : FIT_EINPUT;
	if (!m->st) /* a wetting meniscus is concave up: its centre lies above the points */
		m->apex = m->fc.yc > ym / n ? m->fc.yc - m->fc.r : m->fc.yc + m->fc.r;
done:
	free(x);
	free(y);
}

int vv_judge_menisci(const struct vv_case *vc, struct vv_run *runs, int nruns, const char *datadir, struct vv_bench *b,
		     struct vv_checks *ck, struct mpf_error *err)
{
	const struct case_params *c = &vc->c;
	double rho = c->mass / (c->l0 * c->l0), g = hypot(c->gravity[0], c->gravity[1]);
	double dh[VV_MAX_REAL], r1[VV_MAX_REAL], r2[VV_MAX_REAL], errk[VV_MAX_REAL], dhc[VV_MAX_REAL];
	double drift[VV_MAX_REAL], nsnap[VV_MAX_REAL], still[VV_MAX_REAL], dhe[VV_MAX_REAL];
	int K = 0, st = MPF_OK;
	double rate[VV_MAX_REAL];
	FILE *f = vv_data_open(datadir, vc->data_name, "_menisci.csv", err), *pts = NULL, *hist;
	if (!f)
		return err->code;
	if (!(hist = vv_data_open(datadir, vc->data_name, "_history.csv", err))) {
		fclose(f);
		return err->code;
	}
	fprintf(hist,
		"# %s: the circle fits of every snapshot of every realisation (the averages use those "
		"of the last %g only);\n# h1_minus_h2 from the apices, centre_diff from the surface heights at mid-gap\n"
		"run,t,h1_minus_h2,centre_diff,r1,r2,sigma\n",
		vc->name, vc->avg_window);
	fprintf(f,
		"# %s: circle fits to the menisci (1: inner gap, 2: outer gap) in the snapshots of the last %g;\n"
		"# apex = lowest point of the circle, centre = surface height at mid-gap\n"
		"run,t,h1,h2,r1,r2,xc1,yc1,xc2,yc2,h1_centre,h2_centre,sigma\n",
		vc->name, vc->avg_window);
	for (int i = 0; i < nruns && !st; i++) {
		struct vv_run *r = &runs[i];
		b->run_sigma[i] = NAN;
		if (r->extra || !r->ok || K == VV_MAX_REAL)
			continue;
		char **paths;
		size_t np;
		if ((st = data_snap_list(r->dir, &paths, &np, err)))
			break;
		double sg[1024], hh[1024], a1[1024], a2[1024], hc[1024], ts[1024];
		/* the rate of h1 - h2 over the second half of the run (all its snapshots): the
		   slow creep that the averaging window alone cannot tell from noise */
		double tr[1024], hr[1024];
		size_t m = 0, nr = 0;
		for (size_t k = 0; k < np && !st; k++) {
			struct data_snap s;
			if ((st = data_snap_read(paths[k], &s, err)))
				break;
			const double *type = data_snap_field(&s, "type", 1), *surf = data_snap_field(&s, "surface", 1);
			double *own = type && !surf ? malloc(s.n * sizeof *own) : NULL;
			if (own && !(st = vv_peer_flags(vc, &s, type, own, NULL, err)))
				surf = own;
			if (!st && (!type || !surf))
				st = mpf_fail(err, MPF_EIO, "%s: no 'type' or 'surface' field", paths[k]);
			if (!st) {
				/* the averaging window ends where the run did: at t_end, or where its
				   adaptive end found it settled */
				int inwin = s.t >= r->t - vc->avg_window - 1e-9 && s.t <= r->t + 1e-9 && m < 1024;
				if (inwin && k + 1 == np && K == 0 &&
				    !(pts = vv_data_open(datadir, vc->data_name, "_surface.csv", err)))
					st = err->code;
				if (pts)
					fprintf(pts,
						"# %s, %s, t = %g: the surface particles each circle was fitted to\n"
						"gap,x,y\n",
						vc->name, r->variant, s.t);
				struct meniscus m1, m2;
				meniscus_fit(&s, type, surf, vc->inner_gap, vc->wall_margin, c->l0, &m1, pts, 1);
				meniscus_fit(&s, type, surf, vc->outer_gap, vc->wall_margin, c->l0, &m2, pts, 2);
				if (pts) {
					fclose(pts);
					pts = NULL;
				}
				int ok = !m1.st && !m2.st;
				double h = ok ? m1.apex - m2.apex : NAN;
				double sig = ok ? rho * g * h / (1.0 / m1.fc.r - 1.0 / m2.fc.r) : NAN;
				fprintf(hist, "%s,%.4f,%.6g,%.6g,%.6g,%.6g,%.6g\n", r->variant, s.t, h,
					m1.centre - m2.centre, ok ? m1.fc.r : NAN, ok ? m2.fc.r : NAN, sig);
				if (ok && s.t >= 0.5 * r->t - 1e-9 && s.t <= r->t + 1e-9 && nr < 1024) {
					tr[nr] = s.t;
					hr[nr++] = h;
				}
				if (inwin) {
					if (ok) {
						ts[m] = s.t;
						sg[m] = sig;
						hh[m] = h;
						a1[m] = m1.fc.r;
						a2[m] = m2.fc.r;
						hc[m++] = m1.centre - m2.centre;
					}
					fprintf(f, "%s,%.4f,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g\n",
						r->variant, s.t, m1.apex, m2.apex, m1.st ? NAN : m1.fc.r,
						m2.st ? NAN : m2.fc.r, m1.st ? NAN : m1.fc.xc, m1.st ? NAN : m1.fc.yc,
						m2.st ? NAN : m2.fc.xc, m2.st ? NAN : m2.fc.yc, m1.centre, m2.centre,
						sig);
				}
			}
			free(own);
			data_snap_free(&s);
		}
		for (size_t k = 0; k < np; k++)
			free(paths[k]);
		free(paths);
		/* vv_drift is the least-squares slope times the span of t */
		rate[K] = nr >= 3 && tr[nr - 1] > tr[0] ? vv_drift(tr, hr, nr) / (tr[nr - 1] - tr[0]) : NAN;
		struct vv_tavg as, ah;
		if (!st && m >= 3 && !vv_time_average(ts, sg, m, -INFINITY, INFINITY, &as) &&
		    !vv_time_average(ts, hh, m, -INFINITY, INFINITY, &ah)) {
			b->sigma_k[K] = b->run_sigma[i] = as.mean;
			errk[K] = as.se;
			dh[K] = ah.mean;
			dhe[K] = ah.se;
			r1[K] = vv_mean(a1, (int)m, NULL);
			r2[K] = vv_mean(a2, (int)m, NULL);
			dhc[K] = vv_mean(hc, (int)m, NULL);
			/* the equilibrium rule on h1 - h2 itself: is it still rising? With an
			   adaptive end the run must also have ended settled (its watch held over
			   the same window) */
			drift[K] = ah.drift;
			still[K] = ah.settled && (!vc->c.end_watch || r->settled_end);
		} else if (!st) {
			b->sigma_k[K] = errk[K] = dh[K] = dhe[K] = r1[K] = r2[K] = dhc[K] = drift[K] = NAN;
			still[K] = 0;
		}
		nsnap[K++] = (double)m;
	}
	fclose(f);
	fclose(hist);
	if (st)
		return st;
	b->nk = K;
	struct vv_mean mean;
	vv_combine(b->sigma_k, errk, K, &mean);
	vv_put_mean(b, &mean);
	double sdh, s1, s2, d = vv_mean(dh, K, &sdh), R1 = vv_mean(r1, K, &s1), R2 = vv_mean(r2, K, &s2);
	double w1 = 0.5 * (vc->inner_gap[1] - vc->inner_gap[0]), w2 = 0.5 * (vc->outer_gap[1] - vc->outer_gap[0]);
	vv_put(b, "h1_minus_h2", d);
	vv_put(b, "h1_minus_h2_spread", sdh);
	vv_put(b, "r1", R1);
	vv_put(b, "r1_spread", s1);
	vv_put(b, "r2", R2);
	vv_put(b, "r2_spread", s2);
	vv_put(b, "h1_minus_h2_centre", vv_mean(dhc, K, NULL));
	/* Eq. (14) with the half gaps for the radii (complete wetting), as the paper's R1, R2 */
	vv_put(b, "sigma_half_gaps", rho * g * d / (1.0 / w1 - 1.0 / w2));
	vv_put(b, "h_drift_over_window", vv_mean(drift, K, NULL));
	vv_put_array(b, "snapshots_used", nsnap, K);
	vv_put_array(b, "settled", still, K);
	int nstill = 0;
	for (int k = 0; k < K; k++)
		nstill += still[k] != 0;
	vv_equilibrium_report(vc, b, ck, "h1 - h2", "realisations", K - nstill, K);
	vv_put_array(b, "sigma_err_k", errk, K);
	vv_put_array(b, "h1_minus_h2_err_k", dhe, K);
	vv_put_array(b, "h_drift_k", drift, K);
	vv_put(b, "h_rate_second_half", vv_mean(rate, K, NULL));
	vv_put(b, "avg_window", vc->avg_window);
	vv_put_array(b, "h_rate_second_half_k", rate, K);
	vv_put_text(b, "h_rate_note",
		    "least-squares slope of h1 - h2 (apices) against t over the snapshots of "
		    "the second half of the run [m/s]; every snapshot's fit is in data/<name>_history.csv");
	vv_put_text(b, "sigma_err_note",
		    "per run: block-averaged se over the snapshots; over the realisations: "
		    "se = sqrt(max(sd^2, rms se^2) / K)");
	snprintf(b->summary, sizeof b->summary,
		 "h1-h2 %.3f, R1 %.3f, R2 %.3f (half gaps: sigma %.4f), drift %.3f, rate over the second half %.4f /s",
		 d, R1, R2, rho * g * d / (1.0 / w1 - 1.0 / w2), vv_mean(drift, K, NULL), vv_mean(rate, K, NULL));
	return MPF_OK;
}
