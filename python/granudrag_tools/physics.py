"""granudrag_tools.physics: the formulas the tools share, in the code's units (grain
diameter d, grain mass m and spring constant k all 1; docs/MODEL.md). Each is written
once here; the C++ computes the same quantities (src/setup/packing.cpp: the grain count,
src/analysis/models.cpp: the normaliser and the model laws), and tests/test_physics.py
checks the two against each other.
"""
from __future__ import annotations

import math
import re

import numpy as np

# The paper's logarithmic plateau for D = 1 near jamming: F = a + b ln(c V) over
# 10^-2.5 <= V <= 10^-1.5 (docs/MODEL.md: its F is read as the raw or the normalised drag).
LOG_LAW = {"a": 0.021, "b": 0.0020, "c": 0.80, "V_min": 10**-2.5, "V_max": 10**-1.5}
# The grain-grain restitution at zeta 0.1 that the paper's model formulas use.
E_PAPER = 0.80
# An intruder "at rest": slower than one grain diameter in 1,000 time units (the yield
# runs' length), or not 3 errors above zero.
REST_SPEED = 1e-3


def mass_ratio(D: float) -> float:
    """m_r / m = m0 / (m0 + m) with m0 = D^3: the intruder-grain reduced mass."""
    return D**3 / (D**3 + 1.0)


def normaliser(phi: float, D: float) -> float:
    """m_r (D + d)^2 phi: the drag axis of the paper's Figs. 2, 3 and 7."""
    return mass_ratio(D) * (D + 1.0) ** 2 * phi


def grain_count(phi: float, D: float, R: float, Lx: float) -> int:
    """N = round(phi (6 R^2 Lx - D^3)): phi = (pi/6) N / (pi R^2 Lx - (pi/6) D^3)."""
    return int(round(phi * (6.0 * R * R * Lx - D**3)))


def restitution(zeta: float, mu: float = 0.5, k: float = 1.0) -> float:
    """The normal restitution of a spring-dashpot pair of reduced mass mu (0 if overdamped)."""
    w0, g = math.sqrt(k / mu), zeta / (2.0 * mu)
    return math.exp(-math.pi * g / math.sqrt(w0 * w0 - g * g)) if g < w0 else 0.0


def collision_model(V, phi: float, D: float, e: float = E_PAPER):
    """Eq. 5: F = (1 + e) m_r (D + d)^2 phi V^2."""
    return (1.0 + e) * normaliser(phi, D) * np.asarray(V, float) ** 2


def linear_law(V, phi: float, D: float, zeta: float = 0.1, e: float = E_PAPER):
    """Eq. 6: F = zeta / (1 - e) m_r (D + d)^2 phi V."""
    return zeta / (1.0 - e) * normaliser(phi, D) * np.asarray(V, float)


def log_law(V):
    """The plateau F = a + b ln(c V) (LOG_LAW's numbers)."""
    return LOG_LAW["a"] + LOG_LAW["b"] * np.log(LOG_LAW["c"] * np.asarray(V, float))


def moving(V: float, err: float) -> bool:
    """The yield criterion: the intruder moves where V is above 3 errors and above REST_SPEED."""
    return V > 3 * err and V > REST_SPEED


NO_GRAVITY = "[0.0, 0.0, 0.0]"


def model_of(row: dict, gravity: str = NO_GRAVITY) -> dict:
    """mu, wall and |g| of a drag-table row: from its columns `friction`, `wall` and
    `gravity` where the table has them, else from its `variant` text (older tables; a key
    every row shares is not in the variant, so a sweep of one gravity names it)."""
    if "wall" in row and "friction" in row:
        return {"mu": float(row["friction"]), "wall": str(row["wall"]), "g": float(row.get("gravity", 0.0))}
    keys = dict(re.findall(r'(\S+)=("[^"]*"|\[[^\]]*\]|\S+)', str(row.get("variant", "")) or ""))
    grav = keys.get("drive.gravity", gravity).strip("[]").split(",")
    return {"mu": float(keys.get("contact.friction", 0.0)),
            "wall": keys.get("system.wall", '"smooth"').strip('"'),
            "g": math.sqrt(sum(float(c) ** 2 for c in grav))}


def block_error(u) -> tuple[float, bool]:
    """The error of the mean of a correlated series by block averaging (Flyvbjerg-Petersen):
    the series is averaged in pairs repeatedly; the error estimate of the mean rises to a
    plateau once the blocks outlast the correlation time. The largest estimate among the
    levels with at least 32 blocks is taken (the plateau, or a lower bound for a series too
    short to reach it: then `converged` is False)."""
    u = np.asarray(u, dtype=float)
    best, converged, prev = 0.0, False, None
    while len(u) >= 32:
        n = len(u)
        e = np.std(u, ddof=1) / np.sqrt(n)
        if prev is not None and prev * 0.95 <= e <= prev * 1.05:
            converged = True
        best = max(best, e)
        prev = e
        u = 0.5 * (u[: n // 2 * 2 : 2] + u[1 : n // 2 * 2 : 2])
    return best, converged


def steady_v(t, x, t_from: float) -> tuple[float, float, bool]:
    """V of a track after t_from: the mean of the interval velocities, with block_error.
    Plain arrays, so that every code the validation compares (granudrag, LAMMPS) goes
    through the same arithmetic; granudrag's own estimator is in src/analysis."""
    t, x = np.asarray(t, float), np.asarray(x, float)
    keep = t >= t_from
    t, x = t[keep], x[keep]
    u = np.diff(x) / np.diff(t)
    err, converged = block_error(u)
    return float(np.mean(u)), err, converged
