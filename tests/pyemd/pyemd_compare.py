#!/usr/bin/env python3
"""Compare libemd (EMD_PRESET_PYEMD) with PyEMD 1.10 EMD(FIXE=10).

    pyemd_compare.py --driver PATH --golden data/golden/emd/pyemd_<case>.csv
                     [--mode auto|live|golden] [--tol 1e-10] [--diagnose]

The input signal is the x_1 column of the golden CSV (data/gen/pyemd_golden.py
wrote it).  The C driver decomposes it with libemd; its IMFs are compared,
sample by sample, with

  * live:   PyEMD's EMD(FIXE=10).emd(x) run now (needs numpy + PyEMD; exit 77,
            skipped, when they are not importable);
  * golden: the IMFs stored in the golden file (plain python3, no numpy).

auto (default) = both when `import PyEMD` works, else golden.  Only the first
min(K_libemd, K_pyemd) IMFs are compared (PyEMD also stops on absolute
residue thresholds, libemd does not), but when PyEMD stopped because its
residue had <= 2 extrema, libemd must return the same number of IMFs, and
libemd may never return fewer IMFs than PyEMD.  Every libemd IMF must report
exactly 10 sifts.

--diagnose (live only): on a mismatch, re-run both sides one sift at a time
on the residue before the first differing IMF and print the first differing
sift, sample, the local means and PyEMD's envelope knots near that sample.

Exit 0 = pass, 1 = mismatch, 2 = setup error, 77 = live without numpy/PyEMD.
"""

import argparse
import os
import subprocess
import sys

FIXE = 10


def read_csv(path_or_text, is_text=False):
    """Return (meta dict, header list, columns list of float lists)."""
    if is_text:
        lines = path_or_text.splitlines()
    else:
        with open(path_or_text) as f:
            lines = f.read().splitlines()
    meta = {}
    i = 0
    while i < len(lines) and lines[i].startswith("#"):
        kv = lines[i][1:].strip()
        if "=" in kv:
            k, v = kv.split("=", 1)
            meta[k.strip()] = v.strip()
        i += 1
    header = lines[i].split(",")
    cols = [[] for _ in header]
    for ln in lines[i + 1:]:
        if not ln:
            continue
        f = ln.split(",")
        if len(f) != len(header):
            raise ValueError("row with %d fields, header has %d" % (len(f), len(header)))
        for c, v in enumerate(f):
            cols[c].append(float(v))
    return meta, header, cols


def read_meta(path):
    meta = {}
    if os.path.exists(path):
        with open(path) as f:
            for ln in f:
                if ln.startswith("#") or ":" not in ln:
                    continue
                k, v = ln.split(":", 1)
                meta[k.strip()] = v.strip()
    return meta


def run_driver(driver, golden, extra=()):
    cmd = [driver, "--meta"] + list(extra) + [golden]
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                       universal_newlines=True)
    if p.returncode != 0:
        sys.stderr.write(p.stderr)
        raise SystemExit("driver failed (exit %d): %s" % (p.returncode, " ".join(cmd)))
    meta, header, cols = read_csv(p.stdout, is_text=True)
    imfs = [c for h, c in zip(header, cols) if h.startswith("imf")]
    return meta, imfs


def compare_sets(label, lib, ref, tol):
    """Compare lists of IMFs (lists of floats).  Returns (ok, lines)."""
    k = min(len(lib), len(ref))
    ok = True
    out = []
    worst = 0.0
    for i in range(k):
        a, b = lib[i], ref[i]
        if len(a) != len(b):
            return False, ["%s: IMF %d length %d vs %d" % (label, i + 1, len(a), len(b))]
        m, arg, first = 0.0, -1, -1
        for j in range(len(a)):
            d = abs(a[j] - b[j])
            if not d <= tol and first < 0:  # also catches NaN
                first = j
            if d > m or d != d:
                m, arg = d, j
        worst = max(worst, m)
        status = "ok" if first < 0 else "FAIL"
        line = "%s: IMF %d: max abs diff %.3e at sample %d" % (label, i + 1, m, arg)
        if first >= 0:
            ok = False
            line += "; first sample over tol: %d (libemd %.17g, ref %.17g)" % (
                first, a[first], b[first])
        out.append(line + " [" + status + "]")
    out.append("%s: %d IMFs compared, worst %.3e (tol %.1e)" % (label, k, worst, tol))
    return ok, out


def simple_extrema_count(np, x):
    from PyEMD import EMD
    r = EMD()._find_extrema_simple(np.arange(len(x), dtype=np.float64), np.asarray(x))
    return len(r[0]) + len(r[2])


def diagnose(args, np, x, lib_imfs, ref_imfs, tol):
    """Find the first differing sift of the first differing IMF."""
    from PyEMD import EMD
    x = np.asarray(x)
    k = None
    for i in range(min(len(lib_imfs), len(ref_imfs))):
        if np.max(np.abs(np.asarray(lib_imfs[i]) - ref_imfs[i])) > tol:
            k = i
            break
    if k is None:
        print("diagnose: IMFs agree; the mismatch is in the IMF count")
        return
    res = x - np.sum(np.asarray(ref_imfs[:k]), axis=0) if k else x.copy()
    print("diagnose: first differing IMF %d; sifting PyEMD's residue before it" % (k + 1))
    tmp = os.path.join(args.tmpdir, "diag_res.f64")
    res.astype("<f8").tofile(tmp)
    prev_lib, prev_ref = res, res
    for s in range(1, FIXE + 1):
        _, li = run_driver(args.driver, tmp, ["--raw", "--max-imfs", "1", "--sifts", str(s)])
        lib_h = np.asarray(li[0]) if li else None
        e = EMD(FIXE=s)
        e.emd(res.copy(), max_imf=1)
        ref_h = e.imfs[0]
        if lib_h is None:
            print("diagnose: libemd returned no IMF at sift %d" % s)
            return
        d = np.abs(lib_h - ref_h)
        if np.max(d) > tol:
            j = int(np.argmax(d > tol))
            print("diagnose: first differing sift %d of IMF %d; first sample %d "
                  "(max %.3e at %d)" % (s, k + 1, j, np.max(d), int(np.argmax(d))))
            # local means of this sift
            m_lib = prev_lib - lib_h
            m_ref = prev_ref - ref_h
            print("diagnose: mean at sample %d: libemd %.17g  PyEMD %.17g" % (j, m_lib[j], m_ref[j]))
            am = int(np.argmax(d))
            print("diagnose: mean at sample %d: libemd %.17g  PyEMD %.17g" % (am, m_lib[am], m_ref[am]))
            # PyEMD's knots for this sift (input = PyEMD's h after s-1 sifts)
            T = np.arange(len(res), dtype=np.float64)
            ee = EMD()
            mx, mn = ee.extract_max_min_spline(T, prev_ref)[2:4]
            for name, kn in (("max", mx), ("min", mn)):
                kn = np.asarray(kn)
                c = int(np.searchsorted(kn[0], am))
                lo, hi = max(0, c - 3), min(kn.shape[1], c + 3)
                print("diagnose: PyEMD %s knots: %d, first 3 %s, last 3 %s, around sample %d: %s" % (
                    name, kn.shape[1], kn[0, :3].tolist(), kn[0, -3:].tolist(), am,
                    kn[0, lo:hi].tolist()))
            ex = ee._find_extrema_simple(T, prev_ref)
            print("diagnose: PyEMD input extrema: %d max, %d min; first max %s, first min %s, "
                  "last max %s, last min %s" % (len(ex[0]), len(ex[2]), ex[0][:2].tolist(),
                                               ex[2][:2].tolist(), ex[0][-2:].tolist(),
                                               ex[2][-2:].tolist()))
            return
        prev_lib, prev_ref = lib_h, ref_h
    print("diagnose: single sifts agree; the difference comes from the IMF loop")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--driver", required=True)
    ap.add_argument("--golden", required=True)
    ap.add_argument("--mode", choices=("auto", "live", "golden"), default="auto")
    ap.add_argument("--tol", type=float, default=None)
    ap.add_argument("--diagnose", action="store_true")
    ap.add_argument("--tmpdir", default=None)
    args = ap.parse_args()

    gmeta = read_meta(os.path.splitext(args.golden)[0] + ".meta")
    tol = args.tol if args.tol is not None else float(gmeta.get("tolerance_abs", "1e-10"))
    if args.tmpdir is None:
        args.tmpdir = os.path.dirname(os.path.abspath(args.driver))

    mode = args.mode
    np = None
    if mode in ("auto", "live"):
        try:
            import numpy as np  # noqa: F811
            import PyEMD
            from PyEMD import EMD
        except ImportError as e:
            if mode == "live":
                print("live mode needs numpy and PyEMD: %s: skipped" % e)
                return 77
            mode = "golden"
        else:
            mode = "live"

    _, gheader, gcols = read_csv(args.golden)
    x = gcols[gheader.index("x_1")]
    gold = [c for h, c in zip(gheader, gcols) if h.startswith("imf")]

    lmeta, lib = run_driver(args.driver, args.golden)
    sifts = [int(s) for s in lmeta.get("sifts", "").split(",") if s]
    print("case %s, N = %d, mode %s, libemd %s" % (
        os.path.basename(args.golden), len(x), mode, lmeta.get("libemd", "?")))
    ok = True
    if any(s != FIXE for s in sifts) or len(sifts) != len(lib):
        print("FAIL: libemd sifts per IMF %s, expected %d each" % (sifts, FIXE))
        ok = False

    # --mode live: PyEMD alone (the golden file has its own test)
    refs = [] if args.mode == "live" else [("golden", gold, gmeta.get("pyemd_stop", ""))]
    if mode == "live":
        print("PyEMD %s, numpy %s (golden: %s)" % (PyEMD.__version__, np.__version__,
                                                   gmeta.get("pyemd", "?")))
        if PyEMD.__version__ != "1.10.0":
            print("warning: PyEMD is %s, the preset mirrors 1.10.0" % PyEMD.__version__)
        e = EMD(FIXE=FIXE)
        e.emd(np.asarray(x, dtype=np.float64), max_imf=-1)
        live_imfs, live_res = e.get_imfs_and_residue()
        ne = simple_extrema_count(np, live_res)
        stop = "residue has %d extrema" % ne if ne <= 2 else "absolute residue threshold"
        refs.insert(0, ("live", [list(r) for r in live_imfs], stop))

    for label, ref, stop in refs:
        print("%s: IMFs libemd %d, PyEMD %d (PyEMD stop: %s)" % (label, len(lib), len(ref),
                                                                 stop or "?"))
        if len(lib) < len(ref):
            print("FAIL: libemd returned fewer IMFs than PyEMD")
            ok = False
        elif stop.startswith("residue has") and len(lib) != len(ref):
            print("FAIL: PyEMD's residue has <= 2 extrema: the counts must be equal")
            ok = False
        good, lines = compare_sets(label, lib, ref, tol)
        print("\n".join(lines))
        ok = ok and good
        if not good and label == "live" and args.diagnose:
            diagnose(args, np, x, lib, ref, tol)

    print("PASS" if ok else "FAIL")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
