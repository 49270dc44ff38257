#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# Shards run by GNU Parallel give exactly the unsharded result: a sweep grid (CSV and JSON,
# with gaps) merged by `flatride merge`, and a batch whose files and ordered standard output
# equal those of one unsharded run.
set -u
bin=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
if ! command -v parallel >/dev/null 2>&1; then
  echo "FAIL: GNU Parallel (Debian package 'parallel') is not installed"; exit 1
fi
work=$(mktemp -d "${TMPDIR:-/tmp}/flatride-shard.XXXXXX")
trap 'rm -rf "$work"' EXIT
cd "$work" || exit 1
# parallel keeps a cache in ~/.parallel and the renderer one in ~/.cache: both in the test's folder
export HOME="$work"
failed=0
bad() { failed=$((failed + 1)); echo "FAIL: $*"; }

sweep="body.cg_to_front=-1..5ft:25 rear.ride_rate=30,40,50kN/m --metric pitch_freq_hz,node_bounce_m -v jaguar"
for fmt in csv json; do
  # shellcheck disable=SC2086
  "$bin" sweep $sweep -o "whole.$fmt" 2>/dev/null || bad "unsharded sweep ($fmt)"
  # shellcheck disable=SC2086
  parallel --will-cite -j2 "'$bin' sweep $sweep --shard {}/7 -o part{}.$fmt 2>/dev/null" ::: 1 2 3 4 5 6 7 \
    || bad "parallel sweep shards ($fmt)"
  # the shards in a shuffled order: merge orders by point
  "$bin" merge part5.$fmt part1.$fmt part7.$fmt part3.$fmt part2.$fmt part6.$fmt part4.$fmt \
    -o "merged.$fmt" || bad "merge ($fmt)"
  cmp -s "whole.$fmt" "merged.$fmt" || bad "merged $fmt differs from the unsharded sweep"
  grep -q "greater than zero" "merged.$fmt" || bad "the gaps' notes are missing ($fmt)"
  if "$bin" merge part1.$fmt part2.$fmt -o short.$fmt 2>err.txt; then
    bad "merging 2 of 7 shards succeeded"
  else
    grep -q "shard missing" err.txt || bad "missing shards not named: $(cat err.txt)"
    [ ! -e short.$fmt ] || bad "a failed merge left a file"
  fi
done
[ "$(wc -l < whole.csv)" -eq 77 ] || bad "whole.csv has $(wc -l < whole.csv) lines, expected 2 + 75"

# batch: 6 commands, 3 shards of 2
cat > jobs.txt <<'JOBS'
# figures to files, data to stdout
data bounce-pitch -v jaguar --format json
figure gain -o f1.png --width 400 --height 300
data frequencies --set quarter.damping_ratio=0.4

data olley-criteria -v jaguar
figure elevation -o f2.png --width 400 --height 300
data step-metrics
JOBS
mkdir one sharded
(cd one && "$bin" batch ../jobs.txt > stdout.txt) || bad "unsharded batch"
(cd sharded && parallel --will-cite -j2 -k "'$bin' batch --shard {}/3 ../jobs.txt" ::: 1 2 3 > stdout.txt) \
  || bad "parallel batch shards"
for f in stdout.txt f1.png f2.png; do
  cmp -s "one/$f" "sharded/$f" || bad "batch shards: $f differs from the unsharded run"
done
[ -s one/stdout.txt ] || bad "the batch wrote nothing on stdout"
"$bin" batch --shard 2/3 jobs.txt > s2.txt || bad "batch shard 2/3"
grep -q "^mass,method,frequency" s2.txt && grep -q "^criterion,value" s2.txt && ! grep -q "pitch_freq_approx" s2.txt \
  || bad "shard 2/3 is not commands 3 and 4"
"$bin" batch --shard 4/3 jobs.txt 2>err.txt && bad "--shard 4/3 accepted"
"$bin" batch --shard 1/2 - < jobs.txt 2>err.txt && bad "--shard with stdin accepted"

[ "$failed" -eq 0 ] && echo "shard_parallel: all passed"
exit "$failed"
