#!/usr/bin/env bash
# bench/lammps/compare_trajectory.sh: granudrag and LAMMPS run the same model (docs/MODEL.md) from
# the same packing, and the intruder must follow the same trajectory.
#
#   compare_trajectory.sh GRANUDRAG [PACK.h5]
#
# Without PACK.h5 it makes a small packing (R = 4, Lx = 12, D = 2, phi = 0.6, seed 1).
# It exports the packing as a LAMMPS data file (granudrag export-lammps), runs
# bench/lammps/in.drag for 2000 steps of dt = 0.001 (2 time units) with the intruder pulled
# by F = 0.5, runs `granudrag run` on the same packing with the same parameters, and
# compares the intruder's unwrapped position and velocity at every 10th step. It prints the
# largest differences and exits 1 if one exceeds the tolerance (see TOL below), 77 (skip)
# when `lmp` is not on PATH or /usr/bin/python3 lacks h5py or numpy.
set -euo pipefail

if [[ $# -lt 1 || $# -gt 2 ]]; then
  echo "usage: $0 GRANUDRAG [PACK.h5]" >&2
  exit 2
fi
if ! command -v lmp >/dev/null 2>&1; then
  echo "SKIP: lmp (LAMMPS) is not on PATH; the LAMMPS comparison needs it"
  exit 77
fi
granudrag=$(realpath "$1")
pack_in=${2:+$(realpath "$2")}
here=$(cd "$(dirname "$0")" && pwd)
python=/usr/bin/python3

if ! "$python" -c 'import h5py, numpy' >/dev/null 2>&1; then
  echo "SKIP: $python cannot import h5py and numpy"
  exit 77
fi

work=$(mktemp -d "${TMPDIR:-/tmp}/granudrag_lammps.XXXXXX")
trap 'rm -rf "$work"' EXIT
cd "$work"

force=0.5
steps=2000
every=10
k=1.0
zeta=0.1

if [[ -n "$pack_in" ]]; then
  # The config must describe the packing's system (granudrag checks R, Lx, D and N).
  read -r radius length diameter phi < <("$python" - "$pack_in" <<'EOF'
import sys, h5py
a = h5py.File(sys.argv[1], "r")["packing"].attrs
print(*(repr(float(a[key])) for key in ("radius", "length", "intruder_diameter", "phi")))
EOF
  )
  pack=$pack_in
else
  radius=4 length=12 diameter=2 phi=0.6
  pack=$work/pack.h5
fi

cat > config.toml <<EOF
# Written by bench/lammps/compare_trajectory.sh
[system]
phi = $phi
intruder_diameter = $diameter
radius = $radius
length = $length

[contact]
k = $k
zeta = $zeta

[drive]
force = $force

[run]
dt = 0.001
steps = $steps
seed = 1

[output]
sample_every = $every
EOF

if [[ -z "$pack_in" ]]; then
  "$granudrag" pack config.toml -o "$pack" > pack.log 2>&1 || { cat pack.log; echo "FAIL: granudrag pack"; exit 1; }
fi
"$granudrag" export-lammps "$pack" -o pack.data > export.log 2>&1 || { cat export.log; echo "FAIL: granudrag export-lammps"; exit 1; }

if ! lmp -in "$here/in.drag" -var data pack.data -var force "$force" -var steps "$steps" -var every "$every" \
    -var k "$k" -var zeta "$zeta" -var dump lammps.dump -log lammps.log -screen none -nocite; then
  tail -n 30 lammps.log
  echo "FAIL: LAMMPS did not run bench/lammps/in.drag"
  exit 1
fi

"$granudrag" run config.toml -o run.h5 --set packing.from="$pack" --set run.steps=$steps \
  --set output.sample_every=$every --force > run.log 2>&1 || { cat run.log; echo "FAIL: granudrag run"; exit 1; }

"$python" - lammps.dump run.h5 "$steps" <<'EOF'
import sys
import h5py
import numpy as np

# TOL: both codes integrate with velocity Verlet, the dashpot seeing the half-step
# velocities, from the same doubles (the data file round-trips exactly, and in.drag sets the
# masses to exactly 1 and D^3), so they differ only by the order in which floating-point
# forces are summed. Measured (R 4, Lx 12, D 2, phi 0.6, F 0.5, seed 1; granudrag 2
# threads, LAMMPS 1 process, neighbor multi or bin, skin 0.1 or 0.4): the largest
# |x_granudrag - x_lammps| over the 2 time units is 0 (below one ulp of x ~ 6, 9e-16) and
# |v diff| is 2.8e-17; over 20 time units they grow to only 5e-15 and 2e-15. A real
# difference in the model is far larger after 2 time units: zeta 0.1 -> 0.1001 gives
# |dx| = 2e-6, k 1 -> 1.0001 gives 1.3e-6, and no wall at all 1.4e-6 (the disturbance from
# the wall has to travel in to the intruder). TOL = 1e-10 is 10^6 above the rounding noise
# (room for other thread counts, compilers, FMA contraction and packings that amplify
# rounding faster) and 10^4 below the smallest of those model changes.
TOL = 1e-10

dump, run, steps = sys.argv[1], sys.argv[2], int(sys.argv[3])

def read_dump(path):
    """Step -> {column: value} for the one atom (the intruder) of a LAMMPS custom dump."""
    out = {}
    with open(path) as f:
        lines = f.read().splitlines()
    i = 0
    while i < len(lines):
        if lines[i].startswith("ITEM: TIMESTEP"):
            step = int(lines[i + 1])
            i += 2
        elif lines[i].startswith("ITEM: ATOMS"):
            cols = lines[i].split()[2:]
            vals = lines[i + 1].split()
            if len(vals) != len(cols):
                sys.exit(f"FAIL: {path}: a dump line with {len(vals)} values for {len(cols)} columns")
            out[step] = dict(zip(cols, map(float, vals)))
            i += 2
        else:
            i += 1
    return out

lam = read_dump(dump)
with h5py.File(run, "r") as f:
    gstep = f["/observables/intruder/position/step"][:]
    gpos = f["/observables/intruder/position/value"][:]
    gvel = f["/observables/intruder/velocity/value"][:]
    vstep = f["/observables/intruder/velocity/step"][:]
if not np.array_equal(gstep, vstep):
    sys.exit("FAIL: granudrag's position and velocity samples are at different steps")

common = [int(s) for s in gstep if int(s) in lam]
if not common or common[0] != 0 or common[-1] != steps:
    sys.exit(f"FAIL: the samples do not cover steps 0..{steps} in both codes "
             f"(granudrag {gstep[:1]}..{gstep[-1:]}, LAMMPS {min(lam, default=None)}..{max(lam, default=None)})")
row = {int(s): i for i, s in enumerate(gstep)}
g = np.array([np.r_[gpos[row[s]], gvel[row[s]]] for s in common])
l = np.array([[lam[s][c] for c in ("xu", "yu", "zu", "vx", "vy", "vz")] for s in common])
d = np.abs(g - l)
dx, dv = d[:, 0].max(), d[:, 3].max()
dpos, dvel = d[:, :3].max(), d[:, 3:].max()
worst = int(np.argmax(d.max(axis=1)))
print(f"{len(common)} samples, steps {common[0]}..{common[-1]}; the intruder moved "
      f"{l[-1, 0] - l[0, 0]:.6f} (LAMMPS) {g[-1, 0] - g[0, 0]:.6f} (granudrag), v_x(end) = {l[-1, 3]:.9f}")
print(f"max |x_granudrag - x_lammps| = {dx:.3e}, max |vx diff| = {dv:.3e}")
print(f"max over x,y,z: position {dpos:.3e}, velocity {dvel:.3e} (largest at step {common[worst]}); tolerance {TOL:.0e}")
if max(dpos, dvel) > TOL:
    sys.exit(f"FAIL: the trajectories differ by more than {TOL:.0e}")
print("PASS: granudrag and LAMMPS give the same trajectory")
EOF
