/* SPDX-License-Identifier: GPL-3.0-or-later */
/* One row of the methods study ("where methods fail"; verify/study/methods.sh):
   what one run folder says, as CSV cells in the order of vv_row_header.
   Verdict. A run fails when the solver stopped it (cause nan: a non-finite state;
   escape: a particle left the domain; solver: no convergence; short: it ended before
   t_end, which t_end / dt not an integer causes), or, after the fact, at
   the first output row where
     clustering: two particles closer than VV_ROW_DMIN_BOUND l0 (the seed's "clustering");
     energy: E_total = E_mech + dissipated rose above its start by more than
             VV_ROW_ENERGY_BOUND times the scene's initial energy E_0 = E_kin(0) +
             sigma L, L its surface length (2 pi R, R = sqrt(N l0^2 / pi), for a drop;
             2 L_x for a periodic film) and sigma the calibration's (--esigma): a stable
             step may not create energy, and this one at least doubled it. The same E_0
             for every model: a pair model's E_s(0) holds its bulk cohesive energy, and
             CSF has none. Without --esigma, E_0 = |E_kin + E_s + E_P| at t = 0.
   These bounds were fixed before any of the study's runs was looked at.
   Measures. sigma by the run's measure: film (surface stress (int p_yy - p_xx dA) /
   (2 L_x), as vv_film.c), laplace (R P_mech, the interior mechanical pressure times the
   equivalent radius sqrt(N l0^2 / pi); one drop, so the Young-Laplace intercept is
   assumed zero), period (the oscillation fit of vv_osc.c on rx); time averages over the
   last window with block-averaged errors (vv_time_average); beside P_mech the interior
   mean of the Eq. (6) pressure, the fluid's own (the one a pair model's cohesion
   raises: docs/model.md, comparison models). Momentum (uref > 0): the
   largest |P(t) - P(0)| / (M uref) and the largest distance of the centre of mass from
   its straight path x_c(0) + t P(0) / M, in l0. area_ratio: the smallest
   (rx^2 + ry^2) / (rx(0)^2 + ry(0)^2), the area of a drop (not of a periodic film).
   nn_spread: sd / mean of the nearest-neighbour distances of the fluid particles in
   final.vtk (minimum image across periodic_x). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "vv.h"

const char vv_row_header[] = "status,cause,t_fail,sigma,sigma_err,wall_s,particle_steps,dmin,nn_spread,"
			     "energy_rise,mom_drift,com_dev,area_ratio,p_int,p_int_err,p_eq6,p_eq6_err";

static double nn_spread(const char *dir, double px0, double px1, struct mpf_error *err)
{
	char path[700];
	snprintf(path, sizeof path, "%s/final.vtk", dir);
	struct data_snap sn;
	if (data_snap_read(path, &sn, err))
		return NAN;
	const double *type = data_snap_field(&sn, "type", 1);
	double L = px1 - px0, sum = 0, sum2 = 0;
	size_t k = 0;
	for (size_t i = 0; i < sn.n; i++) {
		if (type && type[i] != 0)
			continue;
		double best = INFINITY;
		for (size_t j = 0; j < sn.n; j++) {
			if (j == i)
				continue;
			double dx = sn.x[j] - sn.x[i], dy = sn.y[j] - sn.y[i];
			if (L > 0)
				dx -= L * nearbyint(dx / L);
			best = fmin(best, dx * dx + dy * dy);
		}
		if (isfinite(best)) {
			sum += sqrt(best);
			sum2 += best;
			k++;
		}
	}
	data_snap_free(&sn);
	if (k < 2)
		return NAN;
	double mean = sum / k, var = (sum2 - k * mean * mean) / (k - 1);
	return sqrt(fmax(var, 0.0)) / mean;
}

static const char *run_cause(const char *message)
{
	if (strstr(message, "non-finite"))
		return "nan";
	if (strstr(message, "left the domain"))
		return "escape";
	return "solver";
}

int vv_row(const char *dir, const struct vv_row_opts *o, FILE *out, struct mpf_error *err)
{
	char path[700];
	struct data_run run;
	struct data_case dc;
	snprintf(path, sizeof path, "%s/run.json", dir);
	int st = data_run_read(path, &run, err);
	if (st)
		return st;
	snprintf(path, sizeof path, "%s/case.txt", dir);
	if ((st = data_case_read(path, &dc, err)))
		return st;
	const struct case_params *c = &dc.c;
	double l0 = c->l0, Lx = c->periodic_x[1] - c->periodic_x[0], M = run.fluid * c->mass;
	struct data_series s;
	const char *names[] = { "t",  "ekin", "es", "ep", "etotal", "dmin", "px",     "py",
				"xc", "yc",   "rx", "ry", "pixx",   "piyy", "pm_int", "p_int" };
	enum { T, EK, ES, EP, ET, DMIN, PX, PY, XC, YC, RX, RY, PIXX, PIYY, PM, P6, NCOL };
	const double *col[NCOL];
	if ((st = vv_series_read(dir, &s, names, col, NCOL, 0, err)))
		return st;
	size_t n = s.n;
	int failed = strcmp(run.status, "ok") != 0 || !(fabs(run.t - c->t_end) <= 1e-6 * c->t_end);
	const char *cause = strcmp(run.status, "ok") ? run_cause(run.message) : failed ? "short" : "none";
	double t_fail = failed ? run.t : NAN;
	double perim = Lx > 0 ? 2 * Lx : 2 * M_PI * sqrt(run.fluid * l0 * l0 / M_PI);
	double eref = !n              ? NAN
		      : o->esigma > 0 ? col[EK][0] + o->esigma * perim
				      : fabs(col[EK][0] + col[ES][0] + col[EP][0]);
	double rise = 0, dmin = INFINITY, drift = 0, dev = 0, area = INFINITY;
	double a0 = n ? col[RX][0] * col[RX][0] + col[RY][0] * col[RY][0] : NAN;
	for (size_t i = 0; i < n; i++) {
		double t = col[T][i], g = (col[ET][i] - col[ET][0]) / eref;
		rise = fmax(rise, g);
		dmin = fmin(dmin, col[DMIN][i]);
		if (!failed && col[DMIN][i] < VV_ROW_DMIN_BOUND) {
			failed = 1;
			cause = "clustering";
			t_fail = t;
		}
		if (!failed && g > VV_ROW_ENERGY_BOUND) {
			failed = 1;
			cause = "energy";
			t_fail = t;
		}
		if (o->uref > 0 && M > 0) {
			double dpx = col[PX][i] - col[PX][0], dpy = col[PY][i] - col[PY][0];
			drift = fmax(drift, hypot(dpx, dpy) / (M * o->uref));
			double ex = col[XC][i] - col[XC][0] - t * col[PX][0] / M;
			double ey = col[YC][i] - col[YC][0] - t * col[PY][0] / M;
			dev = fmax(dev, hypot(ex, ey) / l0);
		}
		area = fmin(area, (col[RX][i] * col[RX][i] + col[RY][i] * col[RY][i]) / a0);
	}
	if (o->uref <= 0 || !(M > 0))
		drift = dev = NAN;
	if (Lx > 0)
		area = NAN;
	double sigma = NAN, sigma_err = NAN, p = NAN, p_err = NAN;
	double t1 = n ? col[T][n - 1] : NAN, t0 = t1 - o->window;
	struct vv_tavg a;
	double p6 = NAN, p6_err = NAN;
	if (o->window > 0 && n > 2 && !vv_time_average(col[T], col[PM], n, t0, t1, &a)) {
		p = a.mean;
		p_err = a.se;
	}
	if (o->window > 0 && n > 2 && !vv_time_average(col[T], col[P6], n, t0, t1, &a)) {
		p6 = a.mean;
		p6_err = a.se;
	}
	if (!strcmp(run.status, "ok") && n > 2) {
		if (!strcmp(o->measure, "film") && Lx > 0 && o->window > 0) {
			double *y = malloc(n * sizeof *y);
			if (!y) {
				data_series_free(&s);
				return mpf_fail(err, MPF_ENOMEM, "out of memory");
			}
			for (size_t i = 0; i < n; i++)
				y[i] = (col[PIYY][i] - col[PIXX][i]) / (2 * Lx);
			if (!vv_time_average(col[T], y, n, t0, t1, &a)) {
				sigma = a.mean;
				sigma_err = a.se;
			}
			free(y);
		} else if (!strcmp(o->measure, "laplace")) {
			double R = sqrt(run.fluid * l0 * l0 / M_PI);
			sigma = R * p;
			sigma_err = R * p_err;
		} else if (!strcmp(o->measure, "period")) {
			double R = sqrt(run.fluid * l0 * l0 / M_PI), per;
			vv_oscillation_fit(col[T], col[RX], n, o->fit_t0, o->fit_t1, c->mass / (l0 * l0), R, &sigma,
					   &sigma_err, &per);
		} else if (strcmp(o->measure, "none")) {
			data_series_free(&s);
			return mpf_fail(err, MPF_EINPUT, "unknown measure '%s' (film, laplace, period, none)",
					o->measure);
		}
	}
	data_series_free(&s);
	struct mpf_error e2 = { 0 };
	double spread = nn_spread(dir, c->periodic_x[0], c->periodic_x[1], &e2);
	fprintf(out, "%s,%s,%.6g,%.6g,%.3g,%.4g,%ld,%.4g,%.4g,%.4g,%.4g,%.4g,%.6g,%.6g,%.3g,%.6g,%.3g\n",
		failed ? "failed" : "ok", cause, t_fail, sigma, sigma_err, run.wall_s, run.particles * run.steps, dmin,
		spread, rise, drift, dev, area, p, p_err, p6, p6_err);
	return MPF_OK;
}
