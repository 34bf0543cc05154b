"""Fig. 6: (a) the skewness k3 / k2^(3/2) and (b) the excess kurtosis k4 / k2^2 - 3 of
P(dx) against F_drag = F_ex (the paper's printed definitions are garbled; these are the
standard ones, 0 for a Gaussian). Reads analysis files (granudrag analyze -o, with
--pdf: the attributes of /pdf); the runs of one (phi, D, F_ex) (seeds) are averaged,
with the standard error over seeds as error bar, or the run's own block-jackknife error
for a single seed.

    python/run plots.moments ANALYSIS.h5... -o FIG.png [--title T]
"""
from collections import defaultdict

import numpy as np

from .. import files as gf
from .. import plotting as pl
from ..plotting import plt


def draw(args):
    items = gf.each_with(args.inputs, "pdf", [])
    groups = defaultdict(list)
    for path, s, _, a in items:
        if "skewness" not in a or "excess_kurtosis" not in a:
            gf.warn(f"{path}: /pdf lacks the skewness or excess_kurtosis attribute; skipped")
            continue
        groups[(s["phi"], s["D"])].append((s["F_ex"], a))
    if not groups:
        raise gf.InputError("no input has the moments of P(dx) (attributes of /pdf); " + gf.ANALYZE_HINT)
    fig, (a1, a2) = plt.subplots(2, 1, sharex=True, figsize=(6.0, 5.6))
    for i, ((phi, D), rows) in enumerate(sorted(groups.items())):
        c = f"C{i}"
        byF = defaultdict(list)
        for F, a in rows:
            byF[F].append(a)
        Fs = np.array(sorted(byF))
        for ax, key in ((a1, "skewness"), (a2, "excess_kurtosis")):
            mean, err = [], []
            for F in Fs:
                v = np.array([a[key] for a in byF[F]], float)
                mean.append(v.mean())
                if v.size > 1:
                    err.append(v.std(ddof=1) / np.sqrt(v.size))
                else:
                    err.append(float(byF[F][0].get(f"{key}_err", np.nan)))
            ax.errorbar(Fs, mean, yerr=np.nan_to_num(err), fmt="o-", ms=4, lw=0.8, capsize=2, color=c,
                        mfc="none", label=f"$\\varphi$ = {phi:.3f}, D = {D:g} ({len(rows)} runs)")
    for ax in (a1, a2):
        ax.axhline(0, color="k", lw=0.5)
        ax.set_xscale("log")
    a1.set_ylabel("skewness")
    a2.set_ylabel("excess kurtosis")
    a2.set_xlabel("$F_{\\rm drag} = F_{\\rm ex}$  [$kd$]")
    a1.text(0.01, 0.95, "(a)", transform=a1.transAxes, va="top")
    a2.text(0.01, 0.95, "(b)", transform=a2.transAxes, va="top")
    a1.legend(fontsize=7, frameon=False)
    a1.set_title(args.title or "skewness and excess kurtosis of $P(\\Delta x)$", fontsize=10)
    pl.save(fig, args.output)


def main():
    pl.standard_cli(draw, __doc__)


if __name__ == "__main__":
    main()
