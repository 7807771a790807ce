#!/bin/sh
# check_lib.sh WHAT LIBEMD_A LIBEMD_F32_A BUILD_DIR FOOTPRINT_MAP STACK_BUDGET TEXT_BUDGET
#
# Firmware checks of libemd built for the Cortex-M4F (firmware/CMakeLists.txt
# registers one CTest test per WHAT).  Tools from VTC_NM, VTC_SIZE,
# VTC_OBJDUMP (default arm-none-eabi-*).  Exit 0 = pass, 1 = fail.
#
#  undefined  libemd_f32.a (float API) needs nothing but memcpy, memmove,
#             memset, memcmp; libemd.a (f32 + f64) needs those and the
#             libgcc soft-float double routines of SOFT_DOUBLE below and
#             nothing else (no libm, no other libc, no other libgcc helper):
#             the M4F's FPU is single precision, so the f64 API is
#             soft-float; each of them must be defined in VTC_LIBGCC
#  double     no object of libemd_f32.a (the f32 object and the shared
#             code) references a soft-float double routine (__aeabi_d*,
#             __aeabi_*2d, __*df*): the float API, option checks and IMF
#             metrics included, does its arithmetic in float; the double
#             options are converted and compared on their bit patterns
#             (emdi_d2f, emdi_dlt, ... in emd_common.c)
#  stack      every frame (-fstack-usage) <= STACK_BUDGET bytes and static
#             (objects chosen by VTC_STACK_OBJS), and the deepest call chain
#             computed from -fcallgraph-info=su <= VTC_CHAIN_BUDGET bytes (no
#             recursion allowed); prints the worst frames and that chain
#  text       .text the linker keeps from libemd_f32.a (the f32 object, the
#             shared emd_common.c.obj, ...) and libgcc for the image of the map
#             (footprint_f32.elf: every EMD/IEMD entry point) <= TEXT_BUDGET;
#             each object is reported
set -eu
what=$1 lib=$2 lib32=$3 dir=$4 map=$5 sbudget=$6 tbudget=$7
nm=${VTC_NM:-arm-none-eabi-nm}
size=${VTC_SIZE:-arm-none-eabi-size}
objdump=${VTC_OBJDUMP:-arm-none-eabi-objdump}
[ -n "$nm" ] || nm=arm-none-eabi-nm
[ -n "$size" ] || size=arm-none-eabi-size
[ -n "$objdump" ] || objdump=arm-none-eabi-objdump

# symbols an archive needs from outside itself
needs() {
    "$nm" -u "$1" | awk 'NF == 2 && $1 == "U" { print $2 }' | sort -u > "$tmp.u"
    "$nm" --defined-only "$1" | awk 'NF == 3 { print $3 }' | sort -u > "$tmp.d"
    comm -23 "$tmp.u" "$tmp.d"
}
tmp=$(mktemp)
trap 'rm -f "$tmp" "$tmp".*' EXIT

# the C library functions GCC may call in freestanding code
MEM='memcpy|memmove|memset|memcmp'
# the libgcc routines the f64 API may call (RTABI soft-float double:
# arithmetic, comparisons, conversions); nothing else of libgcc
SOFT_DOUBLE='__aeabi_dadd __aeabi_dsub __aeabi_drsub __aeabi_dmul __aeabi_ddiv
 __aeabi_dcmpeq __aeabi_dcmplt __aeabi_dcmple __aeabi_dcmpge __aeabi_dcmpgt __aeabi_dcmpun
 __aeabi_d2f __aeabi_f2d __aeabi_i2d __aeabi_ui2d __aeabi_l2d __aeabi_ul2d
 __aeabi_d2iz __aeabi_d2uiz __aeabi_d2lz __aeabi_d2ulz'
# a soft-float double routine by name (RTABI or the generic libgcc names)
DOUBLE_RE='^__aeabi_d|^__aeabi_[a-z0-9]+2d$|df[0-9]?$|dfsf|sfdf|^__(un)?orddf'

case $what in
undefined)
    [ -f "${VTC_LIBGCC:-}" ] || { echo "FAIL: VTC_LIBGCC not set to libgcc.a"; exit 1; }
    "$nm" --defined-only "$VTC_LIBGCC" 2> /dev/null | awk 'NF == 3 { print $3 }' |
        sort -u > "$tmp.gcc"
    echo "$SOFT_DOUBLE" | tr ' ' '\n' | grep . | sort -u > "$tmp.allow"
    rc=0
    for a in "$lib32" "$lib"; do
        needs "$a" > "$tmp.n"
        b=$(basename "$a")
        echo "$b needs from libc: $(grep -xE "$MEM" "$tmp.n" | tr '\n' ' ')"
        echo "$b needs from libgcc: $(grep -vxE "$MEM" "$tmp.n" | tr '\n' ' ')"
        if [ "$a" = "$lib32" ]; then
            bad=$(grep -vxE "$MEM" "$tmp.n" || true)
            what="memcpy/memmove/memset/memcmp"
        else
            bad=$(grep -vxE "$MEM" "$tmp.n" | comm -23 - "$tmp.allow")
            what="memcpy/memmove/memset/memcmp and the soft-double routines"
        fi
        if [ -n "$bad" ]; then
            echo "FAIL: $b needs more than $what: $(echo $bad)"
            rc=1
        fi
        miss=$(grep -vxE "$MEM" "$tmp.n" | comm -12 - "$tmp.allow" | comm -23 - "$tmp.gcc")
        if [ -n "$miss" ]; then
            echo "FAIL: not defined in $VTC_LIBGCC: $(echo $miss)"
            rc=1
        fi
    done
    [ $rc -eq 0 ] && echo "ok: float API: mem* only; f64: + soft-double (allowed: $(echo $SOFT_DOUBLE)); no libm, no malloc, no I/O"
    exit $rc
    ;;
double)
    # per object of libemd_f32.a: the soft-float double routines it
    # references, and the functions that call them (relocations)
    "$nm" -A -u "$lib32" | awk -v re="$DOUBLE_RE" '$NF ~ re { o = $1; sub(/:$/, "", o); print o, $NF }' \
        > "$tmp.ref"
    "$objdump" -dr "$lib32" | awk '
        /^In archive/ { next }
        /file format/ { obj = $1; sub(/:$/, "", obj) }
        /^[0-9a-f]+ <.*>:$/ { fn = $2; gsub(/[<>:]/, "", fn) }
        /R_ARM_(THM_CALL|THM_JUMP24|CALL|JUMP24|ABS32)/ { print obj, fn, $NF }' |
        awk -v re="$DOUBLE_RE" '$3 ~ re' | sort | uniq -c > "$tmp.calls"
    echo "soft-float double calls in libemd_f32.a (count object function routine):"
    sed 's/^/  /' "$tmp.calls" | grep . || echo "  (none)"
    if [ -s "$tmp.ref" ] || [ -s "$tmp.calls" ]; then
        sed 's/^/  referenced: /' "$tmp.ref"
        echo "FAIL: the float library references soft-float double routines"
        exit 1
    fi
    echo "ok: no object of libemd_f32.a references a soft-float double routine"
    ;;
stack)
    # VTC_STACK_OBJS: a regular expression of the object directories looked
    # at (default all libemd objects, e.g. 'emd_fw_(f32|common)' = float API)
    sel=${VTC_STACK_OBJS:-emd_fw_}
    su=$(find "$dir/CMakeFiles" -name '*.su' | grep -E "$sel" | sort)
    ci=$(find "$dir/CMakeFiles" -name '*.ci' | grep -E "$sel" | sort)
    echo "objects: $(echo "$su" | sed 's|.*/||' | tr '\n' ' ')"
    [ -n "$su" ] || { echo "FAIL: no .su files under $dir (-fstack-usage)"; exit 1; }
    echo "largest frames (-fstack-usage, bytes):"
    cat $su | sort -t "$(printf '\t')" -k2,2n | tail -n 8 | sed 's/^/  /'
    rc=0
    if cat $su | awk -F '\t' '$3 != "static" { print; bad = 1 } END { exit !bad }'; then
        echo "FAIL: frames that are not static (above)"
        rc=1
    fi
    worst=$(cat $su | sort -t "$(printf '\t')" -k2,2n | tail -n 1)
    wb=$(echo "$worst" | awk -F '\t' '{ print $2 }')
    echo "worst frame: $worst"
    if [ "$wb" -gt "$sbudget" ]; then
        echo "FAIL: worst frame $wb B > budget $sbudget B"
        rc=1
    fi
    # deepest call chain: longest path through the call graphs of all objects
    # (node = function with its frame, edge = call; callees outside libemd,
    # e.g. memcpy, count 0 here)
    cb=${VTC_CHAIN_BUDGET:-}
    [ -n "$cb" ] || { echo "FAIL: VTC_CHAIN_BUDGET not set"; exit 1; }
    cat $ci | awk -v cb="$cb" '
        function dfs(v,   i, w, d, best, bw) {
            if (v in memo) return memo[v]
            if (onstack[v]) { cycle = cycle " " v; return 0 }
            onstack[v] = 1; best = 0; bw = ""
            for (i = 1; i <= nout[v]; i++) {
                w = out[v, i]; d = dfs(w)
                if (d > best) { best = d; bw = w }
            }
            onstack[v] = 0
            nxt[v] = bw
            return memo[v] = best + frame[v]
        }
        /^node:/ {
            t = $0; sub(/.*title: "/, "", t); sub(/".*/, "", t)
            b = 0
            if (match($0, /[0-9]+ bytes/)) b = substr($0, RSTART, RLENGTH) + 0
            if (!(t in frame) || b > frame[t]) frame[t] = b
        }
        /^edge:/ {
            s = $0; sub(/.*sourcename: "/, "", s); sub(/".*/, "", s)
            d = $0; sub(/.*targetname: "/, "", d); sub(/".*/, "", d)
            if (!((s, d) in seen)) { seen[s, d] = 1; out[s, ++nout[s]] = d }
        }
        END {
            top = ""; tb = -1
            for (v in frame) { x = dfs(v); if (x > tb) { tb = x; top = v } }
            printf "deepest call chain: %d bytes:", tb
            for (v = top; v != ""; v = nxt[v]) printf " %s (%d)", v, frame[v]
            printf "\n"
            if (cycle != "") { print "FAIL: recursion through" cycle; exit 1 }
            if (tb > cb + 0) { printf "FAIL: deepest call chain %d B > budget %d B\n", tb, cb; exit 1 }
            printf "ok: deepest call chain %d B <= %d B\n", tb, cb
        }' || rc=1
    exit $rc
    ;;
text)
    [ -f "$map" ] || { echo "FAIL: no map file $map"; exit 1; }
    # input sections the linker kept (the part of the map after "Linker
    # script and memory map"), summed per archive member
    awk '
        function hex(h,   i, v) {
            v = 0; h = tolower(substr(h, 3))
            for (i = 1; i <= length(h); i++) v = v * 16 + index("0123456789abcdef", substr(h, i, 1)) - 1
            return v
        }
        /^Linker script and memory map/ { on = 1; next }
        !on { next }
        /^ \.[a-zA-Z_.0-9]+$/ { pend = $1; next }
        {
            sec = ""; sz = ""; src = ""
            if ($0 ~ /^ \.[^ ]+ +0x/) { sec = $1; sz = $3; src = $4 }
            else if (pend != "" && $0 ~ /^ +0x[0-9a-f]+ +0x[0-9a-f]+ /) { sec = pend; sz = $2; src = $3 }
            pend = ""
            if (sec == "") next
            if (index(src, "libemd_f32.a(")) { obj = src; sub(/.*\(/, "", obj); sub(/\)$/, "", obj) }
            else if (index(src, "libgcc.a(")) obj = "libgcc.a"
            else next
            if (sec ~ /^\.text/) text[obj] += hex(sz)
            else if (sec ~ /^\.rodata/) ro[obj] += hex(sz)
        }
        END {
            for (o in text) { printf "  %-18s .text %6d B  .rodata %4d B\n", o, text[o], ro[o]; all += text[o] }
            print all + 0, text["emd_f32.c.obj"] + 0 > "/dev/stderr"
        }' "$map" 2> "$tmp.t" | sort
    t=$(awk '{ print $1 }' "$tmp.t")
    t32=$(awk '{ print $2 }' "$tmp.t")
    echo "budget: all the code the linker keeps from libemd_f32.a and libgcc in"
    echo "$(basename "$map" .map): the f32 object (emd_f32.c.obj), the shared"
    echo "emd_common.c.obj (options, presets, layout, strerror, IEEE bit helpers) and"
    echo "libgcc (none expected)"
    echo "whole objects (every function, ensembles, Hilbert and metrics included):"
    "$size" "$lib" | sed 's/^/  /'
    [ "$t32" -gt 0 ] || { echo "FAIL: nothing of emd_f32.c.obj in $map"; exit 1; }
    if [ "$t" -gt "$tbudget" ]; then
        echo "FAIL: f32 library .text $t B (f32 object $t32 B) > budget $tbudget B"
        exit 1
    fi
    echo "ok: f32 library .text $t B (f32 object $t32 B) <= $tbudget B"
    ;;
*)
    echo "check_lib.sh: unknown check $what" >&2
    exit 2
    ;;
esac
