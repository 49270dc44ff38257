#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# readme_block.sh README NAME: print the ```sh block that follows the line
# "<!-- example: NAME -->" in README (the fence on the very next line), so tests run the README's own text. Exits 1 (with a
# message on stderr) when the marker or its block is missing, or the marker stands twice.
set -eu
readme=$1 name=$2
awk -v name="$name" '
  $0 == "<!-- example: " name " -->" { marks++; want = 1; next }
  want { want = 0; if ($0 == "```sh") { inside = 1; blocks++ }; next }
  inside && /^```$/ { inside = 0; next }
  inside { print }
  END {
    if (marks != 1 || blocks != 1) {
      printf "%s: %d markers <!-- example: %s --> with %d sh blocks (want one)\n",
             FILENAME, marks, name, blocks > "/dev/stderr"
      exit 1
    }
  }' "$readme"
