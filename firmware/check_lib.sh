#!/bin/sh
# check_lib.sh WHAT LIBEMD_A LIBEMD_F32_A BUILD_DIR FOOTPRINT_MAP STACK_BUDGET TEXT_BUDGET
#
# Firmware checks of libemd built for the Cortex-M4F (firmware/CMakeLists.txt
# registers one CTest test per WHAT).  Tools from VTC_NM, VTC_SIZE,
# VTC_OBJDUMP (default arm-none-eabi-*).  Exit 0 = pass, 1 = fail.
#
#  undefined  libemd_f32.a (float API) and libemd.a (f32 + f64) need nothing
#             but memcpy, memmove, memset, memcmp and libgcc's run-time ABI
#             helpers (checked against VTC_LIBGCC; the M4F's FPU is single
#             precision, so the f64 API, the double options' validation and
#             the metrics' double sums are libgcc soft-float)
#  double     no function of the f32 object calls a soft-float double routine
#             (__aeabi_d*): the float API does its arithmetic in float.  The
#             exceptions are the IMF metrics, whose results are double and
#             which accumulate in double for both real types by design
#             (docs/libemd.md section 9): emd_energy_f32, emd_orthogonality_f32,
#             emd_end_effect_f32 and their row scan hhti_rows_scan_f32; they
#             are separate sections that a firmware not calling them drops
#  stack      every frame (-fstack-usage) <= STACK_BUDGET bytes and static
#             (objects chosen by VTC_STACK_OBJS);
#             prints the worst frames and the deepest call chain computed
#             from -fcallgraph-info=su (no recursion allowed)
#  text       .text the linker keeps from the f32 object for an image that
#             calls every EMD/IEMD entry point (footprint_f32.elf) <= TEXT_BUDGET
#             (the shared emd_common.c.obj and libgcc are reported beside it)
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

case $what in
undefined)
    # libgcc of this multilib (VTC_LIBGCC): the helpers it defines may stay
    # undefined in libemd (the compiler always links libgcc)
    [ -f "${VTC_LIBGCC:-}" ] || { echo "FAIL: VTC_LIBGCC not set to libgcc.a"; exit 1; }
    "$nm" --defined-only "$VTC_LIBGCC" 2> /dev/null | awk 'NF == 3 { print $3 }' |
        sort -u > "$tmp.gcc"
    rc=0
    for a in "$lib32" "$lib"; do
        needs "$a" > "$tmp.n"
        b=$(basename "$a")
        echo "$b needs from libc: $(grep -xE 'memcpy|memmove|memset|memcmp' "$tmp.n" | tr '\n' ' ')"
        echo "$b needs from libgcc: $(comm -12 "$tmp.n" "$tmp.gcc" | tr '\n' ' ')"
        bad=$(grep -vxE 'memcpy|memmove|memset|memcmp' "$tmp.n" | comm -23 - "$tmp.gcc")
        if [ -n "$bad" ]; then
            echo "FAIL: $b needs more than memcpy/memmove/memset/memcmp and libgcc: $(echo $bad)"
            rc=1
        fi
    done
    [ $rc -eq 0 ] && echo "ok: no libc beyond mem*, no libm, no malloc, no I/O"
    exit $rc
    ;;
double)
    "$objdump" -dr "$lib32" | awk '
        /^In archive/ { next }
        /file format/ { obj = $1; sub(/:$/, "", obj) }
        /^[0-9a-f]+ <.*>:$/ { fn = $2; gsub(/[<>:]/, "", fn) }
        /R_ARM_THM_(CALL|JUMP24)/ && obj ~ /emd_f32/ { print fn, $NF }' |
        sort | uniq -c > "$tmp.calls"
    echo "soft-float calls of emd_f32.c.obj (count function routine):"
    sed 's/^/  /' "$tmp.calls" | grep '__aeabi' || echo "  (none)"
    metrics='emd_energy_f32|emd_orthogonality_f32|emd_end_effect_f32|hhti_rows_scan_f32'
    if awk '$3 ~ /^__aeabi_d/' "$tmp.calls" | grep -qvE " ($metrics) "; then
        awk '$3 ~ /^__aeabi_d/' "$tmp.calls" | grep -vE " ($metrics) " | sed 's/^/  not allowed: /' 
        echo "FAIL: the f32 object calls soft-float double routines (__aeabi_d*)"
        exit 1
    fi
    echo "ok: no __aeabi_d* in the f32 object outside the metrics ($metrics)"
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
    cat $ci | awk '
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
            for (o in text) printf "  %-18s .text %6d B  .rodata %4d B\n", o, text[o], ro[o]
            print text["emd_f32.c.obj"] + 0 > "/dev/stderr"
        }' "$map" 2> "$tmp.t" | sort
    t=$(cat "$tmp.t")
    echo "budget: the f32 EMD + IEMD object code (emd_f32.c.obj) kept in footprint_f32.elf;"
    echo "emd_common.c.obj (options, presets, layout, strerror: shared by f32 and f64) and"
    echo "libgcc (soft-float double for the double options) are shown, not budgeted"
    echo "whole objects (every function, ensembles, Hilbert and metrics included):"
    "$size" "$lib" | sed 's/^/  /'
    [ "$t" -gt 0 ] || { echo "FAIL: nothing of libemd_f32.a in $map"; exit 1; }
    if [ "$t" -gt "$tbudget" ]; then
        echo "FAIL: f32 EMD + IEMD .text $t B > budget $tbudget B"
        exit 1
    fi
    echo "ok: f32 EMD + IEMD .text $t B <= $tbudget B"
    ;;
*)
    echo "check_lib.sh: unknown check $what" >&2
    exit 2
    ;;
esac
