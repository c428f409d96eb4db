#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# Cost per particle-step against N: the paper's drop (verify/
# droplet_oscillation.ini, Table 1) scaled to N = pi R^2 / l0^2 fluid particles,
# STEPS steps each, for three solves of S^-1 of the Woodbury preconditioner, side by
# side in one session: CHOLMOD's simplicial LDL' (woodbury, factorisation =
# simplicial), CHOLMOD's supernodal LL' through BLAS (woodbury, factorisation =
# supernodal) and BoomerAMG-preconditioned CG (woodbury_amg). Prints N, solver, the
# median over RUNS runs of microseconds per particle-step, outer CR iterations per
# step, inner CG iterations per S^-1 and the solve's share of the step; then the
# growth per decade of N of each, and the crossover of AMG with the faster CHOLMOD
# factorisation, interpolated in log N.
#   sh verify/bench_scale.sh [BUILD [DATAFILE]]
# DATAFILE (gnuplot-readable, one row per N): N us_simplicial us_supernodal us_amg
# iters_simplicial iters_supernodal iters_amg inner_amg share_simplicial
# share_supernodal share_amg.
# NS: the targets (default 1000 3000 10000 30000 100000); above RUNS_MAX_N one run
# (a CHOLMOD step at 10^5 costs seconds). SOLVERS: a subset of
# "simplicial supernodal amg".
B=${1:-build}
DATA=$2
RUNS=${RUNS:-3}
STEPS=${STEPS:-50}
NS=${NS:-1000 3000 10000 30000 100000}
RUNS_MAX_N=${RUNS_MAX_N:-30000}
SOLVERS=${SOLVERS:-simplicial supernodal amg}
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
. "$(dirname "$0")/bench_lib.sh"
t_end=$("$B/vv" stats t-end verify/droplet_oscillation.ini "$STEPS") || exit 1   # STEPS at the case's dt
printf "%8s %-13s %10s %7s %7s %7s   (median of %s, %s steps)\n" N solver us/p-step iters inner solve "$RUNS" "$STEPS"
[ -n "$DATA" ] && echo "# N us_simplicial us_supernodal us_amg iters_simplicial iters_supernodal iters_amg inner_amg share_simplicial share_supernodal share_amg ($(date -u +%Y-%m-%d), $STEPS steps, medians of $RUNS up to $RUNS_MAX_N)" > "$DATA"
for n in $NS; do
  R=$("$B/vv" stats radius verify/droplet_oscillation.ini "$n")   # N particles at the case's l0
  runs=$RUNS
  [ "$n" -gt "$RUNS_MAX_N" ] && runs=1
  nf=""
  # the runs interleaved (run k of every solver, then run k + 1), so that the solvers
  # share the machine's state
  for pc in $SOLVERS; do : > "$T/$pc.us"; : > "$T/$pc.it"; : > "$T/$pc.in"; : > "$T/$pc.s"; done
  k=0
  while [ $k -lt $runs ]; do
    for pc in $SOLVERS; do
      case $pc in
        simplicial|supernodal) opts="--set preconditioner=woodbury --set factorisation=$pc" ;;
        amg) opts="--set preconditioner=woodbury_amg" ;;
        *) echo "bench_scale: unknown solver '$pc' (simplicial, supernodal, amg)" >&2; exit 2 ;;
      esac
      OMP_NUM_THREADS=1 "$B/mpf" verify/droplet_oscillation.ini --out "$T/run" --quiet \
        --set fluid_disk="0 0 $R" --set t_end=$t_end --set snapshot_every=0 $opts || exit 1
      field "$T/run/run.json" us_per_particle_step >> "$T/$pc.us"
      field "$T/run/run.json" mean_iterations >> "$T/$pc.it"
      field "$T/run/run.json" inner_iterations >> "$T/$pc.in"
      field "$T/run/run.json" solve time_share >> "$T/$pc.s"
      nf=$(field "$T/run/run.json" fluid)
    done
    k=$((k + 1))
  done
  for pc in $SOLVERS; do
    us=$(median < "$T/$pc.us"); it=$(median < "$T/$pc.it"); in=$(median < "$T/$pc.in"); sh=$(median < "$T/$pc.s")
    printf "%8s %-13s %10.3f %7.2f %7.1f %7.3f\n" "$nf" "$pc" "$us" "$it" "$in" "$sh"
    eval "us_$pc=$us it_$pc=$it in_$pc=$in sh_$pc=$sh"
  done
  echo "$nf ${us_simplicial:-nan} ${us_supernodal:-nan} ${us_amg:-nan} ${it_simplicial:-nan} ${it_supernodal:-nan} ${it_amg:-nan} ${in_amg:-nan} ${sh_simplicial:-nan} ${sh_supernodal:-nan} ${sh_amg:-nan}" >> "$T/table"
done
[ -n "$DATA" ] && cat "$T/table" >> "$DATA"
# growth per decade of N between neighbouring rows (the goal: at most 1.5), and the
# crossover: the first N where AMG is cheaper than the faster CHOLMOD factorisation,
# log-linear between the bracketing rows (vv stats scale)
"$B/vv" stats scale "$T/table"
