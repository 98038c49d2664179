#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Hatano 2009 Fig. 4 from Python: the unstable slip of a spring-block on a granular layer.

The block (eqs. 9-10, dimensionless s = Omega t): x'' = -x - mu, mu relaxing by the length-free law (eq. 8,
dmu/ds = -(mu - mu_ss)/C) towards the power law mu_ss = mu0 + s I^phi (eq. 14) with mu0 = 0.3, s = 0.2,
phi = 0.3 and C = 1 (the paper's values), from rest at x = -mu_s. The paper prints neither mu_s nor the scale
of I; as examples/scenes/fig4.toml, mu_s = 0.6 and kappa = 1 (I = v). Panel (a): mu against v during the
slip, with mu_ss(kappa v); panel (b): v against s, with the constant law mu_ss = mu0 of eqs. 11-12 beside it.

Run: /usr/bin/python3 examples/python/fig4.py [OUT_DIR]   (PYTHONPATH=build/python from a build tree)
Writes OUT_DIR/fig4.png (default out/python_fig4) and checks its own numbers before it exits (exit 1 if not).
The cells (# %%) run one by one in an editor that knows them (VS Code, Jupyter via jupytext).
"""
# %% The law and the block
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

import gouge
from gouge import friction as fr
from gouge import slider as sl

C, mu_s, kappa = 1.0, 0.6, 1.0
law = fr.Power(mu0=0.3, s=0.2, phi=0.3)
block = sl.SpringBlock(law, fr.LengthFree(C), mu_s=mu_s, kappa=kappa)
tol = sl.Tolerances(rtol=1e-8, atol=1e-12)

# %% One slip, from the start until the block stops (the stop located by root finding)
sol = sl.solve(block, "cvode-bdf", tol, samples=2001)
print(sol)
print({k: sol[k] for k in ("stop_time", "slip", "v_max", "t_v_max", "mu_min", "work", "energy_released")})

# %% The constant law mu_ss = mu0 beside it: the closed form of eqs. 11-12 and a numerical solve of the same block
constant = sl.SpringBlock(fr.Constant(law.mu0), fr.LengthFree(C), mu_s=mu_s, kappa=kappa)
exact = sl.solve(constant, "analytic", tol, samples=2001)
numeric = sl.solve(constant, "cvode-bdf", tol, samples=2001)

# %% The figure
fig, (ax_a, ax_b) = plt.subplots(1, 2, figsize=(10, 4.2))
ax_a.plot(sol.v, sol.mu, color="C0", label=r"$\mu$ (transient)")
ax_a.plot(sol.v, sol.mu_ss, color="C1", ls="--", label=r"$\mu_{ss}(\kappa v)$ (steady)")
ax_a.set_xlabel(r"$v = dx/ds$  [$N/(M\Omega)$]")
ax_a.set_ylabel(r"$\mu$")
ax_a.set_title("(a) friction against slip velocity")
ax_a.legend(loc="best")
ax_b.plot(sol.t, sol.v, color="C0", label=rf"power law, stop at s = {sol['stop_time']:.4g}")
ax_b.plot(exact.t, exact.v, color="0.5", ls=":", label=rf"constant $\mu_d = {law.mu0:g}$ (eqs. 11-12)")
ax_b.plot([sol["t_v_max"]], [sol["v_max"]], "o", color="C3", ms=4, label=f"v_max = {sol['v_max']:.4g}")
ax_b.set_xlabel(r"$s = \Omega t$")
ax_b.set_ylabel(r"$v$")
ax_b.set_title(f"(b) velocity; slip = {sol['slip']:.4g} N/(M$\\Omega^2$)")
ax_b.legend(loc="best", fontsize=8)
fig.suptitle(f"Hatano 2009 Fig. 4: mu_ss = 0.3 + 0.2 I^0.3, C = {C:g}, mu_s = {mu_s:g}, kappa = {kappa:g} "
             f"(gouge {gouge.__version__}, {sol['method']})", fontsize=9)
fig.tight_layout()
out = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else "out/python_fig4")
out.mkdir(parents=True, exist_ok=True)
fig.savefig(out / "fig4.png", dpi=150)
print(out / "fig4.png")

# %% Checks: the energy balance, the slip's shape, and the numerical method against the closed form
bound = 1000 * (tol.rtol * mu_s + tol.atol)  # the global error the tolerances promise (tests/slider/helpers.hpp)
checks = {
    "stopped": sol["status"] == "stopped" and exact["status"] == "stopped",
    "energy balance: work = (x0^2 - x_stop^2)/2": abs(sol["work"] - sol["energy_released"]) <= bound,
    "mu falls below mu_s and the slip is positive": sol["mu_min"] < mu_s and sol["slip"] > 0,
    "mu_ss(kappa v) rises with v (eq. 14)": np.all(np.diff(sol.mu_ss[: int(np.argmax(sol.v))]) >= 0),
    "the stop lies within one period": 0 < sol["stop_time"] < 2 * np.pi,
    "cvode-bdf = closed form (constant law)": abs(numeric["slip"] - exact["slip"]) <= bound
    and np.max(np.abs(numeric.v - exact.v)) <= bound,
    "the power law slips less than the constant one (mu_ss >= mu0)": sol["slip"] < exact["slip"],
}
for name, ok in checks.items():
    print(("ok    " if ok else "FAIL  ") + name)
sys.exit(0 if all(checks.values()) else 1)
