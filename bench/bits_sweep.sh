#!/bin/sh
# bits_sweep.sh REV [WORKDIR]
#
# Are the decompositions of the working tree's libemd bit for bit those of
# revision REV?  Builds tests/emd/fast_bits.c with the host C compiler
# (-std=c99 -O2, as gen_vectors) against the lib/emd of REV (git archive) and
# of the working tree, each as the host code and with -DEMDI_HOST_FAST=0 (the
# firmware's small code), runs it twice (`fast_bits`, the CTest set, and
# `fast_bits --sweep`, the wide sweep of 13 200 lines) and compares: exit 0
# and "same" when every line of every build equals REV's host code.  The
# sweep is the working tree's fast_bits.c for every build (REV's may predate
# --sweep); the CTest set is each tree's own.
# Then the firmware logger library's configuration (-DEMDI_HOST_FAST=0 and
# the EMD_WITH_* options of the logger at 0, LOGGER_DEFS): the sweep skips
# the option sets it refuses (EMD_ENOTBUILT), and every line it prints must
# be a line of REV's host code ("subset").
#   sh bench/bits_sweep.sh HEAD~8
set -eu
rev=$1
root=$(cd "$(dirname "$0")/.." && pwd)
w=${2:-$(mktemp -d)}
mkdir -p "$w/base" "$w/gen/emd"
git -C "$root" archive "$rev" lib/emd include tests/emd/fast_bits.c | tar -x -C "$w/base"
sed -e 's/@EMD_VERSION_MAJOR@/0/g' -e 's/@EMD_VERSION_MINOR@/0/g' -e 's/@EMD_VERSION_PATCH@/0/g' \
    -e 's/@EMD_VERSION@/0.0.0/g' "$root/lib/emd/emd_version.h.in" > "$w/gen/emd/emd_version.h"
cc=${CC:-cc}
compile() { # LIBROOT PROG OUT FLAGS
    s="$1/lib/emd"
    # shellcheck disable=SC2086
    "$cc" -std=c99 -O2 -fno-math-errno -DEMD_BUILDING -DEMD_HAVE_F32 -DEMD_HAVE_F64 $4 \
        -D_POSIX_C_SOURCE=200809L -D_DEFAULT_SOURCE -I"$1/include" -I"$w/gen" \
        "$s/emd_common.c" "$s/ens_common.c" "$s/hht_common.c" "$s/emd_f32.c" "$s/emd_f64.c" \
        "$2" -lm -o "$3"
}
build() { # SRCROOT NAME FLAGS
    compile "$1" "$root/tests/emd/fast_bits.c" "$w/$2.sweep" "$3"
    "$w/$2.sweep" --sweep > "$w/$2.bits_sweep.txt"
    if cmp -s "$1/tests/emd/fast_bits.c" "$root/tests/emd/fast_bits.c"; then
        cp "$w/$2.sweep" "$w/$2.fast_bits"
    else
        compile "$1" "$1/tests/emd/fast_bits.c" "$w/$2.fast_bits" "$3"
    fi
    "$w/$2.fast_bits" > "$w/$2.fast_bits.txt"
}
build "$w/base" base ""
build "$root" new ""
build "$root" new-small "-DEMDI_HOST_FAST=0"
logger=${LOGGER_DEFS:-"-DEMD_WITH_EFM=0 -DEMD_WITH_SEGMENTS=0 -DEMD_WITH_COUNT_STOPS=0
 -DEMD_WITH_SIMPLE_ENDS=0 -DEMD_WITH_PYEMD=0"}
build "$root" logger "-DEMDI_HOST_FAST=0 $(echo $logger)"
rc=0
for v in new new-small; do
    for p in bits_sweep fast_bits; do
        if cmp -s "$w/base.$p.txt" "$w/$v.$p.txt"; then
            echo "same: $v $p ($(wc -l < "$w/$v.$p.txt") lines)"
        else
            echo "DIFFERENT: $v $p (diff $w/base.$p.txt $w/$v.$p.txt)"
            rc=1
        fi
    done
done
for p in bits_sweep fast_bits; do
    sort "$w/base.$p.txt" > "$w/base.$p.sorted"
    # the decompositions the logger refused (status EMD_ENOTBUILT, -8) aside
    grep -v ' rc=-8 ' "$w/logger.$p.txt" | sort > "$w/logger.$p.sorted" || true
    refused=$(grep -c ' rc=-8 ' "$w/logger.$p.txt" || true)
    extra=$(comm -23 "$w/logger.$p.sorted" "$w/base.$p.sorted" | wc -l)
    if [ "$extra" -eq 0 ] && [ -s "$w/logger.$p.sorted" ]; then
        echo "subset: logger $p ($(wc -l < "$w/logger.$p.sorted") of $(wc -l < "$w/base.$p.txt") lines; $refused refused with EMD_ENOTBUILT)"
    else
        echo "DIFFERENT: logger $p: $extra lines not in $rev's output (comm -23 $w/logger.$p.sorted $w/base.$p.sorted)"
        rc=1
    fi
done
exit $rc
