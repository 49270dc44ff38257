#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# batch, check, report and the comparison report --jobs N write the same bytes for every N: every file, stdout and
# the machine-readable results, compared for --jobs 1 and --jobs 3 (images encoded on several
# threads, written in line order where two lines write one file or stdout). A bad N is a
# usage error. report --progress shows its progress for every section selection, a section of
# tables only included (it counts items, figures and tables), and the comparison counts alike.
#
# usage: jobs_bytes.sh FLATRIDE
set -u
bin=$(realpath "$1")
src=$(realpath "$(dirname "$0")/../..")
work=$(mktemp -d "${TMPDIR:-/tmp}/flatride-jobsbytes.XXXXXX")
trap 'rm -rf "$work"' EXIT
cd "$work" || exit 1
failed=0
bad() { failed=$((failed + 1)); echo "FAIL: $*"; }
export SOURCE_DATE_EPOCH=1700000000

# ---- batch: 12 figures (PNG, one SVG), data on stdout between them, one file written twice
for f in gain road-psd accel-psd gain-unsprung gain-damping imbalance elevation pitch-node \
         flat-ride step-quarter step-half bench-gain; do
    echo "figure $f -o $f.png"
    echo "data frequencies -v jaguar"
done >jobs.txt
{ echo "figure gain --format svg -o gain.svg"; echo "figure gain -v sedan -o twice.png"
  echo "figure gain -v jaguar -o twice.png"; echo "data frequencies --format json -o -"; } >>jobs.txt
for n in 1 3; do
    mkdir "b$n" && (cd "b$n" && "$bin" batch --jobs $n ../jobs.txt >stdout 2>stderr) ||
        bad "batch --jobs $n: $(cat "b$n/stderr")"
done
diff -r b1 b3 >/dev/null || bad "batch: --jobs 1 and --jobs 3 differ: $(diff -rq b1 b3 | head -3)"
[ "$(find b1 -name '*.png' | wc -l)" -eq 13 ] || bad "batch: $(find b1 -name '*.png' | wc -l) PNGs, want 13"
[ -s b1/stdout ] || bad "batch: nothing on stdout"
# the last line writing twice.png wins, as with one thread
(cd b1 && "$bin" figure gain -v jaguar -o one.png) && cmp -s b1/one.png b1/twice.png ||
    bad "batch: twice.png is not the last line's figure"

# ---- check: catalogue figures and a list (PNG, SVG, data lines), results as JUnit and JSON
printf '%s\n' "figure gain -v sedan --size 3.5inx2.5in" "figure bench-gain -o x.svg" \
    "data frequencies -v jaguar" "figure gain -v jaguar -v sedan" >list.txt
for n in 1 3; do
    mkdir "c$n"
    (cd "$src" && "$bin" check --jobs $n -k gain -k pitch -o "$work/c$n/out" \
        --junit "$work/c$n/r.xml" --json "$work/c$n/r.json" >"$work/c$n/stdout" 2>"$work/c$n/stderr")
    [ $? -le 1 ] || bad "check --jobs $n: $(cat "c$n/stderr")"
    "$bin" check --jobs $n --list list.txt --update -o "c$n/lout" --manifest "c$n/m.json" \
        --baseline "c$n/base" >"c$n/lstdout" 2>"c$n/lstderr" || bad "check --list --update --jobs $n: $(cat "c$n/lstderr")"
    "$bin" check --jobs $n --list list.txt -o "c$n/lout2" --manifest "c$n/m.json" \
        --baseline "c$n/base" >"c$n/l2stdout" 2>"c$n/l2stderr" || bad "check --list --jobs $n: $(cat "c$n/l2stderr")"
done
# the outputs name their own folder (c1, c3): compare with it replaced
for f in $(cd c1 && find . -type f | sort); do
    [ -f "c3/$f" ] || { bad "check: c3/$f missing"; continue; }
    case "$f" in
    *.png) cmp -s "c1/$f" "c3/$f" ;;
    *) sed 's|/c1/|/cN/|g; s|c1/|cN/|g' "c1/$f" | cmp -s - <(sed 's|/c3/|/cN/|g; s|c3/|cN/|g' "c3/$f") ;;
    esac || bad "check: $f differs between --jobs 1 and 3"
done
[ "$(find c1/out -name '*.png' | wc -l)" -ge 10 ] || bad "check: only $(find c1/out -name '*.png' | wc -l) images"
[ "$(find c1/base -name '*.png' | wc -l)" -eq 3 ] || bad "check --update --baseline: $(find c1/base -name '*.png' | wc -l) baselines, want 3"

# ---- report: every file of the directory
for n in 1 3; do
    "$bin" report --jobs $n -o "r$n" -q 2>"r$n.err" || bad "report --jobs $n: $(cat "r$n.err")"
done
diff -r r1 r3 >/dev/null || bad "report: --jobs 1 and --jobs 3 differ: $(diff -rq r1 r3 | head -3)"
[ "$(find r1 -name '*.png' | wc -l)" -ge 10 ] || bad "report: only $(find r1 -name '*.png' | wc -l) figures"

# ---- the comparison report: every file of the directory (figures encoded on the writer's threads)
for n in 1 3; do
    "$bin" report --jobs $n -v jaguar -v clio -o "rc$n" -q 2>"rc$n.err" ||
        bad "report -v jaguar -v clio --jobs $n: $(cat "rc$n.err")"
done
diff -r rc1 rc3 >/dev/null || bad "compare: --jobs 1 and --jobs 3 differ: $(diff -rq rc1 rc3 | head -3)"
[ "$(find rc1 -name '*.png' | wc -l)" -ge 10 ] || bad "compare: only $(find rc1 -name '*.png' | wc -l) figures"

# ---- a bad N: one line, exit 2, nothing written
for cmd in "batch jobs.txt" "check -o badck" "report -o badrp"; do
    for n in 0 -1 x 9 2.5 ""; do
        # shellcheck disable=SC2086
        "$bin" $cmd --jobs "$n" >out 2>err </dev/null
        rc=$?
        [ $rc -eq 2 ] || bad "$cmd --jobs '$n': exit $rc, want 2"
        [ "$(wc -l <err)" -eq 1 ] && grep -q "^flatride: --jobs: " err ||
            bad "$cmd --jobs '$n': '$(cat err)'"
        [ ! -e badck ] && [ ! -e badrp ] && [ ! -s out ] || bad "$cmd --jobs '$n' wrote output"
    done
done

# ---- progress for every section selection (the list from report --help)
sections=$("$bin" report --help | sed -n 's/.*only these sections (\(.*\)).*/\1/p' | tr -d ',')
[ -n "$sections" ] || bad "report --help names no sections"
for s in $sections; do
    "$bin" report --sections "$s" --progress -o "p-$s" 2>perr || bad "report --sections $s: $(cat perr)"
    grep -q "^report: \([0-9]*\)/\1 items (100%)$" perr || bad "report --sections $s --progress: '$(cat perr)'"
done
"$bin" report -v course --sections pitch --progress -o p-course 2>perr || bad "course pitch: $(cat perr)"
grep -q "^report: 0/0 items (100%)$" perr || bad "report -v course --sections pitch --progress: '$(cat perr)'"
"$bin" report -v jaguar -v sedan --sections params --progress -o p-cmp 2>perr || bad "compare params: $(cat perr)"
grep -q "^compare: \([0-9]*\)/\1 items (100%)$" perr || bad "compare --sections params --progress: '$(cat perr)'"
# the comparison counts as the report does: the items it builds, not those left out (items
# that apply to jaguar but not to course), and says 100% once its directory is written
"$bin" report -v course --progress -o p-one 2>perr || bad "course: $(cat perr)"
one=$(sed -n 's|^report: \([0-9]*\)/\1 items (100%)$|\1|p' perr)
"$bin" report -v course -v jaguar --progress -o p-two 2>perr || bad "course vs jaguar: $(cat perr)"
two=$(sed -n 's|^compare: \([0-9]*\)/\1 items (100%)$|\1|p' perr)
[ -n "$one" ] && [ "$one" = "$two" ] && [ -f p-two/index.html ] ||
    bad "compare -v course -v jaguar --progress counts '$two' items, report -v course '$one'"

# a batch shard with no command is done too
echo "data frequencies" >one.txt
"$bin" batch --shard 1/2 --progress one.txt >/dev/null 2>perr || bad "batch --shard 1/2: $(cat perr)"
grep -q "^batch: 0/0 commands (100%)$" perr || bad "empty batch shard --progress: '$(cat perr)'"

[ $failed -eq 0 ] || { echo "$failed failed"; exit 1; }
echo "jobs bytes: all passed"
