"""Fig. 4: the intruder's position x(t) and velocity v_x(t), with the active (hopping)
intervals shaded. Reads an analysis file (granudrag analyze -o, with --segments):
/series/{time, x, vx} and /segments/{start, end}. --window T0 T1 shows that time range
(clamped to the series; the whole series if they do not overlap).

    python/run plots.time_series ANALYSIS.h5 -o FIG.png [--window T0 T1] [--title T]
"""

import numpy as np

from .. import files as gf
from .. import plotting as pl
from ..plotting import plt


def draw(args):
    if len(args.inputs) != 1:
        gf.warn(f"{len(args.inputs)} analysis files given: drawing the first, {args.inputs[0]}")
    path = args.inputs[0]
    s = gf.summary(path)
    ser, _ = gf.group(path, "series", ["time", "x", "vx"])
    t, x, vx = ser["time"], ser["x"], ser["vx"]
    if t.size < 2:
        raise gf.InputError(f"{path}: /series has {t.size} sample(s)")
    try:
        seg, seg_attrs = gf.group(path, "segments", ["start", "end"])
        starts, ends = seg["start"], seg["end"]
    except gf.InputError as e:
        gf.warn(f"no active intervals to shade: {e}")
        starts = ends = np.zeros(0)
        seg_attrs = {}
    t0, t1 = t[0], t[-1]
    if args.window:
        w0, w1 = max(args.window[0], t[0]), min(args.window[1], t[-1])
        if w1 > w0:
            t0, t1 = w0, w1
        else:
            gf.warn(f"window {args.window} outside the series [{t[0]:g}, {t[-1]:g}]: showing all")
    m = (t >= t0) & (t <= t1)
    fig, (a1, a2) = plt.subplots(2, 1, sharex=True, figsize=(6.4, 5.2))
    a1.plot(t[m], x[m], "-", color="C0", lw=0.8)
    a2.plot(t[m], vx[m], "-", color="C3", lw=0.5)
    a2.axhline(0, color="k", lw=0.4)
    V = s.get("V")
    if V is not None:
        a2.axhline(V, color="k", lw=0.6, ls="--", label=f"V = {V:.3g}")
        a2.legend(fontsize=7, loc="upper right", frameon=False)
    n_shaded = 0
    for a, b in zip(starts, ends):
        if b < t0 or a > t1:
            continue
        n_shaded += 1
        for ax in (a1, a2):
            ax.axvspan(max(a, t0), min(b, t1), color="orange", alpha=0.3, lw=0)
    a1.set_ylabel("$x$  [$d$]")
    a2.set_ylabel("$v_x$  [$d\\sqrt{k/m}$]")
    a2.set_xlabel("$t$  [$\\sqrt{m/k}$]")
    a2.set_xlim(t0, t1)
    frac = seg_attrs.get("active_fraction")
    note = f"; {n_shaded} active intervals shaded" + (f" (active fraction {frac:.2f})" if frac is not None else "")
    a1.set_title(args.title or f"$\\varphi$ = {s['phi']:.3f}, D = {s['D']:g}, "
                 f"$F_{{\\rm ex}}$ = {s['F_ex']:g}{note}", fontsize=9)
    pl.save(fig, args.output)


def main():
    pl.standard_cli(draw, __doc__, lambda ap: ap.add_argument(
        "--window", nargs=2, type=float, metavar=("T0", "T1")))


if __name__ == "__main__":
    main()
