# SPDX-License-Identifier: MIT
"""gouge.slider: the module against the CLI on the Fig. 4 case (same numbers, bit for bit), every method
against the closed form (eqs. 11-12) and the closed form against its formulas, the other blocks, and the errors:
each carries the field, value and allowed range the CLI shows for the same input."""
import numpy as np
import pytest

import gouge
from gouge import friction as fr
from gouge import slider as sl
from conftest import read_run

FIG4 = dict(steady=fr.Power(0.3, 0.2, 0.3), evolution=fr.LengthFree(1.0), mu_s=0.6, kappa=1.0)
NUMERICAL = [m for m in sl.methods() if m != "analytic"]
# The global error over one slip stays within K local-error units (tests/slider/helpers.hpp, fixed beforehand).
K = 1000.0


def bound(tol, scale):
    return K * (tol.rtol * scale + tol.atol)


def test_fig4_equals_cli(cli, tmp_path):
    rc, _, err = cli("slider", "examples/scenes/fig4.toml", "--out", tmp_path)
    assert rc == 0, err
    summary, trajectory = read_run(tmp_path)
    sol = sl.solve(sl.SpringBlock(**FIG4), "cvode-bdf", sl.Tolerances(rtol=1e-8, atol=1e-12), samples=2001)
    for key in ("status", "method", "stop_time", "slip", "v_max", "t_v_max", "mu_stop", "mu_min", "t_mu_min", "x0",
                "x_stop", "work", "energy_released", "steps", "failed_steps", "rhs_evals", "jac_evals",
                "newton_iters", "mu_s", "kappa", "v_init", "law", "evolution_law", "C", "rtol", "atol", "max_steps",
                "max_time", "jacobian_I_eps", "samples", "units", "mode", "evolution"):
        assert sol.summary[key] == summary[key], key
    for column in ("t", "x", "v", "mu", "mu_ss"):
        np.testing.assert_array_equal(sol.trajectory[column], trajectory[column], err_msg=column)
    assert sol["slip"] == sol.summary["slip"] and sol.mu is sol.trajectory["mu"]


def closed_form_formulas(s, C, mu_s, mu_d):
    """Hatano 2009 eqs. 11-12 written out (x'' = -x - mu, x(0) = -mu_s, x'(0) = 0, mu = mu_d + A e^{-s/C})."""
    A, D = mu_s - mu_d, 1.0 + C * C
    e = np.exp(-s / C)
    x = -A / D * (C * np.sin(s) + np.cos(s) + C * C * e) - mu_d
    v = A / D * (np.sin(s) - C * np.cos(s) + C * e)
    return x, v, mu_d + A * e


@pytest.mark.parametrize("C", [1e-2, 1.0, 1e2])
def test_closed_form_is_eqs_11_12(C):
    s = np.linspace(0.0, 3.0, 301)
    cf = sl.closed_form(s, C=C, mu_s=0.6, mu_d=0.3)
    x, v, mu = closed_form_formulas(s, C, 0.6, 0.3)
    np.testing.assert_allclose(cf["t"], s, rtol=0, atol=0)
    np.testing.assert_allclose(cf["x"], x, rtol=0, atol=1e-14)
    np.testing.assert_allclose(cf["v"], v, rtol=0, atol=1e-14)
    np.testing.assert_allclose(cf["mu"], mu, rtol=0, atol=1e-15)
    np.testing.assert_allclose(cf["mu_ss"], 0.3, rtol=0, atol=0)
    # w from the energy balance: (mu_s^2 - x^2 - v^2) / 2
    np.testing.assert_allclose(cf["w"], 0.5 * (0.36 - x**2 - v**2), rtol=0, atol=1e-14)


@pytest.mark.parametrize("method", NUMERICAL)
@pytest.mark.parametrize("C", [1e-2, 1.0, 1e2])
def test_every_method_matches_the_closed_form(method, C):
    block = sl.SpringBlock(fr.Constant(0.3), fr.LengthFree(C), mu_s=0.6)
    tol = sl.Tolerances(rtol=1e-8, atol=1e-12)
    exact = sl.solve(block, "analytic", tol, samples=0)
    sol = sl.solve(block, method, tol, samples=401)
    assert sol["status"] == "stopped" and sol["method"] == method and len(sol.t) == 401
    x, v, mu = closed_form_formulas(sol.t, C, 0.6, 0.3)
    for got, want in ((sol.x, x), (sol.v, v), (sol.mu, mu)):
        assert np.max(np.abs(got - want)) <= bound(tol, 0.6)
    a_stop = abs(-exact["x_stop"] - exact["mu_stop"])
    assert abs(sol["stop_time"] - exact["stop_time"]) <= bound(tol, 0.6) / a_stop
    assert abs(sol["slip"] - exact["slip"]) <= bound(tol, 0.6)
    assert abs(sol["work"] - sol["energy_released"]) <= bound(tol, 0.6)
    assert sol.t[-1] == sol["stop_time"] and sol.v[-1] == 0.0


def test_analytic_stop_is_a_root_of_the_closed_form():
    exact = sl.solve(sl.SpringBlock(fr.Constant(0.3), fr.LengthFree(1.0), mu_s=0.6), "analytic")
    _, v, _ = closed_form_formulas(np.array([exact["stop_time"]]), 1.0, 0.6, 0.3)
    assert abs(v[0]) <= 1e-13 * exact["v_max"]
    assert exact["steps"] == 0 and exact["method"] == "analytic"


def test_sample_at_agrees_with_the_solve_grid():
    block = sl.SpringBlock(**FIG4)
    sol = sl.solve(block, "cvode-bdf", samples=11)
    at = sl.sample_at(block, sol.t[:-1], "cvode-bdf")
    np.testing.assert_allclose(at["x"], sol.x[:-1], rtol=0, atol=bound(sl.Tolerances(), 0.6))
    assert set(at) == {"t", "x", "v", "mu", "mu_ss", "w"}


def test_other_blocks():
    slip = sl.SpringBlock(fr.Power(), fr.SlipControlled(0.05), mu_s=0.6, v_init=1e-3)
    r = sl.solve(slip, "gsl-rk8pd", samples=51)
    assert r["status"] == "stopped" and r["evolution"] == "slip-controlled" and r["C"] is None
    assert abs(r["work"] - r["energy_released"]) <= bound(sl.Tolerances(), 0.6)
    driven = sl.DrivenBlock(sl.SpringBlock(**FIG4), v0=0.01)
    d = sl.solve(driven, "cvode-bdf", samples=21)
    assert d["mode"] == "driven" and d["v0"] == 0.01 and len(d.t) == 21
    assert d["slip"] == pytest.approx(d["x_stop"] - d["x0"] + 0.01 * d["stop_time"], rel=1e-14)
    rs = sl.RateStateBlock(fr.RateStateParams(0.01, 0.015, 1e-3, 1.0, 0.6), mu_s=0.7, v_init=1e-3,
                           evolution=fr.Slip())
    q = sl.solve(rs, "cvode-bdf", samples=31)
    assert q["status"] == "stopped" and q["evolution"] == "slip" and q.v[-1] == 1e-3
    assert rs.initial()[2] == pytest.approx(np.log(rs.params.D_c / rs.params.V_star) +
                                             (0.01 * np.log(2 / 1e-3 * np.sinh(70)) - 0.6) / 0.015, rel=1e-12)


def test_no_slip_and_block_methods():
    block = sl.SpringBlock(fr.Constant(0.6), fr.LengthFree(1.0), mu_s=0.5)
    assert not block.slips()
    r = sl.solve(block, "cvode-bdf", samples=5)
    assert r["status"] == "no_slip" and r["slip"] == 0.0 and len(r.t) == 1
    b = sl.SpringBlock(**FIG4)
    y = b.initial()
    np.testing.assert_array_equal(y, [-0.6, 0.0, 0.6, 0.0])
    # rhs takes the offset state z = y - initial() (slider/spring_block.hpp): the start is z = 0
    np.testing.assert_allclose(b.rhs(np.zeros(4)), [0.0, 0.0, -(0.6 - 0.3), 0.0], atol=0)
    J = b.jacobian(y)
    assert J.shape == (4, 4) and J[0, 1] == 1.0 and J[1, 0] == -1.0 and J[2, 2] == -1.0
    assert b.C == 1.0 and "SpringBlock(steady=Power(mu0=0.3" in repr(b)


# Bad inputs: the Python error has the CLI's field, value and allowed (the CLI shows them from the same data).
BAD = [
    ("slider.C", dict(evolution=fr.LengthFree(0.0)), ["--set", "slider.C=0"]),
    ("friction.phi", dict(steady=fr.Power(0.3, 0.2, -0.3)), ["--set", "friction.phi=-0.3"]),
    ("slider.mu_s", dict(mu_s=-0.1), ["--set", "slider.mu_s=-0.1"]),
    ("friction.kappa", dict(kappa=0.0), ["--set", "friction.kappa=0"]),
]


@pytest.mark.parametrize("field,change,cli_args", BAD, ids=[b[0] for b in BAD])
def test_bad_block_raises_what_the_cli_says(field, change, cli_args, cli, tmp_path):
    block = sl.SpringBlock(**{**FIG4, **change})
    with pytest.raises(gouge.InvalidParameter) as e:
        sl.solve(block)
    assert e.value.field == field and e.value.scope == "slider"
    with pytest.raises(gouge.InvalidParameter):
        block.validate()
    rc, _, err = cli("slider", "examples/scenes/fig4.toml", *cli_args, "--out", tmp_path / "out")
    assert rc == 2
    assert f"key '{e.value.field}' = {e.value.value} is not allowed: allowed {e.value.allowed}" in err


def test_bad_tolerances_methods_and_samples(cli, tmp_path):
    block = sl.SpringBlock(**FIG4)
    with pytest.raises(gouge.InvalidParameter) as e:
        sl.solve(block, tolerances=sl.Tolerances(rtol=2.0))
    assert (e.value.field, e.value.value, e.value.allowed) == ("solver.rtol", "2", "(0, 1)")
    rc, _, err = cli("slider", "examples/scenes/fig4.toml", "--set", "solver.rtol=2", "--out", tmp_path / "o")
    assert rc == 2 and "key 'solver.rtol' = 2 is not allowed: allowed (0, 1)" in err
    with pytest.raises(gouge.InvalidParameter) as e:
        sl.solve(block, "analytic")
    assert e.value.field == "solver.method" and "constant" in e.value.allowed
    with pytest.raises(gouge.InvalidParameter) as e:
        sl.solve(block, "euler")
    assert e.value.field == "solver.method" and e.value.value == '"euler"' and '"gsl-msbdf"' in e.value.allowed
    with pytest.raises(gouge.InvalidParameter) as e:
        sl.solve(block, samples=1)
    assert e.value.field == "output.samples"
    with pytest.raises(gouge.InvalidParameter) as e:
        sl.sample_at(block, [0.0, 2.0, 1.0])
    assert e.value.field == "times"
    with pytest.raises(gouge.InvalidParameter) as e:
        sl.SpringBlock(fr.Power(), fr.SlipControlled(0.1)).validate()
    assert e.value.field == "slider.v_init" and e.value.value == "0"


def test_solver_failure_carries_where_and_why():
    with pytest.raises(gouge.SolverFailure) as e:
        sl.solve(sl.SpringBlock(**FIG4), "cvode-bdf", sl.Tolerances(max_steps=3))
    assert e.value.method == "cvode-bdf" and 0.0 <= e.value.t_reached < 4.0 and e.value.backend_message
    assert isinstance(e.value, RuntimeError)


def read_csv_columns(path):
    import csv

    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    return {k: np.array([float(r[k]) for r in rows]) for k in rows[0]}


def test_cycles_equal_cli(cli, tmp_path):
    """examples/scenes/cycles.toml: 5 events of the constant law driven at v0 = 0.01, as `gouge slider` writes them."""
    import json

    rc, _, err = cli("slider", "examples/scenes/cycles.toml", "--out", tmp_path)
    assert rc == 0, err
    events = read_csv_columns(tmp_path / "events.csv")
    trajectory = read_csv_columns(tmp_path / "trajectory.csv")
    summary = json.loads((tmp_path / "summary.json").read_text())
    driven = sl.DrivenBlock(sl.SpringBlock(fr.Constant(0.3), fr.LengthFree(1.0), mu_s=0.6), v0=0.01)
    c = sl.run_cycles(driven, events=5, method="cvode-bdf", tolerances=sl.Tolerances(rtol=1e-10, atol=1e-14),
                      samples_per_event=max(50, 2000 // 5))
    assert list(c.events) == list(events) and list(c.trajectory)[:5] == ["t", "x", "v", "mu", "mu_ss"]
    for k, v in events.items():
        np.testing.assert_array_equal(c.events[k], v, err_msg=k)
    for k in ("t", "x", "v", "mu", "mu_ss"):
        np.testing.assert_array_equal(c.trajectory[k], trajectory[k], err_msg=k)
    np.testing.assert_array_equal(c.trajectory["slipping"], trajectory["slipping"] == 1)
    for key in ("mode", "status", "events", "v0", "slip", "duration", "stress_drop", "recurrence", "mu_s", "kappa",
                "law", "evolution_law", "method", "rtol", "atol", "max_steps", "units"):
        assert c[key] == summary[key], key
    # every slip starts from the same threshold: the cycles repeat, and the first is solve()'s slip of the block
    np.testing.assert_allclose(c.events["slip"], c.events["slip"][0], rtol=1e-9)
    assert c.events["slip"][0] == sl.solve(driven, "cvode-bdf", sl.Tolerances(rtol=1e-10, atol=1e-14))["slip"]
    with pytest.raises(gouge.InvalidParameter) as e:
        sl.run_cycles(driven, events=0)
    assert e.value.field == "slider.events"
    with pytest.raises(gouge.SolverFailure):
        sl.run_cycles(sl.DrivenBlock(driven.block, v0=10.0), events=2)


@pytest.mark.parametrize("evolution", ["mixed", "aging"])
def test_relaxation_curve_equals_cli(evolution, cli, tmp_path):
    """`gouge slider velocity-step` at one V2 = 2 (V1 = V2 / 10): its relaxation.csv (every 4th sample of the
    400 it fits, to 10 significant digits)."""
    rc, _, err = cli("slider", "velocity-step", "--set", "step.points=1", "--set", "step.V2_min=2", "--set",
                     "step.V2_max=2", "--set", f'friction.evolution="{evolution}"', "--set", "friction.D_c=0.5",
                     *(["--set", "friction.tau=0.3"] if evolution == "mixed" else []), "--out", tmp_path)
    assert rc == 0, err
    want = read_csv_columns_text(tmp_path / "relaxation.csv")
    if evolution == "mixed":
        c = sl.relaxation_curve(fr.Power(0.3, 0.2, 0.3), fr.Mixed(0.5, 0.3), 0.2, 2.0, samples=400, kappa=1.0)
    else:
        c = sl.relaxation_curve(fr.RateStateParams(0.01, 0.015, 0.5, 1.0, 0.6), fr.Aging(), 0.2, 2.0, samples=400)
    assert len(c["mu"]) == 400 and len(want["mu"]) == 100
    for k in ("slip", "t", "mu"):
        np.testing.assert_allclose(c[k][::4], want[k], rtol=6e-10, atol=0, err_msg=k)


def read_csv_columns_text(path):
    import csv

    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    return {k: np.array([float(r[k]) for r in rows]) for k in rows[0] if k != "evolution"}


def test_relaxation_curve_of_the_length_free_law_is_eq_3():
    """mu relaxes as exp(-t/tau) over the slip tau V2 (eq. 3); RK4 with 50 substeps a sample is exact to ~1e-12."""
    steady = fr.Power(0.3, 0.2, 0.3)
    c = sl.relaxation_curve(steady, fr.LengthFree(2.0), 0.1, 1.0, samples=101)
    a, b = steady.mu_ss(0.1), steady.mu_ss(1.0)
    np.testing.assert_allclose(c["mu"], b + (a - b) * np.exp(-c["t"] / 2.0), rtol=0, atol=1e-12)
    assert c["t"][-1] == pytest.approx(12 * 2.0) and np.array_equal(c["slip"], 1.0 * c["t"])
    for kwargs, field in ((dict(V1=0.0, V2=1.0), "V1"), (dict(V1=1.0, V2=-1.0), "V2"), (dict(V1=1, V2=2, samples=1), "samples")):
        with pytest.raises(gouge.InvalidParameter) as e:
            sl.relaxation_curve(steady, fr.LengthFree(2.0), **kwargs)
        assert e.value.field == field
    with pytest.raises(gouge.InvalidParameter) as e:
        sl.relaxation_curve(steady, fr.LengthFree(0.0), 0.1, 1.0)
    assert e.value.field == "slider.C"
