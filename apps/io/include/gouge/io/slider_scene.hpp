// SPDX-License-Identifier: MIT
// The scene of `gouge slider` and `gouge slider scan`: TOML keys to the library's structs (one slip, driven
// cycles, the quasi-static slider), with a params.json's law as keys, and the summary's record of the law and the
// inputs.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "gouge/friction/any_law.hpp"
#include "gouge/io/config.hpp"
#include "gouge/slider/slider.hpp"

namespace gouge::io {

// The key table of a slider scene (`gouge slider --help`). Keep in step with read_slider_scene() and docs/slider.md.
[[nodiscard]] std::string slider_keys_help();

struct SliderScene {
  enum class Mode { single, cycles, quasi_static };
  Mode mode = Mode::single;
  friction::AnyLaw law;  // in the slider's units: tau as C, D_c in N/(M Omega^2)
  double mu_s = 0.6, kappa = 1.0, v_init = 0.0;
  std::string evolution = "length-free";  // an AnyEvolution name, or "aging" / "slip" (rate-and-state)
  bool rate_state = false;
  friction::RateStateParams rs{0.01, 0.015, 1e-3, 1.0, 0.6};
  slider::Method method = slider::Method::cvode_bdf;
  slider::Tolerances tol;
  bool trajectory = true, summary = true;
  std::size_t samples = 2001;
  double v0 = 0.0;                   // cycles
  long events = 0;                   // cycles
  slider::QuasiStatic quasi_static;  // quasi-static
  std::vector<double> times;         // quasi-static output times
  std::string preset;                // "" or "paper"
  nlohmann::json physical;           // empty unless the scene is physical
};

// Reads every key of a slider scene (and rejects unknown ones); InputError names the key, value and allowed.
[[nodiscard]] SliderScene read_slider_scene(Config& cfg);

// Where a slider scene comes from: the scene file ("" for none), the --set KEY=VALUE overrides, and a params.json
// of the DEM analysis whose law the scene takes ("" for none).
struct SliderInputs {
  std::string scene;
  std::vector<std::string> sets;
  std::string params;
};

// The scene's Config: the scene file, then --params' keys, then --set. law_source records --params or the
// preset for the summary, message is the line saying which law --params built ("" without --params).
[[nodiscard]] Config load_slider_config(const SliderInputs& o, const std::vector<std::string>& extra_sets,
                                        nlohmann::json& law_source, std::string& message);

// The law of the summary ("law", "evolution_law", "C", "preset"), the inputs (scene, overrides, parameters,
// version), and the Result's named fields (gouge::slider::result_fields).
void add_law(nlohmann::json& j, const SliderScene& sc);
void add_provenance(nlohmann::json& j, const SliderInputs& o, const Config& cfg, const nlohmann::json& law_source);
void add_result(nlohmann::json& j, const slider::Result& r);

}  // namespace gouge::io
