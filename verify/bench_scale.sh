#!/bin/sh
# Cost per particle-step against N (issue 9): the paper's drop (verify/
# droplet_oscillation.ini, Table 1) scaled to N = pi R^2 / l0^2 fluid particles,
# STEPS steps each, for the Woodbury preconditioner with S^-1 by CHOLMOD
# (woodbury) and by BoomerAMG-preconditioned CG (woodbury_amg), side by side in one
# session. Prints N, solver, the median over RUNS runs of microseconds per
# particle-step, outer CR iterations per step, inner CG iterations per S^-1 and the
# solve's share of the step; then the crossover, interpolated in log N.
#   sh verify/bench_scale.sh [BUILD [DATAFILE]]
# DATAFILE (gnuplot-readable, one row per N): N us_cholmod us_amg iters_cholmod
# iters_amg inner_amg share_cholmod share_amg.
# NS: the targets (default 1000 3000 10000 30000 100000); above RUNS_MAX_N one run
# (a CHOLMOD step at 10^5 costs seconds).
B=${1:-build}
DATA=$2
RUNS=${RUNS:-3}
STEPS=${STEPS:-50}
NS=${NS:-1000 3000 10000 30000 100000}
RUNS_MAX_N=${RUNS_MAX_N:-30000}
SOLVERS=${SOLVERS:-woodbury woodbury_amg}
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
field() { sed -n "s/.*\"$2\": \([0-9.e+-]*\).*/\1/p" "$1" | head -1; }
median() { sort -g | awk '{a[NR]=$1} END {print (NR%2) ? a[(NR+1)/2] : (a[NR/2]+a[NR/2+1])/2}'; }
t_end=$(awk "BEGIN {print $STEPS * 0.001}")
printf "%8s %-13s %10s %7s %7s %7s   (median of %s, %s steps)\n" N solver us/p-step iters inner solve "$RUNS" "$STEPS"
[ -n "$DATA" ] && echo "# N us_cholmod us_amg iters_cholmod iters_amg inner_amg share_cholmod share_amg" > "$DATA"
for n in $NS; do
  R=$(awk "BEGIN {printf \"%.6f\", 0.01 * sqrt($n / 3.14159265358979)}")
  runs=$RUNS
  [ "$n" -gt "$RUNS_MAX_N" ] && runs=1
  row="" nf=""
  for pc in $SOLVERS; do
    : > "$T/us"; : > "$T/it"; : > "$T/in"; : > "$T/s"
    k=0
    while [ $k -lt $runs ]; do
      OMP_NUM_THREADS=1 "$B/mpf" verify/droplet_oscillation.ini --out "$T/run" --quiet \
        --set fluid_disk="0 0 $R" --set t_end=$t_end --set snapshot_every=0 \
        --set preconditioner=$pc || exit 1
      field "$T/run/run.json" us_per_particle_step >> "$T/us"
      field "$T/run/run.json" mean_iterations >> "$T/it"
      field "$T/run/run.json" inner_iterations >> "$T/in"
      field "$T/run/run.json" solve >> "$T/s"
      nf=$(field "$T/run/run.json" fluid)
      k=$((k + 1))
    done
    us=$(median < "$T/us"); it=$(median < "$T/it"); in=$(median < "$T/in"); sh=$(median < "$T/s")
    printf "%8s %-13s %10.3f %7.2f %7.1f %7.3f\n" "$nf" "$pc" "$us" "$it" "$in" "$sh"
    eval "us_$pc=$us it_$pc=$it in_$pc=$in sh_$pc=$sh"
  done
  echo "$nf ${us_woodbury:-nan} ${us_woodbury_amg:-nan} ${it_woodbury:-nan} ${it_woodbury_amg:-nan} ${in_woodbury_amg:-nan} ${sh_woodbury:-nan} ${sh_woodbury_amg:-nan}" >> "$T/table"
done
[ -n "$DATA" ] && cat "$T/table" >> "$DATA"
# crossover: the first N where AMG is cheaper, log-linear between the bracketing rows
awk 'NR > 1 && pd > 0 && $3 - $2 <= 0 { r = log($1 / pn) * pd / (pd - ($3 - $2));
       printf "crossover: N = %.0f (AMG cheaper from there on)\n", pn * exp(r); found = 1; exit }
     { pn = $1; pd = $3 - $2 }
     END { if (!found) print "crossover: none in the measured range (CHOLMOD cheaper throughout)" }' "$T/table"
