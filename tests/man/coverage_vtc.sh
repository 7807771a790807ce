#!/bin/sh
# coverage_vtc.sh MAP HEADER PAGE SODIR: libvtc.3 documents the whole API
# (the libvtc twin of coverage.sh):
#   every symbol exported by the version script MAP has a .Nm entry, a
#   .Fn/.Fo synopsis line and a ".so man3/libvtc.3" page in SODIR;
#   every function declared in HEADER is exported by MAP (so that the first
#   check covers the whole header);
#   every status code of enum vtc_status in HEADER has an ERRORS entry;
#   every field of vtc_params, vtc_param_desc, vtc_derived and vtc_csc has a
#   ".It Va" entry (vtc_params: the generated parameter table);
#   every other VTC_* constant of HEADER is mentioned.
set -u
map=$1 header=$2 page=$3 sodir=$4
bad=0
miss() { echo "libvtc.3: $*"; bad=1; }
syms=$(sed -n 's/^[[:space:]]*\(vtc_[a-z0-9_]*\);.*/\1/p' "$map")
[ -n "$syms" ] || miss "no symbols found in $map"
for s in $syms; do
    grep -q "^\.Nm $s\( ,\)\{0,1\}$" "$page" || miss "no .Nm $s"
    grep -q "^\.F[no] $s\( \|$\)" "$page" || miss "no synopsis for $s"
    [ -f "$sodir/$s.3" ] && grep -qx '\.so man3/libvtc\.3' "$sodir/$s.3" || miss "no page $sodir/$s.3"
done
for f in $(sed -n 's/^VTC_API .*[ *]\(vtc_[a-z0-9_]*\)(.*/\1/p' "$header"); do
    printf '%s\n' $syms | grep -qx "$f" || miss "$f is declared in vtc.h but not in $(basename "$map")"
done
errs=$(sed -n '/^\.Sh ERRORS/,/^\.Sh /p' "$page")
codes=$(sed -n '/^enum vtc_status/,/^};/s/^[[:space:]]*\(VTC_[A-Z]*\) = .*/\1/p' "$header")
[ -n "$codes" ] || miss "no status codes found in $header"
for c in $codes; do
    [ "$c" = VTC_OK ] && continue
    printf '%s\n' "$errs" | grep -q "^\.It Dv $c$" || miss "no ERRORS entry for $c"
done
# field names of 'typedef struct NAME { ... } NAME;', several per declaration
fields() {
    awk -v s="$1" '
        $0 ~ "^typedef struct " s " \\{" { on = 1; next }
        on && $0 ~ "^} " s ";" { on = 0 }
        on { sub(/\/\*.*$/, ""); buf = buf " " $0 }
        END {
            n = split(buf, decl, ";")
            for (i = 1; i <= n; i++) {
                d = decl[i]; gsub(/\*/, " ", d); gsub(/,/, " , ", d)
                m = split(d, t, " ")
                for (k = 2; k <= m; k++)
                    if (t[k] != "," && (k == m || t[k + 1] == ",")) print t[k]
            }
        }' "$header"
}
nf=0
for st in vtc_params vtc_param_desc vtc_derived vtc_csc; do
    list=$(fields $st)
    [ -n "$list" ] || miss "no fields of $st found in $header"
    for f in $list; do
        [ "$f" = reserved ] && continue
        nf=$((nf + 1))
        grep -q "^\.It Va \(.* \)\{0,1\}$f\( .*\)\{0,1\}$" "$page" ||
            miss "no .It Va entry for field $f of $st"
    done
done
for c in $(grep -o 'VTC_[A-Z][A-Z0-9_]*' "$header" | sort -u); do
    case $c in VTC_API|VTC_BUILDING|VTC_FFI_CDEF|VTC_VTC_H) continue ;; esac
    grep -q "$c" "$page" || miss "$c not mentioned"
done
[ $bad -eq 0 ] && echo "ok: $(echo $syms | wc -w) functions, $(echo $codes | wc -w) statuses, $nf fields and the constants documented"
exit $bad
