#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Hatano (2009) Figs. 2 and 3 and the steady law from a `gouge dem sweep` directory (after `gouge fit`):
  fig2.png   D_c against V2, one panel per layer thickness (H ≈ 6, 12, 24 ...), one series per P
  fig3a.png  tau = D_c / V2 against P, with the lines tau P^(1/2) = const (the paper's caption prints
             tau / P^(1/2): a slip, since tau ∝ P^(-1/2))
  fig3b.png  D_c / H against V2 sqrt(m / (P d^3)), with the line D_c / H = c V2 sqrt(m/(P d^3))
  mu_ss.png  steady mu against the inertial number I, with the fitted mu0 + s I^phi (and GDR MiDi)

usage: /usr/bin/python3 examples/plot_sweep.py DIR
"""
import csv
import json
import math
import sys
from collections import defaultdict
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt


def rows_of(path):
    with open(path) as f:
        out = []
        for r in csv.DictReader(f):
            out.append({k: (float(v) if v not in ("", None) and k != "case" else v) for k, v in r.items()})
        return out


SOURCES = {"mu_peak": ("Dc_mu_peak", "tau_peak", r"$\mu$ (from the peak)"), "mu_slow": ("Dc_mu_slow", "tau_slow", r"$\mu$ (slow)"), "H": ("Dc_H", "tau_H", "H"),
           "mu": ("Dc_mu", "tau", r"$\mu$ (one exp.)")}


def val(r, k):
    v = r.get(k)
    return v if isinstance(v, float) and math.isfinite(v) else float("nan")


def finish(fig, ax, path, xlabel, ylabel, log_y=True):
    """ax on log axes (x, and y unless log_y is False) with its labels and legend; fig written to path."""
    ax.set_xscale("log")
    if log_y:
        ax.set_yscale("log")
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(path, dpi=130)


def main(d):
    d = Path(d)
    rows = rows_of(d / "sweep.csv")
    params = json.loads((d / "params.json").read_text()) if (d / "params.json").exists() else {}
    src = params.get("tau_source", "mu_slow")
    DC, TAU, LABEL = SOURCES[src]
    ok = lambda r, k: math.isfinite(val(r, k)) and math.isfinite(val(r, k + "_err"))
    by_h = defaultdict(list)
    for r in rows:
        by_h[r["H_target"]].append(r)

    # Fig. 2
    hs = sorted(by_h)
    fig, axes = plt.subplots(1, len(hs), figsize=(4 * len(hs), 3.6), squeeze=False)
    for ax, h in zip(axes[0], hs):
        by_p = defaultdict(list)
        for r in by_h[h]:
            by_p[r["P"]].append(r)
        for p in sorted(by_p):
            rs = sorted(by_p[p], key=lambda r: r["V2"])
            for key, fmt, lab in ((DC, "o-", LABEL), ("Dc_H", "s--", "H")) if DC != "Dc_H" else ((DC, "o-", LABEL),):
                q = [r for r in rs if ok(r, key)]
                ax.errorbar([r["V2"] for r in q], [r[key] for r in q], yerr=[r[key + "_err"] for r in q], fmt=fmt, ms=4,
                            mfc=None if fmt == "o-" else "none", label=f"from {lab}, P = {p:.0e}")
        vs = sorted({r["V2"] for r in by_h[h]})
        if len(vs) > 1:
            # D_c ∝ V2 through the geometric mean of the H-based points
            q = [r for r in by_h[h] if ok(r, DC) and r[DC] > 0]
            if q:
                g = math.exp(sum(math.log(r[DC] / r["V2"]) for r in q) / len(q))
                ax.plot(vs, [g * v for v in vs], "k:", lw=0.8, label=r"$D_c \propto V_2$")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel(r"$V_2$")
        ax.set_ylabel(r"$D_c$")
        ax.set_title(f"H ≈ {h:g} d", fontsize=10)
        ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(d / "fig2.png", dpi=130)

    # Fig. 3a: tau against P, one series per H; lines tau P^(1/2) = const
    fig, ax = plt.subplots(figsize=(4.6, 3.8))
    for h in hs:
        by_p = defaultdict(list)
        for r in by_h[h]:
            by_p[r["P"]].append(r)
        ps, taus, errs = [], [], []
        for p in sorted(by_p):
            w = [1 / r[TAU + "_err"] ** 2 for r in by_p[p] if ok(r, TAU) and r[TAU + "_err"] > 0]
            t = [r[TAU] for r in by_p[p] if ok(r, TAU) and r[TAU + "_err"] > 0]
            if not w:
                continue
            ps.append(p)
            taus.append(sum(a * b for a, b in zip(w, t)) / sum(w))
            errs.append(1 / math.sqrt(sum(w)))
        eb = ax.errorbar(ps, taus, yerr=errs, fmt="o", ms=4, label=f"H ≈ {h:g}")
        color = eb[0].get_color()
        if ps:
            k = sum(t * math.sqrt(p) for t, p in zip(taus, ps)) / len(ps)
            pl = [min(ps) / 2, max(ps) * 2]
            ax.plot(pl, [k / math.sqrt(p) for p in pl], "--", lw=0.8, color=color, label=rf"$\tau P^{{1/2}}$ = {k:.3g} (H ≈ {h:g})")
    finish(fig, ax, d / "fig3a.png", "P", rf"$\tau = D_c / V_2$ (from {LABEL})")

    # Fig. 3b: D_c / H against V2 sqrt(m/(P d^3))
    fig, ax = plt.subplots(figsize=(4.6, 3.8))
    for h in hs:
        q = [r for r in by_h[h] if ok(r, DC)]
        xs = [r["V2"] / math.sqrt(r["P"]) for r in q]
        ys = [r[DC] / r["H2"] for r in q]
        es = [r[DC + "_err"] / r["H2"] for r in q]
        ax.errorbar(xs, ys, yerr=es, fmt="o", ms=4, label=f"H ≈ {h:g}")
    allx = [r["V2"] / math.sqrt(r["P"]) for r in rows]
    c = params.get("c") or 1.0
    xl = [min(allx) / 1.5, max(allx) * 1.5]
    ax.plot(xl, [c * x for x in xl], "k-", lw=0.8, label=rf"$D_c/H = c\,V_2\sqrt{{m/Pd^3}}$, c = {c:.3g}")
    finish(fig, ax, d / "fig3b.png", r"$V_2 \sqrt{m/(P d^3)}$", rf"$D_c / H$ (from {LABEL})")

    # mu_ss(I)
    fig, ax = plt.subplots(figsize=(4.6, 3.8))
    pts = params.get("mu_ss_points", [])
    if pts:
        groups = (("steady run", "s", "steady shear runs"), ("after the step", "o", "after the steps (μ2)"),
                  ("before the step", "^", "before the steps (at V1)"))
        for tag, fmt, lab in groups:
            q = [p for p in pts if p.get("source", "after the step").endswith(tag) or p.get("source", "").startswith(tag)]
            if q:
                ax.errorbar([p["I"] for p in q], [p["mu"] for p in q], yerr=[p["mu_err"] for p in q], fmt=fmt, ms=4, label=lab)
        lo, hi = min(p["I"] for p in pts), max(p["I"] for p in pts)
        Is = [lo * (hi / lo) ** (i / 200) for i in range(201)]
        if params.get("mu0") is not None:
            ax.plot(Is, [params["mu0"] + params["s"] * I ** params["phi"] for I in Is], "r-",
                    label=rf"$\mu_0 + sI^\phi$: {params['mu0']:.3f}, {params['s']:.3f}, {params['phi']:.3f}")
        m = params.get("midi", {})
        if "mu_1" in m:
            ax.plot(Is, [m["mu_1"] + (m["mu_2"] - m["mu_1"]) / (1 + m["I0"] / I) for I in Is], "g--", label="GDR MiDi fit")
    if params.get("power_fit", {}).get("well_determined") is False:
        ax.set_title("power-law fit NOT well determined", fontsize=8)
    finish(fig, ax, d / "mu_ss.png", "I", r"$\mu_{ss}$", log_y=False)
    for f in ("fig2.png", "fig3a.png", "fig3b.png", "mu_ss.png"):
        print(d / f)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
