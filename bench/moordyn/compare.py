#!/usr/bin/env python3
"""Sanity comparison of the side-by-side (issue 18): our timeseries.csv (channels
effective_tension_n at arc length 500 and z_m at 250) against the driver's CSV
(t_s,top_tension_n,mid_z_m). Prints max/min/mean of both codes' top tension and mid-line z,
and the RMS difference over t >= T0 (after the 10 s ramp), on the common 0.1 s instants: raw,
and of the 1 s running means (the top tension rings at a few Hz in both codes, an axial mode
sampled every 0.1 s; its phase differs, the 1 s mean compares the wave-frequency response).
Usage: compare.py OURS_timeseries.csv MOORDYN.csv [T0=10]"""
import csv
import math
import sys


def load(path, want):
    rows = list(csv.DictReader(open(path)))
    cols = list(rows[0].keys())

    def col(pred):
        names = [c for c in cols if pred(c)]
        if not names:
            sys.exit(f"{path}: no column for {want}; columns: {cols}")
        return names[0]

    t = col(lambda c: c.startswith("t"))
    ten = col(lambda c: "tension" in c)
    z = col(lambda c: c.startswith("z") or "_z" in c)
    return {round(float(r[t]), 6): (float(r[ten]), float(r[z])) for r in rows}


def running_mean(v, n=10):
    return [sum(v[i:i + n]) / n for i in range(len(v) - n + 1)]


def rms_diff(a, b):
    return math.sqrt(sum((x - y) ** 2 for x, y in zip(a, b)) / len(a))


def stats(v):
    return max(v), min(v), sum(v) / len(v)


def main():
    ours, md = load(sys.argv[1], "ours"), load(sys.argv[2], "moordyn")
    t0 = float(sys.argv[3]) if len(sys.argv) > 3 else 10.0
    times = sorted(t for t in ours if t in md)
    after = [t for t in times if t >= t0 - 1e-9]
    if not after:
        sys.exit("no common instants after the ramp")
    for k, name, unit, scale in ((0, "top tension", "kN", 1e-3), (1, "mid-line z", "m", 1.0)):
        a = [ours[t][k] for t in after]
        b = [md[t][k] for t in after]
        rms = rms_diff(a, b)
        rms1 = rms_diff(running_mean(a), running_mean(b))
        sa, sb = stats(a), stats(b)
        rng = sa[0] - sa[1]
        print(f"  {name:12s} ours max/min/mean {sa[0]*scale:10.3f} {sa[1]*scale:10.3f} "
              f"{sa[2]*scale:10.3f} {unit} | MoorDyn {sb[0]*scale:10.3f} {sb[1]*scale:10.3f} "
              f"{sb[2]*scale:10.3f} {unit} | RMS diff (t>={t0:g}) {rms*scale:.3f} {unit} "
              f"= {100*rms/abs(sa[2]):.2f} % of our mean, {100*rms/rng:.1f} % of our range; "
              f"1 s means {rms1*scale:.3f} {unit} = {100*rms1/rng:.1f} % of our range")


if __name__ == "__main__":
    main()
