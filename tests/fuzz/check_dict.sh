#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The generated fuzz dictionary (fuzz_dict) is in libFuzzer's syntax (name="text" with only
# \xHH escapes), has no duplicate names, and carries words of each table it is made from.
# usage: check_dict.sh DICT
set -u
dict=${1:?usage: check_dict.sh DICT}
fails=0
export LC_ALL=C
# the text between the quotes, its \xHH escapes removed: what is left must be printable ASCII
# without '"' or '\'
inner=$(sed -nE 's/^[a-z]+_[0-9]+="(.+)"$/\1/p' "$dict" | sed -E 's/\\x[0-9a-f]{2}//g')
lines=$(wc -l <"$dict")
shaped=$(grep -cE '^[a-z]+_[0-9]+=".+"$' "$dict")
[ "$lines" = "$shaped" ] || { echo "FAIL: $((lines - shaped)) lines are not name=\"text\""; fails=1; }
if printf '%s\n' "$inner" | grep -q '["\\]\|[^ -~]'; then
  echo "FAIL: unescaped bytes: $(printf '%s\n' "$inner" | grep '["\\]\|[^ -~]' | head -3)"
  fails=1
fi
[ "$lines" -gt 100 ] || { echo "FAIL: only $lines entries"; fails=1; }
dups=$(cut -d= -f1 "$dict" | sort | uniq -d | head -3)
[ -z "$dups" ] || { echo "FAIL: duplicate names $dups"; fails=1; }
for want in 'key_[0-9]*="front.ride_rate"' 'unit_[0-9]*="kN/m"' 'item_[0-9]*="bounce-pitch"' \
            'vehicle_[0-9]*="jaguar"' 'section_[0-9]*="\[body\]"' 'shard_[0-9]*="point,"'; do
  grep -qx "$want" "$dict" || { echo "FAIL: no entry $want"; fails=1; }
done
[ "$fails" = 0 ] && echo "ok: $(wc -l <"$dict") entries"
exit "$fails"
