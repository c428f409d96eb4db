#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# build.sh BUILD_DIR OUT_DIR - OUT_DIR/report.pdf from report/report.tex.
# Runs pdflatex twice (the second pass settles the long tables) in OUT_DIR/report/ on
# the values BUILD_DIR/report-values wrote (OUT_DIR/report/values.tex) and the figures
# figures/figures.sh left in OUT_DIR/figures/: make report runs both first, report-values
# once for the figures and the report. SOURCE_DATE_EPOCH and the
# settings in report.tex keep dates out of the PDF. If the optional study.tex breaks
# the build, it is built again without it and says so in red.
B=${1:-build}
O=${2:-${REPORT_OUT:-out}}
R=$O/report
src=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$R" || exit 1
if [ ! -f "$R/values.tex" ]; then
	echo "report: no $R/values.tex: run $B/report-values --out $O first (make report does)" >&2
	exit 1
fi
if ! command -v pdflatex > /dev/null; then
	echo "report: pdflatex is not installed (make deps)" >&2
	exit 1
fi
cp "$src/report.tex" "$R/report.tex" || exit 1
# a fresh start: aux files of an earlier (maybe broken) build can break this one
rm -f "$R/report.aux" "$R/report.out" "$R/report.pdf" "$O/report.pdf"
export SOURCE_DATE_EPOCH=0 FORCE_SOURCE_DATE=1

latex() { # latex [TeX code before the document]: two passes, quiet
	rm -f "$R/report.aux" "$R/report.out"
	for _ in 1 2; do
		(cd "$R" && pdflatex -interaction=nonstopmode -halt-on-error -jobname=report \
			"$1\\input{report.tex}" > pdflatex.txt 2>&1) || return 1
	done
}

if latex ""; then
	:
elif [ -f "$R/study.tex" ] && latex '\def\StudyBroken{1}'; then
	echo "report: study.tex did not compile; the report says so in its place" >&2
else
	echo "report: pdflatex failed; the end of $R/report.log:" >&2
	tail -n 25 "$R/report.log" >&2
	exit 1
fi
cp "$R/report.pdf" "$O/report.pdf" || exit 1
pages=$(sed -n 's/^Output written on .*(\([0-9]*\) page.*/\1/p' "$R/report.log")
echo "report: $O/report.pdf ($pages pages)"
