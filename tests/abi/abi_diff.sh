#!/bin/bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The ABI check: abidiff of the committed baseline against the ABI of the fresh build.
# Fails on ANY non-zero exit of abidiff, because abidiff reports some incompatible changes
# (a struct that grew, for example) only as "changed" (bit 4), not as incompatible (bit 8).
# An added function also fails until the baseline is regenerated (see docs/abi.md): the
# baseline is the record of what the library exports.
#
# Usage: abi_diff.sh BASELINE.abi LIBQUASIFLUID.so SOURCE_INCLUDE_DIR BUILD_INCLUDE_DIR
# Exit: 0 same ABI, 1 different ABI or error, 77 (skip) when abidw/abidiff are missing.
set -uo pipefail
if [ $# -ne 4 ]; then
    echo "usage: $0 BASELINE.abi LIB.so SOURCE_INCLUDE_DIR BUILD_INCLUDE_DIR" >&2
    exit 1
fi
baseline=$1 lib=$2 src_headers=$3 build_headers=$4
here=$(cd "$(dirname "$0")" && pwd)
for tool in abidw abidiff; do
    if ! command -v "$tool" >/dev/null; then
        echo "SKIP: $tool not installed (Debian: apt-get install abigail-tools)"
        exit 77
    fi
done
if [ ! -f "$baseline" ]; then
    echo "no ABI baseline at $baseline: run tests/abi/update-baseline.sh" >&2
    exit 1
fi
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
bash "$here/abi_dump.sh" "$lib" "$src_headers" "$build_headers" "$tmp/current.abi" || exit 1

abidiff "$baseline" "$tmp/current.abi"
rc=$?
if [ $rc -eq 0 ]; then
    echo "ABI unchanged: $(grep -c '<elf-symbol ' "$baseline") symbols as in $(basename "$baseline")"
    exit 0
fi
# abidiff's exit status is a bit set: 1 error, 2 usage error, 4 ABI change,
# 8 incompatible ABI change.
(( rc & 1 )) && echo "abidiff: error (bit 1)"
(( rc & 2 )) && echo "abidiff: usage error (bit 2)"
(( rc & 4 )) && echo "abidiff: the ABI changed (bit 4)"
(( rc & 8 )) && echo "abidiff: the ABI changed incompatibly (bit 8): bump abi_version in meson.build"
echo "FAIL: abidiff exit $rc. If the change is intended (symbols added in a new map node, or"
echo "a soversion bump), regenerate the baseline with tests/abi/update-baseline.sh and"
echo "commit it; see docs/abi.md."
exit 1
