# SPDX-License-Identifier: MIT
# gouge::slider — the dimensionless spring-block (Hatano 2009 eq. 14) with analytic, CVODE and GSL backends.
# SUNDIALS and GSL are PRIVATE: no public header includes them.
gouge_add_library(slider
  SOURCES src/analytic.cpp src/cvode.cpp src/gsl.cpp src/common.cpp src/quasi_static.cpp
  PUBLIC gouge::friction
  PRIVATE SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared SUNDIALS::sunmatrixdense_shared
          SUNDIALS::sunlinsoldense_shared GSL::gsl)
