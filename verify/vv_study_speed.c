/* SPDX-License-Identifier: GPL-3.0-or-later */
/* vv study: the time step, the kernel radius, the resolution (orders of convergence) and
   the speed against accuracy (the Pareto front, the cheapest run within 5 % of the
   converged sigma). Rows are named by their index in methods.csv (vv_study.h). */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <json-c/json.h>

#include "fit.h"
#include "vv_study.h"

#define PI 3.14159265358979323846

static struct json_object *row_num(size_t row)
{
	return json_object_new_int64((int64_t)row);
}

/* ------------------------------------------------------------------ time step */

void vv_study_timestep(const struct vv_study *st, struct json_object *o)
{
	size_t v[512];
	size_t nall = vv_study_pick(st, "dt", NULL, NULL, v, 512);
	VV_STUDY_SORT(st, v, nall, dt);
	/* the capillary limit dt = sqrt(rho l0^3 / (2 pi sigma)) (Brackbill et al. 1992) */
	double l0 = nall ? st->r[v[0]].l0 : NAN;
	double dtcap = st->target > 0 && l0 > 0 ? sqrt(st->rho * l0 * l0 * l0 / (2 * PI * st->target)) : NAN;
	data_json_add_num(o, "capillary_limit", dtcap);
	data_json_add_num(o, "density", st->rho);
	data_json_add_num(o, "l0", l0);
	/* the groups (model, integrator), models in their order */
	const char *gm[VV_STUDY_MAXG], *gi[VV_STUDY_MAXG];
	int ng = 0;
	for (int m = 0; m < st->nmodel; m++)
		for (size_t i = 0; i < nall; i++) {
			const struct vv_study_run *r = &st->r[v[i]];
			if (!vv_study_is(r->model, st->model[m]))
				continue;
			int seen = 0;
			for (int g = 0; g < ng; g++)
				seen |= vv_study_is(gm[g], r->model) && vv_study_is(gi[g], r->integrator);
			if (!seen && ng < VV_STUDY_MAXG)
				gm[ng] = r->model, gi[ng++] = r->integrator;
		}
	struct json_object *ga = data_json_add_array(o, "groups");
	for (int g = 0; g < ng; g++) {
		double pass = NAN, fail = NAN;
		long frow = -1;
		struct json_object *e = json_object_new_object();
		json_object_array_add(ga, e);
		data_json_add_str(e, "model", gm[g]);
		data_json_add_str(e, "integrator", gi[g]);
		struct json_object *rows = data_json_add_array(e, "rows");
		for (size_t i = 0; i < nall; i++) {
			const struct vv_study_run *r = &st->r[v[i]];
			if (!vv_study_is(r->model, gm[g]) || !vv_study_is(r->integrator, gi[g]))
				continue;
			json_object_array_add(rows, row_num(v[i]));
			if (r->ok)
				pass = fmax(isfinite(pass) ? pass : -INFINITY, r->dt);
			else if (!isfinite(fail))
				fail = r->dt, frow = (long)v[i]; /* sorted: the first is the smallest */
		}
		data_json_add_num(e, "passed_largest", pass);
		data_json_add_num(e, "failed_smallest", fail);
		data_json_add(e, "failed_row", frow >= 0 ? row_num((size_t)frow) : NULL);
		data_json_add_num(e, "passed_over_limit", pass / dtcap);
		data_json_add_bool(e, "larger_passed", isfinite(pass) && isfinite(fail) && pass > fail);
	}
}

/* ------------------------------------------------------------------ kernel radius */

void vv_study_kernel(const struct vv_study *st, struct json_object *o)
{
	size_t v[128];
	size_t n = vv_study_pick(st, "kernel", "film", "manybody", v, 128);
	VV_STUDY_SORT(st, v, n, res);
	data_json_add_num(o, "re", st->re);
	data_json_add_num(o, "res_paper", st->resp);
	struct json_object *rows = data_json_add_array(o, "rows");
	/* below r_e against at or above it: failures, dmin, nn_spread, sigma */
	size_t nb = 0, nbf = 0;
	double dmin_b = INFINITY, nn_b = -INFINITY, dmin_a = INFINITY, nn_a = -INFINITY;
	long paper = -1;
	struct json_object *below_failed = json_object_new_array();
	for (size_t i = 0; i < n; i++) {
		const struct vv_study_run *r = &st->r[v[i]];
		struct json_object *e = json_object_new_object();
		json_object_array_add(rows, e);
		json_object_object_add(e, "row", row_num(v[i]));
		data_json_add_str(e, "against_re",
				  isfinite(st->re) && r->res < st->re    ? "<"
				  : isfinite(st->re) && r->res == st->re ? "="
									 : "");
		if (vv_study_close(r->res, st->resp))
			paper = (long)v[i];
		if (isfinite(st->re) && r->res <= st->re) {
			nb++;
			nbf += !r->ok;
			dmin_b = fmin(dmin_b, r->dmin);
			nn_b = fmax(nn_b, r->nn_spread);
			if (!r->ok)
				json_object_array_add(below_failed, row_num(v[i]));
		} else {
			dmin_a = fmin(dmin_a, r->dmin);
			nn_a = fmax(nn_a, r->nn_spread);
		}
	}
	json_object_object_add(o, "below", json_object_new_int64((int64_t)nb));
	json_object_object_add(o, "below_failed_rows", below_failed);
	json_object_object_add(o, "below_failed", json_object_new_int64((int64_t)nbf));
	data_json_add_num(o, "below_dmin", dmin_b);
	data_json_add_num(o, "below_nn_spread", nn_b);
	data_json_add_num(o, "above_dmin", dmin_a);
	data_json_add_num(o, "above_nn_spread", nn_a);
	/* where the film ran with r_es > r_e: its sigma against that at the paper's r_es */
	const struct vv_study_run *pr = paper >= 0 ? &st->r[paper] : NULL;
	data_json_add(o, "paper_row", pr ? row_num((size_t)paper) : NULL);
	double lo = NAN, hi = NAN;
	if (pr && pr->ok && isfinite(pr->sigma)) {
		lo = INFINITY, hi = -INFINITY;
		for (size_t i = 0; i < n; i++) {
			const struct vv_study_run *r = &st->r[v[i]];
			if (r->ok && isfinite(r->sigma) && r->res > st->re) {
				lo = fmin(lo, r->sigma / pr->sigma);
				hi = fmax(hi, r->sigma / pr->sigma);
			}
		}
		data_json_add_bool(o, "paper_ok", 1);
	} else
		data_json_add_bool(o, "paper_ok", 0);
	data_json_add_num(o, "above_over_paper_lo", lo);
	data_json_add_num(o, "above_over_paper_hi", hi);
}

/* ------------------------------------------------------------------ resolution */

struct order {
	double p_fit, p_fit_err, p_rich, s_inf;
	int steps, monotone; /* successive differences; all of one sign, shrinking towards l0 -> 0 */
};

/* sigma(l0) converging: (a) p from the least-squares line of log|sigma - sigma_finest|
   against log l0 over the coarser levels; (b) from the three finest levels when their
   ratio is constant, Richardson: p = log((s3 - s2)/(s2 - s1))/log r, s_inf = s1 -
   (s2 - s1)/(r^p - 1) (exact for sigma = s_inf + C l0^p). v sorted by l0, ok rows. */
static struct order conv_order(const struct vv_study *st, const size_t *w, size_t n)
{
	struct order o = { NAN, NAN, NAN, NAN, 0, 0 };
	if (n < 3)
		return o;
	const struct vv_study_run *v[64];
	for (size_t i = 0; i < n && i < 64; i++)
		v[i] = &st->r[w[i]];
	n = n < 64 ? n : 64;
	/* the asymptotic range, a rule fixed before the study ran: sigma(l0) converges
	   monotonically, every successive difference of one sign and smaller than the next
	   coarser one; otherwise no order is claimed (both estimates need it) */
	o.steps = (int)n - 1;
	o.monotone = 1;
	for (size_t i = 1; i + 1 < n; i++) {
		double d0 = v[i]->sigma - v[i - 1]->sigma, d1 = v[i + 1]->sigma - v[i]->sigma;
		if (d0 * d1 <= 0 || fabs(d0) >= fabs(d1))
			o.monotone = 0;
	}
	double x[64], y[64];
	size_t k = 0;
	for (size_t i = 1; i < n && k < 64; i++) {
		double d = fabs(v[i]->sigma - v[0]->sigma);
		if (d > 0 && v[i]->l0 > 0) {
			x[k] = log(v[i]->l0);
			y[k++] = log(d);
		}
	}
	/* unweighted; two points give the line and no error */
	double ones[64];
	for (size_t i = 0; i < k; i++)
		ones[i] = 1;
	struct fit_line fl;
	if (k >= 2 && fit_line(x, y, k > 2 ? NULL : ones, k, &fl) == FIT_SUCCESS) {
		o.p_fit = fl.slope;
		o.p_fit_err = k > 2 ? fl.err_slope : NAN;
	}
	double r1 = v[1]->l0 / v[0]->l0, r2 = v[2]->l0 / v[1]->l0;
	double q = (v[2]->sigma - v[1]->sigma) / (v[1]->sigma - v[0]->sigma);
	if (o.monotone && r1 > 1 && fabs(r2 / r1 - 1) < 0.01 && q > 0 && isfinite(q)) {
		o.p_rich = log(q) / log(r1);
		o.s_inf = v[0]->sigma - (v[1]->sigma - v[0]->sigma) / (pow(r1, o.p_rich) - 1);
	}
	return o;
}

void vv_study_resolution(const struct vv_study *st, struct json_object *o)
{
	const char *sc[VV_STUDY_MAXG];
	int ns = vv_study_scenes(st, "resolution", sc);
	struct json_object *a = data_json_add_array(o, "scenes");
	for (int s = 0; s < ns; s++) {
		size_t all[64], v[64], n = 0;
		size_t na = vv_study_pick(st, "resolution", sc[s], "manybody", all, 64);
		VV_STUDY_SORT(st, all, na, l0);
		struct json_object *e = json_object_new_object();
		json_object_array_add(a, e);
		data_json_add_str(e, "scene", sc[s]);
		vv_study_rows(e, "rows", all, na);
		double us[64];
		for (size_t i = 0; i < na; i++) {
			const struct vv_study_run *r = &st->r[all[i]];
			us[i] = r->wall_s / r->psteps * 1e6;
			if (r->ok && isfinite(r->sigma))
				v[n++] = all[i];
		}
		data_json_add_nums(e, "us_per_particle_step", us, na);
		vv_study_rows(e, "converging", v, n); /* the ok rows, finest first */
		struct order ord = conv_order(st, v, n);
		data_json_add_num(e, "order_fit", ord.p_fit);
		data_json_add_num(e, "order_fit_err", ord.p_fit_err);
		data_json_add_num(e, "order_richardson", ord.p_rich);
		data_json_add_num(e, "sigma_inf", ord.s_inf);
		json_object_object_add(e, "steps", json_object_new_int(ord.steps));
		data_json_add_bool(e, "monotone", ord.monotone);
	}
}

/* ------------------------------------------------------------------ speed against accuracy */

struct point {
	size_t row;
	double wall, err, err_ref;
	int nrun, paper, nref;
};

static int by_wall(const void *a, const void *b)
{
	const struct point *p = a, *q = b;
	return (p->wall > q->wall) - (p->wall < q->wall);
}

static void cheapest(const struct vv_study *st, struct json_object *o)
{
	/* per scene: the cheapest run within VV_STUDY_WITHIN of the converged sigma */
	const char *sc[VV_STUDY_MAXG];
	int ns = vv_study_scenes(st, NULL, sc);
	data_json_add_num(o, "within", VV_STUDY_WITHIN);
	struct json_object *a = data_json_add_array(o, "cheapest");
	for (int s = 0; s < ns; s++) {
		const struct vv_study_run *conv = NULL;
		size_t ci = 0;
		for (size_t i = 0; i < st->n; i++) {
			const struct vv_study_run *r = &st->r[i];
			if (vv_study_is(r->experiment, "resolution") && vv_study_is(r->model, "manybody") &&
			    vv_study_is(r->scene, sc[s]) && r->ok && isfinite(r->sigma) && (!conv || r->l0 < conv->l0))
				conv = r, ci = i;
		}
		if (!conv)
			continue;
		const struct vv_study_run *best = NULL;
		size_t bi = 0;
		for (size_t i = 0; i < st->n; i++) {
			const struct vv_study_run *r = &st->r[i];
			/* the same model and geometry (drop radius) as the converged run: a setting of
			   the scene, not another model or drop that happens to land near its sigma */
			int same_R = (!isfinite(r->R) && !isfinite(conv->R)) || vv_study_close(r->R, conv->R);
			if (vv_study_is(r->scene, sc[s]) && vv_study_is(r->model, conv->model) && same_R && r->ok &&
			    isfinite(r->sigma) && r->wall_s > 0 &&
			    fabs(r->sigma / conv->sigma - 1) <= VV_STUDY_WITHIN && (!best || r->wall_s < best->wall_s))
				best = r, bi = i;
		}
		struct json_object *e = json_object_new_object();
		json_object_array_add(a, e);
		data_json_add_str(e, "scene", sc[s]);
		json_object_object_add(e, "converged", row_num(ci));
		data_json_add(e, "best", best ? row_num(bi) : NULL);
		data_json_add_num(e, "best_off_percent", best ? 100 * (best->sigma / conv->sigma - 1) : NAN);
		data_json_add_num(e, "speedup", best ? conv->wall_s / best->wall_s : NAN);
		data_json_add_bool(e, "best_is_converged", best == conv);
	}
}

void vv_study_accuracy(const struct vv_study *st, struct json_object *o)
{
	/* one point per (model, l0, dt, integrator, r_es) and scene: the mean wall time, the
	   mean error against the theory reference |sigma/sigma_th - 1| (vv methods' err_theory,
	   the accuracy axis) and the mean film-relative error err_ref of its rows (radii,
	   seeds). A model without an energy (csf) has no theory reference and no point. */
	struct point *pt = calloc(st->n ? st->n : 1, sizeof *pt);
	if (!pt)
		return;
	size_t np = 0;
	for (size_t i = 0; i < st->n; i++) {
		const struct vv_study_run *r = &st->r[i];
		if (!r->ok || !isfinite(r->err_theory) || !(r->wall_s > 0))
			continue;
		size_t k = 0;
		while (k < np) {
			const struct vv_study_run *q = &st->r[pt[k].row];
			if (vv_study_is(q->model, r->model) && vv_study_is(q->scene, r->scene) &&
			    vv_study_is(q->integrator, r->integrator) && vv_study_close(q->l0, r->l0) &&
			    vv_study_close(q->dt, r->dt) && vv_study_close(q->res, r->res))
				break;
			k++;
		}
		if (k == np)
			pt[np++] = (struct point){ i,
						   0,
						   0,
						   0,
						   0,
						   vv_study_is(r->model, "manybody") &&
							   vv_study_close(r->l0, st->l0p) &&
							   vv_study_close(r->dt, st->dtp) &&
							   vv_study_close(r->res, st->resp),
						   0 };
		pt[k].wall += r->wall_s;
		pt[k].err += r->err_theory;
		pt[k].nrun++;
		if (isfinite(r->err_ref))
			pt[k].err_ref += r->err_ref, pt[k].nref++;
	}
	for (size_t k = 0; k < np; k++) {
		pt[k].wall /= pt[k].nrun, pt[k].err /= pt[k].nrun;
		pt[k].err_ref = pt[k].nref ? pt[k].err_ref / pt[k].nref : NAN;
	}
	qsort(pt, np, sizeof *pt, by_wall);
	/* the Pareto front: each point that has a smaller error than every cheaper one */
	int front = 0, paper_on = -1;
	double best = INFINITY;
	size_t lo = 0;
	struct json_object *a = data_json_add_array(o, "points");
	for (size_t k = 0; k < np; k++) {
		int on = pt[k].err > 0 && pt[k].err < best;
		if (on) {
			best = pt[k].err;
			front++;
			if (pt[k].paper)
				paper_on = 1;
		} else if (pt[k].paper && paper_on < 0)
			paper_on = 0;
		if (k && pt[k].err < pt[lo].err)
			lo = k;
		struct json_object *e = json_object_new_object();
		json_object_array_add(a, e);
		json_object_object_add(e, "row", row_num(pt[k].row));
		data_json_add_num(e, "wall_s", pt[k].wall);
		data_json_add_num(e, "err_theory", pt[k].err);
		data_json_add_num(e, "err_ref", pt[k].err_ref);
		json_object_object_add(e, "runs", json_object_new_int(pt[k].nrun));
		data_json_add_bool(e, "paper", pt[k].paper);
		data_json_add_bool(e, "pareto", on);
	}
	int npos = 0;
	for (size_t k = 0; k < np; k++)
		npos += pt[k].err > 0;
	json_object_object_add(o, "positive", json_object_new_int(npos)); /* points a log axis can show */
	json_object_object_add(o, "pareto", json_object_new_int(front));
	/* the paper's setting on the front: 1, off it: 0, not among the points: -1 */
	json_object_object_add(o, "paper_on_front", json_object_new_int(paper_on));
	data_json_add(o, "smallest", np ? json_object_new_int64((int64_t)lo) : NULL);
	free(pt);
	cheapest(st, o);
}
