#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# figures.sh BUILD_DIR OUT_DIR - every figure of the report, from data files only.
#   BUILD_DIR/report-values  (run before, once: make figures and make report do) extracts
#                            what the plots need from OUT_DIR/results.json and OUT_DIR/runs/
#                            into OUT_DIR/figures/data/, and picks the runs and snapshots
#                            (select.csv, key,value rows)
#   BUILD_DIR/render         particle pictures (PNG) of the VTK snapshots, framed with
#                            axes, labels, colour bar and title by gnuplot (frame.gp)
#   gnuplot figures/*.gp     plots, each as PNG and PDF
# Writes OUT_DIR/figures/*.png, *.pdf and figures.tex (which panels exist, and a note
# for each figure that could not be made, shown in the report in its place). Missing
# data never stops it: it says what it skipped and exits 0; a broken tool or script
# is reported on stderr (and in the note) and also exits 0, so the report still builds.
# Paths must not contain blanks (the snapshot lists are word-split).
B=${1:-build}
O=${2:-${REPORT_OUT:-out}}
F=$O/figures
D=$F/data
here=$(dirname "$0")
mkdir -p "$D" || exit 1
# a figure that cannot be made now must not survive from an earlier run (report-values
# has cleared and rewritten the data)
rm -f "$F"/*.png "$F"/*.pdf
log=$F/figures.log
: > "$log"
tex=$F/figures.tex
echo "% written by figures/figures.sh: panels and notes of the figures" > "$tex"
made=0
skipped=0

note() { # note NAME TEXT: the figure NAME is not there, and why (LaTeX specials escaped)
	echo "figures: $1 skipped: $2" >&2
	printf '\\FigNote{%s}{%s}\n' "$1" "$(printf '%s' "$2" | sed 's/[\\{}^~]/?/g; s/[_&%#$]/\\&/g')" >> "$tex"
	skipped=$((skipped + 1))
}

# what report-values picked: the value of a key of select.csv, "" when it is missing
sel() {
	sed -n "s/^$1,//p" "$D/select.csv" 2> /dev/null
}
[ -f "$D/select.csv" ] || echo "figures: no $D/select.csv: run $B/report-values --out $O first (make figures does)" >&2
drop_dir=$(sel drop_dir) press_dir=$(sel press_dir) rise_dir=$(sel rise_dir)
fig1_scale=$(sel fig1_scale) fig1_view=$(sel fig1_view) fig1_radius=$(sel fig1_radius)
fig2_snaps=$(sel fig2_snaps) fig2_view=$(sel fig2_view) fig2_period=$(sel fig2_period)
fig2_period_source=$(sel fig2_period_source) fig7_snaps=$(sel fig7_snaps)

# --- particle pictures --------------------------------------------------------
render() { # render NAME IN.vtk [--title TEXT] [options]: OUT/figures/NAME.png
	# build/render draws the particles (DATA/NAME.pic.png) and says where they are
	# (DATA/NAME.frame.gp); gnuplot's frame.gp draws the axes and labels around them
	r_name=$1
	r_in=$2
	shift 2
	r_title=
	if [ "$1" = --title ]; then
		r_title=$(printf '%s' "$2" | sed "s/'/''/g")
		shift 2
	fi
	if [ ! -x "$B/render" ]; then
		note "$r_name" "the renderer $B/render is missing"
		return 1
	fi
	if ! command -v gnuplot > /dev/null; then
		note "$r_name" "gnuplot is not installed"
		return 1
	fi
	if ! "$B/render" "$r_in" "$D/$r_name.pic.png" --frame "$D/$r_name.frame.gp" "$@" 2>> "$log"; then
		note "$r_name" "render failed on $(basename "$r_in"), see figures.log"
		return 1
	fi
	if gnuplot -e "frame='$D/$r_name.frame.gp'; out='$F/$r_name'; title='$r_title'" \
		"$here/frame.gp" >> "$log" 2>&1; then
		made=$((made + 1))
	else
		rm -f "$F/$r_name.png"
		note "$r_name" "gnuplot failed on figures/frame.gp for $(basename "$r_in"), see figures.log"
		return 1
	fi
}

# panels NAME MACRO WIDTH PER_ROW SIZE "OPTIONS" FILES...: render each file to
# NAME_k.png and write \newcommand\MACRO{...} laying them out in rows of PER_ROW
# (a LaTeX grid, no montage tool).
panels() {
	name=$1
	macro=$2
	width=$3
	per=$4
	size=$5
	opts=$6
	shift 6
	k=0
	body=
	for snap; do
		k=$((k + 1))
		# shellcheck disable=SC2086  # opts is a list of words
		if render "${name}_$k" "$snap" --size "$size" $opts; then
			sep='\hfill'
			[ $(((k - 1) % per)) -eq 0 ] && sep='\par\smallskip'
			[ "$k" -eq 1 ] && sep=
			# the time, from the VTK title line, under the panel in the report's font
			# (the picture's own label is too small once the panel is shrunk)
			t=$(sed -n '2s/.*[ ]t=\([-+0-9.eE]*\).*/\1/p' "$snap" | awk '{ printf "%g", $1 }')
			body="$body$sep\\begin{minipage}[t]{$width\\linewidth}\\centering%
\\includegraphics[width=\\linewidth]{../figures/${name}_$k.png}\\\\{\\small \$t = ${t:-?}\$~s}\\end{minipage}%
"
		fi
	done
	[ -n "$body" ] && printf '\\newcommand\\%s{%%\n%s}\n' "$macro" "$body" >> "$tex"
}

# --size is the picture's width; frame.gp adds 120 pixels of axes (246 with a colour
# bar), so the framed PNGs are as wide as the renderer's own frames were (900, 500,
# 800, 560 pixels)
if [ -n "$drop_dir" ] && [ -f "$D/fig1.vtk" ] && [ -n "$fig1_scale" ]; then
	# shellcheck disable=SC2086  # fig1_view is four numbers
	render fig1_velocity "$D/fig1.vtk" --title "initial velocity u = (x, -y) x 1/s; arrows $fig1_scale m per m/s" \
		--vectors "$fig1_scale" --view $fig1_view --radius "$fig1_radius" --size 780
else
	note fig1_velocity "no droplet-oscillation initial.vtk with a velocity field in $O/runs"
fi

if [ -n "$fig2_snaps" ]; then
	# shellcheck disable=SC2086  # a list of paths without blanks
	panels fig2 FigTwoGrid 0.32 3 380 "--view $fig2_view" $fig2_snaps
	# shellcheck disable=SC2086
	n2=$(echo $fig2_snaps | wc -w)
	printf '\\newcommand\\FigTwoPeriod{%s}\\newcommand\\FigTwoN{%s}\\newcommand\\FigTwoSource{%s}\n' \
		"$fig2_period" "$n2" "$fig2_period_source" >> "$tex"
else
	note fig2 "no droplet-oscillation snapshots in $O/runs"
fi

if [ -n "$press_dir" ] && [ -f "$press_dir/final.vtk" ]; then
	render fig5_surface_energy "$press_dir/final.vtk" \
		--title "surface energy per particle e_s [J/m], $(basename "$press_dir")" --field e_s --size 554
else
	note fig5_surface_energy "no capillary-pressure final.vtk in $O/runs"
fi

if [ -n "$rise_dir" ] && [ -f "$rise_dir/initial.vtk" ]; then
	render fig6_rise_initial "$rise_dir/initial.vtk" --title "fluid (blue), walls (red)" --size 440
else
	note fig6_rise_initial "no capillary-rise initial.vtk in $O/runs"
fi

if [ -n "$fig7_snaps" ]; then
	# shellcheck disable=SC2086
	panels fig7 FigSevenGrid 0.16 6 380 "" $fig7_snaps
else
	note fig7 "no capillary-rise snapshots in $O/runs"
fi

# --- plots ------------------------------------------------------------------------
plot() { # plot NAME [gnuplot -e assignments]: figures/NAME.gp to NAME.png and NAME.pdf
	name=$1
	shift
	if ! command -v gnuplot > /dev/null; then
		note "$name" "gnuplot is not installed"
		return
	fi
	for fmt in png pdf; do
		if ! gnuplot -e "fmt='$fmt'; out='$F/$name'; data='$D'; style='$here/style.gp'; $*" \
			"$here/$name.gp" >> "$log" 2>&1; then
			rm -f "$F/$name.png" "$F/$name.pdf"
			note "$name" "gnuplot failed on figures/$name.gp, see figures.log"
			return
		fi
	done
	# cairo 1.16 stamps the PDF with the time (it ignores SOURCE_DATE_EPOCH): a fixed
	# date of the same length keeps the xref offsets right and the bytes reproducible
	LC_ALL=C sed -i 's|/CreationDate (D:[0-9]\{14\}Z)|/CreationDate (D:19700101000000Z)|' "$F/$name.pdf"
	made=$((made + 1))
}

header() { # the column names of a series.csv, comma-separated
	head -n 1 "$1" 2> /dev/null | tr -d '\r '
}

drop_csv=$drop_dir/series.csv
if [ -n "$drop_dir" ] && [ -s "$drop_csv" ]; then
	cols=$(header "$drop_csv")
	plot fig3_radius "series='$drop_csv'; cols='$cols'"
	plot energy "series='$drop_csv'; cols='$cols'"
	plot momentum "series='$drop_csv'; cols='$cols'"
else
	for n in fig3_radius energy momentum; do note $n "no droplet-oscillation series.csv in $O/runs"; done
fi

if grep -q '^npts = [1-9]' "$D/capillary_pressure.gp" 2> /dev/null; then
	plot fig4_pressure
else
	note fig4_pressure "results.json has no finite capillary_pressure p_mech or p_in against radii"
fi

if [ -s "$D/menisci_surface.dat" ]; then
	plot fig8_menisci
else
	note fig8_menisci "no capillary-rise snapshot with surface particles in $O/runs"
fi

if [ -s "$O/data/capillary_rise_history.csv" ]; then
	plot rise_history "hist='$O/data/capillary_rise_history.csv'"
else
	note rise_history "no data/capillary_rise_history.csv in $O (the judge writes it)"
fi

if [ -s "$O/data/capillary_pressure_runs.csv" ] && [ -s "$O/data/film_runs.csv" ]; then
	if [ -s "$O/study/film_states/film_states.csv" ]; then
		plot surface_density "drops='$O/data/capillary_pressure_runs.csv'; films='$O/data/film_runs.csv'; states='$O/study/film_states/film_states.csv'"
	else
		plot surface_density "drops='$O/data/capillary_pressure_runs.csv'; films='$O/data/film_runs.csv'"
	fi
else
	note surface_density "no data/capillary_pressure_runs.csv or data/film_runs.csv in $O (the judge writes them)"
fi

if [ -s "$O/data/film_film.csv" ]; then
	plot film_history "hist='$O/data/film_film.csv'"
else
	note film_history "no data/film_film.csv in $O (the judge writes it)"
fi

# the study's sections: report-values writes their data only when
# out/study/methods.csv has the rows
for n in fail_bulk fail_area fail_momentum fail_dt fail_kernel speed_resolution speed_accuracy; do
	if [ -s "$D/$n.dat" ]; then
		plot $n
	elif [ -s "$O/study/methods.csv" ]; then
		note $n "no rows for it in $O/study/methods.csv (or no series.csv in their run folders)"
	else
		note $n "not yet run: no $O/study/methods.csv (make study)"
	fi
done

# the cost per particle-step against N: make bench-scale writes it
if [ -s "$O/bench/scale.dat" ] && head -1 "$O/bench/scale.dat" | grep -q '^# N us_simplicial us_supernodal us_amg'; then
	cp "$O/bench/scale.dat" "$D/scale.dat" && plot scale
elif [ -s "$O/bench/scale.dat" ]; then
	note scale "$O/bench/scale.dat has the columns of before 2026-12-17 (one CHOLMOD column): run make bench-scale again"
else
	note scale "not yet run: no $O/bench/scale.dat (make bench-scale, about 40 minutes)"
fi

nf=0
args=
for pair in "$drop_dir:droplet oscillation" "$press_dir:capillary pressure" "$rise_dir:capillary rise"; do
	dir=${pair%%:*}
	if [ -n "$dir" ] && [ -s "$dir/series.csv" ] && header "$dir/series.csv" | grep -q '\(^\|,\)iters\(,\|$\)'; then
		nf=$((nf + 1))
		args="$args f$nf='$dir/series.csv'; t$nf='${pair#*:}, $(basename "$dir")';"
	fi
done
if [ "$nf" -gt 0 ]; then
	plot iterations "nf=$nf; $args"
else
	note iterations "no series.csv with an iters column in $O/runs"
fi

echo "figures: $made written to $F, $skipped skipped"
exit 0
