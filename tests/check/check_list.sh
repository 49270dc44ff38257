#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# A user's check list end to end: figure lines with a vehicle file, --set and sizes, recorded
# with baselines, checked strictly, an edited vehicle file reported as "input changed" (and
# whether the figure changed with it, shown beside its baseline), a
# figure that really changed (same recorded input) failing with a diff page that shows the
# baseline, and bad lists refused with file:line.
#
# usage: check_list.sh FLATRIDE
set -u
bin=${1:?usage: check_list.sh FLATRIDE}
bin=$(cd "$(dirname "$bin")" && pwd)/$(basename "$bin")
work=$(mktemp -d "${TMPDIR:-/tmp}/flatride-checklist.XXXXXX")
trap 'rm -rf "$work"' EXIT
cd "$work" || exit 1
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
ok() { echo "ok: $*"; }
expect() {
  local want=$1 desc=$2
  shift 2
  "$@" >out.txt 2>err.txt
  local rc=$?
  if [ "$rc" = "$want" ]; then ok "$desc"; else
    fail "$desc: exit $rc, expected $want"; cat out.txt err.txt
  fi
}

mkdir cars
"$bin" vehicle show course | sed 's/^name = .*/name = mycar/' >cars/mycar.ini
cat >checks.txt <<'LIST'
# figures of my car under CI
figure gain -v cars/mycar.ini --set damping_ratio=0.25 --width 800 --height 500
figure step-quarter   -v cars/mycar.ini   --width 640 --height 400
figure contact-unsprung -v slide28 --width 400 --height 300
LIST

expect 0 "record the list with baselines" "$bin" check --list checks.txt --update --baseline base -o out
[ -f checks.json ] || fail "the list's manifest is checks.json beside it"
grep -q '"invocation": "figure step-quarter -v cars/mycar.ini --width 640 --height 400"' checks.json ||
  fail "the line is recorded normalised"
grep -q '"input": "cars/mycar.ini"' checks.json || fail "the vehicle file is recorded"
grep -q "\"input_sha256\": \"$(sha256sum cars/mycar.ini | cut -c1-64)\"" checks.json ||
  fail "its sha256 is recorded"
grep -q '"width": 800' checks.json || fail "the line's size is used"
[ "$(ls base/*.png | wc -l)" = 3 ] || fail "three baseline PNGs written"
expect 0 "check --strict passes with pixels compared" "$bin" check --list checks.txt --strict -o out
grep -q "3 of 3 figures match (pixels compared)" out.txt || fail "summary: $(cat out.txt)"

# An edited vehicle file is an input change, not a plot regression.
cp cars/mycar.ini mycar.orig
sed -i 's/^damping_ratio = .*/damping_ratio = 0.45/' cars/mycar.ini
expect 1 "edited vehicle file fails" "$bin" check --list checks.txt --baseline base -o out
grep -q "checks.txt:3: step-quarter (mycar): input changed, figure changed: cars/mycar.ini" out.txt ||
  fail "reported as input changed, with the figure changed: $(cat out.txt)"
# line 2 sets the damping ratio itself: the edit does not reach its figure
grep -q "checks.txt:2: gain (mycar): input changed, figure unchanged: cars/mycar.ini" out.txt ||
  fail "reported as input changed, figure unchanged: $(cat out.txt)"
grep -q "checks.txt:[0-9]: [a-z-]* (mycar): [dp]" out.txt && fail "an input change is not called a plot regression"
grep -q "check: 1 of 3 figures match (pixels compared for 3 of 3), 2 input changed" out.txt ||
  fail "the summary counts what it compared: $(tail -1 out.txt)"
# the page shows the baseline beside the new image for both, and the diff of the changed one
grep -q 'step-quarter--mycar--[0-9a-f]*\.baseline\.png' out/index.html || fail "input change: page shows the baseline"
grep -q 'step-quarter--mycar--[0-9a-f]*\.diff\.png' out/index.html || fail "input change: page shows the diff"
grep -q 'gain--mycar--[0-9a-f]*\.baseline\.png' out/index.html || fail "unchanged figure: page shows the baseline"

# The same edit with the manifest claiming the file is unchanged stands for a change in the
# code: the figure fails as changed data and pixels, with a diff page showing the baseline.
new=$(sha256sum cars/mycar.ini | cut -c1-64)
sed -i "s/\"input_sha256\": \"[0-9a-f]*\"/\"input_sha256\": \"$new\"/" checks.json
expect 1 "changed figure fails" "$bin" check --list checks.txt --baseline base -o out
grep -q "checks.txt:3: step-quarter (mycar): data changed and pixels changed" out.txt ||
  fail "named as a data and pixel change: $(cat out.txt)"
grep -q 'step-quarter--mycar--[0-9a-f]*\.baseline\.png' out/index.html || fail "page shows the baseline"
grep -q 'step-quarter--mycar--[0-9a-f]*\.diff\.png' out/index.html || fail "page shows the diff"
ls out/step-quarter--mycar--*.diff.png >/dev/null 2>&1 || fail "diff image written"
grep -q 'figure step-quarter -v cars/mycar.ini' out/index.html || fail "page names the line"

# Another renderer: the display lists decide (and catch the change), --strict asks for pixels.
cp mycar.orig cars/mycar.ini
"$bin" check --list checks.txt --update -o out >/dev/null
sed 's/"renderer": ".*"/"renderer": "another renderer"/' checks.json >other.json
expect 0 "other renderer passes on display lists" "$bin" check --list checks.txt --manifest other.json -o out
grep -q "3 pixels not compared" out.txt || fail "says the pixels were not compared: $(cat out.txt)"
expect 1 "other renderer with --strict fails" "$bin" check --list checks.txt --manifest other.json --strict -o out

# A removed line is reported; bad lines are refused with file:line.
grep -v slide28 checks.txt >short.txt
expect 1 "a line missing from the list" "$bin" check --list short.txt --manifest checks.json -o out
grep -q "not in the check list" out.txt || fail "missing line named"
printf 'figure gain --outptu x.png\n' >bad1.txt
expect 2 "unknown option in a line" "$bin" check --list bad1.txt -o out
grep -q "bad1.txt:1:" err.txt || fail "bad option located: $(cat err.txt)"
printf '\nfigure no-such-figure\n' >bad2.txt
expect 2 "unknown figure" "$bin" check --list bad2.txt -o out
grep -q "bad2.txt:2: unknown figure" err.txt || fail "unknown figure located: $(cat err.txt)"
printf 'figure gain -v cars/none.ini\n' >bad3.txt
expect 1 "missing vehicle file" "$bin" check --list bad3.txt -o out
grep -q "bad3.txt:1: cars/none.ini: no such vehicle file" err.txt || fail "$(cat err.txt)"
printf 'report gain\n' >bad4.txt
expect 2 "a line of another command" "$bin" check --list bad4.txt -o out
grep -q "bad4.txt:1: 'report': a check-list line is a 'figure NAME \[options\]' or 'data NAME \[options\]' command" err.txt ||
  fail "other command: $(cat err.txt)"
printf '# nothing\n' >empty.txt
expect 1 "a list without figures" "$bin" check --list empty.txt -o out
expect 2 "-v with --list" "$bin" check --list checks.txt -v course -o out

# A -v word means what it means on the command line (one rule, fr_vehicle_spec_is_file): an
# upper-case .INI and an existing file without an extension are vehicle files, so their
# sha256 is recorded and an edit reads "input changed", not "data changed".
"$bin" vehicle show course | sed 's/^name = .*/name = upper/' >CAR.INI
"$bin" vehicle show course | sed 's/^name = .*/name = bare/' >carfile
printf 'figure gain -v CAR.INI\nfigure gain -v carfile\n' >words.txt
expect 0 "record vehicle words" "$bin" check --list words.txt --update -o out
for f in CAR.INI carfile; do
  grep -q "\"input\": \"$f\"" words.json || fail "$f recorded as the line's input"
  grep -q "\"input_sha256\": \"$(sha256sum $f | cut -c1-64)\"" words.json || fail "$f hashed"
done
sed -i 's/^damping_ratio = .*/damping_ratio = 0.45/' CAR.INI carfile
expect 1 "edited CAR.INI and carfile fail" "$bin" check --list words.txt -o out
grep -q "words.txt:1: gain (upper): input changed, figure changed: CAR.INI" out.txt || fail "CAR.INI: $(cat out.txt)"
grep -q "words.txt:2: gain (bare): input changed, figure changed: carfile" out.txt || fail "carfile: $(cat out.txt)"

# A byte order mark (Windows editors) before the first line is read as in a batch file.
printf '\xef\xbb\xbffigure contact-unsprung -v slide28 --width 400 --height 300\r\n' >bom.txt
expect 0 "a list with a byte order mark" "$bin" check --list bom.txt --update -o out
grep -q '"invocation": "figure contact-unsprung -v slide28 --width 400 --height 300"' bom.json ||
  fail "the BOM is not part of the line"

# Write, read back, write again: an --update with nothing changed rewrites the same bytes.
printf '%s\n' 'figure gain -v course --set "vehicle.title=A \"quoted\" car" --width 500 --height 300' \
  "figure modes -v 'jaguar'" >again.txt
expect 0 "record a list" "$bin" check --list again.txt --update -o out
cp again.json again.first
expect 0 "record it again" "$bin" check --list again.txt --update -o out
cmp -s again.first again.json || fail "a second --update changed the manifest: $(diff again.first again.json | head -5)"
exit $((fails > 0))
