# SPDX-License-Identifier: MIT
# The Python module `gouge` (pybind11): a thin layer over gouge::friction, gouge::slider, gouge::analysis and
# gouge::dem, with numpy arrays in and out. Built for Debian's /usr/bin/python3 (the `python3` first on PATH may
# be another interpreter without numpy; -DPython_EXECUTABLE=... picks one explicitly). Off, with the reason in the
# configure output, when pybind11, numpy or the Python headers are missing or when the sanitizers are on.
if(GOUGE_SANITIZE)
  message(STATUS "gouge: Python module off: GOUGE_SANITIZE=ON (an ASan-instrumented extension cannot be loaded "
                 "into an uninstrumented python3)")
  return()
endif()
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python 3.8 COMPONENTS Interpreter Development.Module NumPy)
if(NOT Python_FOUND)
  message(STATUS "gouge: Python module off: no Python 3 with its headers and numpy found (interpreter "
                 "'${Python_EXECUTABLE}'; Debian: apt-get install python3-dev python3-numpy)")
  return()
endif()
find_package(pybind11 2.6 CONFIG QUIET)
if(NOT pybind11_FOUND)
  message(STATUS "gouge: Python module off: pybind11 not found (Debian: apt-get install pybind11-dev)")
  return()
endif()
if(NOT TARGET gouge_io)  # gouge.params reads params.json with gouge::io, built with the command line
  message(STATUS "gouge: Python module off: it needs gouge::io (GOUGE_BUILD_CLI=ON)")
  return()
endif()
message(STATUS "gouge: Python module on: ${Python_EXECUTABLE} ${Python_VERSION}, numpy ${Python_NumPy_VERSION}, "
               "pybind11 ${pybind11_VERSION}")

# Where `cmake --install` puts the package, relative to the prefix: Debian's python3 reads
# /usr/lib/python3/dist-packages for the prefix /usr and PREFIX/lib/python3.X/dist-packages for /usr/local.
if(CMAKE_INSTALL_PREFIX STREQUAL "/usr")
  set(_gouge_py_dir lib/python3/dist-packages)
else()
  set(_gouge_py_dir lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages)
endif()
set(GOUGE_PYTHON_INSTALL_DIR ${_gouge_py_dir} CACHE STRING
    "Directory of the Python package gouge, relative to CMAKE_INSTALL_PREFIX (or absolute)")

# The libraries are static by default; the extension module is a shared object, so they are compiled as
# position-independent code when the module is built. -fno-semantic-interposition keeps GCC's inlining of their
# global functions as without -fPIC (a static library's symbols are never interposed).
set_target_properties(gouge_slider gouge_analysis gouge_dem gouge_experiments gouge_io PROPERTIES POSITION_INDEPENDENT_CODE ON)
foreach(lib gouge_slider gouge_analysis gouge_dem gouge_experiments gouge_io)
  target_compile_options(${lib} PRIVATE $<$<CXX_COMPILER_ID:GNU>:-fno-semantic-interposition>)
endforeach()

pybind11_add_module(gouge_python MODULE NO_EXTRAS src/module.cpp src/errors.cpp src/friction.cpp src/slider.cpp
                    src/scan.cpp src/quasi_static.cpp src/analysis.cpp src/dem.cpp src/params.cpp)
target_link_libraries(gouge_python PRIVATE gouge::friction gouge::slider gouge::analysis gouge::dem gouge::experiments gouge::io
                      gouge_warnings)
target_include_directories(gouge_python PRIVATE ${CMAKE_BINARY_DIR}/generated)  # gouge_version.hpp
add_dependencies(gouge_python gouge_version_header)
# The package in the build tree: build/python/gouge/{__init__.py, ..., _gouge.*.so}; PYTHONPATH=build/python.
set(GOUGE_PYTHON_BUILD_DIR ${CMAKE_CURRENT_BINARY_DIR} CACHE INTERNAL "the build tree's directory holding the package")
set_target_properties(gouge_python PROPERTIES OUTPUT_NAME _gouge LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/gouge)
set(_gouge_py_files __init__.py friction.py slider.py analysis.py dem.py params.py)
foreach(f IN LISTS _gouge_py_files)
  configure_file(gouge/${f} ${CMAKE_CURRENT_BINARY_DIR}/gouge/${f} COPYONLY)
  list(APPEND _gouge_py_sources ${CMAKE_CURRENT_SOURCE_DIR}/gouge/${f})
endforeach()

install(TARGETS gouge_python LIBRARY DESTINATION ${GOUGE_PYTHON_INSTALL_DIR}/gouge COMPONENT python)
install(FILES ${_gouge_py_sources} DESTINATION ${GOUGE_PYTHON_INSTALL_DIR}/gouge COMPONENT python)

if(GOUGE_BUILD_TESTS)
  add_subdirectory(${PROJECT_SOURCE_DIR}/tests/python ${PROJECT_BINARY_DIR}/tests/python)
  add_subdirectory(${PROJECT_SOURCE_DIR}/examples/python ${PROJECT_BINARY_DIR}/examples/python)
endif()
