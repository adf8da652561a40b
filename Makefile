# turf: the build graph (GNU make). See README.md; docs/layout.md says what
# each folder holds.
#
#   make               host build: the core, the reference, host I/O, the simulator,
#                      the experiments (libturf*.a) and the turf CLI
#   make check         the quick loop: sizes, the CLI's contract, the host suite, a qemu subset
#   make test          everything: purity, the cycle counter's self-test, sizes, the CLI's
#                      contract, the target program, install + pkg-config, the memory report,
#                      the fuzz targets, then GoogleTest on the host, under qemu-user for
#                      mipsel and mips, and under the sanitizers; ends "N passed, M failed"
#   make check-core    core purity: no heap, libm, libgcc helpers, FPU, constructors, globals
#   make bench         Google Benchmark on the host and, under qemu, for mipsel
#   make cycles        the cycle counter's self-test and the VR4300 cycle report
#   make size          the core's memory on the target against its budgets
#   make install PREFIX=DIR [TARGET=host|mipsel|mips], make uninstall (same variables)
#   make demo          the main job (tools/demo)
#   make accuracy, make experiments, make plots, make pictures
#                      the campaigns (tools/), results and figures in build/
#   make soak, make faults
#                      reliability (docs/reliability.md): the two-hour soak, faults in the loop
#   make docs-check    the docs' results tables against the campaigns; make docs writes them
#   make numerics-table  the markdown table of docs/numerics.md (errors and cycles)
#
# Out-of-tree builds in build/host, build/mipsel, build/mips, build/asan,
# build/fuzz; incremental (dependency files from -MMD). What a target needs
# is installed on first use by toolchain/setup.

.DEFAULT_GOAL := all
SHELL := /bin/bash
# Builds run on every core (a -j on the command line wins); the checks of
# `make test` still run one after the other, in its one recipe.
MAKEFLAGS += -j$(shell nproc)
ARCHS := host mipsel mips asan fuzz
# The test suite runs on these (fuzz builds only the fuzz targets).
TEST_ARCHS := host mipsel mips asan
include toolchain/host.mk toolchain/mipsel.mk toolchain/mips.mk toolchain/asan.mk toolchain/fuzz.mk

GTEST_DIR := /usr/src/googletest/googletest
CXXSTD := -std=c++17
WARNINGS := -Wall -Wextra -Wconversion -Wshadow -Wdouble-promotion -Werror
# The embedded core: integers only, no exceptions, no RTTI, no unwind tables;
# no memset/memcpy calls made up from loops (it calls nothing outside itself);
# a section a function and a datum, so that a program linked with
# --gc-sections keeps only what it calls (docs/embedding.md, "Code").
CORE_CXXFLAGS := $(CXXSTD) -O2 $(WARNINGS) -fno-exceptions -fno-rtti \
  -fno-asynchronous-unwind-tables -fno-threadsafe-statics -fno-tree-loop-distribute-patterns \
  -ffunction-sections -fdata-sections -Iinclude -Isrc
# Everything else (reference, tests, CLI, benchmarks): the standard library allowed.
SIDE_CXXFLAGS := $(CXXSTD) -O2 $(WARNINGS) -Iinclude -Isrc -isystem $(GTEST_DIR)/include
GTEST_CXXFLAGS := $(CXXSTD) -O2 -isystem $(GTEST_DIR)/include -I$(GTEST_DIR)

CORE_SRC := $(sort $(wildcard src/core/*.cpp src/core/*/*.cpp))
REF_SRC := $(sort $(wildcard src/reference/*.cpp))
# Host I/O: JSON, files, frame files. Pictures (libpng) only in the host's CLI.
PNG_SRC := src/host/png.cpp src/eval/pictures.cpp src/eval/field_picture.cpp
HOST_SRC := $(filter-out $(PNG_SRC),$(sort $(wildcard src/host/*.cpp)))
SIM_SRC := $(sort $(wildcard src/sim/*.cpp))
EVAL_SRC := $(filter-out $(PNG_SRC),$(sort $(wildcard src/eval/*.cpp)))
TEST_SRC := $(sort $(wildcard tests/*.cpp))
CLI_SRC := $(sort $(wildcard src/cli/*.cpp))
BENCH_SRC := $(sort $(wildcard bench/bench_*.cpp))
PURITY_SRC := $(sort $(wildcard tests/purity/*.cpp))

objs = $(patsubst %.cpp,build/$(1)/%.o,$(2))
# Order-only prerequisite that installs what an arch needs (toolchain/setup).
setup_for = $(if $(SETUP_$(1)),setup-$(SETUP_$(1)))

.PHONY: all test check asan fuzz setup-fuzz check-core corpus size install uninstall bench cycles cycles-selftest demo experiments soak faults \
  accuracy docs docs-check numerics-table plots pictures clean \
  setup-gtest setup-cross setup-bench setup-plots setup-host
all: $(HOST_LIBS_host) build/host/turf

setup-gtest:
	@toolchain/setup gtest
setup-cross: | setup-gtest
	@toolchain/setup cross
setup-bench: | setup-cross
	@toolchain/setup bench

# ------------------------------------------------------------ per-arch rules
# Objects depend on the files that set their flags, so a flag change rebuilds.
$(foreach a,$(ARCHS),$(eval FLAG_FILES_$(a) := Makefile toolchain/$(a).mk $(if $(filter mips mipsel,$(a)),toolchain/mips-family.mk)))

define arch_rules
build/$(1)/src/core/%.o: src/core/%.cpp $$(FLAG_FILES_$(1)) | $(call setup_for,$(1))
	@mkdir -p $$(@D)
	$$(CXX_$(1)) $$(TARGET_FLAGS_$(1)) $$(filter-out $$(CORE_DROP_$(1)),$$(CORE_CXXFLAGS)) $$(CORE_FLAGS_$(1)) $$(WARN_FLAGS_$(1)) \
	  -MMD -MP -c $$< -o $$@

build/$(1)/tests/purity/%.o: tests/purity/%.cpp $$(FLAG_FILES_$(1)) | $(call setup_for,$(1))
	@mkdir -p $$(@D)
	$$(CXX_$(1)) $$(TARGET_FLAGS_$(1)) $$(CORE_CXXFLAGS) $$(CORE_FLAGS_$(1)) -c $$< -o $$@

build/$(1)/%.o: %.cpp $$(FLAG_FILES_$(1)) | $(call setup_for,$(1))
	@mkdir -p $$(@D)
	$$(CXX_$(1)) $$(TARGET_FLAGS_$(1)) $$(SIDE_CXXFLAGS) $$(WARN_FLAGS_$(1)) -MMD -MP -c $$< -o $$@

build/$(1)/libturf.a: $(call objs,$(1),$(CORE_SRC))
build/$(1)/libturf_ref.a: $(call objs,$(1),$(REF_SRC))
build/$(1)/libturf_host.a: $(call objs,$(1),$(HOST_SRC))
build/$(1)/libturf_sim.a: $(call objs,$(1),$(SIM_SRC))
build/$(1)/libturf_eval.a: $(call objs,$(1),$(EVAL_SRC))
build/$(1)/libturf.a build/$(1)/libturf_ref.a build/$(1)/libturf_host.a build/$(1)/libturf_sim.a build/$(1)/libturf_eval.a:
	@rm -f $$@
	$$(AR_$(1)) rcs $$@ $$^

build/$(1)/gtest/%.o: $(GTEST_DIR)/src/%.cc $$(FLAG_FILES_$(1)) | $(call setup_for,$(1))
	@mkdir -p $$(@D)
	$$(CXX_$(1)) $$(TARGET_FLAGS_$(1)) $(GTEST_CXXFLAGS) -c $$< -o $$@

build/$(1)/turf_tests: $(call objs,$(1),$(TEST_SRC)) $$(HOST_LIBS_$(1)) \
    build/$(1)/gtest/gtest-all.o build/$(1)/gtest/gtest_main.o
	$$(CXX_$(1)) $$(TARGET_FLAGS_$(1)) -o $$@ $$^ $$(LDFLAGS_$(1)) -pthread

-include $(patsubst %.o,%.d,$(call objs,$(1),$(CORE_SRC) $(REF_SRC) $(HOST_SRC) $(PNG_SRC) $(SIM_SRC) $(EVAL_SRC) \
  $(TEST_SRC) $(CLI_SRC) $(BENCH_SRC)))
endef
# The host-side libraries in link order (each uses only those after it).
$(foreach a,$(ARCHS),$(eval HOST_LIBS_$(a) := build/$(a)/libturf_eval.a build/$(a)/libturf_sim.a \
  build/$(a)/libturf_host.a build/$(a)/libturf_ref.a build/$(a)/libturf.a))
$(foreach a,$(ARCHS),$(eval $(call arch_rules,$(a))))

# ------------------------------------------------------------ fuzzing
# tests/fuzz/fuzz_NAME.cpp: one libFuzzer target a public entry point
# (docs/reliability.md), each run for FUZZ_SECONDS from its seeds
# (tests/fuzz/seeds/NAME, grown in build/fuzz/corpus/NAME); a finding fails
# the run and leaves its input in build/fuzz/findings/NAME. Long campaigns:
# make fuzz FUZZ_SECONDS=3600 FUZZ_RUNS=10000000 FUZZ_SEED=0 [FUZZ_TARGETS="srl lines"]
# (each target until 10 M executions or an hour).
FUZZ_SECONDS := 10
FUZZ_TARGETS := $(patsubst tests/fuzz/fuzz_%.cpp,%,$(sort $(wildcard tests/fuzz/fuzz_*.cpp)))
FUZZ_PROGRAMS := $(foreach t,$(FUZZ_TARGETS),build/fuzz/fuzz_$(t))
build/fuzz/fuzz_%: build/fuzz/tests/fuzz/fuzz_%.o $(HOST_LIBS_fuzz)
	$(CXX_fuzz) -o $@ $^ $(LDFLAGS_fuzz)
-include $(patsubst %.cpp,build/fuzz/%.d,$(sort $(wildcard tests/fuzz/fuzz_*.cpp)))
setup-fuzz:
	@toolchain/setup fuzz
FUZZ_SEED := 1
fuzz: $(FUZZ_PROGRAMS)
	@FUZZ_SEED=$(FUZZ_SEED) FUZZ_RUNS=$(FUZZ_RUNS) toolchain/fuzz-run $(FUZZ_SECONDS) $(FUZZ_TARGETS)

# ------------------------------------------------------------ the target program
# src/target/firmware.cpp: static, linked by the C compiler driver (no
# libstdc++), every object static, the heap closed from main() on; the same
# source built for the host gives the bytes it must match (tests/target/run).
FIRMWARE_SRC := src/target/firmware.cpp src/target/no_heap.cpp
FIRMWARE_CXXFLAGS := $(CXXSTD) -O2 $(WARNINGS) -fno-exceptions -fno-rtti -fno-asynchronous-unwind-tables \
  -fno-threadsafe-statics -Iinclude -Isrc -I.
CC_host := gcc
CC_mipsel := mipsel-linux-gnu-gcc
CC_mips := mips-linux-gnu-gcc
define firmware_rules
build/$(1)/src/target/%.o: src/target/%.cpp $$(FLAG_FILES_$(1)) | $(call setup_for,$(1))
	@mkdir -p $$(@D)
	$$(CXX_$(1)) $$(TARGET_FLAGS_$(1)) $$(FIRMWARE_CXXFLAGS) -MMD -MP -c $$< -o $$@
build/$(1)/turf_firmware: $(call objs,$(1),$(FIRMWARE_SRC)) build/$(1)/libturf.a
	$$(CC_$(1)) $$(TARGET_FLAGS_$(1)) -o $$@ $$^ $$(LDFLAGS_$(1)) -Wl,--gc-sections -Wl,-Map=$$@.map
-include $(patsubst %.o,%.d,$(call objs,$(1),$(FIRMWARE_SRC)))
endef
$(foreach a,host mipsel mips,$(eval $(call firmware_rules,$(a))))
FIRMWARES := $(foreach a,host mipsel mips,build/$(a)/turf_firmware)

# The memory report (docs/embedding.md): code, static RAM and the stack bound
# of the target program against their budgets, the stack also measured under
# qemu over every corpus frame (watermark). check-core first: the stack bound
# rests on its proof that the core calls nothing outside itself.
SIZE_REPORT = toolchain/check-core $(call objs,mipsel,$(CORE_SRC)) >/dev/null && \
  stack=$$(toolchain/qemu-run mipsel build/mipsel/turf_firmware --watermark < build/corpus.pack 2>&1 >/dev/null | \
    sed -n 's/.*stack: \([0-9]*\) bytes.*/\1/p') && \
  toolchain/memory-report build/mipsel/turf_firmware build/mipsel/turf_firmware.map build/mipsel/src/core $$stack
size: build/mipsel/turf_firmware build/corpus.pack
	@$(SIZE_REPORT)

# ------------------------------------------------------------ install
# make install [TARGET=host|mipsel|mips] PREFIX=DIR: the headers, the
# target's libturf.a and turf.pc (toolchain/install; docs/embedding.md);
# make uninstall with the same TARGET and PREFIX removes exactly those files.
TARGET ?= host
PREFIX ?= /usr/local
TURF_VERSION := 0.11.0
install: $(if $(filter host mipsel mips,$(TARGET)),build/$(TARGET)/libturf.a)
	@toolchain/install install $(TARGET) $(PREFIX) $(TURF_VERSION)
uninstall:
	@toolchain/install uninstall $(TARGET) $(PREFIX)

# ------------------------------------------------------------ host tools
build/host/turf: $(call objs,host,$(CLI_SRC) $(PNG_SRC)) $(HOST_LIBS_host)
	$(CXX_host) -o $@ $^ -lpng -pthread

# The host side reads and writes JSON through nlohmann-json, command lines
# through CLI11, PNG pictures through libpng (Debian's packages; the core and
# the target program never see them).
$(foreach a,$(ARCHS),$(call objs,$(a),$(HOST_SRC) $(PNG_SRC) $(SIM_SRC) $(EVAL_SRC) $(CLI_SRC) $(TEST_SRC))): | setup-host
$(patsubst %.cpp,build/fuzz/%.o,$(wildcard tests/fuzz/*.cpp)): | setup-host
setup-host:
	@toolchain/setup host

CYCLECOUNT_SRC := toolchain/cyclecount.cpp toolchain/cyclecount_program.cpp toolchain/cyclecount_trace.cpp
build/host/cyclecount: $(CYCLECOUNT_SRC) toolchain/cyclecount.hpp
	@mkdir -p $(@D)
	$(CXX_host) $(CXXSTD) -O2 $(WARNINGS) -o $@ $(CYCLECOUNT_SRC)

# ------------------------------------------------------------ corpus
# The scenario corpus (docs/synthetic_camera.md), rendered once by the host
# CLI: the tests of every ISA read the same files (build/corpus), the
# accuracy experiments read it and its clean twin (build/corpus-clean).
# Re-rendered when what renders it changes (the renderer and its camera, the
# side files' writer, the core's tables of the field and postures, the corpus
# command), not on every change of the CLI.
CORPUS_SEED := 1
CORPUS_DEPS := build/host/libturf_sim.a build/host/libturf_host.a build/host/src/core/tables.o \
  src/cli/corpus_command.cpp | build/host/turf
build/corpus/index.json: $(CORPUS_DEPS)
	@rm -rf $(@D) && mkdir -p $(@D)
	build/host/turf corpus --seed $(CORPUS_SEED) -o $(@D)
build/corpus-clean/index.json: $(CORPUS_DEPS)
	@rm -rf $(@D) && mkdir -p $(@D)
	build/host/turf corpus --seed $(CORPUS_SEED) --clean -o $(@D)
corpus: build/corpus/index.json build/corpus-clean/index.json

# ------------------------------------------------------------ tests
# Both byte orders: some core files branch on it (docs/embedding.md, "Purity").
PURITY_OBJS := $(call objs,mipsel,$(PURITY_SRC)) $(call objs,mips,$(PURITY_SRC))
CHECK_CORE = toolchain/check-core $(call objs,mipsel,$(CORE_SRC)) && toolchain/check-core $(call objs,mips,$(CORE_SRC)) && \
  toolchain/check-core-selftest $(PURITY_OBJS)
CYCLES_SELFTEST = toolchain/selftest/run build/mipsel/selftest/cycles_selftest

# Everything is built first (in parallel with -j), then the checks run in order.
test: build/mipsel/libturf.a build/mips/libturf.a $(PURITY_OBJS) build/mipsel/selftest/cycles_selftest build/host/cyclecount \
    build/host/turf $(foreach a,$(TEST_ARCHS),build/$(a)/turf_tests) build/corpus/index.json build/corpus-clean/index.json \
    $(FIRMWARES) build/corpus.pack $(FUZZ_PROGRAMS)
	@$(CHECK_CORE)
	@$(CYCLES_SELFTEST)
	@set -o pipefail; tools/check-sizes | sed 's/^/sizes: /'
	@tests/cli/run build/host/turf
	@tests/target/run build/corpus.pack $(FIRMWARES) build/mipsel/src/core build/host/turf
	@tests/install/run build/corpus/table51_d100_p+00_t-15.pam
	@$(SIZE_REPORT)
	@FUZZ_SEED=$(FUZZ_SEED) toolchain/fuzz-run $(FUZZ_SECONDS) $(FUZZ_TARGETS)
	@toolchain/run-tests $(foreach a,$(TEST_ARCHS),$(a) build/$(a)/turf_tests)

# The host suite alone under the sanitizers.
asan: build/asan/turf_tests build/corpus/index.json build/corpus-clean/index.json
	@toolchain/run-tests asan build/asan/turf_tests

check-core: build/mipsel/libturf.a build/mips/libturf.a $(PURITY_OBJS)
	@$(CHECK_CORE)

# ------------------------------------------------------------ cycles
build/mipsel/selftest/cycles_selftest: toolchain/selftest/loops.S toolchain/selftest/main.c | setup-cross
	@mkdir -p $(@D)
	mipsel-linux-gnu-gcc $(TARGET_FLAGS_mipsel) $(CORE_FLAGS_mipsel) -O2 -o $@ $^ $(LDFLAGS_mipsel)

cycles-selftest: build/mipsel/selftest/cycles_selftest build/host/cyclecount
	@$(CYCLES_SELFTEST)

CYCLE_HARNESS_SRC := bench/cycle_harness.cpp bench/cycle_harness_frames.cpp bench/cycle_harness_srl.cpp
build/mipsel/cycle_harness: $(call objs,mipsel,$(CYCLE_HARNESS_SRC)) build/mipsel/libturf_ref.a build/mipsel/libturf.a
	$(CXX_mipsel) $(TARGET_FLAGS_mipsel) -o $@ $^ $(LDFLAGS_mipsel)

# The corpus packed for the cycles and benchmarks of the wall/line and robot
# steps: frames and camera readings in one binary file that qemu runs read
# without JSON (bench/frame_pack.hpp).
build/host/pack_frames: build/host/bench/pack_frames.o $(HOST_LIBS_host)
	$(CXX_host) -o $@ $^ -pthread
build/corpus.pack: build/host/pack_frames build/corpus/index.json
	build/host/pack_frames build/corpus $@
-include $(patsubst %.o,%.d,$(call objs,mipsel,$(CYCLE_HARNESS_SRC))) build/host/bench/pack_frames.d
# The fast Hough's study (docs/performance.md, "The fast Hough"): how often a
# direction-windowed vote keeps the full Hough's readings.
build/host/hough_window_study: build/host/bench/hough_window_study.o build/host/libturf.a
	$(CXX_host) -o $@ $^
-include build/host/bench/hough_window_study.d

# FUNCTION:STRIDE: each numerics function over its test grid (isqrt32's has
# 1.5 M points: every 8th is enough for a median of a near-constant cost).
NUMERICS_CYCLES := sin_q30:1 cos_q30:1 sincos_q30:1 atan2_angle:1 isqrt32:8 isqrt64:1 \
  exp_neg_q30:1 udiv64_32:1 div64_round:1 div_round:1
# $(call numerics_cycles,EXTRA_ARGS): one counter run per function.
numerics_cycles = for fs in $(NUMERICS_CYCLES); do \
  toolchain/cycles $(1) --function turf::$${fs%%:*} -- build/mipsel/cycle_harness $${fs%%:*} $${fs\#\#*:} || exit 1; done

GEOMETRY_FUNCTIONS := camera_transform ground_point image_tilt
geometry_cycles = for f in $(GEOMETRY_FUNCTIONS); do \
  toolchain/cycles $(1) --function turf::$$f -- build/mipsel/cycle_harness $$f || exit 1; done

# The wall/line step: the core over every LINES_CORE_STRIDE-th corpus frame,
# the double reference (table and libm trig) over every LINES_REF_STRIDE-th,
# a multiple of it (traced, the core alone over the whole corpus would take
# about 8 min; docs/performance.md).
LINES_CORE_STRIDE := 10
LINES_REF_STRIDE := 100
# The robot step: every ROBOTS_STRIDE-th corpus frame and every frame in
# which the core finds a robot (bench/robots_cycles; about 30 s traced).
ROBOTS_STRIDE := 10
# The landmark step: every LANDMARKS_STRIDE-th corpus frame and every frame in
# which the core finds a landmark (bench/landmarks_cycles; about 30 s traced).
LANDMARKS_STRIDE := 10

# One call a frame: every FRAME_STRIDE-th corpus frame, with the library's
# line reset (none after walls/lines) and with Lenser's (about 1.5 min each traced).
FRAME_STRIDE := 10

cycles: cycles-selftest build/mipsel/cycle_harness build/host/cyclecount build/corpus.pack build/mipsel/turf_firmware
	@echo "== VR4300 cycles per call of the numerics, each over its test grid (build/mipsel/cycle_harness)"
	@$(call numerics_cycles,)
	@echo "== VR4300 cycles per call of the camera geometry (thesis head-angle grid, Table 3.1 postures)"
	@$(call geometry_cycles,)
	@echo "== VR4300 cycles per call of the wall/line step (build/corpus.pack; bench/lines_cycles)"
	@bench/lines_cycles build/mipsel/cycle_harness build/corpus.pack $(LINES_CORE_STRIDE) $(LINES_REF_STRIDE)
	@echo "== VR4300 cycles per call of the robot step (build/corpus.pack; bench/robots_cycles)"
	@bench/robots_cycles build/mipsel/cycle_harness build/corpus.pack $(ROBOTS_STRIDE)
	@echo "== VR4300 cycles per call of the landmark step (build/corpus.pack; bench/landmarks_cycles)"
	@bench/landmarks_cycles build/mipsel/cycle_harness build/corpus.pack $(LANDMARKS_STRIDE)
	@echo "== VR4300 cycles per call of the localization step and its stages (SRL states; bench/srl_cycles)"
	@bench/srl_cycles build/mipsel/cycle_harness
	@echo "== VR4300 cycles per call of the active head (SRL states; bench/head_cycles)"
	@bench/head_cycles build/mipsel/cycle_harness
	@echo "== VR4300 cycles of one call a frame, process_frame, and its stages (build/mipsel/turf_firmware; bench/frame_cycles)"
	@bench/frame_cycles build/mipsel/turf_firmware build/corpus.pack $(FRAME_STRIDE) 2>/dev/null
	@bench/frame_cycles build/mipsel/turf_firmware build/corpus.pack $(FRAME_STRIDE) lenser 2>/dev/null
	@echo "== memory of the core on the target (make size)"
	@$(SIZE_REPORT) 2>/dev/null

numerics-table: build/host/turf build/numerics-cycles.tsv
	@build/host/turf numerics --markdown --cycles build/numerics-cycles.tsv

# ------------------------------------------------------------ benchmarks
# The host benchmark also times OpenCV's Hough (bench_lines.cpp) on the same
# points; the core never links OpenCV, and the mipsel benchmark goes without it.
build/host/turf_bench: $(call objs,host,$(BENCH_SRC)) build/host/libturf_ref.a build/host/libturf.a | setup-opencv
	$(CXX_host) -o $@ $^ -lbenchmark -lopencv_imgproc -lopencv_core -pthread
$(call objs,host,$(BENCH_SRC)): SIDE_CXXFLAGS += -DTURF_BENCH_OPENCV -isystem /usr/include/opencv4
$(call objs,host,$(BENCH_SRC)): | setup-opencv
.PHONY: setup-opencv
setup-opencv: | setup-bench
	@toolchain/setup opencv

# Debian ships Google Benchmark for mipsel as a shared library only (multiarch),
# so this one program is dynamic; -no-pie because the core is not PIC.
build/mipsel/turf_bench: $(call objs,mipsel,$(BENCH_SRC)) build/mipsel/libturf_ref.a build/mipsel/libturf.a | setup-bench
	$(CXX_mipsel) $(TARGET_FLAGS_mipsel) -no-pie -o $@ $^ -L/usr/lib/mipsel-linux-gnu \
	  -Wl,-rpath-link,/usr/lib/mipsel-linux-gnu -Wl,--no-warn-mismatch -lbenchmark -pthread

$(foreach a,host mipsel,$(call objs,$(a),$(BENCH_SRC))): | setup-bench

bench: build/host/turf_bench build/mipsel/turf_bench build/corpus.pack
	@echo "== host"
	@build/host/turf_bench
	@echo "== mipsel (qemu-user: host time of an emulation, only relative figures mean anything)"
	@toolchain/qemu-run mipsel build/mipsel/turf_bench

# ------------------------------------------------------------ campaigns
# The campaigns are scripts (tools/); their results, tables and figures go to
# build/ (figures: build/figures). `make docs` copies the figures into
# docs/figures and writes the docs' results tables from the results
# (tools/docs-tables update); `make docs-check` fails when a table in the docs
# no longer matches what the campaigns print. JOBS runs at once (default: one
# a core); the results do not depend on it.
JOBS ?= $(shell nproc)
setup-plots:
	@toolchain/setup plots

# The thesis's error analysis (sec. 5.2) redrawn: build/figures/fig5_*.png.
plots: build/host/turf | setup-plots
	@tools/plots/error_analysis build/host/turf

# Example frames of the synthetic camera (docs/synthetic_camera.md).
pictures: build/host/turf
	@tools/pictures build/host/turf

# The thesis's experiments on the noisy and the clean corpus: walls and lines
# (Exp. 1, Exp. 2, Table 5.1) with both rule sets, robot distances (Fig.
# 5.8/5.9) with both foot rules; tables, CSV and JSON in build/accuracy, plots
# and example frames in build/figures (docs/accuracy.md; about 1 min).
ACCURACY_DIR := build/accuracy
$(ACCURACY_DIR)/done: build/host/turf build/corpus/index.json build/corpus-clean/index.json tools/accuracy \
    tools/tables tools/tables-accuracy.sh | setup-plots
	@tools/accuracy build/host/turf $(ACCURACY_DIR) $(JOBS) > $(ACCURACY_DIR).log
	@touch $@
accuracy: $(ACCURACY_DIR)/done
	@cat $(ACCURACY_DIR).log

# The soak (docs/reliability.md, "Soak"): SOAK_MINUTES simulated minutes of the
# closed loop in frames mode, one process_frame call a frame, every call checked;
# the report in build/soak/results.json; then its frames and odometry
# (build/soak/frames.pack, 21 KB a frame) through the target program on the
# host and under qemu (mipsel with the stack watermark, mips): the same bytes.
# A short version runs in make test (Soak.*, tests/target/run).
SOAK_MINUTES := 120
soak: build/host/turf build/host/turf_firmware build/mipsel/turf_firmware build/mips/turf_firmware
	@mkdir -p build/soak
	@build/host/turf simulate soak --minutes $(SOAK_MINUTES) --pack build/soak/frames.pack -o build/soak > /dev/null; \
	  rc=$$?; jq -c '{frames, faults, statuses, estimate_outside_field, stable, digest}' build/soak/results.json; \
	  jq -r '.windows[] | "  \(.from_min)-\(.to_min) min: median \(.error_median_mm) mm, 90 % \(.error_p90_mm) mm"' \
	    build/soak/results.json; [ $$rc -eq 0 ]
	@build/host/turf_firmware < build/soak/frames.pack > build/soak/target_host.txt
	@toolchain/qemu-run mipsel build/mipsel/turf_firmware --watermark < build/soak/frames.pack \
	  > build/soak/target_mipsel.txt 2> build/soak/target_mipsel.err
	@toolchain/qemu-run mips build/mips/turf_firmware < build/soak/frames.pack > build/soak/target_mips.txt
	@cmp build/soak/target_host.txt build/soak/target_mipsel.txt && cmp build/soak/target_host.txt build/soak/target_mips.txt && \
	  echo "soak: the target program gives the host's bytes on mipsel and mips: $$(grep digest build/soak/target_host.txt)" && \
	  sed -n 's/^turf_firmware: stack: /soak: mipsel stack: /p' build/soak/target_mipsel.err

# Faults in the loop (docs/reliability.md): every fault class injected into
# return (FAULT_RUNS runs a class, frames mode, condition both) and
# avoid-lines (FAULT_MINUTES a class), against the same runs without one;
# build/faults/results.json and table.md. Fails when a promise was broken.
# A short version runs in make test (FaultsInTheLoop.*).
FAULT_RUNS := 200
FAULT_MINUTES := 30
FAULTS_DIR := build/faults
faults: $(FAULTS_DIR)/done
$(FAULTS_DIR)/done: build/host/turf
	@build/host/turf simulate faults --runs $(FAULT_RUNS) --minutes $(FAULT_MINUTES) --jobs $(JOBS) -o $(FAULTS_DIR) \
	  > /dev/null && touch $@
	@jq -c .goals $(FAULTS_DIR)/results.json

# The thesis's task experiments in closed loop (turf simulate: return,
# avoid-lines, avoid-robots) in both observation modes, 10 and 500 runs, and
# the figures and tables of docs/experiments.md (tools/experiments; about
# 30 min on one core, 16 on two).
EXPERIMENTS_DIR := build/experiments
$(EXPERIMENTS_DIR)/done: build/host/turf tools/experiments tools/tables | setup-plots
	@tools/experiments build/host/turf $(EXPERIMENTS_DIR) $(JOBS)
	@touch $@
experiments: $(EXPERIMENTS_DIR)/done

# The results tables of the docs against the campaigns (accuracy, experiments,
# the numerics table, the error analysis), and writing them.
build/numerics-cycles.tsv: build/mipsel/cycle_harness build/host/cyclecount
	@$(call numerics_cycles,--format tsv) > $@.tmp && mv $@.tmp $@
DOCS_RESULTS := $(ACCURACY_DIR)/done $(EXPERIMENTS_DIR)/done $(FAULTS_DIR)/done build/numerics-cycles.tsv build/host/turf
docs-check: $(DOCS_RESULTS)
	@tools/docs-tables check
docs: $(DOCS_RESULTS) plots pictures
	@tools/docs-tables update
	@for f in build/figures/*.png; do cmp -s $$f docs/figures/$${f##*/} || { cp $$f docs/figures/ && echo "docs/figures/$${f##*/}"; }; done

# ------------------------------------------------------------ main job
# What turf does, end to end (tools/demo): numerics, the error analysis,
# synthetic frames with their walls, lines and robots, SRL over a walk, and
# one closed-loop run in frames mode with its picture (build/demo).
demo: build/host/turf
	@tools/demo build/host/turf

# ------------------------------------------------------------ quick loop
# For whoever works here, a few minutes: the host suite, the CLI's contract,
# and a qemu subset (the camera, the frame format and the golden digests on
# mipsel), before the full `make test`.
QUICK_QEMU_FILTER := CameraGeometry.*:FrameFormat.*:Golden.*:Names.*
check: build/host/turf build/host/turf_tests build/mipsel/turf_tests build/corpus/index.json \
    build/corpus-clean/index.json
	@tools/check-sizes
	@tests/cli/run build/host/turf | grep -v ': PASS$$'; test $${PIPESTATUS[0]} -eq 0
	@build/host/turf_tests --gtest_brief=1
	@toolchain/qemu-run mipsel build/mipsel/turf_tests --gtest_brief=1 --gtest_filter='$(QUICK_QEMU_FILTER)'

clean:
	rm -rf build
