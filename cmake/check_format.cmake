# SPDX-License-Identifier: MIT
# The test `format`: every C++ source git tracks (.cpp, .hpp, .h) is as clang-format formats it with the
# .clang-format files of the tree; fails naming the files that are not (clang-format -i FILE mends one).
#   cmake -DCLANG_FORMAT=clang-format-14 -DSOURCE_DIR=. -DGIT=git -P cmake/check_format.cmake
# Without git, or outside a git checkout, it checks every such file below the module folders instead.
foreach(var CLANG_FORMAT SOURCE_DIR)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "check_format.cmake needs -D${var}=...")
  endif()
endforeach()
set(files "")
if(GIT)
  execute_process(COMMAND ${GIT} -C ${SOURCE_DIR} ls-files -- *.cpp *.hpp *.h RESULT_VARIABLE rc
                  OUTPUT_VARIABLE listed ERROR_QUIET OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(rc EQUAL 0 AND listed)
    string(REPLACE "\n" ";" files "${listed}")
  endif()
endif()
if(NOT files)
  foreach(dir apps bench dem examples friction python slider tests)
    file(GLOB_RECURSE found RELATIVE ${SOURCE_DIR} ${SOURCE_DIR}/${dir}/*.cpp ${SOURCE_DIR}/${dir}/*.hpp
         ${SOURCE_DIR}/${dir}/*.h)
    list(APPEND files ${found})
  endforeach()
endif()
list(LENGTH files count)
if(count EQUAL 0)
  message(FATAL_ERROR "format: no C++ sources found below ${SOURCE_DIR}")
endif()
set(bad "")
foreach(f IN LISTS files)
  execute_process(COMMAND ${CLANG_FORMAT} --dry-run -Werror ${f} WORKING_DIRECTORY ${SOURCE_DIR}
                  RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
  if(NOT rc EQUAL 0)
    list(APPEND bad ${f})
  endif()
endforeach()
if(bad)
  list(LENGTH bad n)
  list(JOIN bad "\n  " shown)
  message(FATAL_ERROR "format: ${n} of ${count} sources differ from what clang-format makes of them "
                      "(clang-format -i FILE):\n  ${shown}")
endif()
message(STATUS "format: ${count} sources as .clang-format says")
