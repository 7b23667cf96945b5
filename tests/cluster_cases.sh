#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# lp sweep under a real Slurm: scripts/sweep.sbatch as a job array on a
# one-node cluster (slurm-wlm and munge from Debian) that the test starts and
# stops itself.
#   shards    4 reduced shards and 2 multibody ones, each merged by a dependent
#             `sweep.sbatch --merge` job, byte-identical to the unsharded sweeps
#   requeue   one task's lp killed with SIGKILL mid-run, then `scontrol requeue`;
#             another sent SIGUSR1, on which sweep.sbatch requeues itself; both
#             resume, and the merge is byte-identical to the unsharded sweep
#   merge_incomplete  while one task is stopped mid-run (SIGSTOP), lp sweep
#             merge exits 2 naming its missing points; once it finishes, the
#             merge is byte-identical
# Isolation: the daemons run in namespaces of their own (unshare): a network
# namespace with only the loopback device, so nothing listens beyond it and no
# port can clash; a PID namespace, so that nothing can outlive the test even
# if it is killed (the kernel ends every process in it with its first one).
# Their configuration, key, sockets, state and logs are in a temporary
# directory. The test starts munged, slurmctld and slurmd itself and stops
# them by their pids on every exit (trap), then fails if any process is left.
# Needs root; exits 77 (skipped) when not root or without the packages
# (scripts/setup.sh cluster).
#   cluster_cases.sh LP SWEEP_SBATCH CASE
set -u
lp=$1 job_script=$2 case=$3
skip() { echo "skipped: $*"; exit 77; }
fail() { echo "FAIL: $*"; exit 1; }
# wait_until TENTHS COMMAND...: tries COMMAND every 0.1 s, up to TENTHS times,
# and once more at the end: its status then.
wait_until() {
  local tenths=$1
  shift
  for _ in $(seq "$tenths"); do
    "$@" && return 0
    sleep 0.1
  done
  "$@"
}

# --propagation unchanged: in a chroot / is no mount point, and making it
# private fails; the new /proc is made private by hand below instead.
ns=(unshare --net --uts --pid --fork --kill-child --mount --propagation unchanged)
if [ "${LP_CLUSTER_INSIDE:-}" != 1 ]; then
  [ "$(id -u)" = 0 ] || skip "needs root (its own munged, slurmctld and slurmd)"
  for tool in munged slurmctld slurmd sbatch squeue scontrol scancel sinfo ip unshare hostname; do
    command -v $tool > /dev/null || skip "$tool is not installed (scripts/setup.sh cluster)"
  done
  # As root with the packages in place, namespaces that cannot be made are a failure.
  ns_err=$("${ns[@]}" true 2>&1) || fail "cannot create network, PID and mount namespaces: $ns_err"
  LP_CLUSTER_INSIDE=1 exec "${ns[@]}" "$0" "$@"
fi

# Inside the namespaces: this shell is PID 1, with a /proc of its own (for
# Slurm's process tracking and the leftover check), and lo the only device. glibc's
# getaddrinfo (AI_ADDRCONFIG, which Slurm asks for) finds no IPv4 address
# while 127.0.0.1 is the only one, so a second loopback address is added.
if ! mount --make-private /proc || ! mount -t proc proc /proc; then
  fail "cannot mount a /proc for the PID namespace"
fi
if ! ip link set lo up || ! ip addr add 127.0.0.2/8 dev lo; then
  fail "cannot bring up the loopback device"
fi
hostname lpnode
lp=$(readlink -f "$lp")
job_script=$(readlink -f "$job_script")
dir=$(mktemp -d -t lp-cluster.XXXXXX)
chmod 755 "$dir" # munged wants its socket's directory reachable by all
export SLURM_CONF=$dir/slurm.conf
daemons=() # pids, in the order started
t_start=$(date +%s%N)
elapsed() {
  local ms=$((($(date +%s%N) - t_start) / 1000000))
  printf '%d.%d' $((ms / 1000)) $((ms % 1000 / 100))
}

show_logs() {
  for f in "$dir"/*.log; do
    [ -f "$f" ] && { echo "--- $f"; tail -n 15 "$f"; }
  done
}
stop_cluster() {
  local status=$?
  set +e
  if [ ${#daemons[@]} -ge 3 ]; then
    scancel --quiet --user=root 2> /dev/null
    for _ in $(seq 100); do
      [ -z "$(squeue -h 2> /dev/null)" ] && break
      sleep 0.1
    done
  fi
  # Stop them by pid, last started first; SIGKILL whatever TERM does not end.
  for ((k = ${#daemons[@]} - 1; k >= 0; k--)); do
    pid=${daemons[k]}
    kill -TERM "$pid" 2> /dev/null
    for _ in $(seq 100); do
      kill -0 "$pid" 2> /dev/null || break
      sleep 0.05
    done
    kill -KILL "$pid" 2> /dev/null
    wait "$pid" 2> /dev/null
  done
  # Anything else alive in this PID namespace (a job step) is a leftover.
  # Builtins only (read, no $(...)), so that the scan starts no process.
  left=""
  for p in /proc/[0-9]*; do
    pid=${p#/proc/}
    [ "$pid" = $$ ] && continue
    read -r _ _ state _ < "$p/stat" 2> /dev/null || continue
    [ "$state" = Z ] && continue
    read -r comm < "$p/comm" 2> /dev/null || continue
    left="$left $pid($comm)"
    kill -KILL "$pid" 2> /dev/null
  done
  [ $status != 0 ] && show_logs
  rm -rf "$dir"
  if [ -n "$left" ]; then
    echo "FAIL: processes left after stopping the cluster:$left"
    exit 1
  fi
  echo "cluster stopped: ${#daemons[@]} daemons ended by pid, nothing left ($(elapsed) s in all)"
  exit $status
}
trap stop_cluster EXIT

node_idle() { [ "$(sinfo -h -o %T 2> /dev/null)" = idle ]; }
start_cluster() {
  dd if=/dev/urandom of="$dir/munge.key" bs=1024 count=1 status=none
  chmod 400 "$dir/munge.key"
  munged -F --key-file="$dir/munge.key" --socket="$dir/munge.sock" --pid-file="$dir/munged.pid" \
    --log-file="$dir/munged.log" --seed-file="$dir/munged.seed" > /dev/null 2>&1 &
  daemons+=($!)
  mkdir -p "$dir/state" "$dir/spool"
  cat > "$SLURM_CONF" << EOF
ClusterName=lptest
SlurmctldHost=lpnode(127.0.0.1)
SlurmctldPort=6817
SlurmdPort=6818
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$dir/munge.sock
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
JobCompType=jobcomp/none
MpiDefault=none
SwitchType=switch/none
SchedulerType=sched/builtin
SchedulerParameters=batch_sched_delay=0
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
KillWait=2
SlurmdParameters=config_overrides
NodeName=lpnode NodeAddr=127.0.0.1 CPUs=2 State=UNKNOWN
PartitionName=main Nodes=ALL Default=YES MaxTime=INFINITE State=UP
EOF
  # slurmd starts a cgroup plugin even when nothing uses it (linuxproc and
  # task/none here), and finding a version needs /sys/fs/cgroup, which a bare
  # chroot lacks: name the version, so that nothing is looked for.
  printf 'CgroupPlugin=cgroup/v1\nCgroupMountpoint=%s/cgroup\n' "$dir" > "$dir/cgroup.conf"
  wait_until 50 test -S "$dir/munge.sock" || fail "munged did not start"
  slurmctld -D -i > /dev/null 2>&1 &
  daemons+=($!)
  slurmd -D > /dev/null 2>&1 &
  daemons+=($!)
  wait_until 300 node_idle || fail "the node did not come up"
  # Loopback only: every listening TCP socket in this namespace is on it or
  # on this namespace's wildcard, which only the loopback device serves.
  [ "$(ip -o link show | grep -cv ': lo:')" = 0 ] || fail "a device other than lo"
  echo "cluster up after $(elapsed) s: munged, slurmctld and slurmd (pids ${daemons[*]}), lo only"
}

# Waits until no job is pending, running or completing.
wait_jobs() {
  local limit=$1
  for _ in $(seq $((limit * 10))); do
    [ -z "$(squeue -h 2> /dev/null)" ] && return 0
    sleep 0.1
  done
  squeue
  fail "jobs still queued after $limit s"
}
task_state() { scontrol show job "$1" -o 2> /dev/null | grep -o 'JobState=[A-Z_]*' | head -1; }
# task_is TASK STATE: the array task TASK is in Slurm's STATE.
task_is() { [ "$(task_state "$1")" = "JobState=$2" ]; }
# The pid of the lp process writing PART (this PID namespace holds only ours).
lp_pid_of() {
  for p in /proc/[0-9]*; do
    [ "$(cat "$p/comm" 2> /dev/null)" = lp ] || continue
    tr '\0' '\n' < "$p/cmdline" 2> /dev/null | grep -qx -- "$1" && { echo "${p#/proc/}"; return; }
  done
}
# Waits until PART's journal holds more than ROWS rows, its task still running
# (up to 60 s: the limits here are for a machine loaded beyond its cores, where
# Slurm and the tasks start late; a passing run waits a second or two).
wait_rows() {
  local part=$1 rows=$2
  for _ in $(seq 3000); do
    [ -f "$part" ] && fail "$part finished before it could be interrupted"
    [ -f "$part.journal" ] && [ "$(wc -l < "$part.journal")" -gt "$rows" ] && return 0
    sleep 0.02
  done
  fail "$part.journal did not reach $rows rows"
}
# signal_task SIGNAL K: SIGNAL to the lp of array task K (writing red/partK.csv)
# once its journal holds 300 rows; pid is that lp's.
signal_task() {
  wait_rows "red/part$2.csv" 300
  pid=$(lp_pid_of "red/part$2.csv")
  [ -n "$pid" ] || fail "no lp process for task $2"
  kill -"$1" "$pid"
}
# submit_cvode_grid TASKS MUS: 100 mass ratios by MUS values of mu on CVODE
# Adams (2.8x slower than the default Dormand-Prince), so that each task runs
# for seconds, long enough to be hit mid-run: swept whole into all.csv (what
# the shards must merge to), then submitted as an array of TASKS tasks into
# red/; jid is the array's.
submit_cvode_grid() {
  local grid=(--preset corrected --set reduced.method=cvode --vary bobs.mass_ratio=3:40:100
              --vary rod.mu=0.05:0.5:"$2")
  "$lp" sweep "${grid[@]}" --threads 2 --out all.csv > /dev/null || fail "unsharded sweep"
  jid=$(submit --array=1-"$1" "$job_script" --lp "$lp" --dir red "${grid[@]}")
}
# Requeued jobs are held back by Slurm for a while: start them now.
start_now() { scontrol update JobId="$1" StartTime=now || fail "cannot release $1"; }

cd "$dir" || exit 2
start_cluster
submit() { sbatch --parsable "$@" || fail "sbatch $*"; }
case $case in
  shards)
    grid=(--preset corrected --vary bobs.mass_ratio=3:40:25 --vary rod.mu=0.05:0.5:16)
    # shellcheck disable=SC2054 # the commas are lp's value lists
    mb=(--model both --preset corrected --vary bobs.mass_ratio=5,8,12,20 --set string.length=0.3
        --set string.mass=1.8e-4 --set release.free_length=0.2 --set multibody.segments=60
        --set run.t_end=0.06)
    "$lp" sweep "${grid[@]}" --threads 2 --out all.csv > /dev/null || fail "unsharded sweep"
    "$lp" sweep "${mb[@]}" --threads 2 --out all_mb.csv > /dev/null || fail "unsharded multibody"
    j1=$(submit --array=1-4 "$job_script" --lp "$lp" --dir red "${grid[@]}")
    submit --dependency=afterok:"$j1" "$job_script" --merge --lp "$lp" --dir red > /dev/null
    j2=$(submit --array=1-2 "$job_script" --lp "$lp" --dir mb "${mb[@]}")
    submit --dependency=afterok:"$j2" "$job_script" --merge --lp "$lp" --dir mb > /dev/null
    wait_jobs 180
    cat lp-sweep-*.out
    cmp all.csv red/sweep.csv || fail "the merged reduced shards differ from the unsharded sweep"
    cmp all_mb.csv mb/sweep.csv || fail "the merged multibody shards differ from the unsharded sweep"
    [ "$(grep -c ',completed,' mb/sweep.csv)" -ge 4 ] || fail "the multibody points did not complete"
    echo "ok: 4 reduced and 2 multibody array tasks, merged by dependent jobs, byte-identical ($(elapsed) s)" ;;
  requeue)
    submit_cvode_grid 4 400 # 40,000 points
    # Task 2: its lp killed outright (a lost process), the task fails.
    signal_task KILL 2
    # Task 3: SIGUSR1 to its batch shell, which stops lp and requeues the task.
    wait_rows red/part3.csv 300
    scancel --signal=USR1 --batch "${jid}_3" || fail "scancel --signal=USR1 of task 3"
    wait_until 100 task_is "${jid}_3" PENDING || fail "task 3 did not requeue itself"
    start_now "${jid}_3"
    wait_until 300 task_is "${jid}_2" FAILED || fail "task 2: $(task_state "${jid}_2"), want FAILED"
    rows=$(($(wc -l < red/part2.csv.journal) - 1))
    wait_jobs 180
    [ -f red/part2.csv ] && fail "the killed task left a part"
    if "$lp" sweep merge --out m.csv red/part*.csv 2> err.txt; then fail "merge without task 2"; fi
    grep -q "missing: 1, 5, 9, .*all of shard 2/4" err.txt || fail "merge: $(cat err.txt)"
    scontrol requeue "${jid}_2" || fail "scontrol requeue of task 2"
    start_now "${jid}_2"
    wait_jobs 180
    cat lp-sweep-*.out
    for k in 2 3; do
      log=$(ls lp-sweep-*_$k.out)
      grep -q "shard $k/4, run 2" "$log" || fail "task $k did not run again"
      grep -Eq "\([0-9]+ run now, [1-9][0-9]* resumed\)" "$log" || fail "task $k did not resume"
      [ -f red/part$k.csv.journal ] && fail "task $k left its journal"
    done
    grep -q "SIGUSR1: stopping shard 3/4 and requeueing it" lp-sweep-*_3.out || fail "task 3 log"
    "$lp" sweep merge --out merged.csv red/part*.csv || fail "merge"
    cmp all.csv merged.csv || fail "the merge after the requeues differs from the unsharded sweep"
    echo "ok: task 2 killed after $rows rows and requeued, task 3 requeued itself on SIGUSR1; both resumed, merge byte-identical ($(elapsed) s)" ;;
  merge_incomplete)
    submit_cvode_grid 2 100 # 10,000 points
    signal_task STOP 2
    wait_until 300 test -f red/part1.csv || fail "task 1 did not finish"
    task_is "${jid}_2" RUNNING || fail "task 2 is not running"
    "$lp" sweep merge --out m.csv red/part*.csv 2> err.txt
    rc=$?
    cat err.txt
    [ $rc = 2 ] || fail "merge with task 2 incomplete: exit $rc, want 2"
    grep -q "the shards hold 5000 of 10000 points; 5000 missing: 1, 3, 5, 7, 9, 11, 13, 15, ..., 9999 (points 1 + 2 k: all of shard 2/2)" err.txt \
      || fail "the merge did not name the missing points"
    [ -e m.csv ] && fail "a refused merge left m.csv"
    kill -CONT "$pid"
    wait_jobs 180
    "$lp" sweep merge --out merged.csv red/part*.csv || fail "merge"
    cmp all.csv merged.csv || fail "the merge differs from the unsharded sweep"
    echo "ok: merge refused (exit 2, shard 2/2's points named) while task 2 was stopped mid-run; byte-identical once it finished ($(elapsed) s)" ;;
  *) fail "unknown case $case" ;;
esac
