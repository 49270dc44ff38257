#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Batch files get a vehicle file's care (CRLF, byte order mark, first error stops, one
# location per message); built-in vehicle names win over same-named files unless the word
# looks like a path; '-o -' is stdout for every command that writes a file.
#
# usage: batch_names_stdout.sh FLATRIDE
set -u
bin=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
work=$(mktemp -d "${TMPDIR:-/tmp}/flatride-batch.XXXXXX")
trap 'rm -rf "$work"' EXIT
cd "$work"
passed=0
failed=0
ok() { passed=$((passed + 1)); }
bad() { failed=$((failed + 1)); echo "FAIL: $*"; }
locations() { grep -oE '[^ :]+:[0-9]+:' "$1" | wc -l; }
small="--width 300 --height 200"

# ---- CRLF and a byte order mark: the same files as with LF
printf '\xef\xbb\xbffigure bench-gain %s -o j.png\r\ndata frequencies -o f.csv\r\n# done\r\n' "$small" >crlf.txt
if "$bin" batch crlf.txt 2>err.txt; then ok; else bad "CRLF batch: $(cat err.txt)"; fi
[ -f j.png ] && [ -f f.csv ] && ok || bad "CRLF batch did not write j.png and f.csv: $(ls | tr '\n' ' ')"
[ -z "$(find . -name $'*\r*')" ] && ok || bad "CRLF batch wrote a file name with a carriage return"

# ---- the first error stops the batch; the message names that line once
printf 'figure bench-gain %s -o no/such/dir/a.png\ndata frequencies -o b.csv\nfigure bench-gain %s -o c.png\n' "$small" "$small" >a.txt
if "$bin" batch a.txt 2>err.txt; then bad "a failed write must fail the batch"; else ok; fi
[ "$(wc -l <err.txt)" = 1 ] && ok || bad "batch error is not one line: $(cat err.txt)"
grep -q '^flatride: a.txt:1: no/such/dir/a.png' err.txt && ok || bad "batch error does not start at a.txt:1: $(cat err.txt)"
[ "$(locations err.txt)" = 1 ] && ok || bad "batch error carries $(locations err.txt) locations: $(cat err.txt)"
[ ! -e b.csv ] && [ ! -e c.png ] && ok || bad "lines after the failed write ran: $(ls | tr '\n' ' ')"

# a vehicle file's error keeps its own location first, the batch line in words
printf '[vehicle]\nname = x\nbogus = 1\n' >bad.ini
printf 'data frequencies -v bad.ini -o d.csv\n' >v.txt
"$bin" batch v.txt 2>err.txt
grep -q '^flatride: bad.ini:3: ' err.txt && ok || bad "vehicle error in a batch: $(cat err.txt)"
[ "$(locations err.txt)" = 1 ] && ok || bad "vehicle error in a batch carries $(locations err.txt) locations: $(cat err.txt)"

# ---- built-in names win over files of the same name; paths are files
echo "not a vehicle" >jaguar
echo "not a vehicle" >course
"$bin" data bounce-pitch -v jaguar -o from_name.csv 2>err.txt && ok || bad "-v jaguar with a file 'jaguar' here: $(cat err.txt)"
cd "$work/.." && "$bin" data bounce-pitch -v jaguar -o "$work/reference.csv" && cd "$work"
cmp -s from_name.csv reference.csv && ok || bad "-v jaguar did not give the built-in"
"$bin" data frequencies -o default.csv 2>err.txt && ok || bad "the default vehicle with a file 'course' here: $(cat err.txt)"
if "$bin" data bounce-pitch -v ./jaguar -o x.csv 2>err.txt; then bad "-v ./jaguar must read the file"; else ok; fi
grep -q '^flatride: ./jaguar:1: ' err.txt && ok || bad "-v ./jaguar: $(cat err.txt)"
"$bin" vehicle show jaguar >jaguar.ini && "$bin" data bounce-pitch -v jaguar.ini -o from_file.csv 2>err.txt &&
  cmp -s from_file.csv reference.csv && ok || bad "-v jaguar.ini: $(cat err.txt)"
"$bin" --help | grep -q "built-in name means the built-in" && ok || bad "--help does not say that built-in names win"

# ---- '-o -' is stdout
"$bin" figure bench-gain $small -o - >stdout.png 2>err.txt && ok || bad "figure -o -: $(cat err.txt)"
[ "$(head -c 8 stdout.png | od -An -tx1 | tr -d ' ')" = 89504e470d0a1a0a ] && ok || bad "figure -o - did not write a PNG to stdout"
[ ! -e ./- ] && ok || bad "figure -o - wrote a file named '-'"
"$bin" figure bench-gain $small -o file.png && cmp -s stdout.png file.png && ok || bad "figure -o - differs from the file"
printf 'figure bench-gain %s -o -\n' "$small" | "$bin" batch - >batch.png 2>err.txt && cmp -s batch.png file.png && ok ||
  bad "batch 'figure -o -': $(cat err.txt)"
"$bin" data frequencies -o - >data.csv && cmp -s data.csv default.csv && ok || bad "data -o -"
"$bin" report -q -v course --self-contained -o - >page.html 2>err.txt && ok || bad "report --self-contained -o -: $(cat err.txt)"
grep -q '</html>' page.html && ok || bad "report -o - wrote no page"
[ ! -e ./- ] && ok || bad "report -o - wrote a directory named '-'"

# ---- an output never replaces an input of the same run
"$bin" vehicle show course >mine.ini && cp mine.ini mine.orig
if "$bin" data frequencies -v mine.ini -o mine.ini 2>err.txt; then bad "-o the vehicle file itself must be refused"; else ok; fi
cmp -s mine.ini mine.orig && ok || bad "-o the vehicle file replaced it: $(cat err.txt)"
if "$bin" figure bench-gain -v ./mine.ini $small -o "$work/mine.ini" 2>err.txt; then bad "figure -o the vehicle file must be refused"; else ok; fi
cmp -s mine.ini mine.orig && ok || bad "figure -o the vehicle file replaced it"
printf 'data frequencies -o jobs.txt\n' >jobs.txt && cp jobs.txt jobs.orig
if "$bin" batch jobs.txt 2>err.txt; then bad "-o the batch file itself must be refused"; else ok; fi
cmp -s jobs.txt jobs.orig && ok || bad "-o the batch file replaced it"

echo "batch, names, stdout: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
