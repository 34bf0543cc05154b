"""The analysis output's one schema from the Python side: an analysis file of a real run
holds exactly the fields `granudrag analyze --fields` lists, and every figure and table
tool that reads analysis files draws from it (so a field renamed in the C++ fails here)."""
import subprocess
import sys

import pytest

from granudrag_tools import files


@pytest.fixture(scope="session")
def analysis(granudrag, small_run, tmp_path_factory):
    out = tmp_path_factory.mktemp("analysis") / "analysis.h5"
    subprocess.run([granudrag, "analyze", str(small_run["run"]), "-o", str(out), "--on", "1.1", "--off", "1.0",
                    "--min-duration", "0.05"], check=True, capture_output=True)
    return out


def test_the_file_holds_the_listed_fields(granudrag, analysis):
    listed = {}
    for f in files.fields(granudrag):
        listed.setdefault(f["group"], set()).add(f["name"])
    assert {"summary", "pdf", "spectrum", "autocorrelation", "segments"} <= set(listed)
    with files.open_h5(str(analysis)) as h:
        for group, names in listed.items():
            assert set(h[group].attrs.keys()) == names, group
    assert {"phi", "D", "F_ex", "V", "V_err"} <= set(files.summary(str(analysis)))


@pytest.mark.parametrize("tool", ["plots.moments", "plots.displacement_pdf", "plots.spectrum", "plots.time_series"])
def test_every_figure_of_analysis_files_draws(analysis, tmp_path, tool, tool_env):
    png = tmp_path / "fig.png"
    r = subprocess.run([sys.executable, "-m", f"granudrag_tools.{tool}", str(analysis), "-o", str(png)],
                       capture_output=True, text=True, env=tool_env)
    assert r.returncode == 0, r.stderr
    assert png.stat().st_size > 10000


def test_plateau_table_reads_the_analysis(analysis, tmp_path, tool_env):
    out = tmp_path / "plateau.csv"
    subprocess.run([sys.executable, "-m", "granudrag_tools.validation.plateau", str(analysis), "--csv", str(out)],
                   check=True, capture_output=True, env=tool_env)
    row = files.rows(str(out))[0]
    assert float(row["F_ex"]) == 0.5 and float(row["V"]) > 0
