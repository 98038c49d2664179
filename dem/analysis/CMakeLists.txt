# SPDX-License-Identifier: MIT
# gouge::analysis — fits that turn measured series into parameters: relaxations with their checks,
# cluster-jackknife errors, scaling across cases and the comparison of hypotheses (GSL behind our own functions).
add_library(gouge_analysis src/fits.cpp src/relaxation.cpp src/jackknife.cpp src/scaling.cpp src/sweep.cpp src/steady_law.cpp)
target_sources(gouge_analysis PRIVATE src/fit_outcomes.cpp)
add_library(gouge::analysis ALIAS gouge_analysis)
target_compile_features(gouge_analysis PUBLIC cxx_std_20)
target_include_directories(gouge_analysis PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(gouge_analysis PRIVATE GSL::gsl $<BUILD_INTERFACE:gouge_warnings>)
