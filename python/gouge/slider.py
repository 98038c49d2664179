# SPDX-License-Identifier: MIT
"""The spring-block of gouge::slider (Hatano 2009 eqs. 8-14), dimensionless: s = Omega t, x in N/(M Omega^2).

Blocks: SpringBlock(steady, evolution, mu_s, kappa, v_init) (one slip), DrivenBlock(block, v0) (one slip of
stick-slip cycles), RateStateBlock(params, mu_s, v_init, evolution) (rate-and-state). solve(block, method,
tolerances, samples) returns a Solution (summary dict + trajectory arrays); run_cycles(driven, events, ...) driven
stick-slip cycles (a CyclesResult of events, trajectory, summary); sample_at(block, times, ...) the state
at given times; closed_form(s, C, mu_s, mu_d) eqs. 11-12; methods() the method names; from_params(...) the block a
params.json and a physical block give (as `gouge slider --params`). scan(block, grid | points, method, tolerances)
solves many slips with one integrator (as `gouge slider scan`), returning a ScanResult of columns.

The friction lab's quasi-static slider (no inertia, dmu/dt = k (V_lp(t) - v)): QuasiStatic(law, k, v_init, load)
with law RateStateLaw(form, a, mu_star, V_star, states=[StateVariable(law, b, D_c), ...]) or LengthFreeLaw(steady,
tau, kappa) and load a LoadPoint (velocity_steps(t, V), slide_hold_slide(V, slide, holds)); solve_quasi_static(
problem, times, method, tolerances) returns a Solution; uniform_times(t_end, dt).
"""
import math

from ._gouge import InvalidParameter
from ._gouge import slider as _m
from . import friction as _friction
from . import params as _params

Tolerances = _m.Tolerances
SpringBlock = _m.SpringBlock
DrivenBlock = _m.DrivenBlock
RateStateBlock = _m.RateStateBlock
run_cycles = _m.run_cycles
CyclesResult = _m.CyclesResult
Solution = _m.Solution
solve = _m.solve
sample_at = _m.sample_at
closed_form = _m.closed_form
relaxation_curve = _m.relaxation_curve
methods = _m.methods
scan = _m.scan
ScanResult = _m.ScanResult
LoadPoint = _m.LoadPoint
velocity_steps = _m.velocity_steps
slide_hold_slide = _m.slide_hold_slide
uniform_times = _m.uniform_times
StateVariable = _m.StateVariable
RateStateLaw = _m.RateStateLaw
LengthFreeLaw = _m.LengthFreeLaw
QuasiStatic = _m.QuasiStatic
solve_quasi_static = _m.solve_quasi_static


def _invalid(field, value, allowed):
    error = InvalidParameter(f"{field} = {value} is not allowed: allowed {allowed}")
    error.field, error.value, error.allowed, error.scope = field, value, allowed, "slider"
    raise error


def _positive(name, value):
    if value is None:
        _invalid(name, "missing", "> 0 (SI units)")
    if not (isinstance(value, (int, float)) and math.isfinite(value) and value > 0):
        _invalid(name, repr(value), "> 0 (SI units)")
    return float(value)


def from_params(params, *, M, N, d, m, H, P=None, stiffness=None, Omega=None, mu_s=0.6, v_init=None):
    """The SpringBlock that `gouge slider SCENE --params FILE` solves, and the record of its derivation.

    params: a params.json path or the dict gouge.params.read() returns. The block in SI units: mass M [kg],
    spring stiffness [N/m] or angular frequency Omega [rad/s] (one of them), normal load N [N]; the layer:
    grain diameter d [m], grain mass m [kg], thickness H [m] and pressure P [Pa] (P for a relaxation time).
    The evolution law follows the params' model: tau = c (H/d) sqrt(m/(P d)) (eq. 6) gives C = Omega tau, and
    D_c = k H enters as D_c M Omega^2 / N; the steady law is Power(mu0, s, phi); kappa = sqrt(N m/d)/(M Omega).
    v_init: None gives 0, or 1e-3 for a law that does not evolve at rest (as the CLI).

    Returns (block, record): record has the keys of summary.json's "physical" (M_kg, Omega_rad_per_s, ...,
    C, D_c, kappa, length_unit_m, time_unit_s) and "law_source" (the params read).
    """
    law = _params.read(params) if not isinstance(params, dict) else params
    if law.get("model") not in _params.MODELS:
        _invalid("relaxation.model", _params._shown(law.get("model")), ", ".join(f'"{m}"' for m in _params.MODELS))
    M = _positive("block.M", M)
    N = _positive("block.N", N)
    d = _positive("layer.d", d)
    m = _positive("layer.m", m)
    H = _positive("layer.H", H)
    if (stiffness is None) == (Omega is None):
        _invalid("block.stiffness", "given with block.Omega" if stiffness is not None else "missing",
                 "exactly one of block.stiffness and block.Omega (Omega = sqrt(stiffness / M))")
    Omega = _positive("block.Omega", Omega) if Omega is not None else math.sqrt(_positive("block.stiffness", stiffness) / M)
    numbers = _friction.slider_numbers(M, Omega, N, 0.0, m, d)
    record = {"M_kg": M, "Omega_rad_per_s": Omega, "stiffness_N_per_m": M * Omega * Omega, "N_N": N, "d_m": d,
              "m_kg": m, "H_m": H}
    C = D_c = None
    if law["model"] != "slip-controlled":
        P = _positive("layer.P", P)
        tau = _friction.relaxation_time(law["c"], H, d, m, P)
        C = tau * Omega
        record.update({"tau_source": "eq. 6: tau = c (H/d) sqrt(m/(P d))", "c": law["c"], "tau_s": tau, "C": C})
    if law["model"] != "time-controlled":
        D_c_m = law["k"] * H
        D_c = D_c_m / numbers.length_unit
        record.update({"D_c_source": "D_c = k H", "k": law["k"], "D_c_m": D_c_m, "D_c": D_c})
    if law["model"] == "time-controlled":
        evolution = _friction.LengthFree(C)
    elif law["model"] == "slip-controlled":
        evolution = _friction.SlipControlled(D_c)
    else:
        evolution = _friction.Mixed(D_c, C)
    if v_init is None:
        v_init = 0.0 if evolution.evolves_at_rest else 1e-3
    record.update({"kappa": numbers.kappa, "length_unit_m": numbers.length_unit, "time_unit_s": numbers.time_unit})
    block = SpringBlock(_friction.Power(law["mu0"], law["s"], law["phi"]), evolution, mu_s=mu_s, kappa=numbers.kappa,
                        v_init=v_init)
    return block, {"physical": record, "law_source": law}


__all__ = ["Tolerances", "SpringBlock", "DrivenBlock", "RateStateBlock", "Solution", "solve", "sample_at",
           "closed_form", "methods", "from_params", "scan", "ScanResult", "LoadPoint", "velocity_steps",
           "slide_hold_slide", "uniform_times", "StateVariable", "RateStateLaw", "LengthFreeLaw", "QuasiStatic",
           "solve_quasi_static", "run_cycles", "CyclesResult", "relaxation_curve"]
