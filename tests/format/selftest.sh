#!/bin/sh
# check_format.sh must refuse a misformatted file and accept a formatted one.
#   selftest.sh CHECK_FORMAT_SH CLANG_FORMAT_FILE WORKDIR
set -u
check=$1 style=$2 dir=$3
rm -rf "$dir" && mkdir -p "$dir" || exit 1
cp "$style" "$dir/.clang-format" || exit 1
printf 'int\nf(void)\n{\n    return 0;\n}\n' > "$dir/good.c"
sh "$check" "$dir" > "$dir/good.log" 2>&1
rc=$?
[ $rc -eq 77 ] && { cat "$dir/good.log"; exit 77; }
[ $rc -eq 0 ] || { echo "selftest: a formatted file was refused"; cat "$dir/good.log"; exit 1; }
printf 'int f(void){return 0;}\n' > "$dir/bad.c"
if sh "$check" "$dir" > "$dir/bad.log" 2>&1; then
    echo "selftest: a misformatted file was accepted"; cat "$dir/bad.log"; exit 1
fi
grep -q 'bad.c is not formatted' "$dir/bad.log" || { echo "selftest: bad.c not named"; cat "$dir/bad.log"; exit 1; }
echo "selftest: refused bad.c, accepted good.c"
