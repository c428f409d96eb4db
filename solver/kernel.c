/* SPDX-License-Identifier: GPL-3.0-or-later */
#include "kernel.h"

#include <math.h>

double kernel_lattice_sum(double l0, double rc, double (*f)(double r, void *ctx), void *ctx)
{
	int m = (int)ceil(rc / l0) + 1;
	double s = 0.0;
	for (int a = -m; a <= m; a++)
		for (int b = -m; b <= m; b++) {
			if (a == 0 && b == 0)
				continue;
			double r = l0 * sqrt((double)(a * a + b * b));
			if (r < rc)
				s += f(r, ctx);
		}
	return s;
}

static double sum_w(double r, void *ctx)
{
	return kernel_w(r, *(double *)ctx);
}
static double sum_rdw(double r, void *ctx)
{
	return -r * kernel_dw(r, *(double *)ctx);
}
static double sum_ws(double r, void *ctx)
{
	return kernel_ws(r, *(double *)ctx);
}

void kernel_init(struct kernel *k, double l0, double re, double res, double rho0, enum kernel_norm norm, int ns0_self)
{
	k->l0 = l0;
	k->re = re;
	k->res = res;
	k->rho0 = rho0;
	k->V = pow(l0, MPF_DIM);
	k->m = rho0 * k->V;
	k->N0 = kernel_lattice_sum(l0, re, sum_w, &re);
	k->M0 = kernel_lattice_sum(l0, re, sum_rdw, &re) / MPF_DIM;
	k->Ns0 = kernel_lattice_sum(l0, res, sum_ws, &res) + (ns0_self ? 1.0 : 0.0);
	k->ns0_self = ns0_self;
	k->Cn = norm == KERNEL_NORM_N0 ? k->N0 : k->M0;
}
