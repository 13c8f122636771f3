# Sourced by the count scripts of bench/firmware: the exact executed-instruction count of one bare-metal image. QEMU runs the image one
# instruction per translation block (-singlestep) and logs every block it executes (-d exec,nochain); the
# log goes through a pipe into grep -c, not to disk (100 Lambert solves on Cortex-M4F log millions of lines).
#   count_instructions MACHINE IMAGE     prints the count (MACHINE: mps2-an386 Cortex-M4F, mps2-an500 M7,
#                                        netduinoplus2 STM32F405);
#                                        fails if the image does not exit 0
count_instructions() {
  local fifo
  fifo=$(mktemp -u /tmp/srpctl-qemu-trace.XXXXXX)
  mkfifo "$fifo"
  grep -c '^Trace ' < "$fifo" &
  local counter=$!
  local status=0
  qemu-system-arm -M "$1" -nographic -monitor none -serial none -semihosting-config enable=on,target=native \
    -singlestep -d exec,nochain -D "$fifo" -kernel "$2" > /dev/null 2>&1 || status=$?
  wait "$counter" || true
  rm -f "$fifo"
  if ((status != 0)); then
    echo "count_instructions: $2 exited $status on $1" >&2
    return 1
  fi
}

# The two runs of a step image pair STEM_0 / STEM_100 (0 and 100 steps) of BUILD_DIR that step_footprint.py
# reads: their traces (to disk: it attributes every block to a function) and their symbol tables, into LOG_DIR.
# The images run under the build's own test emulator (BUILD_DIR/bench/firmware/target.sh, written by its CMake):
# qemu-system-* or qemu-user with the trace options after the program's name; the LEON3's runner (leon3_run.py)
# passes them on to QEMU from SRPCTL_QEMU_OPTIONS.
#   trace_step_pair BUILD_DIR STEM LOG_DIR     fails if either image does not exit 0
trace_step_pair() {
  local emulator nm suffix steps status
  source "$1/bench/firmware/target.sh"
  for steps in 0 100; do
    status=0
    local trace=(-singlestep -d exec,nochain -D "$3/trace_$steps")
    if [[ ${emulator[0]} == qemu-* ]]; then
      "${emulator[0]}" "${trace[@]}" "${emulator[@]:1}" "$2_$steps$suffix" > /dev/null 2>&1 || status=$?
    else
      SRPCTL_QEMU_OPTIONS="${trace[*]}" "${emulator[@]}" "$2_$steps$suffix" > /dev/null 2>&1 || status=$?
    fi
    if ((status != 0)); then
      echo "trace_step_pair: $2_$steps$suffix exited $status under ${emulator[*]}" >&2
      return 1
    fi
    "$nm" -C -S "$2_$steps$suffix" > "$3/nm_$steps"
  done
}
