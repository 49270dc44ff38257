#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# `flatride help --quantities` lists every quantity of the descriptor table
# (include/flatride/quantity_list.h), each once, with six tab-separated fields
# (id, kind, SI unit, name, meaning, reference), a kind and an SI unit on every line.
#
# usage: help_quantities.sh FLATRIDE SOURCE_DIR
set -u
bin=$1
src=$2
work=$(mktemp -d "${TMPDIR:-/tmp}/flatride-quantities.XXXXXX")
trap 'rm -rf "$work"' EXIT
failed=0
bad() { failed=$((failed + 1)); echo "FAIL: $*"; }

"$bin" help --quantities >"$work/listing" || bad "help --quantities"
[ -s "$work/listing" ] || bad "help --quantities printed nothing"
# the ids the list declares: stem + suffix of each FR_QUANTITY line (not the header comment's)
grep -o '^FR_QUANTITY([a-z0-9_]*, *[_a-z0-9]*' "$src/include/flatride/quantity_list.h" |
    sed 's/FR_QUANTITY(//; s/, *//' | sort >"$work/declared"
[ -s "$work/declared" ] || bad "no FR_QUANTITY line found in quantity_list.h"
cut -f1 "$work/listing" | sort >"$work/listed"
diff "$work/declared" "$work/listed" >"$work/diff" || bad "ids differ (< declared, > listed): $(cat "$work/diff")"
[ -z "$(uniq -d "$work/listed")" ] || bad "ids listed twice: $(uniq -d "$work/listed")"
awk -F'\t' 'NF != 6 || $2 == "" || $2 == "?" || $3 == "" {print NR": "$0}' "$work/listing" >"$work/malformed"
[ -s "$work/malformed" ] && bad "lines without six fields, a kind or an SI unit: $(head -3 "$work/malformed")"
"$bin" --help | grep -q -- 'help --quantities' || bad "flatride --help does not name help --quantities"

[ "$failed" -eq 0 ] || { echo "$failed failure(s)"; exit 1; }
echo "help --quantities: $(wc -l <"$work/listed") quantities, all listed"
