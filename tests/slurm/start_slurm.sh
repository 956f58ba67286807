#!/usr/bin/env bash
# start_slurm.sh DIR: starts a one-node Slurm cluster on localhost for the `slurm` tests (the CTest
# fixture `slurm`): munged with a key of its own, slurmctld and slurmd; config, state, logs and pid
# files under DIR, which is made anew, and the sockets (munge's, slurmd's spool) in a short
# temporary folder (/tmp/pantopt-slurm-XXXXXX, named in DIR/runtime_dir: socket paths are limited
# to 107 bytes). No systemd and no accounting; free TCP ports are picked, so that it does not meet
# another cluster on this machine. Writes DIR/slurm.conf (the tests get SLURM_CONF=DIR/slurm.conf)
# and waits until the node is idle. Any failure is loud: the logs are printed and the exit status
# is non-zero (stop_slurm.sh DIR ends what was started).
set -euo pipefail
dir=${1:?usage: start_slurm.sh DIR}
here=$(cd "$(dirname "$0")" && pwd)

fail() {
  echo "start_slurm.sh: $*" >&2
  for log in "$dir"/log/*.log; do
    [ -f "$log" ] && { echo "--- $log" >&2; tail -n 30 "$log" >&2; }
  done
  "$here/stop_slurm.sh" "$dir" >&2 || true
  exit 1
}

for program in munged slurmctld slurmd sbatch squeue scontrol scancel sinfo; do
  command -v "$program" >/dev/null ||
    { echo "start_slurm.sh: $program is not installed (scripts/setup.sh installs slurmctld" \
        "slurmd slurm-client munge)" >&2; exit 1; }
done
[ "$(id -u)" = 0 ] ||
  { echo "start_slurm.sh: must run as root (the daemons run as root)" >&2; exit 1; }

[ -d "$dir" ] && "$here/stop_slurm.sh" "$dir" || true
rm -rf "$dir"
mkdir -p "$dir/state" "$dir/log"
runtime=$(mktemp -d /tmp/pantopt-slurm-XXXXXX)
echo "$runtime" > "$dir/runtime_dir"
mkdir -p "$runtime/munge" "$runtime/spool"
chmod 0755 "$runtime" "$runtime/munge"  # munged wants its socket's folder 0755
dd if=/dev/urandom of="$runtime/munge/munge.key" bs=1024 count=1 status=none
chmod 0400 "$runtime/munge/munge.key"

munged --force --key-file="$runtime/munge/munge.key" --socket="$runtime/munge/munge.socket" \
  --pid-file="$dir/munged.pid" --log-file="$dir/log/munged.log" \
  --seed-file="$runtime/munge/munged.seed" || fail "munged did not start"

read -r ctld_port slurmd_port < <(python3 - <<'PY'
import socket
ports = []
sockets = []
for _ in range(2):
    s = socket.socket()
    s.bind(("127.0.0.1", 0))
    sockets.append(s)
    ports.append(s.getsockname()[1])
print(*ports)
PY
)
host=$(hostname -s)
node=$(slurmd -C | head -n 1 | sed -e 's/ *$//')
case "$node" in NodeName=*) ;; *) fail "slurmd -C printed no node line: $node" ;; esac

cat > "$dir/slurm.conf" <<CONF
# Written by tests/slurm/start_slurm.sh for pantopt's slurm tests.
ClusterName=pantopt-test
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$runtime/munge/munge.socket
CredType=cred/munge
StateSaveLocation=$dir/state
SlurmdSpoolDir=$runtime/spool
SlurmctldPidFile=$dir/slurmctld.pid
SlurmdPidFile=$dir/slurmd.pid
SlurmctldLogFile=$dir/log/slurmctld.log
SlurmdLogFile=$dir/log/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
MailProg=/bin/true
SchedulerParameters=batch_sched_delay=0,sched_min_interval=0
ReturnToService=2
MinJobAge=600
KillWait=5
$node NodeAddr=127.0.0.1 State=UNKNOWN
PartitionName=debug Nodes=ALL Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$dir/slurm.conf"

slurmctld -c || fail "slurmctld did not start"
slurmd || fail "slurmd did not start"

for _ in $(seq 1 100); do
  state=$(sinfo -h -o %T 2>/dev/null || true)
  [ "$state" = idle ] && { echo "start_slurm.sh: node idle, SLURM_CONF=$SLURM_CONF"; exit 0; }
  sleep 0.2
done
fail "the node is not idle after 20 s (sinfo says '${state:-nothing}')"
