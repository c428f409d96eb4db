#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# The reproduction study. Each variant (a reading or [choice] of docs/model.md, or
# a hypothesis) runs two cheap geometries that separate the candidate measures of sigma:
#   film.ini  a flat periodic film, (10) faces, 5 time units: surface energy
#             (E_s + E_P) / (2 L_x) and surface stress (int p_yy - p_xx dA) / (2 L_x)
#             from the virial, each averaged over the last 1.0 (hypotheses 1, 7)
#   drop.ini  the capillary-pressure benchmark's R = 0.1 drop at rest, 4 time units:
#             P_in R with P_in the interior mean of the Eq. (6) pressure (the paper's
#             measure) and of the mechanical (virial) pressure, over the last 1.0
#             (hypotheses 1, 4), and the near-surface mean of Eq. (6) (hypothesis 4)
# (L_x and the drop's R = sqrt(N l0^2 / pi) from each run's own case.txt)
# and records the budget and clustering measures of docs/model.md's adoption rule: the largest
# rise of E_mech + dissipated above its start, over the initial mechanical energy, and the
# smallest pair distance over the run, in l0. The row is `vv variant`, the rule's verdicts
# `vv adopt` (verify/vv_adopt.c); the table and conclusions, OUT/study.tex, are typeset by
# `report-values --reproduction` (report/reproduction.c) from OUT/adoption.csv.
# Usage:
#   study.sh variant NAME "key=value ..." BUILD OUT    one variant, into OUT/NAME/row.csv
#   study.sh table BUILD OUT                           OUT/study.csv, adoption.csv and study.tex
# RUN (environment, e.g. "srun -n1"): a launcher put before each solver run.
set -e
here=$(dirname "$0")

case "$1" in
variant)
  name=$2; sets=$3; B=$4; out=$5/$name
  mkdir -p "$out"
  args=""
  for kv in $sets; do args="$args --set $kv"; done
  OMP_NUM_THREADS=1 $RUN "$B/mpf" "$here/film.ini" --out "$out/film" --quiet --set t_end=5 $args || true
  OMP_NUM_THREADS=1 $RUN "$B/mpf" "$here/drop.ini" --out "$out/drop" --quiet $args || true
  "$B/vv" variant "$out" "$name" "$sets" > "$out/row.csv.tmp"
  mv "$out/row.csv.tmp" "$out/row.csv"   # the make target appears complete or not at all
  ;;
table)
  B=$2; out=$3
  { "$B/vv" variant --header; cat "$out"/*/row.csv 2>/dev/null; } > "$out/study.csv"
  "$B/vv" adopt "$out/study.csv" "$out/adoption.csv"
  "$B/report-values" --reproduction "$out/adoption.csv" > "$out/study.tex"
  ;;
*) echo "usage: study.sh variant NAME SETS BUILD OUT | study.sh table BUILD OUT" >&2; exit 2 ;;
esac
