#!/usr/bin/env python3
"""Regenerate the PyEMD golden files data/golden/emd/pyemd_<case>.csv + .meta.

Each CSV holds the input signal and the IMFs of PyEMD 1.10's
``EMD(FIXE=10).emd(x)`` (spline 'cubic' = scipy CubicSpline not-a-knot,
extrema 'simple', nbsym 2): columns ``t_s`` (sample index), ``x_1`` (input)
and ``imf1_1 .. imfK_1`` (PyEMD's ``emd.imfs``, the residue is not stored:
it is x minus the IMFs).  Numbers are written with repr(), which round-trips
every double exactly.

tests/pyemd/pyemd_compare.py reads the input column, runs libemd with
EMD_PRESET_PYEMD and compares the first min(K_pyemd, K_libemd) IMFs with
these files (or with PyEMD itself when it is importable).

Never run by CI.  Needs numpy, scipy and emd-signal==1.10.0:

    python3 -m venv /tmp/venv && /tmp/venv/bin/pip install emd-signal==1.10.0
    /tmp/venv/bin/python data/gen/pyemd_golden.py            # all cases
    /tmp/venv/bin/python data/gen/pyemd_golden.py sines_1000 # one case
"""

import datetime
import os
import platform
import sys

GENERATOR_VERSION = "1"
TOLERANCE_ABS = 1e-10

HERE = os.path.dirname(os.path.abspath(__file__))
OUTDIR = os.path.normpath(os.path.join(HERE, "..", "golden", "emd"))


def sig_sines(np, n):
    """docs/emd-peers.md §2a."""
    t = np.arange(n) / n
    return (np.sin(2 * np.pi * 5 * t) + 0.5 * np.sin(2 * np.pi * 40 * t)
            + 0.2 * np.sin(2 * np.pi * 200 * t))


def sig_noise(np, n):
    """docs/emd-peers.md §2b."""
    return np.random.default_rng(12345).standard_normal(n)


def sig_quant(np, n):
    """Two tones quantised to steps of 1/16 (ADC-like): many interior
    plateaus, about half of the plateau extrema have an even number of
    samples, i.e. a half-integer centre that PyEMD rounds half to even."""
    t = np.arange(n) / n
    s = np.sin(2 * np.pi * 3 * t + 0.3) + 0.6 * np.sin(2 * np.pi * 23 * t + 0.4)
    return np.round(s * 16) / 16


def sig_chirp(np, n):
    """Linear chirp, 4 -> 64 cycles per record, on a slow tone."""
    t = np.arange(n) / n
    return np.cos(2 * np.pi * (4 * t + 30 * t * t)) + 0.4 * np.sin(2 * np.pi * 2 * t)


CASES = {
    "sines_1000": (sig_sines, 1000,
                   "x = sin(2 pi 5 t) + 0.5 sin(2 pi 40 t) + 0.2 sin(2 pi 200 t), t = n/N (docs/emd-peers.md §2a)"),
    "sines_10000": (sig_sines, 10000,
                    "x = sin(2 pi 5 t) + 0.5 sin(2 pi 40 t) + 0.2 sin(2 pi 200 t), t = n/N (docs/emd-peers.md §2a)"),
    "noise_1000": (sig_noise, 1000, "x = numpy.random.default_rng(12345).standard_normal(N) (docs/emd-peers.md §2b)"),
    "noise_10000": (sig_noise, 10000, "x = numpy.random.default_rng(12345).standard_normal(N) (docs/emd-peers.md §2b)"),
    "quant_2000": (sig_quant, 2000,
                   "x = round(16 (sin(2 pi 3 t + 0.3) + 0.6 sin(2 pi 23 t + 0.4))) / 16, t = n/N"),
    "chirp_3000": (sig_chirp, 3000,
                   "x = cos(2 pi (4 t + 30 t^2)) + 0.4 sin(2 pi 2 t), t = n/N"),
}


def plateau_stats(np, x):
    """(interior plateau extrema, of which with a half-integer centre,
    plateaus touching samples 0..1 or the last sample)."""
    d = np.diff(x)
    bad = d == 0
    dd = np.diff(np.concatenate(([0], bad.astype(int), [0])))
    debs = np.nonzero(dd == 1)[0]
    fins = np.nonzero(dd == -1)[0]
    edge = int(np.sum(debs <= 1) + np.sum(fins >= len(x) - 1))
    inner = (debs >= 1) & (fins <= len(x) - 2)
    debs, fins = debs[inner], fins[inner]
    ext = ((d[debs - 1] > 0) & (d[fins] < 0)) | ((d[debs - 1] < 0) & (d[fins] > 0))
    half = ext & ((debs + fins) % 2 == 1)
    return int(np.sum(ext)), int(np.sum(half)), edge


def n_extrema(np, x):
    from PyEMD import EMD
    r = EMD()._find_extrema_simple(np.arange(len(x), dtype=float), x)
    return len(r[0]) + len(r[2])


def generate(name):
    import numpy as np
    import scipy
    import PyEMD
    from PyEMD import EMD

    fn, n, desc = CASES[name]
    x = np.ascontiguousarray(fn(np, n), dtype=np.float64)
    pl_ext, pl_half, pl_edge = plateau_stats(np, x)
    if pl_edge:
        raise SystemExit("%s: a plateau touches the first two or the last sample "
                         "(PyEMD edge bug): change the signal" % name)
    # count PyEMD's 3-knot (natural) spline calls: EMD_F_SMALL_NATURAL
    pyemd_mod = sys.modules["PyEMD.EMD"]
    orig3 = pyemd_mod.cubic_spline_3pts
    calls3 = [0]

    def counted3(*a):
        calls3[0] += 1
        return orig3(*a)

    pyemd_mod.cubic_spline_3pts = counted3
    try:
        emd = EMD(FIXE=10)
        emd.emd(x, max_imf=-1)
    finally:
        pyemd_mod.cubic_spline_3pts = orig3
    imfs, res = emd.get_imfs_and_residue()
    k = imfs.shape[0]
    res_ext = n_extrema(np, res)
    if res_ext <= 2:
        stop = "residue has %d extrema (<= 2)" % res_ext
    else:
        stop = ("absolute residue threshold (range_thr 0.001 / total_power_thr 0.005): "
                "residue still has %d extrema, range %.3g" % (res_ext, float(np.ptp(res))))

    os.makedirs(OUTDIR, exist_ok=True)
    csv = os.path.join(OUTDIR, "pyemd_%s.csv" % name)
    with open(csv, "w", newline="\n") as f:
        f.write(",".join(["t_s", "x_1"] + ["imf%d_1" % (i + 1) for i in range(k)]) + "\n")
        for j in range(n):
            row = [str(j), repr(float(x[j]))] + [repr(float(imfs[i, j])) for i in range(k)]
            f.write(",".join(row) + "\n")

    meta = os.path.join(OUTDIR, "pyemd_%s.meta" % name)
    cmd = "python3 data/gen/pyemd_golden.py %s" % name
    with open(meta, "w", newline="\n") as f:
        f.write("# golden data for tests/pyemd (libemd EMD_PRESET_PYEMD vs PyEMD)\n")
        f.write("case: pyemd_%s\n" % name)
        f.write("file: data/golden/emd/pyemd_%s.csv\n" % name)
        f.write("generator: data/gen/pyemd_golden.py\n")
        f.write("generator_version: %s\n" % GENERATOR_VERSION)
        f.write("command: %s   (run with a python that has emd-signal==1.10.0)\n" % cmd)
        f.write("date: %s\n" % datetime.date.today().isoformat())
        f.write("python: %s\n" % platform.python_version())
        f.write("pyemd: emd-signal %s\n" % getattr(PyEMD, "__version__", "?"))
        f.write("numpy: %s\n" % np.__version__)
        f.write("scipy: %s\n" % scipy.__version__)
        f.write("reference_call: PyEMD.EMD(FIXE=10).emd(x, max_imf=-1); columns = emd.imfs\n")
        f.write("pyemd_settings: spline_kind cubic (scipy CubicSpline not-a-knot; natural 3-point "
                "spline for 3 knots), extrema_detection simple, nbsym 2, FIXE 10\n")
        f.write("signal: %s\n" % desc)
        f.write("n: %d\n" % n)
        f.write("columns: t_s = sample index, x_1 = input, imf<k>_1 = PyEMD IMF k\n")
        f.write("interior_plateau_extrema: %d (half-integer centre: %d)\n" % (pl_ext, pl_half))
        f.write("three_knot_splines: %d (envelopes through exactly 3 knots)\n" % calls3[0])
        f.write("pyemd_imfs: %d\n" % k)
        f.write("pyemd_stop: %s\n" % stop)
        f.write("compare: first min(pyemd_imfs, libemd IMFs) IMFs, every sample\n")
        f.write("tolerance_abs: %g\n" % TOLERANCE_ABS)
    print("%s: N=%d, %d IMFs, stop: %s -> %s" % (name, n, k, stop, csv))


def main(argv):
    names = argv[1:] or list(CASES)
    for name in names:
        if name not in CASES:
            raise SystemExit("unknown case %r; cases: %s" % (name, ", ".join(CASES)))
        generate(name)


if __name__ == "__main__":
    main(sys.argv)
