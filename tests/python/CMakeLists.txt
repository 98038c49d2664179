# SPDX-License-Identifier: MIT
# The pytest suite of the Python module, one CTest per file, run from the build tree: PYTHONPATH is the built
# package (build/python), GOUGE_EXE the gouge executable the module is checked against (its tests skip without
# it), GOUGE_LAW_VALUES a C++ program printing the friction laws' values for the array checks.
add_executable(gouge_python_law_values law_values.cpp)
target_link_libraries(gouge_python_law_values PRIVATE gouge::friction gouge_warnings)

set(_exe "")
if(TARGET gouge)
  set(_exe $<TARGET_FILE:gouge>)
endif()
set(_env PYTHONPATH=${GOUGE_PYTHON_BUILD_DIR} PYTHONDONTWRITEBYTECODE=1 MPLBACKEND=Agg
         GOUGE_SOURCE_DIR=${PROJECT_SOURCE_DIR} GOUGE_BUILD_DIR=${PROJECT_BINARY_DIR} GOUGE_EXE=${_exe}
         GOUGE_LAW_VALUES=$<TARGET_FILE:gouge_python_law_values> GOUGE_CMAKE=${CMAKE_COMMAND}
         GOUGE_PYTHON_INSTALL_DIR=${GOUGE_PYTHON_INSTALL_DIR} GOUGE_INSTALL_PREFIX=${CMAKE_INSTALL_PREFIX}
         GOUGE_PYTHON=${Python_EXECUTABLE} OMP_NUM_THREADS=1)
foreach(part friction slider scan quasi_static params analysis dem docs install)
  add_test(NAME python.${part}
           COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_${part}.py)
  set_tests_properties(python.${part} PROPERTIES ENVIRONMENT "${_env}" LABELS python TIMEOUT 300)
endforeach()
# `cmake --install` writes its manifest into the build tree, as install.consumer's does: never both at once.
set_tests_properties(python.install PROPERTIES RUN_SERIAL TRUE)
