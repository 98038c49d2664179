# SPDX-License-Identifier: MIT
"""Shared fixtures of the Python module's tests: the source tree, the gouge executable and a CLI runner."""
import csv
import json
import os
import pathlib
import subprocess

import numpy as np
import pytest


@pytest.fixture(scope="module")  # one CTest runs one test file
def source_dir():
    return pathlib.Path(os.environ.get("GOUGE_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))


@pytest.fixture(scope="module")  # one CTest runs one test file
def gouge_exe():
    exe = os.environ.get("GOUGE_EXE", "")
    if not exe:
        pytest.skip("the gouge executable is not built (GOUGE_BUILD_CLI=OFF)")
    return exe


class Cli:
    """Runs `gouge ARGS`; returns (exit code, stdout, stderr)."""

    def __init__(self, exe, cwd):
        self.exe, self.cwd = exe, cwd

    def __call__(self, *args):
        p = subprocess.run([self.exe, *map(str, args)], cwd=self.cwd, capture_output=True, text=True, check=False)
        return p.returncode, p.stdout, p.stderr


@pytest.fixture(scope="module")  # one CTest runs one test file
def cli(gouge_exe, source_dir):
    return Cli(gouge_exe, source_dir)


def read_run(out):
    """summary.json and trajectory.csv (as float columns) of a `gouge slider` run."""
    summary = json.loads((out / "summary.json").read_text())
    with open(out / "trajectory.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    columns = {k: np.array([float(r[k]) for r in rows]) for k in rows[0]}
    return summary, columns
