#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Draws a slide-hold-slide test of the quasi-static slider: (a) mu against time for the aging, slip and
length-free laws, (b) the healing, the peak on reloading above the friction before the hold, against the hold.

Usage: /usr/bin/python3 examples/plot_slide_hold_slide.py DIR   (reads DIR/aging, DIR/slip and DIR/length-free,
each a `gouge slider examples/scenes/slide_hold_slide*.toml --out ...` run; writes DIR/slide_hold_slide.png).
Needs Debian's python3-matplotlib, hence /usr/bin/python3.
"""
import sys

from plotting import InputError, plt, read_csv, run

HEADER = ["t", "V_lp", "load_point", "slip", "mu", "v", "theta", "theta2"]
LAWS = [("aging", "Dieterich aging"), ("slip", "Ruina slip"), ("length-free", "length-free (eq. 8)")]


def holds_and_healing(rows):
    """(hold, peak - mu before the hold) for each interval with V_lp = 0."""
    out, i = [], 0
    while i < len(rows):
        if float(rows[i]["V_lp"]) == 0.0:
            j = i
            while j < len(rows) and float(rows[j]["V_lp"]) == 0.0:
                j += 1
            if j == len(rows):
                break
            before = float(rows[i - 1]["mu"])
            hold = float(rows[j]["t"]) - float(rows[i]["t"])
            k = j
            while k < len(rows) and float(rows[k]["V_lp"]) > 0.0:
                k += 1
            peak = max(float(r["mu"]) for r in rows[j:k])
            out.append((hold, peak - before))
            i = k
        else:
            i += 1
    return out


def draw(curves, path, title=None):
    """The figure of docs/results/slide_hold_slide.png: curves is [(label, t, mu, [(hold, healing), ...]), ...],
    one per law (t and mu sequences of numbers); writes it to path."""
    fig, (ax_a, ax_b) = plt.subplots(1, 2, figsize=(11, 4.2), gridspec_kw={"width_ratios": [1.6, 1]})
    for n, (label, t, mu, hh) in enumerate(curves):
        ax_a.plot(t, mu, color=f"C{n}", lw=1, label=label)
        ax_b.plot([h for h, _ in hh], [d for _, d in hh], "o-", color=f"C{n}", label=label)
    ax_a.set_xlabel("time t [s]")
    ax_a.set_ylabel(r"friction $\mu$")
    ax_a.set_title("(a) slide at V = 1 um/s, holds of 10, 30, 100, 300, 1000 s", fontsize=10)
    ax_a.legend(fontsize=8)
    ax_b.set_xscale("log")
    ax_b.axhline(0.0, color="0.6", lw=0.8)
    ax_b.set_xlabel("hold time [s]")
    ax_b.set_ylabel(r"healing $\Delta\mu$ = peak $-$ $\mu$ before the hold")
    ax_b.set_title("(b) healing against the hold (a = 0.005, b = 0.01, D_c = 10 um, k = 0.01/um)", fontsize=10)
    ax_b.legend(fontsize=8)
    if title:
        fig.suptitle(title, fontsize=9)
    fig.tight_layout()
    fig.savefig(path, dpi=120)


def main(out):
    curves = []
    for name, label in LAWS:
        try:
            rows = read_csv(out / name / "trajectory.csv", header=HEADER)
        except InputError as e:
            raise InputError(f"{e} (run `gouge slider examples/scenes/slide_hold_slide*.toml --out {out / name}` first)") from e
        curves.append((label, [float(r["t"]) for r in rows], [float(r["mu"]) for r in rows], holds_and_healing(rows)))
    draw(curves, out / "slide_hold_slide.png")
    print(out / "slide_hold_slide.png")
    return 0


if __name__ == "__main__":
    sys.exit(run("plot_slide_hold_slide", main, sys.argv, __doc__))
