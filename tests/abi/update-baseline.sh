#!/bin/bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Regenerates the ABI baseline tests/abi/libquasifluid.abi from a clean build with debug
# info (default options), so that it never depends on a stale or differently configured
# build directory.
#
# Usage (from anywhere):  bash tests/abi/update-baseline.sh
# Then review `git diff tests/abi/libquasifluid.abi` and commit it with the change.
set -euo pipefail
src=$(cd "$(dirname "$0")/../.." && pwd)
out=$src/tests/abi/libquasifluid.abi
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# Only the library is needed; debug=true is the default, given explicitly because the
# baseline must come from DWARF.
meson setup "$tmp/build" "$src" -Ddebug=true -Dtests=false -Dtools=false -Dexamples=false \
    -Dbenchmarks=false >"$tmp/setup.log" || { cat "$tmp/setup.log"; exit 1; }
ninja -C "$tmp/build" -j2 >"$tmp/build.log" || { cat "$tmp/build.log"; exit 1; }
bash "$src/tests/abi/abi_dump.sh" "$tmp/build/lib/libquasifluid.so" \
    "$src/include/quasifluid" "$tmp/build/include/quasifluid" "$tmp/new.abi"
if [ -f "$out" ] && cmp -s "$tmp/new.abi" "$out"; then
    echo "baseline unchanged: $out"
else
    mv "$tmp/new.abi" "$out"
    echo "baseline written: $out ($(grep -c '<elf-symbol ' "$out") exported symbols)"
    echo "review with: git -C '$src' diff --stat tests/abi/libquasifluid.abi"
fi
