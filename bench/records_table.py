#!/usr/bin/env python3
"""Markdown tables from bench_records CSV files (docs/records-benchmark.md).

usage: records_table.py FILE.csv [FILE.csv ...] > tables.md

Rows with the same record, method and part in several files are taken from
the first file only (a second run that adds a method repeats its EMD rows).
Per family and axis: for each method, the median and the worst over the
speeds (and, in the summary, over the harmonic parts: single h10, bi h10,
bi h5) of the best row's share and correlation, the component count and the
CPU ratio to EMD, and how many rows had the residue as the best component
and how many decompositions were truncated (emd_max_rows() IMFs with the
residue still oscillating); the impacts of R4 are summarised separately.  Python's
standard library only.
"""
import csv
import math
import statistics
import sys

FAMILIES = ["R1", "R2-20dB", "R2-10dB", "R4"]
AXES = ["time", "distance"]
METHODS = ["default", "iemd", "iemd-env", "iemd-efm", "emd", "pyemd", "eemd", "ceemdan"]
PARTS = [("single", "h10"), ("bi", "h10"), ("bi", "h5"), ("single", "impacts"), ("bi", "impacts")]


def num(s):
    try:
        return float(s)
    except ValueError:
        return math.nan


def load(paths):
    seen, rows = set(), []
    for path in paths:
        with open(path, newline="") as f:
            for r in csv.DictReader(f):
                key = (r["family"], r["axis"], r["case"], r["speed_kmh"], r["method"], r["part"])
                if key in seen:
                    continue
                seen.add(key)
                rows.append(r)
    return rows


def med(v):
    v = [x for x in v if not math.isnan(x)]
    return statistics.median(v) if v else math.nan


def lo(v):
    v = [x for x in v if not math.isnan(x)]
    return min(v) if v else math.nan


def hi(v):
    v = [x for x in v if not math.isnan(x)]
    return max(v) if v else math.nan


def f(x, digits=3):
    if math.isnan(x):
        return "–"
    return f"{x:.{digits}f}"


def speeds_of(rows):
    s = sorted({int(float(r["speed_kmh"])) for r in rows})
    return ",".join(str(x) for x in s)


def summary(rows, family, axis, out):
    sel = [r for r in rows if r["family"] == family and r["axis"] == axis]
    if not sel:
        return
    out.append(f"### {family}, {axis}\n")
    out.append(
        "| method | rows | speeds (km/h) | share med | share worst | corr med | corr worst "
        "| components med | components max | best = residue | truncated | CPU / EMD med "
        "| CPU / EMD max |"
    )
    out.append("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for what in ("harmonics", "impacts"):
        for m in METHODS:
            g = [
                r
                for r in sel
                if r["method"] == m and ((r["part"] == "impacts") == (what == "impacts"))
            ]
            if not g:
                continue
            sh = [num(r["share_best_1"]) for r in g]
            co = [num(r["corr_best_1"]) for r in g]
            nc = [num(r["components"]) for r in g]
            cr = [num(r["cpu_ratio_emd_1"]) for r in g]
            res = sum(1 for r in g if r.get("best_is_residue") == "1")
            tru = sum(1 for r in g if r.get("truncated") == "1")
            label = m if what == "harmonics" else f"{m} (impacts)"
            out.append(
                f"| {label} | {len(g)} | {speeds_of(g)} | {f(med(sh))} | {f(lo(sh))} | {f(med(co))} "
                f"| {f(lo(co))} | {f(med(nc), 0)} | {f(hi(nc), 0)} | {res} | {tru} "
                f"| {f(med(cr), 2)} | {f(hi(cr), 2)} |"
            )
    out.append("")


def detail(rows, family, axis, out):
    sel = [r for r in rows if r["family"] == family and r["axis"] == axis]
    if not sel:
        return
    out.append(f"### {family}, {axis}: per part\n")
    out.append(
        "| method | case | part | speeds | share med | share worst | corr med | corr worst "
        "| E(best) % med | part % | components med | end start med | end end med "
        "| CPU s med | CPU / EMD med |"
    )
    out.append("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for m in METHODS:
        for case, part in PARTS:
            g = [r for r in sel if r["method"] == m and r["case"] == case and r["part"] == part]
            if not g:
                continue

            def col(name):
                return [num(r[name]) for r in g]

            out.append(
                f"| {m} | {case} | {part} | {speeds_of(g)} | {f(med(col('share_best_1')))} "
                f"| {f(lo(col('share_best_1')))} | {f(med(col('corr_best_1')))} "
                f"| {f(lo(col('corr_best_1')))} | {f(med(col('energy_best_pct')), 1)} "
                f"| {f(med(col('part_pct')), 1)} | {f(med(col('components')), 0)} "
                f"| {f(med(col('end_start_ratio_1')), 2)} | {f(med(col('end_end_ratio_1')), 2)} "
                f"| {f(med(col('cpu_s')), 3)} | {f(med(col('cpu_ratio_emd_1')), 2)} |"
            )
    out.append("")


def bi_check(rows, out):
    """The bi-harmonic record: the best row's energy % against the part's own %."""
    sel = [r for r in rows if r["family"] == "R1" and r["case"] == "bi"]
    if not sel:
        return
    out.append("### R1 bi-harmonic: best row's energy % against superposition\n")
    out.append(
        "abs(E(best) % − part %) over speeds (points); the part's % is its share of the parts' "
        "energy by superposition. Two parts sharing one row count that row for both.\n"
    )
    out.append("| method | axis | part | part % med | E(best) % med | abs diff med | abs diff worst |")
    out.append("|---|---|---|---|---|---|---|")
    for m in METHODS:
        for axis in AXES:
            for part in ("h10", "h5"):
                g = [r for r in sel if r["method"] == m and r["axis"] == axis and r["part"] == part]
                if not g:
                    continue
                d = [abs(num(r["energy_best_pct"]) - num(r["part_pct"])) for r in g]
                out.append(
                    f"| {m} | {axis} | {part} | {f(med([num(r['part_pct']) for r in g]), 1)} "
                    f"| {f(med([num(r['energy_best_pct']) for r in g]), 1)} | {f(med(d), 1)} "
                    f"| {f(hi(d), 1)} |"
                )
    out.append("")


def claims(rows, out):
    """The seed's three claims (fewer components, energy concentrated, smaller
    end effect), method by method, per family and axis."""
    methods = [m for m in ("iemd", "emd", "eemd", "ceemdan") if any(r["method"] == m for r in rows)]
    if not methods:
        return
    out.append("### The seed's three claims, method by method\n")
    out.append(
        "Medians over the family's records (every speed the method ran; CEEMDAN at 300 km/h "
        "only): the component count; the best row's share of each harmonic part (single h10, "
        "bi h10, bi h5) and of the impacts; the end effect as |ratio − 1| of the "
        "`end_*_ratio_1` columns over both ends of the harmonic parts (0 = the component's "
        "ends look like the part's).\n"
    )
    out.append("| family | axis | method | components | harmonic share | impacts share | end effect |ratio − 1| |")
    out.append("|---|---|---|---|---|---|---|")
    for fam in FAMILIES:
        for axis in AXES:
            for m in methods:
                g = [r for r in rows if r["family"] == fam and r["axis"] == axis and r["method"] == m]
                if not g:
                    continue
                # one component count per record (the parts of a record share it)
                recs = {}
                for r in g:
                    recs[(r["case"], r["speed_kmh"])] = num(r["components"])
                harm = [r for r in g if r["part"] != "impacts"]
                imp = [r for r in g if r["part"] == "impacts"]
                ends = [abs(num(r[k]) - 1.0) for r in harm for k in ("end_start_ratio_1", "end_end_ratio_1")]
                out.append(
                    f"| {fam} | {axis} | {m} | {f(med(list(recs.values())), 0)} "
                    f"| {f(med([num(r['share_best_1']) for r in harm]))} "
                    f"| {f(med([num(r['share_best_1']) for r in imp])) if imp else '–'} "
                    f"| {f(med(ends), 2)} |"
                )
    out.append("")


def main(argv):
    if len(argv) < 2:
        sys.stderr.write(__doc__)
        return 64
    rows = load(argv[1:])
    out = ["## Summary\n"]
    for fam in FAMILIES:
        for axis in AXES:
            summary(rows, fam, axis, out)
    out.append("## Per part\n")
    for fam in FAMILIES:
        for axis in AXES:
            detail(rows, fam, axis, out)
    bi_check(rows, out)
    claims(rows, out)
    sys.stdout.write("\n".join(out) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
