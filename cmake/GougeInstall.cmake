# SPDX-License-Identifier: MIT
# `cmake --install`: libraries, public headers (include/gouge/...), the gouge executable, and an exported
# gougeConfig.cmake with its version file. Internal headers are not installed: those under src/, and any
# include/gouge/<module>/detail/ (a module may keep internals there beside its public headers). An installed
# header must not include a detail/ header (install.consumer compiles each installed header alone and fails):
# internals a public template needs at compile time stay in the public header or in an installed one.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

# The libraries of gouge_add_library (GougeLibrary.cmake), each with the folder of its include/. gouge_warnings is
# not exported: every library links it as $<BUILD_INTERFACE:...> (GougeWarnings.cmake).
get_property(_gouge_export GLOBAL PROPERTY GOUGE_LIBRARIES)
get_property(_gouge_headers GLOBAL PROPERTY GOUGE_LIBRARY_DIRS)
# gouge::io is built with the command line (GOUGE_BUILD_CLI): it needs toml11 and nlohmann-json.
if(TARGET gouge_io)
  set(GOUGE_EXPORTS_IO ON)
else()
  set(GOUGE_EXPORTS_IO OFF)
endif()

install(TARGETS ${_gouge_export} EXPORT gougeTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
if(TARGET gouge)
  install(TARGETS gouge RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
# The plotting scripts that gouge runs for its PNGs (apps/gouge/scripts.hpp finds them here), with their module.
install(FILES ${PROJECT_SOURCE_DIR}/examples/plotting.py ${PROJECT_SOURCE_DIR}/examples/plot_fig4.py
              ${PROJECT_SOURCE_DIR}/examples/plot_step.py ${PROJECT_SOURCE_DIR}/examples/plot_sweep.py
              ${PROJECT_SOURCE_DIR}/examples/plot_velocity_step.py ${PROJECT_SOURCE_DIR}/examples/plot_work_precision.py
        DESTINATION ${CMAKE_INSTALL_DATADIR}/gouge/examples)
foreach(module IN LISTS _gouge_headers)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${module}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
          PATTERN detail EXCLUDE)
endforeach()
install(EXPORT gougeTargets NAMESPACE gouge:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/gouge)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/gougeConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/gougeConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/gouge)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/gougeConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/gougeConfig.cmake ${PROJECT_BINARY_DIR}/gougeConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/gouge)
