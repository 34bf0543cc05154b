"""Fig. 7: the drag against V for several viscous coefficients zeta (0.1, 1, 10), each
with its linear law F = zeta / (1 - e) (m_r / m) (D + d)^2 phi V (dashed, e the
intruder-grain restitution of that zeta), the drag normalised by m_r (D + 1)^2 phi.
Reads the drag table (granudrag drag-table --allow-mixed: CSV).

    python/run plots.zeta TABLE.csv [TABLE.h5] -o FIG.png [--title T]
"""

import numpy as np

from .. import files as gf
from .. import plotting as pl
from ..plotting import plt


def draw(args):
    csv, _ = gf.split_inputs(args.inputs)
    t = gf.table(csv, ["phi", "D", "V", "V_err", "drag_normalised", "restitution", "zeta"])
    ok = (t["V"] > 0) & (t["drag_normalised"] > 0)
    if not ok.any():
        raise gf.InputError(f"{csv}: no row with V > 0 to plot")
    if not ok.all():
        gf.warn(f"{int((~ok).sum())} row(s) with V <= 0 left out of the log-log plot")
    zetas = sorted(set(t["zeta"][ok]))
    if len(zetas) < 2:
        gf.warn(f"the table holds one zeta only ({zetas[0]:g}): is it the zeta sweep?")
    fig, ax = plt.subplots(figsize=(6.4, 4.8))
    cases = sorted({(p, d) for p, d in zip(t["phi"][ok], t["D"][ok])})
    marker = {case: "osD^v"[k % 5] for k, case in enumerate(cases)}  # colour: zeta; marker: case
    for i, z in enumerate(zetas):
        c = plt.cm.plasma(0.1 + 0.75 * i / max(1, len(zetas) - 1))
        for (phi, D) in cases:
            m = ok & (t["zeta"] == z) & (t["phi"] == phi) & (t["D"] == D)
            if not m.any():
                continue
            o = np.argsort(t["V"][m])
            V, F, e = t["V"][m][o], t["drag_normalised"][m][o], float(np.mean(t["restitution"][m]))
            ax.errorbar(V, F, xerr=t["V_err"][m][o], fmt=marker[(phi, D)], mfc="none", ms=5, color=c, capsize=2,
                        lw=0.8, label=f"$\\zeta$ = {z:g} (e = {e:.3f}), $\\varphi$ = {phi:.3f}, D = {D:g}")
            Vl = np.geomspace(V.min() / 2, V.max() * 2, 50)
            if e < 1:
                ax.plot(Vl, z / (1 - e) * Vl, "--", color=c, lw=1)
    ax.plot([], [], "--", color="grey", label="linear law $\\zeta V / (1-e)$")
    pl.drag_axes(ax)
    ax.set_title(args.title or "drag for several dissipation rates $\\zeta$")
    ax.legend(fontsize=7, frameon=False)
    pl.save(fig, args.output)


def main():
    pl.standard_cli(draw, __doc__)


if __name__ == "__main__":
    main()
