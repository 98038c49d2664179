#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Hatano (2009) Fig. 1 from a `gouge dem step` directory: mu and H against the slip after the velocity
switch with the fitted exponentials (the paper's single exponential and, for mu, the two-relaxation fit),
mu on a logarithmic slip axis (the fast drop after the jump), the velocity profile relaxing (if
recorded), and the wait at V1 before the switch (whether mu and H were stationary). If step.csv has
the momentum balance (mu_bottom, v_mean), a third row: the top- and bottom-wall tractions, the
layer's momentum balance mu - mu_bottom = (N m V2^2 / (P L^2)) d<v_x/V2>/dx, and every relaxation
normalised to run from 1 to 0 on one logarithmic slip axis.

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
    return {k: [float(r[k]) for r in rows] for k in rows[0]} if rows else {}


def single(x, y1, y2, dc):
    return [y2 + (y1 - y2) * math.exp(-v / dc) for v in x]


def momentum_row(ax, s, fit, xl):
    x = s["x"]
    fb, fv = fit.get("fit_mu_bottom"), fit.get("fit_v_mean")
    a = ax[0]
    a.errorbar(x, s["mu"], yerr=s["mu_err"], fmt="o", ms=2, lw=0.6, label=r"$\mu$ (top wall, the paper's)")
    a.errorbar(x, s["mu_bottom"], yerr=s["mu_bottom_err"], fmt="s", ms=2, lw=0.6,
               label=r"$\mu_{bottom}$ (bottom wall)")
    if fb:
        a.plot(xl, single(xl, fb["mu1"], fb["mu2"], fb["D_c"]), "k-", lw=1,
               label=rf"$\mu_{{bottom}}$ fit, $D_c$ = {fb['D_c']:.3g} ± {fb['D_c_err']:.2g}")
    a.set_xscale("log")
    a.set_xlabel("slip after the switch $x/d$")
    a.set_ylabel(r"$\mu$")
    a.set_title("(e) traction on the moving (top) and the fixed (bottom) wall", fontsize=9)
    a.legend(fontsize=7)
    # Momentum balance: mu - mu_bottom against (N m V2^2 / (P L^2)) d<v/V2>/dx, sample to sample.
    a = ax[1]
    sc = fit.get("scene", {})
    N = sc.get("geometry", {}).get("n_grains_resolved")
    m = sc.get("contact", {}).get("m", 1.0)
    L = sc.get("geometry", {}).get("L")
    diff = [t - b for t, b in zip(s["mu"], s["mu_bottom"])]
    a.plot(x, diff, "o", ms=2.5, label=r"$\mu - \mu_{bottom}$")
    if N and L:
        k = N * m * fit["V2"] ** 2 / (fit["P"] * L * L)
        xm = [0.5 * (x[i] + x[i + 1]) for i in range(len(x) - 1)]
        dv = [k * (s["v_mean"][i + 1] - s["v_mean"][i]) / (x[i + 1] - x[i]) for i in range(len(x) - 1)]
        a.plot(xm, dv, "-", lw=1, label=r"$(N m V_2^2/P L^2)\, d\langle v_x/V_2\rangle/dx$")
    a.set_xscale("log")
    a.set_xlabel("slip after the switch $x/d$")
    a.set_title("(f) momentum balance: the top wall accelerates the layer", fontsize=9)
    a.legend(fontsize=7)
    # Every relaxation normalised: (y - y2)/(y1 - y2) with its own fitted y1, y2.
    a = ax[2]

    def norm(vals, y1, y2):
        return [(v - y2) / (y1 - y2) for v in vals]

    a.plot(x, norm(s["H"], fit["H1"], fit["H2"]), "o", ms=2.5, label=rf"$H$: $D_c$ = {fit['Dc_H']:.3g}")
    if fb:
        a.plot(x, norm(s["mu_bottom"], fb["mu1"], fb["mu2"]), "s", ms=2.5,
               label=rf"$\mu_{{bottom}}$: $D_c$ = {fb['D_c']:.3g}")
    if fv:
        a.plot(x, norm(s["v_mean"], fv["v1"], fv["v2"]), "^", ms=2.5,
               label=rf"$\langle v_x\rangle$: $D_c$ = {fv['D_c']:.3g}")
    two = fit.get("fit_mu_two")
    if two:
        a.plot(x, [(v - two["mu2"]) / (two["A_fast"] + two["A_slow"]) for v in s["mu"]], "v", ms=2.5,
               label=rf"$\mu$ (top): $D_{{slow}}$ = {two['D_slow']:.3g}")
    a.axhline(0, color="grey", lw=0.6)
    a.set_xscale("log")
    a.set_ylim(-0.5, 1.5)
    a.set_xlabel("slip after the switch $x/d$")
    a.set_ylabel(r"$(y - y_2)/(y_1 - y_2)$")
    a.set_title("(g) the relaxations side by side (each with its own fitted ends)", fontsize=9)
    a.legend(fontsize=7)


def main(d):
    d = Path(d)
    s = read_csv(d / "step.csv")
    fit = json.loads((d / "fit.json").read_text())
    two = fit.get("fit_mu_two")
    profile = read_csv(d / "profile.csv") if (d / "profile.csv").exists() else None
    wait = read_csv(d / "wait.csv") if (d / "wait.csv").exists() else None
    momentum = "mu_bottom" in s
    fig, ax = plt.subplots(3 if momentum else 2, 3, figsize=(14, 11.25 if momentum else 7.5))
    x = s["x"]
    xmax = max(x)
    xs = [xmax * i / 600 for i in range(601)]
    xl = [min(x) * (xmax / min(x)) ** (i / 300) for i in range(301)]

    def two_curve(xv):
        return [two["mu2"] + two["A_fast"] * math.exp(-v / two["D_fast"]) + two["A_slow"] * math.exp(-v / two["D_slow"]) for v in xv]

    for a, xv, logx in ((ax[0, 0], xs, False), (ax[0, 1], xl, True)):
        a.errorbar(x, s["mu"], yerr=s["mu_err"], fmt="o", ms=2.5, lw=0.7, label="DEM (mean ± s.e.)")
        a.plot(xv, single(xv, fit["mu1"], fit["mu2"], fit["Dc_mu"]), "r-", lw=1,
               label=rf"one exponential, $D_c$ = {fit['Dc_mu']:.3g} ± {fit['Dc_mu_err']:.2g}")
        if two:
            a.plot(xv, two_curve(xv), "k--", lw=1.2,
                   label=(rf"two: $D_{{fast}}$ = {two['D_fast']:.2g} ± {two['D_fast_err']:.1g}, "
                          rf"$D_{{slow}}$ = {two['D_slow']:.3g} ± {two['D_slow_err']:.2g}"))
        if logx:
            a.set_xscale("log")
        a.set_xlabel("slip after the switch $x/d$")
        a.set_ylabel(r"$\mu$")
        a.legend(fontsize=7)
    ax[0, 0].set_title(
        f"(a) V: {fit['V1']:.0e} → {fit['V2']:.0e}, P = {fit['P']:.0e}, H ≈ {fit['H']:.3g}, "
        f"{fit['realizations']} realizations", fontsize=9)
    ax[0, 1].set_title("(a') the same, logarithmic slip: the jump and the fast drop", fontsize=9)
    a = ax[0, 2]
    a.errorbar(x, s["H"], yerr=s["H_err"], fmt="o", ms=2.5, lw=0.7, label="DEM (mean ± s.e.)")
    a.plot(xs, single(xs, fit["H1"], fit["H2"], fit["Dc_H"]), "r-", lw=1,
           label=rf"fit, $D_c$ = {fit['Dc_H']:.3g} ± {fit['Dc_H_err']:.2g}")
    a.set_xlabel("slip after the switch $x/d$")
    a.set_ylabel("$H/d$")
    a.set_title(rf"(b) $\tau_H = D_c/V_2$ = {fit['tau_H']:.3g} ± {fit['tau_H_err']:.2g} "
                rf"($\tau_{{guess}}$ = {fit['tau_guess']:.3g})", fontsize=9)
    a.legend(fontsize=7)

    a = ax[1, 0]
    if profile:
        xs_all = sorted(set(profile["x"]))
        n = len(xs_all)
        for i in sorted({0, 3, n // 16, n // 6, n // 3, n - 1}):
            if i >= n:
                continue
            xv = xs_all[i]
            zs = [z for z, xx in zip(profile["z"], profile["x"]) if xx == xv]
            vs = [v for v, xx in zip(profile["vx_over_V2"], profile["x"]) if xx == xv]
            a.plot(vs, zs, "-o", ms=2, label=f"x = {xv:.2g} d")
        a.set_xlabel(r"$\langle v_x\rangle / V_2$")
        a.set_ylabel("height / H")
        a.legend(fontsize=7)
    a.set_title("(c) velocity profile relaxing", fontsize=9)
    for a, key, label, panel in ((ax[1, 1], "mu", r"$\mu$", "(d)"), (ax[1, 2], "H", "$H/d$", "(d')")):
        if wait:
            a.errorbar(wait["x"], wait[key], yerr=wait[key + "_err"], fmt="o-", ms=2.5, lw=0.7,
                       label="mean ± s.e. over realizations")
            half = wait["x"][len(wait["x"]) // 2] - 0.5 * (wait["x"][1] - wait["x"][0])
            a.axvline(half, color="grey", ls=":", lw=0.8)
            before = fit["mu_before"] if key == "mu" else fit["H_before"]
            a.axhline(before, color="r", lw=0.8, label=f"{key}_before = {before:.4g} (second half)")
            drift, derr = fit.get(key + "_wait_drift"), fit.get(key + "_wait_drift_err")
            if drift is not None:
                a.set_title(f"{panel} wait at V1 = {fit['V1']:.0e}: {key} drift in the last half "
                            f"{drift:+.2g} ± {derr:.2g}", fontsize=8)
            a.legend(fontsize=7)
        a.set_xlabel("slip at V1 since the wait began $x/d$")
        a.set_ylabel(label)
    if momentum:
        momentum_row(ax[2], s, fit, xl)
    fig.tight_layout()
    fig.savefig(d / "fig1.png", dpi=120)
    print(d / "fig1.png")


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
