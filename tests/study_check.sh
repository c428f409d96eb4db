#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# study_check.sh BUILD_DIR - the report's study sections ("Where methods fail", "Speed
# against accuracy"; report/study.c) built in a temporary folder:
#   - no out/study/methods.csv: both sections say "Not yet run" with `make study`, and
#     no figure of theirs is made
#   - the SYNTHETIC fixture (tests/study_fixture.sh): both sections and their seven
#     figures are there, with the warning that the data are synthetic; numbers the
#     fixture implies appear in values.tex (the pairwise model's intercept, the largest
#     passed dt, the capillary limit, the Richardson order 1.5 the fixture was built with)
#   - a methods.csv with a malformed row: the report still builds and names the line
# Prints "ok - ..." / "not ok - ..." per check; exits 1 if any failed. KEEP=1 keeps it.
if [ $# -ne 1 ]; then
	echo "usage: $0 BUILD_DIR" >&2
	exit 2
fi
B=$1
src=$(cd "$(dirname "$0")/.." && pwd)
for t in report-values render vv; do
	[ -x "$B/$t" ] || { echo "not ok - $B/$t is not built"; exit 1; }
done
B=$(cd "$B" && pwd)
tmp=$(mktemp -d 2> /dev/null) || { tmp=${TMPDIR:-/tmp}/study_check.$$; mkdir "$tmp" || exit 1; }
if [ -n "$KEEP" ]; then echo "# keeping $tmp"; else trap 'rm -rf "$tmp"' EXIT; fi
trap 'exit 1' HUP INT TERM
failed=0
check() { # check DESCRIPTION COMMAND...
	d=$1
	shift
	if "$@"; then echo "ok - $d"; else echo "not ok - $d"; failed=1; fi
}
# shellcheck disable=SC2317  # called through check
has() { # has TEXT STRING...
	text=$1
	shift
	for s; do case $text in *"$s"*) ;; *) echo "# missing: $s"; return 1 ;; esac; done
}
# shellcheck disable=SC2317
lacks() { ! has "$1" "$2" > /dev/null; }
build() { # build OUT: the study's analysis, values, figures and report, as make report does
	{ sh "$src/figures/prepare.sh" "$B" "$1" && sh "$src/report/build.sh" "$B" "$1"; } > "$1.log" 2>&1
}
# section TEXT TITLE NEXT: the text of the report from TITLE up to NEXT
section() {
	printf '%s' "$1" | sed -n "s/.*$2\(.*\)$3.*/\1/p"
}
text_of() { pdftotext -layout "$1/report.pdf" - 2> /dev/null | tr -s ' \n' ' '; }
cd "$src" || exit 1

# --- 1. not yet run ----------------------------------------------------------------
N=$tmp/none
mkdir -p "$N"
build "$N"
check "no study data: the report builds" test $? -eq 0 -a -s "$N/report.pdf"
all=$(text_of "$N")
fail=$(section "$all" "Where methods fail" "Speed against accuracy")
speed=$(section "$all" "Speed against accuracy" "Runs Wall time")
check "no study data: 'Where methods fail' says not yet run, make study" has "$fail" "Not yet run" "make study"
check "no study data: 'Speed against accuracy' says not yet run, make study" has "$speed" "Not yet run" "make study"
check "no study data: no study figure is made" sh -c "! ls '$N'/figures/fail_* '$N'/figures/speed_* 2> /dev/null | grep -q ."
check "no study data: no synthetic warning" lacks "$all" "SYNTHETIC"

# --- 2. the synthetic fixture --------------------------------------------------------
F=$tmp/fixture
sh "$src/tests/study_fixture.sh" "$F/study" || exit 1
build "$F"
check "fixture: the report builds" test $? -eq 0 -a -s "$F/report.pdf"
all=$(text_of "$F")
fail=$(section "$all" "Where methods fail" "Speed against accuracy")
speed=$(section "$all" "Speed against accuracy" "Runs Wall time")
check "fixture: the failure section has its four parts" has "$fail" "Bulk pressure and shrinkage" "Momentum" \
	"Time step" "Kernel radius"
check "fixture: the speed section has its two parts" has "$speed" "Resolution" "Cost against error"
check "fixture: neither section says not yet run" lacks "$fail$speed" "Not yet run"
check "fixture: both sections warn that the data are synthetic" \
	test "$(printf '%s' "$all" | grep -o 'SYNTHETIC TEST DATA, not results' | wc -l)" -eq 2
v=$F/report/values.tex
# the fixture's pairwise drops lie on P = 0.088/R + 0.35 (tests/study_fixture.sh)
check "fixture: the pairwise intercept 0.35 and its distance from zero" grep -q \
	'pairwise.*model.s slope is \$0.088\$.*intercept \$0.35\$ \$\\pm\$ \$0.027\$~N/m, \$13\$ standard errors from zero' "$v"
check "fixture: the largest passed dt and the first failure of the symplectic many-body run" grep -q \
	'^\\newcommand\\DtRows{many-body & symplectic & \$0.002\$ & \$0.004\$ (energy)' "$v"
# sqrt(1 * 0.01^3 / (2 pi 0.1)) = 0.00126 s
check "fixture: the capillary limit from rho, l0 and the target" grep -qF '\newcommand\DtCap{$0.00126$}' "$v"
check "fixture: Richardson's order is the fixture's 1.5" grep -q 'OrderRows{film & .* & \$1.5\$ & \$0.1\$ \\\\' "$v"
check "fixture: the kernel conclusion says r_es <= r_e (the paper: r_es > r_e) failed, and how" has "$fail" "1 of 2 runs failed (clustering"
check "fixture: the cheapest run within 5 % per scene" has "$speed" "cheapest within 5 %" "drop_osc" "drop_rest"
# the accuracy axis is the theory reference's error (err_theory), csf (none) left out: a
# film point whose film-relative error (column 4) is 0 sits at its positive theory error
sa=$F/figures/data/speed_accuracy.dat
check "fixture: the accuracy axis is the error against the theory reference" grep -q 'sigma/sigma_th - 1' "$sa"
check "fixture: a film point sits at its err_theory, with err_ref 0 beside it" \
	awk '$3 == "film" && $4 == 0 && $2 > 0.05 { ok = 1 } END { exit !ok }' "$sa"
check "fixture: csf, without a theory reference, has no point" sh -c "! grep -q 'csf' '$F/figures/data/speed_accuracy.gp'"
nfig=0
for f in fail_bulk fail_area fail_momentum fail_dt fail_kernel speed_resolution speed_accuracy; do
	if [ -s "$F/figures/$f.pdf" ] && [ -s "$F/figures/$f.png" ]; then nfig=$((nfig + 1)); else echo "# missing $f"; fi
done
check "fixture: the seven study figures are made as PDF and PNG ($nfig)" test "$nfig" -eq 7
# (a cause "nan" is written NaN: the state's NaN, not a missing number)
check "fixture: no nan or inf reaches values.tex" sh -c "! grep -qwE 'nan|-nan|inf|-inf' '$v'"

# --- 3. a malformed methods.csv --------------------------------------------------------
X=$tmp/bad
mkdir -p "$X/study"
printf 'experiment,model\nbulk,manybody,extra\n' > "$X/study/methods.csv"
{ analyse "$X"; "$B/report-values" --out "$X" && sh "$src/report/build.sh" "$B" "$X"; } > "$X.log" 2>&1
check "malformed methods.csv: the report still builds" test $? -eq 0 -a -s "$X/report.pdf"
check "malformed methods.csv: the sections name the line" has "$(text_of "$X")" "methods.csv:2: more cells"

if [ "$failed" -ne 0 ]; then
	for l in "$N.log" "$F.log" "$X.log"; do [ -f "$l" ] && tail -n 5 "$l" | sed "s|^|# $(basename "$l"): |"; done
	exit 1
fi
exit 0
