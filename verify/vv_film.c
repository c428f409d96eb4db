/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The flat film (reproduction study, hypothesis 1): a periodic film with two
   free surfaces, at rest after its settling phase. Its surface stress, the tension a
   Laplace pressure feels, is sigma = (int p_yy - p_xx dA) / (2 L_x) from the exact pair
   virial (solver/diagnostics.c sim_virial); the surface energy (E_s + E_P) / (2 L_x)
   is kept beside it, per realisation. For a liquid's surface the two are equal; a
   surface whose particles froze in a strained arrangement carries a stress above its
   energy (Shuttleworth's surface stress f = gamma + d gamma / d strain), so their
   difference per realisation (stress_minus_energy_k) says which kind each run ended
   in (measured: docs/findings.md). Each realisation is averaged over
   its last avg_window with block-averaged errors, the equilibrium rule (vv.h) is
   checked on the stress, and the realisations are combined with vv_combine. */
#include <math.h>
#include <string.h>

#include "vv.h"

int vv_judge_film(const struct vv_case *vc, struct vv_run *runs, int nruns, const char *datadir, struct vv_bench *b,
		  struct vv_checks *ck, struct mpf_error *err)
{
	const struct case_params *c = &vc->c;
	double Lx = c->periodic_x[1] - c->periodic_x[0];
	if (!(Lx > 0))
		return mpf_fail(err, MPF_EINPUT, "%s: method film needs periodic_x", vc->path);
	double errk[VV_MAX_REAL], en[VV_MAX_REAL], ene[VV_MAX_REAL], drift[VV_MAX_REAL], still[VV_MAX_REAL];
	double ex[VV_MAX_REAL], spl[VV_MAX_REAL];
	int K = 0, st;
	FILE *f = vv_data_open(datadir, vc->data_name, "_film.csv", err);
	if (!f)
		return err->code;
	fprintf(f,
		"# %s: surface stress (int p_yy - p_xx dA) / (2 Lx) and surface energy (Es + Ep) / (2 Lx)\n"
		"run,t,stress,energy\n",
		vc->name);
	for (int i = 0; i < nruns; i++) {
		struct vv_run *r = &runs[i];
		b->run_sigma[i] = NAN;
		if (r->extra || !r->ok || K == VV_MAX_REAL)
			continue;
		struct data_series s;
		const char *names[] = { "t", "pixx", "piyy", "es", "ep", "n_surf" };
		const double *col[6];
		if ((st = vv_series_cols(r, &s, names, col, 6, err))) {
			fclose(f);
			return st;
		}
		double *stress = calloc(s.n, sizeof *stress), *energy = calloc(s.n, sizeof *energy);
		double *dens = calloc(s.n, sizeof *dens);
		if (!stress || !energy || !dens) {
			free(stress);
			free(energy);
			free(dens);
			data_series_free(&s);
			fclose(f);
			return mpf_fail(err, MPF_ENOMEM, "out of memory");
		}
		for (size_t k = 0; k < s.n; k++) {
			stress[k] = (col[2][k] - col[1][k]) / (2 * Lx);
			energy[k] = (col[3][k] + col[4][k]) / (2 * Lx);
			dens[k] = col[5][k] / (2 * Lx); /* surface particles per length of face */
			fprintf(f, "%s,%.6g,%.9g,%.9g\n", r->variant, col[0][k], stress[k], energy[k]);
		}
		double t1 = col[0][s.n - 1], t0 = t1 - vc->avg_window;
		struct vv_tavg as, ae, ad;
		int bad = vv_time_average(col[0], stress, s.n, t0, t1, &as) |
			  vv_time_average(col[0], energy, s.n, t0, t1, &ae);
		vv_time_average(col[0], dens, s.n, t0, t1, &ad);
		spl[K] = bad ? NAN : ad.mean;
		b->sigma_k[K] = b->run_sigma[i] = bad ? NAN : as.mean;
		errk[K] = bad ? NAN : as.se;
		en[K] = bad ? NAN : ae.mean;
		ene[K] = bad ? NAN : ae.se;
		ex[K] = bad ? NAN : as.mean - ae.mean;
		drift[K] = bad ? NAN : as.drift;
		/* with an adaptive end the solver's verdict (the same rule on unrounded values) */
		still[K] = !bad && (c->end_watch ? r->settled_end : as.settled);
		K++;
		free(stress);
		free(energy);
		free(dens);
		data_series_free(&s);
	}
	fclose(f);
	b->nk = K;
	struct vv_mean m;
	vv_combine(b->sigma_k, errk, K, &m);
	vv_put_mean(b, &m);
	/* the energy route as an estimate with its standard error, by the same rule as the
	   stress's (vv_combine): a regression observable of the gate */
	struct vv_mean me;
	vv_combine(en, ene, K, &me);
	double E = me.mean;
	int nstill = 0;
	for (int k = 0; k < K; k++)
		nstill += still[k] != 0;
	vv_put(b, "surface_energy", E);
	vv_put(b, "surface_energy_spread", me.sd);
	vv_put(b, "sigma_energy", E);
	vv_put(b, "sigma_energy_err", me.se);
	vv_put_redraw(b, "sigma_energy", me.se, vv_mean_dof(&me));
	vv_put(b, "length_x", Lx);
	vv_put(b, "avg_window", vc->avg_window);
	vv_put_array(b, "sigma_err_k", errk, K);
	vv_put_array(b, "surface_energy_k", en, K);
	vv_put_array(b, "stress_minus_energy_k", ex, K);
	vv_put_array(b, "surface_particles_per_length_k", spl, K);
	vv_put_array(b, "stress_drift_k", drift, K);
	vv_put_array(b, "settled", still, K);
	vv_put_text(b, "sigma_err_note",
		    "per run: block-averaged se of the time mean; over the realisations: "
		    "se = sqrt(max(sd^2, rms se^2) / K)");
	vv_equilibrium_report(vc, b, ck, "the stress", "realisations", K - nstill, K);
	/* every realisation on its own: particles per length of face against stress, energy */
	if (!(f = vv_data_open(datadir, vc->data_name, "_runs.csv", err)))
		return err->code;
	fprintf(f,
		"# %s: per realisation, averaged over the last %g: n_surf / (2 Lx) (mpf's surface flag, both\n"
		"# faces), surface stress, surface energy\nrealisation,surface_per_length,stress,energy\n",
		vc->name, vc->avg_window);
	for (int k = 0; k < K; k++)
		fprintf(f, "%d,%.6g,%.9g,%.9g\n", k + 1, spl[k], b->sigma_k[k], en[k]);
	fclose(f);
	char per[256] = "";
	for (int k = 0; k < K && strlen(per) < sizeof per - 32; k++)
		snprintf(per + strlen(per), sizeof per - strlen(per), "%s%.4f/%.4f", k ? " " : "", b->sigma_k[k],
			 en[k]);
	snprintf(
		b->summary, sizeof b->summary,
		"surface stress %.4f +- %.4f, surface energy %.4f +- %.4f, settled %d/%d; stress/energy per realisation %s",
		b->sigma, b->sigma_err, E, me.se, nstill, K, per);
	return MPF_OK;
}
