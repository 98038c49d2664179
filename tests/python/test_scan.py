# SPDX-License-Identifier: MIT
"""gouge.slider.scan: the module's scan against `gouge slider scan`'s scan.csv on a small grid (the same numbers,
bit for bit, with the same method and tolerances), against a Python loop of gouge.slider.solve, the explicit
parameter sets against the grid, failures as rows, and the errors."""
import csv

import numpy as np
import pytest

import gouge
from gouge import friction as fr
from gouge import slider as sl

FIG4 = sl.SpringBlock(fr.Power(0.3, 0.2, 0.3), fr.LengthFree(1.0), mu_s=0.6, kappa=1.0)
GRID = {"slider.C": [0.1, 1.0, 10.0], "slider.mu_s": [0.5, 0.7], "friction.phi": [0.3, 0.5]}
FIELDS = ["stop_time", "slip", "v_max", "t_v_max", "mu_stop", "mu_min", "t_mu_min", "x0", "x_stop", "work",
          "energy_released", "steps", "failed_steps", "rhs_evals", "jac_evals", "newton_iters", "wall_seconds"]
# Every Result field but the timing is reproducible: the reused integrator gives the fresh solve's bits.
REPRODUCIBLE = [f for f in FIELDS if f != "wall_seconds"]


def read_scan_csv(path):
    with open(path, newline="") as f:
        reader = csv.DictReader(f)
        return reader.fieldnames, list(reader)


@pytest.mark.parametrize("method", ["cvode-bdf", "gsl-rk8pd"])
def test_scan_equals_cli(method, cli, tmp_path):
    args = ["slider", "scan", "examples/scenes/fig4.toml", "--out", tmp_path, "--set", f'solver.method="{method}"',
            "--set", "solver.rtol=1e-7"]
    for key, values in GRID.items():
        args += ["--grid", key + "=" + ",".join(repr(v) for v in values)]
    rc, _, err = cli(*args)
    assert rc == 0, err
    header, rows = read_scan_csv(tmp_path / "scan.csv")
    r = sl.scan(FIG4, GRID, method=method, tolerances=sl.Tolerances(rtol=1e-7, atol=1e-12))
    assert list(r.keys()) == header  # the same columns, in the same order
    assert r.solves == len(rows) == 12 and r.failed == 0 and len(r) == 12 and r.method == method
    for key in GRID:
        np.testing.assert_array_equal(r[key], [float(row[key]) for row in rows], err_msg=key)
    assert list(r["status"]) == [row["status"] for row in rows]
    assert list(r["failure"]) == [row["failure"] for row in rows]
    for key in REPRODUCIBLE:
        np.testing.assert_array_equal(r[key], [float(row[key]) for row in rows], err_msg=key)
    assert r.solves_per_second > 0 and r.wall_seconds > 0
    assert r.solves_per_second == pytest.approx(r.solves / r.wall_seconds, rel=1e-12)


@pytest.mark.parametrize("method", sl.methods()[1:])
def test_scan_equals_a_loop_of_solve(method):
    tol = sl.Tolerances(rtol=1e-8, atol=1e-12)
    r = sl.scan(FIG4, GRID, method=method, tolerances=tol)
    i = 0
    for C in GRID["slider.C"]:  # the last key fastest, as the CLI's grid
        for mu_s in GRID["slider.mu_s"]:
            for phi in GRID["friction.phi"]:
                block = sl.SpringBlock(fr.Power(0.3, 0.2, phi), fr.LengthFree(C), mu_s=mu_s, kappa=1.0)
                s = sl.solve(block, method, tol, samples=0)
                assert (r["slider.C"][i], r["slider.mu_s"][i], r["friction.phi"][i]) == (C, mu_s, phi)
                assert r["status"][i] == s["status"]
                for key in REPRODUCIBLE:
                    assert r[key][i] == s[key], (key, i)
                i += 1


def test_analytic_and_every_law():
    tol = sl.Tolerances()
    const = sl.SpringBlock(fr.Constant(0.3), fr.LengthFree(1.0), mu_s=0.6)
    r = sl.scan(const, {"C": [0.01, 1.0, 100.0]}, method="analytic")
    for i, C in enumerate([0.01, 1.0, 100.0]):
        assert r["slip"][i] == sl.solve(sl.SpringBlock(fr.Constant(0.3), fr.LengthFree(C), mu_s=0.6), "analytic")["slip"]
    for evolution, key, changed in ((fr.SlipControlled(0.05), "D_c", fr.SlipControlled(0.02)),
                                    (fr.Mixed(0.05, 1.0), "friction.D_c", fr.Mixed(0.02, 1.0))):
        block = sl.SpringBlock(fr.Midi(), evolution, mu_s=0.7, v_init=1e-3)
        r = sl.scan(block, {key: [0.02, 0.2], "mu_1": [0.3, 0.35]}, tolerances=tol)
        assert r.failed == 0 and list(r.keys())[:2] == [key, "mu_1"]
        second = sl.SpringBlock(fr.Midi(mu_1=0.35), changed, mu_s=0.7, v_init=1e-3)
        assert r["slip"][1] == sl.solve(second, samples=0)["slip"]
    # the base block is not changed by a scan
    assert block.evolution.D_c == 0.05 and block.steady.mu_1 == fr.Midi().mu_1


def test_points_equal_the_grid():
    g = sl.scan(FIG4, {"C": [0.5, 2.0], "kappa": [1.0, 3.0]})
    rows = [{"C": 0.5, "kappa": 1.0}, {"C": 0.5, "kappa": 3.0}, {"C": 2.0, "kappa": 1.0}, {"C": 2.0, "kappa": 3.0}]
    for points in (rows, {"C": np.array([0.5, 0.5, 2.0, 2.0]), "kappa": np.array([1.0, 3.0, 1.0, 3.0])}):
        p = sl.scan(FIG4, points=points)
        assert list(p.keys()) == list(g.keys())
        for key in ["C", "kappa", "status"] + REPRODUCIBLE:
            np.testing.assert_array_equal(p[key], g[key], err_msg=key)
    # the order of explicit sets is kept
    p = sl.scan(FIG4, points=rows[::-1])
    np.testing.assert_array_equal(p["slip"], g["slip"][::-1])


def test_failures_and_no_slip_are_rows():
    tol = sl.Tolerances(max_steps=20)
    r = sl.scan(FIG4, {"slider.mu_s": [0.2, 0.6]}, tolerances=tol)
    assert list(r["status"]) == ["no_slip", "failed"] and r.failed == 1
    assert r["slip"][0] == 0.0 and np.isnan(r["slip"][1]) and np.isnan(r["steps"][1])
    assert r["failure"][0] == "" and "steps" in r["failure"][1]
    with pytest.raises(gouge.SolverFailure) as e:
        sl.solve(sl.SpringBlock(fr.Power(0.3, 0.2, 0.3), fr.LengthFree(1.0), mu_s=0.6), tolerances=tol)
    assert str(e.value) == r["failure"][1]


def test_bad_scans_raise_invalid_parameter():
    def field_of(*args, **kwargs):
        with pytest.raises(gouge.InvalidParameter) as e:
            sl.scan(*args, **kwargs)
        return e.value.field, e.value.value, e.value.allowed

    # a bad value names the scene key, as `gouge slider scan --grid slider.C=-1` does
    assert field_of(FIG4, {"C": [1.0, -1.0]})[0] == "slider.C"
    assert field_of(FIG4, {"friction.phi": [0.0]})[0] == "friction.phi"
    field, value, allowed = field_of(FIG4, {"friction.mu_d": [0.3]})
    assert field == "grid" and value == '"friction.mu_d"' and "friction.phi (or phi)" in allowed
    assert "slider.C (or C, tau)" in allowed and "friction.D_c" not in allowed
    assert field_of(FIG4, {"C": [1.0], "slider.C": [2.0]})[2] == "one key per parameter"
    assert field_of(FIG4, {"C": []})[0] == "C"
    assert field_of(FIG4)[0] == "grid"
    assert field_of(FIG4, {"C": [1.0]}, points=[{"C": 1.0}])[0] == "grid"
    assert field_of(FIG4, points=[{"C": 1.0}, {"kappa": 1.0}])[0] == "points"
    assert field_of(FIG4, points={"C": [1.0, 2.0], "kappa": [1.0]})[0] == "points"
    assert field_of(FIG4, points=[])[0] == "points"
    assert field_of(FIG4, {"C": [1.0]}, method="rk4")[0] == "solver.method"
    assert field_of(FIG4, {"C": [1.0]}, method="analytic")[0] == "solver.method"  # not the constant law
    assert field_of(FIG4, {"C": [1.0]}, tolerances=sl.Tolerances(rtol=0.0))[0] == "solver.rtol"
    assert field_of(sl.DrivenBlock(FIG4, 0.01), {"C": [1.0]})[0] == "block"
