#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Runs the bad-input catalogue (cases.tsv) against a flatride binary. For every case:
# the exit code is the expected one, stderr is exactly ONE line "flatride: ..." containing the
# expected text, stdout is empty, and nothing was written in the output directory or in the
# working directory. Prints one line per failing case and a summary; exits 1 if any failed.
#
# usage: run_cases.sh FLATRIDE [CASES_DIR] [NAME_FILTER]   (VERBOSE=1 prints every stderr)
set -u

bin=${1:?usage: run_cases.sh FLATRIDE [CASES_DIR] [NAME_FILTER]}
dir=${2:-$(cd "$(dirname "$0")" && pwd)}
filter=${3:-}
bin=$(cd "$(dirname "$bin")" && pwd)/$(basename "$bin")
dir=$(cd "$dir" && pwd)
fix=$dir/fixtures

work=$(mktemp -d "${TMPDIR:-/tmp}/flatride-bad.XXXXXX")
ro=$work/ro
ro_mounted=0
cleanup() {
  if [ "$ro_mounted" = 1 ]; then umount "$ro" 2>/dev/null; fi
  chmod -R u+w "$work" 2>/dev/null
  rm -rf "$work"
}
trap cleanup EXIT

# A read-only directory. chmod is enough for an ordinary user; root ignores permissions, so
# there a read-only tmpfs is mounted instead (when mounting is allowed).
mkdir -p "$ro"
chmod 555 "$ro"
if touch "$ro/.probe" 2>/dev/null; then
  rm -f "$ro/.probe"
  if mount -t tmpfs -o ro,size=16k flatride-ro "$ro" 2>/dev/null; then
    ro_mounted=1
  else
    ro=""
  fi
fi
nowhere=$work/no/such/dir

pass=0
fail=0
skip=0
failed_names=()
while IFS=$'\t' read -r name code want stdin_fix args || [ -n "$name" ]; do
  case $name in ''|\#*) continue ;; esac
  if [ -n "$filter" ] && [[ $name != *$filter* ]]; then continue; fi
  if [[ $args == *@RO@* ]] && [ -z "$ro" ]; then
    echo "SKIP $name: no read-only directory available (root without mount)"
    skip=$((skip + 1))
    continue
  fi
  cdir=$work/case/$name
  out=$cdir/out
  cwd=$cdir/cwd
  mkdir -p "$out" "$cwd"
  a=${args//@FIX@/$fix}
  a=${a//@OUT@/$out}
  a=${a//@RO@/$ro}
  a=${a//@NOWHERE@/$nowhere}
  eval "argv=($a)"
  input=/dev/null
  if [ "$stdin_fix" != "-" ]; then input=$fix/$stdin_fix; fi
  (cd "$cwd" && exec timeout 60 "$bin" "${argv[@]}" <"$input" >"$cdir/stdout" 2>"$cdir/stderr")
  got=$?

  problems=()
  if [ "$got" != "$code" ]; then
    if [ "$got" -ge 124 ]; then
      problems+=("exit $got (crash or timeout), expected $code")
    else
      problems+=("exit $got, expected $code")
    fi
  fi
  nlines=$(wc -l <"$cdir/stderr")
  nbytes=$(wc -c <"$cdir/stderr")
  if [ "$nlines" != 1 ] || [ "$(tail -c 1 "$cdir/stderr" | od -An -c | tr -d ' ')" != '\n' ]; then
    problems+=("stderr has $nlines lines ($nbytes bytes), expected one")
  fi
  first=$(head -n 1 "$cdir/stderr" | head -c 400)
  if [[ $first != "flatride: "* ]]; then
    problems+=("stderr does not start with 'flatride: '")
  fi
  IFS='|' read -r -a parts <<<"$want"
  for p in "${parts[@]}"; do
    if ! grep -qF -- "$p" "$cdir/stderr"; then
      problems+=("stderr lacks '$p'")
    fi
  done
  if [ -s "$cdir/stdout" ]; then
    problems+=("stdout not empty: $(head -c 120 "$cdir/stdout" | tr '\n' ' ')")
  fi
  left=$(find "$out" "$cwd" -mindepth 1 2>/dev/null | sed "s|$cdir/||" | head -n 5 | tr '\n' ' ')
  if [ -n "$left" ]; then
    problems+=("files written: $left")
  fi
  if [ -n "$ro" ] && [ -n "$(ls -A "$ro" 2>/dev/null)" ]; then
    problems+=("files written in the read-only directory")
  fi

  if [ -n "${VERBOSE:-}" ]; then
    echo "---- $name: exit $got: $first"
  fi
  if [ ${#problems[@]} -eq 0 ]; then
    pass=$((pass + 1))
  else
    fail=$((fail + 1))
    failed_names+=("$name")
    msg=$(printf '%s; ' "${problems[@]}")
    echo "FAIL $name: ${msg%; }"
    echo "     args: $args"
    echo "     stderr: $first"
  fi
done <"$dir/cases.tsv"

echo "bad-input catalogue: $pass passed, $fail failed, $skip skipped"
if [ "$fail" -gt 0 ]; then
  echo "failed: ${failed_names[*]}"
  exit 1
fi
exit 0
