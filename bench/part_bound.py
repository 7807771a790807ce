#!/usr/bin/env python3
"""How well can one component match a part of a benchmark record?

Reads the records that `bench_records --dump DIR` writes (DIR/FAMILY_AXIS_CASE_KMH.csv:
x_m, record_m_s2, smooth_m_s2, then one column per part) and prints, for every
part, the fraction of its energy within a band around its own frequency f0
(the peak of its periodogram) and the correlation bound that follows: a
component that holds exactly that band of the part correlates with the part
at sqrt(fraction), and no component confined to the band does better.

  python3 bench/part_bound.py DIR [--family R1] [--bands 0.5:2,0.333:3]

Needs numpy.  docs/emd-algorithms.md §3.13 quotes its output for R1.
"""
import argparse
import glob
import os
import sys

import numpy as np


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[1])
    ap.add_argument("dir")
    ap.add_argument("--family", default="R1")
    ap.add_argument("--bands", default="0.5:2,0.333:3",
                    help="comma-separated LO:HI in units of f0")
    a = ap.parse_args()
    bands = [tuple(float(v) for v in b.split(":")) for b in a.bands.split(",")]
    files = sorted(glob.glob(os.path.join(a.dir, a.family + "_*.csv")))
    if not files:
        sys.exit(f"part_bound: no {a.family}_*.csv in {a.dir}")
    print("| record | part | " + " | ".join(
        f"energy in [{lo:g}, {hi:g}] f0 | corr bound" for lo, hi in bands) + " |")
    print("|---|---|" + "---|---|" * len(bands))
    for f in files:
        d = np.genfromtxt(f, delimiter=",", names=True)
        for part in d.dtype.names[3:]:
            p = d[part]
            P = np.abs(np.fft.rfft(p)) ** 2
            F = np.fft.rfftfreq(len(p))
            f0 = F[np.argmax(P[1:]) + 1]
            cells = []
            for lo, hi in bands:
                m = (F >= lo * f0) & (F < hi * f0)
                fr = P[m].sum() / P.sum()
                cells += [f"{fr:.4f}", f"{np.sqrt(fr):.4f}"]
            name = os.path.basename(f)[:-4]
            print(f"| {name} | {part.replace('_m_s2', '')} | " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
