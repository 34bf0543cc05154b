"""Shared fixtures: the granudrag binary (GRANUDRAG_BIN, set by CTest; else the release
build of this checkout) and the repository."""
import os
import subprocess

import pytest

from granudrag_tools import files

REPO = files.REPO


@pytest.fixture(scope="session")
def granudrag():
    path = os.environ.get("GRANUDRAG_BIN") or os.path.join(REPO, "build", "release", "granudrag")
    if not os.access(path, os.X_OK):
        pytest.fail(f"no granudrag binary at {path}: build it, or set GRANUDRAG_BIN")
    return path


@pytest.fixture(scope="session")
def small_run(granudrag, tmp_path_factory):
    """A run of tests/data/small_run.toml (686 grains, 4,000 steps; a few seconds) and its
    drag table, made once for the session."""
    d = tmp_path_factory.mktemp("small_run")
    run = d / "run.h5"
    cfg = os.path.join(REPO, "tests", "data", "small_run.toml")
    subprocess.run([granudrag, "run", cfg, "-o", str(run), "--set", "run.threads=1"], check=True,
                   capture_output=True)
    table = d / "table.csv"
    subprocess.run([granudrag, "drag-table", str(run), "-o", str(table)], check=True, capture_output=True)
    return {"run": run, "table": table, "config": cfg}


@pytest.fixture(scope="session")
def tool_env():
    """The environment a tool runs in as `python -m granudrag_tools.MODULE` (python/run's)."""
    return {**os.environ, "PYTHONPATH": os.path.join(REPO, "python")}
