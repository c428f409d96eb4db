/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Weight functions of the seed paper and their lattice constants.
   Pressure/viscosity kernel, Eq. (3):  W(r)  = (r_e - r)^2              for r < r_e.
   Surface-tension kernel,  Eq. (7):    Ws(r) = (1 - (r/r_es)^2)^2       for r < r_es.
   Lattice constants are sums over the perfect square lattice of spacing l0 around one
   particle, self excluded (docs/model.md), computed at start, never typed in. */
#ifndef MPF_KERNEL_H
#define MPF_KERNEL_H

#define MPF_DIM 2

struct kernel {
	double l0, re, res;
	double rho0, m, V; /* V = l0^d, m = rho0 V */
	double N0;         /* sum_j W(r_0j): reference number density, Eq. (3) */
	double M0;         /* (1/d) sum_j r_0j (-W'(r_0j)): makes div and grad exact on the lattice */
	double Ns0;        /* sum_j Ws(r_0j), Eq. (7); + Ws(0) = 1 when the self term is included */
	double Cn;         /* operator normalisation actually used: M0 (docs/model.md) or N0 (paper literal) */
	int ns0_self;      /* 1: self term counted in rho_s and Ns0 */
};

static inline double kernel_w(double r, double re)
{
	return r < re ? (re - r) * (re - r) : 0.0;
}

static inline double kernel_dw(double r, double re)
{
	return r < re ? -2.0 * (re - r) : 0.0;
}

static inline double kernel_ws(double r, double res)
{
	if (r >= res)
		return 0.0;
	double q = r / res, s = 1.0 - q * q;
	return s * s;
}

/* d Ws / dr = -4 q (1 - q^2) / r_es */
static inline double kernel_dws(double r, double res)
{
	if (r >= res)
		return 0.0;
	double q = r / res;
	return -4.0 * q * (1.0 - q * q) / res;
}

enum kernel_norm { KERNEL_NORM_M0 = 0, KERNEL_NORM_N0 = 1 };

/* Fill k from the spacing, radii and density; norm picks Cn. */
void kernel_init(struct kernel *k, double l0, double re, double res, double rho0, enum kernel_norm norm, int ns0_self);

/* Sum of f(r) over the square lattice of spacing l0, self excluded, r < rc. */
double kernel_lattice_sum(double l0, double rc, double (*f)(double r, void *ctx), void *ctx);

#endif
