"""Figs. 2 and 3: the drag against V on log-log axes, one symbol series per (phi, D),
with the collision model (1 + e) V^2 (solid) and the linear law zeta / (1 - e) V
(dashed), the drag normalised by m_r (D + 1)^2 phi (so both models are one line per
restitution e; e is the grain pair's, the paper's 0.80 at zeta 0.1, and the
intruder-grain e is drawn thin beside it). Reads the drag table (granudrag drag-table:
CSV, and optionally its HDF5 form: the fitted crossover F = V^2 / (1/B + V/A), drawn
through its points where meaningful, with V_c dotted). --log-law adds the paper's plateau
a + b ln(c V) (a 0.021, b 0.0020, c 0.80; D = 1, phi = 0.635) over 10^-2.5..10^-1.5 in
its two readings: F_ex itself (dotted black, as the text says) and the normalised drag
(dotted grey, the axis of its Fig. 3), and the table's own fits in both readings
(dash-dotted) where they exist.

    python/run plots.drag_law TABLE.csv [TABLE.h5] -o FIG.png [--log-law] [--title T]
"""

import numpy as np

from .. import files as gf, physics
from .. import plotting as pl
from ..plotting import plt


def draw(args):
    csv, h5 = gf.split_inputs(args.inputs)
    t = gf.table(csv, ["phi", "D", "F_ex", "V", "V_err", "drag_normalised", "restitution", "zeta",
                       "restitution_intruder"])
    ok = (t["V"] > 0) & (t["drag_normalised"] > 0)
    if not ok.all():
        gf.warn(f"{int((~ok).sum())} row(s) with V <= 0 left out of the log-log plot")
    if not ok.any():
        raise gf.InputError(f"{csv}: no row with V > 0 to plot")
    fig, ax = plt.subplots(figsize=(6.4, 4.8))
    Ds = sorted(set(t["D"][ok]))
    phis = sorted(set(t["phi"][ok]))
    # Colour by D; by phi where there is one D, so that the curves stay apart.
    by = Ds if len(Ds) > 1 else phis
    shade = {v: plt.cm.viridis(i / max(1, len(by) - 1) * 0.85) for i, v in enumerate(by)}
    colours = {(phi, D): shade[D if len(Ds) > 1 else phi] for phi in phis for D in Ds}
    markers = dict(zip(phis, "osD^v<>ph*"))
    # A table of several models (its variant column: e.g. contact.friction): one series
    # per model too, coloured by model; the fits are per (phi, D) only, so not drawn then.
    variant = t["variant"] if "variant" in t else np.array([""] * len(t["V"]))
    variants = sorted(set(variant[ok]))
    model_colour = {v: plt.cm.plasma(i / max(1, len(variants) - 1) * 0.8) for i, v in enumerate(variants)}
    fit = gf.fits(h5) if len(variants) == 1 else {}
    for phi, D, var in ((phi, D, var) for phi in phis for D in Ds for var in variants):
        m = ok & (t["phi"] == phi) & (t["D"] == D) & (variant == var)
        if not m.any():
            continue
        colour = model_colour[var] if len(variants) > 1 else colours[(phi, D)]
        model = f", {var.replace('contact.friction=', 'mu ')}" if var else ""
        order = np.argsort(t["V"][m])
        V, Verr, F = t["V"][m][order], t["V_err"][m][order], t["drag_normalised"][m][order]
        ax.errorbar(V, F, xerr=Verr, fmt=markers[phi] + ("-" if len(variants) > 1 else ""), ms=5,
                    mfc="none", color=colour,
                    lw=0.8, capsize=2, label=f"$\\varphi$ = {phi:.3f}, D = {D:g}{model}")
        g = fit.get(f"phi{phi:g}_D{D:g}") or fit.get(f"phi{phi:.3f}_D{D:g}")
        vc = g.get("crossover_V") if g else None
        if vc is not None and np.isfinite(vc) and vc > 0:
            ax.axvline(vc, color=colours[(phi, D)], lw=0.6, ls=":", alpha=0.7)
            cA, cB = g.get("crossover_A"), g.get("crossover_B")
            Vf = np.geomspace(V.min(), V.max(), 60)
            ax.plot(Vf, Vf**2 / (1 / cB + Vf / cA) / physics.normaliser(phi, D), "-", color=colours[(phi, D)],
                    lw=0.7, alpha=0.6)
        for prefix, scale, tag in (("log_", physics.normaliser(phi, D), "F_ex"), ("log_norm_", 1.0, "norm.")):
            A, b = (g.get(prefix + "A"), g.get(prefix + "b")) if g else (None, None)
            if args.log_law and A is not None and b is not None and np.isfinite(A) and np.isfinite(b):
                Vw = np.geomspace(g[prefix + "V_min"], g[prefix + "V_max"], 30)
                ax.plot(Vw, (A + b * np.log(Vw)) / scale, "-.", color=colours[(phi, D)], lw=1,
                        label=f"fit ({tag}) $A + b\\ln V$: b = {b:.2g} ($\\varphi$ = {phi:.3f}, D = {D:g})")
    Vmin, Vmax = t["V"][ok].min() / 2, t["V"][ok].max() * 2
    Vl = np.geomspace(Vmin, Vmax, 100)
    laws = sorted({(round(float(z), 6), round(float(e), 3)) for z, e in zip(t["zeta"][ok], t["restitution"][ok])})
    for i, (zeta, e) in enumerate(laws):
        grey = str(0.15 + 0.5 * i / max(1, len(laws)))
        ax.plot(Vl, (1 + e) * Vl**2, "-", color=grey, lw=1,
                label=f"collision model $(1+e)V^2$, e = {e:.2f} (grain pair)")
        if e < 1:
            ax.plot(Vl, zeta / (1 - e) * Vl, "--", color=grey, lw=1,
                    label=f"linear law $\\zeta V/(1-e)$, $\\zeta$ = {zeta:g}, e = {e:.2f}")
    for ei in sorted({round(float(e), 2) for e in t["restitution_intruder"][ok]}):
        if len(laws) == 1 and ei < 1:
            ax.plot(Vl, laws[0][0] / (1 - ei) * Vl, "--", color="0.6", lw=0.5,
                    label=f"linear law, intruder-grain e = {ei:.2f}")
    if args.log_law:
        Vp = np.geomspace(physics.LOG_LAW["V_min"], physics.LOG_LAW["V_max"], 50)
        ax.plot(Vp, physics.log_law(Vp) / physics.normaliser(0.635, 1.0), ":", color="k", lw=1.5,
                label="paper $a + b\\ln(cV)$ read as F_ex (D = 1, $\\varphi$ = 0.635)")
        ax.plot(Vp, physics.log_law(Vp), ":", color="0.5", lw=1.5,
                label="paper $a + b\\ln(cV)$ read as the normalised drag")
    pl.drag_axes(ax)
    lo = t["drag_normalised"][ok].min() / 3
    hi = t["drag_normalised"][ok].max() * 3
    ax.set_ylim(lo, hi)
    ax.set_title(args.title or "drag against speed")
    ax.legend(fontsize=6, loc="upper left", ncol=1, frameon=False)
    pl.save(fig, args.output)


def main():
    pl.standard_cli(draw, __doc__, lambda ap: ap.add_argument(
        "--log-law", action="store_true", help="add the paper's logarithmic plateau"),
        inputs_help="the drag table .csv (and its .h5)")


if __name__ == "__main__":
    main()
