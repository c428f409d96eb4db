#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# make peers: peers.sh BUILD_DIR OUT_DIR - another code judged (docs/foreign.md).
#   1. PySPH's bundled oscillating drop (pysph/examples/surface_tension/oscillating_rod.py,
#      as Debian's python3-pysph installs it), scheme morris, to the t_end of
#      peers/pysph_drop.ini, output every PEERS_PFREQ steps (50), on PEERS_THREADS threads
#      (2; --openmp above one), into OUT/peers/pysph;
#   2. the suite's drop of the same size (peers/suite_drop.ini) on the same threads, after
#      it, into OUT/peers/runs/suite_drop/s1;
#   3. PySPH's output converted by peers/pysph_adapter.py into the foreign format,
#      OUT/peers/runs/pysph_drop/s1, and both drops judged by one vv peer
#      (OUT/peers/results.json);
#   4. build/report-values --out OUT: the report's section "Another code judged"
#      (OUT/report/peers.tex) and OUT/peers/peers.csv, printed at the end.
# Stops at the first failure. PEERS_PYTHON: the Python that has PySPH (/usr/bin/python3).
set -e
B=$1
O=$2
P=$O/peers
th=${PEERS_THREADS:-2}
pfreq=${PEERS_PFREQ:-50}
py=${PEERS_PYTHON:-/usr/bin/python3}
ex=$("$py" -c 'import os, pysph; print(os.path.join(os.path.dirname(pysph.__file__), "examples", "surface_tension", "oscillating_rod.py"))')
[ -f "$ex" ] || { echo "peers: no $ex (is python3-pysph installed? sh .ci/deps peers)" >&2; exit 2; }
tf=$(sed -n 's/^t_end *= *\([0-9.eE+-]*\).*/\1/p' peers/pysph_drop.ini)
omp=
[ "$th" -gt 1 ] && omp=--openmp
rm -rf "$P"
mkdir -p "$P/runs/suite_drop"
echo "peers: PySPH's $ex, scheme morris, t = 0 to $tf, $th thread(s) (about 14 min on two idle cores)"
OMP_NUM_THREADS=$th "$py" "$ex" --scheme morris --tf "$tf" --pfreq "$pfreq" $omp -d "$P/pysph" > "$P/pysph.log" 2>&1 ||
	{ tail -n 20 "$P/pysph.log" >&2; echo "peers: PySPH failed (log: $P/pysph.log)" >&2; exit 1; }
grep -E "No of particles|Total|Run took" "$P/pysph.log" | sed 's/^/peers: PySPH: /'
echo "peers: the suite's drop, peers/suite_drop.ini, $th thread(s)"
OMP_NUM_THREADS=$th "$B/mpf" peers/suite_drop.ini --out "$P/runs/suite_drop/s1" --quiet
"$py" peers/pysph_adapter.py "$P/pysph" "$P/runs/pysph_drop/s1" --threads "$th"
# one judgement of both drops: vv peer derives PySPH's series.csv and judges the suite's
# run folder (mpf's, with its case.txt) as it is; no gate: nothing is recorded for either
OMP_NUM_THREADS=1 "$B/vv" peer peers/pysph_drop.ini peers/suite_drop.ini --runs "$P/runs" --out "$P/results.json"
"$B/report-values" --out "$O" > "$P/report-values.log" 2>&1 ||
	{ cat "$P/report-values.log" >&2; exit 1; }
echo "peers: $P/peers.csv (the report's section: $O/report/peers.tex; make report for the PDF)"
grep -v '^#' "$P/peers.csv" | column -s, -t
