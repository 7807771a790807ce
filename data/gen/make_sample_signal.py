#!/usr/bin/env python3
"""Write the sample signals in data/signals/ (plain Python 3, no numpy).

    python3 data/gen/make_sample_signal.py [OUTDIR]      (default: data/signals)

axlebox_x_m.csv   x_m,a_w1_m_s2 -- an axle-box-acceleration-like record over
                  100 m of track, dx = 0.05 m (2000 samples), noise-free like
                  a simulated response (the seed study's setting):
                  * the response to a 10 m wavelength harmonic irregularity
                    (2.0 m/s2, with a 15 % second harmonic: not a pure sine),
                  * a short-wavelength component (0.6 m, 1.2 m/s2) present only
                    on three stretches, 20-28 m, 55-60 m and 80-86 m (Hann
                    tapered): the intermittent part that mixes modes in EMD.
axlebox_noisy_x_m.csv  the same plus deterministic pseudo-noise, uniform,
                  +-0.02 m/s2, like a measured record.  Its noise has extrema
                  only near the crests of the 10 m wave, which defeats the
                  generalized-IMF segmentation (docs/libemd.md section 7).
wheelset_t_s.csv  t_s,a_w1_m_s2,F_wr1_N -- one second at 1 kHz (1000 samples)
                  of a wheelset passing the same 10 m harmonic at 300 km/h
                  (8.33 Hz): acceleration with a 60 Hz burst at 0.30-0.45 s,
                  and the wheel-rail force (70 kN static load, 4 kN harmonic
                  part, a decaying 90 Hz impact response from 0.60 s).

The noise comes from a 32-bit xorshift generator with a fixed seed, so the
files are the same on every machine; values are rounded to 6 decimals.  These
are sample inputs for iemd(1) examples and CLI tests, not golden data.
"""
import math
import os
import sys


class XorShift32:
    """Marsaglia's xorshift32: reproducible in any language."""

    def __init__(self, seed):
        self.s = seed & 0xFFFFFFFF

    def uniform(self):
        s = self.s
        s ^= (s << 13) & 0xFFFFFFFF
        s ^= s >> 17
        s ^= (s << 5) & 0xFFFFFFFF
        self.s = s
        return s / 4294967296.0 - 0.5          # in [-0.5, 0.5)


def hann_window(x, a, b):
    """1 inside [a, b] with raised-cosine flanks of 1 m, 0 outside."""
    if x <= a or x >= b:
        return 0.0
    ramp = 1.0
    w = 1.0
    if x < a + ramp:
        w = 0.5 * (1.0 - math.cos(math.pi * (x - a) / ramp))
    elif x > b - ramp:
        w = 0.5 * (1.0 - math.cos(math.pi * (b - x) / ramp))
    return w


def axlebox(path, noise):
    rng = XorShift32(20240601)
    dx, n = 0.05, 2000
    stretches = ((20.0, 28.0), (55.0, 60.0), (80.0, 86.0))
    with open(path, "w", newline="\n") as f:
        f.write("x_m,a_w1_m_s2\n")
        for i in range(n):
            x = i * dx
            a = 2.0 * math.sin(2.0 * math.pi * x / 10.0)
            a += 0.3 * math.sin(2.0 * math.pi * x / 5.0 + 0.4)
            w = sum(hann_window(x, lo, hi) for lo, hi in stretches)
            a += 1.2 * w * math.sin(2.0 * math.pi * x / 0.6)
            a += 2.0 * noise * rng.uniform()
            f.write("%.2f,%.6f\n" % (x, a))


def wheelset(path):
    rng = XorShift32(19961231)
    dt, n = 0.001, 1000
    f0 = (300.0 / 3.6) / 10.0                    # 8.33 Hz
    with open(path, "w", newline="\n") as f:
        f.write("t_s,a_w1_m_s2,F_wr1_N\n")
        for i in range(n):
            t = i * dt
            a = 2.0 * math.sin(2.0 * math.pi * f0 * t)
            a += 1.0 * hann_window(t * 10.0, 3.0, 4.5) * math.sin(2.0 * math.pi * 60.0 * t)
            a += 0.04 * rng.uniform()
            F = 70000.0 + 4000.0 * math.sin(2.0 * math.pi * f0 * t - 0.3)
            if t >= 0.6:
                tau = t - 0.6
                F += 6000.0 * math.exp(-tau / 0.02) * math.sin(2.0 * math.pi * 90.0 * tau)
            F += 50.0 * rng.uniform()
            f.write("%.3f,%.6f,%.6f\n" % (t, a, F))


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else os.path.join("data", "signals")
    os.makedirs(out, exist_ok=True)
    axlebox(os.path.join(out, "axlebox_x_m.csv"), 0.0)
    axlebox(os.path.join(out, "axlebox_noisy_x_m.csv"), 0.02)
    wheelset(os.path.join(out, "wheelset_t_s.csv"))


if __name__ == "__main__":
    main()
