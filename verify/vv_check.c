/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The checks, each with a value, a limit and a reason:
   kernel       the operators on a benchmark's initial lattice, in-process (libsolver)
   clustering   smallest pair distance >= 0.5 l0 (docs/model.md's rule for a credible reading)
   conservation momenta, energy budget and monotone mechanical energy of a free drop
   galilean     a translated copy tracks realisation 1 as long as a 1e-9 l0 perturbation does
   es_final     the surface energy of the final state sits at the surface (seed Fig. 5)
   and always runs_ok: every planned run finished. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "diagnostics.h"
#include "operators.h"
#include "sim.h"
#include "surface.h"
#include "vv.h"

/* Round-off: the lattice sums hold to a few ulps of their terms, 1e-12 is far above
   that and far below any modelling error. */
#define VV_ROUNDOFF 1e-12
/* docs/model.md: a reading is credible only if no pair comes closer than 0.5 l0. */
#define VV_DMIN 0.5
/* The symplectic-Euler energy tolerance factor C (see conservation_checks). */
#define VV_ENERGY_C 2.0

struct lattice {
	double n0, rhos, ps, div, grad, share;
	long interior;
};

/* The lattice of one run's parameters, unperturbed; fields on the interior particles
   (no free-surface particle within r_es, solver/diagnostics.c). */
static int lattice_check(const struct vv_case *vc, const struct vv_run *r, struct lattice *L, struct mpf_error *err)
{
	const char *sets[VV_MAX_SETS + 6];
	int ns = 0;
	for (int k = 0; k < r->nsets; k++)
		sets[ns++] = r->sets[k];
	sets[ns++] = "perturb=0";
	sets[ns++] = "jitter=0";
	struct case_params c;
	case_defaults(&c);
	struct sim s;
	int st = case_load(&c, vc->path, sets, ns, err);
	if (!st)
		st = sim_init(&s, &c, err);
	if (st) {
		sim_free(&s);
		return st;
	}
	sim_flags(&s);
	s.st->energy(&s, s.P.es);
	size_t n = s.P.n, nf = s.P.nf;
	double *u = calloc(n, sizeof(double)), *v = calloc(n, sizeof(double)), *d = calloc(n, sizeof(double));
	double *fx = calloc(n, sizeof(double)), *fy = calloc(n, sizeof(double)), *xs = calloc(n, sizeof(double));
	if (!u || !v || !d || !fx || !fy || !xs) {
		st = mpf_fail(err, MPF_ENOMEM, "out of memory");
		goto done;
	}
	/* A linear field is not periodic: the divergence and gradient checks leave out the
	   particles within r_e (plus round-off) of the periodic seam, whose pairs cross it. */
	for (size_t i = 0; i < n; i++)
		xs[i] = s.P.x[i];
	double seam = 1.001 * s.k.re;
	/* u = A (x - xm): div u = tr A exactly (docs/model.md); f = g . (x - xm): F = -V g exactly.
	   Centred at the fluid centroid xm, since a constant part only adds round-off. The
	   error is measured against the size of the summed terms, V sum_j |f_i + f_j| |c_ij|
	   and sum_j |(u_j - u_i) . c_ij|: a cancelling sum is exact only to round-off of that. */
	double xm = 0, ym = 0;
	for (size_t i = 0; i < nf; i++) {
		xm += xs[i] / nf;
		ym += s.P.y[i] / nf;
	}
	const double A[4] = { 0.3, 0.7, -0.2, 0.5 }, gr[2] = { 0.4, -0.9 };
	for (size_t i = 0; i < n; i++) {
		u[i] = A[0] * (xs[i] - xm) + A[1] * (s.P.y[i] - ym);
		v[i] = A[2] * (xs[i] - xm) + A[3] * (s.P.y[i] - ym);
		d[i] = gr[0] * (xs[i] - xm) + gr[1] * (s.P.y[i] - ym);
	}
	ops_pressure_force(&s, d, fx, fy);
	memset(L, 0, sizeof *L);
	double rho0 = s.k.rho0, V = s.k.V, etot = 0, enear = 0;
	const struct pairs *op = &s.op;
	for (size_t i = 0; i < nf; i++) {
		double sf = 0, sd = 0;
		for (size_t e = op->start[i]; e < op->start[i + 1]; e++) {
			int j = op->j[e];
			double c = hypot(op->cx[e], op->cy[e]);
			sf += fabs(d[i] + d[j]) * c;
			sd += fabs((u[j] - u[i]) * op->cx[e] + (v[j] - v[i]) * op->cy[e]);
		}
		fy[i] = hypot(fx[i] + V * gr[0], fy[i] + V * gr[1]) / (V * sf); /* gradient error */
		fx[i] = sd;                                                     /* divergence scale */
	}
	ops_divergence(&s, u, v, d);
	for (size_t i = 0; i < nf; i++) {
		etot += s.P.es[i];
		if (!s.P.interior[i]) {
			enear += s.P.es[i];
			continue;
		}
		L->interior++;
		L->n0 = fmax(L->n0, fabs(s.P.nd[i] - s.k.N0) / s.k.N0);
		L->rhos = fmax(L->rhos, fabs(s.P.rhos[i] - rho0) / rho0);
		L->ps = fmax(L->ps, s.c.a > 0 ? fabs(s.P.ps[i]) / (s.c.a * rho0) : 0.0);
		if (s.pb.on && (xs[i] - s.pb.x0 < seam || s.pb.x0 + s.pb.lx - xs[i] < seam))
			continue;
		L->div = fmax(L->div, fabs(d[i] - (A[0] + A[3])) / fx[i]);
		L->grad = fmax(L->grad, fy[i]);
	}
	L->share = etot > 0 ? enear / etot : NAN;
done:
	free(u);
	free(v);
	free(d);
	free(fx);
	free(fy);
	free(xs);
	sim_free(&s);
	return st;
}

static void name_of(char *out, size_t len, const struct vv_case *vc, const char *check)
{
	snprintf(out, len, "%s.%s", vc->name, check);
}

static int kernel_checks(const struct vv_case *vc, const struct vv_run *runs, int nruns, struct vv_checks *ck,
			 struct mpf_error *err)
{
	struct lattice w = { 0 }, L;
	w.share = INFINITY;
	w.interior = 0;
	long nmin = -1;
	for (int i = 0; i < nruns; i++) {
		if (runs[i].extra || runs[i].k != 1)
			continue; /* one lattice per radius */
		int st = lattice_check(vc, &runs[i], &L, err);
		if (st)
			return st;
		w.n0 = fmax(w.n0, L.n0);
		w.rhos = fmax(w.rhos, L.rhos);
		w.ps = fmax(w.ps, L.ps);
		w.div = fmax(w.div, L.div);
		w.grad = fmax(w.grad, L.grad);
		w.share = fmin(w.share, L.share);
		nmin = nmin < 0 || L.interior < nmin ? L.interior : nmin;
	}
	char nm[96];
	const char *where = "over the interior particles of the initial lattice (fewest";
#define KCHECK(key, val, what)                                                                                      \
	name_of(nm, sizeof nm, vc, key);                                                                            \
	vv_check_add(ck, nm, nmin > 0 ? (val) : NAN, 0, VV_ROUNDOFF, 1, "max %s %s: %ld per lattice)", what, where, \
		     nmin)
	KCHECK("kernel_n0", w.n0, "|n_i - N0| / N0");
	KCHECK("kernel_rho_s", w.rhos, "|rho_s - rho0| / rho0 (Eq. (8))");
	KCHECK("kernel_p_s", w.ps, "|P_s| / (a rho0) (Eq. (8))");
	KCHECK("kernel_divergence", w.div,
	       "|div(A x) - tr A| / sum_j |(u_j - u_i) . c_ij| (Eq. (4), M0 normalisation)");
	KCHECK("kernel_gradient", w.grad, "|F + V grad f| / (V sum_j |f_i + f_j| |c_ij|) for a linear f (Eq. (5))");
#undef KCHECK
	name_of(nm, sizeof nm, vc, "es_localised");
	vv_check_add(
		ck, nm, w.share, 0, 0.999, 0,
		"share of E_s (Eq. (10)) on fluid particles within r_es of the free surface, initial lattice (Fig. 5)");
	return MPF_OK;
}

static int read_series(const struct vv_run *r, struct data_series *s, struct mpf_error *err)
{
	char path[700];
	snprintf(path, sizeof path, "%s/series.csv", r->dir);
	return data_series_read(path, s, err);
}

static int clustering_check(const struct vv_case *vc, const struct vv_run *runs, int nruns, struct vv_checks *ck,
			    struct mpf_error *err)
{
	double lo = INFINITY, m[VV_MAX_RUNS];
	int n = 0;
	char where[96] = "";
	for (int i = 0; i < nruns; i++) {
		if (!runs[i].found)
			continue;
		struct data_series s;
		int st = read_series(&runs[i], &s, err);
		if (st)
			return st;
		const double *d = data_series_col(&s, "dmin");
		m[n] = INFINITY;
		for (size_t k = 0; d && k < s.n; k++)
			m[n] = fmin(m[n], d[k]);
		if (m[n] < lo) {
			lo = m[n];
			snprintf(where, sizeof where, "%s", runs[i].variant);
		}
		n++;
		data_series_free(&s);
	}
	double sd = 0, mu = 0;
	for (int i = 0; i < n; i++)
		mu += m[i] / n;
	for (int i = 0; i < n && n > 1; i++)
		sd += (m[i] - mu) * (m[i] - mu) / (n - 1);
	char nm[96];
	name_of(nm, sizeof nm, vc, "clustering");
	vv_check_add(
		ck, nm, n ? lo : NAN, sqrt(sd), VV_DMIN, 0,
		"smallest pair distance / l0 over all runs and times (run %s); docs/model.md: >= 0.5 or the particles cluster",
		where);
	return MPF_OK;
}

/* A free drop (no walls, no gravity): docs/model.md's consequences of the scheme. */
static int conservation_checks(const struct vv_case *vc, const struct vv_run *runs, int nruns, struct vv_checks *ck,
			       struct mpf_error *err)
{
	double mom[VV_MAX_REAL], ang[VV_MAX_REAL], bud[VV_MAX_REAL], mono[VV_MAX_REAL], rise = 0, tol = 0, loss = 0;
	/* Backward Euler (full_implicit) dissipates by itself, beyond the dissipation function
	   it books: its claim (the seed's) is that energy is never created, so the budget
	   checks the rise of E_total above its start and reports the loss beside it */
	int dissipative = vc->c.integrator == INTEG_FULL_IMPLICIT;
	int K = 0;
	const struct case_params *c = &vc->c;
	for (int i = 0; i < nruns && K < VV_MAX_REAL; i++) {
		const struct vv_run *r = &runs[i];
		if (r->extra || !r->ok)
			continue;
		struct data_series s;
		int st = read_series(r, &s, err);
		if (st)
			return st;
		const char *names[] = { "t", "px", "py", "lz", "ekin", "ep", "es", "eg", "emech", "etotal" };
		const double *col[10];
		for (int k = 0; k < 10; k++)
			if (!(col[k] = data_series_col(&s, names[k]))) {
				data_series_free(&s);
				return mpf_fail(err, MPF_EIO, "%s/series.csv: no column '%s'", r->dir, names[k]);
			}
		double mN = c->mass * r->fluid, R2 = r->fluid * c->l0 * c->l0 / M_PI;
		double vrms = sqrt(2.0 * col[4][0] / mN), rate = fmax(fabs(c->strain_rate), fabs(c->omega));
		double dp = 0, *pot = malloc(s.n * sizeof(double));
		if (!pot) {
			data_series_free(&s);
			return mpf_fail(err, MPF_ENOMEM, "out of memory");
		}
		for (size_t k = 0; k < s.n; k++) {
			dp = fmax(dp, hypot(col[1][k] - col[1][0], col[2][k] - col[2][0]));
			pot[k] = col[5][k] + col[6][k] + col[7][k];
		}
		mom[K] = dp / (mN * vrms);
		ang[K] = vv_max_drift(col[3], s.n) / (mN * R2 * rate);
		double up0 = 0, down0 = 0;
		for (size_t k = 0; k < s.n; k++) {
			up0 = fmax(up0, col[9][k] - col[9][0]);
			down0 = fmax(down0, col[9][0] - col[9][k]);
		}
		bud[K] = (dissipative ? up0 : vv_max_drift(col[9], s.n)) / col[4][0];
		loss = fmax(loss, down0 / col[4][0]);
		/* Symplectic Euler conserves a shadow energy H~ = H - (dt/2) F . u + O(dt^2), so the
		   mechanical energy may swing by dt |F . u| = dt |d(E_P + E_s + E_g)/dt| about a
		   non-increasing trend; C = 2 allows for the rate being sampled every output row. */
		double t = VV_ENERGY_C * c->dt * vv_max_rate(col[0], pot, s.n), up = vv_max_rise(col[8], s.n);
		mono[K] = up / t;
		if (!K || mono[K] > rise / tol) {
			rise = up;
			tol = t;
		}
		free(pot);
		data_series_free(&s);
		K++;
	}
	double sd[4], mx[4];
	double *v[4] = { mom, ang, bud, mono };
	for (int q = 0; q < 4; q++) {
		double mu = 0, ss = 0;
		mx[q] = K ? -INFINITY : NAN;
		for (int k = 0; k < K; k++) {
			mu += v[q][k] / K;
			mx[q] = fmax(mx[q], v[q][k]);
		}
		for (int k = 0; k < K && K > 1; k++)
			ss += (v[q][k] - mu) * (v[q][k] - mu) / (K - 1);
		sd[q] = sqrt(ss);
	}
	char nm[96];
	name_of(nm, sizeof nm, vc, "momentum");
	vv_check_add(
		ck, nm, mx[0], sd[0], 1e-10, 1,
		"max |P(t) - P(0)| / (m N v_rms(0)), worst of %d realisations; the implicit solve's residual is 1e-10",
		K);
	name_of(nm, sizeof nm, vc, "angular_momentum");
	vv_check_add(ck, nm, mx[1], sd[1], 1e-10, 1,
		     "max |L(t) - L(0)| / (m N R^2 strain_rate), R = sqrt(N l0^2/pi), worst of %d realisations", K);
	name_of(nm, sizeof nm, vc, "energy_budget");
	if (dissipative)
		vv_check_add(
			ck, nm, mx[2], sd[2], 0.01, 1,
			"max (E_total(t) - E_total(0)) / E_kin(0), E_total = E_kin + E_P + E_s + dissipated, worst of %d "
			"(full_implicit: no energy created; its own numerical dissipation, not booked, took %.3g E_kin(0))",
			K, loss);
	else
		vv_check_add(
			ck, nm, mx[2], sd[2], 0.01, 1,
			"max |E_total(t) - E_total(0)| / E_kin(0), E_total = E_kin + E_P + E_s + dissipated, worst of %d",
			K);
	name_of(nm, sizeof nm, vc, "emech_monotone");
	vv_check_add(ck, nm, mx[3], sd[3], 1.0, 1,
		     "largest rise of E_mech above its running minimum / (C dt max|d(E_P+E_s+E_g)/dt|), C = %g: "
		     "worst rise %.4g against %.4g",
		     VV_ENERGY_C, rise, tol);
	return MPF_OK;
}

/* First time at which two runs' x radii differ by more than 1e-6 of the radius: how
   long a run tracks another before round-off differences have grown (chaos).
   INFINITY when they never do within their common series, NaN when one is unreadable. */
static double departure(const struct vv_run *a, const struct vv_run *b)
{
	struct data_series s, q;
	struct mpf_error e = { 0 };
	double t = NAN;
	if (read_series(a, &s, &e))
		return NAN;
	if (!read_series(b, &q, &e)) {
		const double *ta = data_series_col(&s, "t"), *ra = data_series_col(&s, "rx"),
			     *rb = data_series_col(&q, "rx");
		if (ta && ra && rb && s.n > 0 && q.n > 0)
			t = INFINITY;
		for (size_t k = 0; isinf(t) && k < s.n && k < q.n; k++)
			if (fabs(ra[k] - rb[k]) > 1e-6 * ra[0])
				t = ta[k];
		data_series_free(&q);
	}
	data_series_free(&s);
	return t;
}

double vv_galilean_value(double t_translated, double t_perturbed)
{
	if (isnan(t_translated) || isnan(t_perturbed))
		return NAN;
	if (isinf(t_translated))
		return 0.0;
	return t_perturbed / t_translated;
}

static void galilean_check(const struct vv_case *vc, const struct vv_run *runs, int nruns, const struct vv_bench *b,
			   struct vv_checks *ck)
{
	const struct vv_run *r1 = NULL, *r2 = NULL, *rt = NULL;
	char want[64];
	snprintf(want, sizeof want, "%s_s1", vc->galilean);
	for (int i = 0; i < nruns; i++) {
		if (!runs[i].extra && runs[i].k == 1 && !r1)
			r1 = &runs[i];
		if (!runs[i].extra && runs[i].k == 2 && !r2)
			r2 = &runs[i];
		if (runs[i].extra && strncmp(runs[i].variant, want, strlen(want)) == 0)
			rt = &runs[i];
	}
	double s1 = r1 ? b->run_sigma[r1 - runs] : NAN, st = rt ? b->run_sigma[rt - runs] : NAN;
	double dt = r1 && rt ? departure(r1, rt) : NAN, d2 = r1 && r2 ? departure(r1, r2) : NAN;
	char nm[96];
	name_of(nm, sizeof nm, vc, "galilean");
	/* The runs are chaotic: any difference grows until the copy parts from s1 like another
	   realisation, and from then on their sigmas differ as two realisations' do (about
	   sqrt(2) x the realisation spread, 3.4% on the paper's drop). So sigma cannot show
	   invariance to better than that. Holding |sigma(copy) - sigma(s1)| / sigma(s1) to 1%
	   passed on the runs of record (0.0043) and failed both harmless rebuilds (fused
	   multiply-adds 0.0377, supernodal factorisation 0.0179; docs/gate.md, How the rules
	   came to be). The rule instead: the translated copy must stay with s1 at least as
	   long as realisation 2 does, whose particles start displaced from s1's by amounts of
	   order 1e-9 l0 (perturb); parting means x radii more than 1e-6 R apart. A force
	   that depends on the frame parts the copy at once; a translation that changes the
	   trajectory by less than that perturbation passes. The sigma difference stays in
	   the detail when the copy runs through the fit window. */
	char sig[160] = "";
	if (isfinite(st)) /* a copy run through the fit window */
		snprintf(sig, sizeof sig, "; sigma %.5g (%s) vs %.5g (s1), %.2g%% apart (realisation spread %.2g%%)",
			 st, vc->galilean, s1, 100 * fabs(st - s1) / s1, 100 * b->sigma_spread / b->sigma);
	vv_check_add(ck, nm, vv_galilean_value(dt, d2), 0, 1.0, 1,
		     "t_part(realisation 2) / t_part(%s): the x radii part from s1's by 1e-6 R at t = %g (%s) "
		     "and t = %g (realisation 2, displaced by order 1e-9 l0 at the start)%s",
		     vc->galilean, dt, vc->galilean, d2, sig);
}

/* The surface energy per particle of a final state: the share within r_es of the
   surface, and the data of the seed's Fig. 5. */
static int es_final_check(const struct vv_case *vc, const struct vv_run *runs, int nruns, const char *datadir,
			  struct vv_checks *ck, struct mpf_error *err)
{
	const struct vv_run *r = NULL;
	for (int i = 0; i < nruns; i++)
		if (!runs[i].extra && runs[i].k == 1 && runs[i].found)
			r = &runs[i]; /* the last radius: the largest drop as listed */
	char nm[96], path[700];
	name_of(nm, sizeof nm, vc, "es_final");
	if (!r) {
		vv_check_add(ck, nm, NAN, 0, 0.999, 0, "no run to read a final state from");
		return MPF_OK;
	}
	snprintf(path, sizeof path, "%s/final.vtk", r->dir);
	struct data_snap s;
	int st = data_snap_read(path, &s, err);
	if (st)
		return st;
	const double *type = data_snap_field(&s, "type", 1), *in = data_snap_field(&s, "interior", 1);
	const double *es = data_snap_field(&s, "e_s", 1), *sf = data_snap_field(&s, "surface", 1);
	if (!type || !in || !es || !sf) {
		data_snap_free(&s);
		return mpf_fail(err, MPF_EIO, "%s: missing type, interior, surface or e_s", path);
	}
	snprintf(path, sizeof path, "%s/es_per_particle.csv", datadir);
	FILE *f = fopen(path, "w");
	if (!f) {
		data_snap_free(&s);
		return mpf_fail(err, MPF_EIO, "%s: cannot write", path);
	}
	fprintf(f,
		"# %s, %s, t = %g: surface energy per particle (Eq. (10) summand), seed Fig. 5\n"
		"x,y,type,surface,interior,e_s\n",
		vc->name, r->variant, s.t);
	double tot = 0, near = 0;
	for (size_t i = 0; i < s.n; i++) {
		fprintf(f, "%.9g,%.9g,%d,%d,%d,%.6g\n", s.x[i], s.y[i], (int)type[i], (int)sf[i], (int)in[i], es[i]);
		if (type[i] == 0) {
			tot += es[i];
			near += in[i] == 0 ? es[i] : 0;
		}
	}
	fclose(f);
	vv_check_add(ck, nm, tot > 0 ? near / tot : NAN, 0, 0.999, 0,
		     "share of E_s on fluid particles within r_es of the free surface, final state of %s (Fig. 5)",
		     r->variant);
	data_snap_free(&s);
	return MPF_OK;
}

int vv_check_case(const struct vv_case *vc, struct vv_run *runs, int nruns, const struct vv_bench *b,
		  const char *datadir, struct vv_checks *ck, struct mpf_error *err)
{
	size_t first = ck->n;
	char nm[96], why[600] = "";
	int bad = 0;
	for (int i = 0; i < nruns; i++)
		if (!runs[i].ok) {
			bad++;
			snprintf(why + strlen(why), sizeof why - strlen(why), "%s: %s; ", runs[i].variant,
				 !runs[i].found       ? "no run.json"
				 : runs[i].message[0] ? runs[i].message
						      : "did not reach t_end");
		}
	name_of(nm, sizeof nm, vc, "runs_ok");
	struct vv_check *c = vv_check_add(ck, nm, bad, 0, 0, 1, "runs that failed or are missing (of %d)%s%s", nruns,
					  bad ? ": " : "", why);
	if (c)
		c->count = 1;
	int st = MPF_OK;
	if (!st && vv_case_has_check(vc, "kernel"))
		st = kernel_checks(vc, runs, nruns, ck, err);
	if (!st && vv_case_has_check(vc, "clustering"))
		st = clustering_check(vc, runs, nruns, ck, err);
	if (!st && vv_case_has_check(vc, "conservation"))
		st = conservation_checks(vc, runs, nruns, ck, err);
	if (!st && vc->galilean[0])
		galilean_check(vc, runs, nruns, b, ck);
	if (!st && vv_case_has_check(vc, "es_final"))
		st = es_final_check(vc, runs, nruns, datadir, ck, err);
	/* known reasons, from the case file, for the checks of this case that fail */
	for (size_t i = first; i < ck->n; i++) {
		const char *short_name = ck->c[i].name + strlen(vc->name) + 1;
		for (int k = 0; k < vc->nknown && !ck->c[i].pass; k++) {
			size_t len = strcspn(vc->known[k], " \t");
			if (strlen(short_name) == len && strncmp(vc->known[k], short_name, len) == 0) {
				size_t at = strlen(ck->c[i].reason);
				snprintf(ck->c[i].reason + at, sizeof ck->c[i].reason - at, ". Known: %s",
					 vc->known[k] + len + strspn(vc->known[k] + len, " \t"));
			}
		}
	}
	return st;
}
