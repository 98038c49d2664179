# SPDX-License-Identifier: MIT
"""gouge.params and gouge.slider.from_params: params.json read as `gouge slider --params` reads it (the same
law_source record, the same physical block, the same slip), and every malformed file refused with the key the
CLI names."""
import json
import tomllib

import numpy as np
import pytest

import gouge
from gouge import params, slider as sl
from conftest import read_run

# The units of a physical scene and their factors to SI, as `gouge slider` reads them (apps/io/src/slider_scene.cpp).
UNITS = {"kg": 1.0, "g": 1e-3, "mg": 1e-6, "N": 1.0, "kN": 1e3, "MN": 1e6, "N/m": 1.0, "kN/m": 1e3, "MN/m": 1e6,
         "rad/s": 1.0, "1/s": 1.0, "m": 1.0, "cm": 1e-2, "mm": 1e-3, "um": 1e-6, "Pa": 1.0, "kPa": 1e3, "MPa": 1e6,
         "GPa": 1e9}


FROM_PARAMS = dict(M=2.0, stiffness=2e4, N=50.0, H=5e-3, P=1e4, d=1e-3, m=1.4e-6)  # a block of glass beads, SI


def physical_block(scene):
    """from_params' keywords from a physical scene file: each quantity "VALUE UNIT" times its unit's factor."""
    with open(scene, "rb") as f:
        t = tomllib.load(f)

    def si(text):
        value, unit = text.split()
        return float(value) * UNITS[unit]

    out = {k: si(t["block"][k]) for k in ("M", "N") if k in t["block"]}
    for k in ("stiffness", "Omega"):
        if k in t["block"]:
            out[k] = si(t["block"][k])
    out.update({k: si(t["layer"][k]) for k in ("H", "P", "d", "m") if k in t["layer"]})
    return out, t.get("slider", {}).get("mu_s", 0.6)


def test_results_params_json_gives_the_clis_block_and_slip(cli, source_dir, tmp_path):
    file = "docs/results/params.json"
    rc, out, err = cli("slider", "examples/scenes/from_params.toml", "--params", file, "--out", tmp_path)
    assert rc == 0, err
    summary, trajectory = read_run(tmp_path)
    law = params.read(source_dir / file)
    assert summary["law_source"]["params_file"] == file
    for key, value in summary["law_source"].items():
        assert key == "params_file" or law[key] == value, key
    keywords, mu_s = physical_block(source_dir / "examples/scenes/from_params.toml")
    block, record = sl.from_params(law, mu_s=mu_s, **keywords)
    for key, value in record["physical"].items():
        # the same unit conversions in C++ and in Python: equal to the last bit or two
        assert summary["physical"][key] == (pytest.approx(value, rel=1e-15) if isinstance(value, float) else value), key
    sol = sl.solve(block, "cvode-bdf", samples=2001)
    for key in ("stop_time", "slip", "v_max", "mu_min", "law", "evolution_law", "C", "kappa", "steps"):
        assert sol[key] == summary[key], key
    np.testing.assert_array_equal(sol.mu, trajectory["mu"])


def test_legacy_and_relaxation_schemas(tmp_path):
    steady = {"mu0": 0.3, "s": 0.2, "phi": 0.3}
    legacy = tmp_path / "legacy.json"
    legacy.write_text(json.dumps({"c": 1.5, "c_err": 0.1, **steady}))
    p = params.read(legacy)
    assert (p["schema"], p["model"], p["evolution"], p["c"], p["c_err"]) == ("legacy", "time-controlled",
                                                                            "length-free", 1.5, 0.1)
    for model, evolution in (("slip-controlled", "SlipControlled"), ("mixed", "Mixed")):
        f = tmp_path / f"{model}.json"
        f.write_text(json.dumps({"relaxation": {"model": model, "c": 1.0, "k": 0.1, "why": "test"}, **steady}))
        block, record = sl.from_params(f, mu_s=0.6, **FROM_PARAMS)
        assert type(block.evolution).__name__ == evolution and block.v_init == 1e-3
        D_c = 0.1 * FROM_PARAMS["H"] * FROM_PARAMS["M"] * (FROM_PARAMS["stiffness"] / FROM_PARAMS["M"]) / FROM_PARAMS["N"]
        assert block.evolution.D_c == pytest.approx(D_c, rel=1e-15) and record["physical"]["D_c_source"] == "D_c = k H"
        assert sl.solve(block, samples=0)["status"] == "stopped"


def test_params_without_a_model_are_refused_like_the_cli(cli, tmp_path):
    """An analysis without a verdict on the relaxation writes "model": null (`gouge fit` of a campaign with too few
    usable cases)."""
    file = tmp_path / "params.json"
    recorded = {"relaxation": {"measure": "mu.1", "model": None, "why": "too few usable cases"},
                "mu0": 0.3535455540234702, "s": 0.16394666582472273, "phi": 0.5239646028242201}
    file.write_text(json.dumps(recorded))
    with pytest.raises(gouge.InvalidParameter) as e:
        params.read(file)
    assert (e.value.field, e.value.value, e.value.scope) == ("relaxation.model", "missing", "params")
    assert '"time-controlled"' in e.value.allowed
    rc, _, err = cli("slider", "examples/scenes/from_params.toml", "--params", file, "--out", tmp_path / "out")
    assert rc == 2 and "relaxation.model" in err and "missing" in err
    # Its steady law alone, without a relaxation model: read, and refused for a block.
    steady = params.read(file, require_model=False)
    assert (steady["model"], steady["evolution"]) == (None, None) and "c" not in steady
    assert [steady[k] for k in ("mu0", "s", "phi")] == [recorded[k] for k in ("mu0", "s", "phi")]
    with pytest.raises(gouge.InvalidParameter) as e:
        sl.from_params(steady, **FROM_PARAMS)
    assert e.value.field == "relaxation.model"


STEADY = '"mu0": 0.3, "s": 0.2, "phi": 0.3'
BAD = [  # the key both name | the file
    ("params", "{relaxation"),
    ("params", "[1, 2]"),
    ("relaxation", '{"relaxation": 3, %s}' % STEADY),
    ("relaxation.model", '{"relaxation": {"c": 1.0}, %s}' % STEADY),
    ("relaxation.model", '{"relaxation": {"model": "aging", "c": 1.0}, %s}' % STEADY),
    ("relaxation.k", '{"relaxation": {"model": "slip-controlled", "c": 1.0}, %s}' % STEADY),
    ("relaxation.c", '{"relaxation": {"model": "mixed", "k": 0.1}, %s}' % STEADY),
    ("relaxation.c", '{"relaxation": {"model": "time-controlled", "c": "one"}, %s}' % STEADY),
    ("relaxation.k", '{"relaxation": {"model": "slip-controlled", "k": 0}, %s}' % STEADY),
    ("relaxation.why", '{"relaxation": {"model": "time-controlled", "c": 1.0, "why": 5}, %s}' % STEADY),
    ("relaxation.c_err", '{"relaxation": {"model": "time-controlled", "c": 1.0, "c_err": -1}, %s}' % STEADY),
    ("c", '{%s}' % STEADY),
    ("mu0", '{"c": 1.0, "s": 0.2, "phi": 0.3}'),
    ("phi", '{"c": 1.0, "mu0": 0.3, "s": 0.2, "phi": null}'),
    ("power_fit.well_determined", '{"c": 1.0, %s, "power_fit": {"well_determined": false}}' % STEADY),
]


@pytest.mark.parametrize("field,text", BAD, ids=[f"{k}:{t[:30]}" for k, t in BAD])
def test_malformed_params_name_the_key(field, text, cli, tmp_path):
    f = tmp_path / "params.json"
    f.write_text(text)
    with pytest.raises(gouge.InvalidParameter) as e:
        params.read(f)
    assert e.value.field == field
    rc, _, err = cli("slider", "examples/scenes/from_params.toml", "--params", f, "--out", tmp_path / "out")
    assert rc == 2
    if field != "params":
        assert field.split(".")[-1] in err


def test_from_params_checks_the_physical_block(source_dir):
    law = params.read(source_dir / "docs/results/params.json")
    with pytest.raises(gouge.InvalidParameter) as e:
        sl.from_params(law, **{**FROM_PARAMS, "Omega": 100.0})
    assert e.value.field == "block.stiffness"
    # a time-controlled law needs P for tau (eq. 6): the old sweep's fit
    time_law = params.read(source_dir / "docs/results/sweep_full/params.json")
    with pytest.raises(gouge.InvalidParameter) as e:
        sl.from_params(time_law, **{**FROM_PARAMS, "P": None})
    assert (e.value.field, e.value.value) == ("layer.P", "missing")
    with pytest.raises(gouge.InvalidParameter) as e:
        sl.from_params(law, **{**FROM_PARAMS, "m": -1.0})
    assert e.value.field == "layer.m"
