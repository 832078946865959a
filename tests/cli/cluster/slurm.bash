# A real one-node Slurm cluster for a test case (sourced after lib.sh):
# munged with a key made here, slurmctld and slurmd on this machine, state
# and logs in ./slurm, the Unix sockets in a short folder of their own (see
# SLURM_SOCKETS), ports picked at random. The case is skipped (exit 77,
# which ctest reports as skipped: SKIP_RETURN_CODE in tests/cli/CMakeLists.txt)
# with the reason when Slurm cannot start here (not installed, not root, a
# daemon that does not come up), and fails instead under CI; the cluster is
# stopped, and the short folder removed, when the case ends, however it ends.
#   start_slurm [CPUS]   starts it; exports SLURM_CONF
#   stop_slurm           stops it (the EXIT trap does too)
#   slurm_logs           the daemons' logs, for a failure's message

# skip REASON: the case cannot run here. Under CI (CI set, and not "false"
# or "0") that fails it: CI installs Slurm (make deps) and runs as root, so a
# skip there is a cluster that did not start, and a green run would hide it.
skip() {
  case "${CI:-}" in
    "" | false | 0) echo "SKIP: $*"; exit 77 ;;
    *) fail "the case would be skipped, which CI does not allow (CI=$CI): $*" ;;
  esac
}

SLURM_DIR=$PWD/slurm
# munged's socket and slurmstepd's (one a job step, in SlurmdSpoolDir) are
# Unix sockets, whose path must fit in 108 bytes (sun_path): under a clone
# with a long path ./slurm does not, and munged or the jobs fail. They live
# in a folder of /tmp of their own (mktemp: /tmp/tkm.XXXXXX, 15 bytes), made
# by start_slurm and removed when the case ends.
SLURM_SOCKETS=

# end_slurm: the EXIT trap: stops the cluster, removes the sockets' folder.
end_slurm() {
  stop_slurm
  [ -z "$SLURM_SOCKETS" ] || rm -rf "$SLURM_SOCKETS"
}

slurm_logs() {
  local f
  for f in "$SLURM_DIR"/*.log; do [ -f "$f" ] && { echo "--- $f"; tail -20 "$f"; }; done
}

# cluster_stepds: the PIDs of this cluster's slurmstepd processes (their
# environment names our SLURM_CONF), which slurmd may leave behind.
cluster_stepds() {
  local p
  for p in /proc/[0-9]*; do
    [ "$(cat "$p/comm" 2>/dev/null)" = slurmstepd ] || continue
    tr '\0' '\n' 2>/dev/null <"$p/environ" | grep -qxF "SLURM_CONF=$SLURM_CONF" && echo "${p#/proc/}"
  done
  return 0
}

# kill_tree PID: SIGKILL to PID and every process under it (stopped first,
# so that none forks meanwhile).
kill_tree() {
  local child
  kill -STOP "$1" 2>/dev/null || return 0
  for child in $(ps -o pid= --ppid "$1"); do kill_tree "$child"; done
  kill -9 "$1" 2>/dev/null || true
}

# end_process PID: waits up to 10 s for PID to end, with SIGTERM after 4 s,
# then SIGKILL.
end_process() {
  local pid=$1 i
  for i in $(seq 50); do kill -0 "$pid" 2>/dev/null || return 0; [ $i -gt 20 ] && kill "$pid" 2>/dev/null; sleep 0.2; done
  kill -9 "$pid" 2>/dev/null || true
}

# The daemons are ended by the PIDs they had once up (start_slurm keeps them
# in pids): slurmd removes its pid file when told to shut down, and one that
# was launching a job then was left running, with its job's slurmstepd; then
# any slurmstepd of this cluster, and its job's processes.
stop_slurm() {
  [ -n "${SLURM_CONF:-}" ] && [ -f "$SLURM_CONF" ] || return 0
  scancel --quiet --user=root >/dev/null 2>&1 || true
  local i pid
  for i in $(seq 50); do [ -z "$(squeue -h 2>/dev/null)" ] && break; sleep 0.2; done
  scontrol shutdown >/dev/null 2>&1 || true
  for pid in $(cat "$SLURM_DIR/pids" "$SLURM_DIR/slurmctld.pid" "$SLURM_DIR/slurmd.pid" 2>/dev/null | sort -u); do
    end_process "$pid"
  done
  for pid in $(cluster_stepds); do kill_tree "$pid"; done
  pid=$(cat "$SLURM_DIR/munged.pid" 2>/dev/null) && end_process "$pid"
  rm -f "$SLURM_CONF"
}

start_slurm() {
  local cpus=${1:-$(nproc)} b host port
  for b in munged slurmctld slurmd srun sbatch scontrol scancel sinfo squeue; do
    command -v $b >/dev/null || skip "no $b: Slurm is not installed (make deps installs slurm-wlm and munge)"
  done
  [ "$(id -u)" = 0 ] || skip "slurmd must run as root to start jobs here (run the tests as root)"
  host=$(hostname -s)
  port=$((20000 + RANDOM % 20000))
  mkdir -p "$SLURM_DIR"/{munge,state}
  chmod 700 "$SLURM_DIR" "$SLURM_DIR/munge"
  SLURM_SOCKETS=$(mktemp -d /tmp/tkm.XXXXXX)
  trap end_slurm EXIT
  mkdir "$SLURM_SOCKETS/spool"
  head -c 1024 /dev/urandom >"$SLURM_DIR/munge/munge.key"
  chmod 400 "$SLURM_DIR/munge/munge.key"
  munged --key-file="$SLURM_DIR/munge/munge.key" --socket="$SLURM_SOCKETS/munge.socket" \
    --pid-file="$SLURM_DIR/munged.pid" --log-file="$SLURM_DIR/munged.log" \
    --seed-file="$SLURM_DIR/munge/munge.seed" --force 2>"$SLURM_DIR/munged.err" ||
    skip "munged does not start: $(tr '\n' ' ' <"$SLURM_DIR/munged.err")"
  cat >"$SLURM_DIR/slurm.conf" <<CONF
ClusterName=texkit-test
SlurmctldHost=$host
AuthType=auth/munge
CryptoType=crypto/munge
AuthInfo=socket=$SLURM_SOCKETS/munge.socket
SlurmUser=root
SlurmdUser=root
SlurmctldPort=$port
SlurmdPort=$((port + 1))
StateSaveLocation=$SLURM_DIR/state
SlurmdSpoolDir=$SLURM_SOCKETS/spool
SlurmctldPidFile=$SLURM_DIR/slurmctld.pid
SlurmdPidFile=$SLURM_DIR/slurmd.pid
SlurmctldLogFile=$SLURM_DIR/slurmctld.log
SlurmdLogFile=$SLURM_DIR/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
SchedulerType=sched/builtin
# Batch jobs (a job array's tasks) launched as soon as a CPU frees, not
# up to 3 s later (batch_sched_delay's default), and scheduled on every
# event (sched_min_interval 0).
SchedulerParameters=batch_sched_delay=0,sched_min_interval=0
ReturnToService=2
MpiDefault=none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
MaxArraySize=100001
MaxJobCount=200000
MinJobAge=3600
NodeName=$host CPUs=$cpus RealMemory=4000 State=UNKNOWN
PartitionName=main Nodes=ALL Default=YES MaxTime=INFINITE State=UP
CONF
  export SLURM_CONF=$SLURM_DIR/slurm.conf
  slurmctld -f "$SLURM_CONF" 2>"$SLURM_DIR/slurmctld.err" || skip "slurmctld does not start: $(slurm_logs | tail -3 | tr '\n' ' ')"
  slurmd -f "$SLURM_CONF" 2>"$SLURM_DIR/slurmd.err" || skip "slurmd does not start: $(slurm_logs | tail -3 | tr '\n' ' ')"
  local i
  for i in $(seq 60); do
    if [ "$(sinfo -h -o %t 2>/dev/null)" = idle ]; then
      cat "$SLURM_DIR/slurmctld.pid" "$SLURM_DIR/slurmd.pid" >"$SLURM_DIR/pids"
      return 0
    fi
    sleep 0.5
  done
  skip "the one-node cluster did not come up in 30 s: $(slurm_logs | tail -5 | tr '\n' ' ')"
}
