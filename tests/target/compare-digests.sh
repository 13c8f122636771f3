#!/usr/bin/env bash
# The cross-target bit-exactness test: every digest that `ctest` recorded in the first preset's build
# tree (build/<preset>/digests/*.txt: the arithmetic core, and the control loop of each shipped mission)
# must be present and identical in every other preset's tree.
#   tests/target/compare-digests.sh BUILD_ROOT PRESET...
set -euo pipefail
root=$1
shift
first=$1
status=0
shopt -s nullglob
files=("$root/$first"/digests/*.txt)
if ((${#files[@]} == 0)); then
  echo "compare-digests: no digests in $root/$first/digests (did its ctest run?)"
  exit 1
fi
for reference_file in "${files[@]}"; do
  name=$(basename "$reference_file")
  [[ "$name" == *fp_contract_fast* ]] && continue  # the deliberately different build
  reference=$(cat "$reference_file")
  echo "$name"
  for preset in "$@"; do
    file="$root/$preset/digests/$name"
    if [[ ! -f "$file" ]]; then
      echo "  $preset: missing $file"
      status=1
      continue
    fi
    line=$(cat "$file")
    printf '  %-16s %s\n' "$preset" "$line"
    if [[ "$line" != "$reference" ]]; then
      echo "  compare-digests: $preset differs from $first"
      status=1
    fi
  done
done
if [[ $status -eq 0 ]]; then echo "compare-digests: ${#files[@]} digests identical on $# targets"; fi
exit $status
