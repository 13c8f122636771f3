#!/usr/bin/env bash
# Instructions per firmware step on each of its paths (step_paths.cpp: nominal; measurement rejected; innovation
# gate; every axis saturated and the norm limited), for the paper's loop (4 + 2 states, 2 inputs, 2 outputs; its
# tables have neither limits nor a gate) and leo-cubesat's (6 + 3 states, 3 inputs, 3 outputs), counted exactly as
# count-instructions.sh counts the nominal step (trace_step_pair, step_footprint.py). One row per mission,
# arithmetic and path, then per mission and arithmetic the worst path ("worst": the most instructions in step) with
# its footprint: step code and tables (flash), controller and stack (RAM).
# Every image runs under the build's own test emulator (trace_step_pair): QEMU's machine of a bare-metal board,
# qemu-user of a Linux one.
#   bench/firmware/count-step-paths.sh BUILD_DIR     (build/cortex-m4f, build/stm32f405, build/powerpc-linux, build/leon3)
set -euo pipefail
build=$1
dir="$build/bench/firmware"
log=$(mktemp -d)
trap 'rm -rf "$log"' EXIT
source "$(dirname "$0")/count-qemu-instructions.sh"
printf '%-12s %-8s %-9s %10s %9s %10s %10s %8s %10s %8s  %s\n' \
  mission arithmetic path "instr/step" "in step" "step code" "(check)" tables controller stack libraries
for mission in paper leo_cubesat; do
  paths="nominal rejected gate limits"
  if [[ $mission == paper ]]; then paths="nominal rejected"; fi
  for arithmetic in float q31 double; do
    worst=""
    worst_n=-1
    for path in $paths; do
      stem="step_path_${mission}_${arithmetic}_${path}"
      if [[ $mission == paper && $path == nominal ]]; then stem="step_cost_${arithmetic}"; fi
      trace_step_pair "$build" "$dir/$stem" "$log"
      row=$(/usr/bin/python3 "$(dirname "$0")/step_footprint.py" "$log" "$path" \
        "$dir/CMakeFiles/${stem}_100.dir/step_paths.cpp.su" "$mission")
      printf '%-12s %-8s %s\n' "$mission" "$arithmetic" "$row"
      in_step=$(awk '{ print $3 }' <<< "$row")
      if ((in_step > worst_n)); then worst_n=$in_step worst="worst:$row"; fi
    done
    printf '%-12s %-8s %s\n' "$mission" "$arithmetic" "$worst"
  done
done
