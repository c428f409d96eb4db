/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Capillary pressure (seed section 3.2): disks at rest, the interior pressure against
   1/R, the 2D Young-Laplace law P_in = sigma / R + c (Eq. (13)), fitted by weighted
   least squares. The measure of record is the mechanical (virial) pressure of the
   interior particles (pm_int); the paper's Eq. (6) pressure (p_int) is fitted beside
   it: in the disordered bulk of a relaxed drop the many-body force does not vanish and
   Eq. (6) omits the tension it carries, so it reads high (reproduction study).
   Each run is averaged over its last avg_window (the runs settle first, by the case's
   settle_* keys); the equilibrium rule (vv.h) is checked on pm_int in every run. Per
   radius: mean over the realisations with vv_combine; the fit's slope error is
   Birge-scaled when chi2/dof > 1. Beside it, each drop's surface energy per unit
   length (E_s + E_P) / (2 pi R), time-averaged like the pressures: the energy route,
   which for a liquid's surface gives the same sigma and here does not
   (docs/findings.md: the film's states). Another code's runs (docs/foreign.md) have
   neither the virial nor the suite's energies: their measure of record is their own
   interior pressure p_int, and the energy route is not applicable. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "fit.h"
#include "vv.h"

struct lap {
	double R, vmax;
	struct vv_tavg pm, p, pl, en, ns;
	int ok, settled;
};

static int fit_radii_as(const double *R, const double *p, const double *e, int n, int birge, struct fit_line *fl);

static int fit_radii(const double *R, const double *p, const double *e, int n, struct fit_line *fl)
{
	return fit_radii_as(R, p, e, n, 1, fl);
}

/* birge = 0: the errors the weights give, unscaled (a realisation's own noise) */
static int fit_radii_as(const double *R, const double *p, const double *e, int n, int birge, struct fit_line *fl)
{
	double x[VV_MAX_RADII], y[VV_MAX_RADII], w[VV_MAX_RADII];
	int m = 0;
	for (int i = 0; i < n; i++)
		if (isfinite(p[i]) && e[i] > 0) {
			x[m] = 1.0 / R[i];
			y[m] = p[i];
			w[m++] = 1.0 / (e[i] * e[i]);
		}
	if (m < 2)
		return FIT_EINPUT;
	return birge ? vv_fit_line_birge(x, y, w, (size_t)m, fl) : fit_line(x, y, w, (size_t)m, fl);
}

int vv_fit_line_birge(const double *x, const double *y, const double *w, size_t n, struct fit_line *fl)
{
	int st = fit_line(x, y, w, n, fl);
	/* an imperfect line (finite-size terms beyond sigma/R) shows as chi2/dof > 1: scale
	   the errors by its square root (Birge ratio) rather than trust the weights alone */
	if (!st && fl->dof > 0 && fl->chi2 > fl->dof) {
		double k = sqrt(fl->chi2 / fl->dof);
		fl->err_slope *= k;
		fl->err_intercept *= k;
	}
	return st;
}

int vv_judge_laplace(const struct vv_case *vc, struct vv_run *runs, int nruns, const char *datadir, struct vv_bench *b,
		     struct vv_checks *ck, struct mpf_error *err)
{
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
		const char *names[] = { "t", "p_int", "p_layer", "vmax", "?pm_int", "?es", "?ep", "n_surf" };
		const double *col[8];
		if ((st = vv_series_cols(r, &s, names, col, 8, err)))
			return st;
		const double *rec = col[4] ? col[4] : col[1];
		int energy = col[5] && col[6];
		struct lap *l = &L[ri][k];
		l->R = sqrt(r->fluid * c->l0 * c->l0 / M_PI);
		/* energy and surface particles per unit length, one allocation for both */
		double *epl = malloc(2 * s.n * sizeof *epl), *spl = epl + s.n;
		if (!epl) {
			data_series_free(&s);
			return mpf_fail(err, MPF_ENOMEM, "out of memory");
		}
		for (size_t q = 0; q < s.n; q++) {
			epl[q] = energy ? (col[5][q] + col[6][q]) / (2 * M_PI * l->R) : NAN;
			spl[q] = col[7][q] / (2 * M_PI * l->R);
		}
		double t1 = col[0][s.n - 1], t0 = t1 - vc->avg_window;
		int bad = vv_time_average(col[0], rec, s.n, t0, t1, &l->pm) |
			  vv_time_average(col[0], col[1], s.n, t0, t1, &l->p) |
			  vv_time_average(col[0], col[2], s.n, t0, t1, &l->pl);
		if (vv_time_average(col[0], epl, s.n, t0, t1, &l->en) && energy)
			bad = 1;
		vv_time_average(col[0], spl, s.n, t0, t1, &l->ns);
		free(epl);
		struct vv_tavg vm;
		vv_time_average(col[0], col[3], s.n, t0, t1, &vm);
		l->vmax = vm.mean;
		l->ok = !bad;
		/* with an adaptive end the solver's verdict (the same rule on unrounded values) */
		l->settled = c->end_watch ? r->settled_end : l->pm.settled;
		data_series_free(&s);
	}
	/* per radius: the realisations combined, for both measures */
	double R[VV_MAX_RADII], pm[VV_MAX_RADII], em[VV_MAX_RADII], p6[VV_MAX_RADII], e6[VV_MAX_RADII];
	double pl[VV_MAX_RADII], vm[VV_MAX_RADII], set[VV_MAX_RADII], drift[VV_MAX_RADII];
	double en[VV_MAX_RADII], ensd[VV_MAX_RADII], ense[VV_MAX_RADII], ns[VV_MAX_RADII];
	double chi2 = 0, chi2_6 = 0;
	int dof = 0, dof6 = 0, nset = 0;
	for (int i = 0; i < nr; i++) {
		double a[VV_MAX_REAL], ae[VV_MAX_REAL], b6[VV_MAX_REAL], be[VV_MAX_REAL], d[VV_MAX_REAL];
		double ek[VV_MAX_REAL], eke[VV_MAX_REAL], nk[VV_MAX_REAL];
		double rr = 0, ll = 0, vv = 0;
		int m = 0, allset = 1;
		for (int k = 0; k < K; k++) {
			struct lap *l = &L[i][k];
			a[k] = l->ok ? l->pm.mean : NAN;
			ae[k] = l->ok ? l->pm.se : NAN;
			b6[k] = l->ok ? l->p.mean : NAN;
			be[k] = l->ok ? l->p.se : NAN;
			d[k] = l->ok ? l->pm.drift : NAN;
			ek[k] = l->ok ? l->en.mean : NAN;
			eke[k] = l->ok ? l->en.se : NAN;
			nk[k] = l->ok ? l->ns.mean : NAN;
			if (l->ok) {
				rr += l->R;
				ll += l->pl.mean;
				vv += l->vmax;
				m++;
			}
			allset &= l->ok && l->settled;
		}
		struct vv_mean mm, m6;
		vv_combine(a, ae, K, &mm);
		vv_combine(b6, be, K, &m6);
		pm[i] = mm.mean;
		em[i] = mm.se;
		p6[i] = m6.mean;
		e6[i] = m6.se;
		if (mm.dof) {
			chi2 += mm.chi2;
			dof += mm.dof;
		}
		if (m6.dof) {
			chi2_6 += m6.chi2;
			dof6 += m6.dof;
		}
		R[i] = m ? rr / m : vc->radii[i];
		pl[i] = m ? ll / m : NAN;
		vm[i] = m ? vv / m : NAN;
		drift[i] = vv_mean(d, K, NULL);
		struct vv_mean me;
		vv_combine(ek, eke, K, &me);
		en[i] = me.mean;
		ense[i] = me.se;
		ensd[i] = me.sd;
		ns[i] = vv_mean(nk, K, NULL);
		set[i] = allset;
		nset += allset;
	}
	struct fit_line fm, f6, fe;
	int fsm = fit_radii(R, pm, em, nr, &fm), fs6 = fit_radii(R, p6, e6, nr, &f6);
	/* the energy route: (E_s + E_P) / (2 pi R) = sigma_E + c_E / R, the drop's energy per
	   length extrapolated to a flat surface (1/R -> 0), the flat film's measure; the same
	   weighted, Birge-scaled fit as the pressures' */
	int fse = fit_radii(R, en, ense, nr, &fe);
	/* each realisation's own line, with its own errors: the realisations' sigmas, and
	   their energy routes. What a redraw of the realisations moves (the regression
	   gate's standard error) is their scatter or, where larger, their own unscaled
	   errors: the Birge factor of the mean line measures a lack of fit that every
	   redraw shares, an uncertainty of the Laplace law's sigma, not of a redraw. */
	double ek_int[VV_MAX_REAL], ek_err[VV_MAX_REAL], sk_err[VV_MAX_REAL];
	for (int k = 0; k < K; k++) {
		double pk[VV_MAX_RADII], sk[VV_MAX_RADII], qk[VV_MAX_RADII], qe[VV_MAX_RADII];
		struct fit_line fk, fq;
		for (int i = 0; i < nr; i++) {
			pk[i] = L[i][k].ok ? L[i][k].pm.mean : NAN;
			sk[i] = L[i][k].ok ? L[i][k].pm.se : NAN;
			qk[i] = L[i][k].ok ? L[i][k].en.mean : NAN;
			qe[i] = L[i][k].ok ? L[i][k].en.se : NAN;
		}
		int bad = fit_radii_as(R, pk, sk, nr, 0, &fk), badq = fit_radii_as(R, qk, qe, nr, 0, &fq);
		b->sigma_k[k] = bad ? NAN : fk.slope;
		sk_err[k] = bad ? NAN : fk.err_slope;
		ek_int[k] = badq ? NAN : fq.intercept;
		ek_err[k] = badq ? NAN : fq.err_intercept;
	}
	struct vv_mean rs, re;
	vv_combine(b->sigma_k, sk_err, K, &rs);
	vv_combine(ek_int, ek_err, K, &re);
	b->redraw_se = rs.se;
	b->redraw_dof = vv_mean_dof(&rs);
	b->nk = K;
	b->sigma = fsm ? NAN : fm.slope;
	b->sigma_err = fsm ? NAN : fm.err_slope;
	vv_mean(b->sigma_k, K, &b->sigma_spread);
	b->scatter_chi2 = dof ? chi2 : NAN;
	b->scatter_dof = dof;
	double sig = b->sigma, par[VV_MAX_RADII], pmR[VV_MAX_RADII], p6R[VV_MAX_RADII], invR[VV_MAX_RADII];
	for (int i = 0; i < nr; i++) {
		/* parasitic currents against the capillary velocity scale sqrt(sigma / (rho R)) */
		par[i] = vm[i] / sqrt(sig / (rho * R[i]));
		pmR[i] = pm[i] * R[i];
		p6R[i] = p6[i] * R[i];
		invR[i] = 1.0 / R[i];
	}
	vv_put(b, "intercept", fsm ? NAN : fm.intercept);
	vv_put(b, "intercept_err", fsm ? NAN : fm.err_intercept);
	vv_put(b, "chi2_per_dof", fsm || fm.dof <= 0 ? NAN : fm.chi2 / fm.dof);
	vv_put(b, "sigma_eq6", fs6 ? NAN : f6.slope);
	vv_put(b, "sigma_eq6_err", fs6 ? NAN : f6.err_slope);
	vv_put(b, "intercept_eq6", fs6 ? NAN : f6.intercept);
	vv_put(b, "intercept_eq6_err", fs6 ? NAN : f6.err_intercept);
	vv_put(b, "scatter_chi2_eq6", dof6 ? chi2_6 : NAN);
	vv_put(b, "scatter_dof_eq6", dof6);
	/* kept under the names of the earlier harness, for the report */
	vv_put(b, "sigma_mech", b->sigma);
	vv_put(b, "sigma_mech_err", b->sigma_err);
	vv_put(b, "intercept_mech", fsm ? NAN : fm.intercept);
	vv_put_array(b, "p_mech", pm, nr);
	vv_put_array(b, "p_mech_err", em, nr);
	vv_put_array(b, "p_mech_times_R", pmR, nr);
	vv_put_array(b, "p_mech_drift", drift, nr);
	vv_put(b, "sigma_energy", fse ? NAN : fe.intercept);
	vv_put(b, "sigma_energy_err", fse ? NAN : fe.err_intercept);
	vv_put(b, "energy_slope", fse ? NAN : fe.slope);
	vv_put_redraw(b, "sigma_energy", re.se, vv_mean_dof(&re));
	vv_put_array(b, "sigma_energy_realisations", ek_int, K);
	vv_put_array(b, "surface_energy_per_length", en, nr);
	vv_put_array(b, "surface_energy_per_length_spread", ensd, nr);
	vv_put_array(b, "surface_particles_per_length", ns, nr);
	vv_put(b, "eq6_over_mech", fs6 || fsm || !(b->sigma > 0) ? NAN : f6.slope / b->sigma);
	/* does P_mech R fall as the surface's density grows, over every pair of radii (a
	   drop's stress follows the density its surface froze with, docs/findings.md)?
	   1 monotonically, 0 not, NaN from fewer than three radii */
	int up = 0, down = 0;
	for (int i = 0; i < nr; i++)
		for (int k = 0; k < nr; k++)
			if (ns[k] > ns[i]) {
				up += pmR[k] > pmR[i];
				down += pmR[k] < pmR[i];
			}
	vv_put(b, "p_mech_R_falls_with_density", nr > 2 ? (down && !up) : NAN);
	vv_put(b, "radii_settled", nset);
	vv_put_array(b, "radii", R, nr);
	vv_put_array(b, "p_in", p6, nr);
	vv_put_array(b, "p_in_err", e6, nr);
	vv_put_array(b, "p_in_times_R", p6R, nr);
	vv_put_array(b, "p_layer", pl, nr);
	vv_put_array(b, "settled", set, nr);
	vv_put_array(b, "vmax_equilibrium", vm, nr);
	vv_put_array(b, "parasitic_ratio", par, nr);
	vv_put(b, "avg_window", vc->avg_window);
	vv_put(b, "settle_until", c->settle_until);
	vv_put_text(b, "sigma_err_note",
		    "per run: block-averaged se of the time mean; per radius: se = sqrt(max(sd^2, rms se^2) / K); "
		    "slope error of the weighted fit over radii, Birge-scaled when chi2/dof > 1");
	vv_equilibrium_report(vc, b, ck, "p_mech", "radii (in some realisation)", nr - nset, nr);
	FILE *f = vv_data_open(datadir, vc->data_name, ".csv", err);
	if (!f)
		return err->code;
	fprintf(f,
		"# %s: interior pressure time-averaged over the last %g of each run, mean of %d realisations;\n"
		"# R = sqrt(N l0^2 / pi); p_in: Eq. (6); p_mech: mechanical (virial), the measure of record;\n"
		"# settled = 0: the drop did not meet the equilibrium rule\n"
		"# energy_per_length: (E_s + E_P) / (2 pi R), the energy route, beside\n"
		"R,inv_R,p_in,p_in_err,p_layer,t_eq,settled,vmax,parasitic_ratio,p_mech,p_mech_err,energy_per_length\n",
		vc->name, vc->avg_window, K);
	for (int i = 0; i < nr; i++)
		fprintf(f, "%.6g,%.6g,%.9g,%.4g,%.9g,%.4g,%d,%.4g,%.4g,%.9g,%.4g,%.9g\n", R[i], invR[i], p6[i], e6[i],
			pl[i], c->settle_until, (int)set[i], vm[i], par[i], pm[i], em[i], en[i]);
	fclose(f);
	/* every run on its own: the surface's particles per length against its P_mech R and
	   energy per length (docs/findings.md: the stress follows the surface's density) */
	if (!(f = vv_data_open(datadir, vc->data_name, "_runs.csv", err)))
		return err->code;
	fprintf(f,
		"# %s: per run, averaged over the last %g: n_surf / (2 pi R) (mpf's surface flag), P_mech R,\n"
		"# (E_s + E_P) / (2 pi R); R = sqrt(N l0^2 / pi)\n"
		"R,realisation,surface_per_length,p_mech_R,energy_per_length\n",
		vc->name, vc->avg_window);
	for (int i = 0; i < nr; i++)
		for (int k = 0; k < K; k++)
			if (L[i][k].ok)
				fprintf(f, "%.6g,%d,%.6g,%.9g,%.9g\n", L[i][k].R, k + 1, L[i][k].ns.mean,
					L[i][k].pm.mean * L[i][k].R, L[i][k].en.mean);
	fclose(f);
	char pin[256] = "";
	for (int i = 0; i < nr; i++)
		snprintf(pin + strlen(pin), sizeof pin - strlen(pin), "%s%.3f%s", i ? " " : "", pmR[i],
			 set[i] ? "" : "*");
	char epl[256] = "";
	for (int i = 0; i < nr; i++)
		snprintf(epl + strlen(epl), sizeof epl - strlen(epl), "%s%.4f", i ? " " : "", en[i]);
	snprintf(b->summary, sizeof b->summary,
		 "intercept %.3f +- %.3f, P_mech R = %s%s, settled %d/%d; Eq. (6): sigma %.4f, intercept %.3f; "
		 "(E_s + E_P) / (2 pi R) = %s, to 1/R = 0: %.4f +- %.4f",
		 fsm ? NAN : fm.intercept, fsm ? NAN : fm.err_intercept, pin, nset < nr ? " (*: not settled)" : "",
		 nset, nr, fs6 ? NAN : f6.slope, fs6 ? NAN : f6.intercept, epl, fse ? NAN : fe.intercept,
		 fse ? NAN : fe.err_intercept);
	return MPF_OK;
}
