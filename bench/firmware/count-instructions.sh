#!/usr/bin/env bash
# Instructions per firmware step on an emulated Arm M-profile core, counted exactly: QEMU runs each
# image one instruction per translation block (-singlestep) and logs every block it executes
# (-d exec,nochain); (count with 100 steps - count with 0 steps) / 100 is the cost of one step. Also the
# flash of the step code and of the tables, from the linked image's symbols.
#   bench/firmware/count-instructions.sh BUILD_DIR MACHINE     e.g. build/cortex-m4f mps2-an386
set -euo pipefail
build=$1
machine=$2
dir="$build/bench/firmware"
log=$(mktemp -d)
trap 'rm -rf "$log"' EXIT
count() {
  qemu-system-arm -M "$machine" -nographic -monitor none -serial none -semihosting-config enable=on,target=native \
    -singlestep -d exec,nochain -D "$log/trace" -kernel "$1" > /dev/null 2>&1
  grep -c '^Trace' "$log/trace"
}
printf '%-8s %18s %12s %10s\n' arithmetic "instructions/step" "step code" tables
for arithmetic in float q31 double; do
  zero=$(count "$dir/step_cost_${arithmetic}_0.elf")
  hundred=$(count "$dir/step_cost_${arithmetic}_100.elf")
  per_step=$(( (hundred - zero) / 100 ))
  read -r code tables < <(arm-none-eabi-nm -C -S "$dir/step_cost_${arithmetic}_100.elf" | /usr/bin/python3 -c '
import sys
code = tables = 0
for line in sys.stdin:
    parts = line.split(None, 3)
    if len(parts) < 4:
        continue
    size, name = int(parts[1], 16), parts[3]
    if "gains::paper::k" in name:
        tables += size
    elif "ObserverController" in name:
        code += size
print(code, tables)')
  printf '%-8s %18d %10d B %8d B\n' "$arithmetic" "$per_step" "$code" "$tables"
done
