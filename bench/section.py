#!/usr/bin/env python3
"""Replace one generated section of docs/benchmarks.md.

    section.py FILE MARKER < content

The section starts at the line "<!-- MARKER -->" and runs to the next line
that starts with "<!-- " (or the end).  The content read from stdin (which
must start with that marker line) replaces it, or is appended when the file
has no such section.  bench/run.sh (libemd) keeps every such section.
"""
import sys


def main():
    path, marker = sys.argv[1], "<!-- %s -->" % sys.argv[2]
    new = sys.stdin.read()
    if not new.startswith(marker):
        sys.exit("section.py: the content must start with %s" % marker)
    try:
        lines = open(path).read().splitlines(keepends=True)
    except FileNotFoundError:
        lines = []
    start = next((i for i, l in enumerate(lines) if l.rstrip("\n") == marker), None)
    if start is None:
        out = "".join(lines).rstrip("\n") + "\n\n" + new
    else:
        end = next((i for i in range(start + 1, len(lines)) if lines[i].startswith("<!-- ")), len(lines))
        out = "".join(lines[:start]) + new.rstrip("\n") + "\n" + ("\n" if end < len(lines) else "") + "".join(lines[end:])
    open(path, "w").write(out)


if __name__ == "__main__":
    main()
