#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Every option of the figure command is an option of a check-list line: the options are read
# from `flatride figure --help` (printed from the command's option table), so an option added
# there is tried here without a new test. Each is given with a sample value chosen by its
# metavariable on a line of its own; the list must record and then check clean. An option the
# check cannot use must be refused by name ("means nothing in a check list"), never by
# "not yet read in a check list" (an option the check-list reader does not know).
#
# usage: check_list_options.sh FLATRIDE
set -u
bin=${1:?usage: check_list_options.sh FLATRIDE}
bin=$(cd "$(dirname "$bin")" && pwd)/$(basename "$bin")
work=$(mktemp -d "${TMPDIR:-/tmp}/flatride-listopts.XXXXXX")
trap 'rm -rf "$work"' EXIT
cd "$work" || exit 1
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }

# a sample value for each metavariable of the table's help lines
sample() {
  case $1 in
    VEHICLE) echo jaguar ;;
    KEY=VALUE) echo damping_ratio=0.35 ;;
    FILE) echo gain.svg ;;
    PX) echo 320 ;;
    S) echo 1.5 ;;
    FMT) echo pdf ;;
    WxH) echo 3.5inx2.5in ;;
    SIZE) echo 8pt ;;
    N) echo 150 ;;
    WHERE) echo outside ;;
    NAME) echo frequencies ;;
    *'|'*) echo "${1%%|*}" ;;   # a choice: its first word
    *) return 1 ;;
  esac
}

n=0
: >lines.txt
while read -r long meta; do
  n=$((n + 1))
  if [ -z "$meta" ]; then
    line="figure gain --width 480 --height 300 --$long"
  elif value=$(sample "$meta"); then
    line="figure gain --width 480 --height 300 --$long $value"
    # a size given one way only, and an option once (given twice is a usage error)
    case "$long" in size | width | height) line="figure gain --$long $value" ;; esac
  else
    fail "--$long: no sample value for its metavariable '$meta' (add one to this test)"
    continue
  fi
  printf '%s\n' "$line" >one.txt
  # an option of data lines only is tried on a data line
  if ! "$bin" check --list one.txt --update -o out >out.txt 2>err.txt &&
     grep -q "is for data lines" err.txt; then
    line="data frequencies --$long${value:+ $value}"
    printf '%s\n' "$line" >one.txt
  fi
  value=
  if "$bin" check --list one.txt --update -o out >out.txt 2>err.txt; then
    echo "ok: --$long is read in a check list"
    printf '%s\n' "$line" >>lines.txt
  elif grep -q "means nothing in a check list" err.txt; then
    echo "ok: --$long is refused by name: $(cat err.txt)"
  else
    fail "--$long: $(cat out.txt err.txt)"
  fi
done < <("$bin" figure --help | sed -n 's/^  \(-[a-zA-Z], \|    \)--\([a-z-]*\) *\([^ ]*\).*/\2 \3/p' |
         awk '{ m = $2; if (m !~ /^[A-Z]/ && m !~ /\|/) m = ""; print $1, m }')
[ "$n" -ge 8 ] || fail "read only $n options from figure --help"
# the accepted lines together: recorded, then checked strictly
if [ -s lines.txt ]; then
  "$bin" check --list lines.txt --update -o out >/dev/null 2>err.txt || fail "record: $(cat err.txt)"
  "$bin" check --list lines.txt --strict -o out >out.txt 2>&1 || fail "check: $(cat out.txt)"
fi
echo "$n options tried, $fails failed"
exit $((fails > 0))
