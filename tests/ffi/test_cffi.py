#!/usr/bin/env python3
"""cffi smoke test of libemd (docs/conventions.md §3: the header loads into cffi).

Feeds the installed FFI header share/emd/emd_cdef.h to cffi's ffi.cdef()
unchanged, opens libemd.so with ffi.dlopen(), and decomposes a short signal
with a workspace from ffi.new().  Exit 77 (skipped) when cffi is not
importable; 0 when the checks pass; 1 otherwise.

    test_cffi.py --lib build/lib/emd/libemd.so --cdef build/share/emd/emd_cdef.h
"""
import argparse
import math
import sys

try:
    import cffi
except ImportError:
    print("cffi is not importable: skipped")
    sys.exit(77)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--lib", required=True)
    ap.add_argument("--cdef", required=True)
    a = ap.parse_args()

    ffi = cffi.FFI()
    with open(a.cdef) as fh:
        ffi.cdef(fh.read())          # the file as installed: no edits
    lib = ffi.dlopen(a.lib)

    opts = ffi.new("emd_opts *")
    lib.emd_opts_init(opts)
    fails = 0
    if opts.size != ffi.sizeof("emd_opts"):
        print("FAIL: opts.size %d != sizeof(emd_opts) %d" % (opts.size, ffi.sizeof("emd_opts")))
        fails += 1

    n = 800
    x = ffi.new("double[]", [math.sin(2 * math.pi * 23 * i / n) + 0.4 * math.sin(
        2 * math.pi * 4 * i / n) + 0.2 * i / n for i in range(n)])
    size = lib.emd_workspace_size_f64(n, opts)
    ws = ffi.new("double[]", size // 8 + 1)        # 8-aligned caller memory
    st = ffi.new("emd_f64 **")
    rc = lib.emd_init_f64(st, ws, size, n, opts)
    if rc != lib.EMD_OK:
        print("FAIL: emd_init_f64: %s" % ffi.string(lib.emd_strerror(rc)).decode())
        return 1
    cap = lib.emd_max_rows(n, opts)
    rows = ffi.new("double[]", cap * n)
    n_rows = ffi.new("size_t *", cap)
    rc = lib.emd_decompose_f64(st[0], x, rows, n, n_rows, ffi.NULL)
    if rc not in (lib.EMD_OK, lib.EMD_TRUNCATED):
        print("FAIL: emd_decompose_f64: %s" % ffi.string(lib.emd_strerror(rc)).decode())
        return 1
    m = n_rows[0]
    peak = max(abs(x[i]) for i in range(n))
    err = max(abs(sum(rows[k * n + i] for k in range(m)) - x[i]) for i in range(n))
    if not err <= 1e-12 * peak:
        print("FAIL: reconstruction error %.3g relative" % (err / peak))
        fails += 1
    print("cffi %s: libemd %s, %d IMFs + residue, error %.3g relative"
          % (cffi.__version__, ffi.string(lib.emd_version_string()).decode(), m - 1, err / peak))
    return 1 if fails else 0


if __name__ == "__main__":
    sys.exit(main())
