#!/usr/bin/env bash
# Whole-process wall time of `gaingen design` against bench/gaingen/paper_design.m (Octave + octave-control)
# doing the same design on the paper mission with controller.design = "hinf" (c2d, lqr, dlqr, place of the
# disturbance observer, H-infinity gamma_min bisection in continuous and discrete time; gaingen also
# quantizes and writes gains.hpp and design.json). Both run REPS times, interleaved, in one invocation;
# prints the minimum, median and maximum wall time of each and their ratios. Also times `gaingen design missions/paper.toml`
# (the shipped LQR design, no H-infinity) for reference.
#   bench/gaingen/compare-octave.sh [BUILD_DIR] [REPS]
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
build="${1:-$root/build/host}"
reps="${2:-11}"
gaingen="$build/bin/gaingen"
[[ -x "$gaingen" ]] || { echo "compare-octave.sh: $gaingen not built" >&2; exit 1; }
command -v octave-cli > /dev/null || { echo "compare-octave.sh: octave-cli not installed" >&2; exit 1; }

work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
sed 's/^design = "lqr"/design = "hinf"/' "$root/missions/paper.toml" > "$work/paper-hinf.toml"
grep -q '^design = "hinf"' "$work/paper-hinf.toml" || { echo "compare-octave.sh: could not set design = hinf" >&2; exit 1; }

# time_us CMD...: wall time of one run [us], read from bash's own clock (EPOCHREALTIME: reading `date`
# would add a process start, several ms on a small VM, to every run of both programs); the command's
# output goes to $work/last.
time_us() {
  local t0="${EPOCHREALTIME/[.,]/}"
  "$@" > "$work/last" 2>&1 || { cat "$work/last" >&2; exit 1; }
  local t1="${EPOCHREALTIME/[.,]/}"
  echo $((10#$t1 - 10#$t0))
}
# spread: "min median max" of the numbers on stdin.
spread() { sort -n | awk '{ v[NR] = $1 } END { m = (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2; print v[1], m, v[NR] }'; }

: > "$work/gaingen_hinf"; : > "$work/gaingen_lqr"; : > "$work/octave"
for ((i = 0; i < reps; ++i)); do
  time_us "$gaingen" design "$work/paper-hinf.toml" --out "$work/out-hinf" --quiet >> "$work/gaingen_hinf"
  time_us "$gaingen" design "$root/missions/paper.toml" --out "$work/out-lqr" --quiet >> "$work/gaingen_lqr"
  time_us octave-cli --no-gui --norc "$here/paper_design.m" >> "$work/octave"
done
read -r g_min g g_max <<< "$(spread < "$work/gaingen_hinf")"
read -r l_min l l_max <<< "$(spread < "$work/gaingen_lqr")"
read -r o_min o o_max <<< "$(spread < "$work/octave")"
echo "=== gaingen vs Octave, paper mission, whole process, $reps interleaved runs (wall time: min / median / max)"
awk -v g0="$g_min" -v g="$g" -v g1="$g_max" -v l0="$l_min" -v l="$l" -v l1="$l_max" -v o0="$o_min" -v o="$o" -v o1="$o_max" 'BEGIN {
  printf "gaingen design (hinf: c2d, lqr, dlqr, place, H-inf bisection x2, q31, emit)  %7.1f / %7.1f / %7.1f ms\n", g0 / 1000, g / 1000, g1 / 1000
  printf "octave-cli bench/gaingen/paper_design.m (same design, no emission)         %7.1f / %7.1f / %7.1f ms\n", o0 / 1000, o / 1000, o1 / 1000
  printf "ratio octave / gaingen: of the medians %.1f, of the minima %.1f (goal: at least 10)\n", o / g, o0 / g0
  printf "gaingen design missions/paper.toml (lqr, no H-inf)                           %7.1f / %7.1f / %7.1f ms\n", l0 / 1000, l / 1000, l1 / 1000
}'
grep -o 'gamma_min continuous [0-9.e+-]* discrete [0-9.e+-]*' "$work/last" | sed 's/^/octave: /' || true
