"""granudrag_tools.validation.tables on a small committed fixture (data/: 15 packings of
the jamming scan, two forces of the bumpy D = 1 plateau in three packings, cut from
docs/validation's CSV files): the jamming point per reading, the no-yield criterion per
packing, and --fill replacing exactly the table blocks of a report."""
import csv
import os
import shutil
import subprocess
import sys

import pytest

from granudrag_tools import files
from granudrag_tools.validation import tables

DATA = os.path.join(os.path.dirname(os.path.abspath(__file__)), "data")


@pytest.fixture
def docs(tmp_path):
    for name in os.listdir(DATA):
        shutil.copy(os.path.join(DATA, name), tmp_path / name)
    return tmp_path


def cells(lines):
    """The body rows of a markdown table as lists of cells."""
    return [[c.strip() for c in line.strip("|").split("|")] for line in lines[2:]]


def test_jamming_point_per_reading(docs):
    rows = {r[0]: r for r in cells(tables.readings_jamming_point(str(docs)))}
    # bumpy: none jammed at 0.630 (largest e 6e-19), all three at 0.635: inside 0.632-0.645.
    assert rows["bumpy"][1:3] == ["0.630", "0.635"] and rows["bumpy"][4] == "yes"
    # default: none at 0.615, all at 0.620: outside.
    assert rows["default"][1:3] == ["0.615", "0.620"] and rows["default"][4] == "no"
    assert float(rows["bumpy"][3]) == pytest.approx(0.6369, abs=5e-4)


def test_no_yield_criterion_per_packing(docs):
    # Make packing 3 arrest at F_ex 0.005: V within its error, no travel.
    path = docs / "readings_plateau_s3.csv"
    rs = files.rows(str(path))
    for r in rs:
        if float(r["F_ex"]) == 0.005:
            r.update(V="1e-05", V_err="2e-05", V_run="0.00019", V_lab_run="1e-05")
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rs[0]))
        w.writeheader()
        w.writerows(rs)
    by_F = {float(r[0]): r for r in cells(tables.readings_plateau(str(docs)))}
    assert set(by_F) == {0.005, 0.036}
    # 0.95 d of travel over 5,000 t.u.: short of 1 d, and printed so (not rounded to 1).
    assert by_F[0.005][3] == "2 of 3" and "s3: 1e-05 +- 2e-05 (0.95 d) held" in by_F[0.005][1]
    assert by_F[0.036][3] == "3 of 3" and "held" not in by_F[0.036][1]
    # Travel = V_run x the sweep's run length at that force: 5,000 t.u. below 0.015.
    s1 = next(float(r["V_run"]) for r in files.rows(str(docs / "readings_plateau_s1.csv"))
              if float(r["F_ex"]) == 0.005)
    assert f"({s1 * 5000:.0f} d)" in by_F[0.005][1]


def test_fill_replaces_only_the_table_blocks(docs, tool_env):
    report = docs / "REPORT.md"
    report.write_text("# Report\n\nkept text\n<!-- table readings_jamming_point -->\nstale\n<!-- end -->\n"
                      "more text\n<!-- table unknown_table -->\nleft alone\n<!-- end -->\n")
    subprocess.run([sys.executable, "-m", "granudrag_tools.validation.tables", str(docs), "--fill", str(report)],
                   check=True, capture_output=True, env=tool_env)
    text = report.read_text()
    assert "stale" not in text and "| bumpy | 0.630 | 0.635 |" in text
    assert "kept text" in text and "more text" in text and "left alone" in text
