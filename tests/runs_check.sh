#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# runs_check.sh BUILD_DIR - solver runs under make:
#   - RUN='launcher' is put before every solver run of verify (the targets that
#     `vv plan` writes) and of the study (verify/study/*.sh through the Makefile);
#     a launcher script here records its calls
#   - a run killed midway leaves no series.csv, final.vtk or run.json (the make
#     target), so the next make redoes it; a complete run is not redone
# Prints "ok - ..." / "not ok - ..." per check; exits 1 if any failed. About 3 s.
if [ $# -ne 1 ]; then
	echo "usage: $0 BUILD_DIR" >&2
	exit 2
fi
B=$1
src=$(cd "$(dirname "$0")/.." && pwd)
cd "$src" || exit 1
for t in mpf vv; do
	[ -x "$B/$t" ] || { echo "not ok - $B/$t is not built"; exit 1; }
done
tmp=$(mktemp -d) || exit 1
trap 'rm -rf "$tmp"' EXIT
trap 'exit 1' HUP INT TERM
failed=0
ok() { echo "ok - $1"; }
no() {
	echo "not ok - $1"
	failed=1
}
unset MAKEFLAGS MAKELEVEL MFLAGS   # a calling make's settings are not this check's

# the launcher: records each call in calls.log, then runs the command
#   pass   as it is
#   short  with t_end = 0.01 (a study run in a few steps)
#   kill   with t_end = 10, killed (SIGTERM) once its series has three rows
cat > "$tmp/launch.sh" << EOF
#!/bin/sh
mode=\$1
shift
echo "\$mode \$*" >> "$tmp/calls.log"
case \$mode in
pass) exec "\$@" ;;
short) exec "\$@" --set t_end=0.01 ;;
kill)
	"\$@" --set t_end=10 &
	pid=\$!
	for i in \$(seq 1 400); do
		n=\$(cat "$tmp"/runs/tiny/s1/series.csv.tmp* 2> /dev/null | wc -l)
		[ "\$n" -ge 3 ] && break
		sleep 0.02
	done
	kill -TERM \$pid
	wait \$pid
	exit \$? ;;
esac
EOF
calls() { # calls PATTERN: how many recorded calls match
	c=$(grep -c -e "$1" "$tmp/calls.log" 2> /dev/null)
	echo "${c:-0}"
}

# --- verify: a one-run case, planned as make verify plans it -----------------
cat > "$tmp/tiny.ini" << EOF
include = $src/reference/table1.ini
name = tiny
fluid_disk = 0 0 0.2
strain_rate = 1
t_end = 0.005
output_every = 0.001
[verify]
method = oscillation
data_name = tiny
checks = kernel
realisations = 1
fit_t0 = 0
fit_t1 = 0.005
EOF
"$B/vv" plan "$tmp/tiny.ini" --runs "$tmp/runs" --stamps "$tmp/stamps" > "$tmp/runs.mk" || no "vv plan failed"
target=$tmp/runs/tiny/s1/run.json
d=$tmp/runs/tiny/s1
grep -q 'OMP_NUM_THREADS=1 $(RUN) $(B)/mpf' "$tmp/runs.mk" && ok "vv plan puts \$(RUN) before each solver run" \
	|| no "vv plan: no \$(RUN) before the solver run"
mkrun() { make -f "$tmp/runs.mk" --no-print-directory B="$B" O="$tmp" "$@" "$target"; }

# 1. killed midway: nothing that make or the judge would take as complete
mkrun RUN="sh $tmp/launch.sh kill" > "$tmp/kill.log" 2>&1
rc=$?
[ "$(calls "^kill .*$B/mpf $tmp/tiny.ini --out $d ")" -eq 1 ] && ok "RUN: the launcher ran the solver (once)" \
	|| no "RUN: the launcher was not called as expected: $(cat "$tmp/calls.log" 2> /dev/null)"
[ "$rc" -ne 0 ] && ok "make reports the killed run as failed (status $rc)" || no "make took the killed run for done"
ls "$d"/series.csv.tmp* > /dev/null 2>&1 && ok "the killed run was stopped while writing its series" \
	|| no "the killed run left no temporary series (killed too late?): $(ls "$d" 2> /dev/null | tr '\n' ' ')"
for f in run.json series.csv final.vtk; do
	[ ! -e "$d/$f" ] && ok "the killed run left no $f" || no "the killed run left $f"
done
mkrun -q RUN="sh $tmp/launch.sh pass"
[ $? -eq 1 ] && ok "make -q: the killed run's target is out of date" || no "make -q takes the killed run as up to date"

# 2. make again: the run is redone, completely
mkrun RUN="sh $tmp/launch.sh pass" > "$tmp/redo.log" 2>&1
rc=$?
[ "$rc" -eq 0 ] && [ "$(calls "^pass ")" -eq 1 ] && ok "make again redoes the run (through the launcher)" \
	|| no "the run was not redone: status $rc, $(tail -n 3 "$tmp/redo.log" | tr '\n' ' ')"
grep -q '"status": "ok"' "$target" 2> /dev/null && ok "the redone run.json says ok" || no "no complete run.json"
grep -q '^verify: 1 solver runs to do' "$tmp/redo.log" && grep -q '^verify: 1 of 1 runs done, 100% of the particle-steps, [0-9]* s spent, about 0 s left (tiny/s1)' "$tmp/redo.log" \
	&& ok "progress: the pending runs, then a line per finished run" \
	|| no "progress lines missing: $(grep '^verify:' "$tmp/redo.log" | tr '\n' ';')"
# progress counts only the runs of the goals' cases (make verify-a), all for make verify;
# the costs are the plan's CSV (vv plan --costs), read by vv progress
printf 'run,target,stamp,particle_steps\na/s1,%s/p/runs/a/s1/run.json,%s/st1,100\nb/s1,%s/p/runs/b/s1/run.json,%s/st2,300\n' \
	"$tmp" "$tmp" "$tmp" "$tmp" > "$tmp/two.csv"
one=$("$B/vv" progress start "$tmp/two.csv" "$tmp/pst" verify-a 2>&1)
all=$("$B/vv" progress start "$tmp/two.csv" "$tmp/pst" verify 2>&1)
[ "$one" = "verify: 1 solver runs to do, 100 particle-steps" ] && [ "$all" = "verify: 2 solver runs to do, 400 particle-steps" ] \
	&& ok "progress: make verify-<case> counts that case's runs only" || no "progress counts: '$one' / '$all'"
"$B/vv" progress done "$tmp/two.csv" "$tmp/pst" b/s1 > /dev/null
two=$("$B/vv" progress done "$tmp/two.csv" "$tmp/pst" a/s1)
case "$two" in
"verify: 2 of 2 runs done, 100% of the particle-steps, "*" s spent, about 0 s left (a/s1)") ok "progress: the last run leaves 0 s" ;;
*) no "progress after the last run: '$two'" ;;
esac
# a run the plan does not list is said on stderr, and fails no make target
if "$B/vv" progress done "$tmp/two.csv" "$tmp/pst" c/s1 > "$tmp/pc.out" 2> "$tmp/pc.err" && grep -q "no run c/s1" "$tmp/pc.err"; then
	ok "progress: an unknown run is a note, status 0"
else
	no "progress, unknown run: $(cat "$tmp/pc.err")"
fi
last=$(tail -n 1 "$d/series.csv" 2> /dev/null | cut -d, -f1)
[ "$last" = "0.005" ] && ok "the redone series.csv ends at t_end (t = $last)" || no "series.csv ends at t = '$last'"
[ -s "$d/final.vtk" ] && ok "final.vtk is written" || no "no final.vtk"
ls "$d"/*.tmp* > /dev/null 2>&1 && no "temporary files remain: $(ls "$d")" || ok "no temporary files remain"
mkrun RUN="sh $tmp/launch.sh pass" > /dev/null 2>&1
[ "$(calls "^pass ")" -eq 1 ] && ok "a complete run is not redone" || no "a complete run was redone"

# --- study: the Makefile passes RUN to every solver run of a variant -----------
make --no-print-directory B="$B" O="$tmp/o" RUN="sh $tmp/launch.sh short" "$tmp/o/study/default/row.csv" \
	> "$tmp/study.log" 2>&1
n=$(calls "^short .*$B/mpf verify/study/")
[ "$n" -eq 2 ] && ok "make study: RUN is put before the film and the drop run ($n calls)" \
	|| no "make study: $n launcher calls, $(tail -n 3 "$tmp/study.log" | tr '\n' ' ')"
[ -s "$tmp/o/study/default/row.csv" ] && ok "make study: the variant's row is written" || no "no study row"
# the amplitude runs: the script's own solver calls
RUN="sh $tmp/launch.sh short" sh verify/study/amplitude.sh "$B" "$tmp/amp" > "$tmp/amp.log" 2>&1
n=$(calls "^short .*$B/mpf .*amplitude_")
[ "$n" -eq 3 ] && ok "amplitude.sh: RUN is put before its 3 solver runs" || no "amplitude.sh: $n launcher calls"

[ "$failed" -eq 0 ] || sed 's/^/# /' "$tmp/calls.log" "$tmp/kill.log" 2> /dev/null | tail -n 20
exit $failed
