#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The whole test suite under AddressSanitizer + UndefinedBehaviorSanitizer (the "asan"
# preset of CMakePresets.json: FLATRIDE_SANITIZE=ON, warnings as errors, every finding
# fatal, leaks checked with tests/check/lsan.supp for Mesa/LLVM's own allocations).
#
# usage: tests/check/run_sanitized.sh [CTEST_ARGS...]   e.g. -L check, -E load
set -euo pipefail
repo=$(cd "$(dirname "$0")/../.." && pwd)
cd "$repo"
cmake --preset asan >/dev/null
cmake --build --preset asan
# The preset runs the load test with 200 figures: the memory bound is not judged under ASan.
ctest --preset asan "$@"
