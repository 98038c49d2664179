// SPDX-License-Identifier: MIT
// `gouge show SCENE.toml [--set KEY=VALUE]...`: the resolved scene as TOML a user can save and rerun, every key
// with the value the command would use and, beside it, its default, what is allowed and its unit.
#include <iostream>
#include <map>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "commands.hpp"
#include <gouge/io/config.hpp>
#include <gouge/io/dem_scene.hpp>
#include "errors.hpp"
#include "gouge_version.hpp"
#include <gouge/io/output.hpp>
#include <gouge/io/slider_scene.hpp>

namespace gouge::cli {

namespace {

struct ShowOptions {
  std::string scene;
  std::vector<std::string> overrides;
  std::string command = "auto";
};

// The command a scene is for, from its tables when not given: [step] is `dem step`'s, the DEM's tables are
// `dem run`'s, anything else is the slider's.
std::string command_of(const io::Config& cfg, const std::string& asked) {
  if (asked != "auto") return asked;
  if (cfg.has("step")) return "dem step";
  for (const char* t : {"geometry", "loading", "contact", "numerics", "preparation", "run"})
    if (cfg.has(t)) return "dem run";
  return "slider";
}

// The unit of a slider key (the slider's dimensionless units; physical keys carry theirs in the value).
std::string slider_unit(const std::string& key) {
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

// A value as TOML: numbers that read back to the same double (a float keeps its point), quoted strings, and
// a physical quantity ({value, unit, si}) as "VALUE UNIT".
std::string toml_of(const nlohmann::json& v) {
  if (v.is_object() && v.contains("value") && v.contains("unit"))
    return nlohmann::json(io::shortest(v["value"].get<double>()) + " " + v["unit"].get<std::string>()).dump();
  if (v.is_number_float()) {
    std::string s = io::shortest(v.get<double>());
    if (s.find_first_of(".eEn") == std::string::npos) s += ".0";  // 12 -> 12.0 (n: inf, nan)
    return s;
  }
  return v.dump();  // integers, booleans, strings (JSON's escapes are TOML's)
}

std::string show(const io::Config& cfg, const std::string& command) {
  std::ostringstream os;
  os << "# The resolved scene of `gouge " << command << "` (gouge " << gouge::version << "): every key it reads with the\n"
     << "# value it uses; after each: its default, what is allowed, its unit. Keys left to their default are\n"
     << "# commented out. Rerun it as: gouge " << command << " THIS.toml\n";
  std::map<std::string, std::vector<std::pair<std::string, const io::Config::Resolved*>>> tables;
  for (const auto& [key, r] : cfg.resolved()) {
    const auto dot = key.rfind('.');
    tables[dot == std::string::npos ? "" : key.substr(0, dot)].emplace_back(
        dot == std::string::npos ? key : key.substr(dot + 1), &r);
  }
  for (const auto& [table, keys] : tables) {
    if (!table.empty()) os << "\n[" << table << "]\n";
    for (const auto& [leaf, r] : keys) {
      const std::string key = table.empty() ? leaf : table + "." + leaf;
      std::string note = r->fallback.is_null() ? "no default" : "default " + toml_of(r->fallback);
      if (!r->allowed.empty()) note += "; allowed " + r->allowed;
      const std::string unit = !r->value.is_number() && !r->value.is_object() ? io::dem_key_note(key)
                               : command == "slider"                            ? slider_unit(key)
                                                                                : io::dem_key_note(key);
      if (!unit.empty()) note += "; " + unit;
      // A key the scene leaves to its default is shown commented out: the rerun resolves it the same way, and
      // keys that only some choices allow (solver.jacobian_I_eps, not with rate-and-state) are not set by it.
      os << (r->given ? "" : "# ") << leaf << " = " << toml_of(r->value) << "  # " << note << "\n";
    }
  }
  return os.str();
}

void run_show(const ShowOptions& o) {
  std::optional<std::filesystem::path> file;
  if (!o.scene.empty()) file = o.scene;
  io::Config cfg = io::Config::load(file, o.overrides);
  const std::string command = command_of(cfg, o.command);
  with_errors("show", [&] {
    if (command == "slider") {
      (void)io::read_slider_scene(cfg);
    } else if (command == "dem step") {
      (void)io::read_step_options(cfg);
      io::read_dem_scene(cfg, /*with_run=*/false);
    } else {
      io::read_dem_scene(cfg, /*with_run=*/true, o.overrides);
    }
  });
  std::cout << show(cfg, command);
}

}  // namespace

void add_show_command(CLI::App& app) {
  auto opts = std::make_shared<ShowOptions>();
  CLI::App* cmd = app.add_subcommand(
      "show",
      "Print the resolved scene: every key the command reads, with the value it would use, its default, what is "
      "allowed and its unit, as TOML that can be saved and rerun (the same scene again). Checks the scene as the "
      "command would (exit 2 on bad input) and runs nothing.");
  add_scene_options(*cmd, opts->scene, opts->overrides, "scene file (TOML); without it every key takes its default");
  cmd->add_option("--for", opts->command,
                  "the command the scene is for: \"slider\", \"dem run\" or \"dem step\" (default: from the scene's "
                  "tables: [step] -> dem step, [geometry], [loading], ... -> dem run, else slider)")
      ->check(CLI::IsMember({"auto", "slider", "dem run", "dem step"}));
  cmd->callback([opts] { run_show(*opts); });
}

}  // namespace gouge::cli
