#!/bin/bash
# SPDX-License-Identifier: GPL-3.0-or-later
# README line 1: installs what is missing (Debian 12), builds libquasifluid in build/ and
# runs the main job, `quasifluid chain` with its defaults. Extra arguments go to the
# command (for example `layers=200 velocity=0.5`).
#
# Usage: bash tools/quickstart.sh [name=value ...]    (JOBS sets ninja's -j, default 2)
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/install-deps.sh meson ninja-build pkg-config gcc libc6-dev libgsl-dev zlib1g-dev libcmocka-dev
# Reconfigure an existing build/: the build picks up model and tool directories with
# fs.exists() at configure time, so a directory merged since would be missed otherwise.
if [ -f build/build.ninja ]; then
    meson setup --reconfigure build >/dev/null
else
    meson setup build
fi
ninja -C build -j"${JOBS:-2}"
cli=build/tools/quasifluid/quasifluid
if [ ! -x "$cli" ]; then
    echo "quickstart: $cli was not built (is tools/quasifluid in this checkout?)" >&2
    exit 1
fi
exec "$cli" chain "$@"
