"""granudrag_tools.validation.plateau ANALYSIS.h5... --csv OUT.csv

The plateau study's per-run table (docs/validation/VALIDATION.md, items 2 and 4): for each
analysis file (granudrag analyze -o) of the phi 0.635, D 1 sweep, F_ex, V and V_lab with
errors, the lab speed the packing's drift alone would give (an intruder stuck in the
packing), <F_c>, the skewness and excess kurtosis of P(dx) at the lag with their errors, and
the stick-slip intervals (count, active fraction, mean duration), sorted by F_ex and seed."""
import argparse
import csv
import os
import re

import h5py

COLUMNS = ["F_ex", "seed", "V", "V_err", "V_lab", "V_lab_err", "V_lab_drift", "F_c", "travel", "lag", "skewness",
           "skewness_err", "excess_kurtosis", "excess_kurtosis_err", "intervals", "active_fraction",
           "mean_duration"]


def row(path: str) -> dict:
    with h5py.File(path, "r") as f:
        s, p, g = f["summary"].attrs, f["pdf"].attrs, f["segments"].attrs
        t, x = f["series/time"][:], f["series/x"][:]
        # The lab speed of an intruder that only rides with the packing: the plain drive
        # accelerates everything at F_ex / (N + m0) from rest, averaged over the window.
        D = s["D"]
        drift = s["F_ex"] / (s["N"] + D ** 3) * 0.5 * (t[0] + t[-1])
        m = re.search(r"_s(\d+)", os.path.basename(path))  # the workflow's names: ..._F{F}_s{seed}.h5
        return {"F_ex": s["F_ex"], "seed": int(m.group(1)) if m else 0, "V": s["V"], "V_err": s["V_err"],
                "V_lab": s["V_lab"], "V_lab_err": s["V_lab_err"], "V_lab_drift": drift, "F_c": s["F_c"], "travel": x[-1] - x[0],
                "lag": p["lag"], "skewness": p["skewness"], "skewness_err": p["skewness_err"],
                "excess_kurtosis": p["excess_kurtosis"], "excess_kurtosis_err": p["excess_kurtosis_err"],
                "intervals": int(g["count"]), "active_fraction": g["active_fraction"],
                "mean_duration": g["mean_duration"]}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("analyses", nargs="+")
    ap.add_argument("--csv", required=True)
    a = ap.parse_args()
    rows = sorted((row(p) for p in a.analyses), key=lambda r: (r["F_ex"], r["seed"]))
    with open(a.csv, "w", newline="") as out:
        w = csv.DictWriter(out, fieldnames=COLUMNS)
        w.writeheader()
        for r in rows:
            w.writerow({k: (f"{v:.6g}" if isinstance(v, float) else v) for k, v in r.items()})
    print(f"{len(rows)} runs -> {a.csv}")


if __name__ == "__main__":
    main()
