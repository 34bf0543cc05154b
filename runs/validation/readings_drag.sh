#!/usr/bin/env bash
# runs/validation/readings_drag.sh: the drag runs of docs/validation/READINGS.md item 2,
# one sweep after the other in the order of their weight for the report (each resumable:
# snakemake keeps the finished runs and resumes a run's work file), then the tables.
#
#   nice runs/validation/readings_drag.sh [CORES [SWEEP...]]
#     defaults: 2 cores, every readings sweep below; GRANUDRAG: the binary (default
#     build/release/granudrag; a copy keeps a long study on one build while you rebuild)
set -euo pipefail
root=$(cd "$(dirname "$0")/../.." && pwd)
cd "$root"
cores=${1:-2}
shift || true
gd=$(realpath "${GRANUDRAG:-build/release/granudrag}")
sweeps=("$@")
[ ${#sweeps[@]} -gt 0 ] || sweeps=(readings_plateau readings_plateau_compress readings_yield_bumpy
  readings_collision_bumpy readings_equal_distance readings_zeta_bumpy readings_linear_bumpy
  readings_collision_compress readings_zeta_compress readings_linear_compress readings_yield_compress)
for s in "${sweeps[@]}"; do
  echo "== $s ($(date -u +%H:%M))"
  snakemake -s runs/Snakefile --cores "$cores" --config sweep="$s" granudrag="$gd" --keep-going
done
runs/validation/collect.sh "$gd"
python/run validation.tables docs/validation --fill docs/validation/READINGS.md
