"""granudrag_tools.validation.protocol: the plain drive against the momentum-conserving one
(runs/sweeps/validation_protocol.yaml). For each force, V (packing's frame) and V_lab of
both drives, their difference in combined errors, and the difference expected in
principle: the plain drive at F_ex is the counterforce drive at F_ex N / (N + m0), so
V_plain / V_counter = (N / (N + m0))^(-1/p) with p the local exponent of F(V) (taken as
the measured one between neighbouring forces, 1 to 2 here).

    python/run validation.protocol GRANUDRAG RUNS_DIR [--csv OUT.csv]
"""
import argparse
import glob
import os

import h5py
import numpy as np

from .. import files as gf


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("granudrag")
    ap.add_argument("runs")
    ap.add_argument("--csv", default="")
    a = ap.parse_args()
    by = {}
    for p in sorted(glob.glob(os.path.join(a.runs, "*.h5"))):
        s = gf.analyze_json(a.granudrag, p)
        with h5py.File(p, "r") as f:
            cf = bool(gf.run_config(f)["drive"].get("counterforce", False))
        by.setdefault(s["F_ex"], {})[cf] = s
    rows = []
    for F in sorted(by):
        if len(by[F]) != 2:
            continue
        pl_, ct = by[F][False], by[F][True]
        n, D = pl_["N"], pl_["D"]
        m0 = D ** 3
        z = (pl_["V"] - ct["V"]) / np.hypot(pl_["V_err"], ct["V_err"])
        rows.append({"phi": pl_["phi"], "D": D, "F_ex": F, "V_plain": pl_["V"], "V_plain_err": pl_["V_err"],
                     "V_lab_plain": pl_["V_lab"], "V_counter": ct["V"], "V_counter_err": ct["V_err"],
                     "V_lab_counter": ct["V_lab"], "difference_sigmas": z,
                     "force_ratio_in_principle": n / (n + m0)})
    for r in rows:
        print(f"F_ex {r['F_ex']:g}: plain V {r['V_plain']:.5f} +- {r['V_plain_err']:.5f} (lab {r['V_lab_plain']:.5f}); "
              f"counterforce V {r['V_counter']:.5f} +- {r['V_counter_err']:.5f} (lab {r['V_lab_counter']:.5f}); "
              f"{r['difference_sigmas']:+.2f} sigma")
    if a.csv and rows:
        gf.write_csv(a.csv, rows)


if __name__ == "__main__":
    main()
