# SPDX-License-Identifier: MIT
# gouge_add_library(<module> [SOURCES file...] [PUBLIC dep...] [PRIVATE dep...]): one installed library of gouge.
# The target gouge_<module> (static unless BUILD_SHARED_LIBS; without SOURCES an INTERFACE, header-only, library),
# its alias gouge::<module> and export name <module>; C++20; its public headers in include/ beside the calling
# CMakeLists.txt; the build's warnings (gouge_warnings) at build time only. GougeInstall.cmake installs and exports
# every library made here, with its headers.
function(gouge_add_library module)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "SOURCES;PUBLIC;PRIVATE")
  if(arg_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "gouge_add_library(${module}): unknown arguments ${arg_UNPARSED_ARGUMENTS}")
  endif()
  set(target gouge_${module})
  set(headers $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
  if(arg_SOURCES)
    add_library(${target} ${arg_SOURCES})
    target_compile_features(${target} PUBLIC cxx_std_20)
    target_include_directories(${target} PUBLIC ${headers})
    target_link_libraries(${target} PUBLIC ${arg_PUBLIC} PRIVATE ${arg_PRIVATE} $<BUILD_INTERFACE:gouge_warnings>)
  else()
    if(arg_PRIVATE)
      message(FATAL_ERROR "gouge_add_library(${module}): a header-only library has no PRIVATE dependencies")
    endif()
    add_library(${target} INTERFACE)
    target_compile_features(${target} INTERFACE cxx_std_20)
    target_include_directories(${target} INTERFACE ${headers})
    target_link_libraries(${target} INTERFACE ${arg_PUBLIC})
  endif()
  add_library(gouge::${module} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${module})
  file(RELATIVE_PATH dir ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR})
  set_property(GLOBAL APPEND PROPERTY GOUGE_LIBRARIES ${target})
  set_property(GLOBAL APPEND PROPERTY GOUGE_LIBRARY_DIRS ${dir})
endfunction()
