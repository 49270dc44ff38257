#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# An option that is not repeatable, given twice, is a usage error that names it and both
# values, on every command: the options are walked from the tables the parser uses
# (`flatride help --options`, whose last column says once or repeatable), so a new option is
# covered without a new line here. A repeatable option given twice is not refused for it.
# A batch line and a check-list line are read with the same parser.
#
# usage: options_twice.sh FLATRIDE
set -u
bin=$(realpath "$1")
work=$(mktemp -d "${TMPDIR:-/tmp}/flatride-twice.XXXXXX")
trap 'rm -rf "$work"' EXIT
cd "$work" || exit 1
failed=0
bad() { failed=$((failed + 1)); echo "FAIL: $*"; }

"$bin" help --options >options || bad "help --options"
# EXPECTED-LINE ARGS...: exit 2, that one line on stderr, nothing on stdout, no file made
expect_twice() {
    want=$1; shift
    rm -rf out
    "$bin" "$@" >stdout 2>stderr </dev/null
    rc=$?
    [ $rc -eq 2 ] || bad "$*: exit $rc, want 2 ($(head -c 300 stderr))"
    [ "$(cat stderr)" = "flatride: $want" ] || bad "$*: '$(cat stderr)', want 'flatride: $want'"
    [ ! -s stdout ] || bad "$*: wrote on stdout"
    [ ! -e out ] || bad "$*: made out/"
}
n_once=0 n_rep=0
# (read collapses empty fields between tabs: the fields are joined with the unit separator)
while IFS=$'\037' read -r cmd long short metavar how; do
    case "$how" in
    once)
        n_once=$((n_once + 1))
        if [ -n "$metavar" ]; then
            expect_twice "$long given twice (a, b); give it once" "$cmd" "$long" a "$long" b
            expect_twice "$long given twice (a, b); give it once" "$cmd" "$long=a" "$long=b"
            [ -z "$short" ] ||
                expect_twice "$short given twice (a, b); give it once" "$cmd" "$short" a "${short}b"
        else
            expect_twice "$long given twice; give it once" "$cmd" "$long" "$long"
            [ -z "$short" ] || expect_twice "$short given twice; give it once" "$cmd" "$long" "$short"
        fi
        ;;
    repeatable)
        n_rep=$((n_rep + 1))
        "$bin" "$cmd" "$long" zz-none-1 "$long" zz-none-2 >/dev/null 2>stderr </dev/null
        ! grep -q "given twice" stderr || bad "$cmd $long is repeatable: '$(cat stderr)'"
        ;;
    *) bad "help --options: '$cmd $long' says neither once nor repeatable ('$how')" ;;
    esac
done < <(awk -F'\t' -v OFS=$'\037' '{print $1, $2, $3, $4, $NF}' options)
[ "$n_once" -gt 40 ] || bad "only $n_once non-repeatable options walked"
[ "$n_rep" -ge 5 ] || bad "only $n_rep repeatable options walked"

# the forms people write: several -v and --set, -k, stay repeatable and work
"$bin" data frequencies -v jaguar -v sedan --set front.ride_rate=30kN/m \
    --set rear.ride_rate=30kN/m -o two.csv 2>err || bad "-v -v --set --set: $(cat err)"
# a batch line and a check-list line: the line's location first
printf 'data frequencies -o a.csv -o b.csv\n' >jobs.txt
"$bin" batch jobs.txt 2>err
grep -q "^flatride: jobs.txt:1: -o given twice (a.csv, b.csv); give it once$" err ||
    bad "batch line: '$(cat err)'"
[ ! -e a.csv ] && [ ! -e b.csv ] || bad "batch line wrote a file"
printf 'figure bench-gain --width 200 --width 300\n' >list.txt
"$bin" check --list list.txt -o ck 2>err
grep -q "list.txt:1: .*--width given twice (200, 300); give it once" err ||
    bad "check-list line: '$(cat err)'"

[ $failed -eq 0 ] || { echo "$failed failed"; exit 1; }
echo "options given twice: all passed ($n_once once, $n_rep repeatable)"
