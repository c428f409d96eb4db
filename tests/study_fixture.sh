#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# study_fixture.sh DIR - SYNTHETIC TEST DATA, not results: a small made-up study output
# (DIR/methods.csv, DIR/calibration.csv and the run folders' series.csv) in the format
# the study writes (out/study/), for tests/study_check.sh and for developing the
# report's "Where methods fail" and "Speed against accuracy" sections without running
# `make study`. Every number below is invented to exercise a code path (a failure of
# each cause, a model with a bulk pressure, one with shrinkage, one that does not
# conserve momentum, a dt sweep across the capillary limit, r_es < r_e, a resolution
# sweep with a known order 1.5); nothing here was measured. The files' first line says
# SYNTHETIC, and the report prints a red warning when it reads such a file.
D=${1:?usage: study_fixture.sh DIR}
mkdir -p "$D" || exit 1
note='# SYNTHETIC TEST DATA written by tests/study_fixture.sh: invented numbers, not results'

# calibration.csv: target 0.1 N/m (the many-body film's sigma, invented)
cat > "$D/calibration.csv" << EOF2
$note
model,strength_lattice,sigma_trial,sigma_trial_err,strength,sigma,sigma_err,target,target_err
manybody,1,0.1,0.001,1,0.1,0.001,0.1,0.001
pairwise,2.0e-3,0.08,0.001,2.5e-3,0.1004,0.0012,0.1,0.001
tm,3.0e-2,0.125,0.002,2.4e-2,0.0995,0.0015,0.1,0.001
csf,nan,nan,nan,0.1,nan,nan,0.1,0.001
EOF2

awk -v note="$note" 'function ab(x) { return x < 0 ? -x : x }
	function row(e, sc, m, ig, l0, dt, res, R, st, cause, tf, s, se, me, sr, w, ps, dmin, nn, er, md, cd, ar, p, pe, dir,   et, ef) {
		# the theory reference (invented per model; none for csf) and the two errors
		et = (st == "ok" && ts[m] > 0) ? sprintf("%.6g", ab(s / ts[m] - 1)) : "nan"
		ef = (st == "ok" && sr > 0) ? sprintf("%.6g", ab(s / sr - 1)) : "nan"
		printf "%s,%s,%s,%s,%g,%g,%g,%s,%g,1,%s,%s,%s,%.6g,%.3g,%s,%.6g,0.001,%.4g,%.4g,%g,%g,%g,%.3g,%.3g,%g,%s,%s,%s,%s,%s,%s,%s,%s\n",
			e, sc, m, ig, l0, dt, res, R, strength[m], st, cause, tf, s, se, me, sr, w, ps, dmin, nn, er, md, cd, ar, p, pe,
			(ts[m] > 0 ? ts[m] : "nan"), (ts[m] > 0 ? 0.005 : "nan"), (ts[m] > 0 ? 0.8 * ts[m] : "nan"), et, ef, dir
	}
	BEGIN {
		print note
		print "experiment,scene,model,integrator,l0,dt,res,R,strength,seed,status,cause,t_fail,sigma,sigma_err,measure,sigma_ref,sigma_ref_err,wall_s,particle_steps,dmin,nn_spread,energy_rise,mom_drift,com_dev,area_ratio,p_int,p_int_err,theory_stress,theory_stress_se,theory_energy,err_theory,err_ref,dir"
		split("manybody pairwise tm csf", M, " ")
		strength["manybody"] = 1; strength["pairwise"] = 2.5e-3; strength["tm"] = 2.4e-2; strength["csf"] = 0.1
		# invented per-model traits: film sigma, bulk pressure (intercept), shrinkage,
		# momentum drift, cost factor
		fs["manybody"] = 0.1; fs["pairwise"] = 0.1004; fs["tm"] = 0.0995; fs["csf"] = 0.1
		c0["manybody"] = 0.004; c0["pairwise"] = 0.35; c0["tm"] = 0.12; c0["csf"] = -0.01
		sl["manybody"] = 0.097; sl["pairwise"] = 0.088; sl["tm"] = 0.09; sl["csf"] = 0.101
		ar["manybody"] = 0.995; ar["pairwise"] = 0.93; ar["tm"] = 0.86; ar["csf"] = 0.98
		md["manybody"] = 2e-13; md["pairwise"] = 3e-13; md["tm"] = 4e-6; md["csf"] = 6e-3
		cf["manybody"] = 1; cf["pairwise"] = 0.6; cf["tm"] = 0.7; cf["csf"] = 1.4
		ts["manybody"] = 0.09; ts["pairwise"] = 0.092; ts["tm"] = 0.095; ts["csf"] = 0
		for (k = 1; k <= 4; k++) {
			m = M[k]
			row("calibration", "film", m, "symplectic", 0.01, 0.001, 0.032, "nan", "ok", "none", "nan",
				fs[m], 0.001, "film_stress", fs[m], 40 * cf[m], 2e6 * cf[m], 0.9, 0.02, 0, 0, 0, 1, "nan", "nan",
				"calibration/" m)
			for (i = 1; i <= 3; i++) {
				R = 0.1 * i
				p = sl[m] / R + c0[m]
				if (m == "tm" && i == 1)
					row("bulk", "drop_rest", m, "symplectic", 0.01, 0.001, 0.032, R, "failed", "clustering", 1.7,
						"nan", "nan", "none", fs[m], 12, 3e5, 0.31, 0.3, 0.2, 0, 0, 0.8, "nan", "nan", "bulk/" m "_R" R)
				else
					row("bulk", "drop_rest", m, "symplectic", 0.01, 0.001, 0.032, R, "ok", "none", "nan",
						p * R, 0.02 * R, "laplace", fs[m], 30 * i * i * cf[m], 1e6 * i * i * cf[m], 0.8, 0.05, 0.01,
						md[m], 0, ar[m] + (1 - ar[m]) * (3 - i) / 4, p, 0.02, "bulk/" m "_R" R)
			}
			for (j = 1; j <= 2; j++) {
				sc = j == 1 ? "drop_osc" : "drop_move"
				row("momentum", sc, m, "symplectic", 0.01, 0.001, 0.032, 0.3, "ok", "none", "nan",
					fs[m] * (1 + 0.03 * k), 0.002, "period", fs[m], 90 * cf[m], 3e6 * cf[m], 0.8, 0.05, 0.01,
					md[m] * j, md[m] * j * 1e3, 0.99, "nan", "nan", "momentum/" m "_" sc)
			}
		}
		# the time step: doubling from 0.25e-3; causes invented per (model, integrator)
		split("manybody:symplectic:0.004:energy manybody:full_implicit:none:none pairwise:symplectic:0.002:clustering csf:symplectic:0.001:nan", G, " ")
		for (g = 1; g <= 4; g++) {
			split(G[g], q, ":")
			for (i = 0; i < 5; i++) {
				dt = 0.00025 * 2 ^ i
				bad = q[3] != "none" && dt >= q[3] - 1e-12
				cause = bad ? (dt > q[3] + 1e-12 ? "nan" : q[4]) : "none"
				if (bad)
					row("dt", "drop_osc", q[1], q[2], 0.01, dt, 0.032, 0.3, "failed", cause, 0.5 / (i + 1),
						"nan", "nan", "none", fs[q[1]], 10 / (i + 1), 1e5, 0.2, 0.4, 5, 0, 0, 0.9, "nan", "nan", "dt/" q[1] "_" q[2] "_" dt)
				else
					row("dt", "drop_osc", q[1], q[2], 0.01, dt, 0.032, 0.3, "ok", "none", "nan",
						fs[q[1]] * (1 + 0.02 + 0.04 * dt / 0.001), 0.002, "period", fs[q[1]],
						(q[2] == "full_implicit" ? 4 : 1) * cf[q[1]] * 0.09 / dt, 3e6 * 0.001 / dt, 0.8, 0.05, 0.01, 1e-13, 0, 0.99,
						"nan", "nan", "dt/" q[1] "_" q[2] "_" dt)
			}
		}
		# the kernel radius of the surface term (r_e = 0.015)
		split("0.012 0.015 0.02 0.025 0.032 0.045", RK, " ")
		for (i = 1; i <= 6; i++) {
			r = RK[i]
			if (r < 0.015)
				row("kernel", "film", "manybody", "symplectic", 0.01, 0.001, r, "nan", "failed", "clustering", 2.2,
					0.061, 0.008, "film_stress", 0.1, 20, 1e6, 0.27, 0.41, 0, 0, 0, 1, "nan", "nan", "kernel/res" r)
			else
				row("kernel", "film", "manybody", "symplectic", 0.01, 0.001, r, "nan", "ok", "none", "nan",
					0.1 * (1 + 0.5 * (r - 0.032)), 0.001, "film_stress", 0.1, 40 * (r / 0.032) ^ 2, 2e6, 0.62 + 8 * (r - 0.015),
					0.09 - 1.5 * (r - 0.015), 0, 0, 0, 1, "nan", "nan", "kernel/res" r)
		}
		# resolution: sigma = s_inf + C l0^1.5 per scene (an order the report must find)
		split("film drop_rest drop_osc", S, " ")
		sinf["film"] = 0.1; sinf["drop_rest"] = 0.097; sinf["drop_osc"] = 0.103
		cc["film"] = 20; cc["drop_rest"] = -25; cc["drop_osc"] = 40
		split("0.02 0.01 0.005 0.0025", L, " ")
		for (j = 1; j <= 3; j++)
			for (i = 1; i <= 4; i++) {
				sc = S[j]; l0 = L[i]
				s = sinf[sc] + cc[sc] * l0 ^ 1.5
				row("resolution", sc, "manybody", "symplectic", l0, 0.001 * l0 / 0.01, 3.2 * l0, sc == "film" ? "nan" : 0.3,
					"ok", "none", "nan", s, 0.0005, sc == "film" ? "film_stress" : sc == "drop_rest" ? "laplace" : "period",
					sinf["film"] + cc["film"] * l0 ^ 1.5, 30 * (0.01 / l0) ^ 3, 1e6 * (0.01 / l0) ^ 3, 0.8, 0.05, 0.01, 1e-13, 0, 0.99,
					"nan", "nan", "resolution/" sc "_" l0)
			}
	}' > "$D/methods.csv"

# series.csv of the runs the figures read: the largest bulk drops (area shrinking to
# area_ratio) and the momentum runs (|P - P0| growing to mom_drift M U)
series() { # series DIR AMIN DRIFT U
	mkdir -p "$D/$1"
	awk -v amin="$2" -v drift="$3" -v U="$4" -v note="$note" 'BEGIN {
		print note
		print "t,ekin,etotal,px,py,rx,ry,xc,yc,dmin"
		M = 0.2827; T = 2
		for (k = 0; k <= 40; k++) {
			t = T * k / 40
			a = 1 - (1 - amin) * (1 - exp(-t / 0.4))
			r = 0.3 * sqrt(a)
			dp = drift * M * (U > 0 ? U : 1) * (t / T) * (1 + 0.3 * sin(7 * t))
			printf "%g,%g,%g,%.12g,%.12g,%.8g,%.8g,%g,0,0.8\n", t, 0.001 * exp(-t), 0.02, M * U + dp, 0.5 * dp, r, r, U * t
		}
	}' > "$D/$1/series.csv"
}
for m in manybody pairwise tm csf; do
	case $m in manybody) a=0.995 d=2e-13 ;; pairwise) a=0.93 d=3e-13 ;; tm) a=0.86 d=4e-6 ;; csf) a=0.98 d=6e-3 ;; esac
	series "bulk/${m}_R0.3" $a $d 0
	series "momentum/${m}_drop_osc" 0.99 $d 0
	series "momentum/${m}_drop_move" 0.99 "$(awk -v d=$d 'BEGIN { print 2 * d }')" 0.5
done
