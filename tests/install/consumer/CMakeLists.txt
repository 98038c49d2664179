# SPDX-License-Identifier: MIT
# A user's project: finds the installed gouge and solves the paper's Fig. 4 case with CVODE.
cmake_minimum_required(VERSION 3.25)
project(gouge_consumer LANGUAGES CXX)
find_package(gouge 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE gouge::slider gouge::analysis)
if(TARGET gouge::dem)
  target_compile_definitions(consumer PRIVATE HAVE_GOUGE_DEM)
  target_link_libraries(consumer PRIVATE gouge::dem)
endif()
