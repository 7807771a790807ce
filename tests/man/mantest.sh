#!/bin/sh
# mantest.sh --bin-dir DIR --data-dir DIR [--exec-prefix CMD] PAGE...
#
# The examples of the manual are tests (docs/conventions.md §11): every ".Dl $ command"
# line in the EXAMPLES section of each PAGE runs with sh in a fresh scratch
# directory that has "data" linked to the repository's data/, with the
# programs of --bin-dir first on PATH (wrapped by EXEC_PREFIX, as in
# tests/cli).  A command passes when it exits 0, prints nothing on stderr,
# and writes CSV (to stdout or to *.csv files) whose header is in the
# vtc-csv(5) grammar -- names [A-Za-z][A-Za-z0-9_]* ending in a unit suffix
# -- with at least one data row and the header's field count on every row.
set -u
bin_dir= data_dir= exec_prefix=${EXEC_PREFIX:-}
while [ $# -gt 0 ]; do
    case $1 in
    --bin-dir) bin_dir=$2; shift 2 ;;
    --data-dir) data_dir=$2; shift 2 ;;
    --exec-prefix) exec_prefix=$2; shift 2 ;;
    *) break ;;
    esac
done
[ -n "$bin_dir" ] && [ -n "$data_dir" ] && [ $# -gt 0 ] || {
    echo "usage: mantest.sh --bin-dir DIR --data-dir DIR [--exec-prefix CMD] PAGE..." >&2; exit 2; }
bin_dir=$(cd "$bin_dir" && pwd) && data_dir=$(cd "$data_dir" && pwd) || exit 2

work=$(mktemp -d "${TMPDIR:-/tmp}/vtc-mantest.XXXXXX") || exit 2
trap 'rm -rf "$work"' EXIT
mkdir "$work/wrap"
for prog in "$bin_dir"/*; do
    [ -f "$prog" ] && [ -x "$prog" ] || continue
    printf '#!/bin/sh\nexec %s "%s" "$@"\n' "$exec_prefix" "$prog" > "$work/wrap/$(basename "$prog")"
    chmod +x "$work/wrap/$(basename "$prog")"
done

check_csv() {
    awk -F, '
    BEGIN { nu = split("s m m_s m_s2 rad rad_s N N_m Pa Hz 1_m kg km_h 1", u, " ") }
    NR == 1 {
        nf = NF
        for (i = 1; i <= NF; i++) {
            if ($i !~ /^[A-Za-z][A-Za-z0-9_]*$/) { print "bad column name \"" $i "\""; bad = 1 }
            ok = 0
            for (k = 1; k <= nu; k++) {
                s = "_" u[k]
                if (length($i) > length(s) && substr($i, length($i) - length(s) + 1) == s) ok = 1
            }
            if (!ok) { print "no unit suffix: " $i; bad = 1 }
        }
        next
    }
    NF != nf { print "line " NR ": " NF " fields, header has " nf; bad = 1; exit }
    { rows++ }
    END {
        if (NR == 0) { print "no output"; exit 1 }
        if (!rows) { print "header only"; bad = 1 }
        exit bad
    }' "$1"
}

passed=0 failed=0 n=0
for page in "$@"; do
    name=$(basename "$page")
    # the .Dl $ lines of the EXAMPLES section, with the roff escapes undone
    sed -n '/^\.Sh EXAMPLES/,/^\.Sh /p' "$page" | sed -n 's/^\.Dl \$ //p' |
        sed -e 's/\\-/-/g' -e 's/\\&//g' -e 's/\\e/\\/g' > "$work/cmds"
    if [ ! -s "$work/cmds" ]; then
        continue
    fi
    while IFS= read -r cmd; do
        n=$((n + 1))
        dir=$work/ex$n
        mkdir "$dir" && ln -s "$data_dir" "$dir/data"
        (cd "$dir" && PATH=$work/wrap:$PATH LC_ALL=C sh -c "$cmd" > "$work/out" 2> "$work/err" < /dev/null)
        rc=$?
        why=
        [ $rc -eq 0 ] || why="exit status $rc"
        [ -s "$work/err" ] && why="$why${why:+; }stderr: $(head -n 3 "$work/err")"
        outputs=
        [ -s "$work/out" ] && outputs=$work/out
        for f in "$dir"/*.csv; do [ -f "$f" ] && outputs="$outputs $f"; done
        [ -n "$outputs" ] || why="$why${why:+; }no CSV output"
        for f in $outputs; do
            msg=$(check_csv "$f") || why="$why${why:+; }$(basename "$f"): $msg"
        done
        if [ -z "$why" ]; then
            passed=$((passed + 1)); echo "ok $name: $cmd"
        else
            failed=$((failed + 1)); echo "FAIL $name: $cmd"; echo "    $why"
        fi
        rm -rf "$dir"
    done < "$work/cmds"
done
echo "$passed passed, $failed failed"
[ $failed -eq 0 ] && [ $passed -gt 0 ]
