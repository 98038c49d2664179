#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""Figures of a velocity-step campaign fitted by `gouge fit DIR` (DIR/analysis.json):

  DIR/fig1.png  the case closest to the paper's Fig. 1 (P = 1e-3, V2 = 3e-3): mu, H and the grains' mean
                velocity against the slip after the switch (log slip, both stages of H visible), with the fits;
  DIR/fig2.png  D against V2 for every measure (Fig. 2 per observable and mode): the usable points with their
                jackknife errors over layers, the paper's line (eq. 7, c = 1), and the fitted time-controlled (A)
                and slip-controlled (B) lines; flagged cases are drawn hollow at their value.
  DIR/fig3.png  Fig. 3a/b per measure (H.1, mu.1, v.1, v.half): the relaxation time tau = D / V2 against P at
                H ~ 12 (one symbol per V2 that both pressures ran), and against H at P = 1e-2 (one per V2 that
                two thicknesses ran), with the paper's tau = (H/d) sqrt(m/(P d)) (eq. 6, c = 1, dotted) and the
                fitted A (solid) and B (dashed) lines; hollow: flagged.

usage: plot_campaign.py DIR
"""
import json
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

MEASURES = ["H.1", "H.2.fast", "H.2.slow", "mu.1", "mu.2.slow", "v.1", "H.half", "mu.half", "v.half"]


def model(fit, x):
    if not fit:
        return None
    y = fit["y_inf"]
    for m in fit["modes"]:
        y += m["A"] * math.exp(-x / m["D"])
    return y


def fig1(a, out):
    cases = a["cases"]
    target = min(cases, key=lambda c: abs(math.log(c["P"] / 1e-3)) + abs(math.log(c["V2"] / 3e-3)))
    c = target["curve"]
    x = c["x"]
    fig, ax = plt.subplots(3, 1, figsize=(6, 8), sharex=True)
    for k, (key, label) in enumerate([("mu", r"$\mu$ (walls' mean)"), ("H", r"$H$ [d]"), ("v", r"$\langle v_x\rangle/V_2$")]):
        ax[k].errorbar(x, c[key], yerr=c[key + "_err"], fmt=".", ms=3, lw=0.6, color="k", label="DEM, %d layers" % len(target["layers"]))
        fits = target["fits"]
        for name, style in [(key + "1", "-"), (key + "2", "--")]:
            f = fits.get(name)
            if f:
                xs = [xx for xx in x if f["x_lo"] <= xx <= f["x_hi"]]
                lab = "%s, %d mode%s%s" % (name, len(f["modes"]), "" if len(f["modes"]) == 1 else "s",
                                            "" if not f["flags"] else " (flagged: " + ", ".join(f["flags"]) + ")")
                ax[k].plot(xs, [model(f, xx) for xx in xs], style, lw=1.2, label=lab)
        ax[k].set_ylabel(label)
        ax[k].legend(fontsize=7)
        ax[k].set_xscale("log")
    if target["mu_x_min"] > 0:
        ax[0].axvline(target["mu_x_min"], color="0.6", lw=0.8, ls=":")
    ax[2].set_xlabel("slip after the switch x [d]")
    ax[0].set_title("%s: V1 = %g -> V2 = %g, P = %g, H = %.2f d" % (target["group"], target["V1"], target["V2"], target["P"], target["H"]), fontsize=9)
    fig.tight_layout()
    fig.savefig(out, dpi=130)


def fig2(a, out):
    cases = a["cases"]
    groups = sorted({c["group"] for c in cases})
    colors = {g: "C%d" % i for i, g in enumerate(groups)}
    n = len(MEASURES)
    cols = 3
    rows = (n + cols - 1) // cols
    fig, axes = plt.subplots(rows, cols, figsize=(4 * cols, 3.2 * rows))
    for ax, name in zip(axes.flat, MEASURES):
        sc = a["scaling"].get(name, {})
        for g in groups:
            for c in cases:
                if c["group"] != g:
                    continue
                m = c["measures"][name]
                if m["D"] is None:
                    continue
                err = m["D_err_jackknife"] if m["D_err_jackknife"] is not None else m["D_err_fit"]
                ax.errorbar([c["V2"]], [m["D"]], yerr=[err], fmt="o", color=colors[g],
                            mfc=colors[g] if m["usable"] else "none", ms=5)
            ax.plot([], [], "o", color=colors[g], label=g)
        v2 = sorted({c["V2"] for c in cases})
        if v2:
            lo, hi = min(v2) / 1.5, max(v2) * 1.5
            for g in groups:
                gc = [c for c in cases if c["group"] == g]
                P, H = gc[0]["P"], gc[0]["H"]
                ax.plot([lo, hi], [lo * H / math.sqrt(P), hi * H / math.sqrt(P)], ":", color=colors[g], lw=0.8)
                hyp = sc.get("hypotheses")
                if hyp:
                    cA = hyp["A"]["values"]["c"]["value"]
                    kB = hyp["B"]["values"]["k"]["value"]
                    ax.plot([lo, hi], [cA * lo * H / math.sqrt(P), cA * hi * H / math.sqrt(P)], "-", color=colors[g], lw=0.8)
                    ax.plot([lo, hi], [kB * H, kB * H], "--", color=colors[g], lw=0.8)
        hyp = sc.get("hypotheses")
        title = name
        if hyp:
            title += ": %s (p_A %.2g, p_B %.2g)" % (hyp["verdict"], hyp["A"]["p_value"], hyp["B"]["p_value"])
        ax.set_title(title, fontsize=8)
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("V2")
        ax.set_ylabel("D [d]")
    for ax in list(axes.flat)[n:]:
        ax.axis("off")
    axes.flat[0].legend(fontsize=7)
    fig.suptitle("D against V2; dotted: the paper's eq. 7 (c = 1), solid: fitted A, dashed: fitted B; hollow: flagged", fontsize=9)
    fig.tight_layout()
    fig.savefig(out, dpi=120)


FIG3_MEASURES = ["H.1", "mu.1", "v.1", "v.half"]


def fig3(a, out):
    cases = a["cases"]
    v2s = sorted({c["V2"] for c in cases})
    marks = {v: "osD^v<>"[i % 7] for i, v in enumerate(v2s)}
    fig, axes = plt.subplots(2, len(FIG3_MEASURES), figsize=(3.6 * len(FIG3_MEASURES), 6.4))
    for col, name in enumerate(FIG3_MEASURES):
        hyp = a["scaling"].get(name, {}).get("hypotheses")
        for row, (var, other, fixed, label) in enumerate([("P", "H", 12.0, "P"), ("H", "P", 1e-2, "H [d]")]):
            ax = axes[row][col]
            # cases at the fixed value of the other variable (H within 25 % of 12, or P = 1e-2)
            sel = [c for c in cases if (abs(c["H_target"] - fixed) < 0.25 * fixed if other == "H" else c["P"] == fixed)]
            for v in v2s:
                pts = [c for c in sel if c["V2"] == v and c["measures"][name]["D"] is not None]
                if len({c[var] for c in pts}) < 2:
                    continue  # tau against var needs two values of it at this V2
                color = "C%d" % v2s.index(v)
                for c in pts:
                    m = c["measures"][name]
                    err = m["D_err_jackknife"] if m["D_err_jackknife"] is not None else m["D_err_fit"]
                    ax.errorbar([c[var]], [m["D"] / v], yerr=[err / v], fmt=marks[v], color=color,
                                mfc=color if m["usable"] else "none", ms=5)
                xs = sorted(c[var] for c in pts)
                lo, hi = xs[0] / 1.3, xs[-1] * 1.3
                grid = [lo * (hi / lo) ** (i / 20) for i in range(21)]
                def tau0(x, c=pts[0]):  # (H/d) sqrt(m/(P d)) with the other variable at the cases' value
                    H = x if var == "H" else c["H"]
                    P = x if var == "P" else c["P"]
                    return H / math.sqrt(P)
                ax.plot(grid, [tau0(x) for x in grid], ":", color=color, lw=0.8)
                if hyp:
                    cA = hyp["A"]["values"]["c"]["value"]
                    kB = hyp["B"]["values"]["k"]["value"]
                    ax.plot(grid, [cA * tau0(x) for x in grid], "-", color=color, lw=0.8)
                    Hs = [x if var == "H" else pts[0]["H"] for x in grid]
                    ax.plot(grid, [kB * H / v for H in Hs], "--", color=color, lw=0.8)
                ax.plot([], [], marks[v], color=color, label="V2 = %g" % v)
            ax.set_xscale("log")
            ax.set_yscale("log")
            ax.set_xlabel(label)
            ax.set_ylabel("tau = D / V2")
            ax.set_title("%s (%s): tau against %s at %s = %g" % (name, "ab"[row], var, other, fixed), fontsize=8)
            if ax.get_legend_handles_labels()[0]:
                ax.legend(fontsize=6)
    fig.suptitle("Fig. 3a/b: dotted the paper's eq. 6 (c = 1), solid fitted A, dashed fitted B; hollow: flagged", fontsize=9)
    fig.tight_layout()
    fig.savefig(out, dpi=120)


def main():
    if len(sys.argv) != 2:
        print(__doc__)
        return 2
    d = sys.argv[1]
    with open(d + "/analysis.json") as f:
        a = json.load(f)
    fig1(a, d + "/fig1.png")
    fig2(a, d + "/fig2.png")
    fig3(a, d + "/fig3.png")
    print("wrote %s/fig1.png, %s/fig2.png, %s/fig3.png" % (d, d, d))
    return 0


if __name__ == "__main__":
    sys.exit(main())
