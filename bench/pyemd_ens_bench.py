#!/usr/bin/env python3
"""PyEMD 1.10 EEMD / CEEMDAN on the same input as bench_ens.

    pyemd_ens_bench.py --input FILE.f64 --method eemd|ceemdan [--members 100] [--reps 1]

EEMD(trials=members, noise_width=0.2*std/(max-min)) -- PyEMD's noise width is
relative to the signal's range, so this is noise 0.2 std as for libemd --
with EMD(FIXE=10), max_imf=10, one process (parallel=False); CEEMDAN(trials,
epsilon=0.2) likewise.  Prints the same key=value fields as bench_ens
(cpu = time.process_time, wall = time.perf_counter, maxrss of the process).
"""
import argparse
import resource
import time

import numpy as np
from PyEMD import CEEMDAN, EEMD, EMD


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--input", required=True)
    ap.add_argument("--method", default="eemd")
    ap.add_argument("--members", type=int, default=100)
    ap.add_argument("--reps", type=int, default=1)
    a = ap.parse_args()
    x = np.fromfile(a.input, dtype=np.float64)
    cpu, wall, k = [], [], 0
    for _ in range(a.reps):
        emd = EMD(FIXE=10)
        if a.method == "ceemdan":
            m = CEEMDAN(trials=a.members, epsilon=0.2, ext_EMD=emd, parallel=False)
            m.noise_seed(12345)
            c0, w0 = time.process_time(), time.perf_counter()
            imfs = m.ceemdan(x, max_imf=10)
        else:
            w = 0.2 * np.std(x) / (np.max(x) - np.min(x))
            m = EEMD(trials=a.members, noise_width=w, ext_EMD=emd, parallel=False)
            m.noise_seed(12345)
            c0, w0 = time.process_time(), time.perf_counter()
            imfs = m.eemd(x, max_imf=10)
        cpu.append(time.process_time() - c0)
        wall.append(time.perf_counter() - w0)
        k = imfs.shape[0]
    cpu.sort()
    wall.sort()
    rss = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    print("method=%s n=%d members=%d threads=1 cpu=%.6g wall=%.6g rows=%d nonzero_rows=%d "
          "workspace_bytes=0 maxrss_kib=%d"
          % (a.method, x.size, a.members, cpu[len(cpu) // 2], wall[len(wall) // 2], k, k, rss))


if __name__ == "__main__":
    main()
