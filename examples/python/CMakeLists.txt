# SPDX-License-Identifier: MIT
# The Python examples, each run by CTest against the module of the build tree (each checks its own numbers).
foreach(example fig4 slide_hold_slide)
  add_test(NAME python.example.${example}
           COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/${example}.py ${CMAKE_CURRENT_BINARY_DIR}/${example})
  set_tests_properties(python.example.${example} PROPERTIES
                       ENVIRONMENT "PYTHONPATH=${GOUGE_PYTHON_BUILD_DIR};PYTHONDONTWRITEBYTECODE=1;MPLBACKEND=Agg"
                       LABELS python TIMEOUT 120)
endforeach()
# The scan's speed example on a small grid: it checks that the scan, the Python loop and the processes agree.
if(TARGET gouge)
  add_test(NAME python.example.scan_speed
           COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/scan_speed.py --small --rounds 1 --every 5
                   --gouge $<TARGET_FILE:gouge>)
  set_tests_properties(python.example.scan_speed PROPERTIES
                       ENVIRONMENT "PYTHONPATH=${GOUGE_PYTHON_BUILD_DIR};PYTHONDONTWRITEBYTECODE=1;OMP_NUM_THREADS=1"
                       LABELS python TIMEOUT 120)
endif()
