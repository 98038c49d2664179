# SPDX-License-Identifier: MIT
# gouge::friction — header-only friction laws; depends on nothing but the C++ standard library.
add_library(gouge_friction INTERFACE)
add_library(gouge::friction ALIAS gouge_friction)
target_compile_features(gouge_friction INTERFACE cxx_std_20)
target_include_directories(gouge_friction INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
