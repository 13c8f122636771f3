#!/usr/bin/env bash
# The cross-target bit-exactness test: the arithmetic digests recorded by `ctest` in each preset's
# build tree must all be present and identical.
#   tests/target/compare-digests.sh BUILD_ROOT PRESET...
set -euo pipefail
root=$1
shift
reference=""
status=0
for preset in "$@"; do
  file="$root/$preset/digests/arithmetic.txt"
  if [[ ! -f "$file" ]]; then
    echo "compare-digests: $preset: no digest at $file (did its ctest run?)"
    status=1
    continue
  fi
  line=$(cat "$file")
  printf '  %-16s %s\n' "$preset" "$line"
  if [[ -z "$reference" ]]; then
    reference=$line
  elif [[ "$line" != "$reference" ]]; then
    echo "compare-digests: $preset differs from $1"
    status=1
  fi
done
if [[ $status -eq 0 ]]; then echo "compare-digests: identical on $# targets"; fi
exit $status
