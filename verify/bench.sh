#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# make bench: speed of the solver on the paper's droplet (R = 0.3, Table 1, 2809
# particles), STEPS steps (default 300), RUNS runs of each configuration interleaved
# (default 3), so that the configurations share the machine's state and their ratios
# mean something on a shared machine. Prints medians: microseconds per particle-step,
# linear iterations per step, and the milliseconds per step of each part (run.json
# ms_per_step): neighbour search, the other per-step fields, explicit forces, the
# preconditioner's assembly, symbolic analysis, numeric factorisation and triangular
# solves, and the Krylov iterations (operator and Hessian products, dot products).
# Then the ratio of the full-implicit step to the symplectic one, and of the
# supernodal factorisation to the simplicial one under the full-implicit step
# (factorisation = auto keeps simplicial at this size: solver/precond.h), medians of
# the per-round ratios, and the 10,000 steps of the paper's droplet at the medians.
# The N-scaling (10^3 to 10^5 particles) is verify/bench_scale.sh (make bench-scale).
B=${1:-build}
RUNS=${RUNS:-3}
STEPS=${STEPS:-300}
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
t_end=$("$B/vv" stats t-end verify/droplet_oscillation.ini "$STEPS") || exit 1   # STEPS at the case's dt
. "$(dirname "$0")/bench_lib.sh"
confs="symplectic:woodbury full_implicit:woodbury full_implicit:woodbury:supernodal symplectic:block_jacobi"
parts="total neighbour_search fields forces assembly analysis factorisation triangular_solves krylov"
k=0
while [ $k -lt "$RUNS" ]; do
  for conf in $confs; do
    integ=${conf%%:*} pc=${conf#*:} fac=simplicial
    case $pc in *:*) fac=${pc#*:} pc=${pc%%:*} ;; esac
    # block Jacobi needs ~450 iterations a step: one run of it is enough to see that
    [ "$pc" = block_jacobi ] && [ $k -gt 0 ] && continue
    OMP_NUM_THREADS=1 "$B/mpf" verify/droplet_oscillation.ini --out "$T/run" --quiet \
      --set t_end="$t_end" --set snapshot_every=0 --set integrator="$integ" --set preconditioner="$pc" --set factorisation="$fac" || exit 1
    j="$T/run/run.json"
    field "$j" us_per_particle_step >> "$T/$conf.us"
    field "$j" mean_iterations >> "$T/$conf.it"
    for p in $parts; do field "$j" "$p" ms_per_step >> "$T/$conf.$p"; done
  done
  k=$((k + 1))
done
printf "droplet R = 0.3, 2809 particles, %s steps, medians of %s interleaved runs (block Jacobi: 1)\n" "$STEPS" "$RUNS"
printf "%-34s %9s %7s |" "configuration" "us/p-step" "iters"
for p in $parts; do printf " %8.8s" "$p"; done
printf "\n%-34s %9s %7s |" "" "" ""
for p in $parts; do printf " %8s" "ms"; done
printf "\n"
for conf in $confs; do
  printf "%-34s %9.3f %7.1f |" "$(echo "$conf" | tr : ' ')" "$(median < "$T/$conf.us")" "$(median < "$T/$conf.it")"
  for p in $parts; do printf " %8.3f" "$(median < "$T/$conf.$p")"; done
  printf "\n"
done
# ratio A B LABEL: the median over the rounds of configuration A's time over B's
ratio() { printf "%s, median of the per-round ratios: %.2f\n" "$3" "$("$B/vv" stats ratio "$T/$1.us" "$T/$2.us")"; }
ratio full_implicit:woodbury symplectic:woodbury "full_implicit / symplectic"
ratio full_implicit:woodbury:supernodal full_implicit:woodbury "full_implicit: supernodal / simplicial factorisation"
# the paper's droplet is 10,000 steps: what these medians make of it (the goal: 60 s)
printf "the paper's droplet, 10,000 steps at these medians: symplectic %.0f s, full_implicit %.0f s (goal: 60 s on one core)\n" \
  "$(median < "$T/symplectic:woodbury.total" | awk '{print $1 * 10}')" "$(median < "$T/full_implicit:woodbury.total" | awk '{print $1 * 10}')"
