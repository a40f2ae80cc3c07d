#!/usr/bin/env bash
# The cluster scripts of assets/cluster/ on a real Slurm: a single-node Slurm cluster started here
# as root without systemd (munged, slurmctld, slurmd, all with their files in one temporary
# directory), the job arrays submitted with sbatch on tiny sweeps, and every merged result
# compared with the same sweep run in one piece. Called at the end of scripts/test.sh.
#
#   scripts/test-cluster.sh [CLOGBOX]     # default build/headless/clogbox
#
# Checks: batch_sweep.slurm as an array of 3 tasks plus batch_merge.slurm with
# --dependency=afterok equals one unsharded batch exactly (summary.csv, distribution.csv, the
# journal but its wall-clock column); the same with one task cancelled mid-run and requeued; an
# array that starts at 1 (--array=1-3); an array that is not one range is refused with a message;
# precision_sweep.sh (a --precision sweep: pilot array, merge, finish array, merge, chained by
# dependencies) equals one unsharded precision batch; reproduce_paper.slurm on a tiny preset, merged by `clogbox plot`, equals one `clogbox
# reproduce`; study.slurm on a tiny two-arm study, merged by `clogbox study --merge`, equals one
# `clogbox study`. Every daemon is stopped by its pid and the directory removed, also on failure.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
clogbox=$(realpath "${1:-$root/build/headless/clogbox}")
# Bounds: the whole test, and one wait for a job.
test_limit=${CLOGBOX_CLUSTER_TEST_LIMIT:-280}
job_limit=150

say() { echo "test-cluster: $*"; }
fail() {
  echo "test-cluster: FAILED: $*" >&2
  exit 1
}

if [ "$(id -u)" -ne 0 ]; then
  say "skipped: starting munged, slurmctld and slurmd needs root"
  exit 0
fi
for cmd in munged munge slurmctld slurmd sbatch squeue scontrol scancel sinfo; do
  command -v "$cmd" >/dev/null ||
    fail "$cmd not found (Debian: apt-get install slurmctld slurmd slurm-client munge)"
done
[ -x "$clogbox" ] || fail "$clogbox: no clogbox program (build it first: scripts/build.sh)"

# munged wants every directory above its socket searchable by all, and nothing group- or
# world-writable: a 0755 directory of our own.
work=$(mktemp -d /tmp/clogbox-cluster.XXXXXX)
chmod 755 "$work"
mkdir -p "$work/munge" "$work/state" "$work/spool" "$work/logs"
daemon_names=()
daemon_pids=()

stop_daemons() {
  # Jobs first (their steps belong to slurmd), then the daemons in reverse order of starting.
  if ((${#daemon_pids[@]} >= 3)); then
    scancel --user=root 2>/dev/null || true
    for _ in $(seq 1 20); do
      [ -z "$(squeue -h -o %i 2>/dev/null)" ] && break
      sleep 0.5
    done
  fi
  local i pid
  for ((i = ${#daemon_pids[@]} - 1; i >= 0; i--)); do
    pid=${daemon_pids[i]}
    kill -TERM "$pid" 2>/dev/null || continue
    for _ in $(seq 1 40); do
      kill -0 "$pid" 2>/dev/null || break
      sleep 0.25
    done
    if kill -0 "$pid" 2>/dev/null; then
      say "${daemon_names[i]} (pid $pid) ignored SIGTERM; killing it"
      kill -KILL "$pid" 2>/dev/null || true
    fi
    wait "$pid" 2>/dev/null || true
  done
  daemon_pids=()
}

cleanup() {
  local rc=$?
  trap - EXIT INT TERM
  if ((rc != 0)); then
    for f in "$work"/slurmctld.log "$work"/slurmd.log "$work"/logs/*; do
      [ -f "$f" ] || continue
      echo "---- last lines of ${f#"$work"/}"
      tail -n 15 "$f"
    done
  fi
  stop_daemons
  rm -rf "$work"
  exit "$rc"
}
trap cleanup EXIT
trap 'exit 130' INT
trap 'exit 143' TERM

start_daemon() {  # name, then the command: runs it in the foreground mode, in the background
  local name=$1
  shift
  "$@" >"$work/logs/$name.out" 2>&1 &
  daemon_names+=("$name")
  daemon_pids+=("$!")
}

port_is_free() { ! (echo >"/dev/tcp/127.0.0.1/$1") 2>/dev/null; }
free_port() {
  local p
  for _ in $(seq 1 50); do
    p=$((20000 + RANDOM % 30000))
    port_is_free "$p" && port_is_free "$((p + 1))" && echo "$p" && return
  done
  fail "no free TCP port pair on 127.0.0.1"
}

# ---- the cluster
say "starting munged, slurmctld, slurmd in $work"
dd if=/dev/urandom of="$work/munge/munge.key" bs=1024 count=1 status=none
chmod 600 "$work/munge/munge.key"
socket=$work/munge/munge.socket.2
start_daemon munged munged --foreground --socket="$socket" --key-file="$work/munge/munge.key" \
  --pid-file="$work/munge/munged.pid" --log-file="$work/munge/munged.log" \
  --seed-file="$work/munge/munged.seed"
for _ in $(seq 1 40); do
  [ -S "$socket" ] && break
  sleep 0.25
done
munge --socket="$socket" --no-input | unmunge --socket="$socket" >/dev/null ||
  fail "munged does not answer on $socket"

port=$(free_port)
node=$(hostname -s)
export SLURM_CONF=$work/slurm.conf
# cred_expire is also how long a requeued job waits before it may start again (default 120 s);
# the main and backfill schedulers look at pending jobs every 1-2 s instead of every 30-60 s.
cat >"$SLURM_CONF" <<EOF
ClusterName=clogbox-test
SlurmctldHost=$node
SlurmctldPort=$port
SlurmdPort=$((port + 1))
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$socket,cred_expire=5
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/slurmctld.pid
SlurmdPidFile=$work/slurmd.pid
SlurmctldLogFile=$work/slurmctld.log
SlurmdLogFile=$work/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
MpiDefault=none
SchedulerType=sched/backfill
SchedulerParameters=sched_interval=2,bf_interval=1
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
ReturnToService=2
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
JobCompType=jobcomp/none
KillWait=5
InactiveLimit=0
MinJobAge=600
NodeName=$node CPUs=$(nproc) State=UNKNOWN
PartitionName=test Nodes=$node Default=YES MaxTime=INFINITE State=UP
EOF
start_daemon slurmctld slurmctld -D -f "$SLURM_CONF"
start_daemon slurmd slurmd -D -f "$SLURM_CONF"
for i in $(seq 1 60); do
  state=$(sinfo -h -n "$node" -o %T 2>/dev/null || true)
  [ "$state" = idle ] && break
  ((i < 60)) || fail "node $node not idle after 30 s (state: '${state}')"
  sleep 0.5
done
say "cluster up: node $node ($(nproc) CPUs), slurmctld on port $port"

# ---- helpers
check_time() {
  ((SECONDS < test_limit)) || fail "over the test's limit of $test_limit s"
}

# Waits until no task of job $1 is pending or running (bounded), then checks that each task
# ended in state $2 (default COMPLETED).
wait_job() {
  local job=$1 want=${2:-COMPLETED} deadline=$((SECONDS + job_limit))
  while [ -n "$(squeue -h -j "$job" -o %i 2>/dev/null)" ]; do
    ((SECONDS < deadline)) || fail "job $job still queued or running after $job_limit s: $(squeue -j "$job")"
    check_time
    sleep 1
  done
  local states
  states=$(scontrol -o show job "$job" | grep -o 'JobState=[A-Z_]*' | sort | uniq -c)
  if grep -qv "JobState=$want\$" <<<"$states"; then
    fail "job $job: expected every task $want, got: $(tr '\n' ' ' <<<"$states")"
  fi
}

# A journal without its timing columns, real and CPU seconds (the only ones that differ between
# identical runs): the header, then the lines sorted.
journal_key() {
  awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "wall_s" || $i == "cpu_s") t[i] = 1 }
           { line = ""; for (i = 1; i <= NF; i++) if (!(i in t)) line = line (line == "" ? "" : ",") $i
             print (NR == 1 ? "0 " : "1 ") line }' "$1" | LC_ALL=C sort
}

# Merged directory $2 equals the unsharded run $1: summaries byte for byte, journals but their
# timing columns.
same_result() {
  local ref=$1 got=$2 what=$3 f
  for f in summary.csv distribution.csv; do
    cmp -s "$ref/$f" "$got/$f" || fail "$what: $f differs from the unsharded run's: $(diff "$ref/$f" "$got/$f" | head -5)"
  done
  [ "$(journal_key "$ref/runs.csv")" = "$(journal_key "$got/runs.csv")" ] ||
    fail "$what: runs.csv differs from the unsharded run's"
  say "$what: merged summary.csv, distribution.csv and journal ($(($(wc -l <"$got/runs.csv") - 1)) runs) equal the unsharded run's"
}

# sbatch with what this one small node needs: one CPU per task (the scripts ask for 8) and logs in
# the test's directory; submitted from the repository's top, as the scripts' usage lines say.
submit() {
  (cd "$root" && sbatch --parsable --cpus-per-task=1 --time=10 --output="$work/logs/%x-%A_%a.log" "$@")
}

# ---- batch_sweep.slurm + batch_merge.slurm
cat >"$work/tiny.json" <<'EOF'
{"grains": 150, "width": 10, "height": 25, "clog-timeout": 1}
EOF
export CLOGBOX=$clogbox PRESET=$work/tiny.json SHAPES=disk,square APERTURES=3,4 RUNS=8 SEED=3
say "the unsharded reference: clogbox batch --config tiny.json --shapes $SHAPES --apertures $APERTURES --runs $RUNS"
"$clogbox" batch --config "$PRESET" --shapes "$SHAPES" --apertures "$APERTURES" --runs "$RUNS" \
  --seed "$SEED" --threads 2 --quiet --out "$work/reference" >/dev/null

sweep=$root/assets/cluster/batch_sweep.slurm
merge=$root/assets/cluster/batch_merge.slurm

export OUT=$work/sweep-0
array=$(submit --array=0-2 "$sweep")
merged=$(submit --dependency=afterok:"$array" "$merge")
say "submitted array $array (--array=0-2) and merge job $merged (afterok)"
wait_job "$merged"
wait_job "$array"
same_result "$work/reference" "$OUT/merged" "--array=0-2"
check_time

# One task cancelled in the middle of its shard, then requeued: it resumes its journal.
export OUT=$work/sweep-requeue
array=$(submit --array=0-2 "$sweep")
merged=$(submit --dependency=afterok:"$array" "$merge")
task=${array}_1
journal=$OUT/shard-1/runs.csv
deadline=$((SECONDS + 60))
until [ -f "$journal" ] && (($(wc -l <"$journal") >= 2)); do
  ((SECONDS < deadline)) || fail "task $task wrote no run within 60 s"
  sleep 0.1
done
[ "$(squeue -h -j "$task" -o %T)" = RUNNING ] || fail "task $task finished before it could be cancelled"
done_before=$(($(wc -l <"$journal") - 1))
scancel "$task"
for _ in $(seq 1 40); do
  [ "$(squeue -h -j "$task" -o %T 2>/dev/null)" = "" ] && break
  sleep 0.25
done
state=$(scontrol -o show job "$task" | grep -o 'JobState=[A-Z_]*')
[ "$state" = JobState=CANCELLED ] || fail "task $task: $state after scancel"
scontrol requeue "$task"
# The cancel made the merge's afterok dependency unsatisfiable for good, and the array as a whole
# keeps that failure after the requeue: the merge now waits for the three tasks one by one.
scontrol update JobId="$merged" Dependency=afterok:"${array}_0:${array}_1:${array}_2"
say "cancelled task $task mid-run (journal: $done_before of its shard's runs; $state), requeued it, re-armed the merge's dependency"
wait_job "$merged"
wait_job "$array"
restarts=$(scontrol -o show job "$task" | grep -o 'Restarts=[0-9]*')
[ "$restarts" = Restarts=1 ] || fail "task $task: $restarts, expected one restart"
dupes=$(cut -d, -f1-4 "$journal" | sort | uniq -d | wc -l)
((dupes == 0)) || fail "task $task ran $dupes runs twice after its requeue"
same_result "$work/reference" "$OUT/merged" "cancel + requeue"
check_time

# Array ids from 1: the shards are still 0..2 of 3.
export OUT=$work/sweep-1
array=$(submit --array=1-3 "$sweep")
merged=$(submit --dependency=afterok:"$array" "$merge")
wait_job "$merged"
wait_job "$array"
[ "$(cd "$OUT" && echo shard-*)" = "shard-0 shard-1 shard-2" ] ||
  fail "--array=1-3 wrote $(cd "$OUT" && echo shard-*), expected shard-0 shard-1 shard-2"
same_result "$work/reference" "$OUT/merged" "--array=1-3"

# Ids that do not number shards (a list) are refused, each task saying why.
export OUT=$work/sweep-list
array=$(submit --array=0,2,5 "$sweep")
wait_job "$array" FAILED
grep -q "batch_sweep.slurm: --array must be one range" "$work"/logs/clogbox-"$array"_0.log ||
  fail "--array=0,2,5: no clear refusal in the task's log"
[ ! -e "$OUT" ] || fail "--array=0,2,5: a refused array wrote $OUT"
say "--array=0,2,5 refused: $(head -n 1 "$work"/logs/clogbox-"$array"_0.log)"
check_time

# ---- precision_sweep.sh: pilots array -> merge -> finish array -> merge, by dependencies
say "the unsharded reference: clogbox batch ... --runs $RUNS --precision 0.3 --min-runs 4"
"$clogbox" batch --config "$PRESET" --shapes "$SHAPES" --apertures "$APERTURES" --runs "$RUNS" \
  --seed "$SEED" --precision 0.3 --min-runs 4 --threads 2 --quiet --out "$work/reference-precision" >/dev/null
export OUT=$work/precision
jobs=$(PRECISION=0.3 MIN_RUNS=4 SHARDS=3 \
  SBATCH_ARGS="--cpus-per-task=1 --time=10 --output=$work/logs/%x-%A_%a.log" \
  "$root/assets/cluster/precision_sweep.sh")
read -r _ pilots _ merge_pilots _ finish _ merged <<<"$jobs"
say "precision_sweep.sh submitted: $jobs"
wait_job "$merged"
for job in "$pilots" "$merge_pilots" "$finish"; do wait_job "$job"; done
grep -q '"targets"' "$OUT/pilots/batch.json" || fail "precision_sweep.sh: the pilots' merge fixed no sizes"
# The first array stopped at the pilots (run indices 0-3); the second added the rest.
last_pilot_run=$(awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "run") c = i; next }
                          $c > m { m = $c } END { print m + 0 }' "$OUT/pilots/runs.csv")
((last_pilot_run == 3)) || fail "precision_sweep.sh: the pilots' merge holds run $last_pilot_run, past the pilot (0-3)"
same_result "$work/reference-precision" "$OUT/merged" "precision_sweep.sh"
(($(wc -l <"$OUT/merged/runs.csv") > $(wc -l <"$OUT/pilots/runs.csv"))) ||
  fail "precision_sweep.sh: the finish array added no run to the pilots"
check_time

# ---- reproduce_paper.slurm on a tiny preset, merged with clogbox plot
cat >"$work/tiny-preset.json" <<'EOF'
{
  "description": "test-cluster.sh: a tiny sweep in a small silo",
  "sweep": {"shapes": "disk,square", "apertures": "3,4", "runs": 4},
  "config": {"grains": 150, "width": 10, "height": 25, "clog-timeout": 1.0},
  "figures": {"figure2_aperture": 3, "montage_aperture": 3, "montage_shapes": "disk,square",
              "ns": [15, 50], "note": "test-cluster.sh: tiny preset"}
}
EOF
say "the unsharded reference: clogbox reproduce --preset tiny-preset.json"
"$clogbox" reproduce --preset "$work/tiny-preset.json" --threads 2 --quiet \
  --out "$work/reference-reproduce" >/dev/null 2>&1 || fail "the unsharded reproduce failed"
export OUT=$work/paper PRESET=$work/tiny-preset.json
array=$(submit --array=0-2 "$root/assets/cluster/reproduce_paper.slurm")
plotted=$(submit --dependency=afterok:"$array" --job-name=clogbox-plot \
  --wrap "\"$clogbox\" plot \"$OUT\"/shard-* --out \"$OUT/merged\"")
say "submitted reproduce array $array and plot job $plotted (afterok)"
wait_job "$plotted"
wait_job "$array"
same_result "$work/reference-reproduce" "$OUT/merged" "reproduce_paper.slurm"
for f in figure2.csv figure3.csv; do
  cmp -s "$work/reference-reproduce/$f" "$OUT/merged/$f" ||
    fail "reproduce_paper.slurm: merged $f differs from the unsharded reproduce's"
done
for f in figure2.png figure3.png figure1_montage.png; do
  [ -s "$OUT/merged/$f" ] || fail "reproduce_paper.slurm: the merge drew no $f"
done
say "reproduce_paper.slurm: figure2.csv and figure3.csv equal the unsharded reproduce's; figures drawn"

# ---- study.slurm on a tiny two-arm study, merged with clogbox study --merge
cat >"$work/tiny-study.json" <<'EOF'
{"runs": 4,
 "set": {"grains": 150, "width": 10, "height": 25, "clog-timeout": 1},
 "sweeps": [{"name": "mix", "shapes": "disk,square", "apertures": "3,4"}],
 "arms": [{"name": "default"}, {"name": "bouncy", "set": {"restitution-threshold": 0}}]}
EOF
say "the unsharded reference: clogbox study tiny-study.json"
"$clogbox" study "$work/tiny-study.json" --no-figure --quiet --threads 2 \
  --out "$work/reference-study" >/dev/null 2>&1 || fail "the unsharded study failed"
# RUNS empty: the study file's runs (the batch tests above exported RUNS=8).
export OUT=$work/study STUDY=$work/tiny-study.json RUNS=
array=$(submit --array=0-2 "$root/assets/cluster/study.slurm")
merged=$(submit --dependency=afterok:"$array" --job-name=clogbox-study-merge \
  --wrap "\"$clogbox\" study \"$STUDY\" --merge \"$OUT\"/shard-* --out \"$OUT/merged\"")
say "submitted study array $array and merge job $merged (afterok)"
wait_job "$merged"
wait_job "$array"
for arm in default bouncy; do
  same_result "$work/reference-study/$arm/mix" "$OUT/merged/$arm/mix" "study.slurm, arm $arm"
done
cmp -s "$work/reference-study/study.csv" "$OUT/merged/study.csv" ||
  fail "study.slurm: the merged study.csv differs from the unsharded study's"
[ -s "$OUT/merged/study.png" ] || fail "study.slurm: the merge drew no study.png"
say "study.slurm: the merged study.csv equals the unsharded study's; study.png drawn"
check_time

# ---- nothing left behind
stop_daemons
for f in "$work"/*.pid "$work"/munge/munged.pid; do
  [ -f "$f" ] || continue
  pid=$(cat "$f")
  ! kill -0 "$pid" 2>/dev/null || fail "a daemon (pid $pid, from ${f#"$work"/}) is still running"
done
say "all daemons stopped; $((SECONDS)) s in all"
echo "cluster: 7 passed, 0 failed"
