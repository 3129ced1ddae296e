# A one-node Slurm cluster in a temporary folder, for the tests under
# test/slurm/: munged, slurmctld and slurmd started as root with their
# state, spool, sockets, logs and pid files under $SLURM_TEST_DIR, and
# stopped by their pids (slurm_cluster_stop, also from a trap).
# Sourced, not run. Needs: SLURM_TEST_DIR (an empty folder).

# Installs Debian's slurm-wlm and munge when a daemon is missing (root only).
slurm_cluster_install() {
  if command -v slurmctld >/dev/null && command -v slurmd >/dev/null && command -v munged >/dev/null &&
     command -v sbatch >/dev/null; then
    return 0
  fi
  if [ "$(id -u)" != 0 ]; then
    echo "slurm test: slurm-wlm or munge is missing and this is not root, so it cannot apt-get install them" >&2
    return 1
  fi
  echo "slurm test: installing slurm-wlm and munge" >&2
  DEBIAN_FRONTEND=noninteractive apt-get install -y slurm-wlm munge >"$SLURM_TEST_DIR/apt.log" 2>&1 ||
    { DEBIAN_FRONTEND=noninteractive apt-get update >>"$SLURM_TEST_DIR/apt.log" 2>&1 &&
      DEBIAN_FRONTEND=noninteractive apt-get install -y slurm-wlm munge >>"$SLURM_TEST_DIR/apt.log" 2>&1; } ||
    { echo "slurm test: apt-get install slurm-wlm munge failed:" >&2; tail -5 "$SLURM_TEST_DIR/apt.log" >&2; return 1; }
}

# A TCP port nothing listens on (from the kernel's ephemeral range).
slurm_cluster_free_port() {
  python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1",0)); print(s.getsockname()[1]); s.close()'
}

# Writes $SLURM_TEST_DIR/slurm.conf: this machine as node "localhost" with
# its cores, no cgroups, no accounting.
slurm_cluster_configure() {
  local d="$SLURM_TEST_DIR"
  mkdir -p "$d/state" "$d/spool" "$d/munge" "$d/log"
  # The node line as slurmd sees this machine (its CPUs, sockets, cores).
  local cpus
  cpus=$(nproc)
  cat >"$d/slurm.conf" <<CONF
ClusterName=spatula-test
SlurmctldHost=localhost
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
AuthInfo=socket=$d/munge/munge.socket
CredType=cred/munge
SlurmctldPort=$(slurm_cluster_free_port)
SlurmdPort=$(slurm_cluster_free_port)
StateSaveLocation=$d/state
SlurmdSpoolDir=$d/spool
SlurmctldPidFile=$d/slurmctld.pid
SlurmdPidFile=$d/slurmd.pid
SlurmctldLogFile=$d/log/slurmctld.log
SlurmdLogFile=$d/log/slurmd.log
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MpiDefault=none
ReturnToService=2
SlurmctldTimeout=30
SlurmdTimeout=30
InactiveLimit=0
KillWait=5
NodeName=localhost NodeAddr=127.0.0.1 CPUs=$cpus State=UNKNOWN
PartitionName=debug Nodes=localhost Default=YES MaxTime=INFINITE State=UP
CONF
  export SLURM_CONF="$d/slurm.conf"
}

# Starts munged, slurmctld and slurmd; waits until the node takes jobs.
# Returns 1 with the reason on stderr when one cannot start.
slurm_cluster_start() {
  local d="$SLURM_TEST_DIR"
  # munged refuses to run as root without --force; its key is the package's.
  munged --force --socket="$d/munge/munge.socket" --pid-file="$d/munge/munged.pid" \
    --log-file="$d/log/munged.log" --seed-file="$d/munge/munged.seed" ||
    { echo "slurm test: munged did not start:" >&2; tail -5 "$d/log/munged.log" >&2; return 1; }
  slurmctld -f "$SLURM_CONF" ||
    { echo "slurm test: slurmctld did not start:" >&2; tail -5 "$d/log/slurmctld.log" >&2; return 1; }
  slurmd -f "$SLURM_CONF" ||
    { echo "slurm test: slurmd did not start:" >&2; tail -5 "$d/log/slurmd.log" >&2; return 1; }
  local i state
  for i in $(seq 1 60); do
    state=$(sinfo -h -n localhost -o '%T' 2>/dev/null || true)
    case "$state" in
      idle*|mixed*|allocated*) return 0 ;;
    esac
    sleep 1
  done
  echo "slurm test: the node is not ready after 60 s (state '$state'):" >&2
  tail -5 "$d/log/slurmctld.log" "$d/log/slurmd.log" >&2
  return 1
}

# Stops the daemons this script started, each by its pid file.
slurm_cluster_stop() {
  local d="$SLURM_TEST_DIR" f pid
  for f in "$d/slurmd.pid" "$d/slurmctld.pid" "$d/munge/munged.pid"; do
    [ -s "$f" ] || continue
    pid=$(cat "$f")
    kill "$pid" 2>/dev/null || continue
    for _ in $(seq 1 50); do
      kill -0 "$pid" 2>/dev/null || break
      sleep 0.1
    done
    kill -9 "$pid" 2>/dev/null || true
  done
}
