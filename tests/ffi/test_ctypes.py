#!/usr/bin/env python3
"""ctypes smoke test of libemd (docs/conventions.md §7, §12): what a Python user does.

Loads the built libemd.so with ctypes (standard library only, no numpy),
declares emd_opts / emd_imf_info and the function signatures by hand, the way
a binding would, and checks them against the installed FFI header
share/emd/emd_cdef.h.  Then runs size -> init -> decompose on a workspace
that is a ctypes array, checks the reconstruction (<= 1e-12 relative for
double), drives the same decomposition step by step across a memcpy of the
workspace (emd_attach), and provokes the documented argument errors.
Ensembles and Hilbert analysis (double): emd_ens_opts and emd_hht_opts as
Structures, a short EEMD equal bit for bit to the member-order mean of
emd_eemd_member_f64, a CEEMDAN that reconstructs, the noise generator,
emd_hht_f64 on a tone and the IMF metrics.

    test_ctypes.py --lib build/lib/emd/libemd.so --cdef build/share/emd/emd_cdef.h \
                   --version 100 [--no-f32] [--no-f64]
Exit status 0 when every check passes, 1 otherwise.
"""
import argparse
import ctypes
import math
import re
import sys
from ctypes import (POINTER, addressof, byref, c_char_p, c_double, c_float, c_int,
                    c_int32, c_size_t, c_uint32, c_uint64, c_void_p, sizeof)


class EmdOpts(ctypes.Structure):
    """typedef struct emd_opts, field for field (append-only in C)."""
    _fields_ = [
        ("size", c_uint32),
        ("method", c_int32),
        ("mean", c_int32),
        ("ends", c_int32),
        ("mirror_n", c_uint32),
        ("spline", c_int32),
        ("plateau", c_int32),
        ("refine", c_int32),
        ("stop", c_int32),
        ("s_number", c_uint32),
        ("fixed_sifts", c_uint32),
        ("max_sifts", c_uint32),
        ("max_imfs", c_uint32),
        ("min_seg_halfwaves", c_uint32),
        ("merge", c_uint32),
        ("flags", c_uint32),
        ("rilling_t1", c_double),
        ("rilling_t2", c_double),
        ("rilling_alpha", c_double),
        ("sd_tol", c_double),
        ("rho", c_double),
        ("gap_factor", c_double),
        ("fixed_period", c_double),
        ("rho_merge", c_double),
        ("residue_tol", c_double),
        ("regroup", c_double),
    ]


class EmdImfInfo(ctypes.Structure):
    """typedef struct emd_imf_info."""
    _fields_ = [
        ("size", c_uint32),
        ("sifts", c_uint32),
        ("n_segments", c_uint32),
        ("n_merged", c_uint32),
        ("max_sift_hit", c_uint32),
        ("reserved", c_uint32),
        ("scale", c_double),
    ]


class EmdEnsOpts(ctypes.Structure):
    """typedef struct emd_ens_opts (append-only in C)."""
    _fields_ = [
        ("size", c_uint32),
        ("method", c_int32),
        ("members", c_uint32),
        ("rows", c_uint32),
        ("seed", c_uint64),
        ("noise", c_double),
    ]


class EmdHhtOpts(ctypes.Structure):
    """typedef struct emd_hht_opts (append-only in C)."""
    _fields_ = [
        ("size", c_uint32),
        ("method", c_int32),
        ("max_norm", c_uint32),
        ("reserved", c_uint32),
        ("dx", c_double),
    ]


P_OPTS = POINTER(EmdOpts)
P_INFO = POINTER(EmdImfInfo)
P_ENS = POINTER(EmdEnsOpts)
P_HHT = POINTER(EmdHhtOpts)


def signatures(real, tag):
    """(name, restype, argtypes) of the functions this test calls."""
    p_real = POINTER(real)
    return [
        ("emd_version_number", c_uint32, []),
        ("emd_version_string", c_char_p, []),
        ("emd_strerror", c_char_p, [c_int]),
        ("emd_opts_init", None, [P_OPTS]),
        ("emd_opts_preset", c_int, [P_OPTS, c_int32]),
        ("emd_opts_check", c_int, [P_OPTS]),
        ("emd_max_rows", c_size_t, [c_size_t, P_OPTS]),
        ("emd_workspace_size_" + tag, c_size_t, [c_size_t, P_OPTS]),
        ("emd_init_" + tag, c_int, [POINTER(c_void_p), c_void_p, c_size_t, c_size_t, P_OPTS]),
        ("emd_attach_" + tag, c_int, [POINTER(c_void_p), c_void_p, c_size_t]),
        ("emd_length_" + tag, c_size_t, [c_void_p]),
        ("emd_begin_" + tag, c_int, [c_void_p, p_real]),
        ("emd_next_" + tag, c_int, [c_void_p, p_real, P_INFO]),
        ("emd_residual_" + tag, c_int, [c_void_p, p_real]),
        ("emd_decompose_" + tag, c_int,
         [c_void_p, p_real, p_real, c_size_t, POINTER(c_size_t), P_INFO]),
        ("emd_regroup_" + tag, c_int, [c_void_p, p_real, c_size_t, POINTER(c_size_t), P_INFO]),
        # ensembles
        ("emd_ens_opts_init", None, [P_ENS]),
        ("emd_ens_opts_check", c_int, [P_ENS]),
        ("emd_ens_rows", c_size_t, [c_size_t, P_ENS]),
        ("emd_ens_workspace_size_" + tag, c_size_t, [c_size_t, P_OPTS, P_ENS]),
        ("emd_ens_init_" + tag, c_int,
         [POINTER(c_void_p), c_void_p, c_size_t, c_size_t, P_OPTS, P_ENS]),
        ("emd_ens_decompose_" + tag, c_int,
         [c_void_p, p_real, p_real, c_size_t, POINTER(c_size_t)]),
        ("emd_eemd_member_" + tag, c_int, [c_void_p, p_real, c_uint32, p_real, c_size_t]),
        ("emd_ceemdan_member_" + tag, c_int, [c_void_p, p_real, c_uint32, c_uint32, p_real]),
        ("emd_ceemdan_more_" + tag, c_int, [c_void_p, p_real, p_real]),
        ("emd_noise_" + tag, None, [c_uint64, c_uint32, p_real, c_size_t]),
        # Hilbert analysis and IMF metrics
        ("emd_hht_opts_init", None, [P_HHT]),
        ("emd_hht_opts_check", c_int, [P_HHT]),
        ("emd_hht_workspace_size_" + tag, c_size_t, [c_size_t]),
        ("emd_hht_" + tag, c_int,
         [P_HHT, c_void_p, c_size_t, p_real, c_size_t, p_real, p_real, p_real]),
        ("emd_energy_" + tag, c_int,
         [p_real, c_size_t, c_size_t, c_size_t, POINTER(c_double)]),
        ("emd_orthogonality_" + tag, c_int,
         [p_real, c_size_t, c_size_t, c_size_t, POINTER(c_double)]),
        ("emd_end_effect_" + tag, c_int, [p_real, c_size_t, POINTER(c_double)]),
    ]


class Checker:
    def __init__(self):
        self.failed = 0
        self.passed = 0

    def check(self, cond, what):
        if cond:
            self.passed += 1
        else:
            self.failed += 1
            print("FAIL: " + what)
        return cond


# ---------------------------------------------------------------- cdef parsing
C_SCALARS = {"uint32_t": c_uint32, "int32_t": c_int32, "int": c_int, "size_t": c_size_t,
             "double": c_double, "float": c_float, "uint64_t": c_uint64}


def cdef_constants(text):
    return {m.group(1): int(m.group(2))
            for m in re.finditer(r"\b(EMD_[A-Z0-9_]+)\s*=\s*(-?\d+)", text)}


def cdef_struct(text, name):
    m = re.search(r"typedef\s+struct\s+%s\s*\{(.*?)\}\s*%s\s*;" % (name, name), text, re.S)
    if not m:
        return None
    fields = []
    for decl in m.group(1).split(";"):
        decl = " ".join(decl.split())
        if decl:
            ctype, fname = decl.rsplit(" ", 1)
            fields.append((fname, ctype))
    return fields


def ctype_of(decl):
    """ctypes type that a binding must use for a C parameter/return type."""
    d = " ".join(decl.replace("*", " * ").split())
    d = re.sub(r"\bconst\b\s*", "", d).strip()
    if d == "void":
        return None
    if d in C_SCALARS:
        return C_SCALARS[d]
    if d == "char *":
        return c_char_p
    if d == "void *":
        return c_void_p
    if re.fullmatch(r"emd_(ens_|block_)?f(32|64) \* \*", d):
        return POINTER(c_void_p)
    if re.fullmatch(r"emd_(ens_|block_)?f(32|64) \*", d):
        return c_void_p       # opaque handle
    if d == "emd_ens_opts *":
        return P_ENS
    if d == "emd_hht_opts *":
        return P_HHT
    if d == "emd_opts *":
        return P_OPTS
    if d == "emd_imf_info *":
        return P_INFO
    m = re.fullmatch(r"(\w+) \*", d)
    if m and m.group(1) in C_SCALARS:
        return POINTER(C_SCALARS[m.group(1)])
    raise ValueError("no ctypes mapping for C type '%s'" % decl)


def drop_name(param):
    """'const emd_opts *o' -> 'const emd_opts *' (parameter names are optional);
    an array parameter 'double r[2]' is the pointer 'double *'."""
    param = re.sub(r"\s*(\w+)\s*\[\s*\d*\s*\]\s*$", r" *\1", param)
    tok = param.replace("*", " * ").split()
    if len(tok) > 1 and re.fullmatch(r"[A-Za-z_]\w*", tok[-1]) \
            and [t for t in tok[:-1] if t != "const"]:
        tok = tok[:-1]
    return " ".join(tok)


def cdef_functions(text):
    """{name: (restype, [argtypes])} for every emd_* prototype of the cdef."""
    flat = " ".join(text.split())
    out = {}
    for m in re.finditer(r"([A-Za-z_][\w *]*?)\b(emd_\w+)\s*\(([^()]*)\)\s*;", flat):
        ret, name, args = m.group(1).strip(), m.group(2), m.group(3).strip()
        params = []
        if args and args != "void":
            params = [ctype_of(drop_name(a)) for a in args.split(",")]
        out[name] = (ctype_of(ret), params)
    return out


def tname(t):
    return "void" if t is None else getattr(t, "__name__", str(t))


# ---------------------------------------------------------------- test parts
def check_bindings(ck, text, lib, tags):
    consts = cdef_constants(text)
    ck.check(consts.get("EMD_OK") == 0 and consts.get("EMD_DONE", 0) > 0
             and consts.get("EMD_EINVAL", 0) < 0, "status constants in the cdef")
    for cname, cls in (("emd_opts", EmdOpts), ("emd_imf_info", EmdImfInfo),
                       ("emd_ens_opts", EmdEnsOpts), ("emd_hht_opts", EmdHhtOpts)):
        fields = cdef_struct(text, cname)
        if not ck.check(fields is not None, "struct %s not found in the cdef" % cname):
            continue
        mine = [(f, C_SCALARS.get(t) if t in C_SCALARS else t) for f, t in fields]
        theirs = [(f, t) for f, t in cls._fields_]
        ck.check(mine == theirs,
                 "ctypes %s differs from the header:\n  header: %s\n  ctypes: %s"
                 % (cname, [(f, tname(t)) for f, t in mine],
                    [(f, tname(t)) for f, t in theirs]))
    protos = cdef_functions(text)
    seen = set()
    for real, tag in tags:
        for name, res, args in signatures(real, tag):
            if name in seen:
                continue
            seen.add(name)
            fn = getattr(lib, name, None)
            if not ck.check(fn is not None, "libemd.so does not export %s" % name):
                continue
            fn.restype, fn.argtypes = res, args
            if not ck.check(name in protos, "%s is not declared in the cdef" % name):
                continue
            pres, pargs = protos[name]
            ck.check(pres is res and len(pargs) == len(args)
                     and all(a is b for a, b in zip(pargs, args)),
                     "%s: binding (%s)->%s, header (%s)->%s"
                     % (name, ", ".join(map(tname, args)), tname(res),
                        ", ".join(map(tname, pargs)), tname(pres)))
    return consts


def signal(n):
    """Two tones, a short burst and a trend: a 'high entropy' test input."""
    x = []
    for i in range(n):
        t = i / n
        v = (math.sin(2 * math.pi * 37.3 * t + 0.3) + 0.6 * math.sin(2 * math.pi * 7.1 * t)
             + 0.25 * math.exp(-((t - 0.6) / 0.05) ** 2) * math.sin(2 * math.pi * 90 * t)
             + 0.4 * t * t - 0.1)
        x.append(v)
    return x


def workspace(nbytes):
    """Workspace memory as a ctypes array of doubles (malloc'd, hence 8-aligned;
    the caller checks).  One spare element for the misalignment test."""
    return (c_double * ((nbytes + 7) // 8 + 1))()


def check_decompose(ck, lib, real, tag, consts, tol, n=1000):
    f = lambda s: getattr(lib, s + "_" + tag)    # noqa: E731
    align = consts["EMD_ALIGN"]
    opts = EmdOpts()
    ctypes.memset(byref(opts), 0xA5, sizeof(opts))
    lib.emd_opts_init(byref(opts))
    ck.check(opts.size == sizeof(EmdOpts),
             "opts.size = %d after emd_opts_init, sizeof(EmdOpts) = %d"
             % (opts.size, sizeof(EmdOpts)))
    ck.check(lib.emd_opts_check(byref(opts)) == consts["EMD_OK"], "default opts do not check")

    size = f("emd_workspace_size")(n, byref(opts))
    cap = lib.emd_max_rows(n, byref(opts))
    if not ck.check(size > 0 and cap >= 2, "%s: workspace %d bytes, %d rows" % (tag, size, cap)):
        return
    ws = workspace(size)
    ck.check(addressof(ws) % align == 0, "ctypes array not %d-aligned" % align)
    st = c_void_p()
    rc = f("emd_init")(byref(st), ws, size, n, byref(opts))
    if not ck.check(rc == consts["EMD_OK"], "%s: emd_init -> %d (%s)"
                    % (tag, rc, lib.emd_strerror(rc).decode())):
        return
    ck.check(f("emd_length")(st) == n, "%s: emd_length != %d" % (tag, n))

    xs = signal(n)
    x = (real * n)(*xs)
    xr = list(x)                    # the input as the library sees it (rounded for f32)
    peak = max(abs(v) for v in xr)
    rows = (real * (cap * n))()
    n_rows = c_size_t(cap)
    info = (EmdImfInfo * cap)()
    for k in range(cap):
        info[k].size = sizeof(EmdImfInfo)
    rc = f("emd_decompose")(st, x, rows, n, byref(n_rows), info)
    ok = ck.check(rc in (consts["EMD_OK"], consts["EMD_TRUNCATED"]),
                  "%s: emd_decompose -> %d (%s)" % (tag, rc, lib.emd_strerror(rc).decode()))
    if not ok:
        return
    m = n_rows.value
    ck.check(2 <= m <= cap, "%s: %d rows (capacity %d)" % (tag, m, cap))
    err = max(abs(sum(rows[k * n + i] for k in range(m)) - xr[i]) for i in range(n))
    ck.check(err <= tol * peak, "%s: reconstruction error %.3g > %.1g relative"
             % (tag, err / peak, tol))
    print("%s: size %d bytes, %d IMFs + residue, max |sum(rows) - x| / max|x| = %.3g"
          % (tag, size, m - 1, err / peak))
    for k in range(m - 1):
        e = sum(rows[k * n + i] ** 2 for i in range(n)) / n
        print("  imf%-2d  rms %-10.4g sifts %-4d segments %-3d scale %.4g"
              % (k + 1, math.sqrt(e), info[k].sifts, info[k].n_segments, info[k].scale))

    # Step by step, moving the workspace to another buffer half-way (emd_attach).
    ws_a = workspace(size)
    st_a = c_void_p()
    rc = f("emd_init")(byref(st_a), ws_a, size, n, byref(opts))
    rc = rc or f("emd_begin")(st_a, x)
    imf = (real * n)()
    got = []
    rc = f("emd_next")(st_a, imf, None)
    if ck.check(rc in (consts["EMD_OK"], consts["EMD_DONE"]), "%s: emd_next -> %d" % (tag, rc)):
        if rc == consts["EMD_OK"]:
            got.append(list(imf))
        ws_b = workspace(size)
        ctypes.memmove(ws_b, ws_a, size)
        ctypes.memset(ws_a, 0, size)          # the old copy is gone
        st_b = c_void_p()
        rc2 = f("emd_attach")(byref(st_b), ws_b, size)
        if ck.check(rc2 == consts["EMD_OK"], "%s: emd_attach -> %d" % (tag, rc2)):
            while rc == consts["EMD_OK"] and len(got) < cap:
                rc = f("emd_next")(st_b, imf, None)
                if rc == consts["EMD_OK"]:
                    got.append(list(imf))
            ck.check(rc in (consts["EMD_DONE"], consts["EMD_OK"]),
                     "%s: emd_next after attach -> %d" % (tag, rc))
            res = (real * n)()
            ck.check(f("emd_residual")(st_b, res) == consts["EMD_OK"], "emd_residual")
            err = max(abs(sum(g[i] for g in got) + res[i] - xr[i]) for i in range(n))
            ck.check(err <= tol * peak, "%s: step-wise reconstruction error %.3g" % (tag, err / peak))
            # the generalized IMFs of the default (opts.regroup): emd_regroup on
            # the step-wise rows, as emd_decompose does on its own
            srows = (real * ((len(got) + 1) * n))()
            for k, g in enumerate(got + [list(res)]):
                srows[k * n:(k + 1) * n] = g
            nr = c_size_t(len(got) + 1)
            rc3 = f("emd_regroup")(st_b, srows, n, byref(nr), None)
            ck.check(rc3 == consts["EMD_OK"], "%s: emd_regroup -> %d" % (tag, rc3))
            got = [list(srows[k * n:(k + 1) * n]) for k in range(nr.value - 1)]
            if rc == consts["EMD_DONE"] and m - 1 == len(got):
                diff = max([abs(got[k][i] - rows[k * n + i]) for k in range(m - 1)
                            for i in range(n)] or [0.0])
                ck.check(diff <= tol * peak, "%s: step-wise IMFs differ from emd_decompose "
                         "by %.3g relative" % (tag, diff / peak))
            else:
                ck.check(rc != consts["EMD_DONE"] or m - 1 >= len(got),
                         "%s: %d IMFs step-wise, %d from emd_decompose"
                         % (tag, len(got), m - 1))
            print("%s: step-wise across a memcpy + emd_attach: %d IMFs, error %.3g"
                  % (tag, len(got), err / peak))

    # Argument errors documented in emd.h
    st_e = c_void_p()
    rc = f("emd_init")(byref(st_e), c_void_p(addressof(ws) + align // 2), size, n, byref(opts))
    ck.check(rc == consts["EMD_EALIGN"], "%s: misaligned workspace -> %d, expected EMD_EALIGN"
             % (tag, rc))
    rc = f("emd_init")(byref(st_e), ws, size - 1, n, byref(opts))
    ck.check(rc == consts["EMD_ESPACE"], "%s: workspace 1 byte short -> %d, expected EMD_ESPACE"
             % (tag, rc))
    rc = f("emd_init")(byref(st_e), ws, size, consts["EMD_MIN_SAMPLES"] - 1, byref(opts))
    ck.check(rc == consts["EMD_ESHORT"], "%s: n < EMD_MIN_SAMPLES -> %d, expected EMD_ESHORT"
             % (tag, rc))
    rc = f("emd_init")(None, ws, size, n, byref(opts))
    ck.check(rc == consts["EMD_EINVAL"], "%s: NULL handle -> %d, expected EMD_EINVAL" % (tag, rc))
    zero = workspace(size)
    rc = f("emd_attach")(byref(st_e), zero, size)
    ck.check(rc == consts["EMD_ESTATE"], "%s: attach to zeroed memory -> %d, expected EMD_ESTATE"
             % (tag, rc))
    bad = (real * n)(*xs)
    bad[n // 2] = float("nan")
    rc = f("emd_begin")(st, bad)
    ck.check(rc == consts["EMD_ENONFINITE"], "%s: NaN input -> %d, expected EMD_ENONFINITE"
             % (tag, rc))


def check_ensembles(ck, lib, consts, n=300, members=4):
    """EEMD = the member-order mean of emd_eemd_member_f64, bit for bit;
    CEEMDAN reconstructs; the noise generator; the documented size errors."""
    ok, einval, espace = consts["EMD_OK"], consts["EMD_EINVAL"], consts["EMD_ESPACE"]
    e = EmdEnsOpts()
    ctypes.memset(byref(e), 0xA5, sizeof(e))
    lib.emd_ens_opts_init(byref(e))
    ck.check(e.size == sizeof(EmdEnsOpts) and e.method == consts["EMD_ENS_EEMD"]
             and e.members == 100 and e.rows == 0 and e.seed == 0 and e.noise == 0.2,
             "emd_ens_opts_init defaults: size %d method %d members %d rows %d seed %d noise %g"
             % (e.size, e.method, e.members, e.rows, e.seed, e.noise))
    ck.check(lib.emd_ens_opts_check(byref(e)) == ok, "default ensemble opts do not check")
    o = EmdOpts()
    lib.emd_opts_init(byref(o))
    ck.check(lib.emd_opts_preset(byref(o), consts["EMD_PRESET_EEMD"]) == ok,
             "emd_opts_preset(EMD_PRESET_EEMD)")
    e.members, e.seed = members, 2 ** 64 - 3
    m = lib.emd_ens_rows(n, byref(e))
    ck.check(m == int(math.floor(math.log2(n))), "emd_ens_rows(%d) = %d" % (n, m))
    size = lib.emd_ens_workspace_size_f64(n, byref(o), byref(e))
    if not ck.check(size > 0 and m >= 2, "ensemble workspace %d bytes, %d rows" % (size, m)):
        return
    ws = workspace(size)
    st = c_void_p()
    ck.check(lib.emd_ens_init_f64(byref(st), ws, size - 1, n, byref(o), byref(e)) == espace,
             "emd_ens_init_f64 one byte short is not EMD_ESPACE")
    rc = lib.emd_ens_init_f64(byref(st), ws, size, n, byref(o), byref(e))
    if not ck.check(rc == ok, "emd_ens_init_f64 -> %d" % rc):
        return
    x = (c_double * n)(*signal(n))
    rows = (c_double * (m * n))()
    n_rows = c_size_t(m - 1)
    ck.check(lib.emd_ens_decompose_f64(st, x, rows, n, byref(n_rows)) == espace,
             "emd_ens_decompose_f64 with %d rows is not EMD_ESPACE" % (m - 1))
    n_rows = c_size_t(m)
    rc = lib.emd_ens_decompose_f64(st, x, rows, n, byref(n_rows))
    if not ck.check(rc == ok and n_rows.value == m, "emd_ens_decompose_f64 (EEMD) -> %d" % rc):
        return
    # the ensemble is the member-order sum (member 0 stored, the others added) / members
    acc = None
    buf = (c_double * (m * n))()
    for i in range(members):
        rc = lib.emd_eemd_member_f64(st, x, i, buf, n)
        if not ck.check(rc == ok, "emd_eemd_member_f64(%d) -> %d" % (i, rc)):
            return
        acc = list(buf) if acc is None else [a + b for a, b in zip(acc, buf)]
    mean = [a / members for a in acc]
    same = all(a == b for a, b in zip(mean, rows))
    ck.check(same, "EEMD differs from the member-order mean of emd_eemd_member_f64")
    rc = lib.emd_eemd_member_f64(st, x, members, buf, n)
    ck.check(rc == einval, "emd_eemd_member_f64(member = members) -> %d, expected EMD_EINVAL" % rc)
    print("ensembles: EEMD of %d samples, %d members, %d rows: %s the member-order mean"
          % (n, members, m, "equal to" if same else "DIFFERENT from"))

    pct = (c_double * m)()
    io = c_double()
    ck.check(lib.emd_energy_f64(rows, m, n, n, pct) == ok
             and abs(sum(pct) - 100.0) < 1e-9, "emd_energy_f64: the shares add up to %g" % sum(pct))
    ck.check(lib.emd_orthogonality_f64(rows, m, n, n, byref(io)) == ok and io.value >= 0.0,
             "emd_orthogonality_f64 -> %g" % io.value)

    # CEEMDAN: exact reconstruction
    e.method = consts["EMD_ENS_CEEMDAN"]
    size = lib.emd_ens_workspace_size_f64(n, byref(o), byref(e))
    ws = workspace(size)
    rc = lib.emd_ens_init_f64(byref(st), ws, size, n, byref(o), byref(e))
    n_rows = c_size_t(m)
    rc = rc or lib.emd_ens_decompose_f64(st, x, rows, n, byref(n_rows))
    if ck.check(rc == ok, "CEEMDAN -> %d" % rc):
        peak = max(abs(v) for v in x)
        err = max(abs(sum(rows[k * n + i] for k in range(m)) - x[i]) for i in range(n))
        ck.check(err <= 1e-12 * peak, "CEEMDAN reconstruction error %.3g relative" % (err / peak))
        ck.check(lib.emd_ceemdan_more_f64(st, x, x) == 1, "emd_ceemdan_more_f64(x) is not 1")
        print("ensembles: CEEMDAN reconstruction error %.3g relative" % (err / peak))

    # the noise: a function of (seed, member, index) only
    w1, w2, w3 = (c_double * 1000)(), (c_double * 1000)(), (c_double * 1000)()
    lib.emd_noise_f64(7, 3, w1, 1000)
    lib.emd_noise_f64(7, 3, w2, 1000)
    lib.emd_noise_f64(7, 4, w3, 1000)
    mu = sum(w1) / 1000
    sd = math.sqrt(sum((v - mu) ** 2 for v in w1) / 1000)
    ck.check(list(w1) == list(w2) and list(w1) != list(w3) and abs(mu) < 0.2 and 0.8 < sd < 1.2,
             "emd_noise_f64: mean %g, std %g, repeatable, member-dependent" % (mu, sd))
    e.members = 0
    ck.check(lib.emd_ens_opts_check(byref(e)) == einval, "members = 0 checks")


def check_hht(ck, lib, consts, n=2000):
    """emd_hht_f64 on a tone of 0.731 cycles per unit, dx = 0.05; emd_end_effect_f64."""
    ok = consts["EMD_OK"]
    h = EmdHhtOpts()
    ctypes.memset(byref(h), 0xA5, sizeof(h))
    lib.emd_hht_opts_init(byref(h))
    ck.check(h.size == sizeof(EmdHhtOpts) and h.method == consts["EMD_HHT_NHT_DQ"]
             and h.max_norm == 10 and h.dx == 1.0, "emd_hht_opts_init defaults")
    h.dx = 0.05
    ck.check(lib.emd_hht_opts_check(byref(h)) == ok, "emd_hht_opts_check")
    size = lib.emd_hht_workspace_size_f64(n)
    if not ck.check(size > 0, "emd_hht_workspace_size_f64(%d) = 0" % n):
        return
    ws = workspace(size)
    f0 = 0.731
    c = (c_double * n)(*[1.5 * math.cos(2 * math.pi * f0 * i * 0.05 + 0.3) for i in range(n)])
    amp, freq, phase = (c_double * n)(), (c_double * n)(), (c_double * n)()
    rc = lib.emd_hht_f64(byref(h), ws, size, c, n, amp, freq, phase)
    if not ck.check(rc == ok, "emd_hht_f64 -> %d" % rc):
        return
    lo, hi = n // 10, n - n // 10
    ef = max(abs(freq[i] / f0 - 1) for i in range(lo, hi))
    ea = max(abs(amp[i] / 1.5 - 1) for i in range(lo, hi))
    ck.check(ef < 0.01 and ea < 0.01, "emd_hht_f64 on a tone: frequency error %.3g, amplitude "
             "error %.3g in the interior" % (ef, ea))
    ck.check(lib.emd_hht_f64(byref(h), ws, size - 1, c, n, amp, None, None)
             == consts["EMD_ESPACE"], "emd_hht_f64 one byte short is not EMD_ESPACE")
    ratio = (c_double * 2)()
    rc = lib.emd_end_effect_f64(c, n, ratio)
    ck.check(rc == ok and abs(ratio[0] - 1) < 0.05 and abs(ratio[1] - 1) < 0.05,
             "emd_end_effect_f64 on a tone -> %d, %g, %g" % (rc, ratio[0], ratio[1]))
    print("hht: tone 0.731/unit, frequency error %.3g, amplitude error %.3g; end effect %.4g %.4g"
          % (ef, ea, ratio[0], ratio[1]))


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--lib", required=True, help="path of libemd.so")
    ap.add_argument("--cdef", required=True, help="path of emd_cdef.h")
    ap.add_argument("--version", type=int, required=True, help="expected EMD_VERSION_NUMBER")
    ap.add_argument("--no-f32", action="store_true")
    ap.add_argument("--no-f64", action="store_true")
    a = ap.parse_args()

    ck = Checker()
    lib = ctypes.CDLL(a.lib)
    with open(a.cdef) as fh:
        text = fh.read()
    tags = []
    if not a.no_f64:
        tags.append((c_double, "f64"))
    if not a.no_f32:
        tags.append((c_float, "f32"))
    consts = check_bindings(ck, text, lib, tags)
    if ck.failed:
        print("the bindings do not match the header: stopping")
        return 1

    v = lib.emd_version_number()
    s = lib.emd_version_string().decode()
    print("libemd %s (%d) from %s" % (s, v, a.lib))
    ck.check(v == a.version, "emd_version_number() = %d, expected %d" % (v, a.version))
    ck.check(s == "%d.%d.%d" % (v // 10000, v // 100 % 100, v % 100),
             "emd_version_string() '%s' does not match %d" % (s, v))
    ck.check(lib.emd_strerror(consts["EMD_ESPACE"]) not in (None, b""), "emd_strerror(ESPACE)")

    for real, tag in tags:
        check_decompose(ck, lib, real, tag, consts, 1e-12 if real is c_double else 1e-5)
    if not a.no_f64:
        check_ensembles(ck, lib, consts)
        check_hht(ck, lib, consts)

    print("%d checks passed, %d failed" % (ck.passed, ck.failed))
    return 1 if ck.failed else 0


if __name__ == "__main__":
    sys.exit(main())
