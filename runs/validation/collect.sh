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
  tmp=$(mktemp -d)
  trap 'rm -rf "$tmp"' EXIT
  "$gd" drag-table "$base"/validation_fig2/runs/*.h5 -o "$docs/drag_fig2.csv" --h5 "$tmp/t.h5" --force \
    > "$docs/drag_fig2.txt"
  "$py" "$root/runs/plots/drag_law.py" "$docs/drag_fig2.csv" "$tmp/t.h5" -o "$docs/drag_fig2.png" \
    --title "Drag below jamming (packing's frame)"
fi
runs=$(ls "$base"/validation_protocol/runs/*.h5 "$base"/validation_fig2/runs/*.h5 2> /dev/null || true)
if [ -n "$runs" ]; then
  # shellcheck disable=SC2086
  "$py" "$here/transients.py" "$gd" $runs --csv "$docs/transients.csv"
fi
echo "collected into $docs"
