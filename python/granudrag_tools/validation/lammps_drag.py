"""granudrag_tools.validation.lammps_drag: granudrag and LAMMPS from the same packing, pulled by the
same forces for the same time: their steady V in the packing's frame must agree within
errors (docs/validation/VALIDATION.md, "Agreement with LAMMPS").

    python/run validation.lammps_drag build/release/granudrag \
        [--config runs/table/phi0.600_D5.toml] [--forces 0.5,2.0] [--duration 80] \
        [--from 25] [--seed 1] [--threads 1] [--csv docs/validation/lammps_drag.csv]

LAMMPS runs bench/lammps/in.drag (the same model: pair granular hooke with constant
damping, wall/gran/region cylinder, fix nve, fix addforce; one process) on the packing that
`granudrag export-lammps` wrote; both record the intruder and the grains' centre of mass
every 100 steps, and the same estimator (granudrag_tools.validation.vstats) reads both from
t >= --from. The two trajectories agree to rounding at first (CTest lammps.same_trajectory)
and part ways within some tens of time units (the dynamics amplify rounding), so what is
compared is the statistics: |V_g - V_l| against the errors combined.
"""
import argparse
import os
import subprocess
import sys
import tempfile

import h5py
import numpy as np

from .. import files as gf
from ..physics import steady_v

ROOT = gf.REPO
IN_DRAG = os.path.join(ROOT, "bench/lammps/in.drag")


def sh(cmd, cwd):
    r = subprocess.run(cmd, cwd=cwd, capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"failed ({r.returncode}): {' '.join(cmd)}\n{r.stdout[-2000:]}{r.stderr[-2000:]}")
    return r.stdout


def read_dump(path):
    t, x = [], []
    with open(path) as f:
        lines = f.read().splitlines()
    i = 0
    while i < len(lines):
        if lines[i].startswith("ITEM: TIMESTEP"):
            t.append(int(lines[i + 1]))
            i += 2
        elif lines[i].startswith("ITEM: ATOMS"):
            cols = lines[i].split()[2:]
            x.append(float(lines[i + 1].split()[cols.index("xu")]))
            i += 2
        else:
            i += 1
    return np.array(t), np.array(x)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("granudrag")
    ap.add_argument("--config", default=os.path.join(ROOT, "runs/table/phi0.600_D5.toml"))
    ap.add_argument("--forces", default="0.5,2.0")
    ap.add_argument("--duration", type=float, default=80.0)
    ap.add_argument("--from", dest="t_from", type=float, default=25.0)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--csv", default="")
    a = ap.parse_args()
    gd = os.path.abspath(a.granudrag)
    dt, every = 1e-3, 100
    steps = int(round(a.duration / dt))
    rows = []
    with tempfile.TemporaryDirectory(prefix="granudrag_lammps_drag.") as w:
        sh([gd, "pack", a.config, "-o", "pack.h5", "--set", f"run.seed={a.seed}"], w)
        sh([gd, "export-lammps", "pack.h5", "-o", "pack.data"], w)
        for F in [float(f) for f in a.forces.split(",")]:
            sh([gd, "run", a.config, "-o", f"g{F}.h5", "--set", "packing.from=pack.h5",
                "--set", f"drive.force={F}", "--set", f"run.duration={a.duration}", "--set", f"run.dt={dt}",
                "--set", f"output.sample_every={every}", "--set", f"run.threads={a.threads}",
                "--set", f"run.seed={a.seed}"], w)
            sh(["lmp", "-in", IN_DRAG, "-var", "data", "pack.data", "-var", "force", str(F),
                "-var", "steps", str(steps), "-var", "every", str(every), "-var", "dt", str(dt),
                "-var", "dump", f"l{F}.dump", "-var", "com", f"l{F}.com", "-log", f"l{F}.log",
                "-screen", "none", "-nocite"], w)
            with h5py.File(os.path.join(w, f"g{F}.h5"), "r") as f:
                t = f["observables/intruder/position/time"][:]
                x = f["observables/intruder/position/value"][:, 0]
                xg = f["observables/grains/center_of_mass/position/value"][:, 0]
            steps_l, xl = read_dump(os.path.join(w, f"l{F}.dump"))
            com = np.loadtxt(os.path.join(w, f"l{F}.com"), comments="#")
            if not np.array_equal(com[:, 0].astype(int), steps_l):
                sys.exit("LAMMPS's dump and centre-of-mass file have different steps")
            tl = steps_l * dt
            g = steady_v(t, x - xg, a.t_from)
            l = steady_v(tl, xl - com[:, 1], a.t_from)
            g_lab = steady_v(t, x, a.t_from)
            l_lab = steady_v(tl, xl, a.t_from)
            z = (g[0] - l[0]) / np.hypot(g[1], l[1])
            rows.append({"F_ex": F, "V_granudrag": g[0], "V_granudrag_err": g[1],
                         "V_lammps": l[0], "V_lammps_err": l[1], "difference_sigmas": z,
                         "V_lab_granudrag": g_lab[0], "V_lab_lammps": l_lab[0],
                         "errors_converged": int(g[2] and l[2])})
            print(f"F_ex {F}: V granudrag {g[0]:.5f} +- {g[1]:.5f}, LAMMPS {l[0]:.5f} +- {l[1]:.5f} "
                  f"({z:+.2f} sigma); lab frame {g_lab[0]:.5f} / {l_lab[0]:.5f}", flush=True)
    if a.csv:
        gf.write_csv(a.csv, rows)
    print(f"system: {a.config}, seed {a.seed}, {a.duration} time units of dt {dt}, V from t >= {a.t_from}")


if __name__ == "__main__":
    main()
