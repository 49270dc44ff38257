#!/bin/sh
# SPDX-License-Identifier: GPL-3.0-or-later
# .ci/run must run the README's test command verbatim: the second ```sh block of "Set-up".
set -eu
repo="$1"
readme_cmd=$(awk '/^```sh$/{n++; next} /^```$/{next} n==2 && !done {print; done=1}' "$repo/README.md")
ci_cmd=$(sed -n '/# BEGIN README TEST COMMAND/{n;p;}' "$repo/.ci/run")
if [ -z "$readme_cmd" ]; then echo "README.md: no second sh block (the test command)"; exit 1; fi
if [ "$readme_cmd" != "$ci_cmd" ]; then
  echo "README test command and .ci/run differ:"
  echo "README: $readme_cmd"
  echo "CI:     $ci_cmd"
  exit 1
fi
echo "README test command matches .ci/run"
