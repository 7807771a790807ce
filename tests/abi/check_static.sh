#!/bin/sh
# Checks on the objects of libemd.a (docs/conventions.md §0.1, §6.5, §7, §12):
#   check_static.sh NM ARCHIVE freestanding  undefined symbols (U or weak w) are
#                                            only memcpy, memmove, memset, memcmp
#                                            (and sanitizer hooks in sanitizer
#                                            builds): no malloc & co., stdio,
#                                            exit/abort or errno
#   check_static.sh NM ARCHIVE data [sanitized]
#                                            no writable static data: no symbol
#                                            in .data/.bss/.tdata/.tbss/COMMON
#                                            (.data.rel.ro = const tables of
#                                            pointers under -fPIC, allowed)
set -eu
nm=$1 ar=$2 mode=$3 sanitized=${4:-}
[ -f "$ar" ] || { echo "FAIL: $ar not found"; exit 1; }
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT

# "member symbol" for every symbol undefined in its member and defined in no
# other member of the archive
"$nm" --defined-only "$ar" | awk 'NF == 3 {print $3}' | sort -u > "$tmp/defined"
"$nm" -A -u "$ar" | sed -n 's/^[^:]*:\([^:]*\): *[Uwv] \(.*\)$/\1 \2/p' | sort -u |
    awk 'NR == FNR {def[$1] = 1; next} !($2 in def)' "$tmp/defined" - > "$tmp/undef"

case $mode in
freestanding)
    allow='^(memcpy|memmove|memset|memcmp|__(asan|ubsan|sanitizer|lsan|msan|tsan|sancov|gcov|llvm_gcov|llvm_profile)[A-Za-z0-9_]*|__stack_chk_fail)$'
    awk '{print $2}' "$tmp/undef" | grep -Ev "$allow" | sort -u > "$tmp/bad" || true
    if [ -s "$tmp/bad" ]; then
        echo "FAIL: undefined symbols outside {memcpy, memmove, memset, memcmp}:"
        while read -r s; do
            awk -v s="$s" '$2 == s {print "    " s " (in " $1 ")"}' "$tmp/undef"
        done < "$tmp/bad"
        exit 1
    fi
    echo "OK: undefined symbols of $(basename "$ar"): $(awk '{print $2}' "$tmp/undef" | \
        grep -Ev '^__(asan|ubsan|sanitizer)' | sort -u | tr '\n' ' ')"
    ;;
data)
    # sysv format: name|value|class|type|size|line|section
    "$nm" -f sysv "$ar" | awk -F'|' -v san="$sanitized" '
        /^Symbols from/ { member = $0; sub(/.*\[/, "", member); sub(/\].*/, "", member); next }
        NF < 7 { next }
        {
            name = $1; cls = $3; sec = $7
            gsub(/[ \t]/, "", name); gsub(/[ \t]/, "", cls); gsub(/[ \t]/, "", sec)
            if (sec ~ /^\.data\.rel\.ro/) next
            w = (sec ~ /^\.(data|bss|tdata|tbss|sdata|sbss)(\.|$)/ || cls == "C")
            if (!w) next
            if (san != "" && name ~ /^(__unnamed_[0-9]+|_*(asan|ubsan|odr_asan|sancov)|___asan|__odr_asan)/) next
            print "    " name " (" cls ", " sec ", in " member ")"
            bad = 1
        }
        END { exit bad ? 1 : 0 }' > "$tmp/bad" || {
        echo "FAIL: writable static data in $(basename "$ar") (docs/conventions.md §6.5: no mutable globals):"
        cat "$tmp/bad"
        exit 1
    }
    echo "OK: no writable data symbols in $(basename "$ar")"
    ;;
*)
    echo "usage: $0 NM ARCHIVE freestanding|data [sanitized]" >&2
    exit 2
    ;;
esac
