# SPDX-License-Identifier: MIT
# gouge::experiments — what the paper measured, driven on gouge::dem and fitted with gouge::analysis:
# the velocity step (Hatano 2009 Fig. 1) and its exponential fits. Kept out of gouge::dem so that the
# engine depends on Eigen and OpenMP only, and the fits (GSL) stay in gouge::analysis.
add_library(gouge_experiments src/velocity_step.cpp)
add_library(gouge::experiments ALIAS gouge_experiments)
target_compile_features(gouge_experiments PUBLIC cxx_std_20)
target_include_directories(gouge_experiments PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(gouge_experiments PUBLIC gouge::dem gouge::analysis PRIVATE $<BUILD_INTERFACE:gouge_warnings>)
