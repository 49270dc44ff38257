#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Every option of every command's table (`flatride help --options`, printed from the tables
# the parser uses, so that a new option is walked here without a new line) appears in the
# top-level --help (long or short form), in its command's help, in the man page and in the bash and zsh
# completions; the man page has no roff warnings and the bash script parses. The command line
# suggests near names for options, commands and vehicles, takes -V and "-vFILE".
#
# usage: help_docs.sh FLATRIDE
set -u
bin=$1
work=$(mktemp -d "${TMPDIR:-/tmp}/flatride-help.XXXXXX")
trap 'rm -rf "$work"' EXIT
failed=0
bad() { failed=$((failed + 1)); echo "FAIL: $*"; }

"$bin" help --options >"$work/options" || bad "help --options"
[ -s "$work/options" ] || bad "help --options printed nothing"
"$bin" --help >"$work/usage" || bad "--help"
"$bin" help --man >"$work/flatride.1" || bad "help --man"
"$bin" help --completion bash >"$work/bash" || bad "help --completion bash"
"$bin" help --completion zsh >"$work/zsh" || bad "help --completion zsh"
"$bin" help --completion fish >/dev/null 2>&1 && bad "help --completion fish accepted"
bash -n "$work/bash" || bad "the bash completion does not parse"
if command -v groff >/dev/null; then
    warnings=$(groff -man -ww -z "$work/flatride.1" 2>&1)
    [ -z "$warnings" ] || bad "man page: $warnings"
fi
n=0
while IFS=$'\t' read -r cmd long short metavar text; do
    n=$((n + 1))
    # the top-level text names each family once, by its long or its short form
    grep -q -- "$long\b" "$work/usage" || { [ -n "$short" ] && grep -q -- "$short\b" "$work/usage"; } ||
        bad "flatride --help lacks $cmd $long"
    [ -f "$work/help.$cmd" ] || "$bin" help "$cmd" >"$work/help.$cmd" 2>&1
    grep -q -- "$long\b" "$work/help.$cmd" || bad "flatride help $cmd lacks $long"
    roff=$(printf '%s' "$long" | sed 's/-/\\\\-/g')
    awk -v c="flatride $cmd" '/^\.SS/ {on = index($0, c " ") || index($0, c "\"")} on' \
        "$work/flatride.1" | grep -q -- "fB$roff\\\\fR" || bad "man page: $cmd lacks $long"
    awk -v c="    $cmd)" '$0 == c {on = 1; next} on && /;;/ {print; exit} on' "$work/bash" |
        grep -q -- " $long\b" || bad "bash completion: $cmd lacks $long"
    awk -v c="    $cmd)" '$0 == c {on = 1; next} on && /;;/ {exit} on' "$work/zsh" |
        grep -q -- "$long\[" || bad "zsh completion: $cmd lacks $long"
done <"$work/options"
[ "$n" -gt 40 ] || bad "only $n options listed"

# "did you mean" for options, commands and vehicles; -V; an attached short value
expect_msg() { # WANT ARGS...
    want=$1; shift
    "$bin" "$@" >/dev/null 2>"$work/err"
    rc=$?
    [ $rc -eq 2 ] || bad "$*: exit $rc, want 2"
    grep -q -- "$want" "$work/err" || bad "$*: '$(cat "$work/err")' lacks '$want'"
}
expect_msg "did you mean '--width'" figure gain --widht 300
expect_msg "did you mean 'report'" reprot
expect_msg "did you mean 'jaguar'" data frequencies -v jagaur
"$bin" -V | head -1 | grep -q '^flatride [0-9]' || bad "-V"
"$bin" data frequencies -vjaguar >"$work/a" 2>&1 || bad "-vjaguar: $(cat "$work/a")"
"$bin" data frequencies -v jaguar >"$work/b" 2>&1
cmp -s "$work/a" "$work/b" || bad "-vjaguar differs from -v jaguar"

[ $failed -eq 0 ] || { echo "$failed failed"; exit 1; }
echo "help docs: $n options in every document"
