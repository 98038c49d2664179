// SPDX-License-Identifier: MIT
// A params.json of the DEM analysis (`gouge fit`): the friction law it names, as a record and as slider scene keys
// (`gouge slider --params FILE`; gouge.params in Python).
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace gouge::io {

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
// Throws InputError when the file cannot be read, is not JSON, or a key is missing or malformed. Its what() is the
// command line's message ("--params 'FILE': key 'KEY' ..."); key() is the key ("params" for the file as a whole),
// value() the value as JSON ("missing" for an absent or null key), allowed() what is allowed.
[[nodiscard]] ParamsLaw read_params_law(const std::string& file);

// The same from the file's text (file names it in messages). require_model = false accepts a "relaxation" object
// whose model is null (an analysis without a verdict on the relaxation): the source's "model" is then null, only
// the steady law is read, and overrides and message are empty.
[[nodiscard]] ParamsLaw parse_params_law(const std::string& text, const std::string& file, bool require_model = true);

}  // namespace gouge::io
