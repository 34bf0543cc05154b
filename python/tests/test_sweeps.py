"""granudrag_tools.sweeps: the expansion of a sweep file into packings and runs, the cost
estimate with friction (a frictional run counts FRICTION_COST frictionless
particle-steps, and a finished frictional run's measured cost is brought back to the
frictionless figure the estimates start from), and the refusals made when a sweep is read."""
import os

import h5py
import pytest

from granudrag_tools import files, physics, sweeps as sw

SWEEPS = os.path.join(files.REPO, "runs", "sweeps")


def expand(granudrag, path, scale="full"):
    return sw.expand(sw.load(path, scale), files.REPO, sw.Resolver(granudrag), None)


def test_particle_steps_and_minutes():
    run = {"N": 1000, "steps": 200, "threads": 1}
    assert sw.particle_steps(run) == 2e5
    assert sw.particle_steps({**run, "frictional": True}) == 2e5 * sw.FRICTION_COST
    assert sw.run_minutes({**run, "frictional": True}) > sw.run_minutes(run)


def test_expansion_of_forces_seeds_and_lengths(granudrag):
    # readings_yield_bumpy: 2 cases x 4 normalised forces x 3 seeds, 5,000 t.u. up to
    # F_norm 0.003, 2,000 above; the packings shared by the forces of a (case, seed).
    e = expand(granudrag, os.path.join(SWEEPS, "readings_yield_bumpy.yaml"))
    runs = list(e["runs"].values())
    assert len(runs) == 24 and len(e["packs"]) == 6
    for r in runs:
        Fn = r["F_ex"] / physics.normaliser(r["phi"], r["D"])
        assert Fn == pytest.approx(min((0.001, 0.003, 0.01, 0.02), key=lambda f: abs(f - Fn)), rel=5e-3)
        assert r["steps"] == round((5000.0 if Fn <= 0.0031 else 2000.0) / 0.005)
        assert r["N"] == physics.grain_count(r["phi"], r["D"], 7.5, 60)


def test_friction_marks_and_costs(granudrag):
    # yield_drag varies contact.friction over 0 and 0.3: its runs are marked by the value.
    e = expand(granudrag, os.path.join(SWEEPS, "yield_drag.yaml"), "small")
    marks = {r["vary"]["contact.friction"]: r["frictional"] for r in e["runs"].values()}
    assert marks == {0.0: False, 0.3: True}
    frictional = [r for r in e["runs"].values() if r["frictional"]]
    plain = [r for r in e["runs"].values() if not r["frictional"]]
    h_f, _ = sw.core_hours(frictional, [])
    h_p, _ = sw.core_hours(plain, [])
    assert h_f / h_p == pytest.approx(sw.FRICTION_COST, rel=1e-9)


def test_measured_costs_are_brought_to_frictionless(tmp_path):
    # Two finished run files of the same speed, one frictional: the same frictionless cost
    # once the frictional one is divided by FRICTION_COST.
    runs_dir = tmp_path / "full" / "s" / "runs"
    runs_dir.mkdir(parents=True)
    for name, mu, sps in (("a", 0.0, 1000.0), ("b", 0.3, 1000.0 / sw.FRICTION_COST)):
        with h5py.File(runs_dir / (name + ".h5"), "w") as f:
            f.create_group("run").attrs.update({"steps_per_second": sps, "N": 1000.0, "threads": 1.0})
            f.create_group("parameters").attrs["config"] = f"[contact]\nfriction = {mu}\n"
    costs = sw.measured_costs(str(tmp_path))
    assert len(costs) == 2 and costs[0][1] == pytest.approx(costs[1][1], rel=1e-9)


def sweep_with_lag(granudrag, d, lag, sample_every=20):
    """A one-run sweep sampled every sample_every steps of 0.005 (0.1 time units by
    default) analysed at `lag` (None: no lag given, analyze's default 0.1 applies)."""
    path = os.path.join(d, f"lag{lag}_{sample_every}.yaml")
    given = "" if lag is None else f", lag: {lag}"
    with open(path, "w") as f:
        f.write("cases: [[0.620, 3]]\nF_ex: [0.5]\nseeds: [1]\nthreads: 1\n"
                f"overrides: {{run.dt: 0.005, output.sample_every: {sample_every}, run.duration: 10.0}}\n"
                f"analysis: {{pdf: false, spectrum: false{given}}}\n")
    return expand(granudrag, path)


def test_lag_must_be_whole_sampling_intervals(granudrag, tmp_path):
    # Refused when the sweep is read (granudrag analyze would refuse it after the runs).
    with pytest.raises(sw.SweepError, match="sampling interval 0.1"):
        sweep_with_lag(granudrag, tmp_path, 0.25)
    assert len(sweep_with_lag(granudrag, tmp_path, 0.2)["runs"]) == 1
    # No lag given: analyze's default 0.1 is not a multiple of a 0.25 interval either.
    with pytest.raises(sw.SweepError, match="sampling interval 0.25"):
        sweep_with_lag(granudrag, tmp_path, None, sample_every=50)
    assert len(sweep_with_lag(granudrag, tmp_path, None)["runs"]) == 1


def test_every_committed_sweep_expands(granudrag):
    for name in sorted(os.listdir(SWEEPS)):
        if name.endswith(".yaml"):
            e = expand(granudrag, os.path.join(SWEEPS, name))
            assert e["runs"], name
