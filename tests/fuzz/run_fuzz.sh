#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Bounded fuzzing: builds the libFuzzer targets with clang in their own build directory and
# runs each on a copy of its seed corpus, with the dictionary generated from the program's
# tables (fuzz_dict: keys, units, figures, grammar tokens). The time is a fixed total shared
# equally by the targets, so that adding a target does not lengthen CI. A crash leaves its
# input in <build>/fuzz-artifacts/<target>/; copy it into tests/fuzz/regressions/<target>/
# (or known_bugs/<target>/ until the owning code is fixed) so that every ordinary build
# replays it.
#
# usage: tests/fuzz/run_fuzz.sh [TOTAL_SECONDS] [BUILD_DIR]
#   default 300 s in all (each of the N targets gets TOTAL/N, at least 10 s), build dir
#   <repo>/build-fuzz. Exit 1 if any target failed.
set -euo pipefail

total=${1:-300}
repo=$(cd "$(dirname "$0")/../.." && pwd)
build=${2:-$repo/build-fuzz}
jobs=${FLATRIDE_JOBS:-2}

if ! command -v clang >/dev/null; then
  echo "run_fuzz.sh: clang not found (apt-get install -y clang)" >&2
  exit 1
fi

cmake -S "$repo" -B "$build" -DCMAKE_C_COMPILER=clang -DFLATRIDE_FUZZ=ON \
      -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null

# target : seed corpus (relative to the repository)
targets=(
  "fuzz_vehicle_ini:tests/fuzz/corpus/fuzz_vehicle_ini"
  "fuzz_vehicle_set:tests/fuzz/corpus/fuzz_vehicle_set"
  "fuzz_model:tests/fuzz/corpus/fuzz_model"
  "fuzz_manifest:tests/fuzz/corpus/fuzz_manifest"
  "fuzz_mustache:tests/report/corpus/mustache"
  "fuzz_sweep_axis:tests/fuzz/corpus/fuzz_sweep_axis"
  "fuzz_sweep_merge:tests/fuzz/corpus/fuzz_sweep_merge"
  "fuzz_check_list:tests/fuzz/corpus/fuzz_check_list"
  "fuzz_batch_lines:tests/fuzz/corpus/fuzz_batch_lines"
)
names=()
for t in "${targets[@]}"; do names+=("${t%%:*}"); done
cmake --build "$build" --target "${names[@]}" fuzz_dictionary -j"$jobs" >/dev/null
dict=$(find "$build" -type f -name flatride.dict | head -n 1)
seconds=$((total / ${#targets[@]}))
if [ "$seconds" -lt 10 ]; then seconds=10; fi
echo "== ${#targets[@]} targets, ${seconds}s each (${total}s in all), dictionary ${dict#$build/}"

export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:symbolize=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
status=0
for t in "${targets[@]}"; do
  name=${t%%:*}
  seeds=$repo/${t#*:}
  exe=$(find "$build" -type f -name "$name" -perm -u+x | head -n 1)
  if [ -z "$exe" ]; then
    echo "== $name: not built, skipped"
    continue
  fi
  work=$build/fuzz-corpus/$name
  artifacts=$build/fuzz-artifacts/$name
  mkdir -p "$work" "$artifacts"
  # Fuzz a working copy: the committed seed corpus stays small and reviewed.
  if [ -d "$seeds" ]; then cp -r "$seeds"/. "$work"/; fi
  echo "== $name: ${seconds}s, seeds from ${t#*:}"
  if "$exe" "$work" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=1024 -dict="$dict" \
        -max_len=65536 -print_final_stats=1 -artifact_prefix="$artifacts/" \
        >"$build/$name.log" 2>&1; then
    tail -n 12 "$build/$name.log" | grep -E "stat::number_of_executed_units|stat::peak_rss_mb|cov:" | tail -n 3
  else
    status=1
    echo "== $name: FAILED (log $build/$name.log, inputs in $artifacts):"
    grep -E "ERROR|SUMMARY|abort|Test unit written" "$build/$name.log" | head -n 10
  fi
done
exit $status
