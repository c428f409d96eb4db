#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# report_check.sh BUILD_DIR - the figures and the report built from a small synthetic
# output folder (results.json, run folders with series.csv and VTK snapshots, all
# written here by awk) in a temporary directory:
#   - a failed gate and NOT REPRODUCED: the PDF is made, page one says so, with the
#     failure's numbers; special characters in the judge's strings do not break LaTeX;
#     the figures are made and are the same bytes when made twice; so is the PDF
#   - a passing gate: page one says REPRODUCED and PASS; an optional study.tex is included
#   - no results.json, and a malformed one: the report still builds and says so
#   - the four benchmarks (the film, the mechanical capillary measure beside
#     Eq. (6), honest error bars, the consistency gate) passing and failing: page one
#     gives the consistency verdict, the four sigmas with their standard errors, and
#     per benchmark what matches the paper; missing keys print as n/a; the error bars
#     against the scatter between sets of realisations (study/error_bars/coverage.csv),
#     and "not yet run" without it
# Prints "ok - ..." / "not ok - ..." per check; exits 1 if any failed. About 30 s.
# KEEP=1 keeps the folder; REPORT_CHECK_DIR=DIR uses (and keeps) a fixed one.
if [ $# -ne 1 ]; then
	echo "usage: $0 BUILD_DIR" >&2
	exit 2
fi
B=$1
src=$(cd "$(dirname "$0")/.." && pwd)
# REPORT_CHECK_DIR=DIR works in DIR (emptied first) and keeps it: the same paths in
# every run, so that two builds' outputs can be compared byte for byte
if [ -n "$REPORT_CHECK_DIR" ]; then
	tmp=$REPORT_CHECK_DIR
	rm -rf "$tmp" && mkdir -p "$tmp" || exit 1
	KEEP=1
else
	tmp=$(mktemp -d 2> /dev/null) || {
		tmp=${TMPDIR:-/tmp}/report_check.$$
		mkdir "$tmp" || exit 1
	}
fi
# KEEP=1 keeps the temporary folder for a look
if [ -n "$KEEP" ]; then echo "# keeping $tmp"; else trap 'rm -rf "$tmp"' EXIT; fi
trap 'exit 1' HUP INT TERM
failed=0
ok() { echo "ok - $1"; }
no() {
	echo "not ok - $1"
	failed=1
}
check() { # check DESCRIPTION COMMAND...
	d=$1
	shift
	if "$@"; then ok "$d"; else no "$d"; fi
}
for t in report-values render; do
	if [ ! -x "$B/$t" ]; then
		no "$B/$t is not built (make $B/$t)"
		exit 1
	fi
done

# --- synthetic run folders -----------------------------------------------------
# vtk MODE T FILE: a legacy VTK snapshot as mpf writes it; MODE disk (a drop of
# radius 0.05 with u = (x, -y)) or rise (fluid between two wall plates on a floor).
vtk() {
	awk -v mode="$1" -v t="$2" 'BEGIN {
		h = 0.01; n = 0
		if (mode == "disk") {
			s = 1 + 0.2 * t
			for (j = -5; j <= 5; j++) for (i = -5; i <= 5; i++)
				if (i * i + j * j <= 25) {
					x[n] = i * h * s; y[n] = j * h / s; ty[n] = 0; u[n] = x[n]; v[n] = -y[n]
					sf[n] = (i * i + j * j > 16); n++ }
		} else {
			for (j = 0; j < 12; j++) for (i = 0; i < 20; i++) {
				x[n] = i * h; y[n] = j * h; ty[n] = (j < 2 || ((i < 2 || (i >= 8 && i < 10)) && j >= 4)) ? 1 : 0
				if (ty[n] == 0 && j >= 6) continue
				u[n] = 0; v[n] = 0; sf[n] = 0; n++ }
			for (i = 2; i < 20; i++) if (i < 8 || i >= 10) {
				x[n] = i * h; y[n] = i < 8 ? 0.06 + 0.05 * t + 0.001 * (i - 5) ^ 2 : 0.05 + 0.0003 * (i - 15) ^ 2
				ty[n] = 0; u[n] = 0; v[n] = 0; sf[n] = 1; n++ }
		}
		print "# vtk DataFile Version 3.0"
		printf "mpf snapshot t=%.6f step=%d case=synthetic\n", t, t * 1000
		print "ASCII"
		print "DATASET POLYDATA"
		printf "POINTS %d double\n", n
		for (k = 0; k < n; k++) printf "%.10g %.10g 0\n", x[k], y[k]
		printf "VERTICES %d %d\n", n, 2 * n
		for (k = 0; k < n; k++) printf "1 %d\n", k
		printf "POINT_DATA %d\n", n
		print "SCALARS type int 1"; print "LOOKUP_TABLE default"
		for (k = 0; k < n; k++) print ty[k]
		print "SCALARS surface int 1"; print "LOOKUP_TABLE default"
		for (k = 0; k < n; k++) print sf[k]
		print "SCALARS e_s double 1"; print "LOOKUP_TABLE default"
		for (k = 0; k < n; k++) printf "%.6g\n", sf[k] ? 5e-4 : 1e-6 * k
		print "VECTORS velocity double"
		for (k = 0; k < n; k++) printf "%.6g %.6g 0\n", u[k], v[k]
	}'
}

# series T_END: a series.csv with the columns mpf writes (a decaying oscillation)
series() {
	awk -v tend="$1" 'BEGIN {
		print "t,ekin,ep,es,eg,dissipated,px,py,lz,rx,iters,rx_edge,ry_edge,xc,yc,vmax,dmin,p_int,p_layer,p_all,resid,emech,etotal,n_int,n_surf"
		for (k = 0; k <= 40; k++) {
			t = tend * k / 40; r = 0.05 + 0.005 * exp(-0.5 * t) * cos(6 * t)
			ek = 0.001 * exp(-t); es = 0.02 - 0.001 * (1 - exp(-t)); d = 0.002 * (1 - exp(-t))
			printf "%g,%g,%g,%g,0,%g,%g,%g,%g,%g,%d,%g,%g,0,0,0.3,0.9,0.5,0.4,0.45,1e-13,%g,%g,60,20\n",
				t, ek, 0.0001, es, d, 1e-15 * k, -1e-15 * k, 2e-16 * k, r, 2 + k % 3, r - 0.005,
				0.1 - r, ek + 0.0001 + es, ek + 0.0001 + es + d
		}
	}'
}

run_folder() { # run_folder OUT CASE VARIANT MODE
	d=$1/runs/$2/$3
	mkdir -p "$d"
	vtk "$4" 0 > "$d/initial.vtk"
	for k in 1 2 3 4; do vtk "$4" "0.$k" > "$d/snap_00$((k * 100)).vtk"; done
	vtk "$4" 0.5 > "$d/final.vtk"
	series 0.5 > "$d/series.csv"
	printf '{"status": "ok", "wall_s": 1.5, "particles": 81, "steps": 500, "t": 0.5}\n' > "$d/run.json"
	printf 'name = %s\ndt = 0.001\nl0 = 0.01\nmass = 0.0001\nmu = 1e-10\nre = 0.014999999999999999\nres = 0.032\na = 0.01\ntable1_kappa = 100\ntable1_lambda = 10000\nreading = N\nkappa = 10000\nlambda = 100\nintegrator = symplectic\n' "$2" > "$d/case.txt"
}

make_out() { # make_out DIR: the run folders (results.json is written per scenario)
	run_folder "$1" droplet_oscillation s1 disk
	run_folder "$1" droplet_oscillation galilean_s1 disk
	run_folder "$1" capillary_pressure R0.05_s1 disk
	run_folder "$1" capillary_pressure R0.1_s1 disk
	run_folder "$1" capillary_rise s1 rise
}

results() { # results PASS(true|false) VERDICT
	cat << EOF
{
  "benchmarks": {
    "droplet_oscillation": {"sigma": 0.0917, "sigma_err": 0.0012, "sigma_spread": 0.003, "period": 1.05,
      "gamma": 0.5, "omega": 6.0, "c": 0.05, "A": 0.005, "phi": 0, "fit_t0": 0.1, "fit_t1": 0.5, "R": 0.05},
    "capillary_pressure": {"sigma": 0.2134, "sigma_err": 0.011, "sigma_spread": null, "intercept": 0.05,
      "intercept_err": 0.08, "radii": [0.05, 0.1], "p_in": [4.3, 2.2], "p_in_err": [0.2, null]},
    "capillary_rise": {"sigma": 0.0805, "h1_minus_h2": 0.0123, "r1": 0.03, "r2": null,
      "circle1_xc": 0.05, "circle1_yc": 0.09, "circle1_r": 0.03}
  },
  "checks": {
    "kernel": {"pass": true, "value": 9.68164, "limit": 1e-12, "upper": true, "reason": "Ns0 as pinned"},
    "droplet_oscillation/clustering": {"pass": false, "value": 0.42, "limit": 0.5, "upper": false,
      "reason": "d_min = 0.42 l0 < 0.5 at t = 2.3: 100% of σ ≤ κ & \"quoted\" #1 ~ ^ \\\\ { } \$ <>|"},
    "conservation": {"pass": $1, "value": [1e-13, 2e-13], "limit": "1e-10", "reason": "momentum drift"}
  },
  "gate": {"regression": {"pass": $1, "failures": ["droplet_oscillation sigma 0.0917 outside [0.0850, 0.0890]"]},
           "reproduction": {"pass": $1, "verdict": "$2", "reasons": ["droplet_oscillation sigma 0.0917 outside [0.033, 0.048]", "max/min 2.65 > 1.25"]}},
  "runs": {"droplet_oscillation/s1": {"wall_s": 1.5, "particles": 81, "steps": 500, "status": "ok"},
           "capillary_pressure/R0.1_s1": {"wall_s": 0.7, "particles": 81, "steps": 500, "status": "failed"}},
  "variants": {"reading_S": {"sigma_oscillation": 0.21, "energy_grows": true}},
  "provenance": {"commit": "abc1234-dirty", "compiler": "gcc 12.2.0", "date": "2026-01-01T00:00:00Z", "cores": 2},
  "subset": "ci"
}
EOF
}

# results4 CONSISTENT(true|false) FILM_SIGMA RATIO: results.json as vv judge writes it
# (four benchmarks, the gate's consistency part). The failing one also
# drops keys (period_err, sigma_half_gaps, surface_energy, intercept_eq6_err) and
# nulls others, which must print as n/a.
results4() {
	if [ "$1" = true ]; then
		pe='"period_err": 0.0041,' hg='"sigma_half_gaps": 0.0412,' fe='"surface_energy": 0.0781,'
		ie='"intercept_eq6_err": 0.02,' fail='[]'
	else
		pe='"period_err": null,' hg='' fe='' ie='' fail='["film: a synthetic failure"]'
	fi
	cat << EOF
{
  "subset": "ci",
  "benchmarks": {
    "droplet_oscillation": {"method": "oscillation", "sigma": 0.1138, "sigma_err": 0.0071, "sigma_spread": 0.0123,
      "sigma_realisations": [0.1012, 0.1150, 0.1252], "scatter_chi2": 2.1, "scatter_dof": 2, "scatter_ratio": 1.025, "paper_sigma": 0.044,
      "radius_equivalent": 0.3, "density": 1, "paper_period": 2.345, "fit_t0": 1, "fit_t1": 5, "period": 1.252,
      "paper_match": {"period": {"ours": 1.252, "paper": 2.345, "off": -0.466, "matches": false}},
      $pe "gamma": 0.051},
    "capillary_pressure": {"method": "laplace", "sigma": 0.0970, "sigma_err": 0.0040, "sigma_spread": 0.0052,
      "sigma_realisations": [0.092, 0.097, 0.102], "scatter_chi2": 9.5, "scatter_dof": 10, "scatter_ratio": 0.9747, "paper_sigma": 0.037,
      "intercept": 0.012, "intercept_err": 0.010, "sigma_eq6": 0.1730, "sigma_eq6_err": 0.0060,
      "intercept_eq6": 0.214, $ie "eq6_over_mech": 1.78, "sigma_over_paper": 2.62, "sigma_mech": 0.0970, "sigma_mech_err": 0.0040, "intercept_mech": 0.012,
      "radii": [0.1, 0.2, 0.3, 0.4, 0.5], "p_in": [1.944, 1.079, 0.791, 0.6465, 0.56],
      "p_in_err": [0.03, 0.02, 0.02, 0.01, 0.01], "p_mech": [0.982, 0.497, 0.3353, 0.2545, 0.206],
      "p_mech_err": [0.02, 0.01, 0.01, 0.01, 0.01]},
    "capillary_rise": {"method": "menisci", "sigma": 0.1110, "sigma_err": 0.0062, "sigma_spread": 0.0107,
      "sigma_realisations": [0.100, 0.112, 0.121], "scatter_chi2": 1.4, "scatter_dof": 2, "scatter_ratio": 0.8367, "paper_sigma": 0.041,
      "paper_h1_minus_h2": 0.54, "paper_r1": 0.06, "paper_r2": 0.3, "h1_minus_h2": 0.549,
      "h1_minus_h2_spread": 0.004, "r1": 0.0183, "r2": 0.0951, $hg
      "paper_match": {"h1_minus_h2": {"ours": 0.549, "paper": 0.54, "off": 0.0167, "matches": true},
        "sigma_half_gaps": {"ours": 0.0412, "paper": 0.041, "off": 0.005, "matches": true}}, "caveat": "a synthetic caveat"},
    "film": {"method": "film", "sigma": $2, "sigma_err": 0.0021, "sigma_spread": 0.0036,
      "sigma_realisations": [0.103, 0.105, 0.110], "scatter_chi2": 3.0, "scatter_dof": 2, "scatter_ratio": 1.225, $fe "length_x": 1.0}
  },
  "error_bars": {"ratio": 1.0, "dof": 16, "noise": 0.1768},
  "checks": {
    "all.error_bars": {"pass": true, "value": 1.0, "comparison": "value <= limit", "limit": 1.5,
      "reason": "pooled over 16 degrees of freedom"},
    "capillary_pressure.equilibrium": {"pass": true, "value": 0, "comparison": "value <= limit", "limit": 0,
      "reason": "radii that drifted: 0 of 5"}
  },
  "gate": {"regression": {"pass": true, "enforced": true, "failures": []},
           "consistency": {"pass": $1, "enforced": true, "ratio": $3, "limit": 1.25,
             "benchmarks": "droplet_oscillation capillary_pressure capillary_rise film", "failures": $fail},
           "theory": {"pass": true, "enforced": true, "measured": true, "benchmarks": "film",
             "note": "film 0.06514 +- 0.00018: -0.00039 against 0.0014 (k = 6.55, nu = 4.05)"},
           "reproduction": {"pass": false, "enforced": false, "verdict": "NOT REPRODUCED", "band": [0.033, 0.048],
             "max_over_min_limit": 1.25, "benchmarks": "droplet_oscillation capillary_pressure capillary_rise",
             "ratio": 1.173, "ratio_pass": true, "band_pass": false,
             "in_band": {"droplet_oscillation": false, "capillary_pressure": false, "capillary_rise": true,
               "film": false},
             "reasons": ["droplet_oscillation sigma 0.1138 outside [0.033, 0.048]"]}},
  "theory": {"energy": 0.06553, "energy_se": 0.00012, "stress": 0.0750, "stress_se": 0.0047, "starts": 6},
  "runs": {"droplet_oscillation/s1": {"wall_s": 1.5, "particles": 81, "steps": 500, "status": "ok"}},
  "provenance": {"commit": "def5678", "compiler": "gcc 12.2.0", "date": "2026-01-02T00:00:00Z", "cores": 2}
}
EOF
}

build() { # build OUT: values, figures and report, as make report does; the output in OUT.log
	{
		sh "$src/figures/prepare.sh" "$B" "$1" && sh "$src/report/build.sh" "$B" "$1"
	} > "$1.log" 2>&1
}

report_only() { # report_only OUT: the values and the report from the figures there are (faster)
	{ "$B/report-values" --out "$1" && sh "$src/report/build.sh" "$B" "$1"; } > "$1.log" 2>&1
}

page1() { # page1 OUT: the text of the report's first page, blanks squeezed
	pdftotext -f 1 -l 1 -layout "$1/report.pdf" - 2> /dev/null | tr -s ' \n' ' '
}

front() { # front OUT: the verdicts and the comparison with the paper, pages 1 and 2
	pdftotext -f 1 -l 2 -layout "$1/report.pdf" - 2> /dev/null | tr -s ' \n' ' '
}

# shellcheck disable=SC2317  # the predicates below are called through check
has() { # has TEXT STRING...: TEXT holds every STRING
	text=$1
	shift
	for s; do
		case $text in *"$s"*) ;; *) return 1 ;; esac
	done
}

# shellcheck disable=SC2317
lacks() { # lacks TEXT STRING
	! has "$1" "$2"
}

# shellcheck disable=SC2317
is_pdf() {
	[ -s "$1" ] && [ "$(head -c 5 "$1")" = "%PDF-" ]
}

cd "$src" || exit 1   # report-values reads reference/table1.ini from here

# --- 1. a failed gate --------------------------------------------------------------
A=$tmp/fail
make_out "$A"
results false "NOT REPRODUCED" > "$A/results.json"
build "$A"
rc=$?
check "failed gate: figures and report build (exit 0)" test "$rc" -eq 0
check "failed gate: out/report.pdf is a PDF" is_pdf "$A/report.pdf"
p=$(page1 "$A")
check "page one says NOT REPRODUCED" has "$p" "Reproduction: NOT REPRODUCED"
check "page one says the regression gate FAILed" has "$p" "Regression gate: FAIL"
check "page one gives the gate failure with its numbers" has "$p" "sigma 0.0917 outside [0.0850, 0.0890]"
check "page one gives the reproduction reasons" has "$p" "max/min 2.65 > 1.25"
check "page one gives the three sigmas" has "$p" 0.0917 0.2134 0.0805
check "page one gives the commit" has "$p" "abc1234-dirty"
check "the failed gate is typeset by the red branch (GateState fail)" grep -qF '\newcommand\GateState{fail}' "$A/report/values.tex"
all=$(pdftotext -layout "$A/report.pdf" - 2> /dev/null | tr -s ' \n' ' ')
check "the checks section lists the failed check with its reason" has "$all" "droplet_oscillation/clustering"
check "special characters of a reason come through" has "$all" "100% of"
check "the reading of Table 1 is stated" has "$all" "Reading N (names kept)"
check "the variants section shows results.json's variants" has "$all" "reading_S"
check "no study.tex: the section says not yet run" has "$all" "Not yet run"
nfig=0
for f in fig1_velocity.png fig2_1.png fig3_radius.pdf fig4_pressure.pdf fig5_surface_energy.png \
	fig6_rise_initial.png fig7_1.png fig8_menisci.pdf energy.pdf momentum.pdf iterations.pdf; do
	[ -s "$A/figures/$f" ] && nfig=$((nfig + 1)) || echo "# missing figure $f"
done
check "all 11 kinds of figure are made ($nfig)" test "$nfig" -eq 11
cp -r "$A/figures" "$tmp/figs1"
cp "$A/report.pdf" "$tmp/report1.pdf"
build "$A"
same=1
for f in "$tmp"/figs1/*.png "$tmp"/figs1/*.pdf; do
	cmp -s "$f" "$A/figures/$(basename "$f")" || { same=0; echo "# differs: $(basename "$f")"; }
done
check "figures made twice are byte-identical" test "$same" -eq 1
check "the report made twice is byte-identical" cmp -s "$tmp/report1.pdf" "$A/report.pdf"

# --- 2. a passing gate ------------------------------------------------------------
P=$tmp/pass
mkdir -p "$P/report"
results true "REPRODUCED" > "$P/results.json"
printf 'The study found \\textbf{reading S} best.\n' > "$P/report/study.tex"
report_only "$P"
p=$(page1 "$P")
check "passing gate: page one says REPRODUCED" has "$p" "Reproduction: REPRODUCED"
check "passing gate: page one says the gate PASSed" has "$p" "Regression gate: PASS"
check "passing gate: no NOT REPRODUCED on page one" lacks "$p" "NOT REPRODUCED"
all=$(pdftotext -layout "$P/report.pdf" - 2> /dev/null | tr -s ' \n' ' ')
check "study.tex is included" has "$all" "The study found reading S best"

# --- 3. no results.json, then a malformed one ------------------------------------
M=$tmp/missing
run_folder "$M" droplet_oscillation s1 disk   # one run folder keeps this quick
mkdir -p "$M/figures/data" && echo 1 > "$M/figures/data/fig4_stale.dat"
sh "$src/report/build.sh" "$B" "$M" > "$M.log" 2>&1
check "build.sh before report-values: fails and says so" \
	sh -c "[ ! -s '$M/report.pdf' ] && grep -q 'no .*values.tex: run .*report-values' '$M.log'"
build "$M"
rc=$?
check "report-values clears the figure data of an earlier build" test ! -e "$M/figures/data/fig4_stale.dat"
check "no results.json: the report still builds" test "$rc" -eq 0 -a -s "$M/report.pdf"
p=$(page1 "$M")
check "no results.json: page one says NO VERDICT" has "$p" "Reproduction: NO VERDICT"
check "no results.json: page one says the file is missing" has "$p" "results.json is missing"
check "no results.json: a missing fit figure has a note" has "$(pdftotext "$M/report.pdf" - 2> /dev/null | tr -s ' \n' ' ')" "was not made"
printf '{"benchmarks": {"droplet_oscillation": ' > "$M/results.json"
report_only "$M"
rc=$?
check "malformed results.json: the report still builds" test "$rc" -eq 0 -a -s "$M/report.pdf"
check "malformed results.json: page one says it is unreadable" has "$(page1 "$M")" "unreadable"
check "malformed results.json: the message gives the line (libdata's reader)" has "$(page1 "$M")" ":1: unreadable JSON"
E=$tmp/empty
mkdir -p "$E"
build "$E"
rc=$?
check "an empty output folder: the report still builds" test "$rc" -eq 0 -a -s "$E/report.pdf"

# --- 4. the four benchmarks: consistent, then not ---------------------------------
C=$tmp/consistent
make_out "$C"
results4 true 0.1050 1.173 > "$C/results.json"
mkdir -p "$C/study/error_bars"
printf '%s\n' estimate,sets,realisations,mean,sd_between_sets,rms_reported_error,ratio,chi2,dof,expected_chi2_per_dof,limit,ratio_p5_if_right,ratio_p95_if_right \
	film.sigma,3,3,0.075,0.005,0.005,0.816,2.000,2,1.500,,0.186,1.85 \
	capillary_pressure.sigma,3,3,0.147,0.0016,0.0096,0.137,0.056,2,1.500,,0.181,1.859 pooled,3,,,,,0.816,2.000,2,1.500,1.5,0.186,1.85 \
	> "$C/study/error_bars/coverage.csv"
build "$C"
rc=$?
check "four benchmarks: figures and report build" test "$rc" -eq 0 -a -s "$C/report.pdf"
p=$(page1 "$C")
check "page one gives the consistency verdict, enforced, with its ratio and limit" has "$p" \
	"Consistency of the three benchmarks: PASS" "(enforced) max/min of the sigmas of droplet_oscillation, capillary_pressure, capillary_rise, film is 1.17" "at most 1.25"
check "page one keeps the regression and reproduction verdicts" has "$p" "Regression gate: PASS" "Reproduction: NOT REPRODUCED"
check "page one gives the four sigmas with their standard errors" has "$p" \
	"0.1138 ± 0.0071" "0.097 ± 0.004" "0.111 ± 0.0062" "0.105 ± 0.0021" "Flat film"
check "the sigma column says standard error (realisations and time correlation)" has "$p" \
	"standard error (realisations" "and time correlation)"
check "page one no longer calls it a fit error" lacks "$p" "fit error"
check "the film has no paper value (--); theory: the face's stress and the ratio" has "$p" \
	"Flat film (surface stress) 0.105 ± 0.0021 0.0036 (3) 1.2 0.075 (×1.40) – –"
check "page one gives the theory verdict with the face's energy and the route's test" has "$p" \
	"against theory: PASS" "0.06553 ± 0.00012" "film 0.06514 +- 0.00018: -0.00039 against 0.0014"
f2=$(front "$C")
# the fixture's paper_period (2.345), in_band verdicts and paper_match are synthetic, not what
# Eq. (12), the band and match_rel give: the report must typeset vv judge's numbers, not
# compute its own
check "oscillation: the period and the period the paper's sigma implies, from results.json" has "$f2" \
	"1.252 ± 0.0041 s (damping rate" "= 2.35 s" "(-47 %: does not match)"
check "the band verdicts are results.json's" has "$f2" "0.1138 ± 0.0071 N/m, outside the band" "inside the band"
check "capillary pressure: mechanical of record, Eq. (6) beside it, why Eq. (6) reads high" has "$f2" \
	"measure of record, gives σ = 0.097 ± 0.004 N/m with intercept 0.012 ± 0.01" \
	"gives σ = 0.173 ± 0.006 N/m with intercept 0.214 ± 0.02" "Eq. (6) reads 1.78 times" "omits the tension"
check "rise: h1 - h2 against the paper's, half-gap and fitted-radii sigmas" has "$f2" \
	"h1 − h2 = 0.549 m" "against the paper’s 0.54 m (+2 %: matches within 10 %)" "= 0.0412 N/m" \
	"R1 = 0.0183, R2 = 0.0951 m give σ = 0.111 ± 0.0062"
check "film: surface stress against surface energy" has "$f2" "= 0.0781 N/m" "stress / energy 1.34"
check "page one gives the pooled error-bar check" has "$p" "1 times what their within-run errors say over 16 degrees"
check "page one gives the coverage across sets of seeds" has "$p" \
	"the errors of record against independent sets of seeds: the sets scatter 0.82 times the errors they report (limit: a factor 1.5 either way), pass."
all=$(pdftotext -layout "$C/report.pdf" - 2> /dev/null | tr -s ' \n' ' ')
check "the error-bar section says how each bar is computed" has "$all" "How the error bars are computed" \
	"Flyvbjerg and Petersen" "statistical inefficiency" "Birge ratio" "all.error_bars"
check "the error-bar section gives the sets' coverage table and its verdict" has "$all" \
	"Are the errors of record right?" "film.sigma 0.075 0.005 0.005 0.82 0.19–1.9" "from 3 sets, the sets scatter 0.82 times" \
	"give 0.19 to 1.9 in 90 % of cases" "a factor 1.5 either way): pass" \
	"Below the 5th percentile (errors larger than the scatter): capillary_pressure.sigma (0.14)." "Above the 95th percentile (errors too small): none."
check "the pressure figure says the mechanical pressure is the measure of record" has "$all" \
	"The mechanical (virial) pressure is the measure of record; the paper’s Eq. (6) pressure is shown beside it"
check "the pressure figure is made from p_mech and p_in" test -s "$C/figures/fig4_pressure.pdf"
check "the figure data carry both fits" grep -q '^sigma_eq6 = 0.173' "$C/figures/data/capillary_pressure.gp"
check "the details list the film" has "$all" "surface_energy"
check "no nan or inf reaches values.tex" sh -c "! grep -qiwE 'nan|inf' '$C/report/values.tex'"

X=$tmp/inconsistent
mkdir -p "$X"
results4 false 0.1600 1.649 > "$X/results.json"
report_only "$X"
rc=$?
check "inconsistent, keys missing: the report still builds" test "$rc" -eq 0 -a -s "$X/report.pdf"
p=$(page1 "$X")
check "page one says the consistency gate FAILed, with its ratio and reason" has "$p" \
	"Consistency of the three benchmarks: FAIL" "film is 1.65 against at most 1.25" "film: a synthetic failure"
all=$(pdftotext -layout "$X/report.pdf" - 2> /dev/null | tr -s ' \n' ' ')
check "no coverage.csv: the error-bar section says not yet run" has "$all" "Not yet run (make -j2 study-error-bars)"
check "no coverage.csv: page one says not yet run" has "$p" "independent sets of seeds: not yet run (make -j2 study-error-bars)."
check "missing keys print as n/a" has "$(front "$X")" "period 1.252 s" "σhalf gaps = n/a" "surface energy (Es + EP )/(2Lx ) = n/a"
check "inconsistent: no nan or inf reaches values.tex" sh -c "! grep -qiwE 'nan|inf' '$X/report/values.tex'"

if [ "$failed" -ne 0 ]; then
	for l in "$A.log" "$P.log" "$M.log" "$E.log" "$C.log" "$X.log"; do
		[ -f "$l" ] && sed "s|^|# $(basename "$l"): |" "$l" | tail -n 15
	done
	exit 1
fi
exit 0
