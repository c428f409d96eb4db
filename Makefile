# SPDX-License-Identifier: GPL-3.0-or-later
# Surface-tension V&V suite: one non-recursive Makefile. Its targets, what each makes and
# what it costs: make help (the '#:' lines near the end of this file).

# the compiler: gcc (Debian's, installed by .ci/deps) unless CC is given; make's own
# default (cc) is not taken
ifeq ($(origin CC),default)
CC      := gcc
endif
B       := build
O       := out
PKGS    := gsl inih mpi
# The user's CFLAGS, CPPFLAGS and LDFLAGS (command line or environment) add to the
# flags the build needs (BUILD_*), they do not replace them; CFLAGS comes last, so
# that its -O wins.
CFLAGS  ?= -O2
BUILD_CFLAGS = -std=c11 -Wall -Wextra -fopenmp -D_POSIX_C_SOURCE=200809L -MMD -MP \
               $(PKG_CFLAGS) -I/usr/include/suitesparse -I/usr/include/hypre $(CPPFLAGS) $(CFLAGS)
BUILD_LDFLAGS = $(BUILD_CFLAGS) $(LDFLAGS)
# The packages' flags are read when a recipe first needs them, never when make parses
# this file: on a fresh machine the packages arrive with the $(B)/.deps stamp, which
# every object depends on (tests/deps_check.sh). Each is read once and kept.
lazy    = $(eval $(1) := $$(shell $(2)))$($(1))
PKG_CFLAGS   = $(call lazy,PKG_CFLAGS,pkg-config --cflags $(PKGS))
PKG_LIBS     = $(call lazy,PKG_LIBS,pkg-config --libs $(PKGS))
BUILD_LIBS   = $(PKG_LIBS) -lHYPRE -lcholmod -lm $(LDLIBS)
CMOCKA       = $(call lazy,CMOCKA,pkg-config --libs cmocka)
RENDER_CFLAGS = $(call lazy,RENDER_CFLAGS,pkg-config --cflags osmesa libpng)
RENDER_LIBS  = $(call lazy,RENDER_LIBS,pkg-config --libs osmesa libpng)
# RUN: a launcher put before every solver run of verify and study, e.g.
# make -j64 verify RUN='srun -n1' (Slurm); empty: runs here (tests/runs_check.sh)
RUN     :=
# the command that installs the missing packages (tests/deps_check.sh replaces it)
DEPS    := sh .ci/deps

.PHONY: all deps test test-sanitize fuzz verify bench study study-settling report clean
.SECONDARY:
all: $(B)/mpf $(B)/render $(B)/vv

# --- packages --------------------------------------------------------------
# A stamp so that the check runs once per build tree; `make deps` forces it.
deps:
	@$(DEPS)
$(B)/.deps: .ci/deps
	@mkdir -p $(B)
	@$(DEPS)
	@touch $@

# --- the solver library and its command --------------------------------------
SOLVER_SRC := $(filter-out solver/mpf.c,$(wildcard solver/*.c))
SOLVER_OBJ := $(SOLVER_SRC:%.c=$(B)/%.o)
$(B)/libsolver.a: $(SOLVER_OBJ)
	$(AR) rcs $@ $^
$(B)/mpf: $(B)/solver/mpf.o $(B)/libsolver.a
	$(CC) $(BUILD_LDFLAGS) -o $@ $^ $(BUILD_LIBS)

# --- the data library: the solver's files read, results written ----------------
# The data flow is solver -> data -> verify -> figures/report: libdata links
# libsolver (case parser, status codes), and verify/, figures/, report/ link libdata.
DATA_SRC := $(wildcard data/*.c)
DATA_OBJ := $(DATA_SRC:%.c=$(B)/%.o)
DATA_LIBS := -ljson-c
$(B)/libdata.a: $(DATA_OBJ)
	$(AR) rcs $@ $^

# --- the V&V harness ----------------------------------------------------------
VERIFY_SRC := $(filter-out verify/vv.c,$(wildcard verify/*.c))
VERIFY_OBJ := $(VERIFY_SRC:%.c=$(B)/%.o)
$(B)/libverify.a: $(VERIFY_OBJ)
	$(AR) rcs $@ $^
$(B)/vv: $(B)/verify/vv.o $(B)/libverify.a $(B)/libdata.a $(B)/libsolver.a
	$(CC) $(BUILD_LDFLAGS) -o $@ $^ $(BUILD_LIBS) $(DATA_LIBS)

# --- the off-screen renderer ---------------------------------------------------
$(B)/figures/%.o: EXTRA_CFLAGS = $(RENDER_CFLAGS)
$(B)/render: $(B)/figures/render.o $(B)/figures/render_io.o $(B)/libdata.a $(B)/libsolver.a
	$(CC) $(BUILD_LDFLAGS) -o $@ $^ $(RENDER_LIBS) $(BUILD_LIBS) $(DATA_LIBS)

# The package stamp is order-only: it is made before the first compile, and a change
# of .ci/deps runs the deps step again without rebuilding every object.
$(B)/%.o: %.c | $(B)/.deps
	@mkdir -p $(dir $@)
	$(CC) $(BUILD_CFLAGS) $(EXTRA_CFLAGS) -Isolver -Idata -Iverify -DSRCDIR=\"$(CURDIR)\" -DBUILDDIR=\"$(abspath $(B))\" -c -o $@ $<

# --- unit tests ----------------------------------------------------------------
TEST_SRC := $(wildcard tests/test_*.c)
TEST_BIN := $(TEST_SRC:tests/%.c=$(B)/tests/%)
$(B)/tests/%: $(B)/tests/%.o $(B)/libverify.a $(B)/libdata.a $(B)/libsolver.a
	$(CC) $(BUILD_LDFLAGS) -o $@ $^ $(BUILD_LIBS) $(DATA_LIBS) $(CMOCKA)

# What the tests need is built by a sub-make with one job per processor (unless make
# already runs with -j), then the tests run, also in parallel (tests/run.sh, TEST_JOBS).
TEST_NEEDS := $(TEST_BIN) $(B)/mpf $(B)/render $(B)/vv
NPROC := $(shell nproc 2> /dev/null || echo 1)
test:
	@$(MAKE) --no-print-directory $(if $(findstring jobserver,$(MAKEFLAGS)),,-j$(NPROC)) test-needs
	@sh tests/run.sh $(B) $(TEST_BIN)
test-needs: $(TEST_NEEDS)
	@:

# --- sanitizers ---
# `make test-sanitize`: make test again in $(B)/san (its own build folder), every
# cmocka suite and every shell check built with AddressSanitizer and
# UndefinedBehaviorSanitizer; any report fails the check it comes from. The leaks
# inside OSMesa itself (about 480 bytes, render_check.sh) are suppressed by
# tests/lsan.supp. In .ci/run.
SAN_FLAGS := -O1 -g -fno-omit-frame-pointer -fsanitize=address,undefined -fno-sanitize-recover=all
.PHONY: test-sanitize
test-sanitize:
	@ASAN_OPTIONS=detect_leaks=1 LSAN_OPTIONS=suppressions=$(CURDIR)/tests/lsan.supp:print_suppressions=0 \
	  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
	  $(MAKE) --no-print-directory B=$(B)/san CFLAGS='$(SAN_FLAGS)' test

# --- fuzzing ---
# `make fuzz`: libFuzzer (clang, with ASan and UBSan) on the readers of ini text, for
# FUZZ_TIME seconds in all (make fuzz FUZZ_TIME=600), half each: the case parser,
# tests/fuzz_case.c, then the harness's [verify] section and the gate's reference
# tables, tests/fuzz_vv.c. Their corpora, $(B)/fuzz/corpus and corpus-vv, grow from
# the seeds verify/*.ini, verify/study/*.ini and reference/*.ini. The text is parsed
# from memory; relative includes resolve into $(B)/fuzz/root (copies of
# reference/*.ini). A crash or a hang (over 10 s) stops it with status 1 and the input
# in $(B)/fuzz/crash-* or timeout-* (fuzz_vv: vv-crash-*, vv-timeout-*); re-run one
# with $(B)/fuzz/fuzz_case FILE (or fuzz_vv). Its packages (clang, libFuzzer) come with
# .ci/deps fuzz.
FUZZ_TIME  := 60
FUZZ_CC    := clang
# tests/fuzz_found: inputs that once failed (a file per finding), replayed by every run
FUZZ_SEEDS := $(wildcard verify/*.ini verify/study/*.ini reference/*.ini tests/fuzz_found/*)
FUZZ_DIR    = $(abspath $(B))/fuzz
$(B)/.deps-fuzz: .ci/deps
	@mkdir -p $(B)
	@$(DEPS) fuzz
	@touch $@
# what each target is built from: the case reader; with it, the harness's readers and
# the methods' registry (vv_bench.c; fuzz_vv.c stands in for the judges it names)
FUZZ_CASE_SRC := solver/case.c solver/case_keys.c solver/status.c
FUZZ_VV_SRC   := verify/vv_case.c verify/vv_table.c verify/vv_bench.c $(FUZZ_CASE_SRC)
FUZZ_HDR      := $(wildcard solver/*.h data/*.h verify/*.h) tests/fuzz.h
$(B)/fuzz/fuzz_case: tests/fuzz_case.c $(FUZZ_CASE_SRC)
$(B)/fuzz/fuzz_vv: tests/fuzz_vv.c $(FUZZ_VV_SRC)
$(B)/fuzz/fuzz_case $(B)/fuzz/fuzz_vv: $(FUZZ_HDR) $(B)/.deps $(B)/.deps-fuzz
	@mkdir -p $(dir $@)
	$(FUZZ_CC) -std=c11 -D_POSIX_C_SOURCE=200809L -g -O1 -fsanitize=fuzzer,address,undefined \
	  -fno-sanitize-recover=all $(PKG_CFLAGS) -Isolver -Idata -Iverify -o $@ $(filter %.c,$^) $(PKG_LIBS)
# one target's run: $(1) its name, $(2) its seconds, $(3) the suffix of its corpus and
# the prefix of its findings
fuzz_run = CASE_FUZZ_ROOT=$(FUZZ_DIR)/root $(B)/fuzz/$(1) -max_total_time=$(2) -timeout=10 \
	  -max_len=8192 -close_fd_mask=2 -print_final_stats=1 -artifact_prefix=$(FUZZ_DIR)/$(3:-%=%-) \
	  $(FUZZ_DIR)/corpus$(3) $(FUZZ_DIR)/seeds
.PHONY: fuzz
fuzz: $(B)/fuzz/fuzz_case $(B)/fuzz/fuzz_vv
	@rm -rf $(FUZZ_DIR)/root $(FUZZ_DIR)/seeds
	@mkdir -p $(FUZZ_DIR)/root/verify $(FUZZ_DIR)/root/reference $(FUZZ_DIR)/seeds $(FUZZ_DIR)/corpus \
	  $(FUZZ_DIR)/corpus-vv
	@cp reference/*.ini $(FUZZ_DIR)/root/reference/
	@for f in $(FUZZ_SEEDS); do cp $$f $(FUZZ_DIR)/seeds/$$(echo $$f | tr / _); done  # verify/film.ini and verify/study/film.ini both
	$(call fuzz_run,fuzz_case,$$(( $(FUZZ_TIME) - $(FUZZ_TIME) / 2 )),)
	$(call fuzz_run,fuzz_vv,$$(( $(FUZZ_TIME) / 2 )),-vv)

# --- report ---
# `make figures`: out/figures/*.png and *.pdf (gnuplot scripts figures/*.gp, particle
# pictures by build/render) from whatever out/results.json and out/runs/ hold;
# `make report`: out/report.pdf (pdflatex of report/report.tex). Both build from any
# state of out/ (missing or failed results show as n/a or in red), so both always run.
# O=DIR points them at another output folder. report-values writes the numbers
# (out/report/values.tex) and the figures' data (out/figures/data/) once for both; the
# two scripts read them.
REPORT_OBJ := $(patsubst %.c,$(B)/%.o,$(wildcard report/*.c))
# libverify: --glance applies the gate (vv_gate.c) to the recorded values
$(B)/report-values: $(REPORT_OBJ) $(B)/libverify.a $(B)/libdata.a $(B)/libsolver.a
	$(CC) $(BUILD_LDFLAGS) -o $@ $^ $(BUILD_LIBS) $(DATA_LIBS)
# The figures' steps: the methods study's analysis where the study has run (a failure
# is said in the report), the report's values and figure data, the figures: figures/prepare.sh
FIGURE_STEPS = sh figures/prepare.sh $(B) $(O)
.PHONY: figures
figures: $(B)/report-values $(B)/render $(B)/vv
	@$(FIGURE_STEPS)
report: figures
	@sh report/build.sh $(B) $(O)
# `make readme`: README.md's result at a glance, the block between its glance markers,
# from reference/gate.ini's recorded values and reference/paper.ini (report/readme.sh)
.PHONY: readme
readme: $(B)/report-values
	@sh report/readme.sh $(B) README.md
# tests/report_check.sh needs the tool
test-needs: $(B)/report-values
# --- end report ---

# --- study ---
# `make study`: the reproduction study, one target per variant so that
# `make -j2 study` runs them side by side; out/study/study.csv, adoption.csv (the adoption
# rule's verdicts) and study.tex collect them.
STUDY_VARIANTS := default implicit_strain full_implicit self_term literal_N0 ps_clip \
                  unclipped_strain reading_S reading_S_full jitter dt_quarter full_implicit_N0 \
                  dt_double dt_x4 full_implicit_dt_x4 res_below_re res_wide self_term_S_full \
                  linear_implicit
STUDY_default          :=
STUDY_implicit_strain  := integrator=implicit_strain
STUDY_full_implicit    := integrator=full_implicit
STUDY_self_term        := ns0_self=yes
STUDY_literal_N0       := normalisation=N0
STUDY_ps_clip          := ps_clip=yes
STUDY_unclipped_strain := strain_clip=no
STUDY_reading_S        := reading=S
STUDY_reading_S_full   := reading=S integrator=full_implicit
STUDY_jitter           := jitter=0.1 seed=2
STUDY_dt_quarter       := dt=0.00025
STUDY_full_implicit_N0 := integrator=full_implicit normalisation=N0
# the linearly implicit step: one Newton step of the full-implicit system (newton = linear)
STUDY_linear_implicit  := integrator=full_implicit newton=linear
# the one combination of open readings whose theory puts the surface energy in the
# paper's band (mpf verify/film.ini --theory --readings, docs/theory.md): the self term
# in rho_s and N_s0, and the reading S of Table 1's two moduli
STUDY_self_term_S_full := ns0_self=yes reading=S integrator=full_implicit
# where methods fail: too-large time steps, bad kernel radii (the paper: r_es > r_e)
STUDY_dt_double        := dt=0.002
STUDY_dt_x4            := dt=0.004
STUDY_full_implicit_dt_x4 := integrator=full_implicit dt=0.004
STUDY_res_below_re     := res=0.012
STUDY_res_wide         := res=0.045
STUDY_ROWS := $(STUDY_VARIANTS:%=$(O)/study/%/row.csv)
$(O)/study/%/row.csv: verify/study/study.sh verify/study/film.ini verify/study/drop.ini reference/table1.ini $(B)/mpf $(B)/vv
	@echo "study: $* ($(STUDY_$*))"
	@RUN="$(RUN)" sh verify/study/study.sh variant $* "$(STUDY_$*)" $(B) $(O)/study
# hypothesis 6: period against amplitude (uses the harness's oscillation fit)
$(O)/study/amplitude/amplitude.csv: verify/study/amplitude.sh verify/droplet_oscillation.ini $(B)/mpf $(B)/vv
	@RUN="$(RUN)" sh verify/study/amplitude.sh $(B) $(O)/study/amplitude
# does the settling protocol change the equilibrium? (one long R = 0.2 run)
.PHONY: study-protocol
study-protocol: $(B)/mpf $(B)/vv
	@RUN='$(RUN)' sh verify/study/protocol.sh $(B) $(O)/runs $(O)/study/protocol
# the film's states (docs/findings.md): verify/film.ini to t = 10, seeds 1 to 8,
# with the settling protocol and without it; one target per run (make -j2), about 150 s each
FILM_STATE_SEEDS := 1 2 3 4 5 6 7 8
FILM_STATES := $(foreach p,settle none,$(FILM_STATE_SEEDS:%=$(O)/study/film_states/$(p)_s%/run.json))
$(O)/study/film_states/settle_s%/run.json: verify/film.ini reference/table1.ini $(B)/mpf
	@rm -rf $(dir $@)
	OMP_NUM_THREADS=1 $(RUN) $(B)/mpf verify/film.ini --out $(dir $@) --quiet --set perturb=1e-09 --set seed=$* --set t_end=10
$(O)/study/film_states/none_s%/run.json: verify/film.ini reference/table1.ini $(B)/mpf
	@rm -rf $(dir $@)
	OMP_NUM_THREADS=1 $(RUN) $(B)/mpf verify/film.ini --out $(dir $@) --quiet --set perturb=1e-09 --set seed=$* --set t_end=10 --set settle_until=0
.PHONY: study-film-states
study-film-states: $(FILM_STATES) $(B)/vv
	@sh verify/study/film_states.sh $(B) $(O)/study/film_states
# the drops' states: the R = 0.3 drop of the capillary-pressure benchmark, seeds 1
# to 9 (1 to 3 are make verify's), about 300 s each
DROP_STATE_SEEDS := 1 2 3 4 5 6 7 8 9
DROP_STATES := $(DROP_STATE_SEEDS:%=$(O)/study/drop_states/R0.3_s%/run.json)
$(O)/study/drop_states/R0.3_s%/run.json: verify/capillary_pressure.ini reference/table1.ini $(B)/mpf
	@rm -rf $(dir $@)
	OMP_NUM_THREADS=1 $(RUN) $(B)/mpf verify/capillary_pressure.ini --out $(dir $@) --quiet --set perturb=1e-09 --set seed=$* --set fluid_disk=0,0,0.3
.PHONY: study-drop-states
study-drop-states: $(DROP_STATES) $(B)/vv
	@sh verify/study/drop_states.sh $(B) $(O)/study/drop_states
# hypothesis 5: sigma against the averaging window, from the full verify's drops
study-settling: $(B)/vv
	@sh verify/study/settling.sh $(B) $(O)/runs $(O)/study/settling
# The methods study (comparison models, stability, resolution, cost):
# verify/study/methods/methods.plan lists the runs; `methods.sh mk` makes them targets
# in $(B)/methods.mk; out/study/methods.csv collects one row per run.
METHODS_MK := $(B)/methods.mk
$(METHODS_MK): verify/study/methods/methods.plan verify/study/methods.sh verify/study/methods/*.ini
	@mkdir -p $(B)
	@sh verify/study/methods.sh mk $(B) $(O)/study > $@.tmp && mv $@.tmp $@
ifneq ($(filter study study-methods,$(MAKECMDGOALS)),)
-include $(METHODS_MK)
endif
.PHONY: study-methods
$(O)/study/methods.csv: $(O)/study/methods/calibration.csv $(METHODS_ROWS) $(B)/vv
	@OMP_NUM_THREADS=1 sh verify/study/methods.sh collect $(B) $(O)/study
study-methods: $(O)/study/methods.csv
# the longest serial chains first (amplitude: three runs in turn; the calibration), so
# that make -j2 fills the other slot with the many short runs
study: $(O)/study/amplitude/amplitude.csv $(O)/study/methods.csv $(STUDY_ROWS) $(B)/vv $(B)/report-values
	@sh verify/study/study.sh table $(B) $(O)/study
	@mkdir -p $(O)/report && cp $(O)/study/study.tex $(O)/report/study.tex
	@column -s, -t < $(O)/study/study.csv | cut -c1-200
# --- end study ---

# --- peers ---
# `make peers`: another code judged (docs/foreign.md, peers/peers.sh): PySPH, installed by
# `.ci/deps peers`, runs its bundled oscillating drop and build/mpf the suite's drop of the
# same size, one after the other, each on PEERS_THREADS threads; PySPH's output is
# converted by peers/pysph_adapter.py and judged by `vv peer`; out/peers/ and the report's
# section "Another code judged" (report-values). Not in verify, test or CI.
PEERS_THREADS := 2
$(B)/.deps-peers: .ci/deps
	@mkdir -p $(B)
	@$(DEPS) peers
	@touch $@
.PHONY: peers
peers: $(B)/.deps-peers $(B)/mpf $(B)/vv $(B)/report-values
	@PEERS_THREADS=$(PEERS_THREADS) sh peers/peers.sh $(B) $(O)
# --- end peers ---

bench: $(B)/mpf $(B)/vv
	@sh verify/bench.sh $(B)
# the cost per particle-step against N, CHOLMOD simplicial and supernodal and AMG (10^3 to 10^5 particles;
# about 40 minutes, most of it AMG at 10^5): a table, and out/bench/scale.dat for gnuplot
.PHONY: bench-scale
bench-scale: $(B)/mpf $(B)/vv
	@mkdir -p $(O)/bench
	@sh verify/bench_scale.sh $(B) $(O)/bench/scale.dat

# --- verify (harness) ---
# `make -j2 verify` runs every benchmark of verify/*.ini and judges them (VV_SUBSET=ci:
# the subset each case file declares). `build/vv plan` writes the runs as targets into
# $(B)/runs-<subset>.mk and their costs into $(B)/runs-<subset>.csv (for the progress
# lines), regenerated when a case or reference file changes; each run
# depends on a stamp of its resolved parameters, so only what changed is re-run.
# `make gate-ci` is the same on the CI subset (.ci/run; give it -j2). One make judges one
# subset, so goals of both kinds in one command are refused (tests/deps_check.sh).
VV_CI_GOALS   := $(filter gate-ci study-error-bars,$(MAKECMDGOALS))
VV_FULL_GOALS := $(filter verify verify-%,$(MAKECMDGOALS))
ifneq ($(and $(VV_CI_GOALS),$(VV_FULL_GOALS)),)
$(error make $(VV_FULL_GOALS) runs the full subset and $(VV_CI_GOALS) the CI subset: one make judges one subset, run them one after the other)
endif
ifneq ($(filter gate-ci,$(MAKECMDGOALS)),)
VV_SUBSET := ci
endif
# `make -j2 study-error-bars` (are the errors of record right?): the CI subset
# for seeds 1 to 9, the same targets as gate-ci's for seeds 1 to 3
ifneq ($(filter study-error-bars,$(MAKECMDGOALS)),)
VV_SUBSET := ci
VV_PLAN_OPTS := --realisations 9
endif
VV_SUBSET ?= full
VV_CASES  := $(wildcard verify/*.ini)
VV_MK     := $(B)/runs-$(VV_SUBSET)$(if $(VV_PLAN_OPTS),-r9).mk
# the plan's runs and their costs in particle-steps, data for the progress lines (vv progress)
VV_COSTS  := $(VV_MK:.mk=.csv)
$(VV_MK): $(VV_CASES) $(wildcard reference/*.ini) $(B)/vv
	$(B)/vv plan $(VV_CASES) --subset $(VV_SUBSET) --runs $(O)/runs --stamps $(B)/stamps --costs $(VV_COSTS) $(VV_PLAN_OPTS) > $@.tmp
	@mv $@.tmp $@
ifneq ($(filter verify verify-% gate-ci study-error-bars,$(MAKECMDGOALS)),)
-include $(VV_MK)
endif
# Judged in three independent sets (seeds 1-3, 4-6, 7-9); `vv coverage` sets the scatter
# between the sets against the errors they report (out/study/error_bars/coverage.csv)
.PHONY: study-error-bars
study-error-bars: $(B)/vv $(VV_RUNS)
	@sh verify/study/error_bars.sh $(B) $(O)/runs $(O)/study/error_bars
.PHONY: gate-ci
# The report is written after the judgement whatever it says (a failed gate shows in
# red on page one); the judge's exit status is the target's.
verify: $(B)/vv $(VV_RUNS) $(B)/report-values $(B)/render
	@st=0; $(B)/vv judge $(VV_CASES) --subset $(VV_SUBSET) --runs $(O)/runs --out $(O)/results.json || st=$$?; \
	$(FIGURE_STEPS) && sh report/build.sh $(B) $(O) || { [ $$st -ne 0 ] || st=1; }; \
	[ -f $(O)/report.pdf ] && echo "verify: $(O)/report.pdf, $(O)/results.json"; exit $$st
gate-ci: verify
# The gate's power and its false alarms (docs/gate.md): the CI subset with a = 0.0095 and
# 0.0105 (must fail) and with harmless rebuilds (must pass), each judged against gate.ini
.PHONY: redraws
redraws: $(B)/vv
	@sh verify/redraws.sh
# --- end verify ---

clean:
	rm -rf $(B) $(O)

# --- help ---
# `make help` prints the '#:' lines below: every target a user runs, one line each, with
# its cost on the 2-core machine (measured; the README's quick start quotes the same).
# tests/help_check.sh fails when a .PHONY target, or one the README or docs/ tell users
# to run, is missing here.
#: Targets (costs on the 2-core machine; -j2 runs two solver runs side by side):
#:   make, make all        build build/mpf, build/vv, build/render: under half a minute from clean
#:   make deps             install the missing Debian packages (.ci/deps): seconds when none is missing
#:   make help             this list
#:   make test             unit tests (cmocka) and the fast shell checks: about 1 min
#:   make test-sanitize    make test again built with ASan and UBSan in build/san (in .ci/run,
#:                         deps, test, test-sanitize and fuzz take about 4 min together)
#:   make fuzz             libFuzzer on the case parser and the harness's ini readers for
#:                         FUZZ_TIME seconds (60) in all, after a clang build
#:   make -j2 gate-ci      the CI subset (16 runs), judged against reference/gate.ini, with
#:                         out/results.json and out/report.pdf: about 12 min (.ci/run: 15 min)
#:   make -j2 verify       the full benchmarks (25 runs), judged, out/results.json, out/report.pdf:
#:                         71 to 75 min
#:   make redraws          the gate's power and false alarms: the CI subset with a changed by 5% either
#:                         way and with four harmless rebuilds (verify/redraws.sh): about 80 min
#:   make verify-CASE      one benchmark's runs, judged into out/results-CASE.json; CASE is
#:                         droplet_oscillation, capillary_pressure, capillary_rise or film
#:   make figures          out/figures/ from whatever out/ holds: under a minute
#:   make report           out/figures/ and out/report.pdf from whatever out/ holds: under a minute
#:   make readme           README.md's result at a glance, from reference/gate.ini and paper.ini: seconds
#:   make bench            the solver configurations on the paper's drop, 300 steps each: about 2 min
#:   make bench-scale      cost per particle-step against N, 10^3 to 10^5 particles: about 40 min
#:   make -j2 study        the reproduction variants and the methods study, out/study/: 56 min
#:   make -j2 study-methods  the methods study alone (comparison models, dt, r_es, l0): 31 min
#:   make study-protocol   one R = 0.2 drop without the settling protocol, to t = 8: a few minutes
#:   make study-settling   sigma against the averaging window, from drops run to t = 8: seconds
#:   make -j2 study-film-states  the film to t = 10, seeds 1 to 8, with and without settling: about 20 min
#:   make -j2 study-drop-states  the R = 0.3 drop of the capillary pressure, seeds 1 to 9: about 25 min
#:   make -j2 study-error-bars   the CI subset for seeds 1 to 9, judged in three sets: about
#:                         50 min beyond gate-ci's runs
#:   make peers            another code judged: PySPH's oscillating drop (installs python3-pysph) beside
#:                         the suite's drop of its size, judged into out/peers/: 16 min on 2 idle cores
#:   make format           clang-format (.clang-format) over the C sources, in place: seconds
#:   make format-check     exit 1 where clang-format would change a C source: seconds
#:   make clean            remove build/ and out/
#: Variables: B=DIR and O=DIR (the build and output folders), RUN='LAUNCHER' (put before every
#:   solver run, e.g. RUN='srun -n1 -c1 --exclusive'), CC (default gcc), CFLAGS, CPPFLAGS, LDFLAGS, LDLIBS (added to
#:   the build's own; CFLAGS replaces the default -O2), FUZZ_TIME, VV_SUBSET (full or ci),
#:   PEERS_THREADS (make peers: the threads of each code, default 2).
# --- formatting: the C sources by .clang-format (clang-format 14, Debian 12's) ---
.PHONY: format format-check
format:
	@clang-format -i $$(git ls-files '*.c' '*.h')
format-check:
	@clang-format --dry-run --Werror $$(git ls-files '*.c' '*.h') && echo "format: every C source as .clang-format says"

.PHONY: help
help:
	@sed -n 's/^#: \{0,1\}//p' $(firstword $(MAKEFILE_LIST))

-include $(shell find $(B) -name '*.d' 2>/dev/null)
