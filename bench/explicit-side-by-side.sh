#!/usr/bin/env bash
# Issue 18's side-by-side against the explicit lumped-mass code MoorDyn (v2.7.1): the 500 m
# touchdown riser at 100, 200, 400 and 1 000 elements, ours (bench/touchdown_500m.py, 60 s at
# dt 0.1 s) then MoorDyn (bench/moordyn/write_deck.py + driver.c, 60 s at its dtM), one after
# the other on one core (taskset -c 0). Prints per mesh: whole-process wall and CPU (user+sys)
# seconds of both (statics / MoorDyn's initial condition included), our ms per step and Newton
# iterations per step, MoorDyn's dtM and steps, the CPU ratio MoorDyn/ours; then the sanity
# comparison of the top tension and mid-line z (bench/moordyn/compare.py).
#
# MoorDyn itself is NOT built here: build it per its own instructions (CMake, Release) and
# point MOORDYN_PREFIX at its install prefix (include/moordyn/MoorDyn2.h, lib/libmoordyn.so),
# or MOORDYN_INCLUDE / MOORDYN_LIB at the two directories. Only our driver is compiled.
# DTM_FACTOR (default 1.0): MoorDyn's dtM = DTM_FACTOR * l / sqrt(EA/m), l = 500 m / N
# (the largest stable factor found by trying, BENCHMARKS.md). MD_DECK_ARGS: more options for
# write_deck.py (e.g. "--threshic 0.01"). REPEATS (default 3): each mesh is run that many
# times, ours and MoorDyn alternating; the table shows the run with the least CPU of each
# code and the ratio of those minima (on a shared machine other work only ever adds time, so
# the minimum is the least disturbed estimate), and `pair_ratios` the ratio of every
# back-to-back pair. Usage:
#   MOORDYN_PREFIX=/opt/moordyn bash bench/explicit-side-by-side.sh [ELEMENTS...]
set -euo pipefail
cd "$(dirname "$0")/.."
meshes=("$@"); [ ${#meshes[@]} -gt 0 ] || meshes=(100 200 400 1000)
inc="${MOORDYN_INCLUDE:-${MOORDYN_PREFIX:+$MOORDYN_PREFIX/include/moordyn}}"
lib="${MOORDYN_LIB:-${MOORDYN_PREFIX:+$MOORDYN_PREFIX/lib}}"
if [ -z "$inc" ] || [ -z "$lib" ] || [ ! -f "$inc/MoorDyn2.h" ] || [ ! -e "$lib/libmoordyn.so" ]; then
  echo "error: set MOORDYN_PREFIX (or MOORDYN_INCLUDE and MOORDYN_LIB) to a MoorDyn v2.7.1 build:" >&2
  echo "  need \$MOORDYN_INCLUDE/MoorDyn2.h and \$MOORDYN_LIB/libmoordyn.so (got '$inc', '$lib')" >&2
  exit 2
fi
cargo build --release --bin global-solver -q
bin="${CARGO_TARGET_DIR:-target}/release/global-solver"
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
cc -O2 -std=c99 -D_POSIX_C_SOURCE=199309L bench/moordyn/driver.c -I"$inc" -L"$lib" -lmoordyn \
  -Wl,-rpath,"$lib" -lm -o "$work/moordyn-driver"
timed() { /usr/bin/time -f "%e %U %S" -o "$1" taskset -c 0 "${@:2}"; }   # wall user sys
cpu() { awk '{printf "%.2f", $2 + $3}' "$1"; }
wall() { awk '{printf "%.2f", $1}' "$1"; }
rows=()
for n in "${meshes[@]}"; do
  python3 bench/touchdown_500m.py "$n" "$work/m$n.json" --dt 0.1 --duration 60
  python3 bench/moordyn/write_deck.py "$n" "$work/d$n.txt" --dtm-factor "${DTM_FACTOR:-1.0}" ${MD_DECK_ARGS:-} >/dev/null
  pairs=()
  for k in $(seq "${REPEATS:-3}"); do
    rm -rf "$work/r$n.$k"
    timed "$work/to$n.$k" "$bin" run "$work/m$n.json" --out "$work/r$n.$k" --quiet --plots none >/dev/null
    timed "$work/tm$n.$k" "$work/moordyn-driver" "$work/d$n.txt" "$work/md$n.csv" 60 > "$work/mdlog$n.$k" 2>&1 \
      || echo "MoorDyn failed at $n elements: $(tail -n 3 "$work/mdlog$n.$k")" >&2
    pairs+=("$(awk -v a="$(cpu "$work/tm$n.$k")" -v b="$(cpu "$work/to$n.$k")" 'BEGIN{printf "%.2f", a/b}')")
    # The least-CPU run of each code so far is the one reported.
    if [ "$k" = 1 ] || awk -v a="$(cpu "$work/to$n.$k")" -v b="$(cpu "$work/to$n")" 'BEGIN{exit !(a < b)}'; then
      cp "$work/to$n.$k" "$work/to$n"; rm -rf "$work/r$n"; cp -r "$work/r$n.$k" "$work/r$n"
    fi
    if [ "$k" = 1 ] || awk -v a="$(cpu "$work/tm$n.$k")" -v b="$(cpu "$work/tm$n")" 'BEGIN{exit !(a < b)}'; then
      cp "$work/tm$n.$k" "$work/tm$n"; cp "$work/mdlog$n.$k" "$work/mdlog$n"
    fi
  done
  ours=$(python3 -c 'import json,sys; d=json.load(open(sys.argv[1]))["dynamics"]; s=d["steps"]
print("%.3f %.2f %d" % (1e3 * d["wall_time_s"] / s, d["newton_iterations"] / s, s))' "$work/r$n/summary.json")
  tail -n 1 "$work/mdlog$n" > "$work/mdout$n"   # the driver's summary line (MoorDyn logs above it)
  grep -h "error after" "$work/mdlog$n" | sed "s/^/  MoorDyn IC, $n elements: /" || true
  read -r ms it steps <<<"$ours"
  dtm=$(sed 's/.*dtM=\([^ ]*\).*/\1/' "$work/mdout$n"); msteps=$(sed 's/.*steps=\([^ ]*\).*/\1/' "$work/mdout$n")
  mstat=$(sed 's/.*status=\([^ ]*\).*/\1/' "$work/mdout$n")
  minit=$(sed 's/.*init_s=\([^ ]*\).*/\1/' "$work/mdout$n"); mdyn=$(sed 's/.*dyn_s=\([^ ]*\).*/\1/' "$work/mdout$n")
  ratio=$(awk -v a="$(cpu "$work/tm$n")" -v b="$(cpu "$work/to$n")" 'BEGIN{printf "%.2f", a/b}')
  rows+=("$(printf '%-6s %-9s %-9s %-9s %-7s %-10s %-9s %-15s %-12s %-8s %-6s %-17s %s' "$n" "$(wall "$work/to$n")" \
    "$(cpu "$work/to$n")" "$ms" "$it" "$(wall "$work/tm$n")" "$(cpu "$work/tm$n")" "$minit/$mdyn" "$dtm" "$msteps" "$mstat" "$ratio" "$(IFS=/; echo "${pairs[*]}")")")
  echo "== $n elements: sanity (ours vs MoorDyn)"
  python3 bench/moordyn/compare.py "$work/r$n/timeseries.csv" "$work/md$n.csv" 10
done
printf '%-6s %-9s %-9s %-9s %-7s %-10s %-9s %-15s %-12s %-8s %-6s %-17s %s\n' elements ours_wall ours_cpu \
  ms/step it/step md_wall md_cpu md_init/dyn_s dtM_s md_steps md_ok cpu_ratio_md/ours pair_ratios
printf '%s\n' "${rows[@]}"
