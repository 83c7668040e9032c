#!/usr/bin/env python3
"""csvdiff.py A.csv B.csv: per column, the largest |A-B| relative to the column's range in A;
prints the 5 worst columns and the overall worst. Exit 0 always (it reports, you judge)."""
import csv, sys
def load(p):
    with open(p) as f:
        r = csv.reader(f); h = next(r); rows = [row for row in r]
    return h, rows
ha, ra = load(sys.argv[1]); hb, rb = load(sys.argv[2])
if ha != hb or len(ra) != len(rb):
    print(f"DIFFERENT SHAPE: {len(ha)}x{len(ra)} vs {len(hb)}x{len(rb)}"); sys.exit(0)
worst = []
for j, name in enumerate(ha):
    try:
        a = [float(r[j]) for r in ra]; b = [float(r[j]) for r in rb]
    except ValueError:
        continue
    rng = (max(a) - min(a)) or max(abs(x) for x in a) or 1.0
    d = max(abs(x - y) for x, y in zip(a, b))
    worst.append((d / rng, name, d, rng))
worst.sort(reverse=True)
for w in worst[:5]:
    print(f"{w[1]}: max|diff| {w[2]:.3e}, range {w[3]:.3e}, relative {w[0]:.3e}")
print(f"WORST relative difference: {worst[0][0]:.3e} ({worst[0][1]})" if worst else "no numeric columns")
