# SPDX-License-Identifier: MIT
# gouge::experiments — what the paper measured, driven on gouge::dem and fitted with gouge::analysis:
# the velocity step (Hatano 2009 Fig. 1) and its exponential fits, velocity steps on independent layers and
# their campaign analysis, its schedule in whole steps, steady-shear
# averages, and the velocity-profile and snapshot observers. Kept out of gouge::dem so that the engine
# depends on Eigen and OpenMP only, and the fits (GSL) stay in gouge::analysis. gouge::friction (header-only)
# gives the granular scales (the inertial number).
gouge_add_library(experiments SOURCES
  src/velocity_step.cpp
  src/step_run.cpp
  src/step_schedule.cpp
  src/sweep.cpp
  src/campaign_runner.cpp
  src/prepare.cpp
  src/shear_output.cpp
  src/shear_run.cpp
  src/steady_shear.cpp
  src/observers.cpp
  src/layer_steps.cpp
  src/campaign.cpp
  src/branch_origins.cpp
  PUBLIC gouge::dem gouge::analysis
  PRIVATE gouge::friction
)
