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
# comparison figures through the same backends: overlaid and stacked, SVG and PDF, the
# same bytes from figure and batch; the PNG of a comparison as before
"$bin" figure gain -v jaguar -v clio -o cmp.svg --width 640 --height 400
"$bin" figure gain -v jaguar -v clio -o cmp.pdf --width 640 --height 400
"$bin" figure elevation -v jaguar -v clio --format svg -o stacked.svg
head -c 5 cmp.svg | grep -q '<?xml' || fail "cmp.svg is not XML"
head -c 5 cmp.pdf | grep -q '%PDF-' || fail "cmp.pdf is not a PDF"
grep -q 'viewBox="0 0 640 400"' cmp.svg || fail "cmp.svg does not have the figure's size"
cat > cmp_jobs.txt <<'JOBS'
figure gain -v jaguar -v clio -o cmp_b.png --width 640 --height 400
figure gain -v jaguar -v clio -o cmp_b.svg --width 640 --height 400
figure gain -v jaguar -v clio -o cmp_b.pdf --width 640 --height 400
JOBS
"$bin" batch cmp_jobs.txt
cmp -s cmp.svg cmp_b.svg || fail "comparison SVG from batch differs from figure"
cmp -s cmp.pdf cmp_b.pdf || fail "comparison PDF from batch differs from figure"
"$bin" figure gain -v jaguar -v clio -o cmp.png --width 640 --height 400
cmp -s cmp.png cmp_b.png || fail "comparison PNG from batch differs from figure"
# the comparison report with SVG figures
"$bin" report -v jaguar -v clio --figures svg --sections road -o cmprep --quiet
ls cmprep/*.svg >/dev/null 2>&1 || fail "report -v A -v B --figures svg wrote no SVG"
if ls cmprep/*.png >/dev/null 2>&1; then fail "comparison report --figures svg wrote PNGs"; fi
# the version names the library that writes the vector bytes
"$bin" --version | grep -q '^vector: cairo [0-9]' || fail "--version does not name cairo"
echo "vector_cli: ok"
