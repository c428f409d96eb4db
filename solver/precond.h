/* SPDX-License-Identifier: GPL-3.0-or-later */
/* Woodbury preconditioner for the implicit velocity system (docs/model.md step 4).
   A0 = (m/dt) I + B^T Lambda B has a null space as large as the divergence-free
   fields, so point and coarse-grid preconditioners leave CR/CG with ~400
   iterations (Table 1, reading N) or ~4000 (reading S) per step. With C =
   Lambda^(1/2) B and alpha = m/dt, the Woodbury identity gives the exact inverse
       A0^-1 = (1/alpha) [I - C^T (alpha I + C C^T)^-1 C],
   where alpha I + C C^T is a scalar, Laplacian-like SPD matrix over the particles;
   CHOLMOD factorises it, or (woodbury_amg) hypre's BoomerAMG preconditions CG on
   it to WOODBURY_AMG_TOL (amg.h says why one V-cycle is not enough). The shear-viscous part K_mu is left to the Krylov
   iteration (mu = 1e-10 in Table 1, so CR converges in one or two iterations). */
#ifndef MPF_PRECOND_H
#define MPF_PRECOND_H

#include <stddef.h>

#include "status.h"

struct sim;
struct woodbury;

/* Assemble C at the current state and factorise alpha I + C C^T. */
int woodbury_setup(struct sim *s, struct mpf_error *err);
/* z = A0^-1 r on the [u(n), v(n)] layout (wall entries zero). */
void woodbury_apply(void *sim, const double *r, double *z);
void woodbury_free(struct woodbury *w);
/* How many factorisations so far (one per step that used the preconditioner). */
long woodbury_factorisations(const struct woodbury *w);
/* AMG path: mean CG iterations per application of S^-1 (0 for CHOLMOD). */
double woodbury_inner_iterations(const struct woodbury *w);

/* Relative residual of the inner CG on S. The outer CR then sees a preconditioner
   within ~1e-13 of the exact, fixed A0^-1 and converges in as many iterations as
   with CHOLMOD (2). Measured at N = 10^4, 20 steps (outer CR iterations per step,
   inner CG per S^-1, us per particle-step under load): 1e-13: 2, 35, 32;
   1e-10: 3, 27, 35; 1e-8: 3.2, 20, 30; 1e-6: 5.6, 15, 47; 1e-4: CR stalls. Looser
   tolerances save little, because CR applies the preconditioner twice per
   iteration, and they leave a preconditioner that changes from one call to the next. */
#ifndef WOODBURY_AMG_TOL
#define WOODBURY_AMG_TOL 1e-13
#endif

/* The preconditioner a case runs with: `auto` resolved by the number of fluid
   particles, CHOLMOD below PRECOND_AUTO_CROSSOVER and AMG from it on. Measured by
   verify/bench_scale.sh (the drop scaled, 50 steps, 1 thread, medians of 3 runs up
   to 10^4, one run above), microseconds per particle-step CHOLMOD / AMG:
     N = 997: 4.75 / 15.3   2997: 6.65 / 18.9   10005: 12.4 / 21.6
     30001: 26.6 / 26.7   100025: 49.9 / 29.2
   CHOLMOD grows like N^0.5 per particle (the N^1.5 factorisation), AMG by 1.4
   per decade (its CG iterations per S^-1 go from 30 to 45); they meet at 3.0e4.
   That is the symplectic step's crossover (4 applications of S^-1 per step). The
   full-implicit step applies S^-1 about 20 times per step (10 CR iterations), each
   an inner CG under AMG but two triangular solves under CHOLMOD; the same script
   (medians of 3 up to 10^4, one run at 3e4 and 10^5, the 10^5 pair
   beside another solver run):
     N = 997: 18.2 / 77.7   2997: 27.6 / 121   10005: 37.2 / 160
     30001: 88.3 / 191   100025: 122 / 194
   No crossover up to 10^5. The ratio AMG / CHOLMOD fell from 2.16 to 1.59 over the
   last half decade; continued (0.255 in log10 per decade) it reaches 1 near 6e5,
   an extrapolation, not a measurement: PRECOND_AUTO_CROSSOVER_FULL.
   Both crossovers are the simplicial factorisation's. The supernodal one (factor_resolve
   below) moves them out of reach: bench-scale under the full-implicit step
   (docs/performance.md, Which solve at which size) AMG / supernodal 4.6 to 6.7 from 10^3
   to 10^5, and the symplectic step by hand (one run each, 50 steps, interleaved):
   N = 10^4: 13.5 / 44.0, 3e4: 16.8 / 48.4, 10^5: 16.0 / 43.6 us per particle-step, the
   ratio 3.3, 2.9, 2.7. So with the supernodal factorisation auto switches to AMG only
   at PRECOND_AUTO_CROSSOVER_SUPERNODAL, for memory and not for speed: a factor of about
   2.4e8 nonzeros at 10^6 particles (AMD's 2.0e7 at 10^5, grown like N log N), 2 to 3 GB. */
#define PRECOND_AUTO_CROSSOVER            30000
#define PRECOND_AUTO_CROSSOVER_FULL       600000
#define PRECOND_AUTO_CROSSOVER_SUPERNODAL 1000000
/* full: the case runs the full-implicit step; supernodal: its factorisation
   (factor_resolve) is supernodal */
int precond_resolve(int preconditioner, size_t nf, int full, int supernodal);
const char *precond_name(int preconditioner);

/* CHOLMOD's factorisation of S = alpha I + C C^T (n x n, n all particles), `auto`
   resolved by n and the BLAS: supernodal from FACTOR_AUTO_SUPERNODAL particles on
   when the BLAS is OpenBLAS, simplicial otherwise. Supernodal LL' runs its dense
   blocks in BLAS; woodbury_setup holds OpenBLAS to one thread
   (openblas_set_num_threads), so that a run's bits do not depend on the thread count.
   They do depend on the BLAS and on the kernel it picks for the CPU (run.json
   "blas"). Simplicial LDL' uses no BLAS: its bits are the compiler's alone.
   Measured (the drop of verify/bench_scale.sh under the full-implicit
   step, one thread, OpenBLAS 0.3.21 serial, interleaved; us per particle-step,
   simplicial / supernodal, medians of 3 runs up to 10^4, one run above). Pairs by
   hand, CHOLMOD's default ordering:
     N = 997: 16.2 / 14.4   2801: 19.3 / 18.0   6080 (the rise, 60 steps): 18.6 / 17.7
     10005: 28.0 / 21.4   30001: 48.3 / 22.7   100025: 80.9 / 36.2
   (the numeric factorisation alone, ms per step: 4.2 / 3.6, 19.6 / 14.4, 27.8 / 23.4,
   134 / 67.7, 965 / 230, 5509 / 875); make bench-scale, AMD alone, 50 steps:
     N = 997: 18.0 / 18.6   2997: 27.1 / 21.8   10005: 39.9 / 24.4
     30001: 57.3 / 28.0   100025: 99.0 / 33.1
   (supernodal 1.32 and 1.36 times per decade). Below 10^4 supernodal saves -3% to
   20%, within the spread between repeated runs on this machine, and it would give up
   runs that are bit for bit the same on every x86-64 CPU; from 10^4 it saves 1.6 to
   3 times.
   With the reference BLAS (Debian's libblas3) supernodal was 2.2 times slower than
   simplicial at 2809 particles, hence the BLAS test. Every
   benchmark of verify/ has fewer than 10^4 particles, so none changes. */
#define FACTOR_AUTO_SUPERNODAL 10000
int factor_resolve(int factorisation, size_t n, int openblas);
const char *factor_name(int factor);
/* The factorisation a run used, for run.json: factor_name(factor) under the CHOLMOD
   preconditioner (woodbury), "none" under the others, which factorise nothing. */
const char *precond_factor_name(int preconditioner, int factor);
/* Whether CHOLMOD's BLAS is OpenBLAS, and its name: "OpenBLAS <core>" or "other". */
int precond_have_openblas(void);
const char *precond_blas(void);

#endif
