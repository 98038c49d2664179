# SPDX-License-Identifier: MIT
"""Shared start of the examples/plot_*.py scripts: the headless matplotlib backend, the one-argument
command line (`plot_X.py DIR`), reading a run's CSV and JSON outputs with one clear message, and writing a PNG
whole or not at all.

Each script is run as `/usr/bin/python3 examples/plot_X.py DIR`, so this module is found next to it.
"""
import csv
import json
import os
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402,F401  (re-exported: `from plotting import plt`)


class InputError(Exception):
    """A missing or malformed input file; the script prints it and exits with code 2."""


def out_dir(argv, doc):
    """The run directory from `plot_X.py DIR`, or None after printing the usage (doc) to stderr."""
    if len(argv) != 2:
        print(doc.strip(), file=sys.stderr)
        return None
    return Path(argv[1])


def read_csv(path, header=None):
    """Rows of a CSV file as dicts; with header, the exact column list the file must start with."""
    try:
        with open(path, newline="") as f:
            rows = list(csv.DictReader(f))
    except OSError as e:
        raise InputError(str(e)) from e
    if header is not None and (not rows or list(rows[0].keys()) != list(header)):
        raise InputError(f"{path} has not the header {','.join(header)}")
    return rows


def read_json(path):
    try:
        return json.loads(Path(path).read_text())
    except (OSError, ValueError) as e:
        raise InputError(f"{path}: {e}") from e


def save_png(fig, path, dpi):
    """fig as the PNG path, whole or not at all: written beside it as .NAME.partial, then renamed."""
    path = Path(path)
    tmp = path.with_name(f".{path.name}.partial")
    fig.savefig(tmp, dpi=dpi, format="png")
    os.replace(tmp, path)


def run(name, main, argv, doc):
    """Calls main(out) for `name DIR` and turns InputError into a message and exit code 2."""
    out = out_dir(argv, doc)
    if out is None:
        return 2
    try:
        return main(out)
    except InputError as e:
        print(f"{name}: {e}", file=sys.stderr)
        return 2
