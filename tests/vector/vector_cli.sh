#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# SVG and PDF through the command line: the extension picks the format, --format overrides
# it, `figure` and `batch` write the same bytes, a rerun (a second later) writes the same
# bytes, SOURCE_DATE_EPOCH (and only it) gives the PDF its dates; report --figures svg.
# usage: vector_cli.sh FLATRIDE
set -eu
bin=$1
work=$(mktemp -d "${TMPDIR:-/tmp}/flatride-vcli.XXXXXX")
trap 'rm -rf "$work"' EXIT
cd "$work"
fail() { echo "vector_cli: $*" >&2; exit 1; }
unset SOURCE_DATE_EPOCH || true

"$bin" figure gain -o a.svg --width 640 --height 400
"$bin" figure gain -o a.pdf --width 640 --height 400
head -c 5 a.svg | grep -q '<?xml' || fail "a.svg is not XML"
head -c 5 a.pdf | grep -q '%PDF-' || fail "a.pdf is not a PDF"
"$bin" figure gain -o forced.png --format pdf --width 640 --height 400
cmp -s a.pdf forced.png || fail "--format pdf did not override the .png extension"
"$bin" figure gain -o A.SVG --width 640 --height 400
cmp -s a.svg A.SVG || fail "the extension's case matters"
# the default name follows the format
"$bin" figure bench-gain --format svg
[ -s out/bench-gain.svg ] || fail "no out/bench-gain.svg"

# a rerun a second later, and the same figures in one batch after another figure
sleep 1
"$bin" figure gain -o b.pdf --width 640 --height 400
cmp -s a.pdf b.pdf || fail "PDF differs on rerun"
cat > jobs.txt <<'JOBS'
figure flat-ride -o first.svg
figure gain -o c.svg --width 640 --height 400
figure gain -o c.pdf --width 640 --height 400
figure gain -o c.png --width 640 --height 400
JOBS
"$bin" batch jobs.txt
cmp -s a.svg c.svg || fail "SVG from batch differs from figure"
cmp -s a.pdf c.pdf || fail "PDF from batch differs from figure"

# no date unless SOURCE_DATE_EPOCH is given; then exactly that date, both runs alike
if grep -aq 'CreationDate\|ModDate' a.pdf; then fail "PDF has a date without SOURCE_DATE_EPOCH"; fi
SOURCE_DATE_EPOCH=1700000000 "$bin" figure gain -o d1.pdf --width 640 --height 400
SOURCE_DATE_EPOCH=1700000000 "$bin" figure gain -o d2.pdf --width 640 --height 400
cmp -s d1.pdf d2.pdf || fail "PDF with SOURCE_DATE_EPOCH differs on rerun"
grep -aq 'CreationDate (D\{0,1\}:\{0,1\}20231114221320Z)' d1.pdf || fail "CreationDate is not SOURCE_DATE_EPOCH"
if SOURCE_DATE_EPOCH=soon "$bin" figure gain -o e.pdf 2>err.txt; then fail "bad SOURCE_DATE_EPOCH accepted"; fi
grep -q "SOURCE_DATE_EPOCH" err.txt || fail "bad SOURCE_DATE_EPOCH not named"
[ ! -e e.pdf ] || fail "e.pdf written after an error"
# the report with SVG figures: every figure an SVG, linked from the page, no PNG left
"$bin" report -v course --figures svg -o rep --quiet
n_svg=$(ls rep/figures/*.svg | wc -l)
[ "$n_svg" -ge 5 ] || fail "report --figures svg wrote $n_svg SVGs"
if ls rep/figures/*.png >/dev/null 2>&1; then fail "report --figures svg wrote PNGs"; fi
[ "$(grep -c 'src="figures/[a-z0-9-]*\.svg"' rep/index.html)" -eq "$n_svg" ] ||
  fail "index.html does not show each SVG once"
grep -q '"path": "figures/gain.svg"' rep/manifest.json || fail "manifest lacks figures/gain.svg"
echo "vector_cli: ok"
