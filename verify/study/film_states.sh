#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# The film's states (docs/findings.md). Each run folder DIR/<protocol>_s<seed>
# (make study-film-states: verify/film.ini to t = 10, seeds 1 to 8, with the settling
# protocol ("settle") and without it ("none", lambda = 100 throughout)) gives one row of
# DIR/film_states.csv: its surface stress and energy per length (L_x from the run's
# case.txt) over [1.5, 2.5] and over the last 1.0, and the surface particles on each face
# of final.vtk; a summary per protocol goes to film_states.txt. The analysis is
# `vv states film` (verify/vv_states.c).
# Usage: film_states.sh BUILD DIR
set -e
"$1/vv" states film "$2"
