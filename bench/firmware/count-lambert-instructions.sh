#!/usr/bin/env bash
# Instructions per Lambert solve (lambert_cost.cpp: leo-cubesat's 1800 s transfer) on an emulated Arm
# M-profile core, counted exactly as count-arc-instructions.sh counts a reference-arc sample
# (count_instructions, count-qemu-instructions.sh): the images for 100 and 0 solves differ by 100 solves.
# Every instruction counted, library code (soft-float double on Cortex-M4F) included. "flash" is the
# difference of the two images' text (arm-none-eabi-size): the 0-solve image has no solver, so it is the
# solver's code with the library routines it pulls in.
#   bench/firmware/count-lambert-instructions.sh BUILD_DIR MACHINE     (cortex-m4f: mps2-an386, cortex-m7: mps2-an500)
set -euo pipefail
build=$1
machine=$2
dir="$build/bench/firmware"
source "$(dirname "$0")/count-qemu-instructions.sh"
text() { arm-none-eabi-size -A "$1" | awk '$1 == ".text" { print $2 }'; }
n0=$(count_instructions "$machine" "$dir/lambert_cost_0.elf")
n100=$(count_instructions "$machine" "$dir/lambert_cost_100.elf")
printf '%-12s %14s %12s\n' problem "instr/solve" "flash bytes"
printf '%-12s %14s %12s\n' leo-cubesat "$(( (n100 - n0) / 100 ))" \
  "$(( $(text "$dir/lambert_cost_100.elf") - $(text "$dir/lambert_cost_0.elf") ))"
