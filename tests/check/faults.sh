#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Faults: a full disk, a read-only output directory and an interrupted run must leave no
# partial file and keep the previous output. Uses a small tmpfs when mounting is allowed
# (root in CI); otherwise simulates a full disk with a file-size limit (ulimit -f, SIGXFSZ
# ignored so writes fail with EFBIG) and a read-only directory with chmod (non-root only).
#
# usage: faults.sh FLATRIDE   (FLATRIDE_FAULTS_NO_MOUNT=1 forces the fallbacks)
set -u
bin=${1:?usage: faults.sh FLATRIDE}
bin=$(cd "$(dirname "$bin")" && pwd)/$(basename "$bin")
work=$(mktemp -d "${TMPDIR:-/tmp}/flatride-faults.XXXXXX")
mnt=$work/disk
mounted=0
cleanup() {
  if [ "$mounted" = 1 ]; then umount "$mnt" 2>/dev/null; fi
  chmod -R u+w "$work" 2>/dev/null
  rm -rf "$work"
}
trap cleanup EXIT
mkdir -p "$mnt"
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
ok() { echo "ok: $*"; }

# tree_sum DIR: one line per file (name + sha256), hidden temporaries included.
tree_sum() { (cd "$1" && find . -type f -print0 | sort -z | xargs -0 -r sha256sum); }
# leftovers DIR: temporaries of atomic writes that stayed behind.
leftovers() { find "$1" -name '.*.tmp*' -print 2>/dev/null; }

# expect_failure DESC DIR CMD...: CMD must fail with exit 1 and one stderr line, and DIR
# must be exactly as before (same files, same bytes, no temporaries).
expect_failure() {
  local desc=$1 dir=$2
  shift 2
  local before after rc lines
  before=$(tree_sum "$dir")
  "$@" >"$work/stdout" 2>"$work/stderr"
  rc=$?
  after=$(tree_sum "$dir")
  lines=$(wc -l <"$work/stderr")
  if [ "$rc" != 1 ]; then fail "$desc: exit $rc, expected 1 ($(head -c 300 "$work/stderr"))"; return; fi
  if [ "$lines" != 1 ]; then fail "$desc: stderr has $lines lines"; return; fi
  if [ "$before" != "$after" ]; then
    fail "$desc: the output directory changed: $(diff <(echo "$before") <(echo "$after") | head -n 6 | tr '\n' ' ')"
    return
  fi
  ok "$desc: $(head -c 160 "$work/stderr")"
}

if [ -z "${FLATRIDE_FAULTS_NO_MOUNT:-}" ] && mount -t tmpfs -o size=32m flatride-faults "$mnt" 2>/dev/null; then
  mounted=1
  echo "using a 32 MB tmpfs"
else
  echo "mount not permitted: simulating a full disk with ulimit -f"
fi
cd "$work"

# ---- previous outputs, written while there is room
"$bin" figure bench-gain -o "$mnt/fig.png" 2>"$work/stderr" || { fail "first figure: $(cat "$work/stderr")"; exit 1; }
"$bin" figure bench-gain --width 800 --height 500 -o "$mnt/small.png" 2>/dev/null
report_ok=0
if "$bin" report -o "$mnt/report" >/dev/null 2>&1; then report_ok=1; fi

# ---- full disk
if [ "$mounted" = 1 ]; then
  dd if=/dev/zero of="$mnt/filler" bs=4k 2>/dev/null
  sync
  expect_failure "figure on a full disk" "$mnt" \
    "$bin" figure bench-gain --width 1200 -o "$mnt/fig.png"
  expect_failure "new figure on a full disk" "$mnt" \
    "$bin" figure bench-gain -o "$mnt/new.png"
  if [ "$report_ok" = 1 ]; then
    expect_failure "report on a full disk" "$mnt" "$bin" report -o "$mnt/report"
  fi
  rm -f "$mnt/filler"
else
  # 16 KiB limit: far below a figure's PNG.
  expect_failure "figure over the file-size limit" "$mnt" \
    bash -c 'trap "" XFSZ; ulimit -f 16; exec "$0" figure bench-gain --width 1200 -o "$1"' "$bin" "$mnt/fig.png"
  if [ "$report_ok" = 1 ]; then
    expect_failure "report over the file-size limit" "$mnt" \
      bash -c 'trap "" XFSZ; ulimit -f 16; exec "$0" report -o "$1"' "$bin" "$mnt/report"
  fi
fi

# ---- read-only output directory
ro_ready=0
if [ "$mounted" = 1 ] && mount -o remount,ro "$mnt" 2>/dev/null; then
  ro_ready=1
elif [ "$(id -u)" != 0 ]; then
  chmod -R a-w "$mnt" && ro_ready=1
fi
if [ "$ro_ready" = 1 ]; then
  expect_failure "figure into a read-only directory" "$mnt" \
    "$bin" figure bench-gain --width 1200 -o "$mnt/fig.png"
  if [ "$report_ok" = 1 ]; then
    expect_failure "report into a read-only directory" "$mnt" "$bin" report -o "$mnt/report"
  fi
  if [ "$mounted" = 1 ]; then mount -o remount,rw "$mnt"; else chmod -R u+w "$mnt"; fi
else
  echo "skip: no way to make a read-only directory here"
fi

# ---- interrupted runs: killed at several moments, the previous output stays whole (the new
# one replaces it only complete). SIGKILL cannot be cleaned up after, so a hidden temporary
# may remain; it is reported, and must never be the visible file.
prev=$(sha256sum <"$mnt/fig.png")
for delay in 0.05 0.15 0.3 0.6; do
  "$bin" figure bench-gain --width 1200 -o "$mnt/fig.png" >/dev/null 2>&1 &
  pid=$!
  sleep "$delay"
  kill -KILL "$pid" 2>/dev/null
  wait "$pid" 2>/dev/null
  now=$(sha256sum <"$mnt/fig.png")
  if [ "$now" = "$prev" ]; then
    ok "figure killed after ${delay}s: previous file intact"
  else
    # Replaced: it must be the complete new picture, byte for byte what a full run writes.
    "$bin" figure bench-gain --width 1200 -o "$work/reference.png" 2>/dev/null
    if [ "$now" = "$(sha256sum <"$work/reference.png")" ]; then
      ok "figure killed after ${delay}s: replaced by the complete new file"
      prev=$now
    else
      fail "figure killed after ${delay}s: fig.png is neither the old nor the complete new file"
    fi
  fi
done
if [ "$report_ok" = 1 ]; then
  before=$(cd "$mnt/report" && find . -type f ! -name '.*' -print0 | sort -z | xargs -0 -r sha256sum)
  for delay in 0.1 0.4 1.0; do
    "$bin" report -o "$mnt/report" >/dev/null 2>&1 &
    pid=$!
    sleep "$delay"
    kill -KILL "$pid" 2>/dev/null
    wait "$pid" 2>/dev/null
    after=$(cd "$mnt/report" && find . -type f ! -name '.*' -print0 | sort -z | xargs -0 -r sha256sum)
    if [ "$before" = "$after" ]; then
      ok "report killed after ${delay}s: previous report intact"
    else
      fail "report killed after ${delay}s: the report directory changed"
    fi
  done
  # The next run clears the temporary directories of killed runs (flatride's marker inside),
  # but never one whose build is still running (it holds a lock on it), nor a user's
  # directory that merely has a temporary's name.
  marker='flatride report build directory (removed when the build ends)'
  mkdir -p "$mnt/report.tmp-Zz9Yy8" && printf '%s\n' "$marker" >"$mnt/report.tmp-Zz9Yy8/.flatride-build"
  mkdir -p "$mnt/report.tmp-backup" && echo precious >"$mnt/report.tmp-backup/notes.txt"
  # a run killed while writing its build marker
  mkdir -p "$mnt/report.tmp-Part01"
  printf 'flatride report bui' >"$mnt/report.tmp-Part01/.flatride-build"
  if command -v flock >/dev/null; then
    mkdir -p "$mnt/report.tmp-Busy01"
    # the lock holder is the sleeping process itself, so killing it frees the mount
    (exec 9<"$mnt/report.tmp-Busy01"; flock 9; exec sleep 30) &
    holder=$!
    sleep 0.2
  fi
  if "$bin" report -o "$mnt/report" >/dev/null 2>&1; then
    if [ "$(cat "$mnt/report.tmp-backup/notes.txt" 2>/dev/null)" = precious ]; then ok "a user's report.tmp-backup/ is left alone"
    else fail "a user's report.tmp-backup/ was removed"; fi
    rm -rf "$mnt/report.tmp-backup"
    stale=$(find "$mnt" -mindepth 1 -maxdepth 1 -name 'report.tmp-*' ! -name 'report.tmp-Busy01' | wc -l)
    if [ "$stale" = 0 ]; then ok "a later report removes killed runs' temporaries"
    else fail "a later report left $stale stale temporary directories"; fi
    if [ -n "${holder:-}" ]; then
      if [ -d "$mnt/report.tmp-Busy01" ]; then ok "a running build's temporary directory is left alone"
      else fail "a locked (running) build's temporary directory was removed"; fi
    fi
  else
    fail "report after killed runs failed"
  fi
  if [ -n "${holder:-}" ]; then kill "$holder" 2>/dev/null; wait "$holder" 2>/dev/null; rm -rf "$mnt/report.tmp-Busy01"; fi
fi
# Anything besides the outputs themselves is a temporary a killed run could not remove.
left=$(find "$mnt" -mindepth 1 -maxdepth 1 ! -name fig.png ! -name small.png ! -name report \
       -printf '%f\n' | sort | tr '\n' ' ')
if [ -n "$left" ]; then
  echo "note: left behind by killed runs (never the outputs themselves): $left"
fi

echo "faults: $fails failure(s)"
[ "$fails" = 0 ]
