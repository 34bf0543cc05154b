"""runs/validation/vlib.py: what the validation scripts share: a run's summary from
`granudrag analyze --json`, CSV tables, and the steady velocity of a track computed the
same way for every code the validation compares (granudrag's own estimator is in
src/analysis; this one reads plain arrays so that LAMMPS's output goes through the
identical arithmetic).

steady_v(t, x, t_from): V = (x(t_end) - x(t_from)) / (t_end - t_from), the mean of the
interval velocities after t_from, with its error by block averaging (Flyvbjerg-Petersen:
the interval velocities are averaged in pairs repeatedly; the error estimate of the mean at
each level rises to a plateau when the blocks outlast the correlation time; the largest
estimate among the levels with at least 32 blocks is taken, which is the plateau or, for a
series too short to reach it, a lower bound that says so).
"""
import csv
import json
import subprocess

import numpy as np


def analyze_json(granudrag, path):
    """`granudrag analyze PATH --json` as a dict."""
    out = subprocess.run([granudrag, "analyze", path, "--json"], capture_output=True, text=True, check=True)
    return json.loads(out.stdout)


def write_csv(path, rows):
    """Rows (dicts with the same keys) as CSV, floats with 6 significant digits."""
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        for r in rows:
            w.writerow({k: (f"{v:.6g}" if isinstance(v, float) else v) for k, v in r.items()})
    print(f"wrote {path}")


def block_error(u):
    u = np.asarray(u, dtype=float)
    best, converged = 0.0, False
    prev = None
    while len(u) >= 32:
        n = len(u)
        e = np.std(u, ddof=1) / np.sqrt(n)
        if prev is not None and e <= prev * 1.05 and e >= prev * 0.95:
            converged = True
        best = max(best, e)
        prev = e
        u = 0.5 * (u[: n // 2 * 2 : 2] + u[1 : n // 2 * 2 : 2])
    return best, converged


def steady_v(t, x, t_from):
    t, x = np.asarray(t, float), np.asarray(x, float)
    keep = t >= t_from
    t, x = t[keep], x[keep]
    u = np.diff(x) / np.diff(t)
    err, converged = block_error(u)
    return float(np.mean(u)), err, converged
