#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# flatride never deletes or replaces what it cannot prove it wrote: a report directory is
# replaced only when its manifest is flatride's and lists every file in it; stale temporaries
# are removed only when they carry flatride's marker and no running process holds them.
# Also: stdout write errors fail the command, and a file-size limit is a write error.
#
# usage: output_safety.sh FLATRIDE
set -u
bin=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
work=$(mktemp -d "${TMPDIR:-/tmp}/flatride-safety.XXXXXX")
holder=""
cleanup() {
  if [ -n "$holder" ]; then kill "$holder" 2>/dev/null; wait "$holder" 2>/dev/null; fi
  rm -rf "$work"
}
trap cleanup EXIT
cd "$work"
passed=0
failed=0
ok() { passed=$((passed + 1)); }
bad() { failed=$((failed + 1)); echo "FAIL: $*"; }
tree_sum() { (cd "$1" && find . -print0 | sort -z | xargs -0 -r -n 64 sh -c 'for f; do if [ -f "$f" ]; then sha256sum "$f"; else echo "dir $f"; fi; done' _); }

# refuse DESC DIR: `report -o DIR` must fail with exit 1, one stderr line naming DIR, and leave
# DIR exactly as it was.
refuse() {
  local desc=$1 dir=$2 before after rc
  before=$(tree_sum "$dir")
  "$bin" report -q -o "$dir" >stdout.txt 2>stderr.txt
  rc=$?
  after=$(tree_sum "$dir")
  if [ "$rc" != 1 ]; then bad "$desc: exit $rc, expected 1: $(head -c 300 stderr.txt)"; return; fi
  if [ "$(wc -l <stderr.txt)" != 1 ]; then bad "$desc: stderr has $(wc -l <stderr.txt) lines"; return; fi
  if ! grep -qF -- "$dir" stderr.txt; then bad "$desc: message does not name $dir: $(cat stderr.txt)"; return; fi
  if [ "$before" != "$after" ]; then bad "$desc: the directory changed"; return; fi
  ok
}

# ---- report -o over directories that are not flatride's
mkdir ext && echo '{"manifest_version": 3, "name": "my extension"}' >ext/manifest.json && echo 'x()' >ext/background.js
refuse "a web extension with a manifest.json" ext
mkdir -p files/sub && echo 1 >files/a.txt && echo 2 >files/sub/b.txt
refuse "a directory of user files" files
mkdir forged && printf '{"format": "flatride-report", "format_version": 1, "files": []}\n' >forged/manifest.json
echo keep >forged/thesis.tex
refuse "a manifest with flatride's key that does not list every file" forged
mkdir notjson && printf 'format flatride-report\n' >notjson/manifest.json
refuse "a manifest.json that is not JSON" notjson

# ---- a report flatride wrote is replaced; one a user added to is not
if "$bin" report -q -o rep >stdout.txt 2>stderr.txt; then ok; else bad "first report: $(cat stderr.txt)"; fi
grep -q '"format": "flatride-report"' rep/manifest.json && ok || bad "the report's manifest lacks the format key"
[ ! -e rep/.flatride-build ] && ok || bad "the build marker stayed in the finished report"
if "$bin" report -q -o rep >stdout.txt 2>stderr.txt; then ok; else bad "rebuilding a report over itself: $(cat stderr.txt)"; fi
echo "my notes" >rep/notes.txt
refuse "a report with a file the user added" rep
rm rep/notes.txt
ln -s /etc/passwd rep/figures/link.png
refuse "a report with a symlink inside" rep
rm rep/figures/link.png
mkdir empty
if "$bin" report -q -o empty --self-contained >stdout.txt 2>stderr.txt && [ -f empty/index.html ]; then ok; else bad "an empty directory is fine: $(cat stderr.txt)"; fi

# ---- stale build directories: only flatride's own (marker inside, unlocked) are removed
mkdir rep.tmp-backup && echo precious >rep.tmp-backup/data.txt          # the user's
mkdir rep.tmp-Ab12Cd                                                    # the user's, empty
mkdir rep.tmp-Pp5Cut && printf 'flatride report' >rep.tmp-Pp5Cut/.flatride-build  # marker cut short
mkdir rep.tmp-Nn4Usr && printf 'flatride report' >rep.tmp-Nn4Usr/.flatride-build \
  && echo mine >rep.tmp-Nn4Usr/notes.txt                                # not only the marker
mkdir rep.tmp-Zz9Yy8 && printf 'flatride report build directory (removed when the build ends)\n' >rep.tmp-Zz9Yy8/.flatride-build \
  && echo half >rep.tmp-Zz9Yy8/index.html                               # a killed build
cp -r rep rep.tmp-Qq7Rr6                                                # the user's copy of a report
cp -r rep rep.tmp-Kk3Old && printf 'flatride report build directory (removed when the build ends)\n' >rep.tmp-Kk3Old/.flatride-build  # an old report a killed swap left
mkdir rep.tmp-Busy01 && printf 'flatride report build directory (removed when the build ends)\n' >rep.tmp-Busy01/.flatride-build
if command -v flock >/dev/null; then
  (exec 9<rep.tmp-Busy01; flock 9; exec sleep 30) &
  holder=$!
  sleep 0.2
fi
if "$bin" report -q -o rep >stdout.txt 2>stderr.txt; then ok; else bad "report beside stale builds: $(cat stderr.txt)"; fi
[ "$(cat rep.tmp-backup/data.txt 2>/dev/null)" = precious ] && ok || bad "the user's rep.tmp-backup/ was removed"
[ -d rep.tmp-Ab12Cd ] && ok || bad "the user's empty rep.tmp-Ab12Cd/ was removed"
[ ! -e rep.tmp-Pp5Cut ] && ok || bad "a killed build's directory (marker cut short) was left"
[ "$(cat rep.tmp-Nn4Usr/notes.txt 2>/dev/null)" = mine ] && ok || bad "rep.tmp-Nn4Usr/ (a file beside a short marker) was removed"
[ ! -e rep.tmp-Zz9Yy8 ] && ok || bad "a killed build's directory (marker inside) was left"
[ "$(tree_sum rep.tmp-Qq7Rr6)" = "$(cd rep && tree_sum .)" ] 2>/dev/null && ok || bad "the user's finished report copy rep.tmp-Qq7Rr6/ was removed or changed"
[ ! -e rep.tmp-Kk3Old ] && ok || bad "the marked old report a killed swap left was not removed"
if [ -n "$holder" ]; then
  [ -d rep.tmp-Busy01 ] && ok || bad "a locked (running) build's directory was removed"
  kill "$holder" 2>/dev/null; wait "$holder" 2>/dev/null; holder=""
fi

# ---- stale temporaries of single files: only flatride's own, of a dead writer, unlocked
mkdir fig
sleep 0 & dead=$!; wait $dead
echo user >fig/.g.png.tmpAbCdEf                       # an older or foreign name: kept
echo user >fig/.g.png.tmp-backup1                     # the user's: kept
echo half >"fig/.g.png.tmp-flatride-$dead-Xy12Ab"     # a killed writer's: removed
echo busy >"fig/.g.png.tmp-flatride-$$-Xy12Ab"        # a live process's: kept
if "$bin" figure bench-gain --width 400 --height 300 -o fig/g.png 2>stderr.txt; then ok; else bad "figure beside stale temporaries: $(cat stderr.txt)"; fi
[ -f fig/.g.png.tmpAbCdEf ] && [ -f fig/.g.png.tmp-backup1 ] && ok || bad "a user's file that looks like a temporary was removed"
[ ! -e "fig/.g.png.tmp-flatride-$dead-Xy12Ab" ] && ok || bad "a killed figure's temporary was left"
[ -f "fig/.g.png.tmp-flatride-$$-Xy12Ab" ] && ok || bad "a live process's temporary was removed"

# ---- a killed check --update: its manifest temporary goes on the next run
cp "$(dirname "$0")/../bad/cli/fixtures/empty_manifest.json" m.json 2>/dev/null ||
  printf '{\n  "format": "flatride-figures",\n  "version": 1,\n  "renderer": "",\n  "figures": []\n}\n' >m.json
"$bin" check --update --manifest m.json -v course -o chk >/dev/null 2>&1 &
pid=$!
for _ in $(seq 50); do [ -n "$(find . -maxdepth 1 -name '.m.json.tmp*')" ] && break; sleep 0.05; done
kill -KILL "$pid" 2>/dev/null; wait "$pid" 2>/dev/null
[ -n "$(find . -maxdepth 1 -name '.m.json.tmp-flatride-*')" ] && ok || bad "setup: a killed check --update left no temporary"
if "$bin" check --update --manifest m.json -v course -o chk >stdout.txt 2>stderr.txt; then ok; else bad "check --update after a killed one: $(cat stderr.txt)"; fi
[ -z "$(find . -maxdepth 1 -name '.m.json.tmp*')" ] && ok || bad "check --update left the killed run's temporary: $(find . -maxdepth 1 -name '.m.json.tmp*')"

# ---- check -o DIR replaces its own page, never someone else's index.html
if "$bin" check --manifest m.json -v course -o chk >stdout.txt 2>stderr.txt; then ok; else bad "check over its own page: $(cat stderr.txt)"; fi
mkdir site && echo '<html>my site</html>' >site/index.html
"$bin" check --manifest m.json -v course -o site >stdout.txt 2>stderr.txt
rc=$?
[ "$rc" = 1 ] && grep -q "site/index.html" stderr.txt && [ "$(cat site/index.html)" = '<html>my site</html>' ] && [ "$(ls site)" = index.html ] && ok ||
  bad "check -o over a user's index.html: exit $rc: $(cat stderr.txt)"

# ---- a file-size limit is a write error (the process ignores SIGXFSZ itself)
mkdir lim
for args in "figure bench-gain -o lim/f.png" "data gain -v course --format json -o lim/g.json" \
            "check --update --manifest m.json -v course -o lim/chk"; do
  before=$(sha256sum m.json)
  bash -c 'ulimit -f 8; exec "$0" "$@"' "$bin" $args >stdout.txt 2>stderr.txt
  rc=$?
  if [ "$rc" = 1 ] && [ "$(wc -l <stderr.txt)" = 1 ] && grep -q "write failed: File too large" stderr.txt; then ok
  else bad "$args over ulimit -f: exit $rc: $(head -c 300 stderr.txt)"; fi
  left=$(find lim . -maxdepth 1 -name '.*.tmp*' ! -name '.g.png*')
  [ -z "$left" ] && ok || bad "$args over ulimit -f left $left"
  [ "$before" = "$(sha256sum m.json)" ] && ok || bad "$args over ulimit -f changed m.json"
done
[ ! -e lim/f.png ] && [ ! -e lim/g.json ] && ok || bad "a half file was left under ulimit -f"

# ---- the comparison report is built beside its directory and swapped in whole
if "$bin" report -q -v jaguar -v course -o cmp >stdout.txt 2>stderr.txt; then ok; else bad "comparison report: $(cat stderr.txt)"; fi
first=$(tree_sum cmp)
mkdir badtpl && echo '{{#never}}' >badtpl/compare.mustache
"$bin" report -q -v jaguar -v course -o cmp --templates badtpl >stdout.txt 2>stderr.txt
rc=$?
[ "$rc" = 1 ] && [ "$(tree_sum cmp)" = "$first" ] && ok || bad "a bad template changed the previous comparison (exit $rc)"
bash -c 'ulimit -f 64; exec "$0" "$@"' "$bin" report -q -v jaguar -v course -o cmp >stdout.txt 2>stderr.txt
rc=$?
[ "$rc" = 1 ] && grep -q "File too large" stderr.txt && [ "$(tree_sum cmp)" = "$first" ] && ok ||
  bad "ulimit -f changed the previous comparison (exit $rc): $(head -c 200 stderr.txt)"
"$bin" report -q -v jaguar -v course -o cmp >stdout.txt 2>stderr.txt &
pid=$!
for _ in $(seq 200); do [ -n "$(find . -maxdepth 1 -name 'cmp.tmp-*')" ] && break; sleep 0.01; done
kill -KILL "$pid" 2>/dev/null; wait "$pid" 2>/dev/null
[ "$(tree_sum cmp)" = "$first" ] && ok || bad "a killed comparison changed the previous one"
if "$bin" report -q -v jaguar -v course -o cmp >stdout.txt 2>stderr.txt; then ok; else bad "comparison after a killed one: $(cat stderr.txt)"; fi
[ -z "$(find . -maxdepth 1 -name 'cmp.tmp-*')" ] && ok || bad "the killed comparison's build was left: $(find . -maxdepth 1 -name 'cmp.tmp-*')"

# ---- modes: a replaced file keeps its own, new files and directories follow the umask
"$bin" data frequencies -o private.csv && chmod 600 private.csv && "$bin" data frequencies -o private.csv
[ "$(stat -c %a private.csv)" = 600 ] && ok || bad "a replaced 0600 file became $(stat -c %a private.csv)"
(umask 077 && "$bin" report -q -v course --self-contained -o rep077) 2>stderr.txt
[ "$(stat -c %a rep077 2>/dev/null)" = 700 ] && [ "$(stat -c %a rep077/index.html 2>/dev/null)" = 600 ] && ok ||
  bad "under umask 077 the report is $(stat -c %a rep077 rep077/index.html 2>&1 | tr '\n' ' ')"
mkdir rep700 && chmod 700 rep700 && "$bin" report -q -v course --self-contained -o rep700 2>stderr.txt
[ "$(stat -c %a rep700)" = 700 ] && ok || bad "an existing 0700 report directory became $(stat -c %a rep700)"
mkdir sgid && chmod 2775 sgid && "$bin" report -q -v course --self-contained -o sgid/rep 2>stderr.txt
[ -g sgid/rep ] && ok || bad "a report in a setgid directory lost the setgid bit ($(stat -c %a sgid/rep))"
mkdir -p deep && (umask 002 && "$bin" report -q -v course -o deep/rep) 2>stderr.txt
[ "$(stat -c %a deep/rep/figures 2>/dev/null)" = 775 ] && ok || bad "under umask 002 a report's figures/ is $(stat -c %a deep/rep/figures 2>&1)"

# ---- check --update writes a symlinked manifest through its link
cp m.json real-manifest.json && ln -s real-manifest.json linked.json
if "$bin" check --update --manifest linked.json -v course -o chk >stdout.txt 2>stderr.txt; then ok; else bad "check --update through a symlink: $(cat stderr.txt)"; fi
[ -L linked.json ] && grep -q '"figures": \[$' real-manifest.json && ok || bad "check --update replaced the symlinked manifest instead of writing through it"

# ... and locks the directory it writes in, not the link's
if command -v flock >/dev/null; then
  mkdir lockreal lockother && cp m.json lockreal/m.json && ln -s ../lockreal/m.json lockother/m.json
  (exec 9<lockreal; flock 9; exec sleep 20) &
  holder=$!
  sleep 0.3
  before=$(sha256sum <lockreal/m.json)
  "$bin" check --update --manifest lockother/m.json -v course -o chk >stdout.txt 2>stderr.txt
  rc=$?
  kill "$holder" 2>/dev/null; wait "$holder" 2>/dev/null; holder=""
  [ "$rc" = 1 ] && grep -q "another 'flatride check --update'" stderr.txt && [ "$before" = "$(sha256sum <lockreal/m.json)" ] && ok ||
    bad "check --update through a link while the target's directory is locked: exit $rc: $(cat stderr.txt)"
fi

# ---- no file flatride reads by itself may block: a FIFO in the program cache is skipped
mkdir pcache
FLATRIDE_CACHE_DIR=$PWD/pcache "$bin" figure bench-gain --width 300 --height 200 -o pc1.png 2>stderr.txt
for e in pcache/programs/*; do rm -f "$e" && mkfifo "$e"; done
timeout 30 env FLATRIDE_CACHE_DIR="$PWD/pcache" "$bin" figure bench-gain --width 300 --height 200 -o pc2.png 2>stderr.txt
rc=$?
[ "$rc" = 0 ] && [ -s pc2.png ] && ok || bad "a FIFO in the program cache: exit $rc (124: it hung): $(head -c 200 stderr.txt)"
mkdir fifopage && mkfifo fifopage/index.html
timeout 20 "$bin" check --manifest m.json -v course -o fifopage >stdout.txt 2>stderr.txt
rc=$?
[ "$rc" = 1 ] && grep -q "not a regular file" stderr.txt && ok || bad "a FIFO as check's index.html: exit $rc (124: it hung): $(head -c 200 stderr.txt)"

# ---- odd ways to start and odd names
ldso=$(readelf -l "$bin" 2>/dev/null | sed -n 's/.*interpreter: \(.*\)]$/\1/p')
if [ -n "$ldso" ] && [ -x "$ldso" ]; then
  "$ldso" "$bin" figure bench-gain --width 300 --height 200 -o ldso.png 2>stderr.txt
  rc=$?
  [ "$rc" = 0 ] && [ -s ldso.png ] && ok || bad "$ldso flatride figure: exit $rc: $(head -c 200 stderr.txt)"
fi
long=$(printf 'n%.0s' $(seq 246))
"$bin" data frequencies -o "$long.csv" 2>stderr.txt && [ -s "$long.csv" ] && ok || bad "a 250-byte output name: $(head -c 200 stderr.txt)"
"$bin" report -q -v course --self-contained -o "$long" 2>stderr.txt && [ -s "$long/index.html" ] && ok ||
  bad "a 246-byte report directory name: $(head -c 200 stderr.txt)"
ln -s rep reportlink
"$bin" report -q -o reportlink >stdout.txt 2>stderr.txt
rc=$?
[ "$rc" = 1 ] && grep -q "symbolic link" stderr.txt && ! grep -q "not a directory" stderr.txt && ok ||
  bad "report -o onto a symlink: exit $rc: $(cat stderr.txt)"
ln -s no-such-dir danglink
"$bin" check --manifest m.json -v course -o danglink >stdout.txt 2>stderr.txt
rc=$?
[ "$rc" = 1 ] && grep -q "symbolic link to nothing" stderr.txt && ok || bad "check -o a dangling symlink: exit $rc: $(cat stderr.txt)"
mkdir mnt
if mount -t tmpfs -o size=4m flatride-mnt mnt 2>/dev/null; then
  "$bin" report -q -v course --self-contained -o mnt >stdout.txt 2>stderr.txt
  rc=$?
  umount mnt
  [ "$rc" = 1 ] && grep -q "mount point" stderr.txt && grep -q "mnt/report" stderr.txt && ok ||
    bad "report -o an empty mount point: exit $rc: $(cat stderr.txt)"
fi

# ---- a killed report --self-contained -o - leaves nothing for good
mkdir stagetmp
TMPDIR=$PWD/stagetmp "$bin" report -v jaguar --self-contained -o - >page.html 2>/dev/null &
pid=$!
for _ in $(seq 300); do [ -n "$(ls -A stagetmp)" ] && break; sleep 0.01; done
kill -KILL "$pid" 2>/dev/null; wait "$pid" 2>/dev/null
[ -n "$(ls -A stagetmp)" ] && ok || bad "setup: the killed run left no staging directory"
TMPDIR=$PWD/stagetmp "$bin" report -q -v course --self-contained -o - >page.html 2>stderr.txt
[ -s page.html ] && [ -z "$(ls -A stagetmp)" ] && ok || bad "the next -o - run left the staging: $(ls -A stagetmp)"

# ---- Mesa's own shader cache says nothing on stderr
touch notadir
for env in "XDG_CACHE_HOME=$PWD/notadir" "XDG_CACHE_HOME=" "MESA_SHADER_CACHE_DIR=$PWD/notadir"; do
  env "$env" FLATRIDE_CACHE_DIR=off "$bin" figure bench-gain --width 300 --height 200 -o mesa.png 2>stderr.txt
  rc=$?
  [ "$rc" = 0 ] && [ ! -s stderr.txt ] && ok || bad "$env: exit $rc, stderr: $(head -c 200 stderr.txt)"
done

# ---- stdout write errors: exit 1 with one message
if [ -w /dev/full ]; then
  for args in "list" "vehicle show jaguar" "vehicle keys" "vehicle list" "--help" "--version" \
              "data frequencies" "figure --help" "report --help" "check --help" \
              "batch --help" "figure bench-gain --width 300 --height 200 -o -" \
              "report -q -v course --self-contained -o -"; do
    "$bin" $args >/dev/full 2>stderr.txt
    rc=$?
    if [ "$rc" = 1 ] && [ "$(wc -l <stderr.txt)" = 1 ] && grep -q "^flatride: stdout: write failed" stderr.txt; then ok
    else bad "$args > /dev/full: exit $rc: $(head -c 200 stderr.txt)"; fi
  done
fi

echo "output safety: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
