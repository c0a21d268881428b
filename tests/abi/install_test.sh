#!/bin/bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Install test (TAP): `meson install --destdir` into a temporary tree, then build programs
# from outside the tree against it with nothing but pkg-config, as a user would:
#   cc prog.c $(pkg-config --cflags --libs libquasifluid)
# PKG_CONFIG_PATH points at the installed .pc and PKG_CONFIG_SYSROOT_DIR at the destdir, so
# the installed prefix (for example /usr/local) is looked up inside the temporary tree; the
# programs run with LD_LIBRARY_PATH into it, and ldd proves that the installed copy is used.
#
# Usage: install_test.sh BUILD_DIR SOURCE_DIR [SANITIZE]   (CC overrides the compiler)
# SANITIZE is meson's b_sanitize: a sanitized library needs its runtime linked first into
# every program, which a plain outside program does not do, so the test skips then.
set -uo pipefail
if [ "${3:-none}" != none ]; then
    echo "1..0 # SKIP the library is built with -fsanitize=$3"
    exit 0
fi
builddir=$(cd "$1" && pwd) srcdir=$(cd "$2" && pwd)
cc=${CC:-cc}
strict=(-std=c11 -Wall -Wextra -Wpedantic -Werror)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
dest=$tmp/dest

n=0 failed=0
ok() { n=$((n + 1)); echo "ok $n - $1"; }
skip() { n=$((n + 1)); echo "ok $n - $1 # SKIP $2"; }
not_ok() {
    n=$((n + 1)) failed=$((failed + 1))
    echo "not ok $n - $1"
    [ -s "$tmp/log" ] && sed 's/^/#   /' "$tmp/log" | head -40
}
check() { # check DESCRIPTION COMMAND...: runs COMMAND with its output in $tmp/log
    local what=$1
    shift
    if "$@" >"$tmp/log" 2>&1; then ok "$what"; else not_ok "$what"; fi
}
finish() { echo "1..$n"; exit $((failed > 0)); }

check "meson install --destdir into a temporary tree" \
    meson install -C "$builddir" --no-rebuild --destdir "$dest"
pcs=$(find "$dest" -name libquasifluid.pc)
if [ "$(echo "$pcs" | grep -c .)" -ne 1 ]; then
    echo "found: $pcs" >"$tmp/log"
    not_ok "exactly one libquasifluid.pc installed"
    finish
fi
ok "libquasifluid.pc installed ($(echo "${pcs#"$dest"}"))"
export PKG_CONFIG_PATH=$(dirname "$pcs")
export PKG_CONFIG_SYSROOT_DIR=$dest
libdir=$(realpath "$dest$(pkg-config --variable=libdir libquasifluid | sed "s|^$dest||")")
incdir=$(realpath "$dest$(pkg-config --variable=includedir libquasifluid | sed "s|^$dest||")")

# --define-prefix (no sysroot): the paths follow the .pc file wherever the tree lies, also
# under a multiarch libdir (lib/<triplet>/pkgconfig is three levels below the prefix).
defined=$(env -u PKG_CONFIG_SYSROOT_DIR pkg-config --define-prefix --cflags --libs libquasifluid)
bad=()
for f in $defined; do
    case $f in
    -I*) [ -f "${f#-I}/quasifluid/quasifluid.h" ] || [ -f "${f#-I}/quasifluid.h" ] || bad+=("$f") ;;
    -L*) [ -e "${f#-L}/libquasifluid.so" ] || bad+=("$f") ;;
    esac
done
echo "pkg-config --define-prefix: $defined; wrong: ${bad[*]}" >"$tmp/log"
if [ ${#bad[@]} -eq 0 ] && [[ $defined == *-I* ]]; then
    ok "pkg-config --define-prefix gives the installed include and library directories"
else
    not_ok "pkg-config --define-prefix gives the installed include and library directories"
fi
abi=$(sed -n 's/^#define QF_ABI_VERSION \([0-9]*\)$/\1/p' "$incdir/quasifluid/qf_version.h")

# What must and must not be installed.
missing=()
for f in quasifluid.h qf_common.h qf_chain.h qf_version.h; do
    [ -f "$incdir/quasifluid/$f" ] || missing+=("include/quasifluid/$f")
done
for f in libquasifluid.so "libquasifluid.so.$abi" libquasifluid.a; do
    [ -e "$libdir/$f" ] || missing+=("$f")
done
echo "missing: ${missing[*]}" >"$tmp/log"
if [ ${#missing[@]} -eq 0 ]; then ok "headers, libquasifluid.so.$abi, .so link and .a installed"
else not_ok "headers, libquasifluid.so.$abi, .so link and .a installed"; fi
private=$(find "$dest" -name '*_internal.h' -o -name 'params.h' -o -name 'message.h' -o -name 'hash.h')
echo "private headers installed: $private" >"$tmp/log"
if [ -z "$private" ]; then ok "no private header installed"; else not_ok "no private header installed"; fi

read -r -a flags <<<"$(pkg-config --cflags --libs libquasifluid)"
check "cc outside.c \$(pkg-config --cflags --libs libquasifluid) (C11, -Werror)" \
    "$cc" "${strict[@]}" "$srcdir/tests/abi/outside.c" -o "$tmp/outside" "${flags[@]}"
export LD_LIBRARY_PATH=$libdir${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}
if [ -x "$tmp/outside" ]; then
    ldd "$tmp/outside" >"$tmp/log" 2>&1
    if grep -q "libquasifluid.so.$abi => $dest/" "$tmp/log"; then
        ok "the outside program loads libquasifluid.so.$abi from the destdir"
    else
        not_ok "the outside program loads libquasifluid.so.$abi from the destdir"
    fi
    check "the outside program runs against the installed library" "$tmp/outside"
    sed 's/^/# /' "$tmp/log"
fi

# Static linking: the installed archive plus the private requirements from pkg-config.
sflags=()
for f in $(pkg-config --static --libs libquasifluid); do
    [ "$f" = -lquasifluid ] || sflags+=("$f")
done
check "outside.c links statically against the installed libquasifluid.a" \
    "$cc" "${strict[@]}" "$srcdir/tests/abi/outside.c" -o "$tmp/outside_static" \
    $(pkg-config --cflags libquasifluid) "$libdir/libquasifluid.a" "${sflags[@]}"
if [ -x "$tmp/outside_static" ]; then
    check "the statically linked program runs without libquasifluid.so" \
        env LD_LIBRARY_PATH= "$tmp/outside_static"
fi

# A C++ host (extern "C" guards, no C-only syntax in the headers) builds and runs.
if command -v c++ >/dev/null; then
    check "outside.cc builds as C++11 with pkg-config (-Wall -Wextra -Wpedantic -Werror)" \
        c++ -std=c++11 -Wall -Wextra -Wpedantic -Werror "$srcdir/tests/abi/outside.cc" \
        -o "$tmp/outside_cxx" "${flags[@]}"
    [ -x "$tmp/outside_cxx" ] && check "the C++ host runs against the installed library" \
        "$tmp/outside_cxx"
else
    skip "a C++ host builds and runs" "no c++ compiler"
fi

# A CMake project finds the library with pkg_check_modules(... IMPORTED_TARGET libquasifluid).
# Without the sysroot: the .pc locates itself, and a sysroot would also move the system
# libraries' paths (gsl's /usr/include), which CMake checks exist.
if command -v cmake >/dev/null && command -v c++ >/dev/null; then
    check "a CMake project with pkg_check_modules configures and builds" \
        env -u PKG_CONFIG_SYSROOT_DIR sh -c "cmake -S '$srcdir/tests/abi/cmake-user' -B '$tmp/cmake' -DCMAKE_BUILD_TYPE=Release \
               && cmake --build '$tmp/cmake'"
    for prog in outside_c outside_cxx; do
        [ -x "$tmp/cmake/$prog" ] && check "the CMake-built $prog runs against the installed library" \
            "$tmp/cmake/$prog"
    done
else
    skip "a CMake project with pkg_check_modules builds" "no cmake or c++"
fi

# Under share/: the manual page (well-formed roff), the documentation and the examples.
prefix=$(pkg-config --variable=prefix libquasifluid | sed "s|^$dest||")
man=$dest$prefix/share/man/man1/quasifluid.1
if [ -x "$dest$prefix/bin/quasifluid" ]; then
    check "the manual page quasifluid(1) is installed and renders without warnings" \
        sh -c "test -f '$man' && ! groff -man -ww -Tutf8 '$man' 2>&1 >/dev/null | grep ."
fi
docdir=$dest$prefix/share/doc/libquasifluid
missing=()
for f in README.md LICENSE docs/api.md docs/cli.md examples/engine-wear/engine_wear.c \
    examples/engine-wear/Makefile examples/engine-wear/duty_cycle.csv; do
    [ -f "$docdir/$f" ] || missing+=("$f")
done
echo "missing under share/doc/libquasifluid: ${missing[*]}" >"$tmp/log"
if [ ${#missing[@]} -eq 0 ]; then ok "documentation and examples installed under share/doc"
else not_ok "documentation and examples installed under share/doc"; fi

# The C examples build out of tree exactly like a user's program.
shopt -s nullglob
examples=("$srcdir"/examples/c/*.c "$srcdir"/examples/engine-wear/*.c)
if [ ${#examples[@]} -eq 0 ]; then
    skip "examples/c/*.c build against the installed library" "no examples yet"
fi
for example in "${examples[@]}"; do
    name=$(basename "$example" .c)
    dir=$(basename "$(dirname "$example")")
    check "examples/$dir/$name.c builds with pkg-config against the installed library" \
        "$cc" "${strict[@]}" "$example" -o "$tmp/$name" "${flags[@]}" -lm
done
finish
