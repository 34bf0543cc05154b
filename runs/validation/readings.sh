#!/usr/bin/env bash
# runs/validation/readings.sh GRANUDRAG [OUTDIR]: item 1 of docs/validation/READINGS.md, the
# jamming point of every reading of the paper's protocol: packings of the D = 5 system at
# phi around each reading's jamming point, three seeds, with z, energy, the radial profile
# and the bond order (granudrag_tools.validation.jamming). OUTDIR (default docs/validation) gets
# readings_jamming.csv, readings_profiles.csv and readings_jamming.png. Resumable: a
# packing already in the CSV is not made again, so the script can be stopped and started.
set -euo pipefail
gd=$(realpath "$1")
here=$(dirname "$(realpath "$0")")
root=$(realpath "$here/../..")
out=$(realpath "${2:-$root/docs/validation}")
scan() {
  local name=$1 phis=$2
  shift 2
  "$root/python/run" validation.jamming "$gd" --reading "$name" "$@" --phi "$phis" --seeds 1,2,3 \
    --csv "$out/readings_jamming.csv" --profiles "$out/readings_profiles.csv"
}
scan default 0.600,0.605,0.610,0.615,0.620,0.625,0.630,0.635,0.640,0.645
# Above 0.625 every packing is jammed by then (as the quench's): the compressions stop there.
scan compress 0.610,0.615,0.620,0.625 --set packing.protocol=compress
# The bumpy wall's packings at 0.635 are known to be jammed (docs/yield: z 5.6-5.8).
scan bumpy 0.615,0.620,0.625,0.630,0.635,0.640,0.645 --set system.wall=bumpy
# The centre reading's wall surface is half a grain further out: its phi over the cylinder
# it fills is 0.879x nominal (R 7.5), so it jams at a higher nominal phi.
scan centre 0.645,0.66,0.68,0.70,0.705,0.71 --set system.wall_contact=centre
"$root/python/run" validation.jamming "$gd" --phi "" --csv "$out/readings_jamming.csv" --png "$out/readings_jamming.png" \
  --profiles "$out/readings_profiles.csv" --profile-png "$out/readings_profiles.png"
