# Surface-tension V&V suite: one non-recursive Makefile.
#   make          build build/libsolver.a, build/mpf and the tools
#   make test     unit tests (cmocka) and fast checks
#   make verify   the paper's benchmarks, the gate, out/results.json, out/report.pdf
#   make bench    speed figures (medians of several runs)
#   make deps     install missing Debian packages (called by the targets above)

CC      ?= gcc
B       := build
O       := out
PKGS    := gsl inih mpi
CFLAGS  ?= -O2
CFLAGS  += -std=c11 -Wall -Wextra -fopenmp -D_POSIX_C_SOURCE=200809L -MMD -MP
CFLAGS  += $(shell pkg-config --cflags $(PKGS) 2>/dev/null) -I/usr/include/suitesparse -I/usr/include/hypre
LDLIBS  := $(shell pkg-config --libs $(PKGS) 2>/dev/null) -lHYPRE -lcholmod -lm
CMOCKA  := $(shell pkg-config --libs cmocka 2>/dev/null)

.PHONY: all deps test verify bench study study-settling report clean
.SECONDARY:
all: $(B)/mpf $(B)/render $(B)/vv

# --- packages --------------------------------------------------------------
# A stamp so that the check runs once per build tree; `make deps` forces it.
deps:
	@sh .ci/deps
$(B)/.deps: .ci/deps
	@mkdir -p $(B)
	@sh .ci/deps
	@touch $@

# --- the solver library and its command --------------------------------------
SOLVER_SRC := $(filter-out solver/mpf.c,$(wildcard solver/*.c))
SOLVER_OBJ := $(SOLVER_SRC:%.c=$(B)/%.o)
$(B)/libsolver.a: $(SOLVER_OBJ)
	$(AR) rcs $@ $^
$(B)/mpf: $(B)/solver/mpf.o $(B)/libsolver.a
	$(CC) $(CFLAGS) -o $@ $^ $(LDLIBS)

# --- the V&V harness ----------------------------------------------------------
VERIFY_SRC := $(filter-out verify/vv.c,$(wildcard verify/*.c))
VERIFY_OBJ := $(VERIFY_SRC:%.c=$(B)/%.o)
$(B)/libverify.a: $(VERIFY_OBJ)
	$(AR) rcs $@ $^
$(B)/vv: $(B)/verify/vv.o $(B)/libverify.a $(B)/libsolver.a
	$(CC) $(CFLAGS) -o $@ $^ $(LDLIBS)

# --- the off-screen renderer ---------------------------------------------------
$(B)/figures/%.o: CFLAGS += $(shell pkg-config --cflags osmesa libpng 2>/dev/null)
$(B)/render: $(B)/figures/render.o
	$(CC) $(CFLAGS) -o $@ $^ $(shell pkg-config --libs osmesa libpng 2>/dev/null) -lm

$(B)/%.o: %.c $(B)/.deps
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS) -Isolver -Iverify -DSRCDIR=\"$(CURDIR)\" -c -o $@ $<

# --- unit tests ----------------------------------------------------------------
TEST_SRC := $(wildcard tests/test_*.c)
TEST_BIN := $(TEST_SRC:tests/%.c=$(B)/tests/%)
$(B)/tests/%: $(B)/tests/%.o $(B)/libverify.a $(B)/libsolver.a
	$(CC) $(CFLAGS) -o $@ $^ $(LDLIBS) $(CMOCKA)

test: $(TEST_BIN) $(B)/mpf $(B)/render
	@sh tests/run.sh $(TEST_BIN)

# --- report ---
# `make figures`: out/figures/*.png and *.pdf (gnuplot scripts figures/*.gp, particle
# pictures by build/render) from whatever out/results.json and out/runs/ hold;
# `make report`: out/report.pdf (pdflatex of report/report.tex). Both build from any
# state of out/ (missing or failed results show as n/a or in red), so both always run.
# O=DIR points them at another output folder.
$(B)/report-values: $(B)/report/values.o
	$(CC) $(CFLAGS) -o $@ $^ -ljson-c -lm
.PHONY: figures
figures: $(B)/report-values $(B)/render
	@sh figures/figures.sh $(B) $(O)
report: figures
	@sh report/build.sh $(B) $(O)
# tests/report_check.sh needs the tool
test: $(B)/report-values
# --- end report ---

# --- study ---
# `make study`: the reproduction study (issue 4), one target per variant so that
# `make -j2 study` runs them side by side; out/study/study.csv and study.tex collect them.
STUDY_VARIANTS := default implicit_strain full_implicit self_term literal_N0 ps_clip \
                  unclipped_strain reading_S reading_S_full jitter dt_quarter full_implicit_N0 \
                  dt_double dt_x4 full_implicit_dt_x4 res_below_re res_wide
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
# where methods fail: too-large time steps, bad kernel radii (the paper: r_es > r_e)
STUDY_dt_double        := dt=0.002
STUDY_dt_x4            := dt=0.004
STUDY_full_implicit_dt_x4 := integrator=full_implicit dt=0.004
STUDY_res_below_re     := res=0.012
STUDY_res_wide         := res=0.045
STUDY_ROWS := $(STUDY_VARIANTS:%=$(O)/study/%/row.csv)
$(O)/study/%/row.csv: verify/study/study.sh verify/study/film.ini verify/study/drop.ini reference/table1.ini $(B)/mpf
	@echo "study: $* ($(STUDY_$*))"
	@sh verify/study/study.sh variant $* "$(STUDY_$*)" $(B) $(O)/study
# hypothesis 6: period against amplitude (uses the harness's oscillation fit)
$(O)/study/amplitude/amplitude.csv: verify/study/amplitude.sh verify/droplet_oscillation.ini $(B)/mpf $(B)/vv
	@sh verify/study/amplitude.sh $(B) $(O)/study/amplitude
# hypothesis 5: sigma against the averaging window, from the full verify's drops
study-settling: $(B)/mpf
	@sh verify/study/settling.sh $(O)/runs $(O)/study/settling
study: $(STUDY_ROWS) $(O)/study/amplitude/amplitude.csv verify/study/study_tex.sh
	@sh verify/study/study.sh table $(O)/study
	@mkdir -p $(O)/report && cp $(O)/study/study.tex $(O)/report/study.tex
	@column -s, -t < $(O)/study/study.csv | cut -c1-200
# --- end study ---

bench: $(B)/mpf
	@sh verify/bench.sh $(B)

# --- verify (harness) ---
# `make -j2 verify` runs every benchmark of verify/*.ini and judges them (VV_SUBSET=ci:
# the subset each case file declares). `build/vv plan` writes the runs as targets into
# $(B)/runs-<subset>.mk, regenerated when a case or reference file changes; each run
# depends on a stamp of its resolved parameters, so only what changed is re-run.
# `make gate-ci` is the same on the CI subset (.ci/run; give it -j2).
ifneq ($(filter gate-ci,$(MAKECMDGOALS)),)
VV_SUBSET := ci
endif
VV_SUBSET ?= full
VV_CASES  := $(wildcard verify/*.ini)
VV_MK     := $(B)/runs-$(VV_SUBSET).mk
$(VV_MK): $(VV_CASES) $(wildcard reference/*.ini) $(B)/vv
	$(B)/vv plan $(VV_CASES) --subset $(VV_SUBSET) --runs $(O)/runs --stamps $(B)/stamps > $@.tmp
	@mv $@.tmp $@
ifneq ($(filter verify verify-% gate-ci,$(MAKECMDGOALS)),)
-include $(VV_MK)
endif
.PHONY: gate-ci
# The report is written after the judgement whatever it says (a failed gate shows in
# red on page one); the judge's exit status is the target's.
verify: $(B)/vv $(VV_RUNS) $(B)/report-values $(B)/render
	@st=0; $(B)/vv judge $(VV_CASES) --subset $(VV_SUBSET) --runs $(O)/runs --out $(O)/results.json || st=$$?; \
	sh figures/figures.sh $(B) $(O) && sh report/build.sh $(B) $(O) || { [ $$st -ne 0 ] || st=1; }; \
	[ -f $(O)/report.pdf ] && echo "verify: $(O)/report.pdf, $(O)/results.json"; exit $$st
gate-ci: verify
# --- end verify ---

clean:
	rm -rf $(B) $(O)

-include $(shell find $(B) -name '*.d' 2>/dev/null)
