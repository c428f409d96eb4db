#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# Hypothesis 5 (settling): how the capillary-pressure sigma moves with the averaging
# window. From the full run's drops (out/runs/capillary_pressure/R*_s*, t = 0 to 8), for
# windows [t1 - 1, t1], t1 = 2, 4, 6, 8: P_in R per radius (mean over realisations) and
# the slope of an unweighted line P_in = sigma / R + c, by Eq. (6) (p_int) and by the
# virial (pm_int); `vv settling` (verify/vv_settling.c) computes them, R from each run's
# particles and its case's l0. Usage: settling.sh BUILD RUNS OUT [GLOB]  (writes
# OUT/settling.csv; GLOB picks the full run's drops, R*_s*_t8, not the CI subset's beside
# them)
set -e
B=$1 runs=$2 out=$3 glob=${4:-R*_s*_t8}
mkdir -p "$out"
"$B/vv" settling "$out" "$runs"/capillary_pressure/$glob
