#!/usr/bin/env bash
# Instructions per reference-arc sample (arc_cost.cpp) on an emulated Arm M-profile core, counted exactly
# as count-instructions.sh counts the step (count_instructions, count-qemu-instructions.sh); the images for
# 100 and 0 samples differ by 100 samples. Every instruction counted, library code (soft-float double on
# Cortex-M4F) included.
#   bench/firmware/count-arc-instructions.sh BUILD_DIR MACHINE     (cortex-m4f: mps2-an386, cortex-m7: mps2-an500)
set -euo pipefail
build=$1
machine=$2
dir="$build/bench/firmware"
source "$(dirname "$0")/count-qemu-instructions.sh"
printf '%-8s %14s\n' scalar "instr/sample"
for scalar in double float; do
  n0=$(count_instructions "$machine" "$dir/arc_cost_${scalar}_0.elf")
  n100=$(count_instructions "$machine" "$dir/arc_cost_${scalar}_100.elf")
  printf '%-8s %14s\n' "$scalar" "$(( (n100 - n0) / 100 ))"
done
