"""granudrag_tools.validation.transients: how far the intruder travels before its V is steady
(validation item 8). For each run: the steady state's start as the analysis finds it
(MSER-5, `steady_from_time`), the intruder's travel relative to the grains' centre of mass
up to then, in grain diameters, and V in windows of a tenth of the run (to see the
approach: an overshoot, a slow creep).

    python/run validation.transients GRANUDRAG RUN.h5... [--csv OUT.csv]
"""
import argparse
import os

import h5py
import numpy as np

from .. import files as gf


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("granudrag")
    ap.add_argument("runs", nargs="+")
    ap.add_argument("--csv", default="")
    a = ap.parse_args()
    rows = []
    for p in a.runs:
        s = gf.analyze_json(a.granudrag, p)
        with h5py.File(p, "r") as f:
            t = f["observables/intruder/position/time"][:]
            x = f["observables/intruder/position/value"][:, 0]
            xg = f["observables/grains/center_of_mass/position/value"][:, 0]
        r = x - xg
        i0 = int(np.searchsorted(t, s["steady_from_time"]))
        edges = np.linspace(t[0], t[-1], 11)
        win = [(r[np.searchsorted(t, b)] - r[np.searchsorted(t, a_)]) / (b - a_) for a_, b in zip(edges[:-2], edges[1:-1])]
        rows.append({"phi": s["phi"], "D": s["D"], "F_ex": s["F_ex"], "V": s["V"], "V_err": s["V_err"],
                     "duration": float(t[-1]), "steady_from_time": s["steady_from_time"],
                     "travel_before_steady": float(r[i0] - r[0]), "travel_total": float(r[-1] - r[0]),
                     "V_first_tenth": float(win[0]), "V_max_tenth": float(max(win)),
                     "run": os.path.basename(p)})
        q = rows[-1]
        print(f"phi {q['phi']:.3f} D {q['D']:g} F {q['F_ex']:<7g}: steady from t = {q['steady_from_time']:.0f} after "
              f"{q['travel_before_steady']:.1f} d of {q['travel_total']:.1f}; V {q['V']:.4g}, first tenth "
              f"{q['V_first_tenth']:.4g}, largest tenth {q['V_max_tenth']:.4g}")
    if a.csv and rows:
        gf.write_csv(a.csv, rows)


if __name__ == "__main__":
    main()
