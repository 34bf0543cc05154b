"""granudrag_tools.files: reading what granudrag writes, with clear failures: run files
(`granudrag run`), analysis files (`granudrag analyze RUN -o ANALYSIS.h5`), the drag
tables (`granudrag drag-table ... -o TABLE.csv --h5 TABLE.h5`), the JSON summary
(`granudrag analyze RUN --json`), and CSV tables the tools write.

Failures: a tool that cannot read its input (a missing file, group or column) ends with
one line `TOOL: error: ...` saying what is missing and which command writes it, and exit
code 1 (main()); a piece missing from some inputs only is skipped with a warning.
"""
from __future__ import annotations

import csv
import json
import os
import subprocess
import sys
import tomllib

import numpy as np

try:
    import h5py
except ImportError:  # pragma: no cover
    h5py = None

# The repository the tools belong to (python/granudrag_tools/ lies two folders below it);
# GRANUDRAG_REPO overrides it for an installed copy.
REPO = os.environ.get("GRANUDRAG_REPO") or os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))

TOOL = os.path.basename(sys.argv[0]) if sys.argv and sys.argv[0] else "granudrag_tools"

ANALYZE_HINT = ("write it with `granudrag analyze RUN.h5 -o ANALYSIS.h5 --pdf --spectrum "
                "--segments` (granudrag analyze --help lists the options this build has)")
TABLE_HINT = "write it with `granudrag drag-table RUN.h5... -o TABLE.csv --h5 TABLE.h5`"


class InputError(Exception):
    """An input the tool cannot use: turned into the one-line failure by main()."""


def fail(msg: str) -> None:
    print(f"{TOOL}: error: {msg}", file=sys.stderr)
    sys.exit(1)


def warn(msg: str) -> None:
    print(f"{TOOL}: warning: {msg}", file=sys.stderr)


def main(fn) -> None:
    """Runs fn(), turning InputError (and unreadable files) into a one-line failure."""
    if h5py is None:
        fail("h5py is missing: install python3-h5py (and run with the interpreter that has it, python/run)")
    try:
        fn()
    except (InputError, OSError) as e:
        fail(str(e))


def open_h5(path: str):
    if not os.path.isfile(path):
        raise InputError(f"{path}: no such file")
    try:
        return h5py.File(path, "r")
    except OSError as e:
        raise InputError(f"{path}: not a readable HDF5 file ({e})") from None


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
            raise InputError(f"{path}: no /summary: not an analysis file; {ANALYZE_HINT}")
        s = attrs(f["summary"])
    for k in ("phi", "D", "F_ex"):
        if k not in s:
            raise InputError(f"{path}: /summary has no attribute '{k}'")
    return s


def group(path: str, name: str, datasets: list[str], hint: str = ANALYZE_HINT):
    """The datasets of group /name (as numpy arrays) and its attributes."""
    with open_h5(path) as f:
        if name not in f:
            raise InputError(f"{path}: no /{name}; {hint}")
        g = f[name]
        missing = [d for d in datasets if d not in g]
        if missing:
            raise InputError(f"{path}: /{name} lacks {', '.join(missing)}; {hint}")
        return {d: np.asarray(g[d][()]) for d in datasets}, attrs(g)


def each_with(paths: list[str], name: str, datasets: list[str]) -> list[tuple[str, dict, dict, dict]]:
    """(path, summary, data, attrs) for the inputs that have /name; warns about the others,
    fails when none has it."""
    out = []
    for p in paths:
        try:
            s = summary(p)
            data, a = group(p, name, datasets)
        except InputError as e:
            warn(f"skipped: {e}")
            continue
        out.append((p, s, data, a))
    if not out:
        raise InputError(f"none of the {len(paths)} input(s) has /{name} (see the warnings above); "
                         f"{ANALYZE_HINT}")
    return out


def table(path: str, columns: list[str]) -> dict[str, np.ndarray]:
    """The drag table's CSV as columns: floats where every value is a number, else text."""
    if not os.path.isfile(path):
        raise InputError(f"{path}: no such file; {TABLE_HINT}")
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
        header = rows[0].keys() if rows else []
    if not rows:
        raise InputError(f"{path}: no rows in the drag table")
    missing = [c for c in columns if c not in header]
    if missing:
        raise InputError(f"{path}: the drag table lacks column(s) {', '.join(missing)}; {TABLE_HINT}")
    out = {}
    for c in header:
        try:
            out[c] = np.array([float(r[c]) for r in rows])
        except (TypeError, ValueError):
            out[c] = np.array([r[c] for r in rows])
    return out


def rows(path: str) -> list[dict]:
    """A CSV file as a list of dicts of strings."""
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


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
        raise InputError("give exactly one drag table .csv (and optionally its .h5)")
    return csvs[0], (h5s[0] if h5s else None)


def run_config(f) -> dict:
    """The resolved config stored in a run file (/parameters/config, TOML)."""
    if "parameters/config" not in f:
        raise InputError(f"{f.filename}: no /parameters/config: not a granudrag run file")
    raw = f["parameters/config"][()]
    return tomllib.loads(raw.decode() if isinstance(raw, bytes) else str(raw))


def fields(granudrag: str) -> list[dict]:
    """The analysis output's fields as the binary lists them (`granudrag analyze --fields
    --json`): dicts with group, name, type, unit, frame, description. The HDF5 attributes
    of an analysis file and the JSON summary hold exactly these (src/analysis/fields.cpp)."""
    out = subprocess.run([granudrag, "analyze", "--fields", "--json"], capture_output=True, text=True, check=True)
    return json.loads(out.stdout)


def analyze_json(granudrag: str, path: str) -> dict:
    """`granudrag analyze PATH --json` as a dict."""
    out = subprocess.run([granudrag, "analyze", path, "--json"], capture_output=True, text=True, check=True)
    return json.loads(out.stdout)


def write_csv(path: str, rows: list[dict]) -> None:
    """Rows (dicts with the same keys) as CSV, floats with 6 significant digits."""
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        for r in rows:
            w.writerow({k: (f"{v:.6g}" if isinstance(v, float) else v) for k, v in r.items()})
    print(f"wrote {path}")
