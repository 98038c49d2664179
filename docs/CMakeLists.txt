# SPDX-License-Identifier: MIT
# Documentation: the user guide generated from --help, snippets checked against the compiled examples, and
# an optional Doxygen API reference (never required).
#   cmake --build B --target user_guide   rewrite the generated part of docs/user-guide.md from B's gouge
#   cmake --build B --target docs         Doxygen HTML of the public headers into B/docs/api (if Doxygen is found)
if(Python3_Interpreter_FOUND AND GOUGE_BUILD_CLI)
  add_custom_target(user_guide
                    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tools/gen_user_guide.py $<TARGET_FILE:gouge>
                            --guide ${CMAKE_CURRENT_SOURCE_DIR}/user-guide.md
                    DEPENDS gouge COMMENT "docs/user-guide.md from gouge --help" VERBATIM)
  if(GOUGE_BUILD_TESTS)
    add_test(NAME docs.user_guide
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tools/gen_user_guide.py $<TARGET_FILE:gouge>
                     --guide ${CMAKE_CURRENT_SOURCE_DIR}/user-guide.md --check)
    add_test(NAME docs.snippets COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tools/check_snippets.py)
    set_tests_properties(docs.user_guide docs.snippets PROPERTIES LABELS "docs" TIMEOUT 120)
  endif()
endif()
# The verdict table of docs/velocity-step.md is the one the committed campaign fit gives (examples/campaign_verdict.py).
if(Python3_Interpreter_FOUND AND GOUGE_BUILD_TESTS)
  add_test(NAME docs.verdict
           COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/examples/campaign_verdict.py
                   ${PROJECT_SOURCE_DIR}/docs/results/campaign --check ${CMAKE_CURRENT_SOURCE_DIR}/velocity-step.md)
  set_tests_properties(docs.verdict PROPERTIES LABELS "docs" TIMEOUT 60)
endif()

find_package(Doxygen QUIET OPTIONAL_COMPONENTS dot)
if(DOXYGEN_FOUND)
  # Include and inheritance graphs need Graphviz's dot; without it Doxygen (whose Debian default is
  # HAVE_DOT = YES) reports an error for every graph, so they are switched off.
  if(TARGET Doxygen::dot)
    set(GOUGE_DOXYGEN_HAVE_DOT YES)
  else()
    set(GOUGE_DOXYGEN_HAVE_DOT NO)
  endif()
  set(GOUGE_DOXYGEN_INPUT "")
  foreach(dir friction slider dem dem/analysis dem/experiments dem/lammps)
    string(APPEND GOUGE_DOXYGEN_INPUT " \"${PROJECT_SOURCE_DIR}/${dir}/include\"")
  endforeach()
  configure_file(${CMAKE_CURRENT_SOURCE_DIR}/Doxyfile.in ${CMAKE_CURRENT_BINARY_DIR}/Doxyfile @ONLY)
  add_custom_target(docs COMMAND Doxygen::doxygen ${CMAKE_CURRENT_BINARY_DIR}/Doxyfile
                    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
                    COMMENT "Doxygen API reference -> ${CMAKE_CURRENT_BINARY_DIR}/api/html/index.html" VERBATIM)
else()
  add_custom_target(docs COMMAND ${CMAKE_COMMAND} -E echo
                    "docs: Doxygen not found (apt-get install doxygen); the Markdown pages in docs/ need nothing"
                    VERBATIM)
endif()
