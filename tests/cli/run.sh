#!/bin/sh
# CLI test runner in the style of zstd's tests/cli-tests (docs/conventions.md §12).
#
#   run.sh --bin-dir DIR --data-dir DIR [--exec-prefix CMD] [--set-exact-output]
#          [--verbose] CASE.sh...
#
# Each case CASE.sh runs with sh in a fresh scratch directory, with the
# programs of --bin-dir first on PATH (wrapped by the exec prefix, e.g.
# EXEC_PREFIX='valgrind -q --error-exitcode=125 --leak-check=full'), and with
#   DATA      the repository's data/ directory,
#   CLI_BIN   tests/cli/bin (awk helpers),
#   CASE_DIR  the directory of the case (for extra fixtures).
# Its results are compared with the files next to it:
#   CASE.exit          expected exit status (missing: 0)
#   CASE.stdout.exact  expected standard output, byte for byte
#   CASE.stdout.glob   expected standard output as one sh pattern
#                      (missing both: the output must be empty)
#   CASE.stderr.exact / CASE.stderr.glob   the same for standard error
# A case that exits 77 without expecting it is skipped (it cannot run here,
# e.g. a memory limit under valgrind); the runner then exits 77 too.
# VTC_EXEC_PREFIX tells a case which prefix wraps the programs.
# --set-exact-output rewrites the .exact files (and .exit) from the run.
set -u

bin_dir=
data_dir=
exec_prefix=${EXEC_PREFIX:-}
set_exact=0
verbose=0
while [ $# -gt 0 ]; do
    case $1 in
    --bin-dir) bin_dir=$2; shift 2 ;;
    --data-dir) data_dir=$2; shift 2 ;;
    --exec-prefix) exec_prefix=$2; shift 2 ;;
    --set-exact-output) set_exact=1; shift ;;
    --verbose) verbose=1; shift ;;
    --) shift; break ;;
    -*) echo "run.sh: unknown option $1" >&2; exit 2 ;;
    *) break ;;
    esac
done
if [ -z "$bin_dir" ] || [ -z "$data_dir" ] || [ $# -eq 0 ]; then
    echo "usage: run.sh --bin-dir DIR --data-dir DIR [--exec-prefix CMD] [--set-exact-output] [--verbose] CASE.sh..." >&2
    exit 2
fi

abs() { (cd "$1" && pwd); }
bin_dir=$(abs "$bin_dir") || exit 2
data_dir=$(abs "$data_dir") || exit 2
cli_bin=$(abs "$(dirname "$0")/bin") || exit 2

work=$(mktemp -d "${TMPDIR:-/tmp}/vtc-cli.XXXXXX") || exit 2
trap 'rm -rf "$work"' EXIT
mkdir "$work/wrap"
for prog in "$bin_dir"/*; do
    [ -f "$prog" ] && [ -x "$prog" ] || continue
    name=$(basename "$prog")
    printf '#!/bin/sh\nexec %s "%s" "$@"\n' "$exec_prefix" "$prog" > "$work/wrap/$name"
    chmod +x "$work/wrap/$name"
done

# compare KIND(stdout|stderr) ACTUAL_FILE CASE_BASE
compare() {
    kind=$1 actual=$2 base=$3
    if [ -f "$base.$kind.exact" ]; then
        if cmp -s "$base.$kind.exact" "$actual"; then return 0; fi
        echo "  $kind differs from $base.$kind.exact:"
        diff -u "$base.$kind.exact" "$actual" | sed 's/^/    /' | head -n 60
        return 1
    elif [ -f "$base.$kind.glob" ]; then
        pattern=$(cat "$base.$kind.glob")
        got=$(cat "$actual")
        # shellcheck disable=SC2254
        case $got in
        $pattern) return 0 ;;
        esac
        echo "  $kind does not match $base.$kind.glob:"
        sed 's/^/    | /' "$actual" | head -n 60
        return 1
    elif [ -s "$actual" ]; then
        echo "  unexpected $kind:"
        sed 's/^/    | /' "$actual" | head -n 60
        return 1
    fi
    return 0
}

failed=0
passed=0
skipped=0
for case_file in "$@"; do
    case_dir=$(abs "$(dirname "$case_file")")
    case_name=$(basename "$case_file" .sh)
    base=$case_dir/$case_name
    scratch=$work/scratch.$case_name
    rm -rf "$scratch"
    mkdir "$scratch"
    (
        cd "$scratch" || exit 127
        PATH=$work/wrap:$PATH DATA=$data_dir CLI_BIN=$cli_bin CASE_DIR=$case_dir \
            VTC_EXEC_PREFIX=$exec_prefix LC_ALL=C sh "$base.sh" > "$work/stdout" 2> "$work/stderr" < /dev/null
    )
    rc=$?
    want=0
    [ -f "$base.exit" ] && want=$(cat "$base.exit")
    if [ "$rc" -eq 77 ] && [ "$want" != 77 ]; then
        skipped=$((skipped + 1))
        echo "SKIP $case_name: $(tail -n 1 "$work/stdout")"
        continue
    fi
    if [ "$set_exact" -eq 1 ]; then
        for kind in stdout stderr; do
            if [ ! -f "$base.$kind.glob" ] && { [ -s "$work/$kind" ] || [ -f "$base.$kind.exact" ]; }; then
                cp "$work/$kind" "$base.$kind.exact"
            fi
        done
        if [ "$rc" -ne 0 ] || [ -f "$base.exit" ]; then echo "$rc" > "$base.exit"; fi
        want=$rc
    fi
    ok=1
    msg=
    if [ "$rc" != "$want" ]; then
        ok=0
        msg="  exit status $rc, expected $want"
    fi
    out=$(compare stdout "$work/stdout" "$base") || ok=0
    err=$(compare stderr "$work/stderr" "$base") || ok=0
    if [ $ok -eq 1 ]; then
        passed=$((passed + 1))
        [ $verbose -eq 1 ] && echo "PASS $case_name"
        rm -rf "$scratch"
    else
        failed=$((failed + 1))
        echo "FAIL $case_name"
        [ -n "$msg" ] && echo "$msg"
        [ -n "$out" ] && echo "$out"
        [ -n "$err" ] && echo "$err"
    fi
done
echo "$passed passed, $failed failed, $skipped skipped"
[ $failed -eq 0 ] || exit 1
[ $passed -eq 0 ] && [ $skipped -gt 0 ] && exit 77
exit 0
