#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# reproduction_check.sh BUILD_DIR - the reproduction study's study.tex (make study) from a
# small made-up study.csv: `vv adopt` adds the adoption rule's verdicts (adoption.csv) and
# `report-values --reproduction` typesets the table and conclusions from it, with the
# amplitude and settling experiments beside it:
#   - a failed variant is marked in the table, the budget column is the rule's verdict
#   - the conclusions cite the rows' numbers to three digits, n/a and "not run" where a
#     row is missing, and the drop's virial against the film's stress in percent
#   - (8) lists the strain rates that gave a sigma; (9) reads settling.csv's rows, whose
#     last column holds the rest of the row
#   - without the experiments' tables, no (8) and (9); a missing adoption.csv, or a
#     study.csv without the rule's columns, is an error
# Prints "ok - ..." / "not ok - ..." per check; exits 1 if any failed.
. "$(dirname "$0")/check_lib.sh"
B=${1:?usage: reproduction_check.sh BUILD_DIR}
for t in vv report-values; do
	[ -x "$B/$t" ] || { no "$B/$t is not built"; exit 1; }
done
check() { # check DESCRIPTION COMMAND...
	d=$1
	shift
	if "$@"; then ok "$d"; else no "$d"; fi
}
S=$tmp/study
mkdir -p "$S/amplitude" "$S/settling"
{
	"$B/vv" variant --header
	echo 'default,"",0.065,0.1,0.21,0.12,0.9,9.91,7.88,0.71,0.70,41'
	echo 'full_implicit,"integrator=full_implicit",0.0655,0.1002,0.189,0.1085,0.913,0,0,0.768,0.769,155'
	echo 'dt_x4,"dt=0.004 film failed; drop failed;",nan,nan,nan,nan,nan,nan,nan,nan,nan,3'
} > "$S/study.csv"
printf 'strain_rate,sigma,period,gamma,wall_s\n0.25,0.10712,1.37123,0.08,512\n1.0,,,,501\n' > "$S/amplitude/amplitude.csv"
printf 'window_end,measure,sigma,intercept,R,P_in_R...\n2,Eq6,0.0812,0.4123,0.100:0.1234,0.200:0.1512,0.300:0.1623\n2,virial,0.1012,0.0123,0.100:0.1023,0.200:0.1045,0.300:0.1061\n' \
	> "$S/settling/settling.csv"
"$B/vv" adopt "$S/study.csv" "$S/adoption.csv" 2> "$tmp/adopt.err"
check "vv adopt writes adoption.csv" test $? -eq 0 -a -s "$S/adoption.csv"
check "adoption.csv: full_implicit passes the budget and clustering, a candidate" \
	grep -qx 'full_implicit,integrator=full_implicit,.*,runs,yes,yes,yes,8.*' "$S/adoption.csv"
check "adoption.csv: the failed variant fails" grep -q '^dt_x4,.*,fails,no,no,no,nan$' "$S/adoption.csv"
"$B/report-values" --reproduction "$S/adoption.csv" > "$S/study.tex" 2> "$tmp/tex.err"
check "report-values --reproduction typesets it" test $? -eq 0 -a -s "$S/study.tex"
tex=$(cat "$S/study.tex")
has() { # has STRING...: each is in $tex
	for s; do case $tex in *"$s"*) ;; *) echo "# missing: $s"; return 1 ;; esac; done
}
lacks() { case $tex in *"$1"*) echo "# present: $1"; return 1 ;; *) return 0 ;; esac; }
check "table: a row per variant, underscores escaped, the budget verdict" \
	has 'full\_implicit & 0.0655 & 0.1002 & 0.189 & 0.1085 & 0.913 & yes & 0.768/0.769 & 0/0 \\'
check "table: a failed variant is marked" has 'dt\_x4 (run failed) & nan'
check "conclusions: numbers of the default row to three digits" has 'surface energy of 0.065 but a surface stress of 0.1 per'
check "conclusions: the virial against the film stress in percent" has 'film stress to within 20\%.'
check "conclusions: n/a and not run for rows not in the table" has 'falls to n/a and n/a at' 'wider $r_{es} = 0.045$ not run'
check "conclusions: a failed row fails" has 'at $\Delta t = 0.004$ it fails'
check "(8): the strain rates with a sigma" has '(8) Amplitude (hypothesis 6): the oscillation gives sigma 0.107 at strain rate 0.25 (period 1.37), one realisation each'
check "(9): a window's two measures from settling.csv's long rows" \
	has '$[1, 2]$: 0.0812, intercept 0.412 (Eq.~(6)); 0.101, intercept 0.0123 (virial).'
rm -r "$S/amplitude" "$S/settling"
"$B/report-values" --reproduction "$S/adoption.csv" > "$S/study.tex"
tex=$(cat "$S/study.tex")
check "without the experiments: no (8) and (9)" lacks '\par ('
"$B/report-values" --reproduction "$tmp/none.csv" > "$tmp/none.tex" 2> "$tmp/none.err"
check "a missing adoption.csv: status 1 and its name" sh -c "test $? -eq 1 && grep -q none.csv '$tmp/none.err'"
printf 'variant,settings\ndefault,""\n' > "$tmp/bad.csv"
"$B/vv" adopt "$tmp/bad.csv" "$tmp/bad_adoption.csv" 2> "$tmp/bad.err"
check "vv adopt without the rule's columns: status 2, the column named" \
	sh -c "test $? -eq 2 && grep -q film_stress '$tmp/bad.err'"
exit $failed
