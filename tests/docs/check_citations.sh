#!/bin/sh
# check_citations.sh SRCDIR: the repository explains itself.
#   1. No tracked file cites a document that is not in the repository: the
#      planning documents the project started from (by their bare names),
#      anything under ../shared, or an issue-tracker number.
#   2. Every citation "docs/NAME.md" names a file in SRCDIR/docs, and every
#      relative link "(NAME.md)" inside docs/*.md a file next to it.
#   3. Every "docs/NAME.md §N[.M]" names a section of that document: a
#      heading "## N." (or "### N.M"), or item M. of the list in section N;
#      "docs/NAME.md VN" names a row "| VN |" of its table.
# Files: `git ls-files` when SRCDIR is a git work tree, else every file under
# SRCDIR except build trees; never tests/docs/ itself (this checker and its
# planted offences).  Prints each offence as FILE:LINE: TEXT and
# exits 1 if there is any, 0 otherwise.
#
# check_citations.sh --selftest: runs the checks on a small tree with one
# offence of each kind and on a clean one, and fails unless the first is
# refused (with every offence reported) and the second accepted.
set -u

if [ "${1:-}" = "--selftest" ]; then
    t=$(mktemp -d "${TMPDIR:-/tmp}/check_citations.XXXXXX") || exit 1
    trap 'rm -rf "$t"' EXIT HUP INT TERM
    mkdir -p "$t/bad/docs" "$t/good/docs" "$t/bad/build/x"
    # the forbidden words are split so that this script does not contain them
    {
        printf '## 1. One\n1. first item\n2. second item\n## 2. Two\n### 2.1 Sub\n| V1 | row |\n'
    } > "$t/bad/docs/a.md"
    cp "$t/bad/docs/a.md" "$t/good/docs/a.md"
    {
        printf '%s\n' "/* see mod""el.md 5.2 */"
        printf '%s\n' "# (is""sue 5) and ../sha""red/docs/x"
        printf '%s\n' "see docs/missing.md and docs/a.md §3 and docs/a.md §2.4 and docs/a.md V9"
        printf '%s\n' "[link](nothere.md)"
    } > "$t/bad/docs/b.md"
    printf '%s\n' "see sty""le.md B9" > "$t/bad/build/x/ignored.txt"
    printf '%s\n' "see docs/a.md §1, docs/a.md §1.2, docs/a.md §2.1, docs/a.md V1, [a](a.md)" \
        > "$t/good/docs/b.md"
    out=$(sh "$0" "$t/bad" 2>&1)
    rc=$?
    fail=0
    if [ "$rc" -ne 1 ]; then
        echo "selftest: bad tree: exit $rc, expected 1"
        fail=1
    fi
    for want in 'b.md:1:' 'b.md:2:' 'docs/missing.md' '§3' '§2.4' 'V9' 'nothere.md'; do
        case "$out" in
        *"$want"*) ;;
        *)
            echo "selftest: bad tree: no report containing '$want'"
            fail=1
            ;;
        esac
    done
    case "$out" in
    *ignored.txt*)
        echo "selftest: a build tree was searched"
        fail=1
        ;;
    esac
    n=$(printf '%s\n' "$out" | grep -c 'docs/b[.]md:')
    if [ "$n" -ne 7 ]; then
        echo "selftest: bad tree: $n offences reported, expected 7:"
        fail=1
    fi
    if ! gout=$(sh "$0" "$t/good" 2>&1); then
        echo "selftest: clean tree refused:"
        printf '%s\n' "$gout"
        fail=1
    fi
    [ "$fail" -eq 0 ] || { printf '%s\n' "$out"; exit 1; }
    echo "selftest: 7 offences found in the bad tree, none in the clean one"
    exit 0
fi

src=${1:?usage: check_citations.sh SRCDIR | --selftest}
cd "$src" || exit 1

list=$(mktemp "${TMPDIR:-/tmp}/check_citations.XXXXXX") || exit 1
trap 'rm -f "$list"' EXIT HUP INT TERM
if git rev-parse --is-inside-work-tree > /dev/null 2>&1 &&
    [ "$(git rev-parse --show-toplevel 2> /dev/null)" = "$(pwd -P)" ]; then
    git ls-files > "$list"
else
    find . \( -name .git -o -name 'build*' -o -name '_build*' -o -name __pycache__ \
        -o -name .venv -o -name venv \) -prune -o -type f -print | sed 's|^\./||' > "$list"
fi
grep -v '^tests/docs/' "$list" > "$list.t"
mv "$list.t" "$list"

status=0

# 1. documents outside the repository, issue numbers (text files only)
bad='(^|[^-A-Za-z0-9_/])(model|iemd|cli|style|peers|toolchain|architecture|aba)[.]md'
bad="$bad|[.][.]/shared|[Ii]ssues? ?#?[0-9]+"
hits=$(tr '\n' '\0' < "$list" | xargs -0 grep -InE "$bad" -- 2> /dev/null)
if [ -n "$hits" ]; then
    printf '%s\n' "$hits" | sed 's/^/outside the repository: /'
    status=1
fi

# 2 and 3. citations of docs/NAME.md, sections, labels; links inside docs/
hits=$(tr '\n' '\0' < "$list" | xargs -0 grep -InE 'docs/[A-Za-z0-9_.-]+[.]md|[(][A-Za-z0-9_-]+[.]md[)#]' -- 2> /dev/null |
    awk -v root="$(pwd -P)" '
    function sections(doc,   line, n, top, m, lab) {
        if (doc in loaded) return loaded[doc]
        loaded[doc] = 0
        if ((getline line < doc) < 0) return 0
        loaded[doc] = 1
        top = ""
        do {
            if (line ~ /^#+ [0-9]+(\.[0-9]+)*[. ]/) {
                lab = line; sub(/^#+ /, "", lab)
                match(lab, /^[0-9]+(\.[0-9]+)*/); lab = substr(lab, 1, RLENGTH)
                sec[doc, lab] = 1
                if (lab !~ /\./) top = lab
            } else if (top != "" && line ~ /^ ?[0-9]+\. /) {
                m = line; sub(/^ ?/, "", m); sub(/\..*$/, "", m)
                sec[doc, top "." m] = 1
            } else if (line ~ /^\| V[0-9]+[a-z]? \|/) {
                m = line; sub(/^\| /, "", m); sub(/ .*$/, "", m)
                sec[doc, m] = 1
            }
        } while ((getline line < doc) > 0)
        close(doc)
        return 1
    }
    {
        # FILE:LINE:TEXT
        f = $0; sub(/:.*/, "", f)
        rest = substr($0, length(f) + 2); ln = rest; sub(/:.*/, "", ln)
        text = substr(rest, length(ln) + 2)
        t = text
        while (match(t, /docs\/[A-Za-z0-9_.-]+\.md( (§[0-9]+(\.[0-9]+)?|V[0-9]+[a-z]?))?/)) {
            c = substr(t, RSTART, RLENGTH); t = substr(t, RSTART + RLENGTH)
            doc = c; sub(/ .*/, "", doc)
            if (!sections(root "/" doc)) { print "no such document: " f ":" ln ": " doc; bad = 1; continue }
            if (c ~ / /) {
                lab = c; sub(/^[^ ]* /, "", lab); sub(/^§/, "", lab)
                if (!((root "/" doc, lab) in sec)) {
                    print "no such section: " f ":" ln ": " c; bad = 1
                }
            }
        }
        if (f ~ /^docs\/[^\/]*\.md$/) {
            t = text
            while (match(t, /\]\([A-Za-z0-9_-]+\.md[)#]/)) {
                c = substr(t, RSTART + 2, RLENGTH - 3); t = substr(t, RSTART + RLENGTH)
                if (!sections(root "/docs/" c)) { print "no such document: " f ":" ln ": " c; bad = 1 }
            }
        }
    }
    END { exit bad }')
if [ -n "$hits" ]; then
    printf '%s\n' "$hits"
    status=1
fi

if [ "$status" -ne 0 ]; then
    echo "FAIL: cite documents in docs/ by an existing section (docs/conventions.md §12)"
fi
exit "$status"
