# SPDX-License-Identifier: MIT
"""gouge.dem: a Scene by keywords with the engine's validation (field, value, allowed as the CLI shows them), a
tiny Simulation prepared and sheared (mu, H, positions read back, the run's series against the accessors), a
checkpoint that continues bit-identically, and hand-placed grains."""
import numpy as np
import pytest

import gouge
from gouge import dem


def tiny_scene():
    # examples/scenes/dem_tiny.toml: about 80 grains, a short compression.
    return dem.Scene(L=4.0, H=3.0, P=1e-3, V=1e-3, prepare_max_time=300.0)


def test_scene_fields_and_validation(cli, tmp_path):
    s = dem.Scene(L=5.0, dt=0.02, sliding_rule=dem.SlidingRule.linear_history)
    assert (s.L, s.dt, s.H, s.sliding_rule) == (5.0, 0.02, 12.0, dem.SlidingRule.linear_history)
    assert tiny_scene().grain_count > 0
    with pytest.raises(gouge.InvalidParameter) as e:
        dem.Scene(hieght=3.0)
    assert e.value.field == "hieght"
    with pytest.raises(gouge.InvalidParameter) as e:
        dem.Scene(dt=0.5).validate()
    assert (e.value.field, e.value.value, e.value.scope) == ("dt", "0.5", "Scene")
    rc, _, err = cli("dem", "run", "examples/scenes/dem_tiny.toml", "--set", "numerics.dt=0.5", "--out", tmp_path)
    assert rc == 2 and e.value.value in err and e.value.allowed in err
    with pytest.raises(gouge.InvalidParameter):
        dem.Simulation(dem.Scene(P=-1.0))


def test_tiny_simulation_prepares_shears_and_reads_back():
    sim = dem.Simulation(tiny_scene())
    n = sim.grains + sim.wall_grains
    assert sim.phase == "created" and sim.positions.shape == (n, 3) and sim.radii.shape == (n,)
    sim.prepare()
    assert sim.phase == "shearing" and sim.slip == 0.0 and sim.wall_velocity == 1e-3
    series = sim.run(200, every=50)
    assert len(series["mu"]) == 4 and series["step"][-1] == sim.steps
    assert series["mu"][-1] == sim.mu and series["H"][-1] == sim.H and series["slip"][-1] == sim.slip
    assert sim.slip == pytest.approx(200 * sim.scene.dt * 1e-3, rel=1e-12)
    assert 0.0 < sim.H < 10.0 and np.all(np.isfinite(sim.positions))
    p = sim.positions[: sim.grains]
    assert np.all((p[:, 0] >= 0) & (p[:, 0] < 4.0)) and np.all(p[:, 2] > sim.bottom_wall_z)
    c = sim.contacts()
    assert len(c["i"]) == len(c["j"]) and c["delta"].shape == (len(c["i"]), 3) and c["touching"].any()
    sim.wall_velocity = 2e-3
    sim.step(10)
    assert sim.wall_velocity == 2e-3


def test_checkpoint_continues_bit_identically():
    sim = dem.Simulation(tiny_scene())
    sim.step(100)
    copy = dem.Simulation.load(sim.save())
    sim.step(50)
    copy.step(50)
    np.testing.assert_array_equal(copy.positions, sim.positions)
    assert copy.mu == sim.mu and copy.steps == sim.steps
    with pytest.raises(gouge.CheckpointError):
        dem.Simulation.load(b"not a checkpoint")


def test_hand_placed_grains():
    scene = dem.Scene(walls=False, L=10.0)
    two = dem.Simulation(scene, position=[[2.0, 2.0, 2.0], [2.9, 2.0, 2.0]], radius=[0.5, 0.5],
                         velocity=[[0.01, 0.0, 0.0], [-0.01, 0.0, 0.0]])
    assert two.grains == 2 and two.wall_grains == 0
    two.step(20)
    assert two.velocities[0, 0] < 0.01
    with pytest.raises(gouge.InvalidParameter):
        dem.Simulation(scene, position=[[1.0, 1.0, 1.0]], radius=[0.5, 0.5])
