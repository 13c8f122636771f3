#!/usr/bin/env bash
# Runs `make NAME`'s steps and prints, before and after, what bench/results/write_results.py reads from a
# log saved among its captures (make-test.log, make-demo.log, make-gains.log; docs/results.md, "How long the
# commands take"):
#   make NAME: start at commit C, ccache holding F files     (F = 0 or "no ccache": a cold build)
#   make NAME: wall S s                                      (only when the steps succeeded)
#   bench/results/timed.sh NAME COMMAND...
set -euo pipefail
name=$1
shift
commit=$(git rev-parse --short HEAD 2>/dev/null || echo "unknown")
files="no ccache"
if command -v ccache >/dev/null; then
  files=$(ccache --print-stats 2>/dev/null | sed -n 's/^files_in_cache\t//p')
  files=${files:-0}
fi
echo "make $name: start at commit $commit, ccache holding $files files"
start=$(date +%s)
"$@"
echo "make $name: wall $(($(date +%s) - start)) s"
