#!/bin/bash
# One shard of a Monte Carlo campaign per task of this Slurm job array (docs/montecarlo.md, "On a cluster:
# Slurm job array"): task K of M writes OUT/shard-K. Submitted by montecarlo-submit.sh, which sets HOSTSIM,
# MISSION, RUNS, SEED and OUT (its header has their defaults) and passes sbatch options that override these lines.
#SBATCH --job-name=srpctl-mc
#SBATCH --array=0-19
#SBATCH --cpus-per-task=8
#SBATCH --time=01:00:00
#SBATCH --output=mc-%A_%a.log
set -euo pipefail
# No --shard: hostsim takes SLURM_ARRAY_TASK_ID/SLURM_ARRAY_TASK_COUNT, so the array must be --array=0-(M-1).
"$HOSTSIM" montecarlo "$MISSION" --runs "$RUNS" --seed "$SEED" --jobs "$SLURM_CPUS_PER_TASK" \
  --out "$OUT/shard-$SLURM_ARRAY_TASK_ID"
