# SPDX-License-Identifier: MIT
"""gouge: friction of granular fault gouge (T. Hatano, GRL 2009), from Python.

A thin layer over the C++ libraries, with numpy arrays in and out:

- gouge.friction  the friction laws (steady mu_ss(I), evolution dmu/dt, rate-and-state, Law) and granular scales
- gouge.slider    the spring-block: solve() with every method, sample_at(), closed_form(), from_params(), scan(),
                  run_cycles(), relaxation_curve(), and the quasi-static slider (solve_quasi_static())
- gouge.params    reading a params.json of the DEM analysis (docs/results/params.json)
- gouge.analysis  the fits: relaxations with their checks, jackknife, scaling and the comparison of hypotheses
- gouge.dem       a small DEM shear cell (Scene, Simulation) for exploring

Errors are gouge.InvalidParameter (field, value, allowed, scope), gouge.SolverFailure (method, t_reached,
backend_message), gouge.FitError, gouge.PhysicsFailure and gouge.CheckpointError, all gouge.Error.
See docs/python.md.
"""
from ._gouge import (CheckpointError, Error, FitError, InvalidParameter, PhysicsFailure, SolverFailure,
                     __version__, git_revision)
from . import analysis, dem, friction, params, slider

__all__ = ["analysis", "dem", "friction", "params", "slider", "Error", "InvalidParameter", "SolverFailure",
           "FitError", "PhysicsFailure", "CheckpointError", "__version__", "git_revision"]
