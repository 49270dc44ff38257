#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# A bad --size, --font-size, --dpi, --legend or --scale is refused with a message that names
# the real problem (a zero or negative side, a missing or unknown unit, no height, text after
# the value), not a generic "not WIDTHxHEIGHT": strtod's hex ("0x2in" read as 2) and inf/nan
# are not numbers here. One line on stderr, exit 2, no file.
#
# usage: paper_messages.sh FLATRIDE
set -u
bin=$(realpath "$1")
work=$(mktemp -d "${TMPDIR:-/tmp}/flatride-papermsg.XXXXXX")
trap 'rm -rf "$work"' EXIT
failed=0
bad() { failed=$((failed + 1)); echo "FAIL: $*"; }

# MESSAGE (the whole line after "flatride: ") | ARGS
while IFS='|' read -r want args; do
    [ -n "$want" ] || continue
    rm -f "$work/x.png"
    # shellcheck disable=SC2086
    "$bin" figure gain $args -o "$work/x.png" >/dev/null 2>"$work/err"
    rc=$?
    [ $rc -eq 2 ] || bad "$args: exit $rc, want 2"
    [ "$(cat "$work/err")" = "flatride: $want" ] ||
        bad "$args: '$(cat "$work/err")', want 'flatride: $want'"
    [ ! -e "$work/x.png" ] || bad "$args: wrote a file"
done <<'CASES'
--size: '0x2in': the width is zero|--size 0x2in
--size: '2inx0in': the height is zero|--size 2inx0in
--size: '0.0x2.5cm': the width is zero|--size 0.0x2.5cm
--size: '-3x2in': the width is negative|--size -3x2in
--size: '3inx-2in': the height is negative|--size 3inx-2in
--size: '3.5in' has no height: give WIDTHxHEIGHT (e.g. 3.5inx2.5in, 9x6cm)|--size 3.5in
--size: '3ftx2in': 'ft' is not a unit (in, cm, mm, pt or px)|--size 3ftx2in
--size: '3inx2ft': 'ft' is not a unit (in, cm, mm, pt or px)|--size 3inx2ft
--size: '3inx2': the height needs a unit: in, cm, mm, pt or px (e.g. 3.5in)|--size 3inx2
--size: '3inxwide': the height is not a number (a number and in, cm, mm, pt or px, e.g. 3.5in)|--size 3inxwide
--size: 'bigxsmall' is not WIDTHxHEIGHT with units (e.g. 3.5inx2.5in, 9x6cm)|--size bigxsmall
--size: '3inx2inx1in': unexpected 'x1in' after the height|--size 3inx2inx1in
--size: 'infx2in' is not WIDTHxHEIGHT with units (e.g. 3.5inx2.5in, 9x6cm)|--size infx2in
--font-size: '0pt': the size is zero|--font-size 0pt
--font-size: '-8pt': the size is negative|--font-size -8pt
--font-size: '0x8pt': unexpected 'x8pt' after the size|--font-size 0x8pt
--font-size: '8pts': 'pts' is not a unit (in, cm, mm, pt or px)|--font-size 8pts
--font-size: 'nan': the size is not a number (a number and in, cm, mm, pt or px, e.g. 3.5in)|--font-size nan
--font-size: 2 pt is outside 4..72 pt|--font-size 2
--dpi: '0x12c' is not a whole number|--size 3inx2in --dpi 0x12c
--dpi: 0 is outside 24..768|--size 3inx2in --dpi 0
--legend: 'outsde' is not auto, inside, outside or none (did you mean 'outside'?)|--legend outsde
--scale: '0x2' is not a number|--scale 0x2
--scale: 'inf' is not a number|--scale inf
CASES

[ $failed -eq 0 ] || { echo "$failed failed"; exit 1; }
echo "paper option messages: all passed"
