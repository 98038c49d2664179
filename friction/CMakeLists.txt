# SPDX-License-Identifier: MIT
# gouge::friction — header-only friction laws; depends on nothing but the C++ standard library.
gouge_add_library(friction)
