// SPDX-License-Identifier: MIT
// A resolved scene as TOML (see scene_show.hpp).
#include "gouge/io/scene_show.hpp"

#include <map>
#include <sstream>
#include <utility>

#include "gouge/io/dem_scene.hpp"
#include "gouge/io/output.hpp"
#include "gouge/io/slider_scene.hpp"

namespace gouge::io {

std::string scene_command(const Config& cfg, const std::string& asked) {
  if (asked != "auto") return asked;
  if (cfg.has("step")) return "dem step";
  for (const char* t : {"geometry", "loading", "contact", "numerics", "preparation", "run"})
    if (cfg.has(t)) return "dem run";
  return "slider";
}

void read_scene_for(Config& cfg, const std::string& command, const std::vector<std::string>& overrides) {
  if (command == "slider") {
    (void)read_slider_scene(cfg);
  } else if (command == "dem step") {
    (void)read_step_options(cfg);
    read_dem_scene(cfg, /*with_run=*/false);
  } else {
    read_dem_scene(cfg, /*with_run=*/true, overrides);
  }
}

std::string slider_key_unit(const std::string& key) {
  static const std::map<std::string, std::string> units = {
      {"slider.C", "Omega tau (dimensionless)"},
      {"slider.v_init", "N/(M Omega)"},
      {"slider.v0", "N/(M Omega)"},
      {"friction.V_star", "N/(M Omega)"},
      {"friction.D_c", "N/(M Omega^2)"},
      {"solver.max_time", "1/Omega (s = Omega t)"},
      {"solver.max_steps", "steps"},
      {"output.samples", "rows"},
      {"output.max_bytes", "bytes"},
      {"slider.events", "slip events"},
  };
  if (const auto it = units.find(key); it != units.end()) return it->second;
  if (key.rfind("block.", 0) == 0 || key.rfind("layer.", 0) == 0) return "the unit written with the value";
  return "dimensionless";
}

std::string toml_value(const nlohmann::json& v) {
  if (v.is_object() && v.contains("value") && v.contains("unit"))
    return nlohmann::json(shortest(v["value"].get<double>()) + " " + v["unit"].get<std::string>()).dump();
  if (v.is_number_float()) {
    std::string s = shortest(v.get<double>());
    if (s.find_first_of(".eEn") == std::string::npos) s += ".0";  // 12 -> 12.0 (n: inf, nan)
    return s;
  }
  return v.dump();  // integers, booleans, strings (JSON's escapes are TOML's)
}

std::string resolved_toml(const Config& cfg, const std::string& command, const std::string& version) {
  std::ostringstream os;
  os << "# The resolved scene of `gouge " << command << "` (gouge " << version << "): every key it reads with the\n"
     << "# value it uses; after each: its default, what is allowed, its unit. Keys left to their default are\n"
     << "# commented out. Rerun it as: gouge " << command << " THIS.toml\n";
  std::map<std::string, std::vector<std::pair<std::string, const Config::Resolved*>>> tables;
  for (const auto& [key, r] : cfg.resolved()) {
    const auto dot = key.rfind('.');
    tables[dot == std::string::npos ? "" : key.substr(0, dot)].emplace_back(
        dot == std::string::npos ? key : key.substr(dot + 1), &r);
  }
  for (const auto& [table, keys] : tables) {
    if (!table.empty()) os << "\n[" << table << "]\n";
    for (const auto& [leaf, r] : keys) {
      const std::string key = table.empty() ? leaf : table + "." + leaf;
      std::string note = r->fallback.is_null() ? "no default" : "default " + toml_value(r->fallback);
      if (!r->allowed.empty()) note += "; allowed " + r->allowed;
      const bool slider_number = command == "slider" && (r->value.is_number() || r->value.is_object());
      const std::string unit = slider_number ? slider_key_unit(key) : dem_key_note(key);
      if (!unit.empty()) note += "; " + unit;
      // A key the scene leaves to its default is shown commented out: the rerun resolves it the same way, and
      // keys that only some choices allow (solver.jacobian_I_eps, not with rate-and-state) are not set by it.
      os << (r->given ? "" : "# ") << leaf << " = " << toml_value(r->value) << "  # " << note << "\n";
    }
  }
  return os.str();
}

}  // namespace gouge::io
