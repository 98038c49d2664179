# SPDX-License-Identifier: MIT
"""gouge.analysis on arrays: the fits recover the parameters of curves made from them, the checks flag what
they should, a DEM curve exported by `gouge dem step` refits to the numbers its fit.json records, the jackknife
equals the textbook error of a mean, and the hypotheses are told apart."""
import csv
import json
import math

import numpy as np
import pytest

import gouge
from gouge import analysis as an


def relaxation(x, y_inf, modes):
    return y_inf + sum(A * np.exp(-x / D) for A, D in modes)


def test_one_exponential_is_recovered():
    x = np.linspace(0.0, 5.0, 200)
    fit = an.fit_relaxation(x, relaxation(x, 0.4, [(0.2, 0.7)]))
    assert fit.D_c == pytest.approx(0.7, rel=1e-9) and fit.y0 == pytest.approx(0.6, rel=1e-9)
    assert fit.y_inf == pytest.approx(0.4, rel=1e-9) and fit.quality.dof == 197


def test_fit_modes_with_checks():
    x = np.linspace(0.0, 20.0, 400)
    y = relaxation(x, 0.4, [(0.3, 0.2), (0.1, 2.0)])
    two = an.fit_modes(x, y, None, 2)
    assert [m.D for m in two.modes] == pytest.approx([0.2, 2.0], rel=1e-7)
    assert two.usable and two.flags.names == [] and two.n_modes == 2
    np.testing.assert_allclose(two.evaluate(x), y, rtol=0, atol=1e-9)
    assert two.covariance.shape == (5, 5) and [r.fraction for r in two.refits] == [0.5, 0.75, 1.0]
    # A record too short for its scale: window_limited.
    short = an.fit_modes(x[:40], relaxation(x[:40], 0.4, [(0.3, 5.0)]), None, 1)
    assert short.flags.has("window_limited") and not short.usable and "window_limited" in short.flags.describe()
    windowed = an.fit_modes(x, y, None, 1, an.ModeFitOptions(x_min=5.0, window_check=False))
    assert windowed.x_lo >= 5.0 and windowed.modes[0].D == pytest.approx(2.0, rel=1e-3)
    with pytest.raises(gouge.InvalidParameter):
        an.ModeFitOptions(x_mni=1.0)
    with pytest.raises(gouge.InvalidParameter):
        two.flags.has("too_short")
    assert an.flag_names()[0] == "window_limited"


def test_half_relaxation_slip():
    x = np.linspace(0.0, 10.0, 2001)
    y = relaxation(x, 1.0, [(-0.5, 0.5)])
    h = an.half_relaxation_slip(x, y, None)
    # the start level is the mean of the first start_samples (3) samples, the end level that of the last 20 %
    assert h.y_start == pytest.approx(np.mean(y[:3]), rel=1e-12) and h.y_end == pytest.approx(1.0, abs=1e-6)
    level = 0.5 * (h.y_start + h.y_end)
    assert h.x_half == pytest.approx(-0.5 * math.log(2 * (1.0 - level)), abs=x[1] - x[0])


def test_power_laws_and_steady_laws():
    x = np.logspace(-3, 0, 30)
    p = an.fit_power_law(x, 2.5 * x**0.6)
    assert (p.A, p.a) == (pytest.approx(2.5, rel=1e-12), pytest.approx(0.6, rel=1e-12))
    assert an.fit_proportional(x, 3.0 * x).A == pytest.approx(3.0, rel=1e-12)
    op = an.fit_offset_power(x, 0.3 + 0.2 * x**0.3)
    assert (op.mu0, op.s, op.phi) == (pytest.approx(0.3, rel=1e-6), pytest.approx(0.2, rel=1e-6),
                                      pytest.approx(0.3, rel=1e-6))
    mi = an.fit_midi(x, gouge.friction.Midi(0.38, 0.64, 0.1).mu_ss(x))
    assert mi.I0 == pytest.approx(0.1, rel=1e-6)
    b = an.batch_mean(np.arange(100.0), 10)
    assert b.mean == 49.5 and b.batches == 10
    with pytest.raises(gouge.FitError):
        an.fit_power_law([1.0], [2.0])
    with pytest.raises(gouge.InvalidParameter) as e:
        an.fit_power_law(np.ones((2, 2)), np.ones(4))
    assert e.value.field == "x"


def test_exported_dem_curve_refits_to_its_fit_json(source_dir):
    """docs/results/step: step.csv (x, mu, mu_err, H, H_err) and the fit the C++ analysis wrote (fit.json)."""
    base = source_dir / "docs/results/step"
    with open(base / "step.csv", newline="") as f:
        rows = list(csv.DictReader(f))
    col = {k: np.array([float(r[k]) for r in rows]) for k in rows[0]}
    recorded = json.loads((base / "fit.json").read_text())
    fit = an.fit_relaxation(col["x"], col["H"], col["H_err"])
    assert fit.D_c == pytest.approx(recorded["Dc_H"], rel=1e-6)
    assert fit.D_c_err == pytest.approx(recorded["Dc_H_err"], rel=1e-6)
    assert fit.quality.chi2 == pytest.approx(recorded["fit_H"]["chi2"], rel=1e-6)


def test_cluster_jackknife_of_a_mean_is_its_standard_error():
    values = np.array([1.0, 4.0, 2.5, 3.0, 7.0, 0.5])

    def mean(subset):
        return [float(np.mean(values[subset.indices]))]

    jk = an.cluster_jackknife(len(values), mean)
    assert jk.estimate == [pytest.approx(values.mean(), rel=1e-15)]
    assert jk.error[0] == pytest.approx(values.std(ddof=1) / math.sqrt(len(values)), rel=1e-12)
    assert jk.failed == 0 and len(jk.replicates) == len(values)

    def fails_without_2(subset):
        if subset.left_out == 2:
            raise gouge.FitError("cluster 2 is needed")
        return mean(subset)

    jk = an.cluster_jackknife(len(values), fails_without_2)
    assert jk.failed == 1 and jk.error == [None]

    def broken(subset):
        raise KeyError("not a fit error")

    with pytest.raises(KeyError):
        an.cluster_jackknife(3, broken)


def synthetic_points(truth):
    """Cases V2 x P x H in DEM units with D from `truth` and a 3 % error, scattered by a fixed pattern within it."""
    points, k = [], 0
    pattern = [0.6, -1.1, 0.3, 0.9, -0.4, -0.8, 1.2, -0.2]
    for V2 in (1e-3, 3e-3, 1e-2):
        for P in (1e-3, 1e-2):
            for H in (6.0, 12.0, 24.0):
                D = truth(V2, P, H)
                points.append(an.ScalingPoint(V2, P, H, D * (1 + 0.03 * pattern[k % 8]), 0.03 * D, [k % 4]))
                k += 1
    return points


def test_hypotheses_are_told_apart():
    time = an.compare_hypotheses(synthetic_points(lambda V2, P, H: 0.9 * V2 * H / math.sqrt(P)))
    assert not time.A.rejected and time.B.rejected and time.verdict == "time_controlled"
    assert time.A.values[0].value == pytest.approx(0.9, rel=0.02) and time.A.parameters == ["c"]
    slip = an.compare_hypotheses(synthetic_points(lambda V2, P, H: 0.1 * H))
    assert slip.verdict == "slip_controlled" and slip.explanation
    assert an.time_controlled_slip(an.ScalingPoint(1e-2, 1e-2, 12.0, 1.0, 0.1)) == pytest.approx(1.2)


def test_joint_power_law_and_identifiability():
    pts = synthetic_points(lambda V2, P, H: 2.0 * V2 * P**-0.5 * H)
    fit = an.fit_joint_power_law(pts)
    assert fit.a.value == pytest.approx(1.0, abs=3 * fit.a.err) and fit.b.value == pytest.approx(-0.5, abs=3 * fit.b.err)
    assert fit.parameters == ["ln_C", "a", "b", "h"] and fit.points == 18
    one_H = [p for p in pts if p.H == 12.0]
    fit = an.fit_joint_power_law(one_H)
    assert fit.h is None and fit.notes
    assert an.cluster_ids(pts) == [0, 1, 2, 3]
    d = an.as_dict(fit)
    assert d["h"] is None and d["a"]["value"] == fit.a.value
    again = an.scaling_points([p.V2 for p in one_H], [p.P for p in one_H], 12.0, [p.D for p in one_H],
                              [p.D_err for p in one_H], clusters=[p.clusters for p in one_H])
    assert an.fit_joint_power_law(again).a.value == fit.a.value


def test_scaling_jackknife_with_python_callables():
    pts = synthetic_points(lambda V2, P, H: 0.9 * V2 * H / math.sqrt(P))
    jk = an.scaling_jackknife(pts, lambda index, left_out: None,
                              lambda points: [an.fit_time_controlled(points).values[0].value])
    assert jk.clusters == 4 and jk.error[0] > 0
