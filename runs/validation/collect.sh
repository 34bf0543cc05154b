#!/usr/bin/env bash
# runs/validation/collect.sh: docs/validation/'s tables and figures from the finished
# validation sweeps (runs/sweeps/validation_*.yaml) under OUTDIR/SCALE.
#
#   runs/validation/collect.sh [GRANUDRAG [OUTDIR [SCALE]]]
#     defaults: build/release/granudrag, runs/out, full
#
# The LAMMPS comparison and the jamming scan run their codes themselves
# (runs/validation/lammps_drag.py, jamming.py); run_all.sh calls all of it.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
gd=$(realpath "${1:-$root/build/release/granudrag}")
out=$(realpath "${2:-$root/runs/out}")
scale=${3:-full}
docs=${DOCS:-$root/docs/validation}
py=/usr/bin/python3
mkdir -p "$docs"
base=$out/$scale
if [ -d "$base/validation_dt/runs" ]; then
  "$py" "$here/dt_check.py" "$gd" "$base/validation_dt/runs" --csv "$docs/dt_check.csv" --png "$docs/dt_check.png"
fi
if [ -d "$base/validation_protocol/runs" ]; then
  "$py" "$here/protocol.py" "$gd" "$base/validation_protocol/runs" --csv "$docs/protocol.csv"
fi
if [ -d "$base/validation_fig2/runs" ] && ls "$base"/validation_fig2/runs/*.h5 > /dev/null 2>&1; then
  # drag_fig2.* from the quick scale, drag_fig2_full.* from the full one (D 1, 3, 5 at
  # phi 0.60: the collapse by (D + 1)^2).
  name=drag_fig2$([ "$scale" = quick ] || echo "_$scale")
  tmp=$(mktemp -d)
  trap 'rm -rf "$tmp"' EXIT
  # Normalised drag 0.5 is left out: at D 3 and 5 it pushes grains through the wall, at
  # D 1 (F_ex 0.6) the intruder runs at V ~ 4, beyond what k = 1 contacts stop.
  fig2_runs=()
  for r in "$base"/validation_fig2/runs/*.h5; do
    case "$r" in *_D1_F0.6_s*.h5) ;; *) fig2_runs+=("$r") ;; esac
  done
  "$gd" drag-table "${fig2_runs[@]}" -o "$docs/$name.csv" --h5 "$tmp/t.h5" --force \
    > "$docs/$name.txt"
  "$py" "$root/runs/plots/drag_law.py" "$docs/$name.csv" "$tmp/t.h5" -o "$docs/$name.png" \
    --title "Drag below jamming (packing's frame)"
fi
if ls "$base"/validation_fig3/runs/*.h5 > /dev/null 2>&1; then
  # Claims 2a, 2c and 3 at and above jamming: D 3 and 5 at phi 0.635, D 5 at 0.640 and
  # 0.645 (the drag against phi, and at 0.645 the force that moves the intruder).
  f3tmp=$(mktemp -d)
  "$gd" drag-table "$base"/validation_fig3/runs/*.h5 -o "$docs/drag_fig3.csv" --h5 "$f3tmp/t.h5" --force \
    > "$docs/drag_fig3.txt"
  "$py" "$root/runs/plots/drag_law.py" "$docs/drag_fig3.csv" "$f3tmp/t.h5" -o "$docs/drag_fig3.png" \
    --title "Drag at and above jamming (packing's frame)"
  rm -rf "$f3tmp"
fi
if ls "$base"/validation_fig7/runs/*.h5 > /dev/null 2>&1; then
  # Claim 5 (Fig. 7): zeta 0.1, 1, 10 at phi 0.62, D 5 against each one's linear law.
  f7tmp=$(mktemp -d)
  "$gd" drag-table "$base"/validation_fig7/runs/*.h5 -o "$docs/drag_zeta.csv" --h5 "$f7tmp/t.h5" \
    --allow-mixed --force > "$docs/drag_zeta.txt"
  "$py" "$root/runs/plots/zeta.py" "$docs/drag_zeta.csv" -o "$docs/drag_zeta.png" \
    --title "phi 0.60 and 0.62, D 5: the drag at three zeta (packing's frame)"
  rm -rf "$f7tmp"
fi
if ls "$base"/validation_yield/runs/*.h5 > /dev/null 2>&1; then
  # Claim (i) at phi 0.645, D 5: the drag table (V in the packing's frame beside V_lab)
  # and the yield-force bracket of runs/plots/yield_force.py.
  ytmp=$(mktemp -d)
  "$gd" drag-table "$base"/validation_yield/runs/*.h5 -o "$docs/drag_yield.csv" --h5 "$ytmp/t.h5" --force \
    > "$docs/drag_yield.txt"
  "$py" "$root/runs/plots/yield_force.py" "$docs/drag_yield.csv" -o "$ytmp/yield.png" \
    --title "Yield force, phi 0.645, D 5"
  cp "$ytmp/yield.csv" "$docs/yield_bracket.csv"
  rm -rf "$ytmp"
fi
if ls "$base"/validation_plateau/runs/*.h5 > /dev/null 2>&1; then
  # The D = 1 plateau at phi 0.635 (Figs. 3-6): the drag with both log-law readings, and
  # per run the moments of P(dx) at lag 0.1 and the stick-slip intervals (the sweep's
  # analysis options).
  # F_ex 0.5 is left out: V ~ 4 there, beyond the speeds at which k = 1 contacts stop
  # the intruder (VALIDATION.md, the plateau section).
  ptmp=$(mktemp -d)
  plateau_runs=()
  for r in "$base"/validation_plateau/runs/*.h5; do
    case "$r" in *_F0.5_s*.h5) ;; *) plateau_runs+=("$r") ;; esac
  done
  "$gd" drag-table "${plateau_runs[@]}" -o "$docs/drag_plateau.csv" --h5 "$ptmp/t.h5" --force \
    > "$docs/drag_plateau.txt"
  "$py" "$root/runs/plots/drag_law.py" "$docs/drag_plateau.csv" "$ptmp/t.h5" -o "$docs/drag_plateau.png" \
    --log-law --title "phi 0.635, D 1: the plateau (packing's frame)"
  for r in "${plateau_runs[@]}"; do
    "$gd" analyze "$r" -o "$ptmp/$(basename "$r")" --pdf --lag 0.1 --spectrum --segment-length 100 --segments --scale median \
      --force > /dev/null 2>> "$ptmp/warnings.txt"
  done
  "$py" "$here/plateau.py" "$ptmp"/phi*.h5 --csv "$docs/plateau.csv"
  "$py" "$root/runs/plots/moments.py" "$ptmp"/phi*.h5 -o "$docs/plateau_moments.png" \
    --title "phi 0.635, D 1: moments of P(dx) at lag 0.1"
  pdfs=$(ls "$ptmp"/phi*_F0.02_s1.h5 "$ptmp"/phi*_F0.5_s1.h5 2> /dev/null || true)
  # shellcheck disable=SC2086
  [ -n "$pdfs" ] && "$py" "$root/runs/plots/displacement_pdf.py" $pdfs -o "$docs/plateau_pdf.png" \
    --title "phi 0.635, D 1: P(dx) at lag 0.1"
  ts=$(ls "$ptmp"/phi*_F0.036_s1.h5 2> /dev/null || true)
  [ -n "$ts" ] && "$py" "$root/runs/plots/time_series.py" "$ts" -o "$docs/plateau_time_series.png" \
    --title "phi 0.635, D 1, F_ex 0.036"
  rm -rf "$ptmp"
fi
runs=$(ls "$base"/validation_protocol/runs/*.h5 "$base"/validation_fig2/runs/*.h5 2> /dev/null || true)
if [ -n "$runs" ]; then
  # shellcheck disable=SC2086
  "$py" "$here/transients.py" "$gd" $runs --csv "$docs/transients.csv"
fi
echo "collected into $docs"
