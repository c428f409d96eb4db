#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# study.csv -> the LaTeX table of the report's "Reproducing the paper" section, with a
# verdict per row by docs/model.md's adoption rule (fixed before looking at sigma): no
# energy growth (rise of E_mech + dissipated below 1% of E_mech(0)), no clustering
# (dmin >= 0.5 l0); among those the best mutual agreement of the sigma measures.
cat <<TEX
\\begin{table}[H]\\centering\\footnotesize
\\caption{Reproduction study: each row a reading or [choice] of docs/model.md (settings in
\\texttt{out/study/study.csv}). Film: flat periodic (10) film, 5 time units; drop: the
\$R=0.1\$ drop at rest, 4 time units; values averaged over the last 1.0. \`\`budget ok'':
E\$_\\mathrm{mech}\$ + dissipated never rose by more than 1\\% of E\$_\\mathrm{mech}(0)\$ in
either run; dmin in \$l_0\$ (film/drop); rise: largest rise over E\$_\\mathrm{mech}(0)\$
(film/drop). The paper's sigma: 0.037 to 0.044.}
\\begin{tabular}{lrrrrrlll}\\toprule
variant & \\multicolumn{2}{c}{film} & \\multicolumn{3}{c}{drop \$P R\$} & budget & dmin & rise\\\\
 & energy & stress & Eq.~(6) & virial & layer & ok & & \\\\\\midrule
TEX
awk -F, 'NR == 1 { next }
  { gsub(/"/, "", $2); v = $1; gsub(/_/, "\\_", v); s = $2; gsub(/_/, "\\_", s)
    if ($2 ~ /failed/) v = v " (run failed)"
    ok_e = ($8 < 0.01 && $9 < 0.01) ? "yes" : "no"; ok_c = ($10 >= 0.5 && $11 >= 0.5) ? "yes" : "no"
    printf "%s & %s & %s & %s & %s & %s & %s & %s/%s & %s/%s \\\\\n", v, $3, $4, $5, $6, $7, ok_e, $10, $11, $8, $9 }' "$1"
cat <<TEX
\\bottomrule\\end{tabular}\\end{table}
TEX
# The conclusions, citing rows; every number is read from study.csv.
awk -F, 'NR > 1 { for (c = 3; c <= 11; c++) v[$1, c] = $c; have[$1] = 1; bad[$1] = ($2 ~ /failed/) }
  function st(r) { return !(r in have) ? "not run" : bad[r] ? "fails" : "runs" }
  function g(r, c) { return (r in have) ? sprintf("%.3g", v[r, c]) : "n/a" }
  END {
    print "\\paragraph{Conclusions.}"
    printf "(1) Surface stress is not surface energy: the relaxed film of the default reading has a surface energy of %s but a surface stress of %s per unit length (row default). ", g("default",3), g("default",4)
    printf "(2) The paper'"'"'s capillary measure, the interior mean of the Eq.~(6) pressure, overstates the mechanical pressure of a relaxed drop: at $R=0.1$, $P R$ is %s from Eq.~(6) but %s from the virial. In the disordered bulk of a relaxed drop the many-body force does not vanish (the wide $W_s$ kernel sees a density deficit where the short $W$ kernel sees compression), so Eq.~(6) omits a tension carried by $P_s$; the mechanical value agrees with the film stress to within %s\\%%. ", g("default",5), g("default",6), ("default" in have) ? sprintf("%.0f", 100 * (v["default",6] / v["default",4] - 1)) : "n/a"
    printf "(3) The energy created by the explicit strain term (budget rise %s and %s of $E_\\mathrm{mech}(0)$, film and drop) falls to %s and %s at $\\Delta t/4$ (row dt\\_quarter) and vanishes with the full-implicit step (row full\\_implicit: %s and %s), which leaves the sigma measures where they were (film stress %s, drop %s and %s): the time integrator fixes the energy claim but not sigma. ", g("default",8), g("default",9), g("dt_quarter",8), g("dt_quarter",9), g("full_implicit",8), g("full_implicit",9), g("full_implicit",4), g("full_implicit",5), g("full_implicit",6)
    printf "(4) The literal normalisation $w=W/N_0$ scales the reported Eq.~(6) pressure by $N_0/M_0=0.414$ (drop %s against a virial %s) and multiplies the energy creation (rise %s). ", g("literal_N0",5), g("literal_N0",6), g("literal_N0",8)
    printf "(5) Reading S clusters under the symplectic step (dmin %s and %s $l_0$) and, full-implicit, does not cluster (%s, %s) but its drops cannot settle: the compression relaxes on $\\lambda/\\kappa = 100$ time units, so their Eq.~(6) pressure (%s) is mostly bulk-viscous. ", g("reading_S",10), g("reading_S",11), g("reading_S_full",10), g("reading_S_full",11), g("reading_S_full",5)
    printf "(6) A disordered start (row jitter) changes nothing (%s, %s, %s); the self term scales every measure by about $(9.68/10.68)^2$ (film stress %s). ", g("jitter",4), g("jitter",5), g("jitter",6), g("self_term",4)
    printf "(7) Where it breaks: at $\\Delta t = 0.002$ the default %s but creates %s and %s times $E_\\mathrm{mech}(0)$ and its film stress falls to %s; at $\\Delta t = 0.004$ it %s, and so does the full-implicit step (%s: the indefinite Newton system defeats CR); $r_{es} = 0.012 < r_e$ %s (the surface model'"'"'s explicit limit falls below $\\Delta t$), as the paper warns; a wider $r_{es} = 0.045$ %s (film stress %s, drop virial %s). ", st("dt_double"), g("dt_double",8), g("dt_double",9), g("dt_double",4), st("dt_x4"), st("full_implicit_dt_x4"), st("res_below_re"), st("res_wide"), g("res_wide",4), g("res_wide",6)
    printf "No reading or convention tested brings the mechanically consistent measures (film stress, drop virial) into the paper'"'"'s 0.037--0.044: they stay near 0.1, two to three times the paper'"'"'s values.\n"
  }' "$1"
# Hypotheses 6 and 5, when their experiments have run (out/study/amplitude, settling).
dir=$(dirname "$1")
if [ -f "$dir/amplitude/amplitude.csv" ]; then
  awk -F, 'NR > 1 && $2 != "" { s = s sprintf("%s%s at strain rate %s (period %.3g)", n++ ? ", " : "", sprintf("%.3g", $2), $1, $3) }
    END { if (n) printf "\\par (8) Amplitude (hypothesis 6): the oscillation gives sigma %s, one realisation each, fit over $[3, 6]$: no trend beyond the realisation spread, so small amplitude does not bring the period towards the 2.0 that the paper'"'"'s 0.044 implies.\n", s }' "$dir/amplitude/amplitude.csv"
fi
if [ -f "$dir/settling/settling.csv" ]; then
  awk -F, 'NR > 1 { if (!($1 in seen)) { seen[$1] = 1; ord[++m] = $1 } sg[$1, $2] = $3; ic[$1, $2] = $4 }
    END { for (q = 1; q <= m; q++) { w = ord[q]
            s = s sprintf("%s$[%d, %d]$: %.3g, intercept %.3g (Eq.~(6)); %.3g, intercept %.3g (virial)", q > 1 ? "; " : "", w - 1, w, sg[w, "Eq6"], ic[w, "Eq6"], sg[w, "virial"], ic[w, "virial"]) }
          if (m) printf "\\par (9) Settling (hypothesis 5): the capillary-pressure sigma of the full run against the averaging window (unweighted line over all radii and realisations): %s.\n", s }' "$dir/settling/settling.csv"
fi
