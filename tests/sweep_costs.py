#!/usr/bin/python3
"""The sweep workflow's checks and cost estimate (runs/workflow/sweeps.py): a frictional
run counts FRICTION_COST frictionless particle-steps, the expansion marks the runs of a
`vary` over contact.friction accordingly, and a finished frictional run's measured cost is
brought back to the frictionless figure the estimates start from; an analysis lag that is
not a whole number of sampling intervals is refused when the sweep is read.

    sweep_costs.py GRANUDRAG REPO
"""
import os
import sys
import tempfile

import h5py

repo = sys.argv[2]
sys.path.insert(0, os.path.join(repo, "runs", "workflow"))
import sweeps as sw  # noqa: E402

failures = []


def check(ok, what):
    if not ok:
        failures.append(what)


run = {"N": 1000, "steps": 200, "threads": 1}
check(sw.particle_steps(run) == 2e5, "a frictionless run: N x steps")
check(sw.particle_steps({**run, "frictional": True}) == 2e5 * sw.FRICTION_COST, "a frictional run: x FRICTION_COST")
check(sw.run_minutes({**run, "frictional": True}) > sw.run_minutes(run), "Slurm limits follow the cost")

# yield_drag varies contact.friction over 0 and 0.3: its runs are marked by the value.
e = sw.expand(sw.load(os.path.join(repo, "runs", "sweeps", "yield_drag.yaml"), "small"), repo,
              sw.Resolver(sys.argv[1]), None)
marks = {r["vary"]["contact.friction"]: r["frictional"] for r in e["runs"].values()}
check(marks == {0.0: False, 0.3: True}, f"runs marked frictional by their mu: {marks}")
frictional = [r for r in e["runs"].values() if r["frictional"]]
plain = [r for r in e["runs"].values() if not r["frictional"]]
h_f, _ = sw.core_hours(frictional, [])
h_p, _ = sw.core_hours(plain, [])
check(abs(h_f / h_p - sw.FRICTION_COST) < 1e-9, f"the same runs with friction cost FRICTION_COST more: {h_f / h_p}")

# Two finished run files of the same speed, one frictional: the same frictionless cost
# once the frictional one is divided by FRICTION_COST.
with tempfile.TemporaryDirectory() as d:
    runs_dir = os.path.join(d, "full", "s", "runs")
    os.makedirs(runs_dir)
    for name, mu, sps in (("a", 0.0, 1000.0), ("b", 0.3, 1000.0 / sw.FRICTION_COST)):
        with h5py.File(os.path.join(runs_dir, name + ".h5"), "w") as f:
            f.create_group("run").attrs.update({"steps_per_second": sps, "N": 1000.0, "threads": 1.0})
            f.create_group("parameters").attrs["config"] = f"[contact]\nfriction = {mu}\n"
    costs = sw.measured_costs(d)
    check(len(costs) == 2 and abs(costs[0][1] - costs[1][1]) < 1e-9 * costs[0][1],
          f"measured costs brought to frictionless: {costs}")

# A lag that is not a whole number of sampling intervals is refused when the sweep is
# read (granudrag analyze would refuse it after the runs).
def sweep_with_lag(d, lag, sample_every=20):
    """A one-run sweep sampled every sample_every steps of 0.005 (0.1 time units by
    default) analysed at `lag` (None: no lag given, analyze's default 0.1 applies)."""
    path = os.path.join(d, f"lag{lag}_{sample_every}.yaml")
    given = "" if lag is None else f", lag: {lag}"
    with open(path, "w") as f:
        f.write("cases: [[0.620, 3]]\nF_ex: [0.5]\nseeds: [1]\nthreads: 1\n"
                f"overrides: {{run.dt: 0.005, output.sample_every: {sample_every}, run.duration: 10.0}}\n"
                f"analysis: {{pdf: false, spectrum: false{given}}}\n")
    return sw.expand(sw.load(path, "full"), repo, sw.Resolver(sys.argv[1]), None)


with tempfile.TemporaryDirectory() as d:
    try:
        sweep_with_lag(d, 0.25)
        failures.append("a lag of 2.5 sampling intervals was accepted")
    except sw.SweepError as err:
        check("sampling interval 0.1" in str(err), f"the refusal names the interval: {err}")
    check(len(sweep_with_lag(d, 0.2)["runs"]) == 1, "a lag of two sampling intervals is accepted")
    # No lag given: analyze's default 0.1 is not a multiple of a 0.25 interval either.
    try:
        sweep_with_lag(d, None, sample_every=50)
        failures.append("the default lag 0.1 was accepted with samples every 0.25")
    except sw.SweepError as err:
        check("sampling interval 0.25" in str(err), f"the refusal names the interval: {err}")
    check(len(sweep_with_lag(d, None)["runs"]) == 1, "the default lag with samples every 0.1 is accepted")

for f in failures:
    print("FAIL:", f)
print("sweep costs:", "FAILED" if failures else "ok")
sys.exit(1 if failures else 0)
