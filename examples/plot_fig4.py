#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Draws Hatano 2009 Fig. 4 from a `gouge slider` run: (a) mu against v during the slip, (b) v against time.

Units are the slider's: time Omega t, velocity N/(M Omega), slip N/(M Omega^2). The law's prefactor s of
mu_ss = mu0 + s I^phi appears only in the title's parameter list, never as time.

Usage: /usr/bin/python3 examples/plot_fig4.py DIR   (reads DIR/trajectory.csv and DIR/summary.json,
writes DIR/fig4.png). Needs Debian's python3-matplotlib, hence /usr/bin/python3.
"""
import sys

from plotting import InputError, plt, read_csv, read_json, run


def main(out):
    try:
        rows = read_csv(out / "trajectory.csv", header=["t", "x", "v", "mu", "mu_ss"])
        summary = read_json(out / "summary.json")
    except InputError as e:
        raise InputError(f"{e} (run `gouge slider ... --out {out}` first)") from e
    t = [float(r["t"]) for r in rows]
    v = [float(r["v"]) for r in rows]
    mu = [float(r["mu"]) for r in rows]
    mu_ss = [float(r["mu_ss"]) for r in rows]

    law = summary["law"]
    params = ", ".join(f"{k} = {law[k]:g}" for k in law if k != "name")
    # The length-free law has C = Omega tau; a slip-controlled law has D_c instead (no C).
    evolution = summary.get("evolution_law") or {}
    relax = f"C = {summary['C']:g}" if summary.get("C") is not None else \
        ", ".join(f"{k} = {evolution[k]:g}" for k in evolution if k != "name")
    title = (f"{law['name']} law ({params}), {summary.get('evolution', 'length-free')}: {relax}, "
             f"mu_s = {summary['mu_s']:g}, kappa = {summary['kappa']:g}, {summary['method']}")

    fig, (ax_a, ax_b) = plt.subplots(1, 2, figsize=(10, 4.2))
    ax_a.plot(v, mu, color="C0", label=r"$\mu$ (transient)")
    ax_a.plot(v, mu_ss, color="C1", ls="--", label=r"$\mu_{ss}(\kappa v)$ (steady)")
    ax_a.set_xlabel(r"$v = dx/d(\Omega t)$  [$N/(M\Omega)$]")
    ax_a.set_ylabel(r"$\mu$")
    ax_a.set_title("(a) friction against slip velocity")
    ax_a.legend(loc="best")

    ax_b.plot(t, v, color="C0")
    ax_b.axvline(summary["stop_time"], color="0.6", ls=":", lw=1)
    ax_b.plot([summary["t_v_max"]], [summary["v_max"]], "o", color="C3", ms=4,
              label=f"v_max = {summary['v_max']:.6g} N/(MΩ) at Ωt = {summary['t_v_max']:.6g}")
    ax_b.set_xlabel(r"time $\Omega t$")
    ax_b.set_ylabel(r"$v$  [$N/(M\Omega)$]")
    ax_b.set_title(f"(b) velocity; stop at Ωt = {summary['stop_time']:.6g}, slip = {summary['slip']:.6g} N/(MΩ²)",
                   fontsize=10)
    ax_b.legend(loc="best", fontsize=8)

    fig.suptitle(title, fontsize=9)
    fig.tight_layout()
    png = out / "fig4.png"
    fig.savefig(png, dpi=150)
    print(png)
    return 0


if __name__ == "__main__":
    sys.exit(run("plot_fig4", main, sys.argv, __doc__))
