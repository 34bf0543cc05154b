"""granudrag_tools.validation.dt_check: V against the time step (validation item 6).

    python/run validation.dt_check GRANUDRAG RUNS_DIR [--csv OUT.csv] [--png OUT.png]

RUNS_DIR holds the finished runs of runs/sweeps/validation_dt.yaml (OUTDIR/full/
validation_dt/runs). Each run is summarised by `granudrag analyze --json` (V in the
packing's frame, its block error); runs of one (phi, D, F_ex) differ only in run.dt and
start from the same packing. A dt passes when its V agrees with that of dt = 1e-3 within
two combined errors; the table says which, and the largest dt for which every point passes.
With --keep OLD.csv the points of an earlier table that RUNS_DIR has no run of are kept
(a partial rerun, e.g. only the plateau point's runs on a fresh machine).
"""
import argparse
import csv
import glob
import os
import sys

import h5py
import numpy as np

from .. import plotting as pl

from .. import files as gf


def summary(gd, path):
    s = gf.analyze_json(gd, path)
    with h5py.File(path, "r") as f:
        cfg = gf.run_config(f)
    s["dt"] = float(cfg["run"]["dt"])
    s["path"] = path
    return s


def kept_rows(path, new_points):
    """The rows of an earlier table for the points not in new_points."""
    text = {"passes"}
    out = []
    with open(path, newline="") as f:
        for r in csv.DictReader(f):
            r = {k: (v if k in text else float(v)) for k, v in r.items()}
            if (r["phi"], r["D"], r["F_ex"]) not in new_points:
                out.append(r)
    return out


def at_reference_dt(rows):
    """The row at dt = 1e-3 of one point's rows, or None."""
    return next((r for r in rows if abs(r["dt"] - 1e-3) < 1e-12), None)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("granudrag")
    ap.add_argument("runs")
    ap.add_argument("--csv", default="")
    ap.add_argument("--png", default="")
    ap.add_argument("--keep", default="", help="an earlier dt_check.csv whose other points stay")
    a = ap.parse_args()
    runs = [summary(a.granudrag, p) for p in sorted(glob.glob(os.path.join(a.runs, "*.h5")))]
    if not runs:
        sys.exit(f"dt_check.py: no run files in {a.runs}")
    points = {}
    for r in runs:
        points.setdefault((r["phi"], r["D"], r["F_ex"]), []).append(r)
    rows = []
    for key in sorted(points):
        rs = sorted(points[key], key=lambda r: r["dt"])
        ref = at_reference_dt(rs)
        for r in rs:
            z = float("nan")
            if ref is not None:
                z = (r["V"] - ref["V"]) / np.hypot(r["V_err"], ref["V_err"])
            rows.append({"phi": key[0], "D": key[1], "F_ex": key[2], "dt": r["dt"], "V": r["V"],
                         "V_err": r["V_err"], "V_lab": r["V_lab"],
                         "steady_from_time": r["steady_from_time"],
                         "duration": r["steps"] * r["dt"], "steps_per_second": r["steps_per_second"],
                         "sigmas_from_dt_1e-3": z,
                         "passes": "yes" if abs(z) < 2 else ("no" if z == z else "?")})
    if a.keep:
        rows += kept_rows(a.keep, set(points))
        rows.sort(key=lambda r: (r["phi"], r["D"], r["F_ex"], r["dt"]))
    groups = {}
    for r in rows:
        groups.setdefault((r["phi"], r["D"], r["F_ex"]), []).append(r)
    for r in rows:
        print(f"phi {r['phi']:.3f} D {r['D']:g} F {r['F_ex']:<7g} dt {r['dt']:<6g} V {r['V']:.5f} +- {r['V_err']:.5f}"
              f"  {r['sigmas_from_dt_1e-3']:+.2f} sigma  {r['steps_per_second']:.0f} steps/s")
    dts = sorted({r["dt"] for r in rows})
    ok = [dt for dt in dts if all(r["passes"] == "yes" for r in rows if r["dt"] == dt)
          and len([r for r in rows if r["dt"] == dt]) == len(groups)]
    print("dt passing at every point:", ", ".join(f"{d:g}" for d in ok) or "none")
    if a.csv:
        gf.write_csv(a.csv, rows)
    if a.png:
        # V / V_ref where the reference moves; where it is at rest (V within 3 errors of 0,
        # the arrested plateau point) a ratio means nothing: V itself, in its own panel.
        refs = {k: at_reference_dt(sel) or sel[0] for k, sel in groups.items()}
        still = {k for k, ref in refs.items() if abs(ref["V"]) < 3 * ref["V_err"]}
        fig, axes = pl.plt.subplots(1, 2 if still else 1, figsize=(10.0 if still else 6.0, 4.0), squeeze=False)
        for key, sel in sorted(groups.items()):
            ref = refs[key]
            x = np.array([r["dt"] for r in sel])
            label = f"phi {key[0]:.3f}, D {key[1]:g}, F_ex {key[2]:g}"
            if key in still:
                axes[0][1].errorbar(x, [r["V"] for r in sel], yerr=[r["V_err"] for r in sel], marker="o",
                                    capsize=3, label=label)
                continue
            y = np.array([r["V"] / ref["V"] for r in sel])
            e = np.array([r["V_err"] / ref["V"] for r in sel])
            axes[0][0].errorbar(x, y, yerr=e, marker="o", capsize=3, label=f"{label} (V = {ref['V']:.3g})")
        axes[0][0].axhline(1.0, color="0.5", lw=0.8)
        axes[0][0].set_ylabel("V / V at dt 0.001 (else the smallest dt)")
        axes[0][0].set_title("Steady V against the time step (packing's frame)")
        if still:
            axes[0][1].axhline(0.0, color="0.5", lw=0.8)
            axes[0][1].set_ylabel("V (packing's frame)")
            axes[0][1].set_title("Where the reference run is at rest: V itself")
        for ax in axes[0]:
            ax.set_xscale("log")
            ax.set_xlabel("time step dt")
            if ax.get_legend_handles_labels()[0]:
                ax.legend(fontsize=7)
        pl.save(fig, a.png)


if __name__ == "__main__":
    main()
