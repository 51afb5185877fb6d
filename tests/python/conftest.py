"""Shared fixtures of the Python module's tests: the `mapfkc` binary each
test compares with, the fixture folders, and a runner for the binary.

Run by ctest (tests/python/CMakeLists.txt), which sets PYTHONPATH to the
build tree's package and MAPFKC_BINARY, MAPFKC_TEST_DATA, MAPFKC_SAMPLES;
by hand: PYTHONPATH=build/python MAPFKC_BINARY=build/mapfkc pytest tests/python
"""
import os
import pathlib
import subprocess
from dataclasses import dataclass

import pytest

import mapfkc

ROOT = pathlib.Path(__file__).resolve().parents[2]
DATA = pathlib.Path(os.environ.get("MAPFKC_TEST_DATA", ROOT / "tests" / "data"))
SAMPLES = pathlib.Path(os.environ.get("MAPFKC_SAMPLES", ROOT / "samples"))
BINARY = pathlib.Path(os.environ.get("MAPFKC_BINARY", ROOT / "build" / "mapfkc"))


@dataclass
class Run:
    exit_code: int
    out: str
    err: str


def run_cli(*args, cwd=None) -> Run:
    """Runs `mapfkc ARGS…` and returns its exit code and output."""
    r = subprocess.run([str(BINARY), *map(str, args)], cwd=cwd, capture_output=True, text=True)
    return Run(r.returncode, r.stdout, r.stderr)


def cli_error(run: Run) -> str:
    """The one-line message of a run that exited 2, without "mapfkc: error: "."""
    assert run.exit_code == 2, run
    lines = run.err.strip().splitlines()
    assert len(lines) == 1, run.err
    prefix = "mapfkc: error: "
    assert lines[0].startswith(prefix)
    return lines[0][len(prefix) :]


def checked(plan: "mapfkc.Plan", **limits) -> "mapfkc.Report":
    """Every plan a test makes is judged; its report, which must be feasible."""
    report = mapfkc.validate(plan, **limits)
    assert report.valid, report.text()
    return report


@pytest.fixture(scope="session")
def cli():
    if not BINARY.exists():
        pytest.fail(f"{BINARY} is not built (set MAPFKC_BINARY)")
    return run_cli
