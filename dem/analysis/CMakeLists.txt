# SPDX-License-Identifier: MIT
# gouge::analysis — fits that turn measured series into parameters: relaxations with their checks,
# cluster-jackknife errors, scaling across cases and the comparison of hypotheses (GSL behind our own functions).
gouge_add_library(analysis
  SOURCES src/fits.cpp src/relaxation.cpp src/jackknife.cpp src/scaling.cpp src/sweep.cpp src/steady_law.cpp
          src/fit_outcomes.cpp
  PRIVATE GSL::gsl)
