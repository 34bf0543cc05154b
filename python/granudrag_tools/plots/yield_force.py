"""The yield force against friction and wall (issue 17's study): for each packing (phi, D)
and model (the drag table's variant: contact.friction, system.wall, drive.gravity), the
largest pull that leaves the intruder at rest relative to the packing and the smallest
that moves it. "At rest": V below 3 V_err or below 1e-3 (one grain diameter in 1,000 time
units, the runs' length). F_y is drawn as the bracket [largest at rest, smallest moving]
against mu, one line per wall; a CSV of the brackets is written beside the PNG.
Reads the drag table (granudrag drag-table --allow-mixed: CSV). With --packings, the
tables of single packings (drag-table of one seed's runs each) add their own brackets:
to the CSV (column `packing`: the table's file name, "all" for the ensemble) and to the
figure as thin grey bars beside the ensemble's, their spread the packings' spread.

    python/run plots.yield_force TABLE.csv [TABLE.h5] -o FIG.png [--title T] [--gravity G]
                   [--packings S1.csv S2.csv ...]
"""

import csv
import math
import os

import numpy as np

from .. import files as gf, physics
from ..physics import model_of, moving
from .. import plotting as pl
from ..plotting import plt

def brackets(t, gravity: str = physics.NO_GRAVITY) -> list[dict]:
    groups = {}
    for i in range(len(t["F_ex"])):
        m = model_of({c: t[c][i] for c in t}, gravity)
        key = (float(t["phi"][i]), float(t["D"][i]), m["mu"], m["wall"], m["g"])
        groups.setdefault(key, []).append((float(t["F_ex"][i]), float(t["V"][i]), float(t["V_err"][i])))
    out = []
    for (phi, D, mu, wall, g), rows in sorted(groups.items()):
        rows.sort()
        moves = [F for F, V, e in rows if moving(V, e)]
        first_move = min(moves) if moves else math.inf
        rest = [F for F, V, e in rows if not moving(V, e) and F < first_move]
        out.append({"phi": phi, "D": D, "mu": mu, "wall": wall, "g": g,
                    "F_rest": max(rest) if rest else 0.0, "F_move": first_move,
                    "forces": len(rows)})
    return out


def draw(args):
    table_csv, _ = gf.split_inputs(args.inputs)
    columns = ["phi", "D", "F_ex", "V", "V_err"]
    b = brackets(gf.table(table_csv, columns), args.gravity)
    singles = {os.path.splitext(os.path.basename(p))[0]: brackets(gf.table(p, columns), args.gravity)
               for p in args.packings}
    out_csv = args.output[:-4] + ".csv" if args.output.endswith(".png") else args.output + ".csv"
    with open(out_csv, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=["packing"] + list(b[0].keys()))
        w.writeheader()
        for name, rows in [("all", b)] + list(singles.items()):
            w.writerows({"packing": name, **r} for r in rows)
    fig, ax = plt.subplots(figsize=(6.4, 4.8))
    # Wall by marker and colour; with several packings (phi) each its own shade of it.
    styles = {"smooth": ("o", "tab:blue", ("tab:blue", "navy")), "bumpy": ("s", "tab:red", ("salmon", "darkred"))}
    lines = sorted({(r["phi"], r["D"], r["wall"], r["g"]) for r in b})
    phis = sorted({r["phi"] for r in b})
    for k, (phi, D, wall, g) in enumerate(lines):
        rs = sorted((r for r in b if (r["phi"], r["D"], r["wall"], r["g"]) == (phi, D, wall, g)),
                    key=lambda r: r["mu"])
        marker, colour, by_phi = styles.get(wall, ("^", "k", ("k", "k")))
        p_i = phis.index(phi)
        shade = 0.55 + 0.45 * (k % 2)
        if len(phis) > 1:
            colour, shade = by_phi[min(p_i, 1)], 1.0
        shift = 0.008 * (wall == "bumpy") + 0.016 * p_i  # side by side where the brackets coincide
        label = f"{wall} wall, $\\varphi$ = {phi:.3f}, D = {D:g}" + (f", g = {g:g}" if g else "")
        # A closed bracket as a bar between its ends; F_y below the smallest force tried
        # (nothing at rest) as a downward marker at it; above the largest (nothing moved)
        # as an upward marker at that one.
        closed = [r for r in rs if r["F_rest"] > 0 and np.isfinite(r["F_move"])]
        below = [r for r in rs if r["F_rest"] == 0 and np.isfinite(r["F_move"])]
        above = [r for r in rs if not np.isfinite(r["F_move"])]
        if closed:
            mu = np.array([r["mu"] + shift for r in closed])
            lo = np.array([r["F_rest"] for r in closed])
            hi = np.array([r["F_move"] for r in closed])
            mid = np.sqrt(lo * hi)
            ax.errorbar(mu, mid, yerr=[mid - lo, hi - mid], fmt=marker, color=colour, alpha=shade,
                        mfc="none", capsize=3, lw=1, label=label)
            label = None
        if below:
            ax.plot([r["mu"] + shift for r in below], [r["F_move"] for r in below], "v", color=colour,
                    alpha=shade, ms=8, label=(label + " (below the smallest force)") if label else None)
            label = None
        if above:
            ax.plot([r["mu"] + shift for r in above], [r["F_rest"] for r in above], "^", color=colour,
                    alpha=shade, ms=8, label=(label + " (above the largest force)") if label else None)
    # Each single packing's bracket, a thin grey bar right of its line's (F_y beyond the
    # forces tried: a factor 2 past the last one).
    label = "single packings"
    for p_k, rows in enumerate(singles.values()):
        for r in rows:
            if (r["phi"], r["D"], r["wall"], r["g"]) not in lines:
                continue
            shift = 0.008 * (r["wall"] == "bumpy") + 0.016 * phis.index(r["phi"]) + 0.006 * (p_k + 1)
            lo = r["F_rest"] if r["F_rest"] > 0 else 0.5 * r["F_move"]
            hi = r["F_move"] if np.isfinite(r["F_move"]) else 2.0 * r["F_rest"]
            ax.plot([r["mu"] + shift] * 2, [lo, hi], "-", color="0.55", lw=0.8, label=label)
            label = None
    ax.set_yscale("log")
    ax.set_xlabel("friction coefficient $\\mu$")
    ax.set_ylabel("yield force $F_y$ (bracket: at rest .. moving)")
    ax.set_title(args.title or "yield force against friction")
    ax.legend(fontsize=7, frameon=False)
    pl.save(fig, args.output)


def main():
    def options(ap):
        ap.add_argument("--gravity", default=physics.NO_GRAVITY,
                        help="drive.gravity of rows whose variant does not name it, e.g. '[0.0, -0.001, 0.0]'")
        ap.add_argument("--packings", nargs="+", default=[], metavar="CSV",
                        help="drag tables of single packings (one seed's runs each)")
    pl.standard_cli(draw, __doc__, options)


if __name__ == "__main__":
    main()
