# SPDX-License-Identifier: MIT
"""gouge.slider's quasi-static slider: rsfmodel's published velocity-step case (jrleeman/rsfmodel,
tests/rsf_tests.py, the values tests/slider/test_quasi_static.cpp checks) to the digits it publishes, the module
against `gouge slider` in quasi-static mode on the slide-hold-slide scenes of docs/results/slide_hold_slide.png
(the same numbers, bit for bit), the load-point histories, and the errors."""
import csv
import json

import numpy as np
import pytest

import gouge
from gouge import friction as fr
from gouge import slider as sl

NUMERICAL = [m for m in sl.methods() if m != "analytic"]


def rsfmodel_case(form="logarithmic"):
    """rsfmodel's TestDeiterichOneStateVar: mu0 = 0.6, a = 0.005, b = 0.01, D_c = 10, k = 1e-3, v = v_ref = 1, the
    load point at 1 until t = 10 and at 10 from then on, the aging law."""
    law = sl.RateStateLaw(form, a=0.005, mu_star=0.6, V_star=1.0, states=[sl.StateVariable(fr.Aging(), 0.01, 10.0)])
    return sl.QuasiStatic(law, k=1e-3, v_init=1.0, load=sl.velocity_steps([0.0, 10.0], [1.0, 10.0]))


# v = V* exp((mu - psi)/a) amplifies an error of mu by v/a = 7000 at the peak: its 8 published decimals need
# mu to 1e-12 (tests/slider/test_quasi_static.cpp).
TIGHT = sl.Tolerances(rtol=1e-13, atol=1e-15)


def almost_equal_8(actual, desired):
    """numpy.testing.assert_almost_equal(actual, desired, 8), as rsfmodel checks."""
    return abs(actual - desired) < 1.5e-8


@pytest.mark.parametrize("method", ["cvode-bdf", "cvode-adams", "gsl-msbdf", "gsl-rk8pd"])
def test_rsfmodel_velocity_step_extremes(method):
    times = sl.uniform_times(40.0, 0.01)
    assert len(times) == 4001
    sol = sl.solve_quasi_static(rsfmodel_case(), times, method, TIGHT)
    assert sol["restarts"] == 1 and sol["samples"] == 4001 and sol["method"] == method
    mu, theta, v = sol.mu, sol.theta, sol.v
    assert np.argmax(mu) == 1129 and almost_equal_8(mu.max(), 0.60784356)
    assert np.argmin(mu) == 1322 and almost_equal_8(mu.min(), 0.58362349)
    assert np.argmax(theta) == 0 and almost_equal_8(theta.max(), 10.0)
    assert np.argmin(theta) == 1282 and almost_equal_8(theta.min(), 0.51710192)
    assert np.argmax(v) == 1231 and almost_equal_8(v.max(), 35.26869330)
    assert np.argmin(v) == 0 and almost_equal_8(v.min(), 1.0)
    assert sol["mu_max"] == mu.max() and sol["v_max"] == v.max() and np.all(sol.theta2 == 0.0)


def test_rsfmodel_velocity_step_friction():
    mu_true = [0.6] * 11 + [
        0.60720485, 0.60186637, 0.5840091, 0.58563096, 0.58899543, 0.58998186, 0.58879751, 0.58803412, 0.58825653,
        0.58858313, 0.58860319, 0.58848625, 0.58844431, 0.58847472, 0.58849913, 0.58849522, 0.58848506, 0.58848348,
        0.58848674, 0.5884883, 0.58848756, 0.58848677, 0.5884868, 0.58848711, 0.58848718, 0.5884871, 0.58848704,
        0.58848706, 0.58848708, 0.58848708]
    sol = sl.solve_quasi_static(rsfmodel_case(), np.arange(41.0), "cvode-bdf", TIGHT)
    assert len(sol.mu) == len(mu_true)
    assert all(almost_equal_8(a, b) for a, b in zip(sol.mu, mu_true))
    assert sol["mu_end"] == pytest.approx(0.6 + (0.005 - 0.01) * np.log(10.0), abs=1e-7)
    # the forms agree to exp(-2 mu/a); slip_rate inverts either
    reg = sl.solve_quasi_static(rsfmodel_case("regularized"), np.arange(41.0), "cvode-bdf", TIGHT)
    np.testing.assert_allclose(reg.mu, sol.mu, rtol=0, atol=1e-9)
    psi = 0.6 + 0.01 * np.log(sol.theta / 10.0)
    for form, s in (("logarithmic", sol), ("regularized", reg)):
        psi = 0.6 + 0.01 * np.log(s.theta / 10.0)
        np.testing.assert_allclose(fr.slip_rate(form, 0.005, 1.0, s.mu, psi), s.v, rtol=1e-12)


def read_trajectory(path):
    with open(path, newline="") as f:
        rows = list(csv.DictReader(f))
    return {k: np.array([float(r[k]) for r in rows]) for k in rows[0]}


def shs_problem(evolution):
    """examples/scenes/slide_hold_slide.toml (aging, slip) and slide_hold_slide_length_free.toml."""
    load = sl.slide_hold_slide(1.0, 100.0, [10, 30, 100, 300, 1000])
    if evolution == "length-free":
        law = sl.LengthFreeLaw(fr.Power(0.55, 0.05, 0.3), tau=10.0, kappa=1.0)
    else:
        law = sl.RateStateLaw(a=0.005, states=[sl.StateVariable(fr.make_state_evolution(evolution), 0.01, 10.0)])
    return sl.QuasiStatic(law, k=1e-2, v_init=1.0, load=load)


@pytest.mark.parametrize("evolution", ["aging", "slip", "length-free"])
def test_slide_hold_slide_equals_cli(evolution, cli, tmp_path):
    if evolution == "length-free":
        args = ["examples/scenes/slide_hold_slide_length_free.toml"]
    else:
        args = ["examples/scenes/slide_hold_slide.toml", "--set", f'friction.evolution="{evolution}"']
    rc, _, err = cli("slider", *args, "--out", tmp_path)
    assert rc == 0, err
    trajectory = read_trajectory(tmp_path / "trajectory.csv")
    summary = json.loads((tmp_path / "summary.json").read_text())
    sol = sl.solve_quasi_static(shs_problem(evolution), sl.uniform_times(2040.0, 0.5), "cvode-bdf",
                                sl.Tolerances(rtol=1e-10, atol=1e-12))
    assert list(sol.trajectory) == list(trajectory)
    for column, values in trajectory.items():
        np.testing.assert_array_equal(sol.trajectory[column], values, err_msg=column)
    for key in ("mode", "evolution", "status", "method", "t_end", "mu_end", "v_end", "slip", "mu_max", "mu_min",
                "v_max", "steps", "failed_steps", "rhs_evals", "restarts", "samples", "rtol", "atol", "max_steps"):
        assert sol[key] == summary[key], key
    assert sol["restarts"] == 10 and sol.t[-1] == 2040.0


def test_load_points():
    lp = sl.slide_hold_slide(1.0, 50.0, [10.0, 100.0])
    np.testing.assert_array_equal(lp.t, [0.0, 50.0, 60.0, 110.0, 210.0])
    np.testing.assert_array_equal(lp.V, [1.0, 0.0, 1.0, 0.0, 1.0])
    np.testing.assert_array_equal(lp.velocity([0.0, 55.0, 65.0, 150.0, 300.0]), [1.0, 0.0, 1.0, 0.0, 1.0])
    assert lp.displacement(70.0) == pytest.approx(60.0) and lp.kind == "steps"
    np.testing.assert_array_equal(lp.break_points(100.0), [50.0, 60.0])
    table = sl.LoadPoint([0.0, 10.0], [1.0, 3.0], kind="table")
    assert table.velocity(5.0) == 2.0 and table.displacement(10.0) == pytest.approx(20.0)
    # a table ramp on the length-free law with constant mu_ss: v follows V_lp, mu stays at mu_d
    q = sl.QuasiStatic(sl.LengthFreeLaw(fr.Constant(0.5), tau=2.0), k=0.1, v_init=1.0, load=table)
    sol = sl.solve_quasi_static(q, sl.uniform_times(20.0, 0.5), "gsl-rk8pd", TIGHT)
    np.testing.assert_allclose(sol.mu, 0.5, rtol=0, atol=1e-12)
    np.testing.assert_allclose(sol.slip, sol.load_point, rtol=1e-9, atol=1e-12)
    assert "QuasiStatic(law=LengthFreeLaw(steady=Constant(mu_d=0.5)" in repr(q)


def test_two_state_variables_and_every_method():
    one = rsfmodel_case()
    two = rsfmodel_case()
    two.law = sl.RateStateLaw(a=0.005, states=[sl.StateVariable(fr.Aging(), 0.01, 10.0), sl.StateVariable(fr.Slip(), 0.0, 3.0)])
    times = np.arange(41.0)
    a = sl.solve_quasi_static(one, times, "cvode-bdf", TIGHT)
    b = sl.solve_quasi_static(two, times, "cvode-bdf", TIGHT)
    np.testing.assert_allclose(b.mu, a.mu, rtol=0, atol=1e-9)
    assert b.theta2[-1] == pytest.approx(0.3, rel=1e-6) and two.size() == 4
    for method in NUMERICAL:
        s = sl.solve_quasi_static(one, times, method, sl.Tolerances(rtol=1e-10, atol=1e-12))
        np.testing.assert_allclose(s.mu, a.mu, rtol=0, atol=1e-7, err_msg=method)


BAD = [
    ("slider.k", lambda q: setattr(q, "k", 0.0)),
    ("slider.v_init", lambda q: setattr(q, "v_init", 0.0)),
    ("load_point.t", lambda q: setattr(q, "load", sl.velocity_steps([0.0, 5.0, 5.0], [1.0, 2.0, 3.0]))),
    ("load_point.V", lambda q: setattr(q, "load", sl.velocity_steps([0.0, 5.0], [1.0, -2.0]))),
    ("load_point.V", lambda q: setattr(q, "load", sl.velocity_steps([0.0, 5.0], [1.0]))),
    ("friction.states", lambda q: setattr(q, "law", sl.RateStateLaw(states=[]))),
    ("friction.D_c", lambda q: setattr(q, "law", sl.RateStateLaw(states=[sl.StateVariable(D_c=0.0)]))),
    ("friction.tau", lambda q: setattr(q, "law", sl.LengthFreeLaw(fr.Constant(0.5), tau=0.0))),
]


@pytest.mark.parametrize("field,change", BAD, ids=[f"{b[0]}-{i}" for i, b in enumerate(BAD)])
def test_bad_problems_raise_invalid_parameter(field, change):
    q = rsfmodel_case()
    change(q)
    with pytest.raises(gouge.InvalidParameter) as e:
        sl.solve_quasi_static(q, [0.0, 1.0])
    assert e.value.field == field and e.value.allowed
    with pytest.raises(gouge.InvalidParameter):
        q.validate()


def test_bad_arguments():
    with pytest.raises(gouge.InvalidParameter) as e:
        sl.solve_quasi_static(rsfmodel_case(), [0.0, 1.0], "analytic")
    assert e.value.field == "solver.method"
    with pytest.raises(gouge.InvalidParameter) as e:
        sl.solve_quasi_static(rsfmodel_case(), [1.0, 0.5])
    assert e.value.field == "output.times"
    with pytest.raises(gouge.InvalidParameter) as e:
        sl.RateStateLaw("linear")
    assert (e.value.field, e.value.value) == ("friction.form", '"linear"')
    with pytest.raises(gouge.InvalidParameter) as e:
        sl.LoadPoint([0.0], [1.0], kind="ramp")
    assert e.value.field == "load_point.kind"
    with pytest.raises(gouge.InvalidParameter) as e:
        sl.uniform_times(10.0, 0.0)
    assert e.value.field == "output.dt"
    with pytest.raises(gouge.InvalidParameter) as e:
        fr.make_state_evolution("ageing")
    assert e.value.field == "friction.evolution" and e.value.allowed == '"aging", "slip"'
    with pytest.raises(gouge.SolverFailure):
        sl.solve_quasi_static(rsfmodel_case(), np.arange(41.0), "cvode-bdf", sl.Tolerances(max_steps=5))
