#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# Display units have one home, the display-units layer (src/vehicle/display_units*.c; the
# parser's table in src/vehicle/units.c): no other source writes a unit a reader sees, in a
# format ("%s lb", "%s km/h"), a table row ({"lb", ...}) or a system's summary
# ("imperial (in, ..."). Hz is left out: both systems show it. Comments and quotations of a
# source (Olley's words) are not units a document chooses.
# usage: unit_strings_home.sh SOURCE_DIR
src="$1/src"
found=$(grep -rnE '%s (lb|kg|mm|ft|mph|km/h|m/s|N/mm|lb/in|in/s|cycle/m|cycle/ft)\b|%s in"|\{"(lb|kg|mm|in|ft|mph|km/h)",|"(imperial|SI) \(' \
    --include='*.c' --include='*.h' "$src" |
    grep -v "^$src/vehicle/display_units[a-z_]*\.c:\|^$src/vehicle/units\.c:" |
    grep -v "^$src/cli/paper\.c:" | # a figure's physical size (--size 9x6cm), not a quantity
    grep -vE '^[^:]+:[0-9]+: *(/\*|\*)' | grep -v 'Olley: ')
if [ -n "$found" ]; then
    echo "display units outside the display-units layer:" >&2
    echo "$found" >&2
    exit 1
fi
