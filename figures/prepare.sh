#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# prepare.sh BUILD_DIR OUT_DIR - what the report is typeset from, in order: the methods
# study's analysis where the study has run (vv study OUT_DIR/study: analysis.json; its
# failure is left for the report to state), the report's values and figure data
# (report-values: values.tex, figures/data/, select.csv), then the figures
# (figures/figures.sh). make figures, make report and make verify run it; so do the
# report's tests, so that they build the report as make does.
B=${1:-build}
O=${2:-out}
here=$(dirname "$0")
if [ -f "$O/study/methods.csv" ]; then
	"$B/vv" study "$O/study" || echo "prepare.sh: vv study failed; the report says what is missing" >&2
fi
"$B/report-values" --out "$O" && sh "$here/figures.sh" "$B" "$O"
