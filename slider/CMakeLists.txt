# SPDX-License-Identifier: MIT
# gouge::slider — the dimensionless spring-block (Hatano 2009 eq. 14) with analytic, CVODE and GSL backends.
# SUNDIALS and GSL are PRIVATE: no public header includes them.
add_library(gouge_slider src/analytic.cpp src/cvode.cpp src/gsl.cpp src/common.cpp src/quasi_static.cpp)
add_library(gouge::slider ALIAS gouge_slider)
target_compile_features(gouge_slider PUBLIC cxx_std_20)
target_include_directories(gouge_slider PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(gouge_slider
  PUBLIC gouge::friction
  PRIVATE SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared SUNDIALS::sunmatrixdense_shared
          SUNDIALS::sunlinsoldense_shared GSL::gsl $<BUILD_INTERFACE:gouge_warnings>)
