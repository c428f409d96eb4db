#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# Does the settling protocol of the static benchmarks change the
# equilibrium it reaches? One R = 0.2 drop of the capillary-pressure benchmark runs
# without the protocol (lambda = 100 throughout) to t = 8, and its mechanical interior
# pressure over [7, 8] is compared with the protocol's runs (the verify runs
# out/runs/capillary_pressure/R0.2_s*, averaged over the last 1.0 of t = 2.5), with
# the equilibrium rule of verify/vv.h applied to each.
# Usage: protocol.sh BUILD RUNS OUT   (make study-protocol)
set -e
B=$1 RUNS=$2 OUT=$3
mkdir -p "$OUT"
[ -f "$OUT/long/run.json" ] || ${RUN:-} "$B/mpf" verify/capillary_pressure.ini --out "$OUT/long" --quiet \
  --set fluid_disk=0,0,0.2 --set settle_until=0 --set t_end=8 --set perturb=1e-9 --set seed=1
# per run the mean of pm_int over its last 1.0, its standard error (10 blocks) and drift,
# and the comparison: `vv protocol` (verify/vv_settling.c)
"$B/vv" protocol "$OUT" "$OUT/long" "$RUNS"/capillary_pressure/R0.2_s*
