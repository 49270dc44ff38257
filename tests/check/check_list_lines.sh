#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Check lists as CI uses them: lines that write PDF and SVG (-o x.pdf, --format svg), data
# lines, lines comparing several vehicles, "did you mean" in a line; the summary counting what
# was compared; --junit and --json read back by a parser; -k selecting by name; a renderer
# change named by the component that differs; an installed flatride checking its own
# catalogue from outside the source tree.
#
# usage: check_list_lines.sh FLATRIDE SOURCE_DIR
set -u
bin=${1:?usage: check_list_lines.sh FLATRIDE SOURCE_DIR}
bin=$(cd "$(dirname "$bin")" && pwd)/$(basename "$bin")
src=$(cd "${2:?}" && pwd)
work=$(mktemp -d "${TMPDIR:-/tmp}/flatride-lines.XXXXXX")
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
have_python=0
command -v python3 >/dev/null && have_python=1

"$bin" vehicle show course | sed 's/^name = .*/name = mycar/' >mycar.ini
cat >checks.txt <<'LIST'
figure gain -v mycar.ini --width 400 --height 300 -o gain.pdf
figure modes -v jaguar --format svg --width 480 --height 320
figure gain -v mycar.ini -v course --width 400 --height 300
data bounce-pitch -v jaguar --format json
data gain -v mycar.ini -o gain.csv
LIST
expect 0 "record PDF, SVG, compare and data lines" "$bin" check --list checks.txt --update --baseline base -o out
[ "$(ls base/*.png | wc -l)" = 3 ] || fail "three baselines (data lines draw nothing): $(ls base)"
grep -q '"invocation": "data bounce-pitch -v jaguar --format json"' checks.json || fail "data line recorded"
grep -q '"vehicle": "mycar+course"' checks.json || fail "compare line names both vehicles"
expect 0 "check them strictly" "$bin" check --list checks.txt --strict -o out --junit out/junit.xml --json out/results.json
# the diff page is an output of its own: a report file may not take its place
cp out/index.html page-before.html
cp out.txt strict-out.txt
for opt in --junit --json; do
  expect 2 "$opt onto the diff page is refused" "$bin" check --list checks.txt -o out/ "$opt" out/index.html
  grep -q "choose another $opt" err.txt || fail "$opt onto the diff page: names the option: $(cat err.txt)"
done
cmp -s page-before.html out/index.html || fail "the refused runs left the diff page as it was"
cp strict-out.txt out.txt # the strict run's output, which the checks below read
grep -q "check: 5 of 5 figures match (pixels compared), 2 of them data lines" out.txt || fail "summary: $(cat out.txt)"
ls out/gain--mycar--*.pdf >/dev/null 2>&1 || fail "the PDF line's PDF is written beside the page"
ls out/modes--jaguar--*.svg >/dev/null 2>&1 || fail "the SVG line's SVG is written beside the page"
head -c 5 out/gain--mycar--*.pdf | grep -q '%PDF-' || fail "a PDF"
grep -q '<svg' out/modes--jaguar--*.svg || fail "an SVG"
[ -e gain.pdf ] && fail "the line's own -o file is not written by the check"
if [ $have_python = 1 ]; then
  python3 "$src/tests/check/junit_gate.py" out/junit.xml >gate.txt || fail "the CI gate passes: $(cat gate.txt)"
  printf '<testsuites tests="1"><testsuite/></testsuites>' >bad.xml
  python3 "$src/tests/check/junit_gate.py" bad.xml >gate.txt && fail "the gate refuses counts that disagree"
  python3 "$src/tests/check/junit_gate.py" missing.xml >gate.txt && fail "the gate refuses a missing file"
fi

# an edited vehicle: the PDF line, the compare line and the data line change; the SVG does not
sed -i 's/^spring_rate = .*/spring_rate = 150 lb\/in/' mycar.ini
expect 1 "an edited vehicle" "$bin" check --list checks.txt --baseline base -o out --junit out/junit.xml --json out/results.json
grep -q "checks.txt:1: gain (mycar): input changed, figure changed" out.txt || fail "PDF line: $(cat out.txt)"
grep -q "checks.txt:3: gain (mycar+course): input changed, figure changed" out.txt || fail "compare line: $(cat out.txt)"
grep -q "checks.txt:5: gain (mycar): input changed, figure changed: mycar.ini .*the figure: data changed" out.txt ||
  fail "data line: $(cat out.txt)"
grep -q "check: 2 of 5 figures match (pixels compared for 3 of 3), 2 data lines, 3 input changed" out.txt ||
  fail "summary: $(tail -1 out.txt)"
if [ $have_python = 1 ]; then
  python3 - out/junit.xml out/results.json <<'PY' || fail "JUnit/JSON contents"
import json, sys, xml.etree.ElementTree as ET
root = ET.parse(sys.argv[1]).getroot()
assert root.tag == "testsuites" and root.get("tests") == "5" and root.get("failures") == "3", root.attrib
cases = root.findall("./testsuite/testcase")
assert len(cases) == 5, len(cases)
failed = [c for c in cases if c.find("failure") is not None]
assert len(failed) == 3
for c in failed:
    f = c.find("failure")
    assert f.get("type") == "input changed", f.attrib
    assert "diff page: out/index.html#r" in f.text, f.text
    assert c.get("file") == "checks.txt" and c.get("line") in ("1", "3", "5"), c.attrib
r = json.load(open(sys.argv[2]))
assert r["format"] == "flatride-check-results"
assert r["counts"]["input_changed"] == 3 and r["counts"]["match"] == 2, r["counts"]
svg = r["figures"]["figure modes -v jaguar --format svg --width 480 --height 320"]
assert svg["status"] == "passed" and svg["result_image"].endswith(".png"), svg
pdf = r["figures"]["figure gain -v mycar.ini --width 400 --height 300 -o gain.pdf"]
assert pdf["status"] == "failed" and pdf["baseline_image"] and pdf["diff_image"], pdf
PY
  python3 "$src/tests/check/junit_gate.py" out/junit.xml >gate.txt && fail "the CI gate fails on failures: $(cat gate.txt)"
  grep -q "5 testcases, 3 failed or erred" gate.txt || fail "gate: $(cat gate.txt)"
  grep -q "diff page: out/index.html#r" gate.txt || fail "gate names the diff page: $(cat gate.txt)"
fi
cp checks.json checks.recorded

# -k: only the lines it names; an update keeps the others as recorded
expect 0 "-k selects the SVG line" "$bin" check --list checks.txt -k 'modes' -o out
grep -q "check: 1 of 1 figures match" out.txt || fail "-k modes: $(cat out.txt)"
expect 0 "-k with a glob" "$bin" check --list checks.txt -k 'data bounce*' -o out
grep -q "check: 1 of 1 figures match" out.txt || fail "-k glob: $(cat out.txt)"
expect 2 "-k that matches nothing" "$bin" check --list checks.txt -k no-such -o out
grep -q "no figure matches" err.txt || fail "-k no match: $(cat err.txt)"
expect 0 "update one line with -k" "$bin" check --list checks.txt --update -k 'data gain' -o out
cmp -s checks.json checks.recorded && fail "the selected line is recorded again"
[ "$(diff checks.recorded checks.json | grep -c '^[<>]')" -le 4 ] || fail "only the data line changes: $(diff checks.recorded checks.json)"

# "did you mean" for names, as on the command line
printf 'figure gian -v jaguar\n' >typo1.txt
expect 2 "misspelt figure" "$bin" check --list typo1.txt -o out
grep -q "typo1.txt:1: unknown figure 'gian' (did you mean 'gain'?)" err.txt || fail "$(cat err.txt)"
printf 'figur gain\n' >typo2.txt
expect 2 "misspelt command" "$bin" check --list typo2.txt -o out
grep -q "typo2.txt:1: 'figur': .*(did you mean 'figure'?)" err.txt || fail "$(cat err.txt)"
printf 'figure frequencies\n' >typo3.txt
expect 2 "a table on a figure line" "$bin" check --list typo3.txt -o out
grep -q "typo3.txt:1: 'frequencies' is a table: check it with a 'data frequencies' line" err.txt || fail "$(cat err.txt)"
printf 'figure gain -v jaguar -v course -o x.svg\n' >typo4.txt
expect 2 "compared vehicles as SVG" "$bin" check --list typo4.txt -o out
grep -q "typo4.txt:1: comparing vehicles draws PNG only" err.txt || fail "$(cat err.txt)"
printf 'figure gain -o x.gif\n' >typo5.txt
expect 2 "an unknown extension" "$bin" check --list typo5.txt -o out
grep -q "typo5.txt:1: .*png|svg|pdf" err.txt || fail "$(cat err.txt)"

# no output of the run may replace a vehicle file that a compare line reads
cp mycar.ini second.ini
printf 'figure gain -v mycar.ini -v second.ini\n' >two.txt
expect 2 "--junit over a compared line's second vehicle" "$bin" check --list two.txt --update --junit second.ini -o out
grep -q "refusing to overwrite" err.txt || fail "$(cat err.txt)"
cmp -s mycar.ini second.ini || fail "second.ini was overwritten"

# another renderer: the component that differs is named, not both fingerprints
"$bin" vehicle show course | sed 's/^name = .*/name = mycar/' >mycar.ini
"$bin" check --list checks.txt --update -o out >/dev/null 2>&1
sed 's/\("renderer": "[^"]*\)Mesa \([0-9.]*\)/\1Mesa 99.1.0/' checks.json >other.json
grep -q 'Mesa 99.1.0' other.json || fail "test set-up: no Mesa version in the fingerprint"
expect 0 "another Mesa" "$bin" check --list checks.txt --manifest other.json -o out
grep -q "renderer differs from the manifest's (Mesa 99.1.0 vs [0-9.]*)" out.txt || fail "component named: $(cat out.txt)"
[ "$(grep -c 'probe ' out.txt)" = 0 ] || fail "no full fingerprint printed: $(cat out.txt)"

# an installed flatride, run outside the source tree, checks its catalogue with the manifest
# installed beside its fonts
if cmake --install "$(dirname "$(dirname "$(dirname "$bin")")")" --prefix "$work/prefix" >install.log 2>&1; then
  [ -f prefix/share/flatride/figures.json ] || fail "the manifest is installed under share/flatride"
  mkdir elsewhere && cd elsewhere || exit 1
  expect 0 "installed check from another directory" "$work/prefix/bin/flatride" check -v course -k gain -o "$work/inst-out"
  grep -q "of .* figures match" out.txt || fail "installed check: $(cat out.txt err.txt)"
  cd "$work" || exit 1
  rm prefix/share/flatride/figures.json
  (cd elsewhere && "$work/prefix/bin/flatride" check -o "$work/inst-out" >out.txt 2>err.txt)
  [ $? = 1 ] || fail "no manifest anywhere fails"
  grep -q "pass --manifest FILE" elsewhere/err.txt || fail "says what to pass: $(cat elsewhere/err.txt)"
else
  fail "cmake --install: $(cat install.log)"
fi
exit $((fails > 0))
