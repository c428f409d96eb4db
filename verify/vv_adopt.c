/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The reproduction study (verify/study/study.sh; docs/findings.md): each variant (a
   reading or [choice] of docs/model.md, or a hypothesis) runs two cheap geometries that
   separate the candidate measures of sigma, OUT/<variant>/film and OUT/<variant>/drop.
   vv variant: the variant's row of study.csv, each run averaged over its last 1.0:
     film: surface energy (E_s + E_P) / (2 L_x) and surface stress
           (int p_yy - p_xx dA) / (2 L_x) from the virial, L_x the width of the case's
           periodic_x (hypotheses 1, 7);
     drop: P R with P the interior mean of the Eq. (6) pressure (the paper's measure), of
           the mechanical (virial) pressure and the near-surface mean of Eq. (6)
           (hypotheses 1, 4), R = sqrt(N l0^2 / pi) with N from run.json and l0 from the
           case;
   and for each run the budget and clustering measures of docs/model.md's adoption rule:
   the largest rise of E_mech + dissipated above its start over the initial mechanical
   energy, and the smallest pair distance over the run, in l0. A run that failed, or
   whose folder holds no run.json, is named in the settings cell (" film failed;"); a
   series of fewer than two rows or shorter than 1.0 has no measures (nan).
   vv adopt: study.csv with the rule's verdicts per variant, fixed before looking at
   sigma: the budget holds when neither run's rise reaches VV_ADOPT_RISE of E_mech(0),
   no clustering when neither run's pairs came closer than VV_ROW_DMIN_BOUND l0; a
   variant whose runs ran and which passes both is a candidate (the rule's third part,
   the best mutual agreement of the benchmark sigmas, needs the full verify). Beside
   them the drop's virial P R against the film's stress, in percent. */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "vv.h"

const char vv_variant_header[] = "variant,settings,film_energy,film_stress,drop_p_int_R,drop_p_mech_R,"
				 "drop_p_layer_R,film_energy_rise,drop_energy_rise,film_dmin,drop_dmin,wall_s";

/* what one run of a variant gives */
struct vrun {
	int failed, ok; /* ok: the measures are there */
	double wall, energy, stress, p_int, p_mech, p_layer, rise, dmin;
};

/* The run folder dir: film (per length L_x of its case) or drop (times its R). */
static int variant_run(const char *dir, int film, struct vrun *v, struct mpf_error *err)
{
	char path[1200];
	struct data_run run;
	memset(v, 0, sizeof *v);
	v->wall = NAN;
	snprintf(path, sizeof path, "%s/run.json", dir);
	if (access(path, F_OK) != 0) {
		v->failed = 1; /* mpf refused the case: no run to measure */
		return MPF_OK;
	}
	int st = data_run_read(path, &run, err);
	if (st)
		return st;
	v->failed = strcmp(run.status, "failed") == 0;
	v->wall = run.wall_s;
	struct data_case dc;
	snprintf(path, sizeof path, "%s/case.txt", dir);
	if ((st = data_case_read(path, &dc, err)))
		return st;
	double L = 1, R = 0;
	if (film) {
		L = dc.c.periodic_x[1] - dc.c.periodic_x[0];
		if (!(L > 0))
			return mpf_fail(err, MPF_EINPUT, "%s: the film is not periodic (no periodic_x)", path);
	} else {
		R = sqrt(run.fluid * (dc.c.l0 * dc.c.l0) / M_PI);
	}
	struct data_series s;
	const char *names[] = {
		"t", "etotal", "emech", "dmin", "es", "ep", "piyy", "pixx", "p_int", "pm_int", "p_layer"
	};
	enum { T, ET, EM, DMIN, ES, EP, PIYY, PIXX, P6, PM, PL, NCOL };
	const double *col[NCOL];
	if ((st = vv_series_read(dir, &s, names, col, NCOL, 0, err)))
		return st;
	size_t n = s.n;
	if (n >= 2 && col[T][n - 1] >= 1) {
		double gmax = 0, dmin = col[DMIN][0];
		for (size_t i = 0; i < n; i++) {
			gmax = fmax(gmax, col[ET][i] - col[ET][0]);
			if (col[DMIN][i] < dmin)
				dmin = col[DMIN][i];
		}
		size_t i0, i1;
		vv_window(col[T], n, col[T][n - 1] - 1.0, col[T][n - 1], &i0, &i1);
		double es = 0, sx = 0, pi = 0, pm = 0, pl = 0, k = (double)(i1 - i0);
		for (size_t i = i0; i < i1; i++) {
			es += (col[ES][i] + col[EP][i]) / (2 * L);
			sx += (col[PIYY][i] - col[PIXX][i]) / (2 * L);
			pi += col[P6][i];
			pm += col[PM][i];
			pl += col[PL][i];
		}
		v->ok = 1;
		v->energy = es / k;
		v->stress = sx / k;
		v->p_int = R * pi / k;
		v->p_mech = R * pm / k;
		v->p_layer = R * pl / k;
		v->rise = gmax / col[EM][0];
		v->dmin = dmin;
	}
	data_series_free(&s);
	return MPF_OK;
}

static void put(FILE *f, const char *fmt, double v, int ok)
{
	if (ok)
		fprintf(f, fmt, v);
	else
		fputs(",nan", f);
}

int vv_variant_row(const char *dir, const char *name, const char *settings, FILE *out, struct mpf_error *err)
{
	char path[1200];
	struct vrun film, drop;
	snprintf(path, sizeof path, "%s/film", dir);
	int st = variant_run(path, 1, &film, err);
	snprintf(path, sizeof path, "%s/drop", dir);
	if (st || (st = variant_run(path, 0, &drop, err)))
		return st;
	double wall = (isfinite(film.wall) ? film.wall : 0) + (isfinite(drop.wall) ? drop.wall : 0);
	fprintf(out, "%s,\"%s%s%s\"", name, settings, film.failed ? " film failed;" : "",
		drop.failed ? " drop failed;" : "");
	put(out, ",%.5g", film.energy, film.ok);
	put(out, ",%.5g", film.stress, film.ok);
	put(out, ",%.5g", drop.p_int, drop.ok);
	put(out, ",%.5g", drop.p_mech, drop.ok);
	put(out, ",%.5g", drop.p_layer, drop.ok);
	put(out, ",%.4g", film.rise, film.ok);
	put(out, ",%.4g", drop.rise, drop.ok);
	put(out, ",%.4g", film.dmin, film.ok);
	put(out, ",%.4g", drop.dmin, drop.ok);
	fprintf(out, ",%.6g\n", wall);
	return MPF_OK;
}

const char *const vv_adopt_columns[] = { "state", "budget_ok", "no_clustering", "candidate", "virial_vs_film_pct" };
#define NADD (sizeof vv_adopt_columns / sizeof vv_adopt_columns[0])

int vv_adopt(const char *study, const char *out, size_t *nrows, struct mpf_error *err)
{
	struct data_text t, a = { 0 };
	int st = data_text_read(study, &t, err);
	if (st)
		return st;
	enum { VARIANT, SETTINGS, FILM_STRESS, DROP_MECH, FILM_RISE, DROP_RISE, FILM_DMIN, DROP_DMIN, NNEED };
	static const char *const need[NNEED] = { "variant",          "settings",         "film_stress", "drop_p_mech_R",
						 "film_energy_rise", "drop_energy_rise", "film_dmin",   "drop_dmin" };
	int c[NNEED];
	for (int k = 0; k < NNEED; k++)
		if ((c[k] = data_text_col(&t, need[k])) < 0) {
			st = mpf_fail(err, MPF_EINPUT, "%s: no column '%s'", study, need[k]);
			goto done;
		}
	a.ncol = t.ncol + NADD;
	a.n = t.n;
	snprintf(a.comment, sizeof a.comment, "%s", t.comment);
	if (!(a.name = calloc(a.ncol, sizeof *a.name)) ||
	    !(a.cell = calloc(a.ncol * (a.n ? a.n : 1), sizeof *a.cell))) {
		st = mpf_fail(err, MPF_ENOMEM, "out of memory");
		goto done;
	}
	for (size_t k = 0; k < a.ncol; k++)
		a.name[k] = k < t.ncol ? t.name[k] : (char *)vv_adopt_columns[k - t.ncol];
	for (size_t r = 0; r < t.n; r++) {
		char **row = a.cell + r * a.ncol;
		for (size_t k = 0; k < t.ncol; k++)
			row[k] = t.cell[r * t.ncol + k];
		/* the settings without the quotes that keep their blanks together */
		char *s = row[c[SETTINGS]];
		size_t len = strlen(s);
		if (len >= 2 && s[0] == '"' && s[len - 1] == '"') {
			memmove(s, s + 1, len - 2);
			s[len - 2] = 0;
		}
		double v[NNEED];
		for (int k = FILM_STRESS; k < NNEED; k++)
			v[k] = data_text_num(&t, r, c[k]);
		int runs = !strstr(s, "failed");
		int budget = v[FILM_RISE] < VV_ADOPT_RISE && v[DROP_RISE] < VV_ADOPT_RISE;
		int spaced = v[FILM_DMIN] >= VV_ROW_DMIN_BOUND && v[DROP_DMIN] >= VV_ROW_DMIN_BOUND;
		char pct[32];
		snprintf(pct, sizeof pct, "%.10g", 100 * (v[DROP_MECH] / v[FILM_STRESS] - 1));
		const char *add[NADD] = { runs ? "runs" : "fails", budget ? "yes" : "no", spaced ? "yes" : "no",
					  runs && budget && spaced ? "yes" : "no", pct };
		for (size_t k = 0; k < NADD; k++)
			if (!(row[t.ncol + k] = strdup(add[k]))) {
				st = mpf_fail(err, MPF_ENOMEM, "out of memory");
				goto done;
			}
	}
	if (!(st = data_text_write(out, &a, err)) && nrows)
		*nrows = a.n;
done:
	for (size_t r = 0; a.cell && r < a.n; r++)
		for (size_t k = t.ncol; k < a.ncol; k++)
			free(a.cell[r * a.ncol + k]);
	free(a.cell);
	free(a.name);
	data_text_free(&t);
	return st;
}

/* vv variant DIR NAME SETTINGS | vv variant --header: the row (or the header) to
   stdout; 0, or 2 with the message */
int vv_variant_main(int argc, char **argv)
{
	if (argc == 3 && !strcmp(argv[2], "--header")) {
		printf("%s\n", vv_variant_header);
		return 0;
	}
	if (argc != 5) {
		fprintf(stderr,
			"vv variant: expected a folder, a name and the settings (vv variant DIR NAME SETTINGS)\n");
		return 2;
	}
	struct mpf_error err = { 0 };
	if (vv_variant_row(argv[2], argv[3], argv[4], stdout, &err)) {
		fprintf(stderr, "vv variant: %s\n", err.msg);
		return 2;
	}
	return 0;
}

/* vv adopt STUDY.csv OUT.csv; 0, or 2 with the message */
int vv_adopt_main(int argc, char **argv)
{
	if (argc != 4) {
		fprintf(stderr, "vv adopt: expected study.csv and the table to write (vv adopt STUDY.csv OUT.csv)\n");
		return 2;
	}
	struct mpf_error err = { 0 };
	if (vv_adopt(argv[2], argv[3], NULL, &err)) {
		fprintf(stderr, "vv adopt: %s\n", err.msg);
		return 2;
	}
	return 0;
}
