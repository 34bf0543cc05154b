"""granudrag_tools.validation.jamming: where a packing protocol jams in the cylinder (validation
item 7, and the readings of docs/validation/READINGS.md): packings (granudrag pack) of the
D = 5 system (R 7.5, Lx 60) at a range of phi, each reporting its mean contact number z,
elastic energy per grain e and its structure (granudrag analyze --profile: phi over the
whole cylinder and over the core rho < R - 2, the bond order Q6 and the fraction of
crystal-like grains). Below jamming FIRE finds an overlap-free state (e ~ 0, z ~ 0); above
it the grains hold each other with residual overlaps (e > 0, z near the isostatic 6).

    python/run validation.jamming GRANUDRAG [--phi 0.60,0.62,...] [--seeds 1,2]
        [--reading NAME --set KEY=VALUE ...] [--max-iterations 200000] [--csv OUT.csv]
        [--png OUT.png] [--profiles OUT.csv]

With --phi "" nothing is made: the CSV is drawn (--png) as it stands.
A reading is a name for a set of --set options (the wall, its contact position, the packing
protocol); with --csv the rows of every reading go into the one file, each written as soon
as its packing is made, and a row already there (same reading, phi, seed) is not made
again: the CSV is the scan's checkpoint. --profiles collects the radial profiles phi(rho).
phi_J is read off per reading as the lowest phi whose packings all carry an energy above
1e-12 per grain (the FIRE tolerance 1e-9 on forces leaves overlaps of order 1e-9 below
jamming). Unconverged packings are reported as such: near phi_J FIRE slows down.
"""
import argparse
import csv
import json
import os
import re
import subprocess
import sys
import tempfile

from .. import plotting as pl

from .. import files as gf

ROOT = gf.REPO
BASE = os.path.join(ROOT, "runs/table/phi0.635_D5.toml")


def pack(gd, phi, seed, iters, sets, work):
    out = os.path.join(work, f"p{phi}_{seed}.h5")
    extra = [x for kv in sets for x in ("--set", kv)]
    r = subprocess.run([gd, "pack", BASE, "-o", out, "--force", "--set", f"system.phi={phi}",
                        "--set", f"run.seed={seed}", "--set", f"packing.max_iterations={iters}"] + extra,
                       capture_output=True, text=True)
    if r.returncode != 0:
        sys.exit(f"jamming.py: granudrag pack failed at phi {phi}: {r.stderr}")
    text = r.stdout + r.stderr
    z = float(re.search(r"mean contact number ([0-9.eE+-]+)", text).group(1))
    e = float(re.search(r"elastic energy per grain ([0-9.eE+-]+)", text).group(1))
    it = int(re.search(r"FIRE: (\d+) iterations", text).group(1))
    conv = "NOT converged" not in text.split("FIRE:")[1].splitlines()[0]
    n = int(re.search(r"N = (\d+) grains", text).group(1))
    st = json.loads(subprocess.run([gd, "analyze", out, "--profile", "--json"], capture_output=True,
                                   text=True, check=True).stdout)
    os.remove(out)
    row = {"phi": phi, "seed": seed, "N": n, "contact_number": z, "energy_per_grain": e,
           "fire_iterations": it, "converged": int(conv)}
    row.update({k: st[k] for k in ("phi_measured", "phi_core", "q6_global", "q6_mean", "crystal_fraction")})
    return row, st["profile"]


def read_rows(path):
    return gf.rows(path) if path and os.path.exists(path) else []


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("granudrag")
    ap.add_argument("--phi", default="0.60,0.61,0.62,0.625,0.63,0.635,0.64,0.645")
    ap.add_argument("--seeds", default="1")
    ap.add_argument("--reading", default="", help="the reading's name, a column of the CSV")
    ap.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                    help="a config key of the reading (repeatable)")
    ap.add_argument("--max-iterations", type=int, default=200000)
    ap.add_argument("--csv", default="")
    ap.add_argument("--profiles", default="", help="append the radial profiles to this CSV")
    ap.add_argument("--png", default="")
    ap.add_argument("--profile-png", default="",
                    help="draw the --profiles CSV: phi against the distance from the wall's surface, "
                         "each reading at the phi of --profile-phi, averaged over seeds")
    ap.add_argument("--profile-phi", default="0.62,0.635")
    a = ap.parse_args()
    done = read_rows(a.csv)
    have = {(r.get("reading", ""), float(r["phi"]), int(r["seed"])) for r in done}
    with tempfile.TemporaryDirectory(prefix="granudrag_jamming.") as w:
        for phi in [float(p) for p in a.phi.split(",") if p]:
            for seed in [int(s) for s in a.seeds.split(",")]:
                if (a.reading, phi, seed) in have:
                    continue
                r, prof = pack(os.path.abspath(a.granudrag), phi, seed, a.max_iterations, a.set, w)
                r = {"reading": a.reading, "sets": " ".join(a.set), **r}
                print(f"{a.reading} phi {phi:.3f} seed {seed}: z = {r['contact_number']:.3f}, "
                      f"e = {r['energy_per_grain']:.3e}, phi_core {r['phi_core']:.4f}, "
                      f"Q6 {r['q6_global']:.3f}, crystal {r['crystal_fraction']:.3f}, "
                      f"{r['fire_iterations']} FIRE iterations{'' if r['converged'] else ' (not converged)'}",
                      flush=True)
                # The profile first: a row in the CSV is a packing whose profile is stored.
                if a.profiles:
                    new = not os.path.exists(a.profiles)
                    with open(a.profiles, "a", newline="") as f:
                        cw = csv.writer(f)
                        if new:
                            cw.writerow(["reading", "phi", "seed", "rho_lo", "rho_hi", "phi_shell"])
                        for lo, hi, ph in zip(prof["rho_lo"], prof["rho_hi"], prof["phi"]):
                            cw.writerow([a.reading, phi, seed, f"{lo:.4g}", f"{hi:.4g}", f"{ph:.6g}"])
                done.append(r)
                if a.csv:
                    gf.write_csv(a.csv, done)
    rows = [r for r in done if r.get("reading", "") == a.reading]
    energy = lambda r: float(r["energy_per_grain"])
    jammed = sorted({float(r["phi"]) for r in rows
                     if all(energy(q) > 1e-12 for q in rows if float(q["phi"]) == float(r["phi"]))})
    print(f"{a.reading or 'this protocol'}: lowest jammed phi:", jammed[0] if jammed else "none in the range")
    if a.png:
        fig, (a1, a2, a3, a4) = pl.plt.subplots(1, 4, figsize=(14.5, 3.4))
        readings = sorted({r.get("reading", "") for r in done})
        for i, name in enumerate(readings):
            rs = [r for r in done if r.get("reading", "") == name]
            phis = [float(r["phi"]) for r in rs]
            a1.plot(phis, [float(r["contact_number"]) for r in rs], "o", color=f"C{i}", ms=4, label=name or "default")
            a2.semilogy(phis, [max(energy(r), 1e-20) for r in rs], "o", color=f"C{i}", ms=4)
            if rs and "phi_core" in rs[0]:
                a3.plot(phis, [float(r["phi_core"]) for r in rs], "o", color=f"C{i}", ms=4)
                # z against the core's phi: does the core's density collapse the readings?
                a4.plot([float(r["phi_core"]) for r in rs], [float(r["contact_number"]) for r in rs], "o",
                        color=f"C{i}", ms=4)
        a1.axhline(6.0, color="0.6", lw=0.8, ls="--")
        a1.set_ylabel("mean contact number z")
        a2.set_ylabel("elastic energy per grain")
        a3.set_ylabel("phi of the core (rho < R - 2)")
        for ax in (a1, a2, a3):
            ax.set_xlabel("nominal phi")
            ax.axvline(0.639, color="C3", lw=0.8, ls=":", label="paper's phi_J ~ 0.639 (bulk)")
        a4.set_xlabel("phi of the core (rho < R - 2)")
        a4.set_ylabel("mean contact number z")
        a4.axhline(6.0, color="0.6", lw=0.8, ls="--")
        a4.axvline(0.639, color="C3", lw=0.8, ls=":")
        a1.legend(fontsize=7)
        fig.suptitle("packings, R = 7.5, Lx = 60, D = 5")
        fig.tight_layout()
        pl.save(fig, a.png)
    if a.profile_png:
        draw_profiles(a.profiles, [float(p) for p in a.profile_phi.split(",")], a.profile_png)


def draw_profiles(path, phis, png):
    prof = {}
    for r in read_rows(path):
        key = (r["reading"], float(r["phi"]))
        prof.setdefault(key, {}).setdefault((float(r["rho_lo"]), float(r["rho_hi"])), []).append(float(r["phi_shell"]))
    fig, axes = pl.plt.subplots(1, len(phis), figsize=(5.0 * len(phis), 3.4), squeeze=False)
    for ax, phi in zip(axes[0], phis):
        for i, name in enumerate(sorted({k[0] for k in prof})):
            shells = prof.get((name, phi))
            if not shells:
                continue
            surface = max(hi for _, hi in shells)
            pts = sorted((surface - 0.5 * (lo + hi), sum(v) / len(v)) for (lo, hi), v in shells.items())
            ax.plot([p[0] for p in pts], [p[1] for p in pts], "-", color=f"C{i}", lw=1,
                    label=f"{name} ({len(next(iter(shells.values())))} packings)")
        ax.set_xlabel("distance from the wall's surface (grain diameters)")
        ax.set_ylabel("phi of the shell")
        ax.set_title(f"nominal phi {phi}")
        ax.set_xlim(0, 7.5)
        ax.legend(fontsize=7)
    fig.tight_layout()
    pl.save(fig, png)


if __name__ == "__main__":
    main()
