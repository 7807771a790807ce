#!/usr/bin/env python3
"""cffi smoke test of libvtc (docs/conventions.md §3: the header loads into cffi).

Feeds the FFI header share/vtc/vtc_cdef.h to cffi's ffi.cdef() unchanged,
opens libvtc.so with ffi.dlopen(), sets a parameter by key, creates the
default model (seed vehicle, element rail) with the seed harmonic, runs
Zhai's method for 10 ms and reads the probes by name; an irregularity
callback (vtc_irreg_fn through ffi.callback) is checked with
vtc_model_irreg().  Exit 77 (skipped) when cffi is not importable; 0 when
the checks pass; 1 otherwise.

    test_cffi_vtc.py --lib build/lib/vtc/libvtc.so --cdef build/share/vtc/vtc_cdef.h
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
        ffi.cdef(fh.read())          # the file as built and installed: no edits
    lib = ffi.dlopen(a.lib)
    fails = 0

    def fail(msg):
        nonlocal fails
        print("FAIL: " + msg)
        fails += 1

    def text(p):
        return ffi.string(p).decode() if p != ffi.NULL else "(null)"

    p = ffi.new("vtc_params *")
    lib.vtc_params_init(p)
    if p.size != ffi.sizeof("vtc_params"):
        fail("params.size %d != sizeof(vtc_params) %d" % (p.size, ffi.sizeof("vtc_params")))
    rc = lib.vtc_params_set(p, b"v", 250 / 3.6)
    if rc != lib.VTC_OK or abs(p.speed_m_s - 250 / 3.6) > 1e-12:
        fail("vtc_params_set(v) -> %d, speed_m_s %r" % (rc, p.speed_m_s))
    if lib.vtc_params_set(p, b"nope", 1.0) != lib.VTC_EKEY:
        fail("unknown key is not VTC_EKEY")

    mp = ffi.new("vtc_model **")
    rc = lib.vtc_model_create(mp, p)
    if rc != lib.VTC_OK:
        print("FAIL: vtc_model_create: %s" % text(lib.vtc_strerror(rc)))
        return 1
    m = mp[0]

    @ffi.callback("vtc_irreg_fn")
    def bump(user, x_m, z_m):
        z_m[0] = 1e-4 if 300.0 <= x_m <= 301.0 else 0.0
        return 0

    sp = ffi.new("vtc_sim **")
    try:
        rc = lib.vtc_model_add_harmonic(m, 10.0, 0.005, 25.0, 125.0, 0.0)
        rc = rc or lib.vtc_model_set_irreg_fn(m, bump, ffi.NULL)
        z = ffi.new("double *")
        rc = rc or lib.vtc_model_irreg(m, 30.0, z)
        exp = 0.5 * 0.005 * (1 - math.cos(2 * math.pi * 5.0 / 10.0))
        if rc != lib.VTC_OK or abs(z[0] - exp) > 1e-15:
            fail("vtc_model_irreg(30 m) -> %d, %r, expected %r" % (rc, z[0], exp))
        rc = lib.vtc_model_irreg(m, 300.5, z)
        if rc != lib.VTC_OK or z[0] != 1e-4:
            fail("vtc_model_irreg(300.5 m) with the callback -> %d, %r" % (rc, z[0]))
        d = ffi.new("vtc_derived *")
        d.size = ffi.sizeof("vtc_derived")
        rc = lib.vtc_model_derived(m, d)
        if rc != lib.VTC_OK or abs(d.static_wheel_load_N - 78480.0) > 1e-6:
            fail("vtc_model_derived -> %d, P0 = %r" % (rc, d.static_wheel_load_N))
        rc = lib.vtc_sim_create(sp, m)
        if rc != lib.VTC_OK:
            print("FAIL: vtc_sim_create: %s: %s" % (text(lib.vtc_strerror(rc)),
                                                     text(lib.vtc_model_errmsg(m))))
            return 1
        s = sp[0]
        rc = lib.vtc_sim_advance(s, 0.01)
        if rc != lib.VTC_OK:
            print("FAIL: vtc_sim_advance: %s" % text(lib.vtc_sim_errmsg(s)))
            return 1
        n = lib.vtc_sim_probe_count(s)
        names = [text(lib.vtc_sim_probe_name(s, i)) for i in range(n)]
        row = ffi.new("double[]", n)
        rc = lib.vtc_sim_probes(s, row, n)
        if rc != lib.VTC_OK or "F_wr1_N" not in names:
            fail("vtc_sim_probes -> %d, %s" % (rc, names))
            return 1
        vals = dict(zip(names, row))
        if abs(vals["F_wr1_N"] - 78480.0) > 0.3 * 78480.0 or abs(vals["t_s"] - 0.01) > 1e-12:
            fail("t = %r s, F_wr1_N = %r N" % (vals["t_s"], vals["F_wr1_N"]))
        print("cffi %s: libvtc %s, %d DOFs, dt %g s; t = %g s, x = %.4g m, F_wr1_N = %.1f N"
              % (cffi.__version__, text(lib.vtc_version_string()), lib.vtc_model_ndof(m),
                 lib.vtc_sim_dt(s), vals["t_s"], vals["x_m"], vals["F_wr1_N"]))
    finally:
        lib.vtc_sim_free(sp[0])
        lib.vtc_model_free(m)
    return 1 if fails else 0


if __name__ == "__main__":
    sys.exit(main())
