#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# The flatride command as a user runs it: help, version, list, figures, data, batch, and a
# built-in vehicle copied to a file, edited and loaded back.
set -u
bin=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
work=$(mktemp -d "${TMPDIR:-/tmp}/flatride-cli.XXXXXX")
trap 'rm -rf "$work"' EXIT
cd "$work"
passed=0
failed=0
ok() { passed=$((passed + 1)); }
bad() { failed=$((failed + 1)); echo "FAIL: $*"; }
check() { # check NAME COMMAND...: the command must succeed
  name=$1; shift
  if "$@" >"$work/out.txt" 2>"$work/err.txt"; then ok; else bad "$name (exit $?): $(head -c 300 "$work/err.txt")"; fi
}
png_size() { # width x height from the IHDR chunk
  od -An -tu1 -j16 -N8 "$1" | awk '{printf "%dx%d", $1*16777216+$2*65536+$3*256+$4, $5*16777216+$6*65536+$7*256+$8}'
}

check help "$bin" --help
grep -q "^usage: flatride" out.txt && ok || bad "help text"
check figure_help "$bin" figure --help
cp out.txt figure_help.txt
for item in gain flat-ride-speed elevation demo; do
  grep -q " $item\( \|$\)" out.txt && ok || bad "figure --help lacks $item"
done
grep -q "bounce-pitch" out.txt && bad "figure --help lists a table" || ok
check help_figure "$bin" help figure
cmp -s out.txt figure_help.txt && ok || bad "help figure differs from figure --help"
check data_help "$bin" data --help
for item in gain olley-criteria step-metrics; do
  grep -q " $item\( \|$\)" out.txt && ok || bad "data --help lacks $item"
done
for c in report check batch list vehicle; do
  check "help_$c" "$bin" help $c
  grep -q "^usage: flatride $c" out.txt && ok || bad "help $c: no usage line"
done
check version "$bin" --version
grep -q "^flatride [0-9]" out.txt && grep -q "^renderer: .*FreeType.*interpreter 40.*DejaVuSans" out.txt && ! grep -q "libpng" out.txt && ok || bad "version fingerprint"
check list "$bin" list
for item in bench-gain demo gain elevation flat-ride frequencies bounce-pitch jaguar course; do
  grep -q "^  $item " out.txt && ok || bad "list lacks $item"
done

check figure_demo "$bin" figure demo -o demo.png
[ "$(png_size demo.png)" = "1600x1000" ] && ok || bad "demo.png size $(png_size demo.png)"
check options_any_order "$bin" figure -o small.png --scale 2 gain --height 300 --width 400
[ "$(png_size small.png)" = "800x600" ] && ok || bad "scale 2 of 400x300 gave $(png_size small.png)"
check default_output "$bin" figure bench-gain
[ -f out/bench-gain.png ] && ok || bad "figure without -o writes out/NAME.png"
check second_process "$bin" figure bench-gain -o again.png
cmp -s out/bench-gain.png again.png && ok || bad "the same figure differs between two processes"
check double_dash "$bin" figure -o dd.png -- elevation
[ -f dd.png ] && ok || bad "-- ends options"

check data_json "$bin" data bounce-pitch --format json -o bp.json
grep -q '"pitch_freq_hz"' bp.json && grep -q '"figure": *"bounce-pitch"' bp.json && ok || bad "bounce-pitch JSON"
check data_csv_stdout "$bin" data gain -v course
head -1 out.txt | grep -qx "frequency_hz,road_gain,axle_gain,body_gain,road_phase_rad,axle_phase_rad,body_phase_rad" && ok || bad "gain CSV header: stable ids with units"

# A user copies a built-in, edits it, and gets new numbers.
check vehicle_show "$bin" vehicle show jaguar
cp out.txt jag.ini
sed 's/^ride_rate = 2364.0 lb\/ft/ride_rate = 2000 lb\/ft/' jag.ini > soft.ini
check edited_vehicle "$bin" data bounce-pitch -v soft.ini --format json -o soft.json
check original_vehicle "$bin" data bounce-pitch -v jag.ini --format json -o jag.json
cmp -s soft.json jag.json && bad "editing the front ride rate changed nothing" || ok
check edited_figure "$bin" figure elevation -v soft.ini -o soft.png
check keys "$bin" vehicle keys
grep -q "sprung_mass" out.txt && ok || bad "vehicle keys lists sprung_mass"
check set_override "$bin" data frequencies --set quarter.damping_ratio=0.4 -o z4.csv
grep -q "0.4" z4.csv && ok || bad "--set damping ratio shows in the data"

printf 'figure gain -o b1.png\n# a comment\n\ndata frequencies -o b2.csv\nfigure "flat-ride" --set speed=40mph -o b3.png\n' > jobs.txt
check batch "$bin" batch jobs.txt
[ -f b1.png ] && [ -f b2.csv ] && [ -f b3.png ] && ok || bad "batch outputs"
printf 'figure gain -o c1.png\nfigure nope -o c2.png\n' > badjobs.txt
if "$bin" batch badjobs.txt 2>err.txt; then bad "a bad batch line must fail"; else ok; fi
grep -q "badjobs.txt:2:" err.txt && ok || bad "batch error names file:line: $(cat err.txt)"
[ ! -f c2.png ] && ok || bad "no output for the failed batch line"

if "$bin" batch "$work" 2>err.txt; then bad "a directory as batch file must fail"; else ok; fi
grep -q "is a directory" err.txt && ok || bad "batch on a directory: $(cat err.txt)"

echo "cli: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
