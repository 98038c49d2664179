# SPDX-License-Identifier: MIT
# gouge: friction of granular fault gouge (Hatano 2009) — top level: project, options, dependencies.
cmake_minimum_required(VERSION 3.25)
project(gouge VERSION 0.1.0 DESCRIPTION "Friction of granular fault gouge" LANGUAGES CXX)

option(GOUGE_WERROR "Treat compiler warnings as errors" OFF)
option(GOUGE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(GOUGE_BUILD_TESTS "Build the Catch2 test suite" ON)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(SUNDIALS 6.4 REQUIRED)
find_package(GSL 2.7 REQUIRED)
find_package(OpenMP REQUIRED)
find_package(Threads REQUIRED)
find_package(toml11 3 REQUIRED)
find_package(CLI11 2 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Python3 COMPONENTS Interpreter)
if(GOUGE_BUILD_TESTS)
  find_package(Catch2 2 REQUIRED)
endif()

include(GougeWarnings)
include(GougeVersion)

add_subdirectory(friction)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/slider/CMakeLists.txt)
  add_subdirectory(slider)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/dem/CMakeLists.txt)
  add_subdirectory(dem)
endif()
add_subdirectory(apps/gouge)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()

include(GougeInstall)

if(GOUGE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
  add_subdirectory(examples/api)
endif()
add_subdirectory(docs)
