#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# The renderer's library (libOSMesa, and with it libLLVM) is loaded only by commands that
# draw: `data` and `list` never load it, `figure` does. The dynamic linker's own log
# (LD_DEBUG=files) says which libraries a process opened.
#   lazy_gl.sh FLATRIDE
set -u
fr=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail=0
loads_gl() { grep -q -i 'file=.*libOSMesa' "$1"; }

for cmd in "data gain --format csv" "data bounce-pitch -v jaguar --format json" "list"; do
    # shellcheck disable=SC2086
    LD_DEBUG=files "$fr" $cmd >"$tmp/out" 2>"$tmp/log" || { echo "FAIL: flatride $cmd exited $?"; fail=1; }
    if loads_gl "$tmp/log"; then
        echo "FAIL: flatride $cmd loads libOSMesa although it draws nothing"
        fail=1
    fi
    [ -s "$tmp/out" ] || { echo "FAIL: flatride $cmd wrote nothing"; fail=1; }
done

LD_DEBUG=files "$fr" figure gain -o "$tmp/gain.png" 2>"$tmp/log" || { echo "FAIL: figure exited $?"; fail=1; }
loads_gl "$tmp/log" || { echo "FAIL: flatride figure did not load libOSMesa (is LD_DEBUG honoured?)"; fail=1; }
[ -s "$tmp/gain.png" ] || { echo "FAIL: figure wrote no PNG"; fail=1; }
[ $fail -eq 0 ] && echo "ok: data and list never load libOSMesa; figure does"
exit $fail
