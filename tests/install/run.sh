#!/bin/sh
# tests/install: configure, build and install the project into a temporary
# prefix, move the prefix elsewhere (the package must be relocatable), then
# build a small C consumer against the installed tree, from clean directories:
#   1. CMake: find_package(emd) -> emd::emd (shared) and emd::emd_static
#   2. pkg-config libemd
# and run each one: it decomposes a short signal and checks the reconstruction.
#
#   run.sh SOURCE_DIR C_COMPILER GENERATOR BUILD_TYPE EMD_VERSION
# Leaves its work tree in place (and says where) when it fails.
set -eu
src=$1 cc=$2 gen=$3 build_type=$4 version=$5
jobs=${VTC_JOBS:-2}

tmp=$(mktemp -d "${TMPDIR:-/tmp}/emd-install-test.XXXXXX")
ok=0
finish() {
    if [ $ok -eq 1 ]; then rm -rf "$tmp"; else echo "FAIL: work tree kept in $tmp" >&2; fi
}
trap finish EXIT
step() { printf '\n== %s\n' "$*"; }
fail() { echo "FAIL: $*" >&2; exit 1; }

step "configure + build + install into $tmp/stage"
cmake -S "$src" -B "$tmp/build" -G "$gen" -DCMAKE_C_COMPILER="$cc" \
    -DCMAKE_BUILD_TYPE="$build_type" -DVTC_BUILD_TESTS=OFF \
    -DCMAKE_INSTALL_PREFIX="$tmp/stage" > "$tmp/configure.log" 2>&1 ||
    { cat "$tmp/configure.log"; fail "configure"; }
cmake --build "$tmp/build" -j "$jobs" > "$tmp/build.log" 2>&1 ||
    { tail -n 60 "$tmp/build.log"; fail "build"; }
cmake --install "$tmp/build" > "$tmp/install.log" 2>&1 ||
    { cat "$tmp/install.log"; fail "install"; }

step "relocate the prefix: $tmp/stage -> $tmp/moved/prefix"
mkdir -p "$tmp/moved"
mv "$tmp/stage" "$tmp/moved/prefix"
prefix=$tmp/moved/prefix
(cd "$prefix" && find . -type f -o -type l | sort | sed 's|^\./|  |')

pc=$(find "$prefix" -name libemd.pc -path '*/pkgconfig/*' | head -n 1)
[ -n "$pc" ] || fail "libemd.pc not installed"
libdir=$(dirname "$(dirname "$pc")")

step "installed files"
for f in include/emd/emd.h include/emd/emd_static.h include/emd/emd_version.h \
         share/emd/emd_cdef.h; do
    [ -f "$prefix/$f" ] || fail "$f not installed"
done
for f in libemd.a libemd.so libemd.so.0 "libemd.so.$version" cmake/emd/emdConfig.cmake \
         cmake/emd/emdConfigVersion.cmake cmake/emd/emdTargets.cmake; do
    [ -e "$libdir/$f" ] || fail "${libdir#"$prefix"/}/$f not installed"
done
[ -L "$libdir/libemd.so.0" ] || fail "libemd.so.0 is not a symlink"
soname=$(readelf -d "$libdir/libemd.so.$version" | sed -n 's/.*(SONAME).*\[\(.*\)\].*/\1/p')
[ "$soname" = libemd.so.0 ] || fail "SONAME is '$soname', expected libemd.so.0"
if grep -n '^[[:space:]]*#\|__attribute__' "$prefix/share/emd/emd_cdef.h"; then
    fail "installed emd_cdef.h is not cdef-clean"
fi
# man pages shipped in the source tree must be installed
for m in $(find "$src/man" -type f -name '*.[1-9]' 2>/dev/null); do
    b=$(basename "$m")
    found=$(find "$prefix" -path '*/man/man*' -name "$b*" | head -n 1)
    [ -n "$found" ] || fail "man page $b not installed"
    echo "  man: ${found#"$prefix"/}"
done
# no absolute path of the build, the staging prefix or the sources may leak
if grep -rlF -e "$tmp/build" -e "$tmp/stage" "$libdir/cmake" "$libdir/pkgconfig" \
        "$prefix/include" "$prefix/share/emd"; then
    fail "installed package files mention the build or staging directory"
fi
echo "  OK"

step "consumer 1: CMake find_package(emd) (shared and static)"
mkdir -p "$tmp/c1/run"
cmake -S "$src/tests/install/consumer" -B "$tmp/c1/build" -G "$gen" -DCMAKE_C_COMPILER="$cc" \
    -DCMAKE_BUILD_TYPE="$build_type" -DCMAKE_PREFIX_PATH="$prefix" ||
    fail "consumer configure"
cmake --build "$tmp/c1/build" -j "$jobs" || fail "consumer build"
readelf -d "$tmp/c1/build/consumer_shared" | grep -q 'NEEDED.*\[libemd\.so\.0\]' ||
    fail "consumer_shared does not link libemd.so.0"
if readelf -d "$tmp/c1/build/consumer_static" | grep -q 'NEEDED.*libemd'; then
    fail "consumer_static links libemd.so"
fi
(cd "$tmp/c1/run" && "$tmp/c1/build/consumer_shared" && "$tmp/c1/build/consumer_static") ||
    fail "CMake consumer run"

step "consumer 2: pkg-config libemd"
mkdir -p "$tmp/c2"
PKG_CONFIG_PATH="$libdir/pkgconfig"
export PKG_CONFIG_PATH
got=$(pkg-config --modversion libemd) || fail "pkg-config cannot find libemd"
[ "$got" = "$version" ] || fail "pkg-config --modversion libemd = $got, expected $version"
cflags=$(pkg-config --cflags libemd)
libs=$(pkg-config --libs libemd)
pcdir=$(pkg-config --variable=libdir libemd)
echo "  pkg-config: $cflags $libs (libdir $pcdir)"
cd "$tmp/c2"
# shellcheck disable=SC2086
"$cc" -std=c99 -pedantic -Wall -Wextra -Werror $cflags "$src/tests/install/consumer/main.c" \
    $libs -lm "-Wl,-rpath,$pcdir" -o consumer_pc || fail "pkg-config consumer build"
./consumer_pc || fail "pkg-config consumer run"

if [ -x "$prefix/bin/iemd" ]; then
    step "installed iemd runs from the relocated prefix"
    "$prefix/bin/iemd" --version || fail "$prefix/bin/iemd --version"
fi

ok=1
printf '\nOK: install tree, find_package(emd) and pkg-config libemd all work\n'
