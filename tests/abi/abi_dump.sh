#!/bin/bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Writes the ABI (abidw XML) of a built libquasifluid.so. The baseline and the check use
# this one script, so that both sides of abidiff are produced with the same options.
#
# Usage: abi_dump.sh LIBQUASIFLUID.so SOURCE_INCLUDE_DIR BUILD_INCLUDE_DIR OUT.abi
#
# --headers-dir (source headers, and the build dir's generated qf_version.h) with
# --drop-private-types keeps only types declared in the public headers: the opaque handles
# stay declarations, so the library's internals can change freely.
# --exported-interfaces-only keeps the exported functions only (no hidden helpers).
# --no-corpus-path, --no-comp-dir-path, --no-show-locs and --short-locs (translation units
# by file name only) keep paths and line numbers out, so that the file is the same whatever
# directories the source and build are in, and changes only when the ABI does (not when a
# function moves down a .c file).
# --type-id-style hash gives ids that do not shift when a type is added, so the baseline's
# diffs in git stay readable.
set -euo pipefail
if [ $# -ne 4 ]; then
    echo "usage: $0 LIB.so SOURCE_INCLUDE_DIR BUILD_INCLUDE_DIR OUT.abi" >&2
    exit 2
fi
lib=$1 src_headers=$2 build_headers=$3 out=$4
if ! readelf -S --wide "$lib" | grep -q '\.debug_info'; then
    echo "$lib has no DWARF debug info: configure the build with -Ddebug=true" >&2
    exit 1
fi
exec abidw --no-corpus-path --no-comp-dir-path --no-show-locs --short-locs --type-id-style hash \
    --drop-private-types --exported-interfaces-only \
    --headers-dir "$src_headers" --headers-dir "$build_headers" \
    --out-file "$out" "$lib"
