// SPDX-License-Identifier: MIT
// Umbrella header for gouge::friction.
#pragma once

#include "gouge/friction/any_law.hpp"
#include "gouge/friction/evolution.hpp"
#include "gouge/friction/granular.hpp"
#include "gouge/friction/parameters.hpp"
#include "gouge/friction/rate_state.hpp"
#include "gouge/friction/steady.hpp"
