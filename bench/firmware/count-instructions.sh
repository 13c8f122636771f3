#!/usr/bin/env bash
# Instructions per firmware step on an emulated Arm M-profile core, counted exactly: QEMU runs each
# image one instruction per translation block (-singlestep) and logs every block it executes
# (-d exec,nochain); (count with 100 steps - count with 0 steps) / 100 is the cost of one step with the
# benchmark loop around it ("instr/step"); "in step" counts only the instructions executed in the
# step's own code. Also,
# from the linked image: flash of the step code (step_once and what it did not inline; the one-time
# check_tables of construction is listed apart) and of the tables; RAM of the controller object
# (g_controller's symbol) and the step's stack (-fstack-usage, the deepest of the step's frames summed).
# With a host build dir, also host instructions per step from valgrind --tool=callgrind (same difference).
#   bench/firmware/count-instructions.sh BUILD_DIR MACHINE [HOST_BUILD_DIR]
set -euo pipefail
build=$1
machine=$2
host_build=${3:-}
dir="$build/bench/firmware"
log=$(mktemp -d)
trap 'rm -rf "$log"' EXIT
count() {
  qemu-system-arm -M "$machine" -nographic -monitor none -serial none -semihosting-config enable=on,target=native \
    -singlestep -d exec,nochain -D "$log/trace" -kernel "$1" > /dev/null 2>&1
  grep -c '^Trace' "$log/trace"
}
# Of the last trace: instructions executed inside the step's own code (the step function and the
# ObserverController functions it calls) per step, i.e. without the benchmark loop around it.
in_step() {
  arm-none-eabi-nm -C -S "$1" | /usr/bin/python3 -c '
import re, sys
ranges = []
for line in sys.stdin:
    parts = line.split(None, 3)
    if len(parts) == 4 and ("step_once" in parts[3] or ("ObserverController" in parts[3] and "check_tables" not in parts[3])):
        ranges.append((int(parts[0], 16), int(parts[1], 16)))
n = 0
for line in open(sys.argv[1]):
    m = re.match(r"Trace [0-9]+: 0x[0-9a-f]+ \[[0-9a-f]+/([0-9a-f]+)/", line)
    if m:
        pc = int(m.group(1), 16)
        n += any(s <= pc < s + size for s, size in ranges)
print(n // 100)' "$log/trace"
}
# Lower bound (controller.hpp): 64 multiply-accumulates and 64 coefficient loads per step for this loop.
printf '%-8s %10s %9s %10s %12s %8s %10s %8s   lower bound: 64 MAC + 64 coefficient loads\n' \
  arithmetic "instr/step" "in step" "step code" "(check)" tables "controller" stack
for arithmetic in float q31 double; do
  zero=$(count "$dir/step_cost_${arithmetic}_0.elf")
  hundred=$(count "$dir/step_cost_${arithmetic}_100.elf")
  per_step=$(( (hundred - zero) / 100 ))
  own=$(in_step "$dir/step_cost_${arithmetic}_100.elf")
  su="$dir/CMakeFiles/step_cost_${arithmetic}_100.dir/step_cost.cpp.su"
  read -r code check tables ram stack < <(arm-none-eabi-nm -C -S "$dir/step_cost_${arithmetic}_100.elf" | /usr/bin/python3 -c '
import sys
code = check = tables = ram = 0
for line in sys.stdin:
    parts = line.split(None, 3)
    if len(parts) < 4:
        continue
    size, name = int(parts[1], 16), parts[3]
    if "gains::paper::k" in name:
        tables += size
    elif "check_tables" in name:
        check += size
    elif "ObserverController" in name and ("step" in name or "limit_norm" in name):
        code += size
    elif "g_controller" in name:
        ram += size
stack = 0
for line in open(sys.argv[1]):
    if "step_once" in line or "step_checked" in line or "limit_norm" in line:
        stack += int(line.split()[-2])
print(code, check, tables, ram, stack)' "$su")
  printf '%-8s %10d %9d %8d B %10d B %6d B %8d B %6d B\n' "$arithmetic" "$per_step" "$own" "$code" "$check" "$tables" "$ram" "$stack"
done
if [[ -n "$host_build" ]]; then
  echo "host (x86-64), valgrind --tool=callgrind, instructions per step:"
  for arithmetic in float q31 double; do
    ir() {
      valgrind --tool=callgrind --callgrind-out-file="$log/cg" "$1" > /dev/null 2> "$log/err"
      sed -n 's/^summary: //p' "$log/cg"
    }
    zero=$(ir "$host_build/bin/step_cost_${arithmetic}_0")
    hundred=$(ir "$host_build/bin/step_cost_${arithmetic}_100")
    printf '  %-8s %8d\n' "$arithmetic" $(( (hundred - zero) / 100 ))
  done
fi
