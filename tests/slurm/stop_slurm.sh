#!/usr/bin/env bash
# stop_slurm.sh DIR: stops the cluster start_slurm.sh DIR started: cancels its jobs, then ends
# slurmd, slurmctld and munged by the process ids in their pid files (only those processes), and
# removes the temporary folder of their sockets.
set -uo pipefail
dir=${1:?usage: stop_slurm.sh DIR}
export SLURM_CONF="$dir/slurm.conf"

if [ -f "$SLURM_CONF" ] && [ -f "$dir/slurmctld.pid" ]; then
  timeout 10 scancel --full --user=root >/dev/null 2>&1 || true
fi

# stop NAME PIDFILE: SIGTERM to the process in PIDFILE if it is NAME, SIGKILL after 15 s.
stop() {
  local name=$1 pidfile=$2 pid
  [ -f "$pidfile" ] || return 0
  pid=$(cat "$pidfile" 2>/dev/null)
  [ -n "$pid" ] && [ -r "/proc/$pid/comm" ] || return 0
  [ "$(cat "/proc/$pid/comm")" = "$name" ] || return 0
  kill -TERM "$pid" 2>/dev/null || return 0
  for _ in $(seq 1 150); do
    [ -d "/proc/$pid" ] || return 0
    sleep 0.1
  done
  echo "stop_slurm.sh: $name ($pid) did not end after SIGTERM; SIGKILL" >&2
  kill -KILL "$pid" 2>/dev/null || true
}

stop slurmd "$dir/slurmd.pid"
stop slurmctld "$dir/slurmctld.pid"
stop munged "$dir/munged.pid"
if [ -f "$dir/runtime_dir" ]; then
  runtime=$(cat "$dir/runtime_dir")
  case "$runtime" in /tmp/pantopt-slurm-*) rm -rf "$runtime" ;; esac
  rm -f "$dir/runtime_dir"
fi
exit 0
