#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Machine-independent pixels: the figures must come out byte-identical on a CPU without FMA
# and with 128-bit vectors (llvmpipe told so by GALLIUM_OVERRIDE_CPU_CAPS and
# LP_NATIVE_VECTOR_WIDTH, glibc by GLIBC_TUNABLES) and whatever FREETYPE_PROPERTIES says, because the pixel hashes of
# the manifest are compared on every machine with the same fingerprint. To stay fast it
# renders the figures of one vehicle that has every figure of the catalogue (clio: 24
# figures, each figure kind once) instead of all 139.
#
# usage: cpu_independent.sh FLATRIDE [VEHICLE]
set -u
bin=${1:?usage: cpu_independent.sh FLATRIDE [VEHICLE]}
vehicle=${2:-clio}
work=$(mktemp -d "${TMPDIR:-/tmp}/flatride-cpu.XXXXXX")
trap 'rm -rf "$work"' EXIT
fails=0

# record NAME [ENV...]: the manifest of this vehicle's figures rendered under ENV.
record() {
  local name=$1
  shift
  if ! env "$@" "$bin" check --update --manifest "$work/$name.json" -v "$vehicle" \
      -o "$work/$name" >"$work/$name.log" 2>&1; then
    echo "FAIL: check --update under '$*' failed:"
    cat "$work/$name.log"
    fails=$((fails + 1))
  fi
}

record native
# A CPU without FMA or AVX2 as far as llvmpipe and glibc's libm (its ifunc variants) can tell.
record sse41 GALLIUM_OVERRIDE_CPU_CAPS=sse4.1 LP_NATIVE_VECTOR_WIDTH=128 \
  GLIBC_TUNABLES=glibc.cpu.hwcaps=-AVX2,-FMA,-AVX512F
record ft35 FREETYPE_PROPERTIES=truetype:interpreter-version=35
n=$(grep -c '"pixel_sha256"' "$work/native.json")
if [ "$n" -lt 20 ]; then
  echo "FAIL: only $n figures recorded for $vehicle"
  fails=$((fails + 1))
fi
for other in sse41 ft35; do
  # Whole manifests: pixel hashes, data hashes and the fingerprint must all agree.
  if cmp -s "$work/native.json" "$work/$other.json"; then
    echo "ok: $other: $n figures byte-identical to the native run"
  else
    echo "FAIL: $other differs from the native run:"
    diff "$work/native.json" "$work/$other.json" | head -20
    fails=$((fails + 1))
  fi
done
exit $((fails > 0))
