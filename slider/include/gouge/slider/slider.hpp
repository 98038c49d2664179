// SPDX-License-Identifier: MIT
// Umbrella header for gouge::slider.
#pragma once

#include "gouge/slider/any_block.hpp"
#include "gouge/slider/cycles.hpp"
#include "gouge/slider/errors.hpp"
#include "gouge/slider/quasi_static.hpp"
#include "gouge/slider/rate_state_block.hpp"
#include "gouge/slider/scan.hpp"
#include "gouge/slider/solve.hpp"
#include "gouge/slider/spring_block.hpp"
