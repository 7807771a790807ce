#!/usr/bin/env python3
"""Regenerate data/golden/vtc/: reference numbers of the numpy prototype of
Zhai's vertical vehicle-track model for the seed harmonic cases (docs/vtc-model.md
sections 6 and 11), so that the libvtc tests need no prototype at test time.

The prototype (vtc_model.py, harmonic.py) is reference material outside the
repository; it is imported from --prototype and never copied here.  Every run
goes through harmonic.case() itself (L = 180 m, supports at (i - 1/2) 0.6 m,
rear wheel at 15 m and wheelset 1 at 35.5 m at t = 0, 25 m smooth lead-in,
100 m continuous harmonic, dt = 1e-4 s, default_params(), sign +1, static
start, Zhai psi = phi = 1/2 with a psi = phi = 0 first step).

Positions are written in wheelset-1 coordinates: x_m = v t, the distance
travelled by the leading wheelset from where it is at t = 0, so the
irregularity spans x_m in [25, 125].

Never run by CI.  Needs numpy and scipy; run from the repository root:

    python3 data/gen/vtc_prototype_golden.py \\
        --prototype DIR [--out data/golden/vtc]

DIR holds vtc_model.py and harmonic.py (or set VTC_PROTOTYPE_DIR); the .meta
files identify them by sha256, not by their location.

It prints the prototype numbers next to docs/vtc-model.md §11's table and exits
with status 1, writing nothing, if any of the checked numbers differs from the
published one by more than 0.5 % (--force writes the files anyway).
"""

import argparse
import datetime
import hashlib
import importlib
import os
import platform
import shlex
import sys
import time

GENERATOR_VERSION = "1"
HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", ".."))

# seed set-up (harmonic.case() defaults, spelled out)
L_RAIL = 180.0
DT = 1e-4
LEAD = 25.0
LENGTH = 100.0
SIGN = +1
LS = 0.6
SPEEDS = [150, 200, 250, 300, 350]
CASES = {
    "single": [(10.0, 0.005)],
    "bi": [(10.0, 0.005), (5.0, 0.001)],
}
CONFIGS = {"nm300": 300, "nm30": 30}
HISTORIES = [("single", "nm300", 350), ("bi", "nm300", 350),
             ("bi", "nm30", 350), ("single", "nm30", 150)]
HIST_EVERY = 10

TOL_PEAKS_REL = 0.01
TOL_HIST_RMS_REL = 0.02
TOL_STATIC_REL = 1e-6
TOL_STATIC_ABS = 1e-12
CHECK_REL = 0.005

# docs/vtc-model.md §11: speed -> (NM=300 raw_ss, NM=300 lp_ss, NM=300 raw_all,
# NM=30 lp_ss, NM=300 P_w1 min kN, P_w1 max kN)
PUBLISHED = {
    "single": {
        350: (9.6072, 9.5834, 11.196, 9.3481, 61.6, 90.7),
        300: (7.0407, 7.0200, 8.436, 6.8606, 65.6, 87.8),
        250: (4.8355, 4.8191, 5.980, 4.7596, 69.2, 86.0),
        200: (3.0889, 3.0623, 3.891, 3.0465, 72.3, 84.2),
        150: (1.7452, 1.7182, 2.241, 1.7145, 74.1, 83.1),
    },
    "bi": {
        350: (19.366, 19.341, 19.366, 17.101, 51.8, 100.3),
        300: (13.722, 13.702, 13.960, 12.486, 57.7, 94.6),
        250: (9.162, 9.137, 10.077, 8.638, 63.2, 91.3),
        200: (5.722, 5.701, 6.703, 5.511, 68.2, 87.4),
        150: (3.171, 3.152, 3.923, 3.094, 72.4, 84.9),
    },
}

PROTO_FILES = ["vtc_model.py", "harmonic.py"]


def comps_str(comps):
    return "[" + ", ".join("(%g m, %g m)" % c for c in comps) + "]"


def fmt(v):
    return "%.10g" % v


def sha256(path):
    h = hashlib.sha256()
    with open(path, "rb") as f:
        h.update(f.read())
    return h.hexdigest()


def one_run(np, signal, harmonic, p, case, config, speed_kmh):
    comps = CASES[case]
    nm = CONFIGS[config]
    res, r, m, x1 = harmonic.case(p, speed_kmh, comps, dt=DT, L=L_RAIL, NM=nm,
                                  sign=SIGN, length=LENGTH, lead=LEAD, verbose=False)
    speed = speed_kmh / 3.6
    xw0 = m.wheel_x(0, 0)[0]
    xs = xw0 + LEAD
    aw = r["aw"][:, 0]
    P1 = r["P"][:, 0]
    # the windows exactly as harmonic.case() builds them
    win_all = (x1 >= xs) & (x1 <= xs + LENGTH)
    lam0 = max(c[0] for c in comps)
    win_ss = (x1 >= xs + lam0) & (x1 <= xs + LENGTH - lam0)
    raw_ss = float(np.abs(aw[win_ss]).max())
    raw_all = float(np.abs(aw[win_all]).max())
    pmin = float(P1[win_all].min())
    pmax = float(P1[win_all].max())
    if (raw_ss != res["max_abs_ss"] or raw_all != res["max_abs_all"]
            or pmin != res["Pmin"] or pmax != res["Pmax"]):
        raise SystemExit("internal: window metrics differ from harmonic.case()'s")
    # zero-phase 4th-order Butterworth low-pass at 0.4 v / ls on the full history
    fc = 0.4 * speed / LS
    b, a = signal.butter(4, fc, btype="low", fs=1.0 / DT)
    lp = signal.filtfilt(b, a, aw)
    lp_ss = float(np.abs(lp[win_ss]).max())
    sos = signal.butter(4, fc, btype="low", fs=1.0 / DT, output="sos")
    lp_sos = signal.sosfiltfilt(sos, aw)
    sos_dev = float(abs(np.abs(lp_sos[win_ss]).max() - lp_ss) / lp_ss)
    out = dict(case=case, config=config, speed=speed_kmh, nm=nm, raw_ss=raw_ss,
               raw_all=raw_all, lp_ss=lp_ss, pmin=pmin, pmax=pmax, fc=fc,
               sos_dev=sos_dev, nsteps=len(r["t"]), n_ss=int(win_ss.sum()),
               n_all=int(win_all.sum()), sec=res["time"])
    if (case, config, speed_kmh) in HISTORIES:
        # row for step 0 = the static start state, as run() starts from it
        irr0 = harmonic.make_irr(xs, comps, LENGTH)
        x0 = m.static_state()
        a0, P0, zr0 = m.accel(x0, np.zeros_like(x0), 0.0, speed, lambda x: SIGN * irr0(x))
        t = np.concatenate(([0.0], r["t"]))
        cols = [
            t,
            speed * t,
            np.concatenate(([a0[m.izw][0]], aw)),
            np.concatenate(([P0[0]], P1)),
            np.concatenate(([x0[m.izw][0]], r["zw"][:, 0])),
            np.concatenate(([zr0[0]], r["zr"][:, 0])),
        ]
        idx = np.arange(0, len(t), HIST_EVERY)
        hist = np.column_stack([c[idx] for c in cols])
        hx = hist[:, 1]
        hwin = (hx >= LEAD) & (hx <= LEAD + LENGTH)
        out["hist"] = hist
        out["hist_rms"] = float(np.sqrt(np.mean(hist[hwin, 2] ** 2)))
        out["hist_nwin"] = int(hwin.sum())
    return out


def static_rows(np, vtc_model, p):
    rows = []
    for config, nm in CONFIGS.items():
        m = vtc_model.FastModel(p, L=L_RAIL, NM=nm)
        x = m.static_state()
        xw = m.wheel_x(0.0, 0.0)
        q = x[m.iq]
        zr1 = float(m.Phiw(xw)[0] @ q)
        i = int(np.argmin(np.abs(m.xs - xw[0])))
        zs = float(x[m.isl][i])
        zb = float(x[m.iba][i])
        vv = x[m.iv:m.iv + 10]
        a0, P0, _ = m.accel(x, np.zeros_like(x), 0.0, 0.0, lambda s: np.zeros_like(s))
        rows.append(dict(config=config, nm=nm, vals=[float(v) for v in vv] + [zr1, zs, zb],
                         isup=i, xsup=float(m.xs[i]), xw1=float(xw[0]),
                         amax=float(np.abs(a0).max()), psum=float(P0.sum()),
                         P0=m.d["P0"], G=m.d["G"], Mb=m.d["Mb"], delta0=m.d["delta0"]))
    return rows


def check_table(runs):
    """Print the comparison with docs/vtc-model.md §11; return the worst
    relative deviation among the gated numbers."""
    by = {(r["case"], r["config"], r["speed"]): r for r in runs}
    worst = 0.0
    print()
    print("comparison with docs/vtc-model.md §11 (dev = prototype/published - 1, %%; "
          "gate |dev| <= %.1f %%)" % (100 * CHECK_REL))
    hdr = ("%-6s %4s | %-18s | %-18s | %-18s | %-18s | %s" %
           ("case", "V", "nm300 raw_ss", "nm300 lp_ss", "nm300 raw_all", "nm30 lp_ss",
            "nm300 P_w1 kN (info)"))
    print(hdr)
    print("-" * len(hdr))
    for case in CASES:
        for v in sorted(SPEEDS, reverse=True):
            pub = PUBLISHED[case][v]
            a = by[(case, "nm300", v)]
            b = by[(case, "nm30", v)]
            ours = (a["raw_ss"], a["lp_ss"], a["raw_all"], b["lp_ss"])
            cells = []
            for o, q in zip(ours, pub[:4]):
                d = o / q - 1.0
                worst = max(worst, abs(d))
                cells.append("%8.4f %+7.3f%%%s" % (o, 100 * d, "!" if abs(d) > CHECK_REL else " "))
            pinfo = "%.1f-%.1f (pub %.1f-%.1f)" % (a["pmin"] / 1e3, a["pmax"] / 1e3, pub[4], pub[5])
            print("%-6s %4d | %s | %s" % (case, v, " | ".join(cells), pinfo))
    print("worst |dev| = %.3f %%" % (100 * worst))
    return worst


def write_meta(path, lines, common):
    with open(path, "w", newline="\n") as f:
        for ln in lines[:2]:
            f.write(ln + "\n")
        for ln in common:
            f.write(ln + "\n")
        for ln in lines[2:]:
            f.write(ln + "\n")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--prototype", default=os.environ.get("VTC_PROTOTYPE_DIR"),
                    help="directory with vtc_model.py and harmonic.py (relative to the repo root; "
                         "default $VTC_PROTOTYPE_DIR)")
    ap.add_argument("--out", default=os.path.join("data", "golden", "vtc"),
                    help="output directory (relative to the repo root)")
    ap.add_argument("--force", action="store_true",
                    help="write the files even if the section 11 check fails")
    args = ap.parse_args()
    if not args.prototype:
        raise SystemExit("give --prototype DIR (or VTC_PROTOTYPE_DIR): the prototype is not in the repository")
    proto = args.prototype if os.path.isabs(args.prototype) else os.path.join(ROOT, args.prototype)
    outdir = args.out if os.path.isabs(args.out) else os.path.join(ROOT, args.out)
    for fn in PROTO_FILES:
        if not os.path.isfile(os.path.join(proto, fn)):
            raise SystemExit("prototype file %s not found in %s" % (fn, proto))

    t_start = time.time()
    import numpy as np
    import scipy
    from scipy import signal
    sys.dont_write_bytecode = True  # leave no __pycache__ in the prototype directory
    sys.path.insert(0, os.path.abspath(proto))
    vtc_model = importlib.import_module("vtc_model")
    harmonic = importlib.import_module("harmonic")
    p = vtc_model.default_params()

    runs = []
    for config in CONFIGS:
        for case in CASES:
            for v in SPEEDS:
                r = one_run(np, signal, harmonic, p, case, config, v)
                runs.append(r)
                print("%-5s %-6s %3d km/h: raw_ss %8.4f raw_all %8.4f lp_ss %8.4f "
                      "P1 [%7.1f, %7.1f] N  (%d steps, %.1f s)" %
                      (config, case, v, r["raw_ss"], r["raw_all"], r["lp_ss"],
                       r["pmin"], r["pmax"], r["nsteps"], r["sec"]), flush=True)
    srows = static_rows(np, vtc_model, p)
    worst = check_table(runs)
    print()
    print("static state at t = 0 (mm; rad):")
    for s in srows:
        vv = s["vals"]
        print("  %-5s z_c %.4f  beta_c %.3e  z_t1 %.4f  z_w1 %.4f  z_r1 %.4f  z_s %.4f  z_b %.4f"
              "  (support %d at %.1f m; max|a0| %.2e; sum P %.2f N)" %
              (s["config"], 1e3 * vv[0], vv[1], 1e3 * vv[2], 1e3 * vv[6], 1e3 * vv[10],
               1e3 * vv[11], 1e3 * vv[12], s["isup"], s["xsup"], s["amax"], s["psum"]))
    elapsed = time.time() - t_start
    print("runtime %.1f s" % elapsed)
    if worst > CHECK_REL and not args.force:
        print("FAIL: a number differs from docs/vtc-model.md §11 by more than %.1f %%; "
              "nothing written" % (100 * CHECK_REL))
        return 1

    os.makedirs(outdir, exist_ok=True)
    rel_out = os.path.relpath(outdir, ROOT)
    # the prototype's location is the user's; the .meta records DIR
    argv, it = [], iter(sys.argv[1:])
    for a in it:
        if a == "--prototype":
            argv += [a, "DIR"]
            next(it, None)
        elif a.startswith("--prototype="):
            argv.append("--prototype=DIR")
        else:
            argv.append(a)
    cmd = "python3 " + shlex.join([os.path.relpath(os.path.abspath(sys.argv[0]), os.getcwd())]
                                  + argv)
    common = [
        "generator: data/gen/vtc_prototype_golden.py",
        "generator_version: %s" % GENERATOR_VERSION,
        "command: %s   (from the repository root, a python with numpy and scipy)" % cmd,
        "prototype_dir: DIR (outside the repository; its files by sha256 below)",
    ] + ["prototype_file: %s sha256 %s" % (fn, sha256(os.path.join(proto, fn))) for fn in PROTO_FILES] + [
        "date: %s" % datetime.date.today().isoformat(),
        "python: %s" % platform.python_version(),
        "numpy: %s" % np.__version__,
        "scipy: %s" % scipy.__version__,
        "setup: FastModel(default_params(), L=180 m, NM) via harmonic.case(); supports at (i-1/2)*0.6 m; "
        "rear wheel at 15 m, wheelset 1 at 35.5 m at t=0; lead-in 25 m; continuous harmonic 100 m, "
        "z0 = sum a(1-cos(2 pi s/lambda))/2, sign +1 (dip); dt = 1e-4 s; static start; "
        "Zhai psi = phi = 0.5, psi = phi = 0 on the first step; t_end = (lead + 100 + 2 m)/v",
        "parameters: docs/vtc-model.md §5 defaults: Ms = 170 kg per rail seat, Mb = %.4f kg (pyramid, no overlap), "
        "G = 4.57e-8 R^-0.149 = %.6g m/N^(2/3), ballast end neighbours fixed, Kb = 2.4e8, Kf = 6.5e7, "
        "Cpz = 5e5" % (srows[0]["Mb"], srows[0]["G"]),
        "coordinates: x_m = v t = position of wheelset 1 from its t=0 position (irregularity on [25, 125] m; "
        "prototype sleepers at x_m = 0.2 mod 0.6 m); z positive downward from the undeformed reference",
    ]

    # a. peaks
    peaks = os.path.join(outdir, "prototype_peaks.csv")
    with open(peaks, "w", newline="\n") as f:
        f.write("config,case,speed_kmh,raw_ss_m_s2,raw_all_m_s2,lp_ss_m_s2,F_wr1_min_N,F_wr1_max_N\n")
        for r in runs:
            f.write(",".join([r["config"], r["case"], str(r["speed"])]
                             + [fmt(r[k]) for k in ("raw_ss", "raw_all", "lp_ss", "pmin", "pmax")]) + "\n")
    worst_sos = max(r["sos_dev"] for r in runs)
    write_meta(os.path.join(outdir, "prototype_peaks.meta"), [
        "# golden data for the libvtc seed-case tests: prototype peak values (docs/vtc-model.md §11)",
        "file: %s/prototype_peaks.csv" % rel_out,
    ], common + [
        "cases: single = %s, bi = %s in phase at the start; " % (comps_str(CASES["single"]), comps_str(CASES["bi"]))
        + "speeds 150 200 250 300 350 km/h; config nm300 = NM 300 (converged), nm30 = NM 30 (truncated)",
        "raw_ss_m_s2: max |a_w1| over x_m in [25 + 10, 125 - 10] (lambda_max = 10 m excluded at both ends)",
        "raw_all_m_s2: max |a_w1| over x_m in [25, 125]",
        "lp_ss_m_s2: max |lp(a_w1)| over the raw_ss window; lp = scipy.signal.filtfilt(b, a, a_w1) with "
        "(b, a) = butter(4, 0.4 v / 0.6 Hz, fs = 1e4 Hz) on the history of every step t = dt .. t_end "
        "(default odd padding); sosfiltfilt gives the same lp_ss within %.1e relative" % worst_sos,
        "F_wr1: min / max over x_m in [25, 125] of the prototype's P of wheel 1 (force per rail; the wheelset carries 2P)",
        "a_w1: acceleration of wheelset 1 (positive downward, no gravity term)",
        "window: samples t = n dt, n = 1 .. nsteps, with x_m = v t inside the closed interval",
        "compare: every number of columns 4..8, each row matched on (config, case, speed_kmh)",
        "tolerance_rel: %g   (docs/vtc-model.md §11 (i): same cases in the same set-up agree within 1%%)" % TOL_PEAKS_REL,
        "check: docs/vtc-model.md §11 table reproduced within %.3f %% (gate 0.5 %%)" % (100 * worst),
    ])

    # b. histories
    by = {(r["case"], r["config"], r["speed"]): r for r in runs}
    for case, config, v in HISTORIES:
        r = by[(case, config, v)]
        name = "prototype_history_%s_%s_%d" % (case, config, v)
        with open(os.path.join(outdir, name + ".csv"), "w", newline="\n") as f:
            f.write("t_s,x_m,a_w1_m_s2,F_wr1_N,z_w1_m,z_r1_m\n")
            for row in r["hist"]:
                f.write(",".join(fmt(c) for c in row) + "\n")
        write_meta(os.path.join(outdir, name + ".meta"), [
            "# golden data for the libvtc seed-case tests: prototype time history",
            "file: %s/%s.csv" % (rel_out, name),
        ], common + [
            "case: %s = %s, %d km/h, NM = %d" % (case, comps_str(CASES[case]), v, r["nm"]),
            "rows: steps n = 0, %d, %d, ... (every %dth step, t = n dt); row n = 0 is the static start state "
            "(a_w1 from the equations of motion at t = 0)" % (HIST_EVERY, 2 * HIST_EVERY, HIST_EVERY),
            "columns: t_s time; x_m = v t; a_w1_m_s2 wheelset-1 acceleration; F_wr1_N wheel-rail force P of "
            "wheel 1 (per rail); z_w1_m wheelset-1 displacement; z_r1_m rail deflection under wheel 1 "
            "(Phiw q, without the irregularity: compression = z_w1 - z_r1 - z0(x))",
            "n_rows: %d; rows with x_m in [25, 125]: %d" % (len(r["hist"]), r["hist_nwin"]),
            "rms_a_w1_window: %s m/s^2 (RMS of a_w1 over the rows with x_m in [25, 125])" % fmt(r["hist_rms"]),
            "compare: a_w1 at the same rows (same t); RMS of (a_w1_libvtc - a_w1_golden) over the rows with "
            "x_m in [25, 125]",
            "tolerance_rms_rel: %g   (RMS difference <= 2 %% of rms_a_w1_window); the other columns are "
            "diagnostics" % TOL_HIST_RMS_REL,
        ])

    # c. static state
    cols = ["z_c_m", "beta_c_rad", "z_t1_m", "beta_t1_rad", "z_t2_m", "beta_t2_rad",
            "z_w1_m", "z_w2_m", "z_w3_m", "z_w4_m", "z_r1_m", "z_s_under_w1_m", "z_b_under_w1_m"]
    with open(os.path.join(outdir, "prototype_static.csv"), "w", newline="\n") as f:
        f.write(",".join(["config"] + cols) + "\n")
        for s in srows:
            f.write(",".join([s["config"]] + [fmt(x) for x in s["vals"]]) + "\n")
    s0 = srows[0]
    write_meta(os.path.join(outdir, "prototype_static.meta"), [
        "# golden data for the libvtc static-state tests: prototype static equilibrium at t = 0 (docs/vtc-model.md §6)",
        "file: %s/prototype_static.csv" % rel_out,
    ], common + [
        "call: FastModel(default_params(), L=180, NM).static_state() for NM = 300 (nm300) and 30 (nm30); "
        "smooth track, wheels at 35.5, 33.0, 17.5, 15.0 m",
        "columns: vehicle DOFs z_c beta_c z_t1 beta_t1 z_t2 beta_t2 z_w1..z_w4 (beta nose-up positive); "
        "z_r1_m = rail deflection under wheel 1 (Phiw q); z_s/z_b_under_w1 = sleeper and ballast displacement "
        "of support index %d (0-based) at %.1f m, the one nearest to wheel 1 (x_m = %.1f m)"
        % (s0["isup"], s0["xsup"], s0["xsup"] - s0["xw1"]),
        "derived: P0 = %s N, delta0 = %s m, G = %s, Mb = %s kg" % (fmt(s0["P0"]), fmt(s0["delta0"]),
                                                                   fmt(s0["G"]), fmt(s0["Mb"])),
        "checks: max |A0| at t = 0 = %s / %s (nm300 / nm30); sum of P_j = %s N (4 P0)"
        % (fmt(srows[0]["amax"]), fmt(srows[1]["amax"]), fmt(s0["psum"])),
        "compare: every column, row matched on config",
        "tolerance: |libvtc - golden| <= %g |golden| + %g (m or rad); a linear solve of the same "
        "equations" % (TOL_STATIC_REL, TOL_STATIC_ABS),
    ])
    print("wrote %s (%.1f s in all)" % (rel_out, time.time() - t_start))
    return 0


if __name__ == "__main__":
    sys.exit(main())
