"""runs/plots/plotlib.py: what the figure scripts share: the Agg backend, clear failures,
readers of the analysis files (`granudrag analyze RUN -o ANALYSIS.h5`), the drag tables
(`granudrag drag-table ... -o TABLE.csv --h5 TABLE.h5`) and the run files, and saving.

Failures: a script that cannot draw its figure (a missing file, group or column) ends
with one line `SCRIPT: error: ...` saying what is missing and which command writes it,
and exit code 1; a piece missing from some inputs only is skipped with a warning.
"""
from __future__ import annotations

import csv
import math
import os
import sys
import tomllib

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

try:
    import h5py  # noqa: E402
except ImportError:  # pragma: no cover
    h5py = None

SCRIPT = os.path.basename(sys.argv[0]) if sys.argv and sys.argv[0] else "plot"

# The analysis output as granudrag analyze -o writes it.
ANALYZE_HINT = ("write it with `granudrag analyze RUN.h5 -o ANALYSIS.h5 --pdf --spectrum "
                "--segments` (granudrag analyze --help lists the options this build has)")
TABLE_HINT = "write it with `granudrag drag-table RUN.h5... -o TABLE.csv --h5 TABLE.h5`"


class PlotError(Exception):
    pass


def fail(msg: str) -> None:
    print(f"{SCRIPT}: error: {msg}", file=sys.stderr)
    sys.exit(1)


def warn(msg: str) -> None:
    print(f"{SCRIPT}: warning: {msg}", file=sys.stderr)


def main(fn) -> None:
    """Runs fn(), turning PlotError (and unreadable files) into a one-line failure."""
    if h5py is None:
        fail("h5py is missing: install python3-h5py (and run with /usr/bin/python3)")
    try:
        fn()
    except PlotError as e:
        fail(str(e))
    except OSError as e:
        fail(str(e))


def open_h5(path: str):
    if not os.path.isfile(path):
        raise PlotError(f"{path}: no such file")
    try:
        return h5py.File(path, "r")
    except OSError as e:
        raise PlotError(f"{path}: not a readable HDF5 file ({e})") from None


def _attr(v):
    if isinstance(v, bytes):
        return v.decode()
    if isinstance(v, np.ndarray) and v.shape == ():
        return v[()]
    if isinstance(v, np.generic):
        return v.item()
    return v


def attrs(obj) -> dict:
    return {k: _attr(v) for k, v in obj.attrs.items()}


def summary(path: str) -> dict:
    """The /summary attributes of an analysis file (phi, D, N, F_ex, V, V_err, F_c, ...)."""
    with open_h5(path) as f:
        if "summary" not in f:
            raise PlotError(f"{path}: no /summary: not an analysis file; {ANALYZE_HINT}")
        s = attrs(f["summary"])
    for k in ("phi", "D", "F_ex"):
        if k not in s:
            raise PlotError(f"{path}: /summary has no attribute '{k}'")
    return s


def group(path: str, name: str, datasets: list[str], hint: str = ANALYZE_HINT):
    """The datasets of group /name (as numpy arrays) and its attributes."""
    with open_h5(path) as f:
        if name not in f:
            raise PlotError(f"{path}: no /{name}; {hint}")
        g = f[name]
        missing = [d for d in datasets if d not in g]
        if missing:
            raise PlotError(f"{path}: /{name} lacks {', '.join(missing)}; {hint}")
        return {d: np.asarray(g[d][()]) for d in datasets}, attrs(g)


def each_with(paths: list[str], name: str, datasets: list[str]) -> list[tuple[str, dict, dict, dict]]:
    """(path, summary, data, attrs) for the inputs that have /name; warns about the others,
    fails when none has it."""
    out = []
    for p in paths:
        try:
            s = summary(p)
            data, a = group(p, name, datasets)
        except PlotError as e:
            warn(f"skipped: {e}")
            continue
        out.append((p, s, data, a))
    if not out:
        raise PlotError(f"none of the {len(paths)} input(s) has /{name} (see the warnings above); "
                        f"{ANALYZE_HINT}")
    return out


def table(path: str, columns: list[str]) -> dict[str, np.ndarray]:
    """The drag table's CSV as float columns."""
    if not os.path.isfile(path):
        raise PlotError(f"{path}: no such file; {TABLE_HINT}")
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
        header = rows[0].keys() if rows else []
    if not rows:
        raise PlotError(f"{path}: no rows in the drag table")
    missing = [c for c in columns if c not in header]
    if missing:
        raise PlotError(f"{path}: the drag table lacks column(s) {', '.join(missing)}; {TABLE_HINT}")
    out = {}
    for c in header:
        try:
            out[c] = np.array([float(r[c]) for r in rows])
        except (TypeError, ValueError):
            out[c] = np.array([r[c] for r in rows])
    return out


def fits(path: str | None) -> dict[str, dict]:
    """/fits/<group> attributes of the drag table's HDF5 form (optional: {} if absent)."""
    if not path or not os.path.isfile(path):
        return {}
    try:
        with h5py.File(path, "r") as f:
            if "fits" not in f:
                return {}
            return {k: attrs(v) for k, v in f["fits"].items()}
    except OSError as e:
        warn(f"{path}: fits not read ({e})")
        return {}


def split_inputs(paths: list[str]) -> tuple[str | None, str | None]:
    """The .csv and the .h5 among a drag-table figure's inputs."""
    csvs = [p for p in paths if p.endswith(".csv")]
    h5s = [p for p in paths if p.endswith(".h5")]
    if len(csvs) != 1:
        raise PlotError("give exactly one drag table .csv (and optionally its .h5)")
    return csvs[0], (h5s[0] if h5s else None)


def run_config(f) -> dict:
    """The resolved config stored in a run file (/parameters/config, TOML)."""
    if "parameters/config" not in f:
        raise PlotError(f"{f.filename}: no /parameters/config: not a granudrag run file")
    raw = f["parameters/config"][()]
    return tomllib.loads(raw.decode() if isinstance(raw, bytes) else str(raw))


def mass_ratio(D: float) -> float:
    return D**3 / (D**3 + 1.0)


def normaliser(phi: float, D: float) -> float:
    """m_r (D + 1)^2 phi (d = m = 1): the drag axis of Figs. 2, 3 and 7."""
    return mass_ratio(D) * (D + 1.0) ** 2 * phi


def label_F(F: float) -> str:
    if F == 0:
        return "0"
    e = math.floor(math.log10(abs(F)))
    m = F / 10**e
    if -2 <= e <= 0:
        return f"{F:g}"
    return f"{m:g}\\times10^{{{e}}}" if abs(m - 1) > 1e-9 else f"10^{{{e}}}"


def save(fig, out: str) -> None:
    d = os.path.dirname(os.path.abspath(out))
    os.makedirs(d, exist_ok=True)
    tmp = f"{out}.tmp{os.getpid()}.png"
    fig.savefig(tmp, dpi=150, bbox_inches="tight")
    plt.close(fig)
    os.replace(tmp, out)
    print(f"wrote {out}")


def standard_cli(draw, doc: str, extra=None, inputs_help: str | None = None) -> None:
    """The command line every figure script shares: INPUT... -o PNG [--title T], plus the
    options `extra(parser)` adds."""
    import argparse
    ap = argparse.ArgumentParser(description=doc, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("inputs", nargs="+", help=inputs_help)
    ap.add_argument("-o", "--output", required=True)
    ap.add_argument("--title")
    if extra:
        extra(ap)
    args = ap.parse_args()
    main(lambda: draw(args))


def drag_axes(ax) -> None:
    """Log-log axes of the normalised drag against V (Figs. 2, 3, 7)."""
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel("$V$  [$d\\sqrt{k/m}$]")
    ax.set_ylabel("$F_{\\rm drag} / \\{m_r (D+d)^2 \\varphi\\}$  [$k/d$]")
