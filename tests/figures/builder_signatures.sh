#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# Every catalogue builder is a function written out under its own name: no macro spells a
# builder's signature (FP_BUILD/FQ_BUILD did, and ctags named every builder after the macro).
# Usage: builder_signatures.sh SOURCE_DIR
set -eu
src="$1/src/figures"
fail=0
# the builders: the functions the catalogue tables name (fp_build_*, fq_build_*, build_*)
names=$(grep -ohE '\b(fp_build|fq_build|build)_[a-z0-9_]+\b' "$src"/*.c "$src"/*.h | sort -u)
[ -n "$names" ] || { echo "no builders found under $src"; exit 1; }
count=0
for n in $names; do
    count=$((count + 1))
    if ! grep -qE "^(static )?fr_status $n\(" "$src"/*.c; then
        echo "builder $n: no definition 'fr_status $n(' in src/figures"
        fail=1
    fi
done
if grep -nE '^#define [A-Za-z_]+\(name\)' "$src"/*.c "$src"/*.h; then
    echo "a macro above defines functions by name"
    fail=1
fi
# ctags, where installed, must name each builder as a function of its own
if command -v ctags >/dev/null 2>&1 && ctags --version 2>/dev/null | grep -q Universal; then
    tags=$(ctags -x --kinds-C=f "$src"/*.c | awk '{print $1}' | sort -u)
    for n in $names; do
        echo "$tags" | grep -qx "$n" || { echo "ctags: no function $n"; fail=1; }
    done
    if echo "$tags" | grep -qE '^(FP|FQ)_BUILD$'; then
        echo "ctags: a function named after a macro"
        fail=1
    fi
fi
[ "$fail" -eq 0 ] && echo "$count builders, each defined under its own name"
exit "$fail"
