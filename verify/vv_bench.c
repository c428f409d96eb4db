/* The benchmark methods: how a sigma is read off a set of runs. Each method is one
   function behind struct vv_method, listed in one registry; everything a method needs
   (windows, radii, gaps) comes from the case file's [verify] section. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "fit.h"
#include "vv.h"

void vv_sigma_oscillation(double rho, double R, double omega, double err_omega, double gamma,
			  double err_gamma, double *sigma, double *err)
{
	/* omega_0^2 = omega_d^2 + gamma^2 (MODEL.md, 2D theory); omega_2^2 = 6 sigma / (rho R^3) */
	double c = rho * R * R * R / 6.0;
	*sigma = c * (omega * omega + gamma * gamma);
	*err = 2.0 * c * hypot(omega * err_omega, gamma * err_gamma);
}

long vv_equilibrium(const double *t, const double *p, const double *ekin, size_t n,
		    double window, double avg_window, double frac)
{
	double emax = 0.0;
	for (size_t i = 0; i < n; i++)
		emax = fmax(emax, ekin[i]);
	for (size_t i0 = 0; i0 < n && t[i0] + avg_window <= t[n - 1] * (1 + 1e-12); i0++) {
		double st = 0, sp = 0, stt = 0, stp = 0, spp = 0, emx = 0;
		size_t m = 0;
		for (size_t i = i0; i < n && t[i] <= t[i0] + window * (1 + 1e-12); i++, m++) {
			double dt = t[i] - t[i0];
			st += dt;
			sp += p[i];
			stt += dt * dt;
			stp += dt * p[i];
			spp += p[i] * p[i];
			emx = fmax(emx, ekin[i]);
		}
		if (m < 3)
			continue;
		double vt = stt - st * st / m, slope = (stp - st * sp / m) / vt;
		double sd = sqrt(fmax(spp - sp * sp / m, 0.0) / (m - 1));
		if (fabs(slope) * avg_window <= sd && emx <= frac * emax)
			return (long)i0;
	}
	return -1;
}

double vv_max_rise(const double *e, size_t n)
{
	double lo = INFINITY, rise = 0.0;
	for (size_t i = 0; i < n; i++) {
		lo = fmin(lo, e[i]);
		rise = fmax(rise, e[i] - lo);
	}
	return rise;
}

double vv_max_rate(const double *t, const double *e, size_t n)
{
	double r = 0.0;
	for (size_t i = 0; i + 1 < n; i++)
		if (t[i + 1] > t[i])
			r = fmax(r, fabs(e[i + 1] - e[i]) / (t[i + 1] - t[i]));
	return r;
}

double vv_max_drift(const double *a, size_t n)
{
	double d = 0.0;
	for (size_t i = 0; i < n; i++)
		d = fmax(d, fabs(a[i] - a[0]));
	return d;
}

/* Columns of a run's series.csv; fails naming the missing one. */
static int series_cols(const struct vv_run *r, struct data_series *s, const char *const *names,
		       const double **cols, int ncols, struct mpf_error *err)
{
	char path[700];
	snprintf(path, sizeof path, "%s/series.csv", r->dir);
	int st = data_series_read(path, s, err);
	for (int k = 0; !st && k < ncols; k++)
		if (!(cols[k] = data_series_col(s, names[k])))
			st = mpf_fail(err, MPF_EIO, "%s: no column '%s'", path, names[k]);
	if (!st && s->n < 2)
		st = mpf_fail(err, MPF_EIO, "%s: fewer than two rows", path);
	return st;
}

static FILE *data_open(const char *datadir, const char *name, const char *suffix, struct mpf_error *err)
{
	char path[700];
	snprintf(path, sizeof path, "%s/%s%s", datadir, name, suffix);
	FILE *f = fopen(path, "w");
	if (!f)
		mpf_fail(err, MPF_EIO, "%s: cannot write", path);
	return f;
}

static double mean_of(const double *a, int n, double *sd)
{
	double s = 0, q = 0;
	int m = 0;
	for (int i = 0; i < n; i++)
		if (isfinite(a[i])) {
			s += a[i];
			m++;
		}
	double mu = m ? s / m : NAN;
	for (int i = 0; i < n; i++)
		if (isfinite(a[i]))
			q += (a[i] - mu) * (a[i] - mu);
	if (sd)
		*sd = m > 1 ? sqrt(q / (m - 1)) : m ? 0.0 : NAN;
	return mu;
}

/* rms of errors / sqrt(K): the fit error of the mean of K realisations */
static double err_of_mean(const double *e, int n)
{
	double q = 0;
	int m = 0;
	for (int i = 0; i < n; i++)
		if (isfinite(e[i])) {
			q += e[i] * e[i];
			m++;
		}
	return m ? sqrt(q / m) / sqrt((double)m) : NAN;
}

/* --- 1. droplet oscillation (seed section 3.1) ---------------------------------
   x-radius fitted by c + A exp(-gamma t) cos(omega t + phi) over [fit_t0, fit_t1];
   R is the equivalent radius sqrt(N l0^2 / pi) of the N fluid particles. */
struct osc {
	struct fit_damped fd;
	double sigma, err;
	int st;
};

static void osc_fit(const double *t, const double *y, size_t n, double t0, double t1, double rho,
		    double R, struct osc *o)
{
	size_t i0 = 0, i1 = n;
	while (i0 < n && t[i0] < t0 - 1e-9)
		i0++;
	while (i1 > i0 && t[i1 - 1] > t1 + 1e-9)
		i1--;
	o->sigma = o->err = NAN;
	o->st = i1 - i0 >= 6 ? fit_damped_sinusoid(t + i0, y + i0, i1 - i0, &o->fd) : FIT_EINPUT;
	if (!o->st)
		vv_sigma_oscillation(rho, R, o->fd.omega, o->fd.err_omega, o->fd.gamma, o->fd.err_gamma,
				     &o->sigma, &o->err);
}

static double osc_eval(const struct fit_damped *f, double t)
{
	return f->c + f->A * exp(-f->gamma * t) * cos(f->omega * t + f->phi);
}

static int judge_oscillation(const struct vv_case *vc, struct vv_run *runs, int nruns, const char *datadir,
			     struct vv_bench *b, struct vv_checks *ck, struct mpf_error *err)
{
	(void)ck;
	const struct case_params *c = &vc->c;
	double rho = c->mass / (c->l0 * c->l0), R = NAN;
	double per[VV_MAX_REAL], gam[VV_MAX_REAL], errk[VV_MAX_REAL], edge[VV_MAX_REAL];
	double es0[VV_MAX_REAL], es1[VV_MAX_REAL], amp[VV_MAX_REAL], lit[VV_MAX_REAL];
	int K = 0, wrote = 0, st = MPF_OK;
	char notes[512] = "";
	for (int i = 0; i < nruns; i++) {
		struct vv_run *r = &runs[i];
		b->run_sigma[i] = NAN;
		if (!r->ok)
			continue;
		struct data_series s;
		const char *names[] = { "t", "rx", "rx_edge", "es" };
		const double *col[4];
		if ((st = series_cols(r, &s, names, col, 4, err)))
			return st;
		double Rr = sqrt(r->fluid * c->l0 * c->l0 / M_PI);
		struct osc o, oe;
		osc_fit(col[0], col[1], s.n, vc->fit_t0, vc->fit_t1, rho, Rr, &o);
		osc_fit(col[0], col[2], s.n, vc->fit_t0, vc->fit_t1, rho, Rr, &oe);
		b->run_sigma[i] = o.sigma;
		if (o.st)
			snprintf(notes + strlen(notes), sizeof notes - strlen(notes), "%s: fit of rx failed (%s); ",
				 r->variant, fit_strerror(o.st));
		if (!r->extra && K < VV_MAX_REAL) {
			R = Rr;
			b->sigma_k[K] = o.sigma;
			errk[K] = o.err;
			per[K] = o.st ? NAN : 2 * M_PI / o.fd.omega;
			gam[K] = o.st ? NAN : o.fd.gamma;
			amp[K] = o.st ? NAN : o.fd.A;
			lit[K] = o.st ? NAN : rho * Rr * Rr * Rr * o.fd.omega * o.fd.omega / 6.0;
			edge[K] = oe.sigma;
			es0[K] = col[3][0] / (2 * M_PI * Rr);
			es1[K] = col[3][s.n - 1] / (2 * M_PI * Rr);
			K++;
		}
		if (!r->extra && !wrote) {
			FILE *f = data_open(datadir, vc->data_name, "_rx.csv", err);
			if (!f) {
				data_series_free(&s);
				return err->code;
			}
			fprintf(f, "# %s, realisation %s: x radius (2 sqrt<(x - xc)^2>, and the half extent) and\n"
				"# the damped-sinusoid fits over [%g, %g] (nan outside)\nt,rx,rx_edge,fit_rx,fit_rx_edge\n",
				vc->name, r->variant, vc->fit_t0, vc->fit_t1);
			for (size_t k = 0; k < s.n; k++) {
				double t = col[0][k];
				int in = t >= vc->fit_t0 - 1e-9 && t <= vc->fit_t1 + 1e-9;
				fprintf(f, "%.6g,%.9g,%.9g,%.9g,%.9g\n", t, col[1][k], col[2][k],
					in && !o.st ? osc_eval(&o.fd, t) : NAN, in && !oe.st ? osc_eval(&oe.fd, t) : NAN);
			}
			fclose(f);
			wrote = 1;
		}
		data_series_free(&s);
	}
	b->nk = K;
	vv_bench_realisations(b);
	b->sigma_err = err_of_mean(errk, K);
	double sd_per, sd_gam, sd_edge, g = mean_of(gam, K, &sd_gam);
	double P = mean_of(per, K, &sd_per), se = mean_of(edge, K, &sd_edge);
	vv_put(b, "radius_equivalent", R);
	vv_put(b, "fit_t0", vc->fit_t0);
	vv_put(b, "fit_t1", vc->fit_t1);
	vv_put(b, "period", P);
	vv_put(b, "period_spread", sd_per);
	vv_put(b, "gamma", g);
	vv_put(b, "gamma_spread", sd_gam);
	/* weak viscous damping of mode 2 in 2D: gamma_2 = 4 nu / R^2 (MODEL.md) */
	vv_put(b, "nu_intrinsic", g * R * R / 4.0);
	vv_put(b, "amplitude", mean_of(amp, K, NULL));
	vv_put(b, "sigma_from_damped_period", mean_of(lit, K, NULL));
	vv_put(b, "sigma_rx_edge", se);
	vv_put(b, "sigma_rx_edge_spread", sd_edge);
	vv_put(b, "es_per_length_t0", mean_of(es0, K, NULL));
	vv_put(b, "es_per_length_end", mean_of(es1, K, NULL));
	vv_put_array(b, "period_k", per, K);
	vv_put_array(b, "gamma_k", gam, K);
	vv_put_text(b, "sigma_err_note", "fit errors of omega and gamma propagated, rms over realisations / sqrt(K)");
	if (notes[0])  /* sigma then rests on fewer realisations */
		vv_put_text(b, "caveat", "%s", notes);
	snprintf(b->summary, sizeof b->summary,
		 "period %.3f, gamma %.3f (nu %.2g), rx_edge sigma %.4f, Es/(2 pi R) %.4f -> %.4f", P, g,
		 g * R * R / 4.0, se, mean_of(es0, K, NULL), mean_of(es1, K, NULL));
	return MPF_OK;
}

/* --- 2. capillary pressure (seed section 3.2) ---------------------------------
   p_int (Eq. (6) averaged over the interior particles) averaged over avg_window from
   the equilibrium time of the case's rule; P_in = sigma / R + c fitted by weighted
   least squares (Eq. (13)). */
struct lap {
	double R, p, sem, player, vmax, teq, pm;
	int settled, ok;
};

static int fit_radii(const double *R, const double *p, const double *e, const int *use, int n,
		     struct fit_line *fl)
{
	double x[VV_MAX_RADII], y[VV_MAX_RADII], w[VV_MAX_RADII];
	int m = 0;
	for (int i = 0; i < n; i++)
		if (use[i] && isfinite(p[i]) && e[i] > 0) {
			x[m] = 1.0 / R[i];
			y[m] = p[i];
			w[m++] = 1.0 / (e[i] * e[i]);
		}
	if (m < 2)
		return FIT_EINPUT;
	int st = fit_line(x, y, w, m, fl);
	/* an imperfect line (finite-size terms beyond sigma/R) shows as chi2/dof > 1: scale
	   the errors by its square root (Birge ratio) rather than trust the weights alone */
	if (!st && fl->dof > 0 && fl->chi2 > fl->dof) {
		double k = sqrt(fl->chi2 / fl->dof);
		fl->err_slope *= k;
		fl->err_intercept *= k;
	}
	return st;
}

static int judge_laplace(const struct vv_case *vc, struct vv_run *runs, int nruns, const char *datadir,
			 struct vv_bench *b, struct vv_checks *ck, struct mpf_error *err)
{
	(void)ck;
	const struct case_params *c = &vc->c;
	int nr = vc->nradii, K = vc->realisations, st;
	double rho = c->mass / (c->l0 * c->l0);
	struct lap L[VV_MAX_RADII][VV_MAX_REAL];
	memset(L, 0, sizeof L);
	for (int i = 0; i < nruns; i++) {
		struct vv_run *r = &runs[i];
		b->run_sigma[i] = NAN;
		if (r->extra || !r->ok)
			continue;
		int ri = i / K, k = i % K;
		struct data_series s;
		/* pm_int: the mechanical (virial) pressure of the same particles, which the
		   Eq. (6) pressure misses the bulk many-body tension of (reproduction study) */
		const char *names[] = { "t", "ekin", "p_int", "p_layer", "vmax", "pm_int" };
		const double *col[6];
		if ((st = series_cols(r, &s, names, col, 6, err)))
			return st;
		struct lap *l = &L[ri][k];
		l->R = sqrt(r->fluid * c->l0 * c->l0 / M_PI);
		long i0 = vv_equilibrium(col[0], col[2], col[1], s.n, vc->eq_window, vc->avg_window,
					 vc->eq_ekin_fraction);
		l->settled = i0 >= 0;
		l->teq = l->settled ? col[0][i0] : NAN;
		if (!l->settled)  /* report the last window, marked as not settled */
			for (i0 = s.n - 1; i0 > 0 && col[0][i0 - 1] >= col[0][s.n - 1] - vc->avg_window - 1e-9; i0--)
				;
		size_t i1 = (size_t)i0;
		while (i1 < s.n && col[0][i1] <= col[0][i0] + vc->avg_window + 1e-9)
			i1++;
		struct fit_stats fs;
		double sl = 0, sv = 0, sm = 0;
		for (size_t j = (size_t)i0; j < i1; j++) {
			sl += col[3][j];
			sv += col[4][j];
			sm += col[5][j];
		}
		l->pm = sm / (i1 - i0);
		l->ok = i1 - i0 >= 2 && !fit_stats(col[2] + i0, i1 - i0, &fs);
		l->p = l->ok ? fs.mean : NAN;
		l->sem = l->ok ? fs.sem : NAN;
		l->player = sl / (i1 - i0);
		l->vmax = sv / (i1 - i0);
		data_series_free(&s);
	}
	/* per radius: mean over realisations; error from the realisation spread and the
	   block-averaged sem of each time average, sqrt((sd^2 + <sem^2>) / K) */
	double R[VV_MAX_RADII], p[VV_MAX_RADII], e[VV_MAX_RADII], pl[VV_MAX_RADII], vm[VV_MAX_RADII];
	double pmech[VV_MAX_RADII], pmR[VV_MAX_RADII];
	double teq[VV_MAX_RADII], set[VV_MAX_RADII], pk[VV_MAX_REAL], sk[VV_MAX_REAL];
	int use[VV_MAX_RADII], nset = 0;
	for (int i = 0; i < nr; i++) {
		double a[VV_MAX_REAL], q = 0, sd;
		int m = 0, allset = 1;
		R[i] = pl[i] = vm[i] = teq[i] = pmech[i] = 0;
		for (int k = 0; k < K; k++) {
			a[k] = L[i][k].ok ? L[i][k].p : NAN;
			if (L[i][k].ok) {
				q += L[i][k].sem * L[i][k].sem;
				R[i] += L[i][k].R;
				pl[i] += L[i][k].player;
				vm[i] += L[i][k].vmax;
				pmech[i] += L[i][k].pm;
				teq[i] += L[i][k].teq;
				m++;
			}
			allset &= L[i][k].ok && L[i][k].settled;
		}
		p[i] = mean_of(a, K, &sd);
		R[i] = m ? R[i] / m : vc->radii[i];
		pl[i] = m ? pl[i] / m : NAN;
		vm[i] = m ? vm[i] / m : NAN;
		pmech[i] = m ? pmech[i] / m : NAN;
		teq[i] = m && allset ? teq[i] / m : NAN;
		e[i] = m ? sqrt((sd * sd + q / m) / m) : NAN;
		set[i] = use[i] = allset;
		nset += allset;
	}
	int fallback = nset < 2;
	if (fallback)
		for (int i = 0; i < nr; i++)
			use[i] = 1;
	struct fit_line fl;
	int fst = fit_radii(R, p, e, use, nr, &fl);
	for (int k = 0; k < K; k++) {
		struct fit_line fk;
		for (int i = 0; i < nr; i++) {
			pk[i] = L[i][k].ok ? L[i][k].p : NAN;
			sk[i] = L[i][k].ok && L[i][k].sem > 0 ? L[i][k].sem : NAN;
		}
		b->sigma_k[k] = fit_radii(R, pk, sk, use, nr, &fk) ? NAN : fk.slope;
	}
	b->nk = K;
	vv_bench_realisations(b);
	b->sigma_err = fst ? NAN : fl.err_slope;
	double sig = fst ? NAN : fl.slope, par[VV_MAX_RADII], pr[VV_MAX_RADII], invR[VV_MAX_RADII];
	for (int i = 0; i < nr; i++) {
		/* parasitic currents against the capillary velocity scale sqrt(sigma / (rho R)) */
		par[i] = vm[i] / sqrt(sig / (rho * R[i]));
		pr[i] = p[i] * R[i];
		invR[i] = 1.0 / R[i];
	}
	/* the same fit on the mechanical pressure, with the Eq. (6) errors as weights */
	struct fit_line flm;
	int fsm = fit_radii(R, pmech, e, use, nr, &flm);
	for (int i = 0; i < nr; i++)
		pmR[i] = pmech[i] * R[i];
	vv_put(b, "sigma_mech", fsm ? NAN : flm.slope);
	vv_put(b, "sigma_mech_err", fsm ? NAN : flm.err_slope);
	vv_put(b, "intercept_mech", fsm ? NAN : flm.intercept);
	vv_put_array(b, "p_mech", pmech, nr);
	vv_put_array(b, "p_mech_times_R", pmR, nr);
	vv_put(b, "sigma_combined_fit", sig);
	vv_put(b, "intercept", fst ? NAN : fl.intercept);
	vv_put(b, "intercept_err", fst ? NAN : fl.err_intercept);
	vv_put(b, "chi2_per_dof", fst || fl.dof <= 0 ? NAN : fl.chi2 / fl.dof);
	vv_put(b, "radii_settled", nset);
	vv_put_array(b, "radii", R, nr);
	vv_put_array(b, "p_in", p, nr);
	vv_put_array(b, "p_in_err", e, nr);
	vv_put_array(b, "p_in_times_R", pr, nr);
	vv_put_array(b, "p_layer", pl, nr);
	vv_put_array(b, "t_equilibrium", teq, nr);
	vv_put_array(b, "settled", set, nr);
	vv_put_array(b, "vmax_equilibrium", vm, nr);
	vv_put_array(b, "parasitic_ratio", par, nr);
	vv_put_text(b, "equilibrium_rule",
		    "first t with |slope of p_int| * %g <= sd(p_int) over [t, t + %g] and ekin <= %g max(ekin) there",
		    vc->avg_window, vc->eq_window, vc->eq_ekin_fraction);
	vv_put_text(b, "sigma_err_note", "slope error of the weighted fit over radii (Birge-scaled when chi2/dof > 1)");
	if (fallback)
		vv_put_text(b, "caveat", "%d of %d radii settled within t_end: the fit uses the last %g of every run",
			    nset, nr, vc->avg_window);
	else if (nset < nr)
		vv_put_text(b, "caveat", "%d of %d radii never settled within t_end and are left out of the fit",
			    nr - nset, nr);
	FILE *f = data_open(datadir, vc->data_name, ".csv", err);
	if (!f)
		return err->code;
	fprintf(f, "# %s: interior pressure time-averaged over %g after equilibrium, mean of %d realisations;\n"
		"# R = sqrt(N l0^2 / pi); settled = 0: the drop never met the equilibrium rule (last window shown)\n"
		"R,inv_R,p_in,p_in_err,p_layer,t_eq,settled,vmax,parasitic_ratio\n", vc->name, vc->avg_window, K);
	for (int i = 0; i < nr; i++)
		fprintf(f, "%.6g,%.6g,%.9g,%.4g,%.9g,%.4g,%d,%.4g,%.4g\n", R[i], invR[i], p[i], e[i], pl[i], teq[i],
			(int)set[i], vm[i], par[i]);
	fclose(f);
	char pin[256] = "";
	for (int i = 0; i < nr; i++)
		snprintf(pin + strlen(pin), sizeof pin - strlen(pin), "%s%.3f%s", i ? " " : "", pr[i], set[i] ? "" : "*");
	snprintf(b->summary, sizeof b->summary, "intercept %.3f +- %.3f, P_in R = %s%s, settled %d/%d; virial sigma %.4f",
		 fst ? NAN : fl.intercept, fst ? NAN : fl.err_intercept, pin, nset < nr ? " (*: not settled)" : "",
		 nset, nr, fsm ? NAN : flm.slope);
	return MPF_OK;
}

/* --- 3. capillary rise (seed section 3.3) ---------------------------------------
   Circles fitted to the free-surface particles of each meniscus in the snapshots of
   the last avg_window; Eq. (14): rho g (h1 - h2) = sigma (1/R1 - 1/R2). */
struct meniscus {
	struct fit_circle fc;
	double apex, centre;       /* lowest (or highest) point of the circle; surface height at mid-gap */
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
	if (!m->st)  /* a wetting meniscus is concave up: its centre lies above the points */
		m->apex = m->fc.yc > ym / n ? m->fc.yc - m->fc.r : m->fc.yc + m->fc.r;
done:
	free(x);
	free(y);
}

static int judge_menisci(const struct vv_case *vc, struct vv_run *runs, int nruns, const char *datadir,
			 struct vv_bench *b, struct vv_checks *ck, struct mpf_error *err)
{
	(void)ck;
	const struct case_params *c = &vc->c;
	double rho = c->mass / (c->l0 * c->l0), g = hypot(c->gravity[0], c->gravity[1]);
	double dh[VV_MAX_REAL], r1[VV_MAX_REAL], r2[VV_MAX_REAL], errk[VV_MAX_REAL], dhc[VV_MAX_REAL];
	double drift[VV_MAX_REAL], nsnap[VV_MAX_REAL], still[VV_MAX_REAL];
	int K = 0, st = MPF_OK;
	FILE *f = data_open(datadir, vc->data_name, "_menisci.csv", err), *pts = NULL;
	if (!f)
		return err->code;
	fprintf(f, "# %s: circle fits to the menisci (1: inner gap, 2: outer gap) in the snapshots of the last %g;\n"
		"# apex = lowest point of the circle, centre = surface height at mid-gap\n"
		"run,t,h1,h2,r1,r2,xc1,yc1,xc2,yc2,h1_centre,h2_centre,sigma\n", vc->name, vc->avg_window);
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
		size_t m = 0;
		for (size_t k = 0; k < np && !st; k++) {
			struct data_snap s;
			if ((st = data_snap_read(paths[k], &s, err)))
				break;
			const double *type = data_snap_field(&s, "type", 1), *surf = data_snap_field(&s, "surface", 1);
			if (!type || !surf)
				st = mpf_fail(err, MPF_EIO, "%s: no 'type' or 'surface' field", paths[k]);
			else if (s.t >= vc->t_end - vc->avg_window - 1e-9 && m < 1024) {
				struct meniscus m1, m2;
				int last = k + 1 == np && K == 0;
				if (last && !(pts = data_open(datadir, vc->data_name, "_surface.csv", err)))
					st = err->code;
				if (pts)
					fprintf(pts, "# %s, %s, t = %g: the surface particles each circle was fitted to\n"
						"gap,x,y\n", vc->name, r->variant, s.t);
				meniscus_fit(&s, type, surf, vc->inner_gap, vc->wall_margin, c->l0, &m1, pts, 1);
				meniscus_fit(&s, type, surf, vc->outer_gap, vc->wall_margin, c->l0, &m2, pts, 2);
				if (pts) {
					fclose(pts);
					pts = NULL;
				}
				double sig = NAN;
				if (!m1.st && !m2.st) {
					sig = rho * g * (m1.apex - m2.apex) / (1.0 / m1.fc.r - 1.0 / m2.fc.r);
					ts[m] = s.t;
					sg[m] = sig;
					hh[m] = m1.apex - m2.apex;
					a1[m] = m1.fc.r;
					a2[m] = m2.fc.r;
					hc[m++] = m1.centre - m2.centre;
				}
				fprintf(f, "%s,%.4f,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g\n", r->variant, s.t,
					m1.apex, m2.apex, m1.st ? NAN : m1.fc.r, m2.st ? NAN : m2.fc.r,
					m1.st ? NAN : m1.fc.xc, m1.st ? NAN : m1.fc.yc, m2.st ? NAN : m2.fc.xc,
					m2.st ? NAN : m2.fc.yc, m1.centre, m2.centre, sig);
			}
			data_snap_free(&s);
		}
		for (size_t k = 0; k < np; k++)
			free(paths[k]);
		free(paths);
		struct fit_stats fs;
		double sd;
		if (!st && m >= 2 && !fit_stats(sg, m, &fs)) {
			b->sigma_k[K] = b->run_sigma[i] = fs.mean;
			errk[K] = fs.sem;
			dh[K] = mean_of(hh, (int)m, NULL);
			r1[K] = mean_of(a1, (int)m, NULL);
			r2[K] = mean_of(a2, (int)m, NULL);
			dhc[K] = mean_of(hc, (int)m, &sd);
			/* drift of h1 - h2 over the window against its scatter: is it still rising? */
			double xs = 0, xx = 0, xy = 0, ys = 0;
			for (size_t j = 0; j < m; j++) {
				xs += ts[j];
				ys += hh[j];
				xx += ts[j] * ts[j];
				xy += ts[j] * hh[j];
			}
			drift[K] = (xy - xs * ys / m) / (xx - xs * xs / m) * vc->avg_window;
			/* the equilibrium rule of the capillary pressure: the drift over the window within
			   the scatter of h1 - h2 about its mean */
			double sdh;
			mean_of(hh, (int)m, &sdh);
			still[K] = fabs(drift[K]) <= sdh;
		} else if (!st) {
			b->sigma_k[K] = errk[K] = dh[K] = r1[K] = r2[K] = dhc[K] = drift[K] = NAN;
			still[K] = 0;
		}
		nsnap[K++] = (double)m;
	}
	fclose(f);
	if (st)
		return st;
	b->nk = K;
	vv_bench_realisations(b);
	b->sigma_err = err_of_mean(errk, K);
	double sdh, s1, s2, d = mean_of(dh, K, &sdh), R1 = mean_of(r1, K, &s1), R2 = mean_of(r2, K, &s2);
	double w1 = 0.5 * (vc->inner_gap[1] - vc->inner_gap[0]), w2 = 0.5 * (vc->outer_gap[1] - vc->outer_gap[0]);
	vv_put(b, "h1_minus_h2", d);
	vv_put(b, "h1_minus_h2_spread", sdh);
	vv_put(b, "r1", R1);
	vv_put(b, "r1_spread", s1);
	vv_put(b, "r2", R2);
	vv_put(b, "r2_spread", s2);
	vv_put(b, "h1_minus_h2_centre", mean_of(dhc, K, NULL));
	/* Eq. (14) with the half gaps for the radii (complete wetting), as the paper's R1, R2 */
	vv_put(b, "sigma_half_gaps", rho * g * d / (1.0 / w1 - 1.0 / w2));
	vv_put(b, "h_drift_over_window", mean_of(drift, K, NULL));
	vv_put_array(b, "snapshots_used", nsnap, K);
	vv_put_array(b, "settled", still, K);
	int nstill = 0;
	for (int k = 0; k < K; k++)
		nstill += still[k] != 0;
	if (nstill < K)
		vv_put_text(b, "caveat", "in %d of %d realisations h1 - h2 drifts over the last %g by more than its scatter "
			    "(not at equilibrium)", K - nstill, K, vc->avg_window);
	vv_put_text(b, "sigma_err_note", "block-averaged sem over the snapshots, rms over realisations / sqrt(K)");
	snprintf(b->summary, sizeof b->summary, "h1-h2 %.3f, R1 %.3f, R2 %.3f (half gaps: sigma %.4f), drift %.3f",
		 d, R1, R2, rho * g * d / (1.0 / w1 - 1.0 / w2), mean_of(drift, K, NULL));
	return MPF_OK;
}

static const struct vv_method methods[] = {
	{ "oscillation", "damped sinusoid fit of the x radius, Eq. (12) for mode 2", judge_oscillation },
	{ "laplace", "interior pressure against 1/R, Eq. (13)", judge_laplace },
	{ "menisci", "circle fits to two menisci, Eq. (14)", judge_menisci },
};

const struct vv_method *vv_method_find(const char *name)
{
	for (size_t i = 0; i < sizeof methods / sizeof methods[0]; i++)
		if (strcmp(methods[i].name, name) == 0)
			return &methods[i];
	return NULL;
}
