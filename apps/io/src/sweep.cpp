// SPDX-License-Identifier: MIT
// A sweep file (see sweep.hpp).
#include "gouge/io/sweep.hpp"

#include <sstream>

#include <toml.hpp>

#include "toml_text.hpp"

#include "gouge/dem/errors.hpp"
#include "gouge/io/dem_scene.hpp"
#include "gouge/io/errors.hpp"

namespace gouge::io {

namespace fs = std::filesystem;

std::string sweep_help() {
  return "Sweep file (TOML):\n"
         "  scene = \"path.toml\"      the base step scene, relative to the sweep file (required)\n"
         "  [grid]                    one array per scene key to vary; the cases are their Cartesian product,\n"
         "    \"step.V2\" = [1e-3, 3e-3]   e.g. also \"loading.P\", \"geometry.H\", \"numerics.seed\"\n"
         "  [set]                     scene keys fixed for the whole sweep (optional)\n"
         "  order = [\"geometry.H\", ...]  the grid keys from slowest- to fastest-varying (optional; cases run in\n"
         "                            index order, so list the costly axis first to finish the cheap cases first)\n"
         "A key is either varied ([grid]) or fixed ([set]), not both. Every case's scene is checked before anything\n"
         "is written: a bad value in any case is exit 2 naming the case and the key, and leaves no DIR behind.\n"
         "Each case runs `gouge dem step` in DIR/cases/<id>/ (log in log.txt); a case is done when its\n"
         "fit.json exists, so rerunning the sweep skips finished cases and resumes interrupted ones from their\n"
         "checkpoint. --shard i/n runs the cases with index % n == i (i from 0), e.g. one per array task of a\n"
         "Slurm job; `gouge dem sweep --collect DIR` then writes DIR/sweep.csv from every finished case.\n"
         "Without --shard, sweep.csv is written when all cases are done.\n";
}

namespace {

// A sweep library's refusal as the sweep file's key.
InputError sweep_error(const dem::InvalidParameter& e) { return e.field().empty() ? InputError(e.what()) : from_invalid(e); }

}  // namespace

Sweep read_sweep(const fs::path& file) {
  const toml::value doc = detail::parse_toml_file(file, "sweep");
  Sweep s;
  std::vector<std::string> order;
  for (const auto& [key, value] : doc.as_table()) {
    if (key == "scene") {
      if (!value.is_string())
        throw InputError("key 'scene' = " + detail::toml_text(value) + " must be a string (a scene path)");
      s.scene = file.parent_path() / value.as_string().str;
      if (!fs::is_regular_file(s.scene))
        throw InputError("key 'scene' = \"" + value.as_string().str + "\": '" + s.scene.string() +
                         (fs::exists(s.scene) ? "' is not a file (a directory?)" : "' does not exist"));
    } else if (key == "grid") {
      if (!value.is_table()) throw InputError("key 'grid' must be a table of arrays");
      for (const auto& [k, arr] : value.as_table()) {
        if (!arr.is_array() || arr.as_array().empty())
          throw InputError("key 'grid.\"" + k + "\"' = " + detail::toml_text(arr) + " must be a non-empty array of values");
        experiments::SweepAxis axis{k, {}};
        for (const auto& v : arr.as_array()) axis.values.push_back(detail::toml_text(v));
        s.grid.axes.push_back(std::move(axis));
      }
    } else if (key == "set") {
      if (!value.is_table()) throw InputError("key 'set' must be a table of scene keys");
      for (const auto& [k, v] : value.as_table()) s.grid.fixed.emplace_back(k, detail::toml_text(v));
    } else if (key == "order") {
      if (!value.is_array())
        throw InputError("key 'order' = " + detail::toml_text(value) + " must be an array of grid keys");
      for (const auto& v : value.as_array()) {
        if (!v.is_string())
          throw InputError("key 'order' = " + detail::toml_text(value) + " must be an array of grid keys (strings)");
        order.push_back(v.as_string().str);
      }
    } else {
      throw InputError("key '" + key + "' is not a known sweep key (allowed: scene, grid, set, order)");
    }
  }
  if (s.scene.empty()) throw InputError("key 'scene' is missing: a sweep needs its base step scene");
  if (s.grid.axes.empty()) throw InputError("key 'grid' is missing or empty: a sweep needs at least one axis");
  try {
    s.grid.axes = experiments::order_axes(std::move(s.grid.axes), order);
    s.cases = experiments::expand(s.grid);
  } catch (const dem::InvalidParameter& e) {
    throw sweep_error(e);
  }
  // Every case's scene resolved and checked before anything is written: a bad value anywhere is the
  // sweep's bad input, found now rather than when its case would run.
  for (const auto& c : s.cases) {
    try {
      (void)resolve_step_scene(s.scene, experiments::case_overrides(s.grid, c));
    } catch (const InputError& e) {
      throw InputError("sweep case " + c.id + ": " + e.what(), e.key(), e.value(), e.allowed());
    }
  }
  return s;
}

}  // namespace gouge::io
