"""Fig. 5: the distribution P(dx) of the intruder's displacement over the lag (0.1 time
units in the paper), one panel per analysis file (granudrag analyze -o, with --pdf:
/pdf/{bin_edges, density, gaussian} and its attributes lag, skewness, excess_kurtosis),
ordered by F_ex, with the Gaussian of the same mean and variance (dashed), on a log
density axis.

    python/run plots.displacement_pdf ANALYSIS.h5... -o FIG.png [--linear] [--title T]
"""

import numpy as np
from matplotlib.ticker import MaxNLocator

from .. import files as gf
from .. import plotting as pl
from ..plotting import plt


def draw(args):
    items = gf.each_with(args.inputs, "pdf", ["bin_edges", "density", "gaussian"])
    items.sort(key=lambda it: (it[1]["F_ex"], it[0]))
    n = len(items)
    fig, axes = plt.subplots(1, n, figsize=(3.2 * n, 3.4), squeeze=False)
    for k, (ax, (path, s, d, a)) in enumerate(zip(axes[0], items)):
        e, p, g = d["bin_edges"], d["density"], d["gaussian"]
        if e.size != p.size + 1 or g.size != p.size:
            gf.warn(f"{path}: /pdf has {e.size} edges for {p.size} bins; skipped")
            continue
        c = 0.5 * (e[1:] + e[:-1])
        ax.step(c, np.where(p > 0, p, np.nan), where="mid", color="C0", lw=1, label="$P(\\Delta x)$")
        ax.plot(c, np.where(g > 0, g, np.nan), "--", color="C3", lw=1, label="Gaussian")
        if not args.linear:
            ax.set_yscale("log")
            pos = p[p > 0]
            if pos.size:
                ax.set_ylim(pos.min() / 3, pos.max() * 3)
        ax.xaxis.set_major_locator(MaxNLocator(4))
        ax.ticklabel_format(axis="x", style="sci", scilimits=(-2, 3))
        lag = a.get("lag")
        ax.set_xlabel("$\\Delta x$  [$d$]" + (f" over $\\Delta t$ = {lag:g}" if lag else ""))
        if k == 0:
            ax.set_ylabel("$P(\\Delta x)$")
        txt = []
        for key, name in (("skewness", "skewness"), ("excess_kurtosis", "excess kurtosis")):
            if key in a:
                err = a.get(f"{key}_err")
                txt.append(f"{name} {a[key]:.3g}" + (f" $\\pm$ {err:.2g}" if err is not None else ""))
        if txt:
            ax.text(0.03, 0.97, "\n".join(txt), transform=ax.transAxes, va="top", fontsize=7)
        ax.set_title(f"({chr(97 + k)}) $F_{{\\rm ex}}$ = {s['F_ex']:g}", fontsize=9)
        if k == n - 1:
            ax.legend(fontsize=7, frameon=False, loc="upper right")
    s0 = items[0][1]
    fig.suptitle(args.title or f"displacement distributions, $\\varphi$ = {s0['phi']:.3f}, D = {s0['D']:g}",
                 fontsize=10)
    fig.tight_layout()
    pl.save(fig, args.output)


def main():
    pl.standard_cli(draw, __doc__, lambda ap: ap.add_argument(
        "--linear", action="store_true", help="a linear density axis"))


if __name__ == "__main__":
    main()
