#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Data that scripts read directly: `data --tidy` (series in long form, one row per point with
# vehicle, series, x, y), `data --table NAME` (one table of several), the gain phase in
# radians (every export SI), and a sweep CSV whose first column is the plain id "point".
#
# usage: data_scripts.sh FLATRIDE
set -u
bin=$1
work=$(mktemp -d "${TMPDIR:-/tmp}/flatride-data.XXXXXX")
trap 'rm -rf "$work"' EXIT
cd "$work"
failed=0
bad() { failed=$((failed + 1)); echo "FAIL: $*"; }

"$bin" data gain --tidy >tidy.csv || bad "data gain --tidy"
"$bin" data gain --format json >gain.json || bad "data gain json"
python3 - tidy.csv gain.json <<'PY' || bad "tidy CSV does not match the JSON's series"
import csv, json, math, sys
rows = list(csv.reader(open(sys.argv[1], newline="")))
assert rows[0] == ["vehicle", "series", "x", "y", "x_name", "x_unit", "y_name", "y_unit"], rows[0]
series = json.load(open(sys.argv[2]))["series"]
want = [(s["label"], x, y) for s in series for x, y in zip(s["x"]["values"], s["y"]["values"])]
got = [(r[1], float(r[2]), float(r[3]) if r[3] else None) for r in rows[1:]]
assert len(got) == len(want), (len(got), len(want))
for (gl, gx, gy), (wl, wx, wy) in zip(got, want):
    assert gl == wl and gx == wx and gy == wy, (gl, gx, gy, wl, wx, wy)
assert all(len(r) == 8 for r in rows)
print(len(got), "rows")
PY
"$bin" data gain -v course -v jaguar --tidy >two.csv || bad "--tidy with two vehicles"
[ "$(cut -d, -f1 two.csv | sort -u | wc -l)" -eq 3 ] || bad "--tidy: not one vehicle column value per -v"

"$bin" data frequencies >all.csv || bad "data frequencies"
"$bin" data frequencies --table frequencies >one.csv || bad "--table frequencies"
awk 'BEGIN{RS=""} NR==1' all.csv | cmp -s - one.csv || bad "--table frequencies is not the first table"
"$bin" data frequencies --table damped_modes >dm.csv || bad "--table damped_modes"
grep -qxF "$(head -1 dm.csv)" all.csv || bad "--table damped_modes: header not in the full CSV"
for args in "--table nosuch" "--table frequencie" "--tidy" "--tidy --table frequencies" \
            "--table frequencies --format json"; do
    "$bin" data frequencies $args -o out.csv 2>err
    rc=$?
    [ $rc -eq 2 ] && [ "$(wc -l <err)" -eq 1 ] && [ ! -e out.csv ] || bad "$args: exit $rc: $(cat err)"
done
"$bin" data frequencies --table frequencie 2>&1 | grep -q "did you mean 'frequencies'" ||
    bad "--table: no suggestion"
"$bin" figure gain --tidy -o x.png 2>/dev/null && bad "figure took --tidy"

"$bin" data gain | head -1 | grep -q "road_phase_rad" || bad "gain phase is not in rad"
python3 - gain.json <<'PY' || bad "gain phase values are not radians"
import json, sys
for s in json.load(open(sys.argv[1]))["series"]:
    if "phase" in s["y"]["id"]:
        assert s["y"]["unit"] == "rad" and max(abs(v) for v in s["y"]["values"]) < 7, s["label"]
PY
"$bin" data ride-comfort --format json >rc.json || bad "data ride-comfort"
python3 - rc.json <<'PY' || bad "list-indexed metrics do not name their speed"
import json, sys
d = json.load(open(sys.argv[1]))
rows = d["tables"][0]["rows"]
for k in (1, 2):
    desc = d["scalar_info"]["iso_%d_weighted_rms_m_per_s2" % k]["description"]
    speed = float(desc.split("speeds entry %d = " % k)[1].split()[0])
    assert abs(speed - rows[k - 1][0]) < 1e-3 * rows[k - 1][0], (desc, rows[k - 1][0])
PY
"$bin" sweep front.ride_rate=20..40kN/m:3 --metric pitch_freq_hz -o s.csv || bad "sweep"
sed -n 2p s.csv | grep -q '^point,front.ride_rate' || bad "sweep header: $(sed -n 2p s.csv)"

[ $failed -eq 0 ] || { echo "$failed failed"; exit 1; }
echo "data for scripts: all passed"
