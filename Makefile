# The two commands: `make demo` (the main job) and `make test` (every test, host and target).
# Both install what is missing first (Debian packages only, via apt-get), so they work on a fresh
# Debian 12 machine.
SHELL := /bin/bash
.SHELLFLAGS := -euo pipefail -c

TEST_PRESETS := host host-debug host-sanitize cortex-m4f cortex-m7 aarch64-linux riscv64-linux
DIGEST_PRESETS := host cortex-m4f cortex-m7 aarch64-linux riscv64-linux
DEMO_OUT := out/demo

.PHONY: all setup test demo bench format clean

all: test

setup:
	toolchains/install-debian-packages.sh

test: setup
	for preset in $(TEST_PRESETS); do \
	  echo "=== $$preset"; \
	  cmake --workflow --preset $$preset; \
	done
	echo "=== cross-target arithmetic digests"
	tests/target/compare-digests.sh build $(DIGEST_PRESETS)

demo: setup
	cmake --workflow --preset host
	cmake --workflow --preset cortex-m4f
	mkdir -p $(DEMO_OUT)
	build/host/bin/gaingen design missions/paper.toml --out $(DEMO_OUT)/gains > $(DEMO_OUT)/gaingen.txt.tmp
	mv $(DEMO_OUT)/gaingen.txt.tmp $(DEMO_OUT)/gaingen.txt
	cat $(DEMO_OUT)/gaingen.txt
	tests/target/compare-digests.sh build host cortex-m4f > $(DEMO_OUT)/host-vs-cortex-m4f.txt.tmp
	mv $(DEMO_OUT)/host-vs-cortex-m4f.txt.tmp $(DEMO_OUT)/host-vs-cortex-m4f.txt
	cat $(DEMO_OUT)/host-vs-cortex-m4f.txt
	@echo "demo: designed the paper mission's gains ($(DEMO_OUT)/gains/gains.hpp, design.json), ran the firmware"
	@echo "      step from those tables in double, float and q31 on the host and on an emulated Cortex-M4F"
	@echo "      (QEMU mps2-an386) through injected measurement faults, and compared every command bit:"
	@echo "      $(DEMO_OUT)/host-vs-cortex-m4f.txt. The orbit simulation (hostsim) and the HIL link join next."

bench: setup
	cmake --preset host
	cmake --build --preset host
	build/host/bin/bench_riccati
	build/host/bin/lambert_bench
	cmake --preset cortex-m4f
	cmake --build --preset cortex-m4f
	echo "=== firmware step on Cortex-M4F (exact QEMU count) and the host (callgrind): paper mission, 4 + 2 states, 2 inputs, 2 outputs"
	bench/firmware/count-instructions.sh build/cortex-m4f mps2-an386 build/host

format:
	git ls-files '*.cpp' '*.hpp' | xargs clang-format -i

clean:
	rm -rf build out
