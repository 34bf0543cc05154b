"""The power spectral density of the intruder's velocity v_x(t) (Welch), one curve per
analysis file (granudrag analyze -o, with --spectrum: /spectrum/{frequency, psd}),
labelled by F_ex, on log-log axes. Stick-slip motion puts its weight at low frequency.

    python/run plots.spectrum ANALYSIS.h5... -o FIG.png [--title T]
"""

from .. import files as gf
from .. import plotting as pl
from ..plotting import plt


def draw(args):
    items = gf.each_with(args.inputs, "spectrum", ["frequency", "psd"])
    items.sort(key=lambda it: (it[1]["phi"], it[1]["D"], it[1]["F_ex"]))
    fig, ax = plt.subplots(figsize=(6.4, 4.8))
    for i, (path, s, d, a) in enumerate(items):
        f, p = d["frequency"], d["psd"]
        m = (f > 0) & (p > 0)
        if not m.any():
            gf.warn(f"{path}: empty spectrum, skipped")
            continue
        c = plt.cm.viridis(0.9 * i / max(1, len(items) - 1))
        seg = a.get("segment_length")
        ax.loglog(f[m], p[m], "-", color=c, lw=0.9,
                  label=f"$F_{{\\rm ex}}$ = {s['F_ex']:g} ($\\varphi$ = {s['phi']:.3f}, D = {s['D']:g})"
                  + (f", segments of {seg:g}" if seg else ""))
    ax.set_xlabel("frequency $f$  [$\\sqrt{k/m}$]")
    ax.set_ylabel("PSD of $v_x$  [$d^2 k/m$ per unit $f$]")
    ax.set_title(args.title or "velocity spectrum of the intruder")
    ax.legend(fontsize=7, frameon=False)
    pl.save(fig, args.output)


def main():
    pl.standard_cli(draw, __doc__)


if __name__ == "__main__":
    main()
