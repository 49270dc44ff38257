#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# A short valgrind memcheck run of the flatride binary: a few commands that cover the data
# paths (vehicle files, --set, figures, data export, the check). Fails on any memory error,
# and on any leak ("definitely" or "indirectly" lost) of a block that project code allocated
# (the allocator's caller is in the flatride binary); blocks that system libraries allocate
# for themselves (Mesa's context state, reached through fr_renderer_create) are not counted.
#
# usage: tests/check/valgrind_short.sh FLATRIDE [SOURCE_DIR]
set -u
bin=${1:?usage: valgrind_short.sh FLATRIDE [SOURCE_DIR]}
src=${2:-$(cd "$(dirname "$0")/../.." && pwd)}
bin=$(cd "$(dirname "$bin")" && pwd)/$(basename "$bin")
if ! command -v valgrind >/dev/null; then
  echo "valgrind_short.sh: valgrind not found (apt-get install -y valgrind)" >&2
  exit 1
fi
work=$(mktemp -d "${TMPDIR:-/tmp}/flatride-vg.XXXXXX")
trap 'rm -rf "$work"' EXIT
cd "$work"
# One llvmpipe thread keeps valgrind's serialised threads from slowing the run further.
export LP_NUM_THREADS=${LP_NUM_THREADS:-1}

runs=(
  "list"
  "vehicle show jaguar"
  "vehicle keys"
  "data bench-gain --format json -o $work/d.json"
  "data bench-gain -v $src/tests/bad/cli/fixtures/good.ini --set quarter.damping_ratio=0.25 -o $work/d.csv"
  "data bench-gain -v $src/tests/bad/cli/fixtures/wrong_unit.ini -o $work/bad.csv"
  "figure bench-gain --width 400 --height 250 -o $work/f.png"
  "figure bench-gain --width 400 --height 250 -o $work/f.svg"
  "figure demo --width 400 --height 250 -o $work/f.pdf"
  "figure no-such-figure"
)
status=0
i=0
for r in "${runs[@]}"; do
  i=$((i + 1))
  log=$work/vg.$i.log
  # shellcheck disable=SC2086
  valgrind --tool=memcheck --leak-check=full --show-leak-kinds=definite,indirect \
    --errors-for-leak-kinds=none --error-exitcode=99 --num-callers=30 \
    --suppressions="$src/tests/check/valgrind.supp" \
    --log-file="$log" "$bin" $r >/dev/null 2>&1
  rc=$?
  errors=$(grep -E "ERROR SUMMARY: [0-9]+" "$log" | sed -E 's/.*ERROR SUMMARY: ([0-9]+).*/\1/' | tail -n 1)
  # Leak records whose allocation was made by project code: the first frame after the
  # allocator (malloc, calloc, realloc, strdup...) is in the flatride binary. A block that a
  # system library allocated for itself (Mesa's context state) is that library's.
  project_leaks=$(awk -v bin="$bin" '
    /are (definitely|indirectly) lost/ { inrec = 1; rec = $0; site = 0; proj = 0; next }
    inrec && /^==[0-9]+==    (at|by) / {
      rec = rec "\n" $0
      if (!site && $0 !~ /vgpreload_memcheck|: (malloc|calloc|realloc|strdup|strndup|memalign|posix_memalign) /) {
        site = 1
        # In the binary: "(in /path/flatride)" without debug info, "(file.c:N)" with it.
        if (index($0, "(in " bin ")") || $0 ~ /\([A-Za-z0-9_]+\.c:[0-9]+\)$/) proj = 1
      }
      next
    }
    inrec { if (proj) print rec; inrec = 0 }
    END { if (inrec && proj) print rec }' "$log")
  lost=$(grep -E "definitely lost:" "$log" | tail -n 1 | sed 's/^==[0-9]*== *//')
  if [ "${errors:-1}" != 0 ] || [ -n "$project_leaks" ] || [ "$rc" = 99 ]; then
    status=1
    echo "FAIL flatride $r: $errors memory errors; $lost"
    grep -E "Invalid|uninitialised|Mismatched" -A 8 "$log" | head -n 40
    [ -n "$project_leaks" ] && echo "$project_leaks" | head -n 60
  else
    echo "ok   flatride $r (exit $rc; ${lost:-no leaks})"
  fi
done
exit $status
