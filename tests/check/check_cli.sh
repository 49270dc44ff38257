#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# `flatride check` from the command line: vehicle files, a missing baseline, --strict with
# another renderer, and two updates of one manifest at once. Uses the 6 figures of slide28
# (and a vehicle file) to stay quick.
#
# usage: check_cli.sh FLATRIDE
set -u
bin=${1:?usage: check_cli.sh FLATRIDE}
bin=$(cd "$(dirname "$bin")" && pwd)/$(basename "$bin")
work=$(mktemp -d "${TMPDIR:-/tmp}/flatride-checkcli.XXXXXX")
trap 'rm -rf "$work"' EXIT
cd "$work" || exit 1
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
ok() { echo "ok: $*"; }

# expect RC DESC CMD...: CMD exits RC; its output is in out.txt and err.txt.
expect() {
  local want=$1 desc=$2
  shift 2
  "$@" >out.txt 2>err.txt
  local rc=$?
  if [ "$rc" = "$want" ]; then ok "$desc"; else
    fail "$desc: exit $rc, expected $want"; cat out.txt err.txt
  fi
}

# A vehicle file is accepted by -v (path or *.ini), recorded under its name and checked.
"$bin" vehicle show slide28 | sed 's/^name = .*/name = mycar/' >mycar.ini
expect 0 "check --update -v mycar.ini" "$bin" check --update --manifest m.json -v mycar.ini -o o1
grep -q '"vehicle": "mycar"' m.json || fail "mycar entries recorded"
expect 0 "check --strict -v ./mycar.ini" "$bin" check --strict --manifest m.json -v ./mycar.ini -o o2
grep -q "figures match (pixels compared)" out.txt || fail "summary says pixels compared"
expect 2 "-v with an unknown bare name is a usage error" "$bin" check -v no-such-car
grep -q "no such built-in vehicle" err.txt || fail "message names the problem"

# A baseline directory that is missing or empty is an error, not a pass that compared nothing.
expect 1 "check --baseline /nonexistent/typo" "$bin" check --manifest m.json -v mycar.ini \
  --baseline /nonexistent/typo -o o3
grep -q "no such baseline directory" err.txt || fail "missing baseline named"
mkdir empty
expect 1 "check --baseline EMPTY" "$bin" check --manifest m.json -v mycar.ini --baseline empty -o o3
grep -q "holds no PNG" err.txt || fail "empty baseline named"

# Another renderer: the display lists decide, the summary says the pixels were not
# compared, and --strict fails.
sed 's/"renderer": ".*"/"renderer": "some other renderer"/' m.json >other.json
expect 0 "other renderer: passes on display lists" "$bin" check --manifest other.json -v mycar.ini -o o4
grep -q "pixels not compared" out.txt || fail "summary says pixels not compared"
grep -q "^check: 0 match" out.txt || fail "unchecked figures are not counted as matches"
expect 1 "other renderer: --strict fails" "$bin" check --strict --manifest other.json -v mycar.ini -o o4

# Two updates of one manifest: while one holds the lock, a second is refused with a clear
# message and the manifest is left as it was.
cp m.json before.json
flock . sleep 3 &
holder=$!
sleep 0.5
expect 1 "a second concurrent update is refused" "$bin" check --update --manifest m.json -v slide28 -o o5
grep -q "another 'flatride check --update'" err.txt || fail "refusal names the other update"
cmp -s m.json before.json || fail "the manifest is untouched by the refused update"
wait "$holder"
# A real race: either both finish (then both vehicles are recorded) or one is refused.
"$bin" check --update --manifest m.json -v slide28 -o o6 >a.out 2>a.err &
pa=$!
"$bin" check --update --manifest m.json -v mycar.ini -o o7 >b.out 2>b.err
rb=$?
wait "$pa"
ra=$?
if [ "$ra" = 0 ] && [ "$rb" = 0 ]; then
  grep -q '"vehicle": "slide28"' m.json && grep -q '"vehicle": "mycar"' m.json &&
    ok "racing updates: both recorded" || fail "racing updates lost entries"
elif grep -q "another" a.err b.err; then
  ok "racing updates: one refused with a message"
else
  fail "racing updates: exits $ra/$rb"; cat a.err b.err
fi
# A baseline PNG of another size: the message and the diff page give both sizes (no RMS or
# SSIM was computed, so none is shown). The manifest's pixel hash is changed so that the
# baseline is consulted on this renderer too.
mkdir sz && echo "figure gain -v course --width 400 --height 300" >sz/list.txt
expect 0 "check --update --baseline" "$bin" check --list sz/list.txt --update --baseline sz/bl -o sz/o1
png=$(ls sz/bl/*.png)
"$bin" figure gain -v course --width 320 --height 200 -o "$png"
sed -i 's/"pixel_sha256": "[0-9a-f]*"/"pixel_sha256": "0000000000000000000000000000000000000000000000000000000000000000"/' sz/list.json
expect 1 "a baseline of another size" "$bin" check --list sz/list.txt --baseline sz/bl -o sz/o2
grep -q "(baseline image 320x200, new image 400x300: sizes differ)" out.txt \
  || fail "wrong-size baseline names the two sizes: $(cat out.txt)"
grep -q "rms 0" out.txt && fail "wrong-size baseline reports numbers it did not compute"
grep -q "the baseline image is 320x200, the new image 400x300" sz/o2/index.html \
  || fail "the diff page names the two sizes"
exit $((fails > 0))
