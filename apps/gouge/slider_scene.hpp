// SPDX-License-Identifier: MIT
// The scene of `gouge slider` and `gouge slider scan`: TOML keys to the library's structs (one slip, driven
// cycles, the quasi-static slider), the summary's record of the law and the inputs, and the error mapping.
#pragma once

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

#include <nlohmann/json.hpp>

#include <gouge/io/config.hpp>
#include "errors.hpp"
#include "gouge/friction/any_law.hpp"
#include "gouge/slider/slider.hpp"

namespace gouge::cli {

// The key table of `gouge slider --help` (CLI11 footer). Keep in step with read_slider_scene() and docs/slider.md.
extern const char* const slider_key_help;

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
  double v0 = 0.0;  // cycles
  long events = 0;  // cycles
  slider::QuasiStatic quasi_static;  // quasi-static
  std::vector<double> times;         // quasi-static output times
  std::string preset;                // "" or "paper"
  nlohmann::json physical;           // empty unless the scene is physical
};

// Reads every key of a slider scene (and rejects unknown ones); InputError names the key, value and allowed.
[[nodiscard]] SliderScene read_slider_scene(io::Config& cfg);

struct SliderOptions {
  std::string scene;
  std::vector<std::string> sets;
  std::string out = "out/slider";
  std::string params;  // --params params.json of the DEM analysis
};

// The scene's Config: the scene file, then --params' keys, then --set. law_source records --params or the
// preset for the summary, message is the line saying which law --params built ("" without --params).
[[nodiscard]] io::Config load_slider_config(const SliderOptions& o, const std::vector<std::string>& extra_sets,
                                        nlohmann::json& law_source, std::string& message);

// The law of the summary ("law", "evolution_law", "C", "preset"), the inputs (scene, overrides, parameters,
// version), and the Result's named fields (gouge::slider::result_fields).
void add_law(nlohmann::json& j, const SliderScene& sc);
void add_provenance(nlohmann::json& j, const SliderOptions& o, const io::Config& cfg, const nlohmann::json& law_source);
void add_result(nlohmann::json& j, const slider::Result& r);

// --out DIR checked (and created) once the scene is valid, before the solve: an existing non-directory, or a
// directory that cannot be created or written, is bad input (exit 2) with the path and the system's reason.
void check_out_dir(const std::filesystem::path& dir);

}  // namespace gouge::cli
