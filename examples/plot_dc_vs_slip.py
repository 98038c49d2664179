#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Draws the paper's spring-block claim as measured (Hatano 2009 eq. 13): the apparent D_c = [x(tau) + mu_s]
N/(M Omega^2) against the total slip, for the constant and the power law, over C = Omega tau.

Usage: /usr/bin/python3 examples/plot_dc_vs_slip.py DIR   (reads DIR/slider_dc_vs_slip.csv, the table of
`example_dc_vs_slip DIR/slider_dc_vs_slip.csv` (examples/api/dc_vs_slip.cpp); writes DIR/slider_dc_vs_slip.png).
Needs Debian's python3-matplotlib, hence /usr/bin/python3.
"""
import math
import sys

from plotting import plt, read_csv, run


def main(out):
    rows = read_csv(out / "slider_dc_vs_slip.csv", header=["law", "C", "D_c", "slip", "D_c_over_slip", "stop_time"])
    fig, (ax_a, ax_b) = plt.subplots(1, 2, figsize=(11, 4.3))
    for n, law in enumerate(["constant", "power"]):
        rs = [r for r in rows if r["law"] == law]
        C = [float(r["C"]) for r in rs]
        label = {"constant": r"constant $\mu_d$ = 0.3", "power": r"$\mu_{ss}$ = 0.3 + 0.2 $I^{0.3}$ (Fig. 4)"}[law]
        ax_a.loglog(C, [float(r["D_c"]) for r in rs], "o-", ms=3, color=f"C{n}", label=f"D_c, {label}")
        ax_a.loglog(C, [float(r["slip"]) for r in rs], "--", color=f"C{n}", label=f"total slip, {law}")
        ax_b.loglog(C, [float(r["D_c_over_slip"]) for r in rs], "o-", ms=3, color=f"C{n}", label=label)
    Cs = [10 ** (k / 4) for k in range(-16, 5)]
    ax_b.loglog(Cs, [(0.5 - math.exp(-1)) * c * c / 2 for c in Cs], ":", color="0.3", label=r"$(1/2 - 1/e)\,C^2/2$ (closed form, C $\ll$ 1)")
    ax_b.axvline(1e-4, color="C3", lw=0.8)
    ax_b.text(1.3e-4, 1e-6, "seismogenic\nC ~ 1e-4", color="C3", fontsize=8)
    ax_a.set_xlabel(r"C = $\Omega\tau$")
    ax_a.set_ylabel(r"length [N/(M$\Omega^2$)]")
    ax_a.set_title(r"(a) D_c = x($\tau$) + $\mu_s$ (eq. 13) and the total slip, $\mu_s$ = 0.6", fontsize=10)
    ax_a.legend(fontsize=7)
    ax_b.set_xlabel(r"C = $\Omega\tau$")
    ax_b.set_ylabel("D_c / total slip")
    ax_b.set_title("(b) D_c is the whole slip only where the block stops before t = tau", fontsize=10)
    ax_b.legend(fontsize=7, loc="lower right")
    fig.tight_layout()
    fig.savefig(out / "slider_dc_vs_slip.png", dpi=120)
    print(out / "slider_dc_vs_slip.png")
    return 0


if __name__ == "__main__":
    sys.exit(run("plot_dc_vs_slip", main, sys.argv, __doc__))
