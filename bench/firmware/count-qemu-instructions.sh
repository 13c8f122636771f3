# Sourced by count-arc-instructions.sh and count-lambert-instructions.sh: the exact executed-instruction
# count of one bare-metal image, as count-instructions.sh counts the step. QEMU runs the image one
# instruction per translation block (-singlestep) and logs every block it executes (-d exec,nochain); the
# log goes through a pipe into grep -c, not to disk (100 Lambert solves on Cortex-M4F log millions of lines).
#   count_instructions MACHINE IMAGE     prints the count (MACHINE: mps2-an386 Cortex-M4F, mps2-an500 M7);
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
