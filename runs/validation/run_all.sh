#!/usr/bin/env bash
# runs/validation/run_all.sh: the whole validation study of docs/validation/VALIDATION.md,
# from nothing to its tables and figures, resumable (snakemake keeps finished runs and
# resumes interrupted ones from their checkpoints; run it again after a stop).
#
#   runs/validation/run_all.sh [full|quick] [CORES]       (default: full, all cores)
#
# full: every validation sweep (runs/sweeps/validation_*.yaml), the LAMMPS comparison and
# the jamming scan; quick: each sweep's `quick:` subset and a shorter LAMMPS comparison, for
# a new user (under 30 minutes on 2 cores). Outputs: runs/out/SCALE/validation_*/ (run
# files, not committed) and docs/validation/ (tables and figures; quick writes them to
# runs/out/quick/docs instead, so the committed study is not overwritten).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
scale=${1:-full}
cores=${2:-$(nproc)}
gd=$root/build/release/granudrag
[ -x "$gd" ] || { echo "build granudrag first: cmake --preset release && cmake --build --preset release"; exit 2; }
sweeps=validation_dt,validation_protocol,validation_fig2,validation_fig3,validation_fig7,validation_plateau,validation_yield
[ "$scale" = quick ] && sweeps=validation_protocol,validation_fig2
nice snakemake -s "$root/runs/Snakefile" --cores "$cores" --keep-going \
  --config sweep=$sweeps scale=$scale granudrag="$gd"
docs=$root/docs/validation
if [ "$scale" = quick ]; then
  docs=$root/runs/out/quick/docs
  mkdir -p "$docs"
  "$root/python/run" validation.lammps_drag "$gd" --forces 2.0 --duration 30 --from 10 --csv "$docs/lammps_drag.csv"
else
  "$root/python/run" validation.lammps_drag "$gd" --forces 0.5,2.0 --duration 80 --from 25 \
    --csv "$docs/lammps_drag.csv"
  "$root/python/run" validation.jamming "$gd" --phi 0.60,0.62,0.63,0.635,0.64,0.645 --max-iterations 100000 \
    --csv "$docs/jamming.csv" --png "$docs/jamming.png"
fi
DOCS="$docs" "$here/collect.sh" "$gd" "$root/runs/out" "$scale"
