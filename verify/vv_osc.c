/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Droplet oscillation (seed section 3.1): the x radius of each realisation is fitted
   by c + A exp(-gamma t) cos(omega t + phi) over [fit_t0, fit_t1]; Eq. (12) for mode
   n = 2 in 2D with omega_0^2 = omega^2 + gamma^2 gives sigma (vv_sigma_oscillation).
   R is the equivalent radius sqrt(N l0^2 / pi) of the N fluid particles. Around
   another code's drop a fluid of density rho_outer (a case key; 0 for the suite's free
   drop) oscillates with it: the inertia in Eq. (12) is then rho + rho_outer.
   A realisation's error: the fit covariance (white-noise) inflated by the statistical
   inefficiency of the fit's residuals, which are correlated over a period; sigma and
   its error over the realisations by vv_combine. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "fit.h"
#include "vv.h"

struct osc {
	struct fit_damped fd;
	double sigma, err, g; /* g: statistical inefficiency of the residuals */
	int st;
};

static double osc_eval(const struct fit_damped *f, double t)
{
	return f->c + f->A * exp(-f->gamma * t) * cos(f->omega * t + f->phi);
}

static void osc_fit(const double *t, const double *y, size_t n, double t0, double t1, double rho, double R,
		    struct osc *o)
{
	size_t i0, i1;
	vv_window(t, n, t0, t1, &i0, &i1);
	o->sigma = o->err = NAN;
	o->g = 1.0;
	o->st = i1 - i0 >= 6 ? fit_damped_sinusoid(t + i0, y + i0, i1 - i0, &o->fd) : FIT_EINPUT;
	if (o->st)
		return;
	double *res = malloc((i1 - i0) * sizeof *res);
	if (res) {
		for (size_t i = i0; i < i1; i++)
			res[i - i0] = y[i] - osc_eval(&o->fd, t[i]);
		o->g = vv_inefficiency(res, i1 - i0);
		free(res);
	}
	double k = sqrt(o->g);
	vv_sigma_oscillation(rho, R, o->fd.omega, k * o->fd.err_omega, o->fd.gamma, k * o->fd.err_gamma, &o->sigma,
			     &o->err);
}

int vv_oscillation_fit(const double *t, const double *y, size_t n, double t0, double t1, double rho, double R,
		       double *sigma, double *err, double *period)
{
	struct osc o;
	osc_fit(t, y, n, t0, t1, rho, R, &o);
	*sigma = o.sigma;
	*err = o.err;
	*period = o.st ? NAN : 2 * M_PI / o.fd.omega;
	return o.st;
}

int vv_judge_oscillation(const struct vv_case *vc, struct vv_run *runs, int nruns, const char *datadir,
			 struct vv_bench *b, struct vv_checks *ck, struct mpf_error *err)
{
	(void)ck;
	const struct case_params *c = &vc->c;
	double rho = c->mass / (c->l0 * c->l0), R = NAN, inertia = rho + vc->rho_outer;
	double per[VV_MAX_REAL], gam[VV_MAX_REAL], errk[VV_MAX_REAL] = { 0 }, edge[VV_MAX_REAL], ineff[VV_MAX_REAL];
	double es0[VV_MAX_REAL], es1[VV_MAX_REAL], amp[VV_MAX_REAL], lit[VV_MAX_REAL];
	int K = 0, wrote = 0, st = MPF_OK;
	char notes[512] = "";
	for (int i = 0; i < nruns; i++) {
		struct vv_run *r = &runs[i];
		b->run_sigma[i] = NAN;
		if (!r->ok)
			continue;
		struct data_series s;
		/* es: the suite's surface energy, which another code's runs do not have */
		const char *names[] = { "t", "rx", "rx_edge", "?es" };
		const double *col[4];
		if ((st = vv_series_cols(r, &s, names, col, 4, err)))
			return st;
		double Rr = sqrt(r->fluid * c->l0 * c->l0 / M_PI);
		/* an extra run that ends before the fit window does (the Galilean copy, which
		   runs only until its check can part it from s1) has no sigma */
		if (r->extra && (!s.n || col[0][s.n - 1] < vc->fit_t1 - 1e-9)) {
			data_series_free(&s);
			continue;
		}
		struct osc o, oe;
		osc_fit(col[0], col[1], s.n, vc->fit_t0, vc->fit_t1, inertia, Rr, &o);
		osc_fit(col[0], col[2], s.n, vc->fit_t0, vc->fit_t1, inertia, Rr, &oe);
		b->run_sigma[i] = o.sigma;
		if (o.st)
			snprintf(notes + strlen(notes), sizeof notes - strlen(notes), "%s: fit of rx failed (%s); ",
				 r->variant, fit_strerror(o.st));
		if (!r->extra && K < VV_MAX_REAL) {
			R = Rr;
			b->sigma_k[K] = o.sigma;
			errk[K] = o.err;
			ineff[K] = o.st ? NAN : o.g;
			per[K] = o.st ? NAN : 2 * M_PI / o.fd.omega;
			gam[K] = o.st ? NAN : o.fd.gamma;
			amp[K] = o.st ? NAN : o.fd.A;
			lit[K] = o.st ? NAN : vv_eq12_sigma(o.fd.omega * o.fd.omega, inertia, Rr);
			edge[K] = oe.sigma;
			es0[K] = col[3] ? col[3][0] / (2 * M_PI * Rr) : NAN;
			es1[K] = col[3] ? col[3][s.n - 1] / (2 * M_PI * Rr) : NAN;
			K++;
		}
		if (!r->extra && !wrote) {
			FILE *f = vv_data_open(datadir, vc->data_name, "_rx.csv", err);
			if (!f) {
				data_series_free(&s);
				return err->code;
			}
			fprintf(f,
				"# %s, realisation %s: x radius (2 sqrt<(x - xc)^2>, and the half extent) and\n"
				"# the damped-sinusoid fits over [%g, %g] (nan outside)\nt,rx,rx_edge,fit_rx,fit_rx_edge\n",
				vc->name, r->variant, vc->fit_t0, vc->fit_t1);
			for (size_t k = 0; k < s.n; k++) {
				double t = col[0][k];
				int in = t >= vc->fit_t0 - 1e-9 && t <= vc->fit_t1 + 1e-9;
				fprintf(f, "%.6g,%.9g,%.9g,%.9g,%.9g\n", t, col[1][k], col[2][k],
					in && !o.st ? osc_eval(&o.fd, t) : NAN,
					in && !oe.st ? osc_eval(&oe.fd, t) : NAN);
			}
			fclose(f);
			wrote = 1;
		}
		data_series_free(&s);
	}
	b->nk = K;
	struct vv_mean m;
	vv_combine(b->sigma_k, errk, K, &m);
	vv_put_mean(b, &m);
	double sd_per, sd_gam, sd_edge, g = vv_mean(gam, K, &sd_gam);
	double P = vv_mean(per, K, &sd_per), se = vv_mean(edge, K, &sd_edge);
	vv_put(b, "radius_equivalent", R);
	vv_put(b, "density", rho);
	vv_put(b, "fit_t0", vc->fit_t0);
	vv_put(b, "fit_t1", vc->fit_t1);
	vv_put(b, "period", P);
	vv_put(b, "period_spread", sd_per);
	vv_put(b, "period_err", K > 0 ? sd_per / sqrt((double)K) : NAN);
	vv_put(b, "gamma", g);
	vv_put(b, "gamma_spread", sd_gam);
	/* weak viscous damping of mode 2 in 2D: gamma_2 = 4 nu / R^2 (docs/model.md) */
	vv_put(b, "nu_intrinsic", g * R * R / 4.0);
	vv_put(b, "amplitude", vv_mean(amp, K, NULL));
	vv_put(b, "sigma_from_damped_period", vv_mean(lit, K, NULL));
	vv_put(b, "sigma_rx_edge", se);
	vv_put(b, "sigma_rx_edge_spread", sd_edge);
	vv_put(b, "es_per_length_t0", vv_mean(es0, K, NULL));
	vv_put(b, "es_per_length_end", vv_mean(es1, K, NULL));
	vv_put(b, "sigma_err_within", m.erms / sqrt((double)(K ? K : 1)));
	vv_put_array(b, "sigma_err_k", errk, K);
	vv_put_array(b, "residual_inefficiency_k", ineff, K);
	vv_put_array(b, "period_k", per, K);
	vv_put_array(b, "gamma_k", gam, K);
	vv_put_text(b, "sigma_err_note",
		    "per realisation: fit errors of omega and gamma propagated, inflated by sqrt(g) of the fit "
		    "residuals; mean over realisations with se = sqrt(max(sd^2, rms err^2) / K)");
	if (notes[0]) /* sigma then rests on fewer realisations */
		vv_put_text(b, "caveat", "%s", notes);
	snprintf(b->summary, sizeof b->summary,
		 "period %.4f +- %.4f, gamma %.3f (nu %.2g), rx_edge sigma %.4f, Es/(2 pi R) %.4f -> %.4f", P,
		 K ? sd_per / sqrt((double)K) : NAN, g, g * R * R / 4.0, se, vv_mean(es0, K, NULL),
		 vv_mean(es1, K, NULL));
	return MPF_OK;
}
