#!/usr/bin/python3
# SPDX-License-Identifier: MIT
"""Slide-hold-slide on the friction lab's quasi-static spring-slider, from Python.

No inertia: the spring force is the friction at all times, dmu/dt = k (V_lp(t) - v), with v from the friction law.
The load point slides at V = 1 (um/s) for 100 s, is held (V_lp = 0) for 10, 30, 100, 300 and 1000 s with 100 s of
sliding after each; k = 0.01 /um (20 k_c). Three laws, as examples/scenes/slide_hold_slide*.toml and
docs/results/slide_hold_slide.png: rate-and-state (a = 0.005, b = 0.01, D_c = 10 um, the logarithmic form as
rsfmodel writes it) with Dieterich's aging law and Ruina's slip law, and the length-free law of Hatano 2009 (eq. 8,
mu_ss = 0.55 + 0.05 I^0.3, tau = 10 s). Panel (a): mu against time; panel (b): the healing (the peak on reloading
above mu just before the hold) against the hold.

Run: /usr/bin/python3 examples/python/slide_hold_slide.py [OUT_DIR]   (PYTHONPATH=build/python from a build tree)
Writes OUT_DIR/slide_hold_slide.png (default out/python_slide_hold_slide) and checks its own numbers before it
exits (exit 1 if not), among them the healing table of docs/results/slide_hold_slide.md (made by the CLI).
The cells (# %%) run one by one in an editor that knows them (VS Code, Jupyter via jupytext).
"""
# %% The load point and the laws
import pathlib
import re
import sys

import numpy as np

import gouge
from gouge import friction as fr
from gouge import slider as sl

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parents[1]))  # examples/: the CLI's plot script
from plot_slide_hold_slide import LAWS, draw, holds_and_healing  # noqa: E402  (matplotlib with the Agg backend)

V, slide, holds = 1.0, 100.0, [10.0, 30.0, 100.0, 300.0, 1000.0]
load = sl.slide_hold_slide(V, slide, holds)
t_end = load.t[-1] + slide
times = sl.uniform_times(t_end, 0.5)
tol = sl.Tolerances(rtol=1e-10, atol=1e-12)


def rate_state(evolution):
    return sl.RateStateLaw("logarithmic", a=0.005, mu_star=0.6, V_star=1.0,
                           states=[sl.StateVariable(evolution, b=0.01, D_c=10.0)])


laws = {"aging": rate_state(fr.Aging()), "slip": rate_state(fr.Slip()),
        "length-free": sl.LengthFreeLaw(fr.Power(0.55, 0.05, 0.3), tau=10.0, kappa=1.0)}

# %% The three runs
runs = {name: sl.solve_quasi_static(sl.QuasiStatic(law, k=1e-2, v_init=1.0, load=load), times, "cvode-bdf", tol)
        for name, law in laws.items()}
for name, sol in runs.items():
    print(name, sol)


# %% Healing: the peak on reloading above mu just before each hold (as examples/plot_slide_hold_slide.py reads it
# from the CLI's trajectory.csv)
def healing(sol):
    """[(hold, peak - mu before the hold), ...] for each interval with V_lp = 0."""
    rows = [{"t": t, "V_lp": v, "mu": mu} for t, v, mu in zip(sol.t, sol.V_lp, sol.mu)]
    return np.array(holds_and_healing(rows))


heal = {name: healing(sol) for name, sol in runs.items()}
print("hold  " + "  ".join(f"{n:>11}" for n in heal))
for row in range(len(holds)):
    print(f"{heal['aging'][row, 0]:4g}  " + "  ".join(f"{h[row, 1]:11.5f}" for h in heal.values()))

# %% The figure: docs/results/slide_hold_slide.png's, drawn by the same function
out = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else "out/python_slide_hold_slide")
out.mkdir(parents=True, exist_ok=True)
draw([(label, runs[name].t, runs[name].mu, heal[name]) for name, label in LAWS], out / "slide_hold_slide.png",
     f"quasi-static slide-hold-slide from Python (gouge {gouge.__version__}, cvode-bdf)")
print(out / "slide_hold_slide.png")


# %% Checks: the holds found, healing by law, and the table the CLI made (docs/results/slide_hold_slide.md)
def documented_table():
    """{hold: [aging, slip, length-free]} from the table of docs/results/slide_hold_slide.md, if it is there."""
    doc = pathlib.Path(__file__).resolve().parents[2] / "docs/results/slide_hold_slide.md"
    if not doc.exists():
        return None
    rows = re.findall(r"^\| (\d+) \| ([-\d.]+) \| ([-\d.]+) \| ([-\d.]+) \|$", doc.read_text(), re.M)
    return {float(r[0]): [float(x) for x in r[1:]] for r in rows}


aging, slip, length_free = heal["aging"][:, 1], heal["slip"][:, 1], heal["length-free"][:, 1]
per_decade = (aging[-1] - aging[-3]) / np.log10(holds[-1] / holds[-3])
checks = {
    "five holds of the given lengths": np.array_equal(heal["aging"][:, 0], holds),
    "aging heals more the longer the hold": np.all(np.diff(aging) > 0) and aging[0] > 0,
    "slip heals, less than aging": np.all(slip > 0) and np.all(slip < aging),
    "length-free does not heal: no peak above mu before the hold (it returns from below)": np.all(length_free <= 0.0),
    "aging heals below b ln 10 = 0.023 per decade (creep during the hold)": 0.005 < per_decade < 0.01 * np.log(10),
    "steady sliding at V before the first hold: mu = mu*": abs(runs["aging"].mu[int(slide / 0.5)] - 0.6) < 1e-8,
}
table = documented_table()
if table is not None:
    checks["the healing of docs/results/slide_hold_slide.md to its 5 decimals"] = len(table) == len(holds) and all(
        abs(heal[name][row, 1] - table[h][col]) <= 5e-6 + 1e-12
        for row, h in enumerate(holds) for col, name in enumerate(laws))
for name, ok in checks.items():
    print(("ok    " if ok else "FAIL  ") + name)
sys.exit(0 if all(checks.values()) else 1)
