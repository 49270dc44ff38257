#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Figures for papers: --size in in/cm/mm/pt/px gives the physical size (PNG pixels at --dpi,
# default 300; the PDF page in points), SVG and PDF default to 6.4 in wide, and bad sizes are
# one usage line with nothing written.
#
# usage: paper_figures.sh FLATRIDE
set -u
bin=$1
work=$(mktemp -d "${TMPDIR:-/tmp}/flatride-paper.XXXXXX")
trap 'rm -rf "$work"' EXIT
failed=0
bad() { failed=$((failed + 1)); echo "FAIL: $*"; }
png_size() { od -An -tu1 -j16 -N8 "$1" | awk '{print $3*256+$4 "x" $7*256+$8}'; }
media_box() { grep -a -o 'MediaBox \[ *[0-9. ]*\]' "$1" | head -1 | tr -s ' '; }

expect_png() { # WANT ARGS...
    want=$1; shift
    rm -f "$work/f.png"
    "$bin" figure gain "$@" -o "$work/f.png" 2>"$work/err" || { bad "$*: $(cat "$work/err")"; return; }
    got=$(png_size "$work/f.png")
    [ "$got" = "$want" ] || bad "$*: PNG $got, want $want"
}
expect_png 1050x750 --size 3.5inx2.5in
expect_png 350x250 --size 3.5inx2.5in --dpi 100
expect_png 350x250 --size 8.89x6.35cm --dpi 100
expect_png 350x250 --size 88.9mmx63.5mm --dpi 100
expect_png 350x250 --size 252ptx180pt --dpi 100
expect_png 336x240 --size 336pxx240px --dpi 96
expect_png 700x500 --size 3.5inx2.5in --dpi 200 --font-size 9pt --no-title --legend outside

"$bin" figure gain --size 3.5inx2.5in -o "$work/f.pdf" || bad "pdf at --size"
box=$(media_box "$work/f.pdf")
[ "$box" = "MediaBox [ 0 0 252 180 ]" ] || bad "3.5x2.5 in PDF page: '$box'"
"$bin" figure gain -o "$work/d.pdf" || bad "default pdf"
box=$(media_box "$work/d.pdf")
# 6.4 in at the figure's aspect (1600 x 1000): 614 x 384 px of 1/96 in
[ "$box" = "MediaBox [ 0 0 460.5 288 ]" ] || bad "default PDF page: '$box' (not 6.4 x 4 in)"
"$bin" figure gain -o "$work/d.svg" || bad "default svg"
grep -q 'width="614"' "$work/d.svg" || bad "default SVG is not 6.4 in wide"

refuse() { # WHAT ARGS...
    what=$1; shift
    rm -f "$work/x.png"
    "$bin" figure gain "$@" -o "$work/x.png" 2>"$work/err"
    rc=$?
    [ $rc -eq 2 ] || bad "$what: exit $rc, want 2"
    [ "$(wc -l <"$work/err")" -eq 1 ] || bad "$what: not one line: $(cat "$work/err")"
    grep -q "^flatride: .*$what" "$work/err" || bad "$what: message: $(cat "$work/err")"
    [ ! -e "$work/x.png" ] || bad "$what: wrote a file"
}
refuse "needs a unit" --size 3.5x2.5
refuse "has no height" --size 3.5in
refuse "the width is zero" --size 0inx2in
refuse "unexpected" --size 3inx2inx1in
refuse "give the size one way" --size 3inx2in --width 300
refuse "not a whole number" --size 3inx2in --dpi many
refuse "outside 4..72" --font-size 2pt
refuse "not auto, inside, outside or none" --legend left
refuse "exceeds" --size 100inx2in --dpi 300
"$bin" figure gain --size 3inx2in --dpi 100 -o "$work/v.svg" && bad "--dpi with SVG accepted"
"$bin" data gain --size 3inx2in >/dev/null 2>"$work/err" && bad "data took --size"
grep -q "is for figures" "$work/err" || bad "data --size: $(cat "$work/err")"

[ $failed -eq 0 ] || { echo "$failed failed"; exit 1; }
echo "paper figures: all passed"
