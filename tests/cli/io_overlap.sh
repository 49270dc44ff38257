#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# An output is never an input, for every command and every option that names a file. The
# commands, their file options and their roles come from the binary's own table
# (`flatride help --files`, printed from the tables the parser uses), so a new command or
# option is walked here without a new line in this test. For each command, each input
# option (and positional input) is pointed at a fresh fixture and each output option (-o,
# and --manifest/--baseline with --update) at that fixture in turn: directly, through a
# symlink, a hard link and a sub/../ path (a directory output at the directory holding the
# fixture). Every run must be refused (exit 2, "refusing") with the fixture byte for byte
# as it was. A role this test has no fixture for is a failure, not a skip.
#
# usage: io_overlap.sh FLATRIDE
set -u
bin=$(cd "$(dirname "$1")" && pwd)/$(basename "$1")
work=$(mktemp -d "${TMPDIR:-/tmp}/flatride-io.XXXXXX")
trap 'rm -rf "$work"' EXIT
cd "$work"
passed=0
failed=0
ok() { passed=$((passed + 1)); }
bad() { failed=$((failed + 1)); echo "FAIL: $*"; }
tree_sum() { (cd "$1" && find . -print0 | sort -z | xargs -0 -r sh -c 'for f; do if [ -f "$f" ]; then sha256sum "$f"; else echo "dir $f"; fi; done' _); }

# ---- fixtures, made once and copied into each case
mkdir proto
"$bin" vehicle show jaguar >proto/car.ini || { echo "setup: vehicle show failed"; exit 1; }
printf 'data frequencies -v jaguar -o -\n' >proto/jobs.txt
printf 'figure bench-gain -v jaguar --width 200 --height 150\n' >proto/list.txt
printf '{\n  "format": "flatride-figures",\n  "version": 1,\n  "renderer": "",\n  "figures": []\n}\n' >proto/m.json
mkdir proto/bl proto/tpl
"$bin" figure bench-gain --width 200 --height 150 -o proto/bl/x.png || { echo "setup: figure failed"; exit 1; }
echo '{{title}}' >proto/tpl/report.mustache
"$bin" sweep front.ride_rate=20..40kN/m:4 --metric pitch_freq_hz --shard 1/2 -o proto/s1.csv &&
  "$bin" sweep front.ride_rate=20..40kN/m:4 --metric pitch_freq_hz --shard 2/2 -o proto/s2.csv ||
  { echo "setup: sweep shards failed"; exit 1; }

# fixture ROLE: "name shape second" - the fixture's name in proto/, file|dir, and a second
# value for a repeatable option (one that is not a file)
fixture() {
  case $1 in
    vehicle) echo "car.ini file jaguar" ;;
    batch) echo "jobs.txt file -" ;;
    check-list) echo "list.txt file -" ;;
    manifest) echo "m.json file -" ;;
    baseline) echo "bl dir -" ;;
    templates) echo "tpl dir -" ;;
    shard) echo "s2.csv file s1.csv" ;;
    *) return 1 ;;
  esac
}

"$bin" help --files >table.txt || { echo "help --files failed"; exit 1; }
[ -s table.txt ] || { echo "help --files printed nothing"; exit 1; }

# run_case DESC FIXTURE_REL -- ARGS...: run in a fresh copy of the fixtures (in/ holds them),
# expect a refusal and the fixture unchanged.
case_no=0
run_case() {
  local desc=$1 rel=$2 before after rc
  shift 3
  case_no=$((case_no + 1))
  local d=$work/case$case_no
  mkdir -p "$d/sub" && cp -r proto "$d/in" && cd "$d" || { bad "$desc: setup"; return; }
  ln -s in/"$rel" link
  ln -s in linkdir
  [ -f "in/$rel" ] && ln "in/$rel" hard
  if [ -d "in/$rel" ]; then before=$(tree_sum "in/$rel"); else before=$(sha256sum <"in/$rel"); fi
  timeout 60 "$bin" "$@" >stdout.txt 2>stderr.txt </dev/null
  rc=$?
  if [ -d "in/$rel" ]; then after=$(tree_sum "in/$rel"); else after=$(sha256sum <"in/$rel"); fi
  cd "$work"
  if [ "$before" != "$after" ]; then bad "$desc: the input changed (exit $rc)"; return; fi
  if [ "$rc" != 2 ] || ! grep -q "refusing" "$d/stderr.txt" || [ "$(wc -l <"$d/stderr.txt")" != 1 ]; then
    bad "$desc: exit $rc, expected 2 with 'refusing': $(head -c 300 "$d/stderr.txt")"; return
  fi
  ok
  rm -rf "$d"
}

# targets SHAPE_OUT SHAPE_IN REL: the output paths that name the input (one per line)
targets() {
  local out=$1 in=$2 rel=$3
  if [ "$out" = file ] && [ "$in" = file ]; then
    printf '%s\n' "in/$rel" link hard "sub/../in/$rel"
  elif [ "$out" = dir ] && [ "$in" = file ]; then
    printf '%s\n' in linkdir sub/../in
  elif [ "$out" = dir ] && [ "$in" = dir ]; then
    printf '%s\n' "in/$rel" link "sub/../in/$rel" in
  fi
  # a file output into an input directory writes beside its files, not over them
}

commands=$(cut -f1 table.txt | uniq)
for cmd in $commands; do
  example=$(awk -F'\t' -v c="$cmd" '$1 == c && $2 == "example" {print $3}' table.txt)
  # output options: OPTION SHAPE EXTRA (--update for what check --update writes)
  outs=$(awk -F'\t' -v c="$cmd" '$1 == c && $3 == "out-file" {print $2, "file", "-"}
                                  $1 == c && $3 == "out-dir" {print $2, "dir", "-"}
                                  $1 == c && $3 == "manifest" {print $2, "file", "--update"}
                                  $1 == c && $3 == "baseline" {print $2, "dir", "--update"}' table.txt)
  # a batch file's lines write: their outputs are those of the commands a line may be
  if [ "$cmd" = batch ]; then
    for line_cmd in figure data; do
      le=$(awk -F'\t' -v c="$line_cmd" '$1 == c && $2 == "example" {print $3}' table.txt)
      awk -F'\t' -v c="$line_cmd" '$1 == c && $3 == "out-file" {print $2}' table.txt |
        while read -r opt; do
          for t in in/jobs.txt link hard sub/../in/jobs.txt; do
            echo "$line_cmd $le $opt $t"
          done
        done
    done >batch_lines.txt
    while read -r line; do
      t=${line##* }
      case_no=$((case_no + 1))
      d=$work/case$case_no
      mkdir -p "$d/sub" && cp -r proto "$d/in" && (cd "$d" && ln -s in/jobs.txt link && ln in/jobs.txt hard)
      echo "$line" >"$d/in/jobs.txt"
      before=$(sha256sum <"$d/in/jobs.txt")
      (cd "$d" && timeout 60 "$bin" batch in/jobs.txt >stdout.txt 2>stderr.txt </dev/null)
      rc=$?
      if [ "$before" != "$(sha256sum <"$d/in/jobs.txt")" ]; then bad "batch line '$line': the batch file changed"
      elif [ "$rc" = 0 ] || ! grep -q refusing "$d/stderr.txt"; then bad "batch line '$line': exit $rc: $(head -c 300 "$d/stderr.txt")"
      else ok; rm -rf "$d"; fi
    done <batch_lines.txt
    continue
  fi
  [ -n "$outs" ] || continue
  # input options: OPTION ROLE ONCE|REPEATABLE, and the positional input
  ins=$(awk -F'\t' -v c="$cmd" '$1 == c && $2 != "example" && $3 != "out-file" && $3 != "out-dir" {print $2, $3, ($4 == "" ? "once" : $4)}' table.txt)
  while read -r iopt role rep; do
    [ -n "$iopt" ] || continue
    spec=$(fixture "$role") || { bad "$cmd $iopt: no fixture for role '$role' (add one to this test)"; continue; }
    read -r rel ishape second <<<"$spec"
    while read -r oopt oshape extra; do
      [ "$oopt" = "$iopt" ] && continue
      # with --update, a manifest or baseline option is written, not read
      if [ "$extra" = --update ] && { [ "$role" = manifest ] || [ "$role" = baseline ]; }; then continue; fi
      for t in $(targets "$oshape" "$ishape" "$rel"); do
        if [ "$iopt" = "(positional)" ]; then
          ia=("in/$rel"); [ "$second" != - ] && ia+=("in/$second")
        else
          ia=("$iopt" "in/$rel"); [ "$rep" = repeatable ] && [ "$second" != - ] && ia+=("$iopt" "$second")
        fi
        xa=(); [ "$extra" != - ] && xa=("$extra")
        # shellcheck disable=SC2086
        run_case "$cmd $example ${ia[*]} $oopt $t ${xa[*]}" "$rel" -- "$cmd" $example "${ia[@]}" "$oopt" "$t" "${xa[@]}"
        # a repeatable input is checked whatever its place: the file last as well as first
        if [ "$rep" = repeatable ] && [ "$second" != - ]; then
          # shellcheck disable=SC2086
          run_case "$cmd $example $iopt $second $iopt in/$rel $oopt $t" "$rel" -- "$cmd" $example "$iopt" "$second" "$iopt" "in/$rel" "$oopt" "$t" "${xa[@]}"
        fi
      done
    done <<<"$outs"
  done <<<"$ins"
done

# ---- two outputs of one run are never one place: every pair of a command's output options
# (from the table), pointed at one new name, spelt the same and as ./x/../NAME/
for cmd in $commands; do
  [ "$cmd" = batch ] && continue
  example=$(awk -F'\t' -v c="$cmd" '$1 == c && $2 == "example" {print $3}' table.txt)
  mapfile -t oo < <(awk -F'\t' -v c="$cmd" '$1 == c && ($3 == "out-file" || $3 == "out-dir" || $3 == "manifest" || $3 == "baseline") {print $2, $3}' table.txt)
  for ((i = 0; i < ${#oo[@]}; i++)); do
    for ((j = i + 1; j < ${#oo[@]}; j++)); do
      read -r o1 r1 <<<"${oo[$i]}"
      read -r o2 r2 <<<"${oo[$j]}"
      xa=(); { [ "$r1" = manifest ] || [ "$r1" = baseline ] || [ "$r2" = manifest ] || [ "$r2" = baseline ]; } && xa=(--update)
      for second in same ./x/../same/; do
        case_no=$((case_no + 1))
        d=$work/case$case_no && mkdir -p "$d" && cp -r proto "$d/in"
        # shellcheck disable=SC2086
        (cd "$d" && timeout 60 "$bin" "$cmd" $example "$o1" same "$o2" "$second" "${xa[@]}" >stdout.txt 2>stderr.txt </dev/null)
        rc=$?
        if [ "$rc" != 2 ] || ! grep -q "one place" "$d/stderr.txt" || [ -e "$d/same" ]; then
          bad "$cmd $o1 same $o2 $second ${xa[*]}: exit $rc: $(head -c 300 "$d/stderr.txt")"
        else ok; rm -rf "$d"; fi
      done
    done
  done
done

# ---- inputs a command finds by itself: a check list's vehicle files and its manifest
d=$work/listcase && mkdir -p "$d/in" && cd "$d" && cp "$work/proto/car.ini" in/car.ini &&
  printf 'figure bench-gain -v in/car.ini --width 200 --height 150\n' >list.txt
before=$(sha256sum <in/car.ini)
"$bin" check --list list.txt --update -o in >stdout.txt 2>stderr.txt
rc=$?
[ "$rc" = 2 ] && grep -q refusing stderr.txt && [ "$before" = "$(sha256sum <in/car.ini)" ] && ok ||
  bad "check --list whose line's vehicle lies in -o DIR: exit $rc: $(cat stderr.txt)"
mkdir -p in2 && cp list.txt in2/list.txt && cp "$work/proto/m.json" in2/list.json
before=$(sha256sum <in2/list.json)
"$bin" check --list in2/list.txt -o in2 >stdout.txt 2>stderr.txt
rc=$?
[ "$rc" = 2 ] && grep -q refusing stderr.txt && [ "$before" = "$(sha256sum <in2/list.json)" ] && ok ||
  bad "check --list whose manifest (the list's name .json) lies in -o DIR: exit $rc: $(cat stderr.txt)"
cd "$work"

# ---- a batch line's output is no other line's input: a later line's (file) or an earlier one's (stdin)
d=$work/batchcase && mkdir -p "$d" && cd "$d" && cp "$work/proto/car.ini" car.ini
printf 'data frequencies -v jaguar -o car.ini\ndata frequencies -v car.ini -o -\n' >jobs.txt
before=$(sha256sum <car.ini)
"$bin" batch jobs.txt >stdout.txt 2>stderr.txt
rc=$?
[ "$rc" = 2 ] && grep -q refusing stderr.txt && [ "$before" = "$(sha256sum <car.ini)" ] && ok ||
  bad "batch line 1 writing what line 2 reads: exit $rc: $(cat stderr.txt)"
printf 'data frequencies -v car.ini -o x.csv\ndata frequencies -v jaguar -o car.ini\n' |
  "$bin" batch - >stdout.txt 2>stderr.txt
rc=$?
[ "$rc" = 2 ] && grep -q refusing stderr.txt && [ "$before" = "$(sha256sum <car.ini)" ] && ok ||
  bad "stdin batch line 2 writing what line 1 read: exit $rc: $(cat stderr.txt)"
cd "$work"

# ---- and what is not an overlap still runs
"$bin" data frequencies -v proto/car.ini -v jaguar -o other.csv 2>stderr.txt && [ -s other.csv ] && ok ||
  bad "data with two -v into another file: $(cat stderr.txt)"

echo "io overlap: $passed passed, $failed failed"
[ "$passed" -gt 50 ] || { echo "too few cases ran: the table walk found too little"; exit 1; }
[ "$failed" -eq 0 ]
