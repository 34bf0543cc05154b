#!/usr/bin/python3
"""runs/validation/jamming.py: where this packing protocol jams in the cylinder
(validation item 7): FIRE packings (granudrag pack) of the D = 5 system (R 7.5, Lx 60) at
a range of phi, each reporting its mean contact number z and elastic energy per grain e.
Below jamming FIRE finds an overlap-free state (e ~ 0, z ~ 0); above it the grains hold
each other with residual overlaps (e > 0, z near the isostatic 6 of frictionless spheres).

    /usr/bin/python3 runs/validation/jamming.py GRANUDRAG [--phi 0.60,0.62,...] [--seeds 1,2]
        [--max-iterations 200000] [--csv OUT.csv] [--png OUT.png]

phi_J is read off as the lowest phi whose packings all carry an energy above 1e-12 per
grain (the FIRE tolerance 1e-9 on forces leaves overlaps of order 1e-9 below jamming).
Unconverged packings are reported as such: near phi_J FIRE slows down.
"""
import argparse
import os
import re
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "plots"))
import plotlib as pl  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import vlib  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
BASE = os.path.join(ROOT, "runs/table/phi0.635_D5.toml")


def pack(gd, phi, seed, iters, work):
    out = os.path.join(work, f"p{phi}_{seed}.h5")
    r = subprocess.run([gd, "pack", BASE, "-o", out, "--force", "--set", f"system.phi={phi}",
                        "--set", f"run.seed={seed}", "--set", f"packing.max_iterations={iters}"],
                       capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"jamming.py: granudrag pack failed at phi {phi}: {r.stderr}")
    text = r.stdout + r.stderr
    z = float(re.search(r"mean contact number ([0-9.eE+-]+)", text).group(1))
    e = float(re.search(r"elastic energy per grain ([0-9.eE+-]+)", text).group(1))
    it = int(re.search(r"FIRE: (\d+) iterations", text).group(1))
    conv = "NOT converged" not in text.split("FIRE:")[1].splitlines()[0]
    n = int(re.search(r"N = (\d+) grains", text).group(1))
    os.remove(out)
    return {"phi": phi, "seed": seed, "N": n, "contact_number": z, "energy_per_grain": e,
            "fire_iterations": it, "converged": int(conv)}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("granudrag")
    ap.add_argument("--phi", default="0.60,0.61,0.62,0.625,0.63,0.635,0.64,0.645")
    ap.add_argument("--seeds", default="1")
    ap.add_argument("--max-iterations", type=int, default=200000)
    ap.add_argument("--csv", default="")
    ap.add_argument("--png", default="")
    a = ap.parse_args()
    rows = []
    with tempfile.TemporaryDirectory(prefix="granudrag_jamming.") as w:
        for phi in [float(p) for p in a.phi.split(",")]:
            for seed in [int(s) for s in a.seeds.split(",")]:
                r = pack(os.path.abspath(a.granudrag), phi, seed, a.max_iterations, w)
                rows.append(r)
                print(f"phi {phi:.3f} seed {seed}: z = {r['contact_number']:.3f}, e = {r['energy_per_grain']:.3e}, "
                      f"{r['fire_iterations']} FIRE iterations{'' if r['converged'] else ' (not converged)'}", flush=True)
    jammed = sorted({r["phi"] for r in rows if all(q["energy_per_grain"] > 1e-12 for q in rows if q["phi"] == r["phi"])})
    print("lowest jammed phi:", jammed[0] if jammed else "none in the range")
    if a.csv:
        vlib.write_csv(a.csv, rows)
    if a.png:
        fig, (a1, a2) = pl.plt.subplots(1, 2, figsize=(8.0, 3.4))
        phis = [r["phi"] for r in rows]
        a1.plot(phis, [r["contact_number"] for r in rows], "o")
        a1.axhline(6.0, color="0.6", lw=0.8, ls="--")
        a1.set_xlabel("phi")
        a1.set_ylabel("mean contact number z")
        a2.semilogy(phis, [max(r["energy_per_grain"], 1e-20) for r in rows], "o")
        a2.set_xlabel("phi")
        a2.set_ylabel("elastic energy per grain")
        for ax in (a1, a2):
            ax.axvline(0.639, color="C3", lw=0.8, ls=":", label="paper's phi_J ~ 0.639 (bulk)")
        a2.legend(fontsize=7)
        fig.suptitle("FIRE packings, R = 7.5, Lx = 60, D = 5")
        fig.tight_layout()
        pl.save(fig, a.png)


if __name__ == "__main__":
    main()
