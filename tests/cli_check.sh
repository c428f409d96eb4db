#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# Command-line checks of build/mpf (and of build/vv calibrate, settling and protocol, near the end): bad case files give a clear message and a
# non-zero status (never a crash), --help works, and the same case run with 1 and
# 2 threads gives byte-identical series.csv (house rule 12).
B=${1:-build}
T=$(mktemp -d)
trap 'rm -rf "$T"' EXIT
fail=0
ok() { echo "ok - $1"; }
no() { echo "not ok - $1"; fail=1; }

"$B/mpf" --help > "$T/help" 2>&1 && grep -q "series.csv" "$T/help" && ok "--help documents the outputs" || no "--help"

expect() { # name, expected status, message fragment, case text, [extra args]
  printf '%s\n' "$4" > "$T/bad.ini"
  "$B/mpf" "$T/bad.ini" --out "$T/o" --quiet $5 > "$T/msg" 2>&1
  st=$?
  if [ "$st" -eq "$2" ] && grep -q -- "$3" "$T/msg"; then ok "$1 (status $st)"; else no "$1: status $st, message: $(cat "$T/msg")"; fi
}
TABLE="include = $(pwd)/reference/table1.ini"
expect "unknown key names file, line and key" 2 "bad.ini:2: key 'bogus'" "$TABLE
bogus = 1"
expect "bad number" 2 "key 'dt'" "$TABLE
dt = fast"
expect "negative dt" 2 "out of range" "$TABLE
dt = -0.001"
expect "missing required key" 2 "t_end" "$TABLE
fluid_disk = 0 0 0.05"
expect "csf with full_implicit refused as a bad case" 2 "surface_model csf has no energy; full_implicit needs one" "$TABLE
fluid_disk = 0 0 0.05
t_end = 0.01
surface_model = csf
csf_sigma = 0.076
integrator = full_implicit"
expect "pairwise without pair_strength refused" 2 "pairwise needs pair_strength > 0" "$TABLE
fluid_disk = 0 0 0.05
t_end = 0.01
surface_model = pairwise"
# --lattice-gamma: one number alone on stdout, the calibration of a pair model
printf '%s\nfluid_disk = 0 0 0.05\nt_end = 0.01\nsurface_model = pairwise\n' "$TABLE" > "$T/pair.ini"
g=$("$B/mpf" "$T/pair.ini" --lattice-gamma 2>"$T/msg"); st=$?
[ "$st" -eq 0 ] && echo "$g" | grep -Eq '^[0-9.]+(e-?[0-9]+)?$' && ok "--lattice-gamma prints gamma_1 = $g" || no "--lattice-gamma: $st '$g' $(cat "$T/msg")"
"$B/mpf" "$T/pair.ini" --lattice-gamma --set surface_model=manybody > "$T/msg" 2>&1; st=$?
[ "$st" -eq 2 ] && grep -q "has no lattice calibration" "$T/msg" && ok "--lattice-gamma of the many-body model refused (status 2)" || no "--lattice-gamma manybody: $st $(cat "$T/msg")"
"$B/mpf" --models | grep -q "^pairwise" && "$B/mpf" --models | grep -q "^tm" && "$B/mpf" --models | grep -q "^csf" \
  && "$B/mpf" --keys | grep -q "pair_strength" && "$B/mpf" --keys | grep -q "csf_threshold" \
  && ok "--models and --keys list the comparison models and their keys" || no "--models / --keys"
expect "bad --set" 2 "--set 'a=x'" "$TABLE
fluid_disk = 0 0 0.05
t_end = 0.01" "--set a=x"
"$B/mpf" "$T/none.ini" --out "$T/o" > "$T/msg" 2>&1; st=$?
[ "$st" -eq 2 ] && grep -q "cannot open" "$T/msg" && ok "missing file (status 2)" || no "missing file: $st $(cat "$T/msg")"
"$B/mpf" > "$T/msg" 2>&1; [ $? -eq 1 ] && ok "no arguments: usage error" || no "no arguments"

# runs that break are detected, reported with step and time (and particle), and keep their output
fails() { # name, message fragment, extra keys
  printf '%s\nfluid_disk = 0 0 0.05\nt_end = 0.2\n%s\n' "$TABLE" "$3" > "$T/blow.ini"
  rm -rf "$T/blow"
  "$B/mpf" "$T/blow.ini" --out "$T/blow" --quiet > "$T/msg" 2>&1; st=$?
  if [ "$st" -eq 3 ] && grep -q "$2" "$T/msg" && [ -s "$T/blow/final.vtk" ] && [ -s "$T/blow/series.csv" ] \
     && grep -q '"failed"' "$T/blow/run.json"; then
    ok "$1 detected: $(sed 's/.*run failed: //' "$T/msg" | cut -c1-60)..."
  else no "$1 detection: $st $(cat "$T/msg")"; fi
}
fails "particle leaving the domain" "step .*particle .* left the domain" "translate = 5 0
domain = -0.07 -0.07 0.07 0.07"
fails "non-converging solve" "step 1, t = 0.001: cg did not reach" "linear_solver = cg
preconditioner = none
max_iterations = 3
strain_rate = 1"

# vv calibrate, the methods study's calibration (verify/study/methods.sh): two film rows of
# sigma 0.0752 +- 0.0021 and 0.0851 +- 0.0019: mean 0.08015, se sqrt(sd^2 / 2) = 0.00495
row() { printf 'calibration,film,manybody,full_implicit,0.01,0.001,0.032,nan,1,%s,film_stress,%s,%s,nan,%s,%s,65,3600000,0.74,0.05,0.001,1e-13,0.01,nan,0.001,0.0001,0.002,0.0002,methods/c\n' "$@"; }
{ row 1 ok none 0.0752 0.0021; row 2 failed energy 0.0851 0.0019; } > "$T/rows.csv"
printf 'model,strength_lattice,sigma_trial,sigma_trial_err,strength,sigma,sigma_err,target,target_err\npairwise,2,0.08,0.001,2.5,0.1,0.001,0.0816,0.017\ncsf,nan,nan,nan,0.15,nan,nan,0.0816,0.017\n' > "$T/cal.csv"
[ "$("$B/vv" calibrate combine "$T/rows.csv")" = "0.08015 0.00495" ] && ok "vv calibrate combine: mean and se of the realisations" || no "vv calibrate combine: $("$B/vv" calibrate combine "$T/rows.csv" 2>&1)"
[ "$("$B/vv" calibrate strength 0.0801 0.37)" = 0.216486 ] && [ "$("$B/vv" calibrate secant 0.2165 0.0712 0.0801)" = 0.243563 ] \
  && ok "vv calibrate strength and secant" || no "vv calibrate strength, secant"
[ "$("$B/vv" calibrate cell "$T/cal.csv" strength csf)" = 0.15 ] && [ "$("$B/vv" calibrate cell "$T/cal.csv" target)" = 0.0816 ] \
  && ok "vv calibrate cell: by column and model" || no "vv calibrate cell"
[ "$("$B/vv" calibrate last "$T/rows.csv" cause)" = energy ] && [ "$("$B/vv" calibrate last "$T/rows.csv" status)" = failed ] \
  && ok "vv calibrate last: the last row's cells by name" || no "vv calibrate last"
"$B/vv" calibrate cell "$T/cal.csv" strength tm > /dev/null 2> "$T/msg"; st=$?
[ "$st" -eq 1 ] && grep -q "no row of model 'tm'" "$T/msg" && ok "vv calibrate cell: a missing model is said" || no "vv calibrate cell tm: $st"

# vv settling and vv protocol (verify/study/settling.sh, protocol.sh): their arguments
"$B/vv" protocol "$T" "$T/none" > /dev/null 2> "$T/msg"; st=$?
[ "$st" -eq 2 ] && grep -q "vv protocol OUT LONG DIR" "$T/msg" && ok "vv protocol: too few arguments" || no "vv protocol: $st"
"$B/vv" protocol "$T" "$T/none" "$T/none" > /dev/null 2> "$T/msg"; st=$?
[ "$st" -eq 2 ] && grep -q "none/series.csv" "$T/msg" && ok "vv protocol: a missing run is named" || no "vv protocol none: $st"
"$B/vv" settling "$T" "$T/none" > /dev/null && [ "$(cat "$T/settling.csv")" = "window_end,measure,sigma,intercept,R,P_in_R..." ] \
  && ok "vv settling: a folder without series.csv is left out" || no "vv settling none"

# vv stats, the benchmark scripts' statistics: medians, per-round ratios, the radius at the
# case's own l0 (0.02 here: a fixed Table 1 l0 gives half), the growth per decade and the
# crossover of a two-row table (AMG 60 -> 30 against CHOLMOD 40 -> 50: the difference +20 -> -20, log-linear, N = 10^3.5)
[ "$(printf '3\n1\n10\n2\n' | "$B/vv" stats median)" = 2.5 ] && [ "$(printf '3\n1\n2\n' | "$B/vv" stats median -)" = 2 ] \
  && ok "vv stats median: odd and even counts" || no "vv stats median"
printf '2\n9\n4\n' > "$T/a"; printf '1\n3\n1\n' > "$T/b"
[ "$("$B/vv" stats ratio "$T/a" "$T/b")" = 3 ] && ok "vv stats ratio: the median of the per-line ratios" || no "vv stats ratio"
printf '%s\nl0 = 0.02\nmass = 0.0004\nfluid_disk = 0 0 0.1\nt_end = 1\n' "$TABLE" > "$T/r.ini"
[ "$("$B/vv" stats radius "$T/r.ini" 100)" = 0.112838 ] && ok "vv stats radius: l0 sqrt(N / pi) at the case's l0" || no "vv stats radius: $("$B/vv" stats radius "$T/r.ini" 100 2>&1)"
printf '%s\ndt = 0.002\nfluid_disk = 0 0 0.1\nt_end = 1\n' "$TABLE" > "$T/dt.ini"
[ "$("$B/vv" stats t-end "$T/dt.ini" 300)" = 0.6 ] && ! "$B/vv" stats t-end "$T/dt.ini" 0 2> /dev/null \
  && ok "vv stats t-end: STEPS at the case's own dt (0.002 here)" || no "vv stats t-end: $("$B/vv" stats t-end "$T/dt.ini" 300 2>&1)"
printf '1000 40 45 60\n10000 50 nan 30\n' > "$T/tab"
"$B/vv" stats scale "$T/tab" > "$T/sc" && grep -q "simplicial 1.25, supernodal -, amg 0.50" "$T/sc" && grep -q "crossover: N = 3162 " "$T/sc" \
  && ok "vv stats scale: growth per decade and the crossover" || no "vv stats scale: $(cat "$T/sc")"

# determinism across thread counts
printf '%s\nfluid_disk = 0 0 0.1\nstrain_rate = 1\nt_end = 0.05\noutput_every = 0.005\njitter = 0.05\n' "$TABLE" > "$T/det.ini"
OMP_NUM_THREADS=1 "$B/mpf" "$T/det.ini" --out "$T/t1" --quiet && OMP_NUM_THREADS=2 "$B/mpf" "$T/det.ini" --out "$T/t2" --quiet
cmp -s "$T/t1/series.csv" "$T/t2/series.csv" && cmp -s "$T/t1/final.vtk" "$T/t2/final.vtk" \
  && ok "1 and 2 threads: identical series.csv and final.vtk" || no "thread counts differ"
exit $fail
