# SPDX-License-Identifier: MIT
# The Python examples, each run by CTest against the module of the build tree (each checks its own numbers).
add_test(NAME python.example.fig4
         COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/fig4.py ${CMAKE_CURRENT_BINARY_DIR}/fig4)
set_tests_properties(python.example.fig4 PROPERTIES
                     ENVIRONMENT "PYTHONPATH=${GOUGE_PYTHON_BUILD_DIR};PYTHONDONTWRITEBYTECODE=1;MPLBACKEND=Agg"
                     LABELS python TIMEOUT 120)
