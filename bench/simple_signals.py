#!/usr/bin/env python3
"""The simple signals every EMD user tries first, through `iemd`, per method.

    simple_signals.py --iemd BUILD/apps/iemd [--methods iemd,iemd-env,emd]
                      [--sizes "1000 10000 100000"] [--csv OUT.csv]

Signals (t = i/N, i = 0..N-1):
  tones  sin 2 pi 5 t + 1/2 sin 2 pi 40 t + 1/4 sin 2 pi 300 t
  chirp  sin 2 pi phi(i), instantaneous frequency from 1/200 to 1/10 cycles
         per sample, linear in i
  noise  numpy.random.default_rng(12345).standard_normal(N)

For each signal, N and method: the components (IMFs + residue), and
  tones: for each tone the largest share <c_k, tone> / <tone, tone> over the
         components (the tone's energy carried by one component);
  chirp, noise: the IMFs below 1e-4 of the total energy (the residue not
         counted) and log2 N + 1;
  cpu:   the child's CPU seconds (getrusage), and its ratio to the EMD
         method's on the same input.
Prints a Markdown table; --csv writes the rows.  Needs numpy.
"""

import argparse
import csv
import io
import math
import resource
import subprocess
import sys

import numpy as np


def signals(n):
    t = np.arange(n) / n
    tones = [np.sin(2 * np.pi * 5 * t), 0.5 * np.sin(2 * np.pi * 40 * t), 0.25 * np.sin(2 * np.pi * 300 * t)]
    i = np.arange(n)
    f0, f1 = 1.0 / 200, 1.0 / 10
    chirp = np.sin(2 * np.pi * (f0 * i + 0.5 * (f1 - f0) * i * i / n))
    noise = np.random.default_rng(12345).standard_normal(n)
    return {"tones": (sum(tones), tones), "chirp": (chirp, None), "noise": (noise, None)}


def run(iemd, method, x):
    buf = io.StringIO()
    buf.write("i,x\n")
    np.savetxt(buf, np.c_[np.arange(len(x)), x], delimiter=",", fmt="%.17g")
    r0 = resource.getrusage(resource.RUSAGE_CHILDREN)
    p = subprocess.run([iemd, "-m", method], input=buf.getvalue().encode(), capture_output=True)
    r1 = resource.getrusage(resource.RUSAGE_CHILDREN)
    if p.returncode != 0:
        sys.exit("simple_signals: iemd -m %s failed: %s" % (method, p.stderr.decode().strip()))
    d = np.loadtxt(io.BytesIO(p.stdout), delimiter=",", skiprows=1)
    cpu = (r1.ru_utime - r0.ru_utime) + (r1.ru_stime - r0.ru_stime)
    return d[:, 1:].T, cpu


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--iemd", required=True)
    ap.add_argument("--methods", default="iemd,iemd-env,emd")
    ap.add_argument("--sizes", default="1000 10000 100000")
    ap.add_argument("--csv")
    a = ap.parse_args()
    methods = a.methods.split(",")
    if "emd" not in methods:
        methods.append("emd")
    rows = []
    for n in [int(s) for s in a.sizes.split()]:
        for name, (x, parts) in signals(n).items():
            emd_cpu = None
            res = {}
            for m in methods:
                c, cpu = run(a.iemd, m, x)
                res[m] = (c, cpu)
                if m == "emd":
                    emd_cpu = cpu
            for m in methods:
                c, cpu = res[m]
                row = {"signal": name, "n": n, "method": m, "components": len(c), "cpu_s": cpu,
                       "cpu_ratio_emd": cpu / emd_cpu if emd_cpu else float("nan")}
                if parts is not None:
                    for k, p in enumerate(parts):
                        row["tone%d_share" % (k + 1)] = float(np.max(c @ p) / (p @ p))
                else:
                    e = np.sum(c * c, axis=1)
                    row["tiny_imfs"] = int(np.sum(e[:-1] < 1e-4 * e.sum()))
                    row["log2n_plus_1"] = math.floor(math.log2(n)) + 1
                rows.append(row)
    if a.csv:
        keys = sorted({k for r in rows for k in r}, key=lambda k: (k not in ("signal", "n", "method"), k))
        with open(a.csv, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=keys)
            w.writeheader()
            w.writerows(rows)
    print("| signal | N | method | components | tone shares (5 / 40 / 300) or tiny IMFs (log2 N + 1) | CPU s | / EMD |")
    print("|---|---|---|---|---|---|---|")
    for r in rows:
        if r["signal"] == "tones":
            what = " / ".join("%.4f" % r["tone%d_share" % k] for k in (1, 2, 3))
        else:
            what = "%d (%d)" % (r["tiny_imfs"], r["log2n_plus_1"])
        print("| %s | %d | %s | %d | %s | %.3f | %.1f |" % (r["signal"], r["n"], r["method"], r["components"],
                                                           what, r["cpu_s"], r["cpu_ratio_emd"]))


if __name__ == "__main__":
    main()
