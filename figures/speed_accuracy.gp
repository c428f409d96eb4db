# SPDX-License-Identifier: GPL-3.0-or-later
# Speed against accuracy, 6: wall time against the relative error
# |sigma/sigma_th - 1| (sigma_th: the surface stress of the model's reconstructed flat face
# for the run's parameters, vv methods) of every run of a model with an energy, one point
# per setting and scene, markers by model; the paper's setting circled; the Pareto front (the cheapest run for a given
# error) as a staircase. Data: data/speed_accuracy.dat (a block per model),
# data/speed_pareto.dat, data/speed_paper.dat, data/speed_accuracy.gp.
load style
load data.'/speed_accuracy.gp'
file = data.'/speed_accuracy.dat'
set logscale xy
set format x '10^{%T}'
set format y '10^{%T}'
set xlabel 'wall time [s]'
set ylabel '|{/Symbol s} / {/Symbol s}_{th} - 1|'
set key outside right top noenhanced
array PT[6] = [7, 5, 9, 11, 13, 3]
cmd = "plot for [i=1:nmodel] file index i-1 using 1:2 with points pt PT[(i-1)%6+1] ps 0.9 lc rgb C[i] title value(sprintf('model%d', i))"
if (system('test -s '.data.'/speed_pareto.dat && echo 1') eq '1') cmd = cmd.", data.'/speed_pareto.dat' using 1:2 with steps lw 1.3 lc rgb C[7] title 'Pareto front'"
if (system('grep -qv \"^#\" '.data.'/speed_paper.dat 2>/dev/null && echo 1') eq '1') cmd = cmd.", data.'/speed_paper.dat' using 1:2 with points pt 6 ps 2.2 lw 1.5 lc rgb C[7] title 'paper setting'"
eval cmd
