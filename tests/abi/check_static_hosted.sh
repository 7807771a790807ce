#!/bin/sh
# Checks on a hosted library archive that may allocate (libvtc.a;
# docs/conventions.md §0, §6, §13: no I/O, no printing):
#   check_static_hosted.sh NM ARCHIVE noio
#       no reference to stdio streams or printing, file or process I/O,
#       exit/abort/assert, getenv, signals or locale: formatting into a
#       buffer (snprintf, vsnprintf) is allowed
# The "no writable data" check is check_static.sh's "data" mode.
set -eu
nm=$1 ar=$2 mode=$3
[ -f "$ar" ] || { echo "FAIL: $ar not found"; exit 1; }
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT

"$nm" --defined-only "$ar" | awk 'NF == 3 {print $3}' | sort -u > "$tmp/defined"
"$nm" -A -u "$ar" | sed -n 's/^[^:]*:\([^:]*\): *U \(.*\)$/\1 \2/p' | sort -u |
    awk 'NR == FNR {def[$1] = 1; next} !($2 in def)' "$tmp/defined" - > "$tmp/undef"

case $mode in
noio)
    deny='^(printf|fprintf|vprintf|vfprintf|dprintf|vdprintf|puts|fputs|putchar|fputc|putc|_IO_putc|fwrite|fread|fopen|fdopen|freopen|fclose|fflush|perror|getchar|fgets|fgetc|getc|scanf|fscanf|stdin|stdout|stderr|__printf_chk|__fprintf_chk|__vfprintf_chk|__vprintf_chk|open|open64|creat|read|write|close|abort|exit|_exit|_Exit|quick_exit|atexit|__assert_fail|getenv|secure_getenv|setlocale|signal|sigaction|raise|system|popen)$'
    awk -v re="$deny" '$2 ~ re {print "    " $2 " (in " $1 ")"}' "$tmp/undef" > "$tmp/bad"
    if [ -s "$tmp/bad" ]; then
        echo "FAIL: $(basename "$ar") references I/O, printing or process functions:"
        cat "$tmp/bad"
        exit 1
    fi
    echo "OK: no stdio/file I/O, no exit/abort/assert, no getenv/locale/signals in $(basename "$ar")"
    echo "  external references: $(awk '{print $2}' "$tmp/undef" |
        grep -Ev '^__(asan|ubsan|sanitizer)' | sort -u | tr '\n' ' ')"
    ;;
*)
    echo "usage: $0 NM ARCHIVE noio" >&2
    exit 2
    ;;
esac
