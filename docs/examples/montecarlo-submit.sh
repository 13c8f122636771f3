#!/bin/bash
# Submits a Monte Carlo campaign to Slurm (docs/montecarlo.md, "On a cluster: Slurm job array"): the job array
# montecarlo-array.sbatch, one shard per task, with the sbatch options given (they override its #SBATCH lines:
# 20 tasks of 8 cores), then montecarlo-merge.sbatch, which starts only once every task has exited 0
# (afterok) and writes OUT/all. Prints the two job ids. Run it from the directory the paths are relative to
# (the jobs' working directory, their logs mc-*.log). The campaign, from the environment (defaults):
#   HOSTSIM  the hostsim binary         (build/host/bin/hostsim)
#   MISSION  the mission file           (missions/leo-cubesat.toml)
#   RUNS     runs in the whole campaign (10000)
#   SEED     the campaign's seed        (2026)
#   OUT      the shards OUT/shard-K and the merged campaign OUT/all (out/mc)
#     [HOSTSIM=...] [MISSION=...] [RUNS=...] [SEED=...] [OUT=...] montecarlo-submit.sh [SBATCH_OPTION...]
# e.g. RUNS=2000 docs/examples/montecarlo-submit.sh --array=0-3 --cpus-per-task=4
set -euo pipefail
here=$(dirname "$0")
export HOSTSIM=${HOSTSIM:-build/host/bin/hostsim} MISSION=${MISSION:-missions/leo-cubesat.toml}
export RUNS=${RUNS:-10000} SEED=${SEED:-2026} OUT=${OUT:-out/mc}
# sbatch passes the environment to the jobs (--export=ALL, its default).
array=$(sbatch --parsable --export=ALL "$@" "$here/montecarlo-array.sbatch")
array=${array%%;*}  # JOBID;CLUSTER on a multi-cluster setup
merge=$(sbatch --parsable --export=ALL --dependency=afterok:"$array" "$here/montecarlo-merge.sbatch")
echo "$array ${merge%%;*}"
