#!/usr/bin/env bash
# Instructions per firmware step on an emulated Arm M-profile core, counted exactly: QEMU runs each
# image one instruction per translation block (-singlestep) and logs every block it executes
# (-d exec,nochain). Each image is built for 0 and for 100 nominal steps of the paper mission (step_paths.cpp),
# so a difference of the two runs divided by 100 is the cost of one step, start-up and exit in neither; the
# columns (instructions, step code, tables, RAM) are step_footprint.py's. Images: the preset's -O3, and "_os" the
# same step at -Os. With a host build dir, also host instructions per step from valgrind --tool=callgrind (same
# difference). The step's other paths, and leo-cubesat's loop: count-step-paths.sh.
#   bench/firmware/count-instructions.sh BUILD_DIR [HOST_BUILD_DIR]     (the images run under BUILD_DIR's emulator)
set -euo pipefail
build=$1
host_build=${2:-}
dir="$build/bench/firmware"
log=$(mktemp -d)
trap 'rm -rf "$log"' EXIT
source "$(dirname "$0")/count-qemu-instructions.sh"
printf '%-8s %10s %9s %10s %10s %8s %10s %8s  %s\n' \
  arithmetic "instr/step" "in step" "step code" "(check)" tables controller stack libraries
for arithmetic in float q31 double float_os q31_os; do
  trace_step_pair "$build" "$dir/step_cost_${arithmetic}" "$log"
  /usr/bin/python3 "$(dirname "$0")/step_footprint.py" "$log" "$arithmetic" \
    "$dir/CMakeFiles/step_cost_${arithmetic}_100.dir/step_paths.cpp.su" paper
done
echo "lower bound of the paper loop: 64 multiply-accumulates + 64 coefficient loads per step (controller.hpp)"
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
