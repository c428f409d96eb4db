#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# The methods study: where methods fail, and what accuracy costs. The runs are
# the lines of methods/methods.plan (which states the rules); every run's verdict and
# measures come from `vv row` (verify/vv_row.c states the failure criteria).
# Usage:
#   methods.sh mk BUILD OUT              a makefile fragment: one target per plan line
#   methods.sh calibrate BUILD OUT       the comparison models' strengths -> OUT/calibration.csv
#   methods.sh run NAME BUILD OUT        one plan line -> OUT/NAME/row.csv (experiment dt: the sweep)
#   methods.sh collect BUILD OUT         OUT/methods.csv (vv methods: the rows with their errors,
#                                        the film reference and the theory reference)
# OUT is normally out/study; run folders go to OUT/methods/. RUN (environment, e.g.
# "srun -n1"): a launcher put before each solver run.
#
# Calibration, each comparison model to the many-body model's sigma on the flat film: the
# target is the many-body film's surface stress, two realisations
# (perturb 1e-9, seeds 1 and 2), sigma_t +- se. For pairwise and tm: a first guess
# s1 = sigma_t / gamma_1 from the perfect lattice's surface energy at unit strength
# (mpf --lattice-gamma); the film at s1 (two realisations) gives sigma_1; sigma is linear
# in the strength while the arrangement holds, so s = s1 sigma_t / sigma_1; the film at s
# (two realisations) checks it. csf: a flat film has no curvature, so CSF exerts no force
# there and cannot be calibrated on it; a single-phase free surface carries only the part
# gamma_1 = Ms0 / (2 Ns0) of the colour jump (0.54 on Table 1's lattice, surface_csf.c), so
# csf_sigma = sigma_t / gamma_1, and its check is the drops' Laplace pressure (experiment bulk).
set -e
here=$(cd "$(dirname "$0")" && pwd)
plan=$here/methods/methods.plan
DT_SWEEP="0.00025 0.0005 0.001 0.002 0.004 0.008 0.016 0.032"
# the run protocol's version (the stamps hold it): change it with anything in mpf_run,
# row, calibrate or the dt sweep that changes what a run does or writes
PROTOCOL="methods protocol 1: perturb 1e-9, seed 1 unless the plan sets one; dt sweep $DT_SWEEP"

line() { awk -v n="$1" '$1 == n' "$plan"; }
field() { echo "$1" | awk -v k="$2" '{ print $k }'; }
sets_of() { echo "$1" | awk '{ s = ""; for (i = 8; i <= NF; i++) s = s (i > 8 ? " " : "") $i; print s }'; }
casekey() { sed -n "s/^$2 *= *//p" "$1/case.txt" | head -n 1; }
num() { awk -v x="$1" 'BEGIN { printf "%.6g", x }'; }  # case.txt writes 17 digits

# mpf_run DIR SCENE "k=v;k=v" [more --set args...]
mpf_run() {
	dir=$1 scene=$2 sets=$3
	shift 3
	mkdir -p "$dir"
	old_ifs=$IFS
	IFS=';'
	set -- "$@"
	for kv in $sets; do
		[ "$kv" = "-" ] || [ -z "$kv" ] || set -- "$@" --set "$kv"
	done
	IFS=$old_ifs
	OMP_NUM_THREADS=1 $RUN "$B/mpf" "$here/methods/$scene.ini" --out "$dir" --quiet "$@" || true
}

# film_pair MODEL NAME SETS: the calibration film's two realisations (seeds 1 and 2) of MODEL
# with the keys SETS, in $O/calibration/NAME_s1 and _s2; their rows on stdout. One after the
# other: side by side they made three solver processes on two cores under make -j2, which
# inflated their wall_s (the same film took 107 s there and 64 s as kernel_res0.032)
film_pair() {
	for k in 1 2; do
		mpf_run "$O/calibration/$2_s$k" film "$3;perturb=1e-9;seed=$k"
		row calibration film "$1" full_implicit nan $k - "$O/calibration/$2_s$k" "$O"
	done
}

# the model's keys, with the calibrated strength
model_sets() { # MODEL OUT
	case $1 in
	manybody) echo "" ;;
	pairwise|tm) echo "surface_model=$1;pair_strength=$("$B/vv" calibrate cell "$2/calibration.csv" strength "$1")" ;;
	csf) echo "surface_model=csf;csf_sigma=$("$B/vv" calibrate cell "$2/calibration.csv" strength csf)" ;;
	esac
}

# row EXPERIMENT SCENE MODEL INTEGRATOR R SEED FIT0 DIR OUT: one CSV row (measure in the middle)
row() {
	exp=$1 scene=$2 model=$3 integ=$4 R=$5 seed=$6 fit0=$7 dir=$8 out=$9
	if [ ! -f "$dir/run.json" ] || [ ! -f "$dir/case.txt" ]; then
		# mpf refused the case (a result too: the study goes on)
		echo "methods: $dir: mpf did not start (no run.json)" >&2
		echo "$exp,$scene,$model,$integ,nan,nan,nan,$R,nan,$seed,none,failed,setup,0$(printf ',nan%.0s' 1 2 3 4 5 6 7 8 9 10 11 12 13 14),methods/${dir#"$out"/}"
		return 0
	fi
	tend=$(casekey "$dir" t_end)
	case $scene in
	film) m=film_stress; opts="--measure film --window 1.0" ;;
	drop_rest) m=laplace; opts="--measure laplace --window 1.0" ;;
	drop_osc) m=period; opts="--measure period --fit $fit0 $tend --uref $(awk -v r="$R" 'BEGIN { print r }')" ;;
	drop_move) m=period; opts="--measure period --fit $fit0 $tend --uref 0.5" ;;
	esac
	case $model in
	manybody) str=$(casekey "$dir" a) ;;
	csf) str=$(casekey "$dir" csf_sigma) ;;
	*) str=$(casekey "$dir" pair_strength) ;;
	esac
	# the energy criterion's reference: E_kin(0) + sigma L with the calibration's target
	# (vv_row.c); the many-body calibration films themselves come before it
	es=""
	[ -f "$out/calibration.csv" ] && es="--esigma $("$B/vv" calibrate cell "$out/calibration.csv" target)"
	[ -n "$methods_target" ] && es="--esigma $methods_target"
	v=$("$B/vv" row "$dir" $opts $es)
	rel=methods/${dir#"$out"/}
	echo "$exp,$scene,$model,$integ,$(num "$(casekey "$dir" l0)"),$(num "$(casekey "$dir" dt)"),$(num "$(casekey "$dir" res)"),$R,$(num "$str"),$seed,$m,$v,$rel"
}

film_sigma() { # mean and se of sigma over the realisations' rows (vv_combine's rule)
	"$B/vv" calibrate combine "$@"
}

case "$1" in
mk)
	B=$2 O=$3
	echo "# generated by verify/study/methods.sh mk: one target per run of $plan"
	names=$(awk '!/^#/ && NF { print $1 }' "$plan")
	rows=""
	# a run depends on a stamp of its plan line and of the run protocol (rewritten only
	# when they change), so that adding a line runs only that line
	mkdir -p "$B/stamps/methods"
	for n in $names; do
		rows="$rows $O/methods/$n/row.csv"
		stamp=$B/stamps/methods/$n
		printf '%s\n%s\n' "$PROTOCOL" "$(line "$n")" > "$stamp.tmp"
		if cmp -s "$stamp.tmp" "$stamp"; then rm -f "$stamp.tmp"; else mv "$stamp.tmp" "$stamp"; fi
		# every run needs the calibration: the strengths, and the target sigma of the
		# energy criterion's reference
		dep="$O/methods/calibration.csv"
		echo "$O/methods/$n/row.csv: $stamp $here/methods/$(field "$(line "$n")" 3).ini $B/mpf $B/vv $dep"
		printf '\t@RUN="$(RUN)" sh %s run %s %s %s\n' "$here/methods.sh" "$n" "$B" "$O/methods"
	done
	printf '%s\n' "$PROTOCOL" > "$B/stamps/methods/calibration.tmp"
	if cmp -s "$B/stamps/methods/calibration.tmp" "$B/stamps/methods/calibration"; then
		rm -f "$B/stamps/methods/calibration.tmp"
	else
		mv "$B/stamps/methods/calibration.tmp" "$B/stamps/methods/calibration"
	fi
	echo "$O/methods/calibration.csv: $B/stamps/methods/calibration $here/methods/film.ini $B/mpf $B/vv"
	printf '\t@RUN="$(RUN)" sh %s calibrate %s %s\n' "$here/methods.sh" "$B" "$O/methods"
	echo "METHODS_ROWS :=$rows"
	;;
calibrate)
	B=$2 O=$3
	mkdir -p "$O/calibration"
	rm -f "$O/calibration.csv"
	methods_target=""
	echo "methods: calibration: many-body film, 2 realisations" >&2
	film_pair manybody manybody "" > "$O/calibration/rows.tmp"
	set -- $(film_sigma "$O/calibration/rows.tmp")
	target=$1 target_err=$2
	methods_target=$target
	echo "model,strength_lattice,sigma_trial,sigma_trial_err,strength,sigma,sigma_err,target,target_err" > "$O/calibration.csv.tmp"
	for model in pairwise tm; do
		g1=$("$B/mpf" "$here/methods/film.ini" --set surface_model=$model --set pair_strength=1 --lattice-gamma)
		s1=$("$B/vv" calibrate strength "$target" "$g1")
		echo "methods: calibration: $model, lattice guess $s1 (gamma_1 = $g1)" >&2
		film_pair $model ${model}_trial "surface_model=$model;pair_strength=$s1" > "$O/calibration/${model}_trial.tmp"
		set -- $(film_sigma "$O/calibration/${model}_trial.tmp")
		sig1=$1 err1=$2
		s=$("$B/vv" calibrate secant "$s1" "$sig1" "$target")
		echo "methods: calibration: $model, film sigma $sig1 at $s1 -> strength $s" >&2
		film_pair $model $model "surface_model=$model;pair_strength=$s" >> "$O/calibration/rows.tmp"
		grep ",$model," "$O/calibration/rows.tmp" > "$O/calibration/${model}_check.tmp"
		set -- $(film_sigma "$O/calibration/${model}_check.tmp")
		echo "$model,$s1,$sig1,$err1,$s,$1,$2,$target,$target_err" >> "$O/calibration.csv.tmp"
	done
	g1=$("$B/mpf" "$here/methods/film.ini" --set surface_model=csf --set csf_sigma=1 --lattice-gamma)
	s1=$("$B/vv" calibrate strength "$target" "$g1")
	echo "methods: calibration: csf, csf_sigma = $s1 (the lattice face carries $g1 of the colour jump)" >&2
	echo "csf,$s1,nan,nan,$s1,nan,nan,$target,$target_err" >> "$O/calibration.csv.tmp"
	mv "$O/calibration/rows.tmp" "$O/calibration/row.csv"
	mv "$O/calibration.csv.tmp" "$O/calibration.csv"
	;;
run)
	n=$2 B=$3 O=$4
	l=$(line "$n")
	[ -n "$l" ] || { echo "methods: no run '$n' in $plan" >&2; exit 2; }
	mkdir -p "$O"
	exp=$(field "$l" 2) scene=$(field "$l" 3) model=$(field "$l" 4) integ=$(field "$l" 5)
	R=$(field "$l" 6) fit0=$(field "$l" 7) sets=$(sets_of "$l")
	[ "$R" = - ] && R=nan
	ms=$(model_sets "$model" "$O")
	base="integrator=$integ;$ms;$sets"
	if [ "$exp" = dt ]; then
		: > "$O/$n.rows.tmp"
		for dt in $DT_SWEEP; do
			mpf_run "$O/$n/dt$dt" "$scene" "$base;dt=$dt;perturb=1e-9;seed=1"
			r=$(row dt "$scene" "$model" "$integ" "$R" 1 "$fit0" "$O/$n/dt$dt" "$O")
			echo "$r" >> "$O/$n.rows.tmp"
			cause=$("$B/vv" calibrate last "$O/$n.rows.tmp" cause)
			echo "methods: $n dt = $dt: $("$B/vv" calibrate last "$O/$n.rows.tmp" status) ($cause)" >&2
			case $cause in nan|escape|solver|clustering) break ;; esac
		done
	else
		seed=$(echo "$sets" | tr ';' '\n' | sed -n 's/^seed=//p' | tail -n 1)
		mpf_run "$O/$n" "$scene" "integrator=$integ;$ms;perturb=1e-9;seed=1;$sets"
		row "$exp" "$scene" "$model" "$integ" "$R" "${seed:-1}" "$fit0" "$O/$n" "$O" > "$O/$n.rows.tmp"
	fi
	mkdir -p "$O/$n"
	mv "$O/$n.rows.tmp" "$O/$n/row.csv"
	;;
collect)
	B=$2 O=$3
	cp "$O/methods/calibration.csv" "$O/calibration.csv"
	# the rows, their errors with the realisations' scatter, the film reference and the
	# theory reference of each run's case: verify/vv_methods.c
	"$B/vv" methods "$O" --table1 "$here/../../reference/table1.ini"
	;;
*)
	echo "usage: methods.sh mk|calibrate|run|collect ... (see its header)" >&2
	exit 2
	;;
esac
