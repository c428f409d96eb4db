# SPDX-License-Identifier: GPL-3.0-or-later
# Shared by verify/bench.sh and verify/bench_scale.sh (sourced, POSIX sh).
# median: the median of the numbers on standard input, one a line (vv stats median).
median() { "$B/vv" stats median; }
# field FILE KEY [OBJECT]: the number of "KEY" in mpf's run.json FILE, or of "KEY"
# inside the object "OBJECT" (ms_per_step, time_share), as the file writes it: read by
# $B/vv field through the data layer (when it is absent: nothing, and a note on stderr).
field() {
  "$B/vv" field "$1" "${3:+$3.}$2"
}
