#!/bin/bash
# Merges the shards of montecarlo-array.sbatch into OUT/all, the three files of the unsharded campaign byte for
# byte (docs/montecarlo.md); hostsim merge refuses (exit 2) a missing shard or shards of different campaigns.
# Submitted by montecarlo-submit.sh, to start once every array task has exited 0; HOSTSIM and OUT from there.
#SBATCH --job-name=srpctl-mc-merge
#SBATCH --time=00:10:00
#SBATCH --output=mc-merge-%j.log
set -euo pipefail
"$HOSTSIM" merge "$OUT"/shard-* --out "$OUT/all"
