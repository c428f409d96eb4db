#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# The drops' states (docs/findings.md). Each run folder DIR/R<R>_s<seed> (make
# study-drop-states: verify/capillary_pressure.ini at one radius, seeds 1 to 9) gives one
# row of DIR/drop_states.csv, averaged over the last 1.0 like the judge: the surface
# particles n_surf, n_surf / (2 pi R), P_mech R and (E_s + E_P) / (2 pi R), with
# R = sqrt(N l0^2 / pi) (N from run.json, l0 from the run's case.txt). A summary per
# surface count goes to drop_states.txt: if the stress follows the surface's density,
# P_mech R falls as the count rises. The analysis is `vv states drop` (verify/vv_states.c).
# Usage: drop_states.sh BUILD DIR
set -e
"$1/vv" states drop "$2"
