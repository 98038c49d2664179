# SPDX-License-Identifier: MIT
"""gouge.friction: every law evaluated on numpy arrays equals the C++ law (the values a C++ program prints),
the array interface (scalars, broadcasting, shapes), the laws by name, and the parameter tables."""
import os
import pickle
import subprocess

import numpy as np
import pytest

import gouge
from gouge import friction as fr


def law_values():
    """Lines "<law> <method> <args...> <value>" of tests/python/law_values.cpp, parsed exactly (%.17g)."""
    out = subprocess.run([os.environ["GOUGE_LAW_VALUES"]], capture_output=True, text=True, check=True).stdout
    rows = {}
    for line in out.splitlines():
        law, method, *numbers = line.split()
        rows.setdefault((law, method), []).append([float(x) for x in numbers])
    return {k: np.array(v) for k, v in rows.items()}


VALUES = law_values()
STEADY = {"constant": fr.Constant(0.45), "power": fr.Power(0.3, 0.2, 0.3), "midi": fr.Midi(0.38, 0.64, 0.279)}
EVOLUTION = {"length-free": fr.LengthFree(2.5), "slip-controlled": fr.SlipControlled(0.02),
             "mixed": fr.Mixed(0.02, 2.5), "mixed0": fr.Mixed(0.0, 2.5)}


@pytest.mark.parametrize("name", STEADY)
@pytest.mark.parametrize("method", ["mu_ss", "dmu_ss_dI"])
def test_steady_law_arrays_equal_cpp(name, method):
    table = VALUES[(name, method)]
    got = getattr(STEADY[name], method)(table[:, 0])
    assert isinstance(got, np.ndarray) and got.shape == table[:, 0].shape
    np.testing.assert_array_equal(got, table[:, 1])


@pytest.mark.parametrize("name", EVOLUTION)
@pytest.mark.parametrize("method", ["drate_dmu", "drate_dmu_ss", "relaxation_slip"])
def test_evolution_law_of_v_equals_cpp(name, method):
    table = VALUES[(name, method)]
    np.testing.assert_array_equal(getattr(EVOLUTION[name], method)(table[:, 0]), table[:, 1])


@pytest.mark.parametrize("name", EVOLUTION)
@pytest.mark.parametrize("method", ["rate", "drate_dv"])
def test_evolution_law_rates_equal_cpp(name, method):
    t = VALUES[(name, method)]
    np.testing.assert_array_equal(getattr(EVOLUTION[name], method)(t[:, 0], t[:, 1], t[:, 2]), t[:, 3])


def test_rate_and_state_equal_cpp():
    p = fr.RateStateParams(0.01, 0.015, 1e-3, 1.0, 0.6)
    for method in ("mu", "mu_classic"):
        t = VALUES[("rate-state", method)]
        np.testing.assert_array_equal(getattr(p, method)(t[:, 0], t[:, 1]), t[:, 2])
    for name, law in (("aging", fr.Aging()), ("slip", fr.Slip())):
        t = VALUES[(name, "rate")]
        np.testing.assert_array_equal(law.rate(t[:, 0], t[:, 1], p), t[:, 2])


def test_slip_rate_and_mixed_slope_equal_cpp():
    t = VALUES[("mixed", "dinverse_time")]
    np.testing.assert_array_equal(fr.Mixed(0.02, 2.5).dinverse_time(t[:, 0]), t[:, 1])
    for form in fr.rate_state_forms():
        t = VALUES[(form, "slip_rate")]
        np.testing.assert_array_equal(fr.slip_rate(form, 0.01, 1e-3, t[:, 0], t[:, 1]), t[:, 2])
    # slip_rate inverts mu(V, psi): the regularized form is RateStateParams.mu, the logarithmic one mu_classic
    p = fr.RateStateParams(0.01, 0.015, 1e-3, 1.0, 0.6)
    V, theta = np.array([1e-3, 0.5, 2.0]), np.array([1e-2, 1.0, 30.0])
    np.testing.assert_allclose(fr.slip_rate("regularized", p.a, p.V_star, p.mu(V, theta), p.psi(theta)), V, rtol=1e-12)
    np.testing.assert_allclose(fr.slip_rate("logarithmic", p.a, p.V_star, p.mu_classic(V, theta), p.psi(theta)), V,
                               rtol=1e-12)
    assert isinstance(fr.make_state_evolution("slip"), fr.Slip) and fr.rate_state_forms() == ["logarithmic", "regularized"]
    with pytest.raises(gouge.InvalidParameter) as e:
        fr.slip_rate("linear", 0.01, 1.0, 0.6, 0.6)
    assert (e.value.field, e.value.value) == ("friction.form", '"linear"')


def test_granular_relaxation_time_equals_cpp():
    t = VALUES[("granular", "relaxation_time")]
    np.testing.assert_array_equal(fr.relaxation_time(1.1, t[:, 0], 1.0, 1.0, t[:, 1]), t[:, 2])


def test_formulas_of_the_paper():
    I = np.logspace(-6, 1, 50)
    np.testing.assert_allclose(fr.Power(0.3, 0.2, 0.3).mu_ss(I), 0.3 + 0.2 * I**0.3, rtol=1e-15)
    tau = fr.relaxation_time(1.0, 12.0, 1.0, 1.0, np.array([1e-3, 1e-2]))
    np.testing.assert_allclose(tau, 12.0 / np.sqrt([1e-3, 1e-2]), rtol=1e-15)
    n = fr.slider_numbers(M=2.0, Omega=100.0, N=50.0, tau=1.87e-3, m=1.4e-6, d=1e-3)
    assert n.C == pytest.approx(0.187) and n.kappa == pytest.approx(np.sqrt(50 * 1.4e-6 / 1e-3) / 200)
    assert n.length_unit == pytest.approx(50 / (2 * 100**2)) and n.time_unit == pytest.approx(0.01)


def test_scalars_in_scalars_out_and_broadcasting():
    law = fr.Power()
    assert isinstance(law.mu_ss(0.1), float)
    grid = np.linspace(0, 1, 12).reshape(3, 4)
    assert law.mu_ss(grid).shape == (3, 4)
    e = fr.Mixed(0.1, 1.0)
    rate = e.rate(np.array([[0.6], [0.5]]), 0.3, np.array([0.0, 0.1, 1.0]))
    assert rate.shape == (2, 3)
    assert rate[1, 2] == e.rate(0.5, 0.3, 1.0)
    assert law.mu_ss([0.1, 0.2]).tolist() == [law.mu_ss(0.1), law.mu_ss(0.2)]


def test_laws_by_name_and_their_tables():
    assert fr.steady_names() == ["constant", "power", "midi"]
    assert fr.evolution_names() == ["length-free", "slip-controlled", "mixed"]
    for cls in fr.STEADY_LAWS + fr.EVOLUTION_LAWS:
        law = fr.make_steady(cls.name) if cls in fr.STEADY_LAWS else fr.make_evolution(cls.name)
        assert type(law) is cls and law == cls()
        names = [p["name"] for p in cls.parameters()]
        assert list(law.params) == ["name", *names]
        assert all(p["dimension"] in ("none", "time", "length") and p["meaning"] for p in cls.parameters())
    assert fr.make_steady("power", phi=0.5) == fr.Power(0.3, 0.2, 0.5)
    assert fr.make_evolution("mixed", D_c=0.1, tau=2.0).params == {"name": "mixed", "D_c": 0.1, "tau": 2.0}
    assert [p["dimension"] for p in fr.Mixed.parameters()] == ["length", "time"]


def test_bad_law_names_and_parameters():
    with pytest.raises(gouge.InvalidParameter) as e:
        fr.make_steady("coulomb")
    assert (e.value.field, e.value.value) == ("friction.law", '"coulomb"')
    assert e.value.allowed == '"constant", "power", "midi"'
    with pytest.raises(gouge.InvalidParameter) as e:
        fr.make_evolution("slip-controlled", tau=1.0)
    assert e.value.field == "friction.tau" and "D_c" in e.value.allowed
    with pytest.raises(gouge.InvalidParameter) as e:
        fr.Power(phi=0.0).validate()
    assert (e.value.field, e.value.value, e.value.allowed) == ("friction.phi", "0", "> 0")
    assert isinstance(e.value, ValueError) and isinstance(e.value, gouge.Error)


def test_any_law_and_paper_law():
    law = fr.paper_law(1.0)
    assert law.names == ("power", "length-free")
    assert law.steady == fr.Power(0.3, 0.2, 0.3) and law.evolution == fr.LengthFree(1.0)
    assert law.as_dict() == {"law": {"name": "power", "mu0": 0.3, "s": 0.2, "phi": 0.3},
                             "evolution_law": {"name": "length-free", "tau": 1.0}}
    I, v = np.array([0.0, 0.01, 1.0]), np.array([0.0, 0.01, 1.0])
    np.testing.assert_array_equal(law.rate(0.6, I, v), fr.LengthFree(1.0).rate(0.6, fr.Power().mu_ss(I), v))
    law.evolution = fr.SlipControlled(0.1)
    assert law.names == ("power", "slip-controlled")
    with pytest.raises(TypeError):
        law.steady = fr.LengthFree()


def test_attributes_repr_and_pickle():
    law = fr.Midi(0.4, 0.7, 0.3)
    law.mu_2 = 0.8
    assert law.mu_ss(1e9) == pytest.approx(0.8)
    assert repr(law) == "Midi(mu_1=0.4, mu_2=0.8, I0=0.3)"
    assert pickle.loads(pickle.dumps(law)) == law
    assert fr.Constant.name == "constant" and fr.Aging.name == "aging"
