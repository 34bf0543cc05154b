#!/usr/bin/env bash
# bench/lammps/compare_friction.sh: granudrag's frictional model and LAMMPS's pair_style
# granular (hooke, linear_history, damping velocity; bench/lammps/in.friction) run from the
# same packing must follow the same trajectory.
#
#   compare_friction.sh GRANUDRAG
#
# Three cases on small packings (R = 4, Lx = 12, D = 2, seed 1), mu = 0.3 and the
# default kt = 2k/7, gamma_t = zeta/2, the intruder pulled by F = 0.5 for 2000 steps of
# dt = 0.001:
#   smooth   the frictionless smooth wall
#   bumpy    the bumpy wall (its grains exported as atoms that LAMMPS does not integrate)
#   gravity  the bumpy wall and a small drive.gravity (gx, gy, gz below)
# Each compares the intruder's unwrapped position and velocity at every 10th step, its
# angular velocity at the end, and every grain's position, velocity and angular velocity at
# the end. It prints the largest differences and exits 1 if one exceeds the tolerance
# (TOL below), 77 (skip) when `lmp` is not on PATH or /usr/bin/python3 lacks h5py or numpy.
set -euo pipefail

if [[ $# -ne 1 ]]; then
  echo "usage: $0 GRANUDRAG" >&2
  exit 2
fi
if ! command -v lmp >/dev/null 2>&1; then
  echo "SKIP: lmp (LAMMPS) is not on PATH; the LAMMPS comparison needs it"
  exit 77
fi
granudrag=$(realpath "$1")
here=$(cd "$(dirname "$0")" && pwd)
python=/usr/bin/python3

if ! "$python" -c 'import h5py, numpy' >/dev/null 2>&1; then
  echo "SKIP: $python cannot import h5py and numpy"
  exit 77
fi

work=$(mktemp -d "${TMPDIR:-/tmp}/granudrag_friction.XXXXXX")
trap 'rm -rf "$work"' EXIT
cd "$work"

force=0.5
steps=2000
every=10
k=1.0
zeta=0.1
length=12
mu=0.3
# Small against k d = 1: under g = (0.02, 0, -0.05) grains at the bottom overlap the wall
# grains by a third of a diameter and one is pressed through the bumpy wall (both codes, t 8.3).
gx=0.005
gy=0.002
gz=-0.01
# The defaults of contact.tangential_stiffness and tangential_damping, as LAMMPS takes them.
kt=$("$python" -c "print(repr(2.0 / 7.0 * $k))")
xgt=0.5

config() {  # config WALL PHI GX GY GZ
  cat <<EOF
# Written by bench/lammps/compare_friction.sh
[system]
phi = $2
intruder_diameter = 2
radius = 4
length = $length
wall = "$1"

[contact]
k = $k
zeta = $zeta
friction = $mu

[drive]
force = $force
gravity = [$3, $4, $5]

[run]
dt = 0.001
steps = $steps
seed = 1
# The systems are small, and a thread team waiting for a busy core is slow; the result is
# the same with any number of threads (each grain sums its own contacts).
threads = 1

[output]
sample_every = $every
EOF
}

compare() {  # compare CASE WALL PHI GX GY GZ
  local name=$1 wall=$2 phi=$3 cgx=$4 cgy=$5 cgz=$6
  config "$wall" "$phi" "$cgx" "$cgy" "$cgz" > "$name.toml"
  if [[ ! -f "pack_$wall.h5" ]]; then
    "$granudrag" pack "$name.toml" -o "pack_$wall.h5" > "pack_$wall.log" 2>&1 ||
      { cat "pack_$wall.log"; echo "FAIL: granudrag pack ($wall wall)"; exit 1; }
    "$granudrag" export-lammps "pack_$wall.h5" -o "pack_$wall.data" > "export_$wall.log" 2>&1 ||
      { cat "export_$wall.log"; echo "FAIL: granudrag export-lammps ($wall wall)"; exit 1; }
  fi
  if ! lmp -in "$here/in.friction" -var data "pack_$wall.data" -var force "$force" -var steps "$steps" \
      -var every "$every" -var k "$k" -var zeta "$zeta" -var kt "$kt" -var xgt "$xgt" -var mu "$mu" \
      -var gx "$cgx" -var gy "$cgy" -var gz "$cgz" -var dump "$name.dump" -var final "$name.final" \
      -log "$name.lammps.log" -screen none -nocite; then
    tail -n 30 "$name.lammps.log"
    echo "FAIL: LAMMPS did not run bench/lammps/in.friction ($name)"
    exit 1
  fi
  "$granudrag" run "$name.toml" -o "$name.h5" --set packing.from="pack_$wall.h5" --force > "$name.log" 2>&1 ||
    { cat "$name.log"; echo "FAIL: granudrag run ($name)"; exit 1; }
  "$python" - "$name" "$steps" "$length" <<'EOF'
import sys
import h5py
import numpy as np

# TOL: the two codes evaluate the same contact law in the same operation order (the
# conventions of kernels/friction.hpp are LAMMPS's, line by line) and integrate alike, so
# they differ only by the order in which forces and torques are summed (and the spin
# kick's h / (0.1 m d^2) against LAMMPS's (h / 0.4) / (r^2 m)). Measured on these cases
# (granudrag 1 or 2 threads; LAMMPS with or without atom sorting, neighbor multi or bin,
# skin 0.1 or 0.4): at most 2e-17 on the intruder and 8e-15 on the grains' x, v and omega
# at the end; over 20 time units (40-150 list builds) 2e-15 and 3e-14. Small changes of
# the model give 1e-7 and more: kt 1e-4 larger 1e-7, gamma_t 1e-3 larger 4e-7, mu 0.3 ->
# 0.3001 8e-7, in the gravity case the grain-wall grain mu alone 0.3 -> 0.3001 5e-7 and
# each component of g 1e-3 larger 4e-6 or more (in the bumpy case without gravity no
# contact with the wall slides, and its kt alone shows only in omega, 9e-10). TOL = 1e-10,
# as for the frictionless comparison, lies 10^4 above the rounding and 10^3 below those.
TOL = 1e-10

name, steps, length = sys.argv[1], int(sys.argv[2]), float(sys.argv[3])

def read_dump(path):
    """Step -> {column: array over atoms} of a LAMMPS custom dump."""
    out, lines, i = {}, open(path).read().splitlines(), 0
    while i < len(lines):
        if lines[i].startswith("ITEM: TIMESTEP"):
            step = int(lines[i + 1])
        elif lines[i].startswith("ITEM: NUMBER OF ATOMS"):
            count = int(lines[i + 1])
        elif lines[i].startswith("ITEM: ATOMS"):
            cols = lines[i].split()[2:]
            rows = np.array([[float(v) for v in l.split()] for l in lines[i + 1:i + 1 + count]]).reshape(count, len(cols))
            out[step] = {c: rows[:, k] for k, c in enumerate(cols)}
            i += count
        i += 1
    return out

lam = read_dump(name + ".dump")
(fin,) = read_dump(name + ".final").values()
with h5py.File(name + ".h5", "r") as f:
    gstep = f["/observables/intruder/position/step"][:]
    gpos = f["/observables/intruder/position/value"][:]
    gvel = f["/observables/intruder/velocity/value"][:]
    r = f["/restart"]
    done = int(r["counters"][0])
    ids = r["id"][:]
    grain = {c: r[c][:] for c in ("x", "y", "z", "vx", "vy", "vz", "wx", "wy", "wz")}
    spin = r["intruder_spin"][:3]

common = [int(s) for s in gstep if int(s) in lam]
if done != steps or not common or common[0] != 0 or common[-1] != steps:
    sys.exit(f"FAIL: {name}: the samples do not cover steps 0..{steps} in both codes "
             f"(granudrag's state at step {done})")
row = {int(s): i for i, s in enumerate(gstep)}
g = np.array([np.r_[gpos[row[s]], gvel[row[s]]] for s in common])
l = np.array([[lam[s][c][0] for c in ("xu", "yu", "zu", "vx", "vy", "vz")] for s in common])
d = np.abs(g - l)
dw_in = np.abs(spin - [lam[steps][c][0] for c in ("omegax", "omegay", "omegaz")]).max()

# The grains at the end, by id; x is compared through the minimum image (LAMMPS wraps
# positions only when it rebuilds its lists).
at = {int(i): k for k, i in enumerate(fin["id"])}
k = np.array([at[int(i)] for i in ids])
dx = grain["x"] - fin["x"][k]
dx -= length * np.round(dx / length)
dpos = max(np.abs(dx).max(), *(np.abs(grain[c] - fin[c][k]).max() for c in ("y", "z")))
dvel = max(np.abs(grain[c] - fin[c][k]).max() for c in ("vx", "vy", "vz"))
dspin = max(np.abs(grain["w" + c] - fin["omega" + c][k]).max() for c in "xyz")
wmax = max(np.abs(fin["omega" + c][k]).max() for c in "xyz")
bumps = int(np.sum(fin["type"] == 3))

print(f"{name}: {len(ids)} grains{f' and {bumps} wall grains' if bumps else ''}, {len(common)} samples; "
      f"the intruder moved {l[-1, 0] - l[0, 0]:.6f}, largest grain |omega| {wmax:.3e}")
print(f"  intruder: position {d[:, :3].max():.3e}, velocity {d[:, 3:].max():.3e}, omega(end) {dw_in:.3e}")
print(f"  grains at the end: position {dpos:.3e}, velocity {dvel:.3e}, omega {dspin:.3e}; tolerance {TOL:.0e}")
if max(d.max(), dw_in, dpos, dvel, dspin) > TOL:
    sys.exit(f"FAIL: {name}: granudrag and LAMMPS differ by more than {TOL:.0e}")
EOF
}

# The bumpy wall leaves the grains more room: phi 0.6 is loose there (0.03 contacts per
# grain), 0.63 jammed as 0.6 is against the smooth wall (6 contacts per grain).
compare smooth smooth 0.6 0.0 0.0 0.0
compare bumpy bumpy 0.63 0.0 0.0 0.0
compare gravity bumpy 0.63 "$gx" "$gy" "$gz"
echo "PASS: granudrag and LAMMPS give the same frictional trajectories"
