#!/bin/bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Subproject test: a host meson project (tests/abi/subproject-user) that gets libquasifluid
# with dependency('libquasifluid', fallback: 'libquasifluid') builds and runs outside.c.
#
# Usage: subproject_test.sh SOURCE_DIR
set -euo pipefail
srcdir=$(cd "$1" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$tmp/user/subprojects"
cp "$srcdir/tests/abi/subproject-user/meson.build" "$srcdir/tests/abi/outside.c" "$tmp/user/"
ln -s "$srcdir" "$tmp/user/subprojects/libquasifluid"
run() { # keeps the output for the log only when a step fails
    if ! "$@" >"$tmp/log" 2>&1; then
        echo "FAILED: $*"
        tail -40 "$tmp/log"
        exit 1
    fi
}
run meson setup "$tmp/build" "$tmp/user" --force-fallback-for=libquasifluid
grep -q 'Dependency libquasifluid found: YES .*(overridden)' "$tmp/build/meson-logs/meson-log.txt" ||
    { echo "FAILED: libquasifluid was not configured as a subproject"; exit 1; }
run ninja -C "$tmp/build" -j"${JOBS:-2}" outside  # only what the program needs (not the .a)
"$tmp/build/outside"
echo "ok: a meson project built libquasifluid as a subproject and ran outside.c against it"
