// SPDX-License-Identifier: MIT
// The JSON of a velocity-step run (see step_records.hpp).
#include "gouge/io/step_records.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include "gouge/dem/errors.hpp"
#include "gouge/io/errors.hpp"
#include "gouge/io/output.hpp"

namespace gouge::io {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {
constexpr char step_magic[] = "GOUGE-DEM-STEP-CKPT-1\n";
}  // namespace

json step_record_json(const experiments::StepRecord& r) {
  json j{{"x", r.x},
         {"mu", r.mu},
         {"H", r.H},
         {"mu_before", r.mu_before},
         {"H_before", r.H_before},
         {"profile", r.profile},
         {"wait_x", r.wait_x},
         {"wait_mu", r.wait_mu},
         {"wait_H", r.wait_H}};
  if (!r.mu_bottom.empty()) {  // optional keys: records without them (older runs, imports) stay valid
    j["mu_bottom"] = r.mu_bottom;
    j["v_mean"] = r.v_mean;
    j["mu_bottom_before"] = r.mu_bottom_before;
    j["v_mean_before"] = r.v_mean_before;
  }
  return j;
}
experiments::StepRecord step_record_from_json(const json& j) {
  experiments::StepRecord r;
  r.x = j.at("x").get<std::vector<double>>();
  r.mu = j.at("mu").get<std::vector<double>>();
  r.H = j.at("H").get<std::vector<double>>();
  r.mu_before = j.at("mu_before").get<double>();
  r.H_before = j.at("H_before").get<double>();
  for (const json& sample : j.at("profile")) {  // an empty bin is NaN (experiments/observers.hpp), in JSON null
    auto& bins = r.profile.emplace_back();
    for (const json& v : sample) bins.push_back(v.is_null() ? std::nan("") : v.get<double>());
  }
  r.wait_x = j.value("wait_x", std::vector<double>{});
  r.wait_mu = j.value("wait_mu", std::vector<double>{});
  r.wait_H = j.value("wait_H", std::vector<double>{});
  r.mu_bottom = j.value("mu_bottom", std::vector<double>{});
  r.v_mean = j.value("v_mean", std::vector<double>{});
  r.mu_bottom_before = j.value("mu_bottom_before", 0.0);
  r.v_mean_before = j.value("v_mean_before", 0.0);
  return r;
}

// Checkpoint: magic, JSON length, JSON (records, seconds so far), then the engine's own checkpoint.
void save_step_checkpoint(const fs::path& dir, const json& state, const dem::Simulation* sim) {
  std::ostringstream os(std::ios::binary);
  const std::string text = state.dump();
  os << step_magic << text.size() << "\n" << text;
  if (sim) sim->save(os);
  atomic_write(dir / "step.checkpoint", os.str());
}

// The state of an interrupted run from DIR/step.checkpoint and its wall time so far; a file that is not such a
// checkpoint, or is damaged, is refused (InputError naming it and what is wrong).
experiments::StepRunState load_step_checkpoint(const fs::path& dir, double& seconds) {
  const fs::path file = dir / "step.checkpoint";
  const std::string where = "--resume '" + dir.string() + "': " + file.filename().string();
  std::ifstream is(file, std::ios::binary);
  if (!is) throw InputError("--resume '" + dir.string() + "': no step.checkpoint in it (nothing to resume)");
  std::string magic(sizeof(step_magic) - 1, '\0');
  is.read(magic.data(), static_cast<std::streamsize>(magic.size()));
  if (magic != step_magic) throw InputError(where + " is not a gouge step checkpoint");
  std::size_t n = 0;
  is >> n;
  is.get();
  std::error_code ec;
  const auto size = fs::file_size(file, ec);
  if (!is || ec || n > size) throw InputError(where + " is truncated or damaged (its record length does not fit the file)");
  std::string text(n, '\0');
  is.read(text.data(), static_cast<std::streamsize>(n));
  experiments::StepRunState state;
  bool has_sim = false;
  try {
    const json j = json::parse(text);
    for (const auto& r : j.at("records")) state.records.push_back(step_record_from_json(r));
    seconds = j.value("wall_seconds", 0.0);
    state.tau_guess = j.value("tau_guess", 0.0);
    has_sim = j.value("has_sim", false);
  } catch (const json::exception& e) {
    throw InputError(where + " is damaged: its records are not readable (" + e.what() + ")");
  }
  if (has_sim) {
    try {
      state.layer.emplace(dem::Simulation::load(is));
    } catch (const dem::CheckpointError& e) {
      throw InputError(where + ": " + e.what());
    }
  }
  return state;
}

// One exponential with every parameter (y1, y2 named after the quantity: mu1, mu2 or v1, v2).
json relaxation_json(const analysis::RelaxationFit& f, bool resolved, const std::string& name) {
  return {{name + "1", f.y0},
          {name + "1_err", f.y0_err},
          {name + "2", f.y_inf},
          {name + "2_err", f.y_inf_err},
          {"D_c", f.D_c},
          {"D_c_err", f.D_c_err},
          {"chi2", f.quality.chi2},
          {"dof", f.quality.dof},
          {"r_squared", f.quality.r_squared},
          {"resolved", resolved}};
}

// The two-relaxation fit of mu: every parameter, chi2, and whether each scale is resolved (inside the
// record, error below 100%, amplitude distinct from zero by 2 sigma).
json two_relaxation_json(const experiments::StepFit& f, const experiments::StepCurve& c) {
  if (!f.mu_two_ok) return nullptr;
  const auto& t = f.mu_two;
  const double x_end = c.x.empty() ? 0.0 : c.x.back();
  return {{"mu2", t.y_inf},
          {"mu2_err", t.y_inf_err},
          {"A_fast", t.A_fast},
          {"A_fast_err", t.A_fast_err},
          {"D_fast", t.D_fast},
          {"D_fast_err", t.D_fast_err},
          {"A_slow", t.A_slow},
          {"A_slow_err", t.A_slow_err},
          {"D_slow", t.D_slow},
          {"D_slow_err", t.D_slow_err},
          {"chi2", t.quality.chi2},
          {"dof", t.quality.dof},
          {"r_squared", t.quality.r_squared},
          {"fast_resolved", !c.x.empty() && experiments::fast_resolved(t, x_end)},
          {"slow_resolved", !c.x.empty() && experiments::slow_resolved(t, x_end)}};
}

// Reads a JSON file of a run directory; a file that is not JSON is bad input naming it.
json read_run_json(const fs::path& file, const std::string& flag, const std::string& dir) {
  std::ifstream is(file);
  try {
    return json::parse(is);
  } catch (const json::exception& e) {
    throw InputError(flag + " '" + dir + "': " + file.filename().string() + " is not readable JSON (" + e.what() + ")");
  }
}

}  // namespace gouge::io
