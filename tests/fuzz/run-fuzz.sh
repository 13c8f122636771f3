#!/usr/bin/env bash
# Builds the link decoder's libFuzzer target with clang (Debian's clang 14: -fsanitize=fuzzer,address,
# undefined, outside the gcc presets) and fuzzes it for SECONDS seconds from the committed seed corpus.
# A crash, a sanitizer finding or a failed property (tests/fuzz/link_fuzz.cpp) fails the run; the
# reproducer is left in WORKDIR.
#   tests/fuzz/run-fuzz.sh SECONDS [WORKDIR]     (WORKDIR default build/fuzz)
set -euo pipefail
seconds=${1:?usage: run-fuzz.sh SECONDS [WORKDIR]}
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
work=${2:-$root/build/fuzz}
cxx=${CXX_FUZZ:-clang++}
mkdir -p "$work/corpus"
binary="$work/link_fuzz"
if [[ ! -x "$binary" || "$here/link_fuzz.cpp" -nt "$binary" || -n "$(find "$root/firmware/include/srpctl/link" -newer "$binary")" ]]; then
  "$cxx" -std=c++17 -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all \
    -Wall -Wextra -Wconversion -Werror -I "$root/firmware/include" "$here/link_fuzz.cpp" -o "$binary.tmp"
  mv "$binary.tmp" "$binary"
fi
cd "$work"
# New inputs go to $work/corpus, the committed seeds are read only.
"$binary" -max_total_time="$seconds" -max_len=1024 -timeout=10 -print_final_stats=1 corpus "$here/corpus" 2>&1 | tail -n 15
