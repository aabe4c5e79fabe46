#!/usr/bin/env bash
# A throw-away one-node Slurm cluster on this machine, for the Slurm test and for trying
# packaging/slurm/ without a cluster (docs/campaign.md, "Running on a cluster").
#
#   one-node-slurm.sh start DIR   # munged, slurmctld and slurmd, everything under DIR
#   source DIR/env                # SLURM_CONF for sbatch, squeue, sinfo, scontrol
#   one-node-slurm.sh stop DIR    # stops the daemons that `start DIR` started
#
# Everything (munge key and socket, slurm.conf, state, spool, logs, pid files, ports) is
# DIR's own, so it does not clash with a system munge or Slurm. It needs root (slurmd
# switches to the job's user) and works without systemd (a CI container's case): no cgroup
# plugin is used.
set -euo pipefail

usage() {
  echo "usage: $0 start|stop DIR" >&2
  exit 2
}

[ $# -eq 2 ] || usage
action=$1
mkdir -p "$2"
dir=$(cd "$2" && pwd)

# Two free TCP ports, so that a system Slurm (6817/6818) or another test run is no clash.
free_ports() {
  python3 -c 'import socket
socks = [socket.socket() for _ in range(2)]
for s in socks: s.bind(("127.0.0.1", 0))
print(*[s.getsockname()[1] for s in socks])'
}

start_munge() {
  mkdir -p "$dir/munge/key"
  chmod 700 "$dir/munge/key"
  if [ ! -s "$dir/munge/key/munge.key" ]; then
    mungekey --create --keyfile="$dir/munge/key/munge.key"
  fi
  # --force: the key and socket live under /tmp or a build folder, not in munge's own
  # root-owned directories, which munged would otherwise refuse.
  munged --force --socket="$dir/munge/munge.socket" --key-file="$dir/munge/key/munge.key" \
    --pid-file="$dir/munge/munged.pid" --log-file="$dir/munge/munged.log" \
    --seed-file="$dir/munge/munged.seed"
}

write_conf() {
  local host ports mem_MB
  host=$(hostname -s)
  read -r -a ports <<<"$(free_ports)"
  # Slurm refuses a node that reports less memory than configured: leave it some slack.
  mem_MB=$(awk '/^MemTotal:/ {print int($2 / 1024 * 0.9)}' /proc/meminfo)
  mkdir -p "$dir/state" "$dir/spool" "$dir/log"
  cat >"$dir/slurm.conf" <<EOF
ClusterName=auvmag
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=${ports[0]}
SlurmdPort=${ports[1]}
SlurmUser=$(id -un)
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$dir/munge/munge.socket
StateSaveLocation=$dir/state
SlurmdSpoolDir=$dir/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
MailProg=/bin/true
ReturnToService=2
NodeName=$host NodeAddr=127.0.0.1 CPUs=$(nproc) RealMemory=$mem_MB State=UNKNOWN
PartitionName=auvmag Nodes=$host Default=YES MaxTime=INFINITE State=UP
EOF
  # slurmd 22.05 loads a cgroup plugin even when no plugin above uses it, and autodetect
  # fails on a cgroup-v2 host without systemd (cgroup/v2 wants its D-Bus; "hybrid mode is not
  # supported" on a mixed one). cgroup/v1 only touches cgroupfs when a cgroup plugin asks it
  # to: slurmd starts and runs jobs even under a read-only cgroup2 mount.
  echo "CgroupPlugin=cgroup/v1" >"$dir/cgroup.conf"
  echo "export SLURM_CONF=$dir/slurm.conf" >"$dir/env"
}

wait_idle() {
  local state
  for _ in $(seq 60); do
    state=$(SLURM_CONF="$dir/slurm.conf" sinfo -h -o %t 2>/dev/null || true)
    if [ "$state" = idle ]; then return 0; fi
    sleep 1
  done
  echo "one-node-slurm: the node is not idle after 60 s (state '$state'):" >&2
  tail -n 20 "$dir/log/slurmctld.log" "$dir/log/slurmd.log" >&2 || true
  return 1
}

start() {
  start_munge
  write_conf
  slurmctld -f "$dir/slurm.conf"
  slurmd -f "$dir/slurm.conf"
  wait_idle
}

# Only the daemons whose pid files DIR holds, and only while they run.
stop_pidfile() {
  local pid
  [ -s "$1" ] || return 0
  pid=$(cat "$1")
  kill "$pid" 2>/dev/null || return 0
  for _ in $(seq 20); do
    kill -0 "$pid" 2>/dev/null || return 0
    sleep 0.5
  done
  kill -9 "$pid" 2>/dev/null || true
}

stop() {
  # Jobs still running (a test that timed out) would outlive slurmd in their slurmstepd.
  if [ -s "$dir/slurmctld.pid" ] && kill -0 "$(cat "$dir/slurmctld.pid")" 2>/dev/null; then
    SLURM_CONF="$dir/slurm.conf" scancel --user="$(id -un)" 2>/dev/null || true
    sleep 1
  fi
  stop_pidfile "$dir/slurmd.pid"
  stop_pidfile "$dir/slurmctld.pid"
  stop_pidfile "$dir/munge/munged.pid"
}

case $action in
start) start ;;
stop) stop ;;
*) usage ;;
esac
