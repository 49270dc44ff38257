#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The drawing thread hands each drawn image to the PNG writer thread and draws the next
# figure into a recycled image of another figure's size and pixels (fr_image_pool). Whatever
# the timing and thread count, every file must be the one a fresh process writes: a batch
# of figures of different sizes against one `figure` process per line, and the report with
# llvmpipe on one thread and on its default against each other, byte for byte. The report
# builds each item's model on a thread of its own, ahead of drawing: its figures must be the
# ones `batch` draws with everything on one thread. (This comparison also caught PNG bytes
# that changed about one report in twenty while igzip's buffers held heap garbage.)
#
# usage: handoff_determinism.sh FLATRIDE
set -u
bin=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
work=$(mktemp -d "${TMPDIR:-/tmp}/flatride-handoff.XXXXXX")
trap 'rm -rf "$work"' EXIT
cd "$work"
passed=0
failed=0
ok() { passed=$((passed + 1)); }
bad() { failed=$((failed + 1)); echo "FAIL: $*"; }

# A large figure, then smaller and larger ones: each recycled image held other pixels.
lines=(
  "figure gain --scale 2 -o b0.png"
  "figure bench-gain --width 300 --height 200 -o b1.png"
  "figure modes -o b2.png"
  "figure flat-ride --width 640 --height 480 -o b3.png"
  "figure gain --width 300 --height 200 -o b4.png"
  "figure step-quarter -o b5.png"
)
printf '%s\n' "${lines[@]}" >jobs.txt
if "$bin" batch jobs.txt 2>err.txt; then ok; else bad "batch: $(cat err.txt)"; fi
for i in "${!lines[@]}"; do
  line=${lines[$i]}
  one=${line/-o b$i.png/-o s$i.png}
  # shellcheck disable=SC2086  # the line's words are the arguments
  if "$bin" $one 2>err.txt; then ok; else bad "$one: $(cat err.txt)"; fi
  cmp -s "b$i.png" "s$i.png" && ok || bad "batch line $((i + 1)) ($line) differs from its own process"
done

if LP_NUM_THREADS=1 "$bin" report --quiet -o r1 2>err.txt; then ok; else bad "report (1 thread): $(cat err.txt)"; fi
if "$bin" report --quiet -o r2 2>err.txt; then ok; else bad "report: $(cat err.txt)"; fi
n=$(find r1 -name '*.png' | wc -l)
[ "$n" -ge 20 ] && ok || bad "the report wrote only $n PNGs"
diff -r r1 r2 >diff.txt && ok || bad "report differs with LP_NUM_THREADS=1: $(head -5 diff.txt)"
mkdir one
# The report draws its figures for its column (src/report/report_look.c): 784 CSS px wide at
# the entries' 16:10, at scale 2, with 15.4 px text; a figure command asks for the same look.
for f in r2/figures/*.png; do
  name=$(basename "$f" .png)
  echo "figure $name -v jaguar --size 784pxx490px --font-size 15.4px --dpi 192 -o one/$name.png"
done >report_figures.txt
if "$bin" batch report_figures.txt 2>err.txt; then ok; else bad "batch of the report's figures: $(cat err.txt)"; fi
for f in r2/figures/*.png; do
  cmp -s "$f" "one/$(basename "$f")" && ok || bad "report figure $(basename "$f") differs from batch's"
done

echo "handoff_determinism: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
