#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# make test: run.sh BUILD_DIR TEST... - the cmocka unit tests, then the fast
# command-line checks (tests/*_check.sh BUILD_DIR).
# They run TEST_JOBS at a time (default: the number of processors); each one's output
# is kept and printed whole, in the order above, so that the log reads as if run one by
# one. Prints a closing line "N passed, N failed" and exits non-zero on any failure.
# One thread per test: the loops are small and OpenMP barriers on a shared
# 2-core machine cost more than they gain (cli_check.sh sets its own counts).
export OMP_NUM_THREADS=1
B=$1
shift
jobs=${TEST_JOBS:-$(nproc 2> /dev/null || echo 1)}
case "$jobs" in '' | *[!0-9]* | 0) echo "run.sh: TEST_JOBS must be a positive integer, not '$jobs'" >&2; exit 2 ;; esac
logs=$(mktemp -d) || exit 1
trap 'rm -rf "$logs"' EXIT INT TERM
# one line per test: its number, then the command (a binary, or sh and a check)
n=0
list=$logs/list
: > "$list"
for t in "$@"; do
  n=$((n + 1)); echo "$n $t" >> "$list"
done
for c in tests/*_check.sh; do
  [ -f "$c" ] || continue
  n=$((n + 1)); echo "$n sh $c $B" >> "$list"
done
# each test writes N.log and N.rc; the longest (report_check, test_precond) are not
# special-cased: with two at a time the list's order already spreads them
xargs -P "$jobs" -L 1 sh -c 'i=$1; shift; "$@" > "$0/$i.log" 2>&1; echo $? > "$0/$i.rc"' "$logs" < "$list"
pass=0; fail=0
while read -r i cmd; do
  cat "$logs/$i.log"
  if [ "$(cat "$logs/$i.rc" 2> /dev/null)" = 0 ]; then pass=$((pass + 1)); else fail=$((fail + 1)); echo "FAILED: ${cmd#sh }"; fi
done < "$list"
echo "$pass passed, $fail failed"
[ "$fail" -eq 0 ]
