// SPDX-License-Identifier: MIT
// `gouge slider --params FILE`: the friction law a DEM analysis wrote (params.json), as scene keys.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace gouge::cli {

// What a params.json gives the slider: the scene keys it sets (friction.evolution, layer.c and/or layer.k,
// friction.law = "power" with mu0, s, phi), the record of what was read for summary.json, and one line
// saying which law and why.
struct ParamsLaw {
  std::vector<std::string> overrides;  // KEY=VALUE, applied like --set before the user's own --set
  nlohmann::json source;               // file, schema, model, why, the values with their errors
  std::string message;                 // "which and why", for the terminal
};

// Reads FILE. Two schemas:
//   new:    "relaxation": {"model": "time-controlled" | "slip-controlled" | "mixed", "c", "c_err", "k", "k_err",
//           "why"} with the steady law "mu0", "s", "phi" (and their _err) at the top level; c is the number of
//           tau = c (H/d) sqrt(m/(P d)) (eq. 6), k that of D_c = k H;
//   legacy: no "relaxation" object; the top-level "c" is the time-controlled (length-free) law.
// Throws InputError naming the key and what is allowed when a key is missing or malformed.
ParamsLaw read_params_law(const std::string& file);

}  // namespace gouge::cli
