# SPDX-License-Identifier: MIT
"""A small DEM shear cell (gouge::dem) for exploring -- production runs are `gouge dem run|step|sweep`.

Scene(**fields) holds every parameter (DEM units d = k = m = 1; validate() checks them); Simulation(scene)
inserts the grains, prepare() compresses to P and starts the shear, step(n) advances, run(n, every) advances and
returns the wall series (mu, H, slip, ...) as arrays; mu, H, positions, velocities, radii, contacts() read the
state; save() / Simulation.load() checkpoint to bytes.
"""
from ._gouge import dem as _m

SlidingRule = _m.SlidingRule
Scene = _m.Scene
Simulation = _m.Simulation

__all__ = ["SlidingRule", "Scene", "Simulation"]
