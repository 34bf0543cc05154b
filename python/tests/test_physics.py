"""The formulas of granudrag_tools.physics against the C++ that computes the same
quantities: the grain count (granudrag pack's N), the normaliser, the restitution and the
two model laws (the drag table's columns), and against closed forms."""
import math
import re
import subprocess

import numpy as np
import pytest

from granudrag_tools import files, physics


# (phi, D, R, Lx): the paper's table at R 7.5 and 15, a small system, the paper's own N 13,055.
CASES = [(0.55, 5, 7.5, 60), (0.635, 1, 7.5, 60), (0.645, 5, 7.5, 60), (0.6487, 5, 7.5, 60),
         (0.635, 10, 15, 120), (0.6, 2, 4, 12)]


@pytest.mark.parametrize("phi,D,R,Lx", CASES)
def test_grain_count_is_the_binarys(granudrag, tmp_path, phi, D, R, Lx):
    # One FIRE iteration: pack prints N before it minimises.
    out = subprocess.run([granudrag, "pack", files.REPO + "/tests/data/small_run.toml", "-o", str(tmp_path / "p.h5"),
                          "--force", "--set", f"system.phi={phi}", "--set", f"system.intruder_diameter={D}",
                          "--set", f"system.radius={R}", "--set", f"system.length={Lx}",
                          "--set", "packing.max_iterations=1", "--set", "run.threads=1"],
                         capture_output=True, text=True, check=True).stdout
    N = int(re.search(r"N = (\d+) grains", out).group(1))
    assert physics.grain_count(phi, D, R, Lx) == N


def test_grain_count_matches_the_papers_table():
    # The rows of the paper's Table 1 that its formula reproduces (docs/MODEL.md: errata).
    assert physics.grain_count(0.635, 1, 7.5, 60) == 12858
    assert physics.grain_count(0.6487, 5, 7.5, 60) == 13055


def test_normaliser_and_models_are_the_drag_tables(small_run):
    t = files.rows(str(small_run["table"]))[0]
    phi, D, F, V = float(t["phi"]), float(t["D"]), float(t["F_ex"]), float(t["V"])
    zeta, e, e_in = float(t["zeta"]), float(t["restitution"]), float(t["restitution_intruder"])
    assert (phi, D) == (0.6, 2.0)
    rel = 1e-5  # the CSV's 6-7 significant digits
    assert F / physics.normaliser(phi, D) == pytest.approx(float(t["drag_normalised"]), rel=rel)
    assert physics.collision_model(V, phi, D, e) == pytest.approx(float(t["collision_model_F"]), rel=rel)
    assert physics.linear_law(V, phi, D, zeta, e) == pytest.approx(float(t["linear_law_F"]), rel=rel)
    assert physics.linear_law(V, phi, D, zeta, e_in) == pytest.approx(float(t["linear_law_F_intruder_e"]), rel=rel)
    # The grain pair's e (reduced mass 1/2) and the intruder-grain pair's (m_r = 8/9 at D 2).
    assert physics.restitution(zeta, 0.5) == pytest.approx(e, rel=rel)
    assert physics.restitution(zeta, physics.mass_ratio(D)) == pytest.approx(e_in, rel=rel)


def test_closed_forms():
    assert physics.mass_ratio(1.0) == 0.5
    assert physics.normaliser(0.635, 1.0) == pytest.approx(0.5 * 4 * 0.635)
    # zeta 0.1, grain pair: e = 0.80 (the paper's); zeta 1: 0.043; overdamped at 10.
    assert physics.restitution(0.1) == pytest.approx(0.80, abs=0.005)
    assert physics.restitution(1.0) == pytest.approx(0.043, abs=0.001)
    assert physics.restitution(10.0) == 0.0
    # The log law at V = 0.01: 0.021 + 0.002 ln(0.008) = 0.01134.
    assert physics.log_law(0.01) == pytest.approx(0.021 + 0.002 * math.log(0.008))


def test_moving_criterion():
    assert physics.moving(0.01, 0.001)
    assert not physics.moving(0.01, 0.004)          # under 3 errors
    assert not physics.moving(5e-4, 1e-6)           # slower than REST_SPEED


def test_model_of_columns_and_variant():
    assert physics.model_of({"variant": 'contact.friction=0.3 system.wall="bumpy"'}) == \
        {"mu": 0.3, "wall": "bumpy", "g": 0.0}
    assert physics.model_of({"variant": "drive.gravity=[0.0, 0.0, -0.5]"})["g"] == pytest.approx(0.5)
    assert physics.model_of({"variant": ""}) == {"mu": 0.0, "wall": "smooth", "g": 0.0}


def test_steady_v_of_a_uniform_track():
    t = np.arange(0.0, 100.0, 0.1)
    rng = np.random.default_rng(1)
    x = 0.02 * t + rng.normal(0.0, 1e-3, t.size)
    V, err, _ = physics.steady_v(t, x, 10.0)
    assert V == pytest.approx(0.02, abs=5 * err)
    assert 0 < err < 1e-3


def test_model_of_prefers_the_tables_columns():
    row = {"friction": "0.3", "wall": "bumpy", "gravity": "0.001", "variant": "contact.friction=0.1"}
    assert physics.model_of(row) == {"mu": 0.3, "wall": "bumpy", "g": 0.001}
