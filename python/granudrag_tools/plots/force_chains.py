"""Fig. 1: the force chains around the intruder in a cut plane through the cylinder's
axis (the (x, y) plane at the intruder's z), from a snapshot of a run file
(/particles/grains/position, /particles/intruder/position, /contacts/{count, pairs,
normal_force}). The grains cut by the plane are drawn as their sections, the contacts
whose two centres lie within --slab of the plane as red lines from centre to centre
(width proportional to the normal force k delta), the intruder in blue, with an arrow
along the pulling direction; x is centred on the intruder (periodic images folded).

    python/run plots.force_chains RUN.h5 -o FIG.png [--frame F] [--slab W] [--title T]
"""

import numpy as np
from matplotlib.collections import LineCollection, PatchCollection
from matplotlib.patches import Circle

from .. import files as gf
from .. import plotting as pl
from ..plotting import plt


def draw(args):
    if len(args.inputs) != 1:
        gf.warn(f"{len(args.inputs)} run files given: drawing the first, {args.inputs[0]}")
    path = args.inputs[0]
    with gf.open_h5(path) as f:
        need = ["particles/grains/position/value", "particles/intruder/position/value",
                "contacts/count", "contacts/pairs", "contacts/normal_force"]
        missing = [n for n in need if n not in f]
        if missing:
            raise gf.InputError(f"{path}: no {', '.join('/' + m for m in missing)}: not a run file with "
                               "snapshots (set output.snapshot_every > 0)")
        cfg = gf.run_config(f)
        frames = f["particles/grains/position/value"].shape[0]
        if frames == 0:
            raise gf.InputError(f"{path}: no snapshot (set output.snapshot_every > 0)")
        fr = args.frame if args.frame >= 0 else frames + args.frame
        if not 0 <= fr < frames:
            raise gf.InputError(f"{path}: frame {args.frame} out of range (the file has {frames})")
        pos = np.asarray(f["particles/grains/position/value"][fr])
        ipos = np.asarray(f["particles/intruder/position/value"][fr])
        count = np.asarray(f["contacts/count"][()])
        if count.size != frames:
            raise gf.InputError(f"{path}: /contacts/count has {count.size} entries for {frames} snapshots")
        lo = int(count[:fr].sum())
        hi = lo + int(count[fr])
        pairs = np.asarray(f["contacts/pairs"][lo:hi])
        fn = np.asarray(f["contacts/normal_force"][lo:hi])
        tsnap = f["particles/grains/position/time"][fr] if "particles/grains/position/time" in f else None
    R, Lx = cfg["system"]["radius"], cfg["system"]["length"]
    D, phi, F = cfg["system"]["intruder_diameter"], cfg["system"]["phi"], cfg["drive"]["force"]
    # every particle, intruder first (id 0), relative to the intruder, x folded into [-Lx/2, Lx/2)
    allp = np.vstack([ipos[None, :], pos])
    rel = allp - ipos
    rel[:, 0] -= Lx * np.round(rel[:, 0] / Lx)
    diam = np.concatenate([[D], np.ones(len(pos))])
    fig, ax = plt.subplots(figsize=(10, 10 * 2 * R / Lx + 1.2))
    dz = rel[:, 2]
    cut = np.abs(dz) < diam / 2
    sections = [Circle((rel[i, 0], rel[i, 1]), np.sqrt((diam[i] / 2) ** 2 - dz[i] ** 2)) for i in np.nonzero(cut)[0][1:]]
    ax.add_collection(PatchCollection(sections, facecolor="0.85", edgecolor="0.6", lw=0.3))
    ax.add_patch(Circle((0, 0), np.sqrt(max((D / 2) ** 2 - dz[0] ** 2, 0)), facecolor="tab:blue",
                        edgecolor="navy", alpha=0.8, zorder=3))
    if pairs.size:
        a, b = pairs[:, 0].astype(int), pairs[:, 1].astype(int)
        if a.max() >= len(allp) or b.max() >= len(allp) or a.min() < 0 or b.min() < 0:
            raise gf.InputError(f"{path}: contact ids beyond the {len(pos)} grains")
        inslab = (np.abs(dz[a]) < args.slab) & (np.abs(dz[b]) < args.slab)
        pa = rel[a[inslab], :2]
        d = allp[b[inslab]] - allp[a[inslab]]
        d[:, 0] -= Lx * np.round(d[:, 0] / Lx)
        pb = pa + d[:, :2]
        w = fn[inslab]
        fmax = fn.max() if fn.size and fn.max() > 0 else 1.0
        lines = LineCollection(np.stack([pa, pb], axis=1), linewidths=args.max_width * np.clip(w, 0, None) / fmax,
                               colors="red", zorder=4, capstyle="round")
        ax.add_collection(lines)
        shown = int(inslab.sum())
    else:
        gf.warn(f"{path}: snapshot {fr} has no contacts")
        shown = 0
    ax.annotate("", xy=(D / 2 + 4, 0), xytext=(D / 2 + 0.5, 0),
                arrowprops=dict(arrowstyle="-|>", color="k", lw=1.5), zorder=5)
    for y in (-R, R):
        ax.axhline(y, color="k", lw=1)
    ax.set_xlim(-Lx / 2, Lx / 2)
    ax.set_ylim(-R - 0.3, R + 0.3)
    ax.set_aspect("equal")
    ax.set_xlabel("$x - x_0$  [$d$]")
    ax.set_ylabel("$y$  [$d$]")
    when = f", t = {float(tsnap):g}" if tsnap is not None else ""
    ax.set_title(args.title or f"force chains, cut plane z = z$_0$ ($\\varphi$ = {phi:.3f}, D = {D:g}, "
                 f"$F_{{\\rm ex}}$ = {F:g}{when}); {shown} contacts within {args.slab:g} of the plane, "
                 f"width $\\propto$ normal force (max {fn.max() if fn.size else 0:.3g})", fontsize=8)
    pl.save(fig, args.output)


def options(ap):
    ap.add_argument("--frame", type=int, default=-1, help="snapshot index (default the last)")
    ap.add_argument("--slab", type=float, default=0.5, help="half-width of the slab of contacts drawn")
    ap.add_argument("--max-width", type=float, default=4.0, help="line width (points) of the largest force")


def main():
    pl.standard_cli(draw, __doc__, options)


if __name__ == "__main__":
    main()
