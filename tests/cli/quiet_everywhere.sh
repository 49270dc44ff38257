#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Every command takes --quiet/-q: its option table has it (`flatride help --options`), and
# every command named by `flatride help --files` (so a new command is walked here without a
# new line) is checked. The light commands run with --quiet and print nothing on stderr; an
# error under --quiet is still one line.
#
# usage: quiet_everywhere.sh FLATRIDE
set -u
bin=$(realpath "$1")
work=$(mktemp -d "${TMPDIR:-/tmp}/flatride-quiet.XXXXXX")
trap 'rm -rf "$work"' EXIT
failed=0
bad() { failed=$((failed + 1)); echo "FAIL: $*"; }

"$bin" help --options >"$work/options" || bad "help --options"
"$bin" help --files >"$work/files" || bad "help --files"
commands=$(awk -F'\t' '$2 == "example" && $1 !~ /^-/ {print $1}' "$work/files")
[ -n "$commands" ] || bad "help --files names no command"
n=0
for cmd in $commands; do
    n=$((n + 1))
    awk -F'\t' -v c="$cmd" '$1 == c && $2 == "--quiet" && $3 == "-q" {found = 1} END {exit !found}' \
        "$work/options" || bad "$cmd has no --quiet/-q in its option table"
done
[ "$n" -ge 11 ] || bad "only $n commands walked"

# Commands that run in a moment: --quiet and -q in any place, stdout as before, stderr empty.
cd "$work" || exit 1
run_quiet() {
    "$bin" "$@" >out.txt 2>err.txt
    rc=$?
    [ "$rc" -eq 0 ] || bad "flatride $* exited $rc: $(head -c 300 err.txt)"
    [ ! -s err.txt ] || bad "flatride $* printed on stderr: $(head -c 300 err.txt)"
    [ -s out.txt ] || bad "flatride $* printed nothing on stdout"
}
run_quiet list --quiet
run_quiet list -q
run_quiet vehicle list -q
run_quiet vehicle --quiet keys --format json
run_quiet vehicle show jaguar --quiet
run_quiet vehicle check jaguar -q
run_quiet version --quiet
run_quiet help --quiet check
run_quiet help check -q
run_quiet help --options --quiet
run_quiet data frequencies --quiet
cmp <("$bin" vehicle keys --format json) <("$bin" vehicle keys --format json -q) ||
    bad "vehicle keys --format json: -q changed stdout"

# An error under --quiet: one line, exit status as without it.
"$bin" vehicle show no-such-vehicle --quiet >out.txt 2>err.txt
rc=$?
[ "$rc" -ne 0 ] || bad "vehicle show no-such-vehicle --quiet: exit 0"
[ "$(wc -l <err.txt)" -eq 1 ] || bad "vehicle show no-such-vehicle --quiet: not one line: $(cat err.txt)"
"$bin" list extra --quiet >out.txt 2>err.txt
rc=$?
[ "$rc" -eq 2 ] || bad "list extra --quiet: exit $rc, not 2"
"$bin" vehicle list --format json >out.txt 2>err.txt
rc=$?
[ "$rc" -eq 2 ] || bad "vehicle list --format json: exit $rc, not 2"

[ "$failed" -eq 0 ] && echo "quiet_everywhere: $n commands, all take --quiet"
exit $((failed > 0))
