#!/usr/bin/env python3
"""Work-precision diagram of libvtc's integrators as a plain SVG.

    wp_svg.py WP.CSV OUT.SVG [REF_DT]

WP.CSV is what bench/run_wp.sh collects from bench_wp (one row per
setting).  Two log-log panels side by side: error of the whole a_w1
history (RMS, relative) and of the peak |a_w1| against CPU seconds, one
polyline per method, each point labelled with its dt or rtol.  No
dependencies beyond the standard library.
"""
import csv
import math
import sys
from xml.sax.saxutils import escape

METHODS = [  # key, legend, colour, marker
    ("zhai", "Zhai (dt)", "#1f77b4", "circle"),
    ("cvode", "CVODE BDF + KLU (rtol)", "#d62728", "square"),
    ("arkode", "ARKODE ERK (rtol)", "#2ca02c", "triangle"),
    ("arkode-dirk", "ARKODE DIRK + KLU (rtol)", "#9467bd", "diamond"),
]
W, H = 950, 520
PW, PH = 360, 340          # plot area of one panel
ML, MT = 80, 70            # left and top margin of the first panel
GAP = 110                  # between the panels


def decades(lo, hi, room=0.15):
    """Whole decades around [lo, hi], with room for the markers and labels."""
    a, b = math.floor(math.log10(lo) - 0.1), math.ceil(math.log10(hi) + room)
    if a == b:
        b = a + 1
    return a, b


def fmt_dec(k):
    return "1" if k == 0 else ("10" if k == 1 else "1e%d" % k)


def marker(kind, x, y, colour):
    r = 4.5
    if kind == "circle":
        return '<circle cx="%.1f" cy="%.1f" r="%.1f" fill="%s"/>' % (x, y, r, colour)
    if kind == "square":
        return '<rect x="%.1f" y="%.1f" width="%.1f" height="%.1f" fill="%s"/>' % (x - r, y - r, 2 * r, 2 * r, colour)
    if kind == "triangle":
        pts = [(x, y - r * 1.2), (x - r * 1.1, y + r * 0.8), (x + r * 1.1, y + r * 0.8)]
    else:
        pts = [(x, y - r * 1.3), (x + r, y), (x, y + r * 1.3), (x - r, y)]
    return '<polygon points="%s" fill="%s"/>' % (" ".join("%.1f,%.1f" % p for p in pts), colour)


def panel(out, x0, y0, title, rows, key, xr, yr, targets=()):
    (xa, xb), (ya, yb) = xr, yr

    def X(v):
        return x0 + (math.log10(v) - xa) / (xb - xa) * PW

    def Y(v):
        return y0 + PH - (math.log10(v) - ya) / (yb - ya) * PH

    out.append('<g>')
    out.append('<rect x="%d" y="%d" width="%d" height="%d" fill="none" stroke="#000"/>' % (x0, y0, PW, PH))
    out.append('<text x="%d" y="%d" text-anchor="middle" font-size="14" font-weight="bold">%s</text>'
               % (x0 + PW / 2, y0 - 12, escape(title)))
    for k in range(xa, xb + 1):
        x = X(10.0 ** k)
        out.append('<line x1="%.1f" y1="%d" x2="%.1f" y2="%d" stroke="#ddd"/>' % (x, y0, x, y0 + PH))
        out.append('<line x1="%.1f" y1="%d" x2="%.1f" y2="%d" stroke="#000"/>' % (x, y0 + PH, x, y0 + PH + 6))
        out.append('<text x="%.1f" y="%d" text-anchor="middle" font-size="12">%s</text>' % (x, y0 + PH + 20, fmt_dec(k)))
        for m in range(2, 10):
            if k < xb:
                xm = X(m * 10.0 ** k)
                out.append('<line x1="%.1f" y1="%d" x2="%.1f" y2="%d" stroke="#000"/>' % (xm, y0 + PH, xm, y0 + PH + 3))
    for k in range(ya, yb + 1):
        y = Y(10.0 ** k)
        out.append('<line x1="%d" y1="%.1f" x2="%d" y2="%.1f" stroke="#ddd"/>' % (x0, y, x0 + PW, y))
        out.append('<line x1="%d" y1="%.1f" x2="%d" y2="%.1f" stroke="#000"/>' % (x0 - 6, y, x0, y))
        out.append('<text x="%d" y="%.1f" text-anchor="end" font-size="12">%s</text>' % (x0 - 9, y + 4, fmt_dec(k)))
    out.append('<text x="%d" y="%d" text-anchor="middle" font-size="13">CPU time (s)</text>' % (x0 + PW / 2, y0 + PH + 42))
    out.append('<text transform="translate(%d,%d) rotate(-90)" text-anchor="middle" font-size="13">relative error</text>'
               % (x0 - 55, y0 + PH / 2))
    for t in targets:
        if ya <= math.log10(t) <= yb:
            out.append('<line x1="%d" y1="%.1f" x2="%d" y2="%.1f" stroke="#888" stroke-dasharray="5,4"/>' % (x0, Y(t), x0 + PW, Y(t)))
            out.append('<text x="%d" y="%.1f" font-size="10" fill="#666">target %g</text>' % (x0 + 4, Y(t) + 12, t))
    out.append('<clipPath id="clip%d"><rect x="%d" y="%d" width="%d" height="%d"/></clipPath>' % (x0, x0, y0, PW, PH))
    out.append('<g clip-path="url(#clip%d)">' % x0)
    for mkey, _, colour, kind in METHODS:
        pts = [(float(r["cpu_s"]), float(r[key]), r["setting"]) for r in rows if r["method"] == mkey and float(r[key]) > 0]
        if not pts:
            continue
        out.append('<polyline fill="none" stroke="%s" stroke-width="1.8" points="%s"/>'
                   % (colour, " ".join("%.1f,%.1f" % (X(c), Y(e)) for c, e, _ in pts)))
        for c, e, s in pts:
            out.append(marker(kind, X(c), Y(e), colour))
            out.append('<text x="%.1f" y="%.1f" font-size="9" fill="%s">%s</text>' % (X(c) + 6, Y(e) - 5, colour, escape(s)))
    out.append('</g></g>')


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__.strip())
    rows = [r for r in csv.DictReader(open(sys.argv[1])) if r.get("rms_err") not in (None, "")]
    refdt = sys.argv[3] if len(sys.argv) > 3 else "?"
    cpus = [float(r["cpu_s"]) for r in rows]
    errs = [float(r[k]) for r in rows for k in ("rms_err", "peak_err") if float(r[k]) > 0]
    xr = decades(min(cpus), max(cpus), 0.35)  # the labels stand right of the points
    yr = decades(min(errs), max(errs))
    out = ['<?xml version="1.0" encoding="UTF-8"?>',
           '<svg xmlns="http://www.w3.org/2000/svg" width="%d" height="%d" viewBox="0 0 %d %d" font-family="sans-serif">'
           % (W, H, W, H),
           '<title>Work-precision of libvtc integrators</title>',
           '<rect width="100%" height="100%" fill="#fff"/>',
           '<text x="%d" y="24" text-anchor="middle" font-size="15">libvtc work-precision: seed single harmonic, 350 km/h, '
           'element rail, output every 1e-4 s; reference Zhai dt = %s s</text>' % (W / 2, escape(refdt))]
    panel(out, ML, MT, "a_w1 history, RMS error", rows, "rms_err", xr, yr, (1e-3, 1e-6))
    panel(out, ML + PW + GAP, MT, "peak |a_w1|, error", rows, "peak_err", xr, yr)
    ly = MT + PH + 75
    out.append('<g font-size="12">')
    for i, (mkey, legend, colour, kind) in enumerate(METHODS):
        lx = ML + 215 * i
        out.append('<line x1="%d" y1="%d" x2="%d" y2="%d" stroke="%s" stroke-width="1.8"/>' % (lx, ly, lx + 26, ly, colour))
        out.append(marker(kind, lx + 13, ly, colour))
        out.append('<text x="%d" y="%d">%s</text>' % (lx + 32, ly + 4, escape(legend)))
    out.append('</g>')
    out.append('</svg>')
    open(sys.argv[2], "w").write("\n".join(out) + "\n")


if __name__ == "__main__":
    main()
