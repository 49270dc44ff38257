#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# sweep --jobs N writes the same bytes for every N (points computed on several threads, each
# into its own slots); progress goes to stderr on a terminal, never into a pipe or a log
# unless asked (--progress), never under --quiet; batch shows its progress the same way.
#
# usage: jobs_progress.sh FLATRIDE
set -u
bin=$(realpath "$1")
src=$(realpath "$(dirname "$0")/../..")
work=$(mktemp -d "${TMPDIR:-/tmp}/flatride-jobs.XXXXXX")
trap 'rm -rf "$work"' EXIT
cd "$work"
failed=0
bad() { failed=$((failed + 1)); echo "FAIL: $*"; }

study="front.ride_rate=20..40kN/m:9 rear.ride_rate=20..40kN/m:5"
metrics=pitch_freq_hz,iso_2_weighted_rms_m_per_s2,bounce_freq_hz
for fmt in csv json; do
    for n in 1 2 3; do
        "$bin" sweep $study --metric $metrics --jobs $n -o "j$n.$fmt" 2>"err$n" ||
            bad "--jobs $n $fmt: $(cat "err$n")"
    done
    cmp -s "j1.$fmt" "j2.$fmt" || bad "$fmt: --jobs 1 and --jobs 2 differ"
    cmp -s "j1.$fmt" "j3.$fmt" || bad "$fmt: --jobs 1 and --jobs 3 differ"
done
[ ! -s err2 ] || bad "progress in a pipe without --progress: $(cat err2)"
"$bin" sweep $study --metric $metrics -o p.csv --progress 2>prog || bad "--progress"
grep -q "^sweep: 45/45 points (100%)" prog || bad "--progress: '$(cat prog)'"
cmp -s p.csv j1.csv || bad "--progress changed the output"
"$bin" sweep $study --metric $metrics -o q.csv --progress --quiet 2>quiet
[ ! -s quiet ] || bad "--quiet --progress printed: $(cat quiet)"
for n in 0 9 x; do
    "$bin" sweep $study --metric $metrics --jobs $n -o bad.csv 2>err
    [ $? -eq 2 ] && [ ! -e bad.csv ] || bad "--jobs $n accepted"
done
if command -v script >/dev/null; then
    # a terminal on stderr: the line is redrawn in place
    script -qec "'$bin' sweep $study --metric $metrics -o t.csv" /dev/null >tty.txt </dev/null
    grep -q $'\r'"sweep: 45/45 points" tty.txt || bad "no progress on a terminal"
fi
for i in 1 2 3 4; do echo "data frequencies -v jaguar -o d$i.csv"; done >jobs.txt
"$bin" batch jobs.txt 2>berr || bad "batch"
[ ! -s berr ] || bad "batch progress in a pipe: $(cat berr)"
"$bin" batch --progress jobs.txt 2>berr || bad "batch --progress"
grep -q "^batch: 4/4 commands (100%)" berr || bad "batch --progress: '$(cat berr)'"

# check and report: the same rule (a terminal, or --progress; never in a pipe; never -q)
(cd "$src" && "$bin" check -k bench-gain -o "$work/ck1") >ck.out 2>ckerr || bad "check: $(cat ckerr)"
[ ! -s ckerr ] || bad "check progress in a pipe: $(cat ckerr)"
(cd "$src" && "$bin" check -k bench-gain --progress -o "$work/ck2") >ck.out 2>ckerr || bad "check --progress"
grep -q "^check: [0-9]*/[0-9]* figures (100%)" ckerr || bad "check --progress: '$(cat ckerr)'"
(cd "$src" && "$bin" check -k bench-gain --progress -q -o "$work/ck3") >ck.out 2>ckerr
[ ! -s ckerr ] || bad "check --progress -q printed: $(cat ckerr)"
"$bin" report --sections params -o rp1 2>rperr || bad "report: $(cat rperr)"
grep -qv "^Output created" rperr && bad "report progress in a pipe: $(cat rperr)"
"$bin" report --progress -o rp2 2>rperr || bad "report --progress"
grep -q "^report: [0-9]*/[0-9]* items (100%)" rperr || bad "report --progress: '$(cat rperr)'"
"$bin" report --progress -q -o rp3 2>rperr
[ ! -s rperr ] || bad "report --progress -q printed: $(cat rperr)"
"$bin" report -v jaguar -v sedan --sections quarter -o cp1 2>rperr || bad "compare: $(cat rperr)"
grep -qv "^Output created" rperr && bad "compare progress in a pipe: $(cat rperr)"
"$bin" report -v jaguar -v sedan --sections quarter --progress -o cp2 2>rperr || bad "compare --progress"
grep -q "^compare: [0-9]*/[0-9]* items (100%)" rperr || bad "compare --progress: '$(cat rperr)'"
if command -v script >/dev/null; then
    script -qec "'$bin' report -o rp4" /dev/null >tty.txt </dev/null
    grep -q $'\r'"report: [0-9]*/[0-9]* items" tty.txt || bad "report: no progress on a terminal"
fi

[ $failed -eq 0 ] || { echo "$failed failed"; exit 1; }
echo "jobs and progress: all passed"
