#!/usr/bin/env bash
# The Slurm path of docs/montecarlo.md on a real Slurm: a one-node cluster of Debian's slurm-wlm (slurmctld and
# slurmd) and munge (munged), private to this test and local only (127.0.0.1, two free ports, its own munge key
# and socket, state, spool and logs in a temporary directory; no accounting), runs the shipped
# docs/examples/montecarlo-submit.sh: the job array docs/examples/montecarlo-array.sbatch (4 shards of an 8-run
# leo-cubesat campaign) and the dependent merge, docs/examples/montecarlo-merge.sbatch. The merged runs.csv,
# statistics.json and campaign.json must equal those of the same campaign run unsharded, byte for byte.
# Whatever happens, the jobs are cancelled and the daemons stopped (by their process ids) and the directory
# removed; the whole test has a deadline.
#   tests/cluster/slurm_test.sh HOSTSIM [DEADLINE_S]       (DEADLINE_S default 300)
# Needs root (slurmd runs jobs as their user, here root) and the packages of
# `toolchains/install-debian-packages.sh` (slurm-wlm, munge): without them it fails, naming what is missing.
# Exit status: 0 PASS, 1 FAIL (the reason and the daemons' and jobs' logs on stderr).
set -euo pipefail
hostsim=$(realpath -m "${1:?usage: slurm_test.sh HOSTSIM [DEADLINE_S]}")
deadline=$((SECONDS + ${2:-300}))
root=$(cd "$(dirname "$0")/../.." && pwd)
mission=$root/missions/leo-cubesat.toml
runs=8
seed=2026
shards=4

work=""
pids=()   # munged, slurmctld, slurmd: stopped in reverse order
jobs=()   # the job ids submitted, cancelled on the way out

fail() {
  echo "cluster.slurm: FAIL: $*" >&2
  if [[ -n "$work" ]]; then
    for f in "$work"/log/*.out "$work"/campaign/mc-*.log; do
      [[ -f "$f" ]] || continue
      echo "--- $f (last 20 lines)" >&2
      tail -n 20 "$f" >&2
    done
  fi
  exit 1
}

# Stops pid $1: SIGTERM, up to 10 s, then SIGKILL.
stop() {
  kill "$1" 2> /dev/null || return 0
  for _ in $(seq 100); do
    kill -0 "$1" 2> /dev/null || return 0
    sleep 0.1
  done
  kill -KILL "$1" 2> /dev/null || true
}

cleanup() {
  local status=$?
  set +e
  if ((${#jobs[@]} > 0)); then
    timeout 10 scancel "${jobs[@]}" 2> /dev/null
    for _ in $(seq 100); do  # slurmd ends the jobs' processes
      [[ -z "$(timeout 10 squeue -h -j "$(IFS=,; echo "${jobs[*]}")" 2> /dev/null)" ]] && break
      sleep 0.1
    done
  fi
  for ((i = ${#pids[@]} - 1; i >= 0; i--)); do stop "${pids[i]}"; done
  wait 2> /dev/null
  [[ -n "$work" ]] && rm -rf "$work"
  exit "$status"
}
trap cleanup EXIT
trap 'fail "interrupted"' INT TERM

[[ $(id -u) -eq 0 ]] || fail "needs root: slurmd starts the jobs as their user and slurmctld runs as SlurmUser=root"
for tool in setpriv munged mungekey slurmctld slurmd sbatch squeue sinfo scontrol scancel python3; do
  command -v "$tool" > /dev/null ||
    fail "$tool not found (toolchains/install-debian-packages.sh installs Debian's slurm-wlm and munge)"
done
[[ -x "$hostsim" ]] || fail "no hostsim at $hostsim"
# An enclosing Slurm job's variables would steer sbatch and the unsharded run.
while read -r name; do unset "$name"; done < <(env | sed -n 's/^\(SLURM_[A-Z_]*\)=.*/\1/p')

# munged wants execute permission for everyone on its socket's directories and its key readable by it alone;
# the socket path must fit sun_path (108 bytes), hence a short temporary directory rather than the build tree.
work=$(mktemp -d "${TMPDIR:-/tmp}/srpctl-slurm.XXXXXX")
chmod 755 "$work"
mkdir -p "$work"/{run,state,spool,log,campaign} "$work/key"
chmod 700 "$work/key"
mungekey --create --keyfile="$work/key/munge.key" || fail "mungekey --create failed"
# Each daemon in the foreground (logging to stderr, log/NAME.out) as our child, sent SIGTERM should this script
# die without its clean-up (SIGKILL).
daemon() { setpriv --pdeathsig TERM "$@" & }
daemon munged --foreground --socket="$work/run/munge.sock" --key-file="$work/key/munge.key" \
  --pid-file="$work/run/munged.pid" --log-file="$work/log/munged.log" --seed-file="$work/key/munged.seed" \
  > "$work/log/munged.out" 2>&1
pids+=($!)

# Two ports free now (the kernel's choice for a bind to port 0), for slurmctld and slurmd.
read -r ctld_port slurmd_port < <(python3 -c '
import socket
s = [socket.socket() for _ in range(2)]
for x in s:
    x.bind(("127.0.0.1", 0))
print(*[x.getsockname()[1] for x in s])')
# The node as slurmd sees it (NodeName from the host name, CPUs, sockets, cores, threads), without its memory.
node_line=$(slurmd -C | sed -n 's/ RealMemory=[0-9]*//; /^NodeName=/p')
node=${node_line%% *}
node=${node#NodeName=}
[[ -n "$node" ]] || fail "slurmd -C gave no NodeName line"
export SLURM_CONF=$work/slurm.conf
cat > "$SLURM_CONF" << EOF
ClusterName=srpctl-test
SlurmctldHost=$node(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$work/run/munge.sock
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/run/slurmctld.pid
SlurmdPidFile=$work/run/slurmd.pid
MailProg=/bin/true
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/builtin
DependencyParameters=kill_invalid_depend
MinJobAge=3600
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
MpiDefault=none
ReturnToService=2
$node_line NodeAddr=127.0.0.1 State=UNKNOWN
PartitionName=test Nodes=$node Default=YES MaxTime=INFINITE State=UP
EOF

for _ in $(seq 100); do
  [[ -S "$work/run/munge.sock" ]] && break
  sleep 0.1
done
[[ -S "$work/run/munge.sock" ]] || fail "munged did not create its socket"
daemon slurmctld -D -i > "$work/log/slurmctld.out" 2>&1
pids+=($!)
daemon slurmd -D -N "$node" > "$work/log/slurmd.out" 2>&1
pids+=($!)

alive() {
  for p in "${pids[@]}"; do kill -0 "$p" 2> /dev/null || fail "a daemon (pid $p) exited"; done
}
while [[ "$(timeout 10 sinfo -h -n "$node" -o %T 2> /dev/null)" != idle ]]; do
  alive
  ((SECONDS < deadline)) || fail "node $node not idle before the deadline"
  sleep 0.2
done
echo "cluster.slurm: node $node idle after $SECONDS s (slurmctld on port $ctld_port, slurmd on $slurmd_port)"

# The shipped submission, from the campaign directory (the jobs' working directory and their logs): 4 tasks of
# one CPU each on this node's CPUs.
cd "$work/campaign"
ids=$(HOSTSIM=$hostsim MISSION=$mission RUNS=$runs SEED=$seed OUT=$work/campaign/mc \
  "$root/docs/examples/montecarlo-submit.sh" --array=0-$((shards - 1)) --cpus-per-task=1) ||
  fail "docs/examples/montecarlo-submit.sh failed"
read -r array merge <<< "$ids"
jobs=("$array" "$merge")
echo "cluster.slurm: submitted array $array ($shards tasks) and merge $merge (afterok:$array)"

# Without accounting, finished jobs stay in slurmctld's memory for MinJobAge: their states from there.
states() { timeout 10 scontrol show job -o "$1" 2> /dev/null | sed -n 's/.* JobState=\([A-Z_]*\) .*/\1/p'; }
while :; do
  merge_state=$(states "$merge")
  [[ "$merge_state" == COMPLETED ]] && break
  for s in $merge_state $(states "$array"); do
    case "$s" in
      PENDING | CONFIGURING | RUNNING | COMPLETING | COMPLETED) ;;
      *) fail "a job ended $s (array $array: $(states "$array" | tr '\n' ' '); merge $merge: $merge_state)" ;;
    esac
  done
  alive
  ((SECONDS < deadline)) || fail "the merge job not COMPLETED before the deadline (state: $merge_state)"
  sleep 0.5
done
echo "cluster.slurm: array and merge COMPLETED after $SECONDS s"

# The same campaign unsharded, outside Slurm.
"$hostsim" montecarlo "$mission" --runs "$runs" --seed "$seed" --out "$work/whole" > /dev/null ||
  fail "the unsharded campaign failed"
for f in runs.csv statistics.json campaign.json; do
  cmp "$work/whole/$f" "$work/campaign/mc/all/$f" ||
    fail "$f of the merged shards differs from the unsharded campaign's"
done
rows=$(($(wc -l < "$work/whole/runs.csv") - 1))
echo "cluster.slurm: PASS: $shards array tasks merged == unsharded ($rows rows; runs.csv, statistics.json," \
  "campaign.json byte for byte) in $SECONDS s"
