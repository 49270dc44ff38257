#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# The README's Slurm example, as written (a small grid and array put in), on a one-node cluster
# this test starts: munged, slurmctld and slurmd in the foreground, configured, keyed, logged and
# spooled in the test's folder (SLURM_CONF), stopped by their PIDs on exit. submit.sh must give
# the unsharded bytes with the task logs in logs/, and a failed task must cancel the merge.
# Exit 77 (skipped) without root or the Debian packages slurm-wlm and munge.
set -u
bin=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
readme=$2
here=$(cd "$(dirname "$0")" && pwd)
. "$here/engines.sh"
skip() { echo "SKIP: $*"; exit 77; }
[ "$(id -u)" -eq 0 ] || skip "needs root (slurmd starts the jobs)"
for tool in munged mungekey slurmctld slurmd sbatch squeue scontrol scancel sinfo python3; do
  command -v "$tool" >/dev/null 2>&1 || skip "$tool is missing (Debian packages slurm-wlm, munge)"
done

# the test's cluster only: no variable of a real cluster (or of a job this test runs in) applies
for var in $(env | sed -n 's/^\(\(SLURM\|SBATCH\|SQUEUE\|SALLOC\|SRUN\|SCANCEL\|SINFO\)_[A-Za-z0-9_]*\)=.*/\1/p'); do
  unset "$var"
done
work=$(mktemp -d "${TMPDIR:-/tmp}/flatride-slurm.XXXXXX")
pids=
stop() {
  # jobs first (slurmd's step daemons outlive slurmd), then the daemons
  jobs=$( [ "${SLURM_CONF-}" = "$work/slurm.conf" ] && squeue -h -o %A 2>/dev/null)
  if [ -n "$jobs" ]; then
    # shellcheck disable=SC2086 # one word per job id
    scancel --quiet --full $jobs 2>/dev/null
    n=0; while [ -n "$(squeue -h 2>/dev/null)" ] && [ "$n" -lt 50 ]; do n=$((n + 1)); sleep 0.2; done
  fi
  for pid in $pids; do kill "$pid" 2>/dev/null; done
  for pid in $pids; do wait "$pid" 2>/dev/null; done
  rm -rf "$work"
}
trap stop EXIT
trap 'exit 1' HUP INT TERM
failed=0
bad() { failed=$((failed + 1)); echo "FAIL: $*"; }
show_logs() { for f in "$work"/daemon/*.log; do sed "s|^|$(basename "$f"): |" "$f" | tail -n 20; done; }
fatal() { echo "FAIL: $*"; show_logs; exit 1; }

# the README's two scripts, the grid and the array made small
readme_grid='front.ride_rate=10..60kN/m:400 quarter.damping_ratio=0.1..0.6:400'
small_grid='front.ride_rate=10..60kN/m:5 quarter.damping_ratio=0.1..0.6:3'
mkdir "$work/study" "$work/broken" "$work/daemon" "$work/state" "$work/spool"
sh "$here/readme_block.sh" "$readme" slurm-study > "$work/readme-study.sh" || exit 1
sh "$here/readme_block.sh" "$readme" slurm-submit > "$work/study/submit.sh" || exit 1
grep -qF "$readme_grid" "$work/readme-study.sh" || fatal "the README's study.sh no longer sweeps $readme_grid"
grep -q '^#SBATCH --array=1-16$' "$work/readme-study.sh" || fatal "the README's study.sh no longer has --array=1-16"
sed -e "s|$readme_grid|$small_grid|" -e 's|^#SBATCH --array=1-16$|#SBATCH --array=1-3|' \
  "$work/readme-study.sh" > "$work/study/study.sh"
metric=$(sed -n 's/.*--metric \([^ ]*\).*/\1/p' "$work/study/study.sh")
[ -n "$metric" ] || fatal "no --metric in the README's study.sh"
cp "$work/study/study.sh" "$work/study/submit.sh" "$work/broken/"

cd "$work" || exit 1
# the tasks inherit HOME: caches (~/.cache) of theirs and the test's own stay in the folder
mkdir home
export HOME="$work/home"
# munged wants its key private and every folder above its socket searchable by all
chmod 755 "$work"
mkdir -m 700 munge
mkdir -m 755 munge-socket
mungekey --create --keyfile="$work/munge/munge.key" || fatal "mungekey"
munged -F --socket="$work/munge-socket/munge.socket" --key-file="$work/munge/munge.key" \
  --pid-file="$work/munge/munged.pid" --seed-file="$work/munge/munged.seed" --log-file="$work/daemon/munged-file.log" \
  > daemon/munged.log 2>&1 &
pids="$!"
# slurmd refuses a node that claims more memory than it has
ports=$(free_ports 2)
memory_mb=$(awk '/^MemTotal:/ { print int($2 / 1024) - 512 }' /proc/meminfo)
cat > slurm.conf <<EOF
ClusterName=flatride-test
SlurmctldHost=localhost(127.0.0.1)
SlurmctldPort=$(echo "$ports" | sed -n 1p)
SlurmdPort=$(echo "$ports" | sed -n 2p)
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
CredType=cred/munge
AuthInfo=socket=$work/munge-socket/munge.socket
StateSaveLocation=$work/state
SlurmdSpoolDir=$work/spool
SlurmctldPidFile=$work/daemon/slurmctld.pid
SlurmdPidFile=$work/daemon/slurmd.pid
SlurmctldLogFile=$work/daemon/slurmctld.log
SlurmdLogFile=$work/daemon/slurmd.log
MailProg=/bin/true
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SelectType=select/cons_tres
SelectTypeParameters=CR_Core_Memory
MpiDefault=none
ReturnToService=2
AccountingStorageType=accounting_storage/none
JobAcctGatherType=jobacct_gather/none
JobCompType=jobcomp/none
NodeName=localhost NodeAddr=127.0.0.1 CPUs=$(nproc) RealMemory=$memory_mb State=UNKNOWN
PartitionName=test Nodes=localhost Default=YES MaxTime=INFINITE State=UP
EOF
export SLURM_CONF="$work/slurm.conf"
tries=0
until [ -S munge-socket/munge.socket ]; do
  tries=$((tries + 1)); [ "$tries" -lt 50 ] || fatal "munged did not start"; sleep 0.1
done
slurmctld -D -i > daemon/slurmctld.out 2>&1 &
pids="$pids $!"
slurmd -D -N localhost > daemon/slurmd.out 2>&1 &
pids="$pids $!"
tries=0
until sinfo -h -o %t 2>/dev/null | grep -q '^idle'; do
  tries=$((tries + 1)); [ "$tries" -lt 100 ] || fatal "the node did not come up: $(sinfo 2>&1)"; sleep 0.2
done

# job_state JOBID: the states of the job (of its tasks, for an array), e.g. "COMPLETED "
job_state() { scontrol -o show job "$1" 2>/dev/null | sed -n 's/.*JobState=\([A-Z_]*\).*/\1/p' | sort -u | tr '\n' ' '; }
wait_empty() {
  tries=0
  while [ -n "$(squeue -h 2>/dev/null)" ]; do
    tries=$((tries + 1)); [ "$tries" -lt 600 ] || { squeue; fatal "jobs still queued after 120 s"; }; sleep 0.2
  done
}
# submit DIR NAME: the README's submit.sh in DIR, with flatride off PATH and in FLATRIDE
submit() {
  (cd "$1" && PATH=$plain_path FLATRIDE="$bin" sh submit.sh "$2") > "$1/submit.out" 2>&1 || { cat "$1/submit.out"; return 1; }
  shards_job=$(sed -n 's/.*shards in job \([0-9]*\),.*/\1/p' "$1/submit.out")
  merge_job=$(sed -n 's/.*merge in job \([0-9]*\)$/\1/p' "$1/submit.out")
  if [ -z "$shards_job" ] || [ -z "$merge_job" ]; then cat "$1/submit.out"; return 1; fi
}
plain_path=$(path_without_flatride)

"$bin" vehicle show jaguar > study/car.ini || fatal "vehicle show jaguar"
# shellcheck disable=SC2086 # the grid is two words
(cd study && "$bin" sweep $small_grid --metric "$metric" -v car.ini -o whole.csv) || fatal "unsharded sweep"
submit study quarter-map || fatal "submit.sh failed"
wait_empty
out=study/quarter-map
[ "$(job_state "$merge_job")" = "COMPLETED " ] || bad "the merge job ended $(job_state "$merge_job")"
[ "$(job_state "$shards_job")" = "COMPLETED " ] || bad "the array's tasks ended $(job_state "$shards_job")"
cmp -s study/whole.csv "$out/study.csv" || bad "the merged study differs from the unsharded sweep"
[ "$(find "$out/logs" -name "${shards_job}_*.out" | wc -l)" -eq 3 ] || bad "expected 3 task logs in logs/: $(ls "$out/logs")"
[ -z "$(find "$out" -name 'slurm-*.out')" ] || bad "slurm-*.out left beside the parts"
[ "$(find "$out" -name 'part*.csv' | wc -l)" -eq 3 ] || bad "expected 3 parts"
(cd study && PATH=$plain_path FLATRIDE="$bin" sh submit.sh quarter-map) > /dev/null 2>&1 && bad "submit.sh reused an existing study folder"
[ -z "$(squeue -h)" ] || bad "a second submit.sh into the same folder submitted jobs"

# a vehicle file that every task refuses: the merge must be cancelled, not left pending
printf '[body]\nno_such_key = 1\n' > broken/car.ini
submit broken quarter-map || fatal "submit.sh failed (broken vehicle)"
wait_empty
state=$(job_state "$merge_job")
[ "$state" = "CANCELLED " ] || bad "the merge after failed tasks ended $state, expected CANCELLED"
scontrol -o show job "$merge_job" | grep -q 'Reason=DependencyNeverSatisfied' || bad "the cancelled merge does not say DependencyNeverSatisfied"
[ ! -e broken/quarter-map/study.csv ] || bad "a study.csv was written from failed tasks"
grep -q 'no_such_key' broken/quarter-map/logs/"${shards_job}"_1.out || bad "the failed task's log does not say why"
# the README's other way: sbatch --wait returns non-zero when a task failed
if (cd broken/quarter-map && PATH=$plain_path FLATRIDE="$bin" sbatch --wait --quiet --export=ALL study.sh) >/dev/null 2>&1; then
  bad "sbatch --wait returned 0 although the tasks failed"
fi

[ "$failed" -eq 0 ] && echo "shard_slurm: all passed"
exit "$failed"
