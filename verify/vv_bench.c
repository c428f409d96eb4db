/* SPDX-License-Identifier: GPL-3.0-or-later */
/* The benchmark methods: how a sigma is read off a set of runs. Each method is one
   function behind struct vv_method, listed in one registry; everything a method needs
   (windows, radii, gaps) comes from the case file's [verify] section. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "fit.h"
#include "vv.h"

/* Eq. (12), mode n = 2 of a 2D drop (docs/model.md, 2D theory): omega_0^2 = n (n^2 - 1)
   sigma / (rho R^3) = 6 sigma / (rho R^3). The suite's only copy of it. */
double vv_eq12_sigma(double omega0_sq, double rho, double R)
{
	return rho * R * R * R * omega0_sq / 6.0;
}

double vv_eq12_period(double sigma, double rho, double R)
{
	if (!(sigma > 0 && rho > 0 && R > 0))
		return NAN;
	return 2.0 * M_PI * sqrt(rho * R * R * R / (6.0 * sigma));
}

void vv_sigma_oscillation(double rho, double R, double omega, double err_omega, double gamma, double err_gamma,
			  double *sigma, double *err)
{
	/* omega_0^2 = omega_d^2 + gamma^2 (docs/model.md, 2D theory) */
	*sigma = vv_eq12_sigma(omega * omega + gamma * gamma, rho, R);
	*err = 2.0 * vv_eq12_sigma(1.0, rho, R) * hypot(omega * err_omega, gamma * err_gamma);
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

static const struct vv_method methods[] = {
	{ "oscillation", "damped sinusoid fit of the x radius, Eq. (12) for mode 2 (vv_osc.c)", vv_judge_oscillation },
	{ "laplace", "interior mechanical pressure against 1/R, Eq. (13) (vv_laplace.c)", vv_judge_laplace },
	{ "menisci", "circle fits to two menisci, Eq. (14) (vv_menisci.c)", vv_judge_menisci },
	{ "film", "surface stress of a flat periodic film from the virial (vv_film.c)", vv_judge_film },
};

const struct vv_method *vv_method_find(const char *name)
{
	for (size_t i = 0; i < sizeof methods / sizeof methods[0]; i++)
		if (strcmp(methods[i].name, name) == 0)
			return &methods[i];
	return NULL;
}
