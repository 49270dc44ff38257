#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# Design studies from the command line: sweep (outputs, gaps, exit codes, no GL context for
# data) and compare (several -v on figures and data).
set -u
bin=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
work=$(mktemp -d "${TMPDIR:-/tmp}/flatride-study.XXXXXX")
trap 'rm -rf "$work"' EXIT
cd "$work"
passed=0
failed=0
ok() { passed=$((passed + 1)); }
bad() { failed=$((failed + 1)); echo "FAIL: $*"; }
check() { # check NAME COMMAND...: the command must succeed
  name=$1; shift
  if "$@" >out.txt 2>err.txt; then ok; else bad "$name (exit $?): $(head -c 300 err.txt)"; fi
}
status() { # status WANT NAME COMMAND...: the command must exit with WANT
  want=$1; name=$2; shift 2
  "$@" >out.txt 2>err.txt
  got=$?
  [ "$got" -eq "$want" ] && ok || bad "$name: exit $got, expected $want: $(head -c 300 err.txt)"
}
png_size() {
  od -An -tu1 -j16 -N8 "$1" | awk '{printf "%dx%d", $1*16777216+$2*65536+$3*256+$4, $5*16777216+$6*65536+$7*256+$8}'
}

# --- sweep ---
check sweep_csv_stdout "$bin" sweep front.ride_rate=20..40kN/m:21 --metric pitch_freq_hz,bounce_freq_hz -v jaguar
[ "$(sed -n 2p out.txt)" = "point,front.ride_rate [N/m],pitch_freq_hz [Hz],bounce_freq_hz [Hz],note" ] \
  && ok || bad "sweep CSV header: $(head -1 out.txt)"
[ "$(wc -l < out.txt)" -eq 23 ] && ok || bad "sweep CSV rows: $(wc -l < out.txt)"
grep -q "^20,40000," out.txt && ok || bad "last point is 40 kN/m in SI"
check sweep_json "$bin" sweep front.ride_rate=20..40kN/m:5 --metric pitch_freq_hz -v jaguar -o s.json
grep -q '"display_unit": "lb/ft"' s.json && grep -q '"item": "bounce-pitch"' s.json && ok \
  || bad "sweep JSON names the vehicle's unit and the metric's item"
[ "$(grep -c '^{"point": ' s.json)" -eq 5 ] && ok || bad "sweep JSON has one line per point"
check sweep_png "$bin" sweep front.ride_rate=20..40kN/m:21 --metric pitch_freq_hz,node_pitch_m -v jaguar -o s.png --width 800 --height 500
[ "$(png_size s.png)" = "800x500" ] && ok || bad "sweep chart size $(png_size s.png)"
check sweep_grid "$bin" sweep front.ride_rate=20..40kN/m:5 rear.ride_rate=30,40kN/m --metric pitch_freq_hz -v jaguar -o g.png
check sweep_map "$bin" sweep front.ride_rate=20..40kN/m:9 rear.ride_rate=30..50kN/m:9 --metric pitch_freq_hz -v jaguar --map -o map.png
[ "$(png_size map.png)" = "1600x1000" ] && ok || bad "heat map size $(png_size map.png)"
status 2 sweep_map_csv "$bin" sweep front.ride_rate=20..40kN/m:9 rear.ride_rate=30..50kN/m:9 --metric pitch_freq_hz --map -o map.csv
status 2 sweep_map_one_key "$bin" sweep front.ride_rate=20..40kN/m:9 --metric pitch_freq_hz --map -o map1.png
check sweep_step_list "$bin" sweep speed=20,40,60mph --metric step-metrics.quarter_rms_accel_m_per_s2 -v sedan
[ "$(wc -l < out.txt)" -eq 5 ] && ok || bad "a 3-value list gives 3 points"
# gaps: a note per refused point, the rest computed, exit 0
check sweep_gaps "$bin" sweep body.cg_to_front=-1..5ft:7 --metric pitch_freq_hz -v jaguar -o gaps.csv
grep -q "warning: sweep point 0 (body.cg_to_front=-1 ft) is a gap" err.txt && ok || bad "gap warning: $(cat err.txt)"
grep -q '^0,-0.3048,,"body.cg_to_front must be greater than zero' gaps.csv && ok || bad "gap row: $(sed -n 2p gaps.csv)"
grep -q '^6,1.524,1\.' gaps.csv && ok || bad "points after the gaps are computed"
# data sweeps create no GL context: with OpenGL 3.3 made impossible they still work
MESA_GL_VERSION_OVERRIDE=1.0 "$bin" sweep front.ride_rate=20..40kN/m:3 --metric pitch_freq_hz -v jaguar -o nogl.csv 2>err.txt \
  && ok || bad "a CSV sweep needed a GL context: $(cat err.txt)"
MESA_GL_VERSION_OVERRIDE=1.0 "$bin" sweep front.ride_rate=20..40kN/m:3 --metric pitch_freq_hz -v jaguar -o nogl.png 2>err.txt \
  && bad "the GL override did not stop the renderer (the test above proves nothing)" || ok
check sweep_metrics "$bin" sweep --metrics -v jaguar
grep -q "^pitch_freq_hz  *Hz  *bounce-pitch " out.txt && ok || bad "--metrics lists pitch_freq_hz"
grep -q "^olley-criteria.pitch_freq_hz " out.txt && ok || bad "--metrics qualifies a name's second item"
status 1 sweep_bad_unit "$bin" sweep front.ride_rate=20..40kg --metric pitch_freq_hz -v jaguar -o x.csv
grep -q "needs a stiffness" err.txt && [ ! -e x.csv ] && ok || bad "wrong unit: $(cat err.txt)"
status 2 sweep_no_metric "$bin" sweep front.ride_rate=20..40kN/m -v jaguar
status 2 sweep_bad_metric "$bin" sweep front.ride_rate=20..40kN/m --metric pitch_frq -v jaguar
status 2 sweep_bad_range "$bin" sweep front.ride_rate=20..40kN/m:1 --metric pitch_freq_hz
status 2 sweep_ext "$bin" sweep front.ride_rate=20..40kN/m --metric pitch_freq_hz -o s.txt
status 2 sweep_two_vehicles "$bin" sweep front.ride_rate=20..40kN/m --metric pitch_freq_hz -v jaguar -v mustang
status 2 sweep_shard_png "$bin" sweep front.ride_rate=20..40kN/m --metric pitch_freq_hz --shard 1/2 -o s.png
status 2 sweep_bad_shard "$bin" sweep front.ride_rate=20..40kN/m --metric pitch_freq_hz --shard 3/2
status 2 sweep_three_units "$bin" sweep front.ride_rate=20..40kN/m --metric pitch_freq_hz,node_pitch_m,dynamic_index -o t.png
status 1 merge_foreign "$bin" merge out.txt
# shards of different studies never merge: the first differing field, the file, one line
"$bin" sweep front.ride_rate=20..40kN/m:6 --metric pitch_freq_hz --shard 1/2 -o m1.csv 2>/dev/null
"$bin" sweep front.ride_rate=20..50kN/m:6 --metric pitch_freq_hz --shard 2/2 -o m2.csv 2>/dev/null
status 1 merge_other_range "$bin" merge m1.csv m2.csv -o mixed.csv
[ "$(cat err.txt)" = "flatride: m2.csv:1: not the same study as m1.csv: keys[0].last differs (50000 here, 40000 there)" ] \
  && [ ! -e mixed.csv ] && ok || bad "merge of two ranges: $(cat err.txt)"
"$bin" sweep front.ride_rate=20..40kN/m:6 --metric pitch_freq_hz -v mustang --shard 2/2 -o m3.csv 2>/dev/null
status 1 merge_other_vehicle "$bin" merge m1.csv m3.csv
grep -q "m3.csv:1: not the same study as m1.csv: vehicle differs" err.txt && ok || bad "merge of two vehicles: $(cat err.txt)"
"$bin" sweep front.ride_rate=20..40kN/m:6 --metric pitch_freq_hz --set front.damping_ratio=0.4 --shard 2/2 -o m4.csv 2>/dev/null
status 1 merge_other_set "$bin" merge m1.csv m4.csv
grep -q "m4.csv:1: not the same study as m1.csv: set differs" err.txt && ok || bad "merge of two --set: $(cat err.txt)"
"$bin" vehicle show jaguar | sed 's/^cg_height = .*/cg_height = 22 in/' > jag2.ini
"$bin" sweep front.ride_rate=20..40kN/m:6 --metric pitch_freq_hz -v jag2.ini --shard 2/2 -o m5.csv 2>/dev/null
status 1 merge_other_content "$bin" merge m1.csv m5.csv
grep -q "m5.csv:1: not the same study as m1.csv: vehicle_sha256 differs" err.txt && ok || bad "merge of two vehicle contents: $(cat err.txt)"
# an empty shard merged alone: a clear error, no output; with its siblings it merges
"$bin" sweep front.ride_rate=20..40kN/m:2 --metric pitch_freq_hz --shard 1/3 -o e1.json 2>/dev/null
"$bin" sweep front.ride_rate=20..40kN/m:2 --metric pitch_freq_hz --shard 2/3 -o e2.json 2>/dev/null
"$bin" sweep front.ride_rate=20..40kN/m:2 --metric pitch_freq_hz --shard 3/3 -o e3.json 2>/dev/null
"$bin" sweep front.ride_rate=20..40kN/m:2 --metric pitch_freq_hz -o e.json 2>/dev/null
status 1 merge_empty_shard "$bin" merge e1.json -o em.json
grep -q "every input is an empty shard" err.txt && [ ! -e em.json ] && ok || bad "empty shard alone: $(cat err.txt)"
check merge_with_empty "$bin" merge e2.json e1.json e3.json -o em.json
cmp -s em.json e.json && ok || bad "shards with an empty one merge into the unsharded JSON"
# merge takes what --shard makes: 1100 shard outputs (more than a command line's 1024
# arguments) through --inputs, one name a line; each shard file is the unsharded CSV's header
# and its block of rows, as sweep --shard K/1100 writes it
check sweep_2200 "$bin" sweep front.ride_rate=20..40kN/m:2200 --metric pitch_freq_hz -o big.csv
"$bin" sweep front.ride_rate=20..40kN/m:2200 --metric pitch_freq_hz --shard 17/1100 -o s17.csv 2>/dev/null
mkdir parts
awk 'NR <= 2 { h = h $0 "\n"; next }
     { k = int((NR - 3) / 2) + 1; f = sprintf("parts/%04d.csv", k);
       if (!(k in seen)) { printf "%s", h > f; close(f); seen[k] = 1 } print >> f; close(f) }' big.csv
cmp -s s17.csv parts/0017.csv && ok || bad "the split shard files are not what sweep --shard writes"
(cd parts && ls) | sort -r | sed 's|^|parts/|' > list.txt
check merge_1100 "$bin" merge --inputs list.txt -o merged.csv
cmp -s merged.csv big.csv && ok || bad "1100 shards merged differ from the unsharded sweep"
status 2 merge_1100_arguments "$bin" merge parts/*.csv -o merged3.csv
grep -q "too many arguments (at most 1024; merge reads more from --inputs LIST)" err.txt \
  && ok || bad "1100 arguments: $(cat err.txt)"
check merge_stdin_list sh -c "'$bin' merge --inputs - < list.txt > merged2.csv"
cmp -s merged2.csv big.csv && ok || bad "--inputs - reads the names from stdin"
# a shard's memory follows its block: a 100-point shard of a 3162 x 3162 grid with 8 metrics
# (the whole grid would take 700 MB) runs in 200 MB of address space
M=pitch_freq_hz,bounce_freq_hz,node_pitch_m,node_bounce_m,dynamic_index,f1_hz,f2_hz,beat_hz
# (AddressSanitizer reserves terabytes of address space for its shadow memory, so under it the
# limit is left out: the plain build's run of this test holds the limit)
limit="ulimit -v 200000;"
if ldd "$bin" 2>/dev/null | grep -q libasan; then limit=""; echo "note: ASan build: the shard's address-space limit is checked in the plain build"; fi
check sweep_shard_memory sh -c "$limit '$bin' sweep front.ride_rate=20..40kN/m:3162 rear.ride_rate=20..40kN/m:3162 --metric $M --shard 1/100000 -o huge.csv"
[ "$(wc -l < huge.csv)" -eq 101 ] && ok || bad "the shard of the huge grid: $(wc -l < huge.csv) lines"

# --- compare ---
check compare_gain "$bin" figure gain -v course -v jaguar -o cmp.png --width 800 --height 500
[ "$(png_size cmp.png)" = "800x500" ] && ok || bad "overlay keeps the figure's size: $(png_size cmp.png)"
check single_gain "$bin" figure gain -v jaguar -o one.png --width 800 --height 500
cmp -s cmp.png one.png && bad "the comparison drew one vehicle only" || ok
check compare_elevation "$bin" figure elevation -v jaguar -v mustang -o el.png --width 800 --height 500
[ "$(png_size el.png)" = "800x800" ] && ok || bad "small multiples are taller: $(png_size el.png)"
check compare_data_csv "$bin" data bounce-pitch -v jaguar -v mustang
[ "$(head -1 out.txt)" = "key,unit,1958 Jaguar XK150S,5.0 L Mustang,description" ] && ok || bad "compare CSV header: $(head -1 out.txt)"
grep -q "^pitch_freq_hz,Hz,1.456[0-9]*,1.069[0-9]*," out.txt && ok || bad "a column per vehicle: $(grep pitch_freq_hz, out.txt)"
check compare_data_json "$bin" data bounce-pitch -v jaguar -v mustang --format json
[ "$(grep -c '"figure": "bounce-pitch"' out.txt)" -eq 3 ] && grep -q '"vehicle": "mustang"' out.txt && ok \
  || bad "compare JSON has an object per vehicle"
# in a batch every line's stdout goes through the ordered queue: a comparison's CSV and a
# line's --help come after the PNG of the line before
printf 'figure modes -o - --width 400 --height 300\ndata frequencies -v course -v jaguar -o -\n' > order.txt
"$bin" batch order.txt > order.out 2>err.txt || bad "batch order.txt: $(cat err.txt)"
[ "$(head -c 4 order.out | od -An -c | tr -d ' ')" = "211PNG" ] && ok || bad "the comparison CSV overtook the PNG"
grep -aq "key,unit,Course quarter car," order.out && ok || bad "the comparison CSV is missing"
printf 'figure modes -o - --width 400 --height 300\nfigure --help\n' > order2.txt
"$bin" batch order2.txt > order2.out 2>err.txt || bad "batch order2.txt: $(cat err.txt)"
[ "$(head -c 4 order2.out | od -An -c | tr -d ' ')" = "211PNG" ] && ok || bad "a line's --help overtook the PNG"

"$bin" vehicle show jaguar > jag.ini
check compare_twins "$bin" data bounce-pitch -v jaguar -v jag.ini --set front.ride_rate=2000lb/ft
head -1 out.txt | grep -q "(jaguar),1958 Jaguar XK150S (jag.ini)," && ok || bad "twin names: $(head -1 out.txt)"
# one unit system: an SI copy of the Jaguar compares in the first vehicle's units
check compare_units "$bin" figure flat-ride-speed -v jaguar -v mustang --units si -o u.png
status 2 compare_nine "$bin" figure gain -v course -v course -v course -v course -v course -v course -v course -v course -v course
status 2 compare_bad_units "$bin" figure gain -v course -v jaguar --units furlongs
status 1 compare_not_applicable "$bin" figure elevation -v jaguar -v course
# the comparison report: what changed, every scalar with its change, verdicts, figures
sed 's/^ride_rate = 2364.0 lb\/ft/ride_rate = 1800 lb\/ft/; s/^title = .*/title = Softer front/' jag.ini > soft.ini
check compare_report "$bin" report -v jaguar -v soft.ini -o cmp --quiet
grep -q 'data-input="front.ride_rate">197 lb/in</td><td class="n" data-input="front.ride_rate">150 lb/in</td>' cmp/index.html \
  && ok || bad "the report names the changed input"
grep -q '<td>Hz</td><td class="n" data-key="bounce_freq_hz" data-side="base">1.157</td><td class="n"[^>]*>[0-9.]*</td><td class="n changed">-' cmp/index.html \
  && ok || bad "a softer front lowers the bounce frequency, with its change"
grep -q 'data-verdict="criterion_1"><td>Olley&#39;s criterion 1: [^<]*</td><td class="changed">fail</td><td class="changed">pass</td>' cmp/index.html \
  && ok || bad "Olley's first criterion passes with the softer front"
[ -s cmp/gain.png ] && [ -s cmp/elevation.png ] && ok || bad "the comparison report's figures"
grep -q 'data-input="body.wheelbase"' cmp/index.html && bad "an unchanged input is listed as changed" || ok
# The comparison report replaces only what flatride proves it wrote: its own earlier output
# (a manifest listing every file), never a user's directory.
check compare_report_rerun "$bin" report -v jaguar -v soft.ini -o cmp --quiet
grep -q '"format": "flatride-report"' cmp/manifest.json && ok || bad "comparison report manifest"
mkdir -p site && echo mine > site/index.html
status 1 compare_report_foreign_dir "$bin" report -v jaguar -v soft.ini -o site --quiet
[ "$(cat site/index.html)" = mine ] && ok || bad "a user's index.html was replaced by the comparison report"
# an item that fails for one vehicle is left out with its reason, as in a one-vehicle report
awk '/^\[front\]/{f=1} /^\[rear\]/{f=0} f && /^damping_ratio/ {$0="damping_ratio = 0"} {print}' jag.ini > nodamp.ini
check compare_report_item_fails "$bin" report -v jaguar -v nodamp.ini -o cmpfail --quiet
grep -q '<li><strong>RMS sprung acceleration, ISO 2631-1 weighted, and comfort verdict</strong> - 1958 Jaguar XK150S (nodamp.ini): RMS .*unbounded: damping ratio = 0' cmpfail/index.html \
  && [ -s cmpfail/gain.png ] && ok || bad "a failing item is left out with its reason, the rest is built"
# --sections, --skip (unknown ids refused before anything is written), --figures svg, --profile
status 2 compare_report_bad_skip "$bin" report -v jaguar -v soft.ini --skip bogus -o cmpbad --quiet
grep -q "skip: unknown section 'bogus'" err.txt && [ ! -e cmpbad ] && ok || bad "unknown --skip section: $(cat err.txt)"
status 2 compare_report_bad_sections "$bin" report -v jaguar -v soft.ini --sections pitch,nope -o cmpbad --quiet
grep -q "sections: unknown section 'nope'" err.txt && [ ! -e cmpbad ] && ok || bad "unknown --sections id: $(cat err.txt)"
check compare_report_sections_svg "$bin" report -v jaguar -v soft.ini --sections pitch,olley --figures svg -o cmpsvg --quiet
[ -s cmpsvg/elevation.svg ] && [ ! -e cmpsvg/elevation.png ] && [ ! -e cmpsvg/gain.svg ] && [ ! -e cmpsvg/gain.png ] \
  && ok || bad "--sections pitch,olley --figures svg: $(ls cmpsvg | tr '\n' ' ')"
head -c 200 cmpsvg/elevation.svg | grep -q "<svg" && grep -q 'src="elevation.svg"' cmpsvg/index.html \
  && ok || bad "the comparison's SVG figures"
grep -q 'id="changed"' cmpsvg/index.html && bad "--sections without params kept the inputs table" || ok
check compare_report_skip "$bin" report -v jaguar -v soft.ini --skip trans,params -o cmpskip --quiet
[ ! -e cmpskip/gain.png ] && [ -s cmpskip/elevation.png ] && ! grep -q 'id="changed"' cmpskip/index.html \
  && ok || bad "--skip trans,params: $(ls cmpskip | tr '\n' ' ')"
check compare_report_course "$bin" report -v jaguar -v soft.ini -o cmpcourse --quiet
check compare_report_review "$bin" report -v jaguar -v soft.ini --profile review -o cmpreview --quiet
grep -q 'data-key="course_' cmpcourse/index.html && ! grep -q 'data-key="course_' cmpreview/index.html \
  && ok || bad "--profile review leaves the course's own numbers out of the comparison"
grep -q "(slide" cmpcourse/index.html && ! grep -q "(slide" cmpreview/index.html \
  && ok || bad "--profile review leaves the slide references out of the comparison"
status 2 report_three "$bin" report -v jaguar -v mustang -v clio -o r
status 2 report_two_slides "$bin" report -v jaguar -v mustang --template slides -o r

echo "study_cli: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
