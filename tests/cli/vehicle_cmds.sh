#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# flatride vehicle show FILE (a user's file normalised, loadable again to the same text),
# vehicle check FILE (warnings, derived values, models; exit 0 when it loads, 1 when not) and
# vehicle keys --format json (every key of the text listing, valid JSON); --quiet silences
# the warnings of data, batch and sweep.
#
# usage: vehicle_cmds.sh FLATRIDE
set -u
bin=$1
work=$(mktemp -d "${TMPDIR:-/tmp}/flatride-vehicle.XXXXXX")
trap 'rm -rf "$work"' EXIT
cd "$work"
failed=0
bad() { failed=$((failed + 1)); echo "FAIL: $*"; }

"$bin" vehicle show jaguar | sed 's/^name = .*/name = mycar/' >mycar.ini
"$bin" vehicle show mycar.ini >norm.ini || bad "vehicle show FILE"
grep -q '^name = mycar' norm.ini || bad "vehicle show FILE did not print the file's vehicle"
"$bin" vehicle show norm.ini >norm2.ini || bad "vehicle show of the normalised file"
cmp -s norm.ini norm2.ini || bad "normalising twice changes the text"

"$bin" vehicle check mycar.ini >check.txt || bad "vehicle check of a good file failed"
grep -q "0 warnings" check.txt || bad "check: $(head -1 check.txt)"
grep -q "front.spring_rate" check.txt || bad "check lists no derived spring rate"
grep -q "quarter car *yes" check.txt || bad "check: no quarter car line"
sed 's/^cg_height = .*/cg_height = 90 in/' mycar.ini >tall.ini
"$bin" vehicle check tall.ini >tall.txt || bad "a file with a warning failed the check"
grep -q "1 warning" tall.txt && grep -q "cg_height" tall.txt || bad "check: no warning: $(cat tall.txt)"
# --quiet: the warning goes, the output stays
"$bin" data frequencies -v tall.ini >loud.csv 2>loud.err
grep -q "warning: .*cg_height" loud.err || bad "no warning without --quiet"
"$bin" data frequencies -v tall.ini --quiet >quiet.csv 2>quiet.err
[ ! -s quiet.err ] || bad "data --quiet: $(cat quiet.err)"
cmp -s loud.csv quiet.csv || bad "--quiet changed the data"
printf 'data frequencies -v tall.ini -o b.csv\n' >jobs.txt
"$bin" batch --quiet jobs.txt 2>quiet.err && [ ! -s quiet.err ] || bad "batch --quiet: $(cat quiet.err)"
"$bin" sweep front.ride_rate=20..40kN/m:3 --metric pitch_freq_hz -v tall.ini -q -o s.csv 2>quiet.err &&
    [ ! -s quiet.err ] || bad "sweep -q: $(cat quiet.err)"
printf '[vehicle]\nname = x\n[body]\nsprung_mass = -3 kg\n' >broken.ini
"$bin" vehicle check broken.ini >out.txt 2>err.txt
rc=$?
[ $rc -eq 1 ] || bad "broken file: exit $rc, want 1"
[ "$(wc -l <err.txt)" -eq 1 ] && grep -q "^flatride: broken.ini:" err.txt || bad "broken: $(cat err.txt)"
[ ! -s out.txt ] || bad "broken file: output on stdout"
"$bin" vehicle chek mycar.ini 2>/dev/null
[ $? -eq 2 ] || bad "vehicle chek: not a usage error"

"$bin" vehicle keys --format json >keys.json || bad "vehicle keys --format json"
python3 - keys.json <<'PY' || bad "keys JSON"
import json, sys
keys = json.load(open(sys.argv[1]))
assert all({"section", "key", "type", "default", "meaning"} <= set(k) for k in keys), keys[0]
print(len(keys), "keys")
PY
text_keys=$("$bin" vehicle keys | grep -c '^  [a-z]')
json_keys=$(python3 -c 'import json,sys; print(len(json.load(open(sys.argv[1]))))' keys.json)
[ "$text_keys" = "$json_keys" ] || bad "keys: $text_keys in text, $json_keys in JSON"
"$bin" vehicle keys | head -1 | grep -q "DEFAULT *MEANING" || bad "keys: no DEFAULT/MEANING columns"

[ $failed -eq 0 ] || { echo "$failed failed"; exit 1; }
echo "vehicle commands: all passed"
