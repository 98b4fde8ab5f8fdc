#!/usr/bin/env bash
# A real Slurm cluster of one node on this machine: munged, slurmctld and slurmd started here
# with a configuration of their own (nothing of the machine's is used or changed), the batch
# recipe of deploy/slurm submitted for a manifest of four short sessions as an array of two
# tasks plus the gallery job, and the books compared byte for byte with one local batch.
# The daemons this script started are stopped by their pids however it ends.
#   slurm_test.sh PROGRAM WORK_DIR        (./run.sh cluster-test)
set -euo pipefail
program=$(realpath "$1")
work=$(realpath -m "$2")
source_dir=$(cd "$(dirname "$0")/../.." && pwd)
if [ "$(id -u)" -ne 0 ]; then
  echo "cluster-test: slurmd starts jobs as their users, so it runs as root: sudo ./run.sh cluster-test" >&2
  exit 1
fi

pids=()
stop_daemons() {
  local pid
  for pid in "${pids[@]}"; do kill "$pid" 2>/dev/null || true; done
  for pid in "${pids[@]}"; do
    for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.2; done
    kill -9 "$pid" 2>/dev/null || true
  done
  pids=()
}
trap stop_daemons EXIT
trap 'exit 130' INT TERM

# Waits up to $1 seconds for the command after it to succeed.
wait_for() {
  local seconds=$1
  shift
  for _ in $(seq $((seconds * 5))); do "$@" >/dev/null 2>&1 && return 0; sleep 0.2; done
  echo "cluster-test: gave up after $seconds s waiting for: $*" >&2
  return 1
}
pid_of() { [ -s "$1" ] && cat "$1"; }

rm -rf "$work"
mkdir -p "$work"/{run,state,spool,logs,jobs,sessions}
run=$work/run

# munge, with a key of its own, on a socket of its own.
mungekey --create --keyfile="$run/munge.key"
munged --force --socket="$run/munge.socket" --key-file="$run/munge.key" \
  --log-file="$work/logs/munged.log" --pid-file="$run/munged.pid" --seed-file="$run/munged.seed"
wait_for 10 pid_of "$run/munged.pid"
pids+=("$(cat "$run/munged.pid")")

# One node: this machine, its cores, three quarters of its memory. Ports away from Slurm's own.
host=$(hostname -s)
memory=$(($(awk '/MemTotal/ {print $2}' /proc/meminfo) / 1024 * 3 / 4))
port=${GAMECOMIC_SLURM_PORT:-16817}
export SLURM_CONF=$work/slurm.conf
cat > "$SLURM_CONF" <<CONF
ClusterName=gamecomic-test
SlurmctldHost=$host
SlurmUser=root
SlurmdUser=root
SlurmctldPort=$port
SlurmdPort=$((port + 1))
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$run/munge.socket
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$run/slurmctld.pid
SlurmdPidFile=$run/slurmd.pid
SlurmctldLogFile=$work/logs/slurmctld.log
SlurmdLogFile=$work/logs/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
SchedulerType=sched/backfill
ReturnToService=2
MpiDefault=none
NodeName=$host CPUs=$(nproc) RealMemory=$memory State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
slurmctld -f "$SLURM_CONF"
wait_for 20 pid_of "$run/slurmctld.pid"
pids+=("$(cat "$run/slurmctld.pid")")
slurmd -f "$SLURM_CONF"
wait_for 20 pid_of "$run/slurmd.pid"
pids+=("$(cat "$run/slurmd.pid")")
node_idle() { sinfo -h -N -o %T | grep -qx idle; }
wait_for 60 node_idle
echo "cluster-test: one node ($host, $(nproc) cores, $memory MB) up"

# Four short sessions and their manifest.
for seed in 1 2 3 4; do
  "$program" simulate --map MAP01 --seconds 20 --seed "$seed" -o "$work/sessions/duel-$seed.xml" >/dev/null
done
{
  echo "shards = 2"
  for seed in 1 2 3 4; do
    printf '[[session]]\nlog = "duel-%s.xml"\nlod = [1, 2]\n' "$seed"
  done
} > "$work/sessions/sessions.toml"

start=$(date +%s)
read -r array gallery < <(cd "$work/jobs" && GAMECOMIC=$program \
  "$source_dir/deploy/slurm/submit.sh" "$work/sessions/sessions.toml" "$work/slurm-out" 2 \
  --chdir="$work/jobs" --mem=2G)
echo "cluster-test: array job $array (2 tasks) and gallery job $gallery submitted"
job_done() {
  local state
  state=$(scontrol show job "$1" 2>/dev/null | grep -o 'JobState=[A-Z_]*' | sort -u)
  [ -n "$state" ] && ! grep -qE 'PENDING|RUNNING|CONFIGURING|COMPLETING' <<< "$state"
}
wait_for 900 job_done "$gallery"
echo "cluster-test: the jobs ended after $(($(date +%s) - start)) s"
states=$(scontrol show job "$array" | grep -o 'JobState=[A-Z_]*' | sort | uniq -c)
gallery_state=$(scontrol show job "$gallery" | grep -o 'JobState=[A-Z_]*')
echo "$states" | sed 's/^/  array: /'
echo "  gallery: $gallery_state"
if [ "$(echo "$states" | grep -c COMPLETED)" -ne 1 ] || [ "$(echo "$states" | awk '{print $1}')" != 2 ] ||
   [ "$gallery_state" != JobState=COMPLETED ]; then
  echo "cluster-test: a job did not complete; its output is in $work/jobs" >&2
  tail -n 20 "$work"/jobs/*.out >&2 || true
  exit 1
fi

# The same manifest as one local batch: the same bytes.
"$program" batch "$work/sessions/sessions.toml" -o "$work/local-out" > "$work/logs/local-batch.log"
"$program" gallery "$work/local-out" >> "$work/logs/local-batch.log"
if ! diff -r "$work/slurm-out" "$work/local-out" > "$work/logs/diff.log"; then
  echo "cluster-test: the cluster's books differ from the local batch's (see $work/logs/diff.log)" >&2
  head -20 "$work/logs/diff.log" >&2
  exit 1
fi
echo "cluster-test: passed: $(find "$work/slurm-out" -type f | wc -l) files from the cluster, the same bytes as one local batch"
