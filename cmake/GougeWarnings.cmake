# SPDX-License-Identifier: MIT
# Warnings (and optional sanitizers) through one interface target that every gouge target links PRIVATE, as
# $<BUILD_INTERFACE:gouge_warnings> for the installed libraries: it belongs to this build only, is neither
# installed nor exported, and so never hands -Werror or -fsanitize to a project that links gouge.
add_library(gouge_warnings INTERFACE)
target_compile_options(gouge_warnings INTERFACE -Wall -Wextra -Wpedantic $<$<BOOL:${GOUGE_WERROR}>:-Werror>)
# Every sanitizer finding stops the program (-fno-sanitize-recover): UBSan would otherwise print and go on, and the
# test would pass.
if(GOUGE_SANITIZE)
  target_compile_options(gouge_warnings INTERFACE -fsanitize=address,undefined -fno-sanitize-recover=all
                                                  -fno-omit-frame-pointer)
  target_link_options(gouge_warnings INTERFACE -fsanitize=address,undefined -fno-sanitize-recover=all)
  # GCC 12's -Wmaybe-uninitialized misfires on ASan-instrumented libstdc++ <regex> (std::function inside
  # _State): off in this build only, where the sanitizer itself checks uninitialised use.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(gouge_warnings INTERFACE -Wno-maybe-uninitialized)
  endif()
endif()
