# tests/slurm_cluster.sh, sourced: a real single-node Slurm (Debian's slurm-wlm, munge)
# started from nothing in a temporary folder, as the test's own cluster: munged with its own
# key and socket, slurmctld and slurmd with a slurm.conf written there, on free ports, no
# accounting database, one partition with this machine's CPUs. Needs root (slurmd runs the
# jobs as their user). Exports SLURM_CONF, so sbatch, squeue, scancel and scontrol talk to
# it; slurm_stop kills the daemons by their process ids.
#
#   slurm_start DIR      returns 77 (skip) where Slurm cannot be started, naming why
#   slurm_stop

slurm_start() {
  local dir=$1
  for b in munged mungekey slurmctld slurmd sbatch squeue sinfo scancel scontrol; do
    command -v "$b" > /dev/null || { echo "SKIP: $b is not installed (apt-get install slurm-wlm munge)"; return 77; }
  done
  [ "$(id -u)" = 0 ] || { echo "SKIP: starting slurmd needs root"; return 77; }
  mkdir -p "$dir"/{munge,state,spool,log}
  chmod 700 "$dir/munge"
  mungekey --create --keyfile="$dir/munge/munge.key" 2> /dev/null ||
    { dd if=/dev/urandom of="$dir/munge/munge.key" bs=1024 count=1 2> /dev/null && chmod 400 "$dir/munge/munge.key"; }
  munged --force --socket="$dir/munge/munge.socket" --key-file="$dir/munge/munge.key" \
    --pid-file="$dir/munge/munged.pid" --log-file="$dir/munge/munged.log" --seed-file="$dir/munge/munged.seed" ||
    { echo "SKIP: munged did not start"; cat "$dir/munge/munged.log" 2> /dev/null; return 77; }
  local host cpus mem port
  host=$(hostname -s)
  cpus=$(nproc)
  mem=$(awk '/MemTotal/ {print int($2 / 1024 * 0.9)}' /proc/meminfo)
  port=$((20000 + RANDOM % 20000))
  cat > "$dir/slurm.conf" << EOF
ClusterName=granudrag-test
SlurmctldHost=$host(127.0.0.1)
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=root
SlurmdUser=root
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
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/backfill
MpiDefault=none
ReturnToService=2
KillWait=30
MinJobAge=600
NodeName=$host NodeAddr=127.0.0.1 CPUs=$cpus RealMemory=$mem State=UNKNOWN
PartitionName=test Nodes=ALL Default=YES MaxTime=INFINITE State=UP
EOF
  export SLURM_CONF=$dir/slurm.conf
  slurmctld -i -f "$SLURM_CONF" || { echo "SKIP: slurmctld did not start"; tail "$dir/log/slurmctld.log"; return 77; }
  slurmd -f "$SLURM_CONF" || { echo "SKIP: slurmd did not start"; tail "$dir/log/slurmd.log"; return 77; }
  SLURM_DIR=$dir
  for _ in $(seq 1 60); do
    sinfo -h -o %T 2> /dev/null | grep -q idle && { echo "slurm: $(sinfo -V), node $host, $cpus CPUs"; return 0; }
    sleep 1
  done
  echo "SKIP: the node did not become idle in 60 s"
  sinfo 2>&1 | tail -3
  tail -5 "$dir/log/slurmctld.log" "$dir/log/slurmd.log"
  return 77
}

slurm_stop() {
  [ -n "${SLURM_DIR:-}" ] || return 0
  for f in "$SLURM_DIR/slurmd.pid" "$SLURM_DIR/slurmctld.pid" "$SLURM_DIR/munge/munged.pid"; do
    [ -f "$f" ] && kill "$(cat "$f")" 2> /dev/null
  done
  sleep 1
  return 0
}
