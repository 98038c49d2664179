#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Plot the long comparison runs: mu and H against shear strain, gouge and the LAMMPS peers (from results of `run`).

usage: bench/dem_vs_lammps/plot.py [DIR]   (default docs/results/dem_vs_lammps; writes DIR/mu_H.png)"""
import json
import sys
from pathlib import Path

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

d = Path(sys.argv[1]) if len(sys.argv) > 1 else Path(__file__).resolve().parents[2] / "docs/results/dem_vs_lammps"
res = json.loads((d / "results.json").read_text())
H0 = res["prepare"]["H0"]
c = res["compare"]
fig, ax = plt.subplots(2, 1, figsize=(7, 6), sharex=True)
names = {"gouge": "gouge", "lammps": "LAMMPS granular", "lammps_hh": "LAMMPS gran/hooke/history"}
for code, col in (("gouge", "C0"), ("lammps_hh", "C2"), ("lammps", "C3")):
    if code not in c:
        continue
    s = np.loadtxt(d / f"{code}_long_series.csv", delimiter=",", skiprows=1)
    st = c[code]["steady"]
    g = s[:, 0] / H0
    label = f"{names[code]}: mu = {st['mu']:.3f} ± {st['mu_err']:.3f}"
    ax[0].plot(g, s[:, 1], col, lw=0.7, label=label)
    ax[0].axhline(st["mu"], color=col, ls="--", lw=1)
    ax[1].plot(g, s[:, 2], col, lw=0.7, label=f"{names[code]}: H = {st['H']:.3f} ± {st['H_err']:.3f}")
    ax[1].axhline(st["H"], color=col, ls="--", lw=1)
for a in ax:
    a.axvline(c["transient_strain"], color="k", lw=0.5)
    a.legend(fontsize=8)
ax[0].set_ylabel("mu (block means, 1000 steps)")
ax[1].set_ylabel("H [d]")
ax[1].set_xlabel("shear strain slip/H0")
fig.suptitle(f"L = {res['prepare']['L']}, P = {res['prepare']['P']}, V = {res['prepare']['V']}, dt = {res['prepare']['dt']}")
fig.tight_layout()
fig.savefig(d / "mu_H.png", dpi=110)
print(d / "mu_H.png")
