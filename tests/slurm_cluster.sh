#!/bin/bash
# slurm_cluster.sh: a private one-node Slurm cluster for the sweep tests.
#   slurm_cluster.sh start DIR   munged, slurmctld and slurmd with everything
#                                (config, state, spool, sockets, logs) in DIR and
#                                non-default ports; waits until the node is idle.
#                                Prints the SLURM_CONF to export. Exit 1 with the
#                                reason (and the daemon's log) if any fails to start.
#   slurm_cluster.sh stop DIR    stops them by their pid files and removes DIR.
# Needs root (the daemons run as root, munged as the munge user) and
# Debian's slurm-wlm and munge. See /work/shared notes in docs/sweeps.md.
set -euo pipefail
cmd=${1:?start or stop}
dir=${2:?DIR}

die() {
  echo "slurm_cluster: $*" >&2
  for log in "$dir"/munge/munged.log "$dir"/slurmctld.log "$dir"/slurmd.log; do
    [ -f "$log" ] && { echo "--- tail of $log" >&2; tail -n 15 "$log" >&2; }
  done
  exit 1
}

stop_pidfile() {
  local f=$1
  [ -f "$f" ] || return 0
  local pid
  pid=$(cat "$f" 2>/dev/null || true)
  [ -n "$pid" ] || return 0
  kill "$pid" 2>/dev/null || return 0
  for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || return 0; sleep 0.1; done
  kill -9 "$pid" 2>/dev/null || true
}

if [ "$cmd" = stop ]; then
  stop_pidfile "$dir/slurmd.pid"
  stop_pidfile "$dir/slurmctld.pid"
  stop_pidfile "$dir/munge/munged.pid"
  rm -rf "$dir"
  exit 0
fi
[ "$cmd" = start ] || die "unknown command $cmd (start or stop)"
[ "$(id -u)" -eq 0 ] || die "needs root (slurmd runs jobs as any user only as root)"
for exe in munged slurmctld slurmd sbatch sinfo; do
  command -v "$exe" >/dev/null || [ -x "/usr/sbin/$exe" ] || die "$exe not installed (apt-get install slurm-wlm munge)"
done
id munge >/dev/null 2>&1 || die "no munge user (apt-get install munge)"
[ -r /etc/munge/munge.key ] || die "no /etc/munge/munge.key"

rm -rf "$dir"
mkdir -p "$dir"/state "$dir"/spool "$dir"/munge
chmod 755 "$dir"
chown munge:munge "$dir"/munge
chmod 755 "$dir"/munge

# munge on a private socket: a machine's own munged (if any) is left alone
su -s /bin/sh munge -c "/usr/sbin/munged --socket=$dir/munge/munge.socket --pid-file=$dir/munge/munged.pid \
  --log-file=$dir/munge/munged.log --seed-file=$dir/munge/munged.seed" ||
  die "munged did not start"

host=$(hostname -s)
cpus=$(nproc)
mem=$(( $(free -m | awk '/^Mem:/ {print $2}') * 9 / 10 ))
# ports from the pid, away from Slurm's defaults (6817/6818)
base=$(( 20000 + ($$ % 10000) * 2 ))
cat > "$dir/slurm.conf" <<CONF
ClusterName=glidesimtest
SlurmctldHost=$host
SlurmctldPort=$base
SlurmdPort=$((base + 1))
AuthType=auth/munge
AuthInfo=socket=$dir/munge/munge.socket
CredType=cred/munge
SlurmUser=root
SlurmdUser=root
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/slurmctld.log
SlurmdLogFile=$dir/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
SchedulerType=sched/backfill
MpiDefault=none
ReturnToService=2
SlurmctldTimeout=30
SlurmdTimeout=30
MinJobAge=600
NodeName=$host CPUs=$cpus RealMemory=$mem State=UNKNOWN
PartitionName=test Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF=$dir/slurm.conf
/usr/sbin/slurmctld -f "$SLURM_CONF" || die "slurmctld did not start"
/usr/sbin/slurmd -f "$SLURM_CONF" || die "slurmd did not start"
for _ in $(seq 100); do
  state=$(sinfo -h -N -o %T 2>/dev/null | head -n 1 || true)
  case "$state" in idle*) echo "$SLURM_CONF"; exit 0 ;; esac
  sleep 0.2
done
die "the node did not become idle within 20 s (sinfo says '${state:-nothing}')"
