#!/usr/bin/env bash
# Instructions per reference-arc sample (arc_cost.cpp) on an emulated Arm M-profile core, counted exactly
# as count-instructions.sh counts the step: QEMU runs each image one instruction per translation block
# (-singlestep) and logs every block it executes (-d exec,nochain); the images for 100 and 0 samples
# differ by 100 samples. Every instruction counted, library code (soft-float double on Cortex-M4F) included.
#   bench/firmware/count-arc-instructions.sh BUILD_DIR MACHINE     (cortex-m4f: mps2-an386, cortex-m7: mps2-an500)
set -euo pipefail
build=$1
machine=$2
dir="$build/bench/firmware"
log=$(mktemp -d)
trap 'rm -rf "$log"' EXIT
count() {
  qemu-system-arm -M "$machine" -nographic -monitor none -serial none -semihosting-config enable=on,target=native \
    -singlestep -d exec,nochain -D "$log/trace" -kernel "$1" > /dev/null 2>&1
  grep -c '^Trace ' "$log/trace"
}
printf '%-8s %14s\n' scalar "instr/sample"
for scalar in double float; do
  n0=$(count "$dir/arc_cost_${scalar}_0.elf")
  n100=$(count "$dir/arc_cost_${scalar}_100.elf")
  printf '%-8s %14s\n' "$scalar" "$(( (n100 - n0) / 100 ))"
done
