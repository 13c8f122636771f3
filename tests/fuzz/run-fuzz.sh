#!/usr/bin/env bash
# Builds a libFuzzer target with clang (Debian's clang 14: -fsanitize=fuzzer,address,undefined, outside the
# gcc presets) and fuzzes it for SECONDS seconds from its committed seed corpus, tests/fuzz/corpus/TARGET
# (docs/fuzzing.md). A crash, a sanitizer finding, an uncaught exception or a failed property fails the run;
# the reproducer is left in WORKDIR/TARGET.
#   tests/fuzz/run-fuzz.sh SECONDS [WORKDIR [TARGET]]     (WORKDIR default build/fuzz, TARGET default link)
#   SRPCTL_FUZZ_BINARY=PATH tests/fuzz/run-fuzz.sh ...      runs PATH instead of building the target
# TARGET: link (link_fuzz.cpp), mission (mission_fuzz.cpp), replay (replay_fuzz.cpp), merge (merge_fuzz.cpp).
# The replay target is the replay program of the paper mission: it needs that mission's generated tables
# from a host build, SRPCTL_FUZZ_BUILD (default build/host; srpctl-missions/paper and include/); the merge
# target that build's configured include/srpctl/version.hpp. Each
# target is rebuilt only when one of its sources or headers is newer than its binary.
set -euo pipefail
seconds=${1:?usage: run-fuzz.sh SECONDS [WORKDIR [TARGET]]}
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
work=${2:-$root/build/fuzz}
target=${3:-link}
cxx=${CXX_FUZZ:-clang++}
launcher=()
if command -v ccache > /dev/null; then launcher=(ccache); fi

flags=(-std=c++17 -O1 -g -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all)
warnings=(-Wall -Wextra -Wconversion -Werror)
mission_src=("$root"/gaingen/mission/src/{input_error,toml_section,validate,load_mission,plant,orbital_elements}.cpp
             "$root"/gaingen/mission/src/sections/*.cpp)
case "$target" in
  link)
    sources=("$here/link_fuzz.cpp")
    deps=("$here/link_fuzz.cpp" "$root/firmware/include/srpctl/link")
    includes=(-I "$root/firmware/include")
    options=(-max_len=1024)
    ;;
  mission)
    # The loader checks epochs and takes the Sun's direction with srpctl::astro's time and ephemeris.
    sources=("$here/mission_fuzz.cpp" "${mission_src[@]}" "$root/gaingen/mission/src/toml_implementation.cpp"
             "$root"/hostsim/astro/src/{time,sun_moon}.cpp)
    deps=("$here/mission_fuzz.cpp" "$root/gaingen/mission" "$root/firmware/include" "$root/hostsim/astro")
    includes=(-I "$root/gaingen/mission/include" -I "$root/gaingen/mission/src" -I "$root/firmware/include"
              -I "$root/hostsim/astro/include" -isystem /usr/include/eigen3 -DTOML_HEADER_ONLY=0)
    options=(-max_len=8192)
    ;;
  replay)
    build=${SRPCTL_FUZZ_BUILD:-$root/build/host}
    mission_include=("$build/srpctl-missions/paper/program" "$build/srpctl-missions/paper/include" "$build/include")
    # The host's board (board_init, the sample timer), as the replay program's image links it.
    sources=("$here/replay_fuzz.cpp" "$root/firmware/platform/console_format.cpp"
             "$root/firmware/platform/board_common.cpp" "$root/firmware/boards/linux/board.cpp")
    deps=("$here/replay_fuzz.cpp" "$root/firmware/programs/replay.cpp" "$root/firmware/include"
          "$root/firmware/platform" "$root/firmware/boards/linux" "${mission_include[@]}")
    includes=(-I "$root/firmware/include" -I "$root/firmware/platform/include" -I "$root/firmware/programs")
    for include in "${mission_include[@]}"; do includes+=(-I "$include"); done
    options=(-max_len=4096)
    ;;
  merge)
    sources=("$here/merge_fuzz.cpp" "$root"/hostsim/sim/src/{merge_shards,runs_csv,campaign_json,method_names,number_format}.cpp)
    deps=("$here/merge_fuzz.cpp" "$root/hostsim" "$root/gaingen" "$root/firmware/include")
    includes=(-I "$root/hostsim/sim/include" -I "$root/hostsim/sim/src" -I "$root/hostsim/astro/include"
              -I "$root/firmware/include" -I "${SRPCTL_FUZZ_BUILD:-$root/build/host}/include" -isystem /usr/include/eigen3)
    for lib in mission design control placement analysis; do includes+=(-I "$root/gaingen/$lib/include"); done
    options=(-max_len=16384)
    ;;
  *)
    echo "run-fuzz.sh: unknown target \"$target\": expected link, mission, replay or merge" >&2
    exit 2
    ;;
esac

dir="$work/$target"
binary="${SRPCTL_FUZZ_BINARY:-$dir/${target}_fuzz}"
mkdir -p "$dir/corpus" "$dir/obj"
# SRPCTL_FUZZ_BINARY: a target built elsewhere (make test's, tests/fuzz/CMakeLists.txt), run as it is.
if [[ -z ${SRPCTL_FUZZ_BINARY:-} && ( ! -x "$binary" || -n "$(find "${deps[@]}" -newer "$binary" -print -quit)" ) ]]; then
  objects=()
  for source in "${sources[@]}"; do
    name=${source#"$root"/}
    objects+=("$dir/obj/${name//\//_}.o")
  done
  # Two compilers at a time (the build machines are shared).
  printf '%s\n' "${sources[@]}" | xargs -P 2 -I{} sh -c \
    'src=$1; shift; root=$1; shift; obj=$1; shift; name=$(printf %s "${src#"$root"/}" | tr / _)
     exec "$@" -c "$src" -o "$obj/$name.o"' \
    sh {} "$root" "$dir/obj" "${launcher[@]}" "$cxx" "${flags[@]}" "${warnings[@]}" "${includes[@]}"
  "$cxx" "${flags[@]}" "${objects[@]}" -o "$binary.tmp"
  mv "$binary.tmp" "$binary"
fi
cd "$dir"
# New inputs go to $dir/corpus, the committed seeds are read only.
"$binary" -max_total_time="$seconds" "${options[@]}" -timeout=10 -print_final_stats=1 corpus "$here/corpus/$target" 2>&1 |
  tail -n 15
