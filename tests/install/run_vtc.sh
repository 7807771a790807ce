#!/bin/sh
# tests/install for libvtc (the twin of run.sh): configure the project, build
# only libvtc (vtc, vtc_static, vtc_cdef) and install the components vtc
# (the .so), vtc_dev (headers, libvtc.a, CMake package, libvtc.pc,
# vtc_cdef.h) and doc (man pages) into a temporary prefix, move the prefix
# elsewhere (the package must be relocatable), then build a small C consumer
# against the installed tree, from clean directories:
#   1. CMake: find_package(vtc) -> vtc::vtc (shared) and vtc::vtc_static
#      (which brings KLU and libm through vtc::klu)
#   2. pkg-config libvtc: shared, and static with --static (Libs.private)
# and run each one: 0.05 s of the seed case; F_wr1_N near the static load.
#
#   run_vtc.sh SOURCE_DIR C_COMPILER GENERATOR BUILD_TYPE VTC_VERSION MAP
# Leaves its work tree in place (and says where) when it fails.
set -eu
src=$1 cc=$2 gen=$3 build_type=$4 version=$5 map=$6
jobs=${VTC_JOBS:-2}
major=${version%%.*}

tmp=$(mktemp -d "${TMPDIR:-/tmp}/vtc-install-test.XXXXXX")
ok=0
finish() {
    if [ $ok -eq 1 ]; then rm -rf "$tmp"; else echo "FAIL: work tree kept in $tmp" >&2; fi
}
trap finish EXIT
step() { printf '\n== %s\n' "$*"; }
fail() { echo "FAIL: $*" >&2; exit 1; }

step "configure + build libvtc + install the vtc, vtc_dev and doc components into $tmp/stage"
cmake -S "$src" -B "$tmp/build" -G "$gen" -DCMAKE_C_COMPILER="$cc" \
    -DCMAKE_BUILD_TYPE="$build_type" -DVTC_BUILD_TESTS=OFF \
    -DCMAKE_INSTALL_PREFIX="$tmp/stage" > "$tmp/configure.log" 2>&1 ||
    { cat "$tmp/configure.log"; fail "configure"; }
cmake --build "$tmp/build" -j "$jobs" --target vtc vtc_static vtc_cdef > "$tmp/build.log" 2>&1 ||
    { tail -n 60 "$tmp/build.log"; fail "build"; }
for c in vtc vtc_dev doc; do
    cmake --install "$tmp/build" --component "$c" > "$tmp/install-$c.log" 2>&1 ||
        { cat "$tmp/install-$c.log"; fail "install --component $c"; }
done

step "the runtime component alone is the shared library"
cmake --install "$tmp/build" --component vtc --prefix "$tmp/rt" > "$tmp/install-rt.log" 2>&1 ||
    { cat "$tmp/install-rt.log"; fail "install --component vtc"; }
rt=$(cd "$tmp/rt" && find . -type f -o -type l | sed 's|^\./||' | sed 's|.*/||' | sort | tr '\n' ' ')
[ "$rt" = "libvtc.so.0 libvtc.so.$version " ] ||
    fail "component vtc installs '$rt', expected libvtc.so.0 libvtc.so.$version"
echo "  $rt"

step "relocate the prefix: $tmp/stage -> $tmp/moved/prefix"
mkdir -p "$tmp/moved"
mv "$tmp/stage" "$tmp/moved/prefix"
prefix=$tmp/moved/prefix
(cd "$prefix" && find . -type f -o -type l | sort | grep -v '/man3/emd_' | sed 's|^\./|  |')

pc=$(find "$prefix" -name libvtc.pc -path '*/pkgconfig/*' | head -n 1)
[ -n "$pc" ] || fail "libvtc.pc not installed"
libdir=$(dirname "$(dirname "$pc")")

step "installed files"
for f in include/vtc/vtc.h include/vtc/vtc_version.h share/vtc/vtc_cdef.h; do
    [ -f "$prefix/$f" ] || fail "$f not installed"
done
for f in libvtc.a libvtc.so libvtc.so.0 "libvtc.so.$version" cmake/vtc/vtcConfig.cmake \
         cmake/vtc/vtcConfigVersion.cmake cmake/vtc/vtcTargets.cmake; do
    [ -e "$libdir/$f" ] || fail "${libdir#"$prefix"/}/$f not installed"
done
[ -L "$libdir/libvtc.so.0" ] || fail "libvtc.so.0 is not a symlink"
soname=$(readelf -d "$libdir/libvtc.so.$version" | sed -n 's/.*(SONAME).*\[\(.*\)\].*/\1/p')
[ "$soname" = "libvtc.so.$major" ] || fail "SONAME is '$soname', expected libvtc.so.$major"
readelf -d "$libdir/libvtc.so.$version" | grep -q 'NEEDED.*\[libklu\.so' ||
    fail "libvtc.so does not record its KLU dependency (NEEDED libklu.so.N)"
if grep -n '^[[:space:]]*#\|__attribute__' "$prefix/share/vtc/vtc_cdef.h"; then
    fail "installed vtc_cdef.h is not cdef-clean"
fi
# the static target names KLU through vtc::klu, never by a path of this machine
grep -Eq 'INTERFACE_LINK_LIBRARIES "(SUNDIALS::[a-z]+;)*vtc::klu;m"' "$libdir/cmake/vtc/vtcTargets.cmake" ||
    fail "vtc::vtc_static's link interface is not vtc::klu;m: $(grep INTERFACE_LINK_LIBRARIES \
        "$libdir/cmake/vtc/vtcTargets.cmake")"
# libvtc(3) and one .so page per exported function
page=$(find "$prefix" -path '*/man/man3/libvtc.3' | head -n 1)
[ -n "$page" ] || fail "man page libvtc.3 not installed"
man3=$(dirname "$page")
for fn in $(sed -n 's/^[[:space:]]*\(vtc_[a-z0-9_]*\);.*/\1/p' "$map"); do
    [ -f "$man3/$fn.3" ] && grep -qx '\.so man3/libvtc\.3' "$man3/$fn.3" ||
        fail "man page link ${man3#"$prefix"/}/$fn.3 missing"
done
echo "  man: ${page#"$prefix"/} and $(ls "$man3" | grep -c '^vtc_') function links"
# no absolute path of the build, the staging prefix or the sources may leak
if grep -rlF -e "$tmp/build" -e "$tmp/stage" -e "$src" "$libdir/cmake/vtc" "$pc" \
        "$prefix/include/vtc" "$prefix/share/vtc"; then
    fail "installed package files mention the build, staging or source directory"
fi
echo "  OK"

step "consumer 1: CMake find_package(vtc) (shared and static)"
mkdir -p "$tmp/c1/run"
cmake -S "$src/tests/install/consumer_vtc" -B "$tmp/c1/build" -G "$gen" \
    -DCMAKE_C_COMPILER="$cc" -DCMAKE_BUILD_TYPE="$build_type" -DCMAKE_PREFIX_PATH="$prefix" ||
    fail "consumer configure"
cmake --build "$tmp/c1/build" -j "$jobs" || fail "consumer build"
readelf -d "$tmp/c1/build/consumer_shared" | grep -q "NEEDED.*\[libvtc\.so\.$major\]" ||
    fail "consumer_shared does not link libvtc.so.$major"
if readelf -d "$tmp/c1/build/consumer_static" | grep -q 'NEEDED.*libvtc'; then
    fail "consumer_static links libvtc.so"
fi
(cd "$tmp/c1/run" && "$tmp/c1/build/consumer_shared" && "$tmp/c1/build/consumer_static") ||
    fail "CMake consumer run"

step "consumer 2: pkg-config libvtc (shared, and static with --static)"
mkdir -p "$tmp/c2"
PKG_CONFIG_PATH="$libdir/pkgconfig"
export PKG_CONFIG_PATH
got=$(pkg-config --modversion libvtc) || fail "pkg-config cannot find libvtc"
[ "$got" = "$version" ] || fail "pkg-config --modversion libvtc = $got, expected $version"
cflags=$(pkg-config --cflags libvtc)
libs=$(pkg-config --libs libvtc)
slibs=$(pkg-config --static --libs libvtc)
pcdir=$(pkg-config --variable=libdir libvtc)
echo "  pkg-config: $cflags $libs (libdir $pcdir); --static: $slibs"
case " $slibs " in
*" -lm "*) ;;
*) fail "pkg-config --static --libs libvtc lacks -lm" ;;
esac
case " $slibs " in
*" -lklu "*) ;;
*) fail "pkg-config --static --libs libvtc lacks -lklu" ;;
esac
cd "$tmp/c2"
# shellcheck disable=SC2086
"$cc" -std=c99 -pedantic -Wall -Wextra -Werror $cflags "$src/tests/install/consumer_vtc/main.c" \
    $libs -lm "-Wl,-rpath,$pcdir" -o consumer_pc || fail "pkg-config consumer build"
./consumer_pc || fail "pkg-config consumer run"
# static: libvtc.a itself, then what --static adds (without -lvtc, which
# would pick the .so)
slibs=$(printf ' %s ' "$slibs" | sed -e 's/ -lvtc / /g')
# shellcheck disable=SC2086
"$cc" -std=c99 -pedantic -Wall -Wextra -Werror $cflags "$src/tests/install/consumer_vtc/main.c" \
    "$pcdir/libvtc.a" $slibs -o consumer_pc_static || fail "pkg-config --static consumer build"
if readelf -d consumer_pc_static | grep -q 'NEEDED.*libvtc'; then
    fail "consumer_pc_static links libvtc.so"
fi
./consumer_pc_static || fail "pkg-config --static consumer run"

ok=1
printf '\nOK: libvtc install tree, find_package(vtc) and pkg-config libvtc all work\n'
