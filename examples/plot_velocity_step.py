#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Velocity-step comparison from `gouge slider velocity-step --compare`: (a) the fitted relaxation distance
against V2 for each evolution law, (b) the relaxation curves mu(slip) at the smallest and largest V2.

Usage: /usr/bin/python3 examples/plot_velocity_step.py DIR   (reads DIR/velocity_step.csv and
DIR/relaxation.csv, writes DIR/velocity_step.png). Needs python3-matplotlib.
"""
import sys

from plotting import plt, read_csv, run, save_png


def main(out):
    table = read_csv(out / "velocity_step.csv")
    curves = read_csv(out / "relaxation.csv")
    laws = list(dict.fromkeys(r["evolution"] for r in table))
    fig, (a, b) = plt.subplots(1, 2, figsize=(11, 4.2))
    for law in laws:
        rows = [r for r in table if r["evolution"] == law]
        a.loglog([float(r["V2"]) for r in rows], [float(r["D_fit"]) for r in rows], "o-", ms=4, label=law)
    a.set_xlabel("V2")
    a.set_ylabel("fitted relaxation distance D_c")
    a.set_title("D_c against V2: length-free ∝ V2, aging/slip fixed")
    a.legend()
    a.grid(True, lw=0.3)
    for law in laws:
        v2s = sorted({float(r["V2"]) for r in curves if r["evolution"] == law})
        for v2 in (v2s[0], v2s[-1]) if v2s else ():
            pts = [(float(r["slip"]), float(r["mu"])) for r in curves
                   if r["evolution"] == law and float(r["V2"]) == v2]
            s, mu = zip(*pts)
            mu_end = mu[-1]
            span = (mu[0] - mu_end) or 1.0
            b.semilogx([max(x, 1e-6) for x in s], [(m - mu_end) / span for m in mu], lw=1, label=f"{law}, V2 = {v2:g}")
    b.set_xlabel("slip after the step")
    b.set_ylabel("(mu - mu_end) / (mu(0+) - mu_end)")
    b.set_title("relaxation curves")
    b.legend(fontsize=7)
    b.grid(True, lw=0.3)
    fig.tight_layout()
    save_png(fig, out / "velocity_step.png", dpi=110)
    return 0


if __name__ == "__main__":
    sys.exit(run("plot_velocity_step", main, sys.argv, __doc__))
