#!/usr/bin/env bash
# A real one-node Slurm on this machine, for `wec ... --executor slurm` and its tests:
#   tools/slurm_local.sh start    install Debian's slurm-wlm and munge (apt-get) when missing,
#                                 write a one-node configuration (node localhost, this machine's
#                                 CPUs and memory, one partition `local`), start munged,
#                                 slurmctld and slurmd on localhost and wait until the node is idle
#   tools/slurm_local.sh stop     stop the three daemons (their pid files)
#   tools/slurm_local.sh status   sinfo of the node
# Run as root (it installs packages and writes /etc/slurm/slurm.conf). `start` is idempotent: an
# already answering controller is left alone. State and logs: /var/spool/slurm*, /var/log/slurm.
set -euo pipefail

conf_dir=/etc/slurm
state=/var/spool/slurmctld
spool=/var/spool/slurmd
logs=/var/log/slurm
run_dir=/run/slurm

die() {
  echo "slurm_local.sh: $*" >&2
  exit 1
}

install_packages() {
  if command -v sbatch >/dev/null && command -v slurmctld >/dev/null &&
    command -v slurmd >/dev/null && command -v munged >/dev/null; then
    return
  fi
  [ "$(id -u)" = 0 ] || die "installing slurm-wlm and munge needs root"
  echo "== installing slurm-wlm and munge (apt-get)"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -q
  apt-get install -y -q --no-install-recommends slurm-wlm munge
}

write_config() { # file
  local cpus mem
  cpus=$(nproc)
  # the real memory in MiB, less 5% for the system (slurmd drains a node that reports less than
  # its configured RealMemory)
  mem=$(awk '/^MemTotal:/ { printf "%d", $2 / 1024 * 0.95 }' /proc/meminfo)
  cat >"$1" <<EOF
# written by tools/slurm_local.sh: one node (this machine) for wecsph's Slurm executor
ClusterName=wecsph
SlurmctldHost=localhost
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
MpiDefault=none
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SwitchType=switch/none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU_Memory
ReturnToService=2
SlurmctldPidFile=$run_dir/slurmctld.pid
SlurmdPidFile=$run_dir/slurmd.pid
SlurmctldLogFile=$logs/slurmctld.log
SlurmdLogFile=$logs/slurmd.log
StateSaveLocation=$state
SlurmdSpoolDir=$spool
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
JobCompType=jobcomp/none
# a task at its time limit gets SIGTERM (wec run then checkpoints) and SIGKILL this much later
KillWait=30
MinJobAge=300
# a job without --mem gets its CPUs' share of the memory (not the whole node, which would run one
# job at a time)
DefMemPerCPU=$((mem / cpus))
NodeName=localhost NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=$mem State=UNKNOWN
PartitionName=local Nodes=localhost Default=YES MaxTime=INFINITE State=UP
EOF
}

running() { # pid file -> is that process alive
  [ -f "$1" ] && kill -0 "$(cat "$1")" 2>/dev/null
}

start_munge() {
  if [ ! -s /etc/munge/munge.key ]; then
    if command -v mungekey >/dev/null; then
      mungekey --create --keyfile=/etc/munge/munge.key
    else
      dd if=/dev/urandom of=/etc/munge/munge.key bs=1 count=1024 status=none
    fi
  fi
  chown munge:munge /etc/munge/munge.key 2>/dev/null || true
  chmod 0400 /etc/munge/munge.key
  mkdir -p /run/munge /var/log/munge /var/lib/munge
  chown munge:munge /run/munge /var/log/munge /var/lib/munge 2>/dev/null || true
  if ! running /run/munge/munged.pid; then
    if id munge >/dev/null 2>&1; then
      runuser -u munge -- /usr/sbin/munged
    else
      /usr/sbin/munged --force
    fi
  fi
  munge -n | unmunge >/dev/null || die "munge does not work (see /var/log/munge/munged.log)"
}

wait_for_node() {
  for _ in $(seq 1 60); do
    local st
    st=$(sinfo -h -n localhost -o %T 2>/dev/null || true)
    case "$st" in
    idle* | mixed* | allocated*)
      echo "== slurm on localhost: node $st"
      return 0
      ;;
    esac
    sleep 1
  done
  sinfo -N -l || true
  tail -n 20 "$logs/slurmd.log" "$logs/slurmctld.log" || true
  die "the node localhost did not come up"
}

start() {
  install_packages
  [ "$(id -u)" = 0 ] || die "starting the daemons needs root"
  mkdir -p "$conf_dir" "$state" "$spool" "$logs" "$run_dir"
  # slurmd 22.05 reads cgroup.conf when present; the linuxproc tracker needs none
  rm -f "$conf_dir/cgroup.conf"
  local new
  new=$(mktemp)
  write_config "$new"
  if cmp -s "$new" "$conf_dir/slurm.conf"; then
    rm -f "$new"
  else # a new or changed configuration: the daemons start again with it
    stop
    mv "$new" "$conf_dir/slurm.conf"
    chmod 0644 "$conf_dir/slurm.conf"
  fi
  start_munge
  running "$run_dir/slurmctld.pid" || slurmctld -c # -c: no jobs from an earlier start
  running "$run_dir/slurmd.pid" || slurmd -N localhost
  wait_for_node
}

stop_one() { # pid file, name
  if running "$1"; then
    local pid
    pid=$(cat "$1")
    kill "$pid"
    for _ in $(seq 1 30); do
      kill -0 "$pid" 2>/dev/null || break
      sleep 0.5
    done
    echo "== stopped $2 ($pid)"
  fi
}

stop() {
  stop_one "$run_dir/slurmd.pid" slurmd
  stop_one "$run_dir/slurmctld.pid" slurmctld
  stop_one /run/munge/munged.pid munged
}

case "${1:-}" in
start) start ;;
stop) stop ;;
status) sinfo -N -l ;;
*)
  echo "usage: tools/slurm_local.sh start|stop|status" >&2
  exit 2
  ;;
esac
