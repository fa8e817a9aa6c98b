#!/usr/bin/env bash
# A throw-away single-node Slurm cluster for the tests, started as root without systemd.
#   tools/slurm-cluster.sh start DIR   writes DIR/slurm.conf, starts munged, slurmctld, slurmd;
#                                      prints `export SLURM_CONF=DIR/slurm.conf` on success
#   tools/slurm-cluster.sh stop DIR    stops them by PID and removes DIR
# Everything (munge key and socket, state, logs, PIDs) lives in DIR.
set -euo pipefail
cmd=${1:?start|stop}; dir=${2:?DIR}

stop() {
  # All three at once: the folder is thrown away, so no daemon needs a tidy shutdown.
  local pids=()
  for d in slurmd slurmctld munged; do
    [ -f "$dir/$d.pid" ] && pids+=("$(cat "$dir/$d.pid")")
  done
  if [ ${#pids[@]} -gt 0 ]; then
    kill "${pids[@]}" 2>/dev/null || true
    for _ in $(seq 30); do kill -0 "${pids[@]}" 2>/dev/null || break; sleep 0.1; done
    kill -9 "${pids[@]}" 2>/dev/null || true
  fi
  rm -rf "$dir"
}

free_port() {  # free_port LOW: a port in [LOW, LOW + 20000) that nothing listens on
  local p
  for _ in $(seq 50); do
    p=$(($1 + RANDOM % 20000))
    (exec 3<>"/dev/tcp/127.0.0.1/$p") 2>/dev/null || { echo "$p"; return 0; }
  done
  return 1
}

wait_for() {  # wait_for SECONDS COMMAND...: until COMMAND succeeds or SECONDS have passed
  local end=$((SECONDS + $1)); shift
  while [ $SECONDS -lt $end ]; do timeout 5 "$@" >/dev/null 2>&1 && return 0; sleep 0.1; done
  return 1
}

start() {
  for b in munged slurmctld slurmd sbatch squeue scancel sinfo; do
    command -v "$b" >/dev/null || { echo "slurm-cluster: $b not installed (apt-get install slurm-wlm munge)" >&2; exit 2; }
  done
  # A start that fails half-way stops what it started.
  trap 'for f in "$dir"/log/*.log; do echo "== $f"; tail -5 "$f"; done >&2 || true; stop' EXIT
  mkdir -p "$dir"/{munge,state,spool,log}
  chmod 0755 "$dir" "$dir/munge"
  dd if=/dev/urandom of="$dir/munge/munge.key" bs=1024 count=1 status=none
  chmod 0400 "$dir/munge/munge.key"
  munged --force --key-file="$dir/munge/munge.key" --socket="$dir/munge/munge.socket" \
    --pid-file="$dir/munged.pid" --log-file="$dir/log/munged.log" --seed-file="$dir/munge/seed"
  host=$(hostname -s); cpus=$(nproc)
  mem=$(awk '/MemTotal/ {print int($2/1024*0.8)}' /proc/meminfo)
  cat >"$dir/slurm.conf" <<CONF
ClusterName=gaitforge
SlurmctldHost=$host(127.0.0.1)
SlurmUser=root
SlurmdUser=root
SlurmctldPort=$(free_port 20000)
SlurmdPort=$(free_port 40001)
AuthType=auth/munge
AuthInfo=socket=$dir/munge/munge.socket
CredType=cred/munge
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SwitchType=switch/none
MpiDefault=none
ReturnToService=2
SchedulerType=sched/backfill
SchedulerParameters=batch_sched_delay=0,sched_min_interval=0
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
KillWait=2
MinJobAge=2
InactiveLimit=0
SlurmctldTimeout=30
SlurmdTimeout=30
MessageTimeout=10
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=$mem State=UNKNOWN
PartitionName=debug Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
  export SLURM_CONF="$dir/slurm.conf"
  slurmctld -i -f "$SLURM_CONF"
  slurmd -f "$SLURM_CONF"
  if ! wait_for 20 sh -c 'sinfo -h -o %t | grep -qE "^(idle|mix|alloc)"'; then
    echo "slurm-cluster: the node did not come up" >&2
    exit 1
  fi
  trap - EXIT
  echo "export SLURM_CONF=$SLURM_CONF"
}

case $cmd in
  # A loaded machine can miss the first start (a daemon slow to register): one more try, new ports.
  start) (start) || { echo "slurm-cluster: trying once more" >&2; start; } ;;
  stop) stop ;;
  *) echo "usage: $0 start|stop DIR" >&2; exit 2 ;;
esac
