#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""A slider scan from Python, and its solves per second against the other ways of making the same solves.

Fig. 4's law (mu_ss = 0.3 + 0.2 I^0.3, kappa = 1, cvode-bdf, rtol 1e-8, atol 1e-12) on the grid of
docs/results/slider_scan: C = 1e-2 ... 1e3 (10 per decade, 51 values) by mu_s = 0.5 ... 1.45 (20 values), 1020
solves, made four ways:
  scan     gouge.slider.scan: one integrator reinitialised per solve (CVodeReInit), the GIL released;
  loop     a Python loop of gouge.slider.solve(block, samples=0): a fresh integrator per solve, one Python call each;
  process  one `gouge slider` process per solve (--set slider.C, slider.mu_s, output.trajectory=false), on every
           --every-th point of the grid (a process costs ~50 ms: the whole grid would take a minute);
  cli scan `gouge slider scan` on the same grid (its own solves per second, from scan.json).
The scan and the loop give the same numbers bit for bit (checked); so do the processes (checked on their points).

Run: /usr/bin/python3 examples/python/scan_speed.py [--gouge build/apps/gouge/gouge] [--every 10] [--small] [--rounds 3]
(PYTHONPATH=build/python from a build tree; without --gouge only the scan and the loop are measured; --small takes
every 5th C and every 4th mu_s, for a quick check.) Prints the table of docs/python.md with the load average.
"""
# %% The block and the grid
import argparse
import json
import os
import pathlib
import subprocess
import sys
import tempfile
import time

import numpy as np

from gouge import friction as fr
from gouge import slider as sl

parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
parser.add_argument("--gouge", help="the gouge executable (for the process-per-solve and CLI scan rows)")
parser.add_argument("--every", type=int, default=10, help="one process for every N-th point of the grid")
parser.add_argument("--small", action="store_true", help="a 11 x 5 grid instead of 51 x 20")
parser.add_argument("--rounds", type=int, default=3, help="rounds of the scan and of the loop")
args = parser.parse_args()

C = [float(f"{10.0 ** (k / 10 - 2):.6g}") for k in range(51)]  # as docs/results/slider_scan/README.md lists them
mu_s = [round(0.5 + 0.05 * k, 2) for k in range(20)]
if args.small:
    C, mu_s = C[::5], mu_s[::4]
grid = {"slider.C": C, "slider.mu_s": mu_s}
block = sl.SpringBlock(fr.Power(0.3, 0.2, 0.3), fr.LengthFree(1.0), mu_s=0.6, kappa=1.0)
tol = sl.Tolerances(rtol=1e-8, atol=1e-12)
n = len(C) * len(mu_s)


# %% The scan and the Python loop, in alternating rounds (the machine's load changes)
def python_loop():
    t0 = time.perf_counter()
    out = [sl.solve(sl.SpringBlock(block.steady, fr.LengthFree(c), mu_s=m, kappa=1.0), "cvode-bdf", tol, samples=0)
           for c in C for m in mu_s]
    return out, n / (time.perf_counter() - t0)


scan_rates, loop_rates, scan_calls = [], [], []
for _ in range(args.rounds):
    t0 = time.perf_counter()
    r = sl.scan(block, grid, method="cvode-bdf", tolerances=tol)
    scan_calls.append(n / (time.perf_counter() - t0))
    scan_rates.append(r.solves_per_second)
    loop, rate = python_loop()
    loop_rates.append(rate)
same = all(r[k][i] == s[k] for i, s in enumerate(loop) for k in ("slip", "stop_time", "v_max", "steps", "rhs_evals"))
rows = [("gouge.slider.scan, its solve loop (ScanResult.solves_per_second)", n, scan_rates),
        ("gouge.slider.scan, the whole call (checks, columns)", n, scan_calls),
        ("Python loop of gouge.slider.solve(block, samples=0)", n, loop_rates)]

# %% One process per solve, and the CLI's own scan
if args.gouge:
    points = [(c, m) for c in C for m in mu_s][:: args.every]
    with tempfile.TemporaryDirectory() as tmp:
        scene = pathlib.Path(__file__).resolve().parents[2] / "examples/scenes/fig4.toml"
        t0 = time.perf_counter()
        slips = []
        for k, (c, m) in enumerate(points):
            out = pathlib.Path(tmp) / f"p{k}"
            subprocess.run([args.gouge, "slider", scene, "--set", f"slider.C={c!r}", "--set", f"slider.mu_s={m!r}",
                            "--set", "output.trajectory=false", "--out", out], check=True, capture_output=True)
            slips.append(json.loads((out / "summary.json").read_text())["slip"])
        rows.append((f"one `gouge slider` process per solve (every {args.every}th point)", len(points),
                     [len(points) / (time.perf_counter() - t0)]))
        index = [i for i in range(n)][:: args.every]
        same = same and all(slips[k] == r["slip"][i] for k, i in enumerate(index))
        cli = [args.gouge, "slider", "scan", scene, "--out", pathlib.Path(tmp) / "scan"]
        for key, values in grid.items():
            cli += ["--grid", key + "=" + ",".join(repr(v) for v in values)]
        subprocess.run(cli, check=True, capture_output=True)
        rows.append(("`gouge slider scan` (scan.json's solves_per_second)", n,
                     [json.loads((pathlib.Path(tmp) / "scan/scan.json").read_text())["solves_per_second"]]))

# %% The table
print(f"load average {' '.join(f'{x:.1f}' for x in os.getloadavg())} on {os.cpu_count()} cores; {n} solves")
print("| how | solves | solves per second |")
print("|---|---|---|")
for what, count, rates in rows:
    print(f"| {what} | {count} | {', '.join(f'{x:.0f}' for x in rates)} |")
print("the same numbers from every way:", "yes" if same else "NO")
sys.exit(0 if same and r.failed == 0 else 1)
