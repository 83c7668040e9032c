#!/usr/bin/env bash
# Side-by-side benchmark of issue 18: the 500 m touchdown riser (bench/touchdown_500m.py) at
# 100, 200, 400 and 1 000 elements, 60 s at dt 0.1 s (override: DT=0.05 DURATION=60), one core.
# Prints, per mesh: whole-process wall time (statics included), dynamic steps, wall time per
# step, Newton iterations per step - the figures to compare with any other code run on the same
# machine on the same case. Usage: bash bench/side-by-side.sh [ELEMENTS...]
set -euo pipefail
cd "$(dirname "$0")/.."
dt="${DT:-0.1}"; duration="${DURATION:-60}"
meshes=("$@"); [ ${#meshes[@]} -gt 0 ] || meshes=(100 200 400 1000)
cargo build --release --bin global-solver -q
bin="${CARGO_TARGET_DIR:-target}/release/global-solver"
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
printf '%-9s %-8s %-12s %-8s %-14s %-12s\n' elements status process_s steps ms_per_step newton/step
for n in "${meshes[@]}"; do
  python3 bench/touchdown_500m.py "$n" "$work/m$n.json" --dt "$dt" --duration "$duration"
  t0=$(date +%s.%N)
  status=ok; taskset -c 0 "$bin" run "$work/m$n.json" --out "$work/r$n" --quiet --plots none >/dev/null 2>"$work/err$n" \
    || taskset -c 0 "$bin" run "$work/m$n.json" --out "$work/r$n" --quiet >/dev/null 2>"$work/err$n" || status=failed
  t1=$(date +%s.%N)
  python3 - "$work/r$n/summary.json" "$n" "$status" "$t0" "$t1" <<'PY'
import json, sys
path, n, status, t0, t1 = sys.argv[1:]
try:
    d = json.load(open(path)).get("dynamics") or {}
except Exception:
    d = {}
steps = d.get("steps", 0) or 0
wall = d.get("wall_time_s", 0.0) or 0.0
it = d.get("newton_iterations", 0) or 0
per = 1e3 * wall / steps if steps else float("nan")
ips = it / steps if steps else float("nan")
print(f"{n:<9} {status:<8} {float(t1)-float(t0):<12.2f} {steps:<8} {per:<14.3f} {ips:<12.2f}")
PY
done
