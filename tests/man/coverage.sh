#!/bin/sh
# coverage.sh MAP HEADER PAGE SODIR: libemd.3 documents the whole API.
#   every symbol exported by the version script MAP has a .Nm entry, a
#   .Fn/.Fo synopsis line and a ".so man3/libemd.3" page in SODIR;
#   every status code of enum emd_status in HEADER has an ERRORS entry;
#   every field of emd_opts and emd_imf_info has a ".It Va" entry;
#   every EMD_PRESET_* and EMD_F_* constant is mentioned.
set -u
map=$1 header=$2 page=$3 sodir=$4
bad=0
miss() { echo "libemd.3: $*"; bad=1; }
syms=$(sed -n 's/^[[:space:]]*\(emd_[a-z0-9_]*\);.*/\1/p' "$map")
[ -n "$syms" ] || miss "no symbols found in $map"
for s in $syms; do
    grep -q "^\.Nm $s\( ,\)\{0,1\}$" "$page" || miss "no .Nm $s"
    grep -q "^\.F[no] $s\( \|$\)" "$page" || miss "no synopsis for $s"
    [ -f "$sodir/$s.3" ] && grep -qx '\.so man3/libemd\.3' "$sodir/$s.3" || miss "no page $sodir/$s.3"
done
errs=$(sed -n '/^\.Sh ERRORS/,/^\.Sh /p' "$page")
for c in $(sed -n '/^enum emd_status/,/^};/s/^[[:space:]]*\(EMD_[A-Z]*\) = .*/\1/p' "$header"); do
    [ "$c" = EMD_OK ] && continue
    printf '%s\n' "$errs" | grep -q "^\.It Dv $c$" || miss "no ERRORS entry for $c"
done
fields() { sed -n "/^typedef struct $1 {/,/^} $1;/s/^[[:space:]]*[a-z0-9_]* \([a-z0-9_]*\);.*/\1/p" "$header"; }
for f in $(fields emd_opts) $(fields emd_imf_info); do
    [ "$f" = reserved ] && continue
    grep -q "^\.It Va \(.* \)\{0,1\}$f\( ,.*\)\{0,1\}$" "$page" || miss "no .It Va entry for field $f"
done
for c in $(grep -o 'EMD_PRESET_[A-Z_]*\|EMD_F_[A-Z_]*' "$header" | sort -u); do
    grep -q "$c" "$page" || miss "$c not mentioned"
done
[ $bad -eq 0 ] && echo "ok: $(echo $syms | wc -w) functions, statuses, fields and constants documented"
exit $bad
