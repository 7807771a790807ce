#!/usr/bin/env python3
"""Regenerate data/golden/emd/ens_pyemd_<case>.csv + .meta: EEMD by PyEMD's
EMD on libemd's noise.

libemd's ensemble noise (emd_noise_f64, docs/libemd.md "Ensembles") is a
specified, counter-based generator; it is re-implemented here in numpy from
that specification.  For member i = 0 .. members-1 the script runs PyEMD
1.10's EMD(FIXE=10) (the settings that libemd's EMD_PRESET_PYEMD reproduces,
data/gen/pyemd_golden.py; PyEMD's absolute stop thresholds range_thr and
total_power_thr set to 0 so that, like libemd, it stops only when the
residue has <= 2 extrema or max_imf = M - 1 IMFs are found) on

    y_i = x + noise * std(x) * w_i        (std: population)

lays the result out as libemd's ensemble rows (IMF 1 .. IMF M-1, rows not
reached = 0, residue last, M = floor(log2 n)) and averages over members.

CSV: comment lines '# key: value' (n, members, noise, seed, rows), a header,
then per sample: x, w0 (the noise of member 0), row1 .. rowM.  Numbers are
written with repr() (exact round trip).  tests/emd/check_ens.c compares the
noise with emd_noise_f64 and the rows with emd_ens_decompose_f64
(EMD_PRESET_PYEMD inner options).

    <python with emd-signal==1.10.0> data/gen/ens_pyemd_golden.py          # write
    <python with emd-signal==1.10.0> data/gen/ens_pyemd_golden.py --check  # compare

--check recomputes with the live PyEMD and compares with the stored files
(exit 0 = equal to 1e-12, 1 = different, 77 = numpy/PyEMD not importable:
CTest reports a skip).  Writing is never run by CI.
"""

import datetime
import os
import platform
import sys

GENERATOR_VERSION = "1"
MEMBERS = 5
NOISE = 0.2
SEED = 2026
CHECK_TOL = 1e-12

HERE = os.path.dirname(os.path.abspath(__file__))
OUTDIR = os.path.normpath(os.path.join(HERE, "..", "golden", "emd"))

G = 0x9E3779B97F4A7C15
M64 = (1 << 64) - 1


def sig_sines(np, n):
    """docs/emd-peers.md §2a."""
    t = np.arange(n) / n
    return (np.sin(2 * np.pi * 5 * t) + 0.5 * np.sin(2 * np.pi * 40 * t)
            + 0.2 * np.sin(2 * np.pi * 200 * t))


def sig_noise(np, n):
    """docs/emd-peers.md §2b."""
    return np.random.default_rng(12345).standard_normal(n)


CASES = {
    "sines_1000": (sig_sines, 1000,
                   "x = sin(2 pi 5 t) + 0.5 sin(2 pi 40 t) + 0.2 sin(2 pi 200 t), t = n/N (docs/emd-peers.md §2a)"),
    "noise_1000": (sig_noise, 1000, "x = numpy.random.default_rng(12345).standard_normal(N) (docs/emd-peers.md §2b)"),
}


def mix(np, z):
    """splitmix64 finaliser on a uint64 array (wrapping arithmetic)."""
    z = (z ^ (z >> np.uint64(30))) * np.uint64(0xBF58476D1CE4E5B9)
    z = (z ^ (z >> np.uint64(27))) * np.uint64(0x94D049BB133111EB)
    return z ^ (z >> np.uint64(31))


def libemd_noise(np, seed, member, n):
    """emd_noise_f64(seed, member, w, n) from its specification:
    pair p, counter c = member << 32 | p, h(k) = mix(seed + (k + 1) G),
    h0 = h(2c), h1 = h(2c + 1), u1 = ((h0 >> 11) | 1) 2^-53,
    u2 = (h1 >> 11) 2^-53, w[2p] = sqrt(-2 ln u1) cos(2 pi u2),
    w[2p+1] = sqrt(-2 ln u1) sin(2 pi u2)."""
    pairs = (n + 1) // 2
    p = np.arange(pairs, dtype=np.uint64) & np.uint64(0xFFFFFFFF)
    k0 = ((np.uint64(member) << np.uint64(33)) & np.uint64(M64)) | (p << np.uint64(1))
    with np.errstate(over="ignore"):
        s0 = np.uint64(seed) + (k0 + np.uint64(1)) * np.uint64(G)
        s1 = np.uint64(seed) + (k0 + np.uint64(2)) * np.uint64(G)
        h0, h1 = mix(np, s0), mix(np, s1)
    u1 = ((h0 >> np.uint64(11)) | np.uint64(1)).astype(np.float64) * 2.0 ** -53
    u2 = (h1 >> np.uint64(11)).astype(np.float64) * 2.0 ** -53
    rad = np.sqrt(-2.0 * np.log(u1))
    w = np.empty(2 * pairs)
    w[0::2] = rad * np.cos(2 * np.pi * u2)
    w[1::2] = rad * np.sin(2 * np.pi * u2)
    return w[:n]


def rows_of(np, EMD, y, M):
    """PyEMD EMD(FIXE=10) of y laid out as libemd's M ensemble rows."""
    emd = EMD(FIXE=10, range_thr=0.0, total_power_thr=0.0)
    emd.emd(y, max_imf=M - 1)
    imfs, res = emd.get_imfs_and_residue()
    out = np.zeros((M, len(y)))
    k = imfs.shape[0] if imfs.ndim == 2 else 0
    if k > M - 1:
        raise RuntimeError("PyEMD returned %d IMFs, max_imf was %d" % (k, M - 1))
    if k:
        out[:k] = imfs
    out[M - 1] = res
    return out, k


def compute(np, EMD, case):
    fn, n, _ = CASES[case]
    x = fn(np, n)
    M = n.bit_length() - 1  # floor(log2 n)
    a = NOISE * np.std(x)
    acc = None
    counts = []
    for i in range(MEMBERS):
        r, k = rows_of(np, EMD, x + a * libemd_noise(np, SEED, i, n), M)
        counts.append(k)
        acc = r if acc is None else acc + r  # member order
    return x, libemd_noise(np, SEED, 0, n), acc / MEMBERS, M, counts


def csv_path(case):
    return os.path.join(OUTDIR, "ens_pyemd_%s.csv" % case)


def write(np, EMD, case, versions):
    x, w0, rows, M, counts = compute(np, EMD, case)
    n = len(x)
    lines = ["# libemd EEMD golden data: PyEMD EMD(FIXE=10) on libemd's noise",
             "# n: %d" % n, "# members: %d" % MEMBERS, "# noise: %r" % NOISE,
             "# seed: %d" % SEED, "# rows: %d" % M,
             ",".join(["x", "w0"] + ["row%d" % (k + 1) for k in range(M)])]
    for t in range(n):
        lines.append(",".join(repr(float(v)) for v in [x[t], w0[t]] + list(rows[:, t])))
    with open(csv_path(case), "w") as f:
        f.write("\n".join(lines) + "\n")
    meta = [
        "# golden data for tests/emd/check_ens.c (EEMD vs PyEMD on the same noise)",
        "case: ens_pyemd_%s" % case,
        "file: data/golden/emd/ens_pyemd_%s.csv" % case,
        "generator: data/gen/ens_pyemd_golden.py",
        "generator_version: %s" % GENERATOR_VERSION,
        "command: python3 data/gen/ens_pyemd_golden.py   (run with a python that has emd-signal==1.10.0)",
        "date: %s" % datetime.date.today().isoformat(),
        "python: %s" % platform.python_version(),
        "pyemd: emd-signal %s" % versions[0],
        "numpy: %s" % versions[1],
        "scipy: %s" % versions[2],
        "reference_call: PyEMD.EMD(FIXE=10, range_thr=0, total_power_thr=0).emd(y_i, max_imf=M-1)",
        "noise: libemd emd_noise_f64 (docs/libemd.md, Ensembles), re-implemented in numpy",
        "members: %d" % MEMBERS,
        "noise_amplitude: %r (times the population std of x)" % NOISE,
        "seed: %d" % SEED,
        "signal: %s" % CASES[case][2],
        "n: %d" % n,
        "rows: %d (IMF 1 .. IMF %d, residue last; rows a member did not reach are 0)" % (M, M - 1),
        "imfs_per_member: %s" % " ".join(str(c) for c in counts),
        "columns: x = input, w0 = noise of member 0, row<k> = mean over members of row k",
        "compare: libemd EMD_PRESET_PYEMD EEMD rows, every sample, 1e-12 absolute (measured 1.2e-15); w0 to 1e-13 (measured 1.7e-15)",
    ]
    with open(os.path.join(OUTDIR, "ens_pyemd_%s.meta" % case), "w") as f:
        f.write("\n".join(meta) + "\n")
    print("wrote %s (members' IMFs: %s)" % (csv_path(case), counts))


def read_csv(path):
    with open(path) as f:
        body = [ln for ln in f.read().splitlines() if ln and not ln.startswith("#")]
    return [[float(v) for v in ln.split(",")] for ln in body[1:]]


def check(np, EMD, case):
    x, w0, rows, M, counts = compute(np, EMD, case)
    stored = np.array(read_csv(csv_path(case)))
    live = np.column_stack([x, w0, rows.T])
    if stored.shape != live.shape:
        print("FAIL %s: shape %s, stored %s" % (case, live.shape, stored.shape))
        return False
    d = float(np.max(np.abs(stored - live)))
    ok = d <= CHECK_TOL
    print("%s %s: max |live PyEMD - golden| = %.3g (members' IMFs %s)" %
          ("OK" if ok else "FAIL", case, d, counts))
    return ok


def main(argv):
    try:
        import numpy as np
        import scipy
        from PyEMD import EMD
        from importlib.metadata import version
    except ImportError as e:
        print("SKIP: %s" % e)
        return 77
    versions = (version("emd-signal"), np.__version__, scipy.__version__)
    if "--check" in argv:
        return 0 if all([check(np, EMD, c) for c in CASES]) else 1
    for c in CASES:
        write(np, EMD, c, versions)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
