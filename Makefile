# The two commands: `make demo` (the main job) and `make test` (every test, host and target).
# Both install what is missing first (Debian packages only, via apt-get), so they work on a fresh
# Debian 12 machine.
SHELL := /bin/bash
.SHELLFLAGS := -euo pipefail -c

# make test builds the host code once, with Clang at -O1 with AddressSanitizer, UndefinedBehaviorSanitizer
# and assertions (preset host-sanitize: Clang compiles the Eigen-heavy design code with ASan in under half
# GCC's time, and -O1 is ASan's recommended level; each target's sources in batches, SRPCTL_UNITY_BUILD
# in cmake/SrpctlTargets.cmake), runs every host test there, and hands its gaingen and hostsim to the
# cross presets, whose GCC-built images run under emulation. Their digests must equal the host's, bit
# for bit. make check builds file by file with GCC (preset host), so that both compilers and both ways
# compile the host code.
HOST_TEST_PRESET := host-sanitize
# The cross presets make test builds and tests. Not cortex-m4f: its processor's code is the stm32f405 preset's (the
# same compiler, flags and firmware, on a real part's board) and its board, mps2, is the cortex-m7 preset's; it stays
# the preset of make demo, make bench's counts and the installed example.
CROSS_PRESETS := stm32f405 cortex-m7 aarch64-linux riscv64-linux powerpc-linux leon3
CROSS_TOOLS = -DSRPCTL_GAINGEN=$(CURDIR)/build/$(HOST_TEST_PRESET)/bin/gaingen \
              -DSRPCTL_HOSTSIM=$(CURDIR)/build/$(HOST_TEST_PRESET)/bin/hostsim
DEMO_OUT := out/demo
# HIL on the emulated Cortex-M4F: 2000 samples (200 s); its rate (bench/hil/link_bench.py) is in docs/results.md.
DEMO_HIL_STEPS := 2000
FORMATTED = git ls-files '*.cpp' '*.hpp' '*.h' '*.c'

.PHONY: all setup test test-steps check gains gains-steps demo demo-steps bench soak soak-steps fuzz format format-check clean

all: test

# `make NAME` runs NAME-steps between two lines giving the commit, the ccache's fill and the wall time
# (bench/results/timed.sh; docs/results.md reads them from a saved log).
define timed
	@bench/results/timed.sh $(1) $(MAKE) --no-print-directory $(1)-steps
endef

setup:
	toolchains/install-debian-packages.sh

test:
	$(call timed,test)

test-steps: setup format-check
	echo "=== $(HOST_TEST_PRESET)"
	cmake --workflow --preset $(HOST_TEST_PRESET)
	for preset in $(CROSS_PRESETS); do \
	  echo "=== $$preset"; \
	  cmake --preset $$preset $(CROSS_TOOLS) && cmake --build --preset $$preset && ctest --preset $$preset; \
	done
	echo "=== cross-target arithmetic digests"
	tests/target/compare-digests.sh build $(HOST_TEST_PRESET) $(CROSS_PRESETS)

# The edit-compile-test loop: the host preset (Release, no sanitizers), every host test.
check:
	cmake --preset host
	cmake --build --preset host
	ctest --preset host

# Gains only: gaingen and the firmware headers, with only their packages (preset gains; no hostsim, tests or
# cross compilers). Then: build/gains/bin/gaingen design MISSION.toml --out DIR.
gains:
	$(call timed,gains)

gains-steps:
	toolchains/install-debian-packages.sh gains
	cmake --workflow --preset gains
	@echo "gains: build/gains/bin/gaingen (gaingen init my-sat.toml; gaingen design my-sat.toml --out gen)"

demo:
	$(call timed,demo)

# The demo builds what it runs (the tools, the digest programs, the HIL image) and none of the test suites.
demo-steps: setup
	cmake --preset host
	cmake --build --preset host --target gaingen hostsim srpctl_digest_programs
	cmake --preset cortex-m4f
	cmake --build --preset cortex-m4f --target srpctl_digest_programs hil_paper
	mkdir -p $(DEMO_OUT)
	build/host/bin/gaingen design missions/paper.toml --out $(DEMO_OUT)/gains > $(DEMO_OUT)/gaingen.txt.tmp
	mv $(DEMO_OUT)/gaingen.txt.tmp $(DEMO_OUT)/gaingen.txt
	cat $(DEMO_OUT)/gaingen.txt
	build/host/bin/hostsim run missions/paper.toml --out $(DEMO_OUT)/run --method all
	build/host/bin/hostsim run missions/srp-drift-24h.toml --out $(DEMO_OUT)/srp-drift-24h --method open-loop
	rm -rf $(DEMO_OUT)/montecarlo  # an --out holding another campaign is refused (docs/montecarlo.md)
	build/host/bin/hostsim montecarlo missions/paper.toml --runs 200 --seed 2026 --out $(DEMO_OUT)/montecarlo
	build/host/bin/hostsim report $(DEMO_OUT)/run --design $(DEMO_OUT)/gains/design.json --drift $(DEMO_OUT)/srp-drift-24h \
	  --montecarlo $(DEMO_OUT)/montecarlo
	echo "=== HIL: the paper mission with the firmware on an emulated Cortex-M4F (QEMU mps2-an386, UART0 link)"
	build/host/bin/hostsim hil missions/paper.toml --target cortex-m4f --steps $(DEMO_HIL_STEPS) --out $(DEMO_OUT)/hil-cortex-m4f \
	  | tee $(DEMO_OUT)/hil-cortex-m4f.txt.tmp
	mv $(DEMO_OUT)/hil-cortex-m4f.txt.tmp $(DEMO_OUT)/hil-cortex-m4f.txt
	ctest --preset host -L digest
	ctest --preset cortex-m4f -L digest
	tests/target/compare-digests.sh build host cortex-m4f > $(DEMO_OUT)/host-vs-cortex-m4f.txt.tmp
	mv $(DEMO_OUT)/host-vs-cortex-m4f.txt.tmp $(DEMO_OUT)/host-vs-cortex-m4f.txt
	cat $(DEMO_OUT)/host-vs-cortex-m4f.txt
	@echo "demo: designed the paper mission's gains ($(DEMO_OUT)/gains/gains.hpp, design.json), flew every method"
	@echo "      against the truth model with the firmware step in the loop ($(DEMO_OUT)/run/*.csv, metrics.json),"
	@echo "      ran a 200-run Monte Carlo campaign ($(DEMO_OUT)/montecarlo), wrote the report"
	@echo "      ($(DEMO_OUT)/run/report.html), and ran the firmware step from the generated tables"
	@echo "      in double, float and q31 on the host and on an emulated Cortex-M4F (QEMU mps2-an386) through"
	@echo "      injected measurement faults, comparing every command bit: $(DEMO_OUT)/host-vs-cortex-m4f.txt;"
	@echo "      flew the paper mission in HIL with the firmware on the emulated Cortex-M4F over the framed link"
	@echo "      and compared it with SIL: $(DEMO_OUT)/hil-cortex-m4f.txt ($(DEMO_OUT)/hil-cortex-m4f/)."

# make bench captures what every benchmark prints into $(BENCH_CAPTURED) (committed; one file each, written
# atomically by bench/results/capture.sh) and generates docs/results.md from them (bench/results/write_results.py).
BENCH_CAPTURED := bench/results/captured
BENCH_WORK := build/bench
CAPTURE := bench/results/capture.sh

bench: setup
	toolchains/install-debian-packages.sh reference  # Octave: the whole-process comparisons
	cmake --preset host
	cmake --build --preset host
	$(CAPTURE) header $(BENCH_CAPTURED)/header.json
	echo "=== the paper mission: design, hostsim run --method all, a 200-run Monte Carlo campaign"
	rm -rf $(BENCH_WORK) && mkdir -p $(BENCH_WORK)
	build/host/bin/gaingen design missions/paper.toml --out $(BENCH_WORK)/gains
	$(CAPTURE) copy $(BENCH_WORK)/gains/design.json $(BENCH_CAPTURED)/paper-design.json
	build/host/bin/hostsim run missions/paper.toml --out $(BENCH_WORK)/run --method all
	$(CAPTURE) copy $(BENCH_WORK)/run/metrics.json $(BENCH_CAPTURED)/paper-run-metrics.json
	build/host/bin/hostsim montecarlo missions/paper.toml --runs 200 --seed 2026 --out $(BENCH_WORK)/montecarlo
	$(CAPTURE) copy $(BENCH_WORK)/montecarlo/statistics.json $(BENCH_CAPTURED)/paper-montecarlo-statistics.json
	build/host/bin/hostsim run missions/paper.toml --method own --arith q31 --out $(BENCH_WORK)/paper-q31
	$(CAPTURE) copy $(BENCH_WORK)/paper-q31/metrics.json $(BENCH_CAPTURED)/paper-q31-run-metrics.json
	build/host/bin/hostsim run missions/leo-cubesat.toml --method own --arith q31 --out $(BENCH_WORK)/leo-q31
	$(CAPTURE) copy $(BENCH_WORK)/leo-q31/metrics.json $(BENCH_CAPTURED)/leo-q31-run-metrics.json
	echo "=== leo-orbit-raise under the full force model, the Kepler reference, and SRP alone"
	build/host/bin/hostsim run missions/leo-orbit-raise.toml --method all --out $(BENCH_WORK)/orbit-raise-full
	$(CAPTURE) copy $(BENCH_WORK)/orbit-raise-full/metrics.json $(BENCH_CAPTURED)/orbit-raise-full-metrics.json
	build/host/bin/hostsim run missions/leo-orbit-raise.toml --method all --set guidance.reference=\"kepler\" \
	  --out $(BENCH_WORK)/orbit-raise-kepler
	$(CAPTURE) copy $(BENCH_WORK)/orbit-raise-kepler/metrics.json $(BENCH_CAPTURED)/orbit-raise-kepler-metrics.json
	sed -e '/^\[forces\]/,/^$$/{/^\[forces\]/!{/^$$/!d}}' -e 's/^\[forces\]/[forces]\nmodels = ["srp"]/' \
	  -e '/^drag_[a-z_]*_sigma/d' missions/leo-orbit-raise.toml > $(BENCH_WORK)/leo-orbit-raise-srp.toml
	build/host/bin/hostsim run $(BENCH_WORK)/leo-orbit-raise-srp.toml --method all --out $(BENCH_WORK)/orbit-raise-srp
	$(CAPTURE) copy $(BENCH_WORK)/orbit-raise-srp/metrics.json $(BENCH_CAPTURED)/orbit-raise-srp-metrics.json
	$(CAPTURE) gbench $(BENCH_CAPTURED)/bench_riccati.json build/host/bin/bench_riccati
	$(CAPTURE) gbench $(BENCH_CAPTURED)/lambert_bench.json build/host/bin/lambert_bench
	$(CAPTURE) json $(BENCH_CAPTURED)/lambert_compare_scipy.json \
	  /usr/bin/python3 bench/lambert/compare_scipy.py build/host/bin/lambert_bench
	$(CAPTURE) stdout $(BENCH_CAPTURED)/integrator_tolerance.txt build/host/bin/integrator_tolerance
	$(CAPTURE) gbench $(BENCH_CAPTURED)/dopri5_bench.json \
	  build/host/bin/dopri5_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
	$(CAPTURE) gbench $(BENCH_CAPTURED)/force_model_bench.json \
	  build/host/bin/force_model_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
	$(CAPTURE) json $(BENCH_CAPTURED)/hostsim_run_bench.json \
	  /usr/bin/python3 bench/hostsim/run_bench.py build/host/bin/hostsim build/host/bin/gaingen --horizon 400
	$(CAPTURE) json $(BENCH_CAPTURED)/montecarlo_bench.json \
	  /usr/bin/python3 bench/hostsim/montecarlo_bench.py build/host/bin/hostsim --runs 400 --repeat 3
	$(CAPTURE) json $(BENCH_CAPTURED)/montecarlo_bench_orbit_raise.json /usr/bin/python3 bench/hostsim/montecarlo_bench.py \
	  build/host/bin/hostsim --mission missions/leo-orbit-raise.toml --runs 40 --repeat 1
	$(CAPTURE) json $(BENCH_CAPTURED)/module_bench.json /usr/bin/python3 bench/hostsim/module_bench.py \
	  build/host/bin/hostsim build/host/bin/seam_bench build/host/lib/libsrpctl_paper_sil.so
	$(CAPTURE) stdout $(BENCH_CAPTURED)/gaingen_compare_octave.txt bench/gaingen/compare-octave.sh build/host
	cmake --build --preset host --target srpctl_bench_firmware
	cmake --preset cortex-m4f
	cmake --build --preset cortex-m4f
	cmake --build --preset cortex-m4f --target srpctl_bench_firmware
	echo "=== firmware step on Cortex-M4F (exact QEMU count) and the host (callgrind): paper mission, 4 + 2 states, 2 inputs, 2 outputs"
	$(CAPTURE) stdout $(BENCH_CAPTURED)/firmware_count_instructions.txt \
	  bench/firmware/count-instructions.sh build/cortex-m4f build/host
	echo "=== the step on every path, nominal and worst, paper and leo-cubesat loops: Cortex-M4F"
	$(CAPTURE) stdout $(BENCH_CAPTURED)/step_paths_m4f.txt bench/firmware/count-step-paths.sh build/cortex-m4f
	echo "=== the same on the STM32F405 (QEMU netduinoplus2): its preset's link and start-up"
	cmake --preset stm32f405
	cmake --build --preset stm32f405 --target srpctl_bench_firmware
	$(CAPTURE) stdout $(BENCH_CAPTURED)/step_paths_stm32f405.txt bench/firmware/count-step-paths.sh build/stm32f405
	echo "=== the same on big-endian PowerPC 750 (qemu-ppc) and SPARC V8 LEON3 (QEMU leon3_generic)"
	for preset in powerpc-linux leon3; do cmake --preset $$preset && cmake --build --preset $$preset --target srpctl_bench_firmware; done
	$(CAPTURE) stdout $(BENCH_CAPTURED)/step_paths_powerpc.txt bench/firmware/count-step-paths.sh build/powerpc-linux
	$(CAPTURE) stdout $(BENCH_CAPTURED)/step_paths_leon3.txt bench/firmware/count-step-paths.sh build/leon3
	echo "=== the reference arc onboard: instructions per sample on Cortex-M4F (software double) and Cortex-M7"
	$(CAPTURE) stdout $(BENCH_CAPTURED)/arc_count_instructions_m4f.txt \
	  bench/firmware/count-arc-instructions.sh build/cortex-m4f mps2-an386
	echo "=== Lambert onboard: instructions per solve and flash on Cortex-M4F (software double) and Cortex-M7"
	$(CAPTURE) stdout $(BENCH_CAPTURED)/lambert_count_instructions_m4f.txt \
	  bench/firmware/count-lambert-instructions.sh build/cortex-m4f mps2-an386
	echo "=== HIL link: round trips per target (bench/hil)"
	for preset in cortex-m7 stm32f405 aarch64-linux riscv64-linux; do cmake --preset $$preset && cmake --build --preset $$preset --target hil_paper; done
	cmake --build --preset cortex-m7 --target arc_cost_double_0 arc_cost_double_100 arc_cost_float_0 arc_cost_float_100 \
	  lambert_cost_0 lambert_cost_100
	$(CAPTURE) stdout $(BENCH_CAPTURED)/arc_count_instructions_m7.txt \
	  bench/firmware/count-arc-instructions.sh build/cortex-m7 mps2-an500
	$(CAPTURE) stdout $(BENCH_CAPTURED)/lambert_count_instructions_m7.txt \
	  bench/firmware/count-lambert-instructions.sh build/cortex-m7 mps2-an500
	$(CAPTURE) json $(BENCH_CAPTURED)/hil_link_bench.json /usr/bin/python3 bench/hil/link_bench.py --steps 2000
	$(CAPTURE) json $(BENCH_CAPTURED)/hil_transport_bench.json /usr/bin/python3 bench/hil/transport_bench.py
	/usr/bin/python3 bench/results/write_results.py $(BENCH_CAPTURED) docs/results.md README.md
	echo "bench: captures in $(BENCH_CAPTURED)/, docs/results.md regenerated from them"

# The soak (docs/soak.md): the leo-cubesat mission for SOAK_HOURS of mission time in HIL over the host link with
# the random link-fault mix, then in SIL (tests/soak/soak.py; make test flies half an hour of it,
# soak.host.leo_cubesat_short). Its summary is captured like a benchmark's and docs/results.md regenerated.
SOAK_HOURS := 24

soak:
	$(call timed,soak)

soak-steps: setup
	cmake --preset host
	cmake --build --preset host --target hostsim hil_leo_cubesat
	rm -rf build/soak
	$(CAPTURE) json $(BENCH_CAPTURED)/soak.json /usr/bin/python3 tests/soak/soak.py --hostsim build/host/bin/hostsim \
	  --peer build/host/bin/hil_leo_cubesat --mission missions/leo-cubesat.toml --hours $(SOAK_HOURS) --work build/soak
	/usr/bin/python3 bench/results/write_results.py $(BENCH_CAPTURED) docs/results.md README.md
	echo "soak: $(BENCH_CAPTURED)/soak.json captured, docs/results.md regenerated from the captures"

# A longer libFuzzer run of the HIL link's frame and message decoders (make test runs 20 s).
# Every libFuzzer target 300 s (docs/fuzzing.md); the replay target reads the paper mission's tables from
# the host build.
fuzz: setup
	cmake --preset $(HOST_TEST_PRESET) > /dev/null
	cmake --build build/$(HOST_TEST_PRESET) --target srpctl_paper_generate
	for target in link mission replay merge; do \
	  SRPCTL_FUZZ_BUILD=$(CURDIR)/build/$(HOST_TEST_PRESET) tests/fuzz/run-fuzz.sh 300 build/fuzz $$target || exit 1; \
	done

format:
	$(FORMATTED) | xargs clang-format -i

# Every C and C++ file as .clang-format wants it (make format rewrites them).
format-check:
	$(FORMATTED) | xargs clang-format --dry-run --Werror

clean:
	rm -rf build out
