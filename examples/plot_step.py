#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Hatano (2009) Fig. 1 from a `gouge dem step` directory: (a) mu and (b) H against the slip after the
velocity switch with the fitted exponentials, (c) the velocity profile relaxing (if recorded).

usage: /usr/bin/python3 examples/plot_step.py DIR   -> DIR/fig1.png
"""
import csv
import json
import math
import sys
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt


def read_csv(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return {k: [float(r[k]) for r in rows] for k in rows[0]}


def main(d):
    d = Path(d)
    s = read_csv(d / "step.csv")
    fit = json.loads((d / "fit.json").read_text())
    has_profile = (d / "profile.csv").exists()
    fig, axes = plt.subplots(1, 3 if has_profile else 2, figsize=(13 if has_profile else 9, 3.8))
    x = s["x"]
    xs = [max(x) * i / 400 for i in range(401)]
    for ax, key, y1, y2, dc, label in (
        (axes[0], "mu", fit["mu1"], fit["mu2"], fit["Dc_mu"], r"$\mu$"),
        (axes[1], "H", fit["H1"], fit["H2"], fit["Dc_H"], r"$H/d$"),
    ):
        ax.errorbar(x, s[key], yerr=s[key + "_err"], fmt="o", ms=3, lw=0.8, label="DEM (mean ± s.e.)")
        ax.plot(xs, [y2 + (y1 - y2) * math.exp(-v / dc) for v in xs], "r-", label=rf"fit, $D_c$ = {dc:.3g}")
        ax.set_xlabel("slip after the switch $x/d$")
        ax.set_ylabel(label)
        ax.legend(fontsize=8)
    axes[0].set_title(
        f"V: {fit['V1']:.0e} → {fit['V2']:.0e}, P = {fit['P']:.0e}, {fit['realizations']} realizations", fontsize=9
    )
    axes[1].set_title(rf"$\tau = D_c/V_2$ = {fit['tau']:.3g} ± {fit['tau_err']:.2g}", fontsize=9)
    if has_profile:
        p = read_csv(d / "profile.csv")
        xs_all = sorted(set(p["x"]))
        pick = [xs_all[i] for i in sorted({0, len(xs_all) // 8, len(xs_all) // 4, len(xs_all) // 2, len(xs_all) - 1})]
        for xv in pick:
            zs = [z for z, xx in zip(p["z"], p["x"]) if xx == xv]
            vs = [v for v, xx in zip(p["vx_over_V2"], p["x"]) if xx == xv]
            axes[2].plot(vs, zs, "-o", ms=2, label=f"x = {xv:.2g}")
        axes[2].set_xlabel(r"$\langle v_x\rangle / V_2$")
        axes[2].set_ylabel("height / H")
        axes[2].set_title("velocity profile relaxing", fontsize=9)
        axes[2].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(d / "fig1.png", dpi=130)
    print(d / "fig1.png")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
