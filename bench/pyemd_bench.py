#!/usr/bin/env python3
"""Time PyEMD EMD(FIXE=10).emd(x, max_imf=10) on one float64 input file.

    pyemd_bench.py --input FILE.f64 --signal NAME [--reps R] [--warmup W]
    pyemd_bench.py --gen DIR --sizes "1000 10000 ..."   (write the inputs)

Prints one key=value line like bench_emd: median CPU (time.process_time) and
wall seconds of the emd() call only, IMFs (excluding the residue), total
sifts = 10 x IMFs (FIXE), ns per sample per sift, peak RSS (KiB) of this
process.  --gen writes sines_<N>.f64 and noise_<N>.f64 (docs/emd-peers.md §2:
(a) sin(2 pi 5 t) + 0.5 sin(2 pi 40 t) + 0.2 sin(2 pi 200 t), t = n/N;
(b) numpy.random.default_rng(12345).standard_normal(N)), native float64.
"""

import argparse
import os
import resource
import statistics
import sys
import time


def gen(outdir, sizes):
    import numpy as np
    os.makedirs(outdir, exist_ok=True)
    for n in sizes:
        t = np.arange(n) / n
        a = np.sin(2 * np.pi * 5 * t) + 0.5 * np.sin(2 * np.pi * 40 * t) + 0.2 * np.sin(2 * np.pi * 200 * t)
        b = np.random.default_rng(12345).standard_normal(n)
        a.astype(np.float64).tofile(os.path.join(outdir, "sines_%d.f64" % n))
        b.astype(np.float64).tofile(os.path.join(outdir, "noise_%d.f64" % n))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--input")
    ap.add_argument("--signal", default="?")
    ap.add_argument("--reps", type=int, default=-1)
    ap.add_argument("--warmup", type=int, default=-1)
    ap.add_argument("--gen")
    ap.add_argument("--sizes", default="1000 10000 100000 1000000")
    args = ap.parse_args()
    if args.gen:
        gen(args.gen, [int(s) for s in args.sizes.split()])
        return 0

    import numpy as np
    from PyEMD import EMD
    import PyEMD

    x = np.fromfile(args.input, dtype=np.float64)
    n = len(x)
    reps = args.reps if args.reps > 0 else (7 if n <= 1000 else 5 if n <= 10000 else 3 if n <= 100000 else 1)
    warmup = args.warmup if args.warmup >= 0 else (1 if n <= 100000 else 0)
    cpu, wall = [], []
    k = 0
    for r in range(-warmup, reps):
        emd = EMD(FIXE=10)
        c0, w0 = time.process_time(), time.perf_counter()
        emd.emd(x, max_imf=10)
        c1, w1 = time.process_time(), time.perf_counter()
        k = emd.imfs.shape[0]
        if r >= 0:
            cpu.append(c1 - c0)
            wall.append(w1 - w0)
    cm, wm = statistics.median(cpu), statistics.median(wall)
    sifts = 10 * k
    rss = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    print("impl=pyemd setting=pyemd-fixe10 real=f64 signal=%s n=%d reps=%d cpu_s=%.6g wall_s=%.6g "
          "imfs=%d sifts=%d ns_sample_sift=%.4g maxrss_kib=%d version=%s status=0"
          % (args.signal, n, reps, cm, wm, k, sifts, 1e9 * cm / (n * sifts) if sifts else 0.0,
             rss, PyEMD.__version__))
    return 0


if __name__ == "__main__":
    sys.exit(main())
