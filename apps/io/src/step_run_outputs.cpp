// SPDX-License-Identifier: MIT
// The run directory of `gouge dem step` (step_run_outputs.hpp).
#include "gouge/io/step_run_outputs.hpp"

#include <sstream>

#include "gouge/io/errors.hpp"
#include "gouge/io/dem_scene.hpp"
#include "gouge/io/step_records.hpp"
#include "gouge_version.hpp"

namespace gouge::io {

namespace fs = std::filesystem;
using nlohmann::json;

const std::vector<std::string>& quick_step_overrides() {
  static const std::vector<std::string> keys{
      "geometry.L=6",        "geometry.H=6",        "loading.P=1e-2",      "preparation.max_time=3000",
      "step.V1=1e-3",        "step.V2=1e-2",        "step.V_prepare=1e-2", "step.prepare_strain=0.3",
      "step.wait_tau=4",     "step.wait_slip=0.3",  "step.record_tau=6",   "step.samples=40",
      "step.log_samples=20", "step.realizations=4", "step.profile_bins=6"};
  return keys;
}

StepRequest read_step_request(const fs::path& dir, const std::string& flag) {
  if (!fs::exists(dir / "request.json"))
    throw InputError(flag + " '" + dir.string() + "': no request.json in it (not a gouge dem step directory)");
  const json request = read_run_json(dir / "request.json", flag, dir.string());
  StepRequest r;
  try {
    r.overrides = request.at("overrides").get<std::vector<std::string>>();
  } catch (const json::exception& e) {
    throw InputError(flag + " '" + dir.string() + "': request.json lacks its overrides (" + e.what() + ")");
  }
  r.scene = request.value("scene", std::string());
  if (fs::exists(dir / "scene.toml")) r.scene_file = dir / "scene.toml";
  return r;
}

void start_step_dir(const fs::path& dir, const StepRequest& request) {
  if (fs::exists(dir / "fit.json") || fs::exists(dir / "step.checkpoint"))
    throw InputError("--out '" + dir.string() + "' already holds a step run (fit.json or step.checkpoint): use --resume " +
                     dir.string() + " or another --out");
  make_output_dir(dir);
  if (request.scene_file) fs::copy_file(*request.scene_file, dir / "scene.toml", fs::copy_options::overwrite_existing);
  atomic_write(dir / "request.json", json{{"scene", request.scene}, {"overrides", request.overrides}}.dump(2) + "\n");
}

json step_records_json(const experiments::StepRunState& state, double wall_seconds, const json& extra) {
  json j = extra;
  j["records"] = json::array();
  for (const auto& r : state.records) j["records"].push_back(step_record_json(r));
  j["tau_guess"] = state.tau_guess;
  j["wall_seconds"] = wall_seconds;
  return j;
}

StepRecords read_step_records(const fs::path& dir, int realizations) {
  const std::string where = "--refit '" + dir.string() + "': ";
  if (!fs::exists(dir / "records.json"))
    throw InputError(where + "no records.json in it (a run finished by this version writes it)");
  const json j = read_run_json(dir / "records.json", "--refit", dir.string());
  StepRecords out;
  try {
    for (const auto& r : j.at("records")) out.state.records.push_back(step_record_from_json(r));
    out.state.tau_guess = j.at("tau_guess").get<double>();
  } catch (const json::exception& e) {
    throw InputError(where + "records.json lacks what a record holds (" + e.what() + ")");
  }
  out.wall_seconds = j.value("wall_seconds", 0.0);
  out.extra = j;
  for (const char* own : {"records", "tau_guess", "wall_seconds"}) out.extra.erase(own);
  if (static_cast<int>(out.state.records.size()) != realizations)
    throw InputError(where + "records.json holds " + std::to_string(out.state.records.size()) +
                     " realizations, the scene asks for " + std::to_string(realizations));
  return out;
}

StepRunDir open_step_run(const std::string& scene, const std::vector<std::string>& overrides, const std::string& out,
                         const std::string& resume, const std::string& refit, bool quick) {
  const std::string& again = !refit.empty() ? refit : resume;  // an existing run directory
  const std::string flag = refit.empty() ? "--resume" : "--refit";
  if (!resume.empty() && !refit.empty()) throw InputError("--resume and --refit exclude each other");
  const fs::path dir = again.empty() ? fs::path(out) : fs::path(again);
  StepRequest request{scene, overrides, std::nullopt};
  if (!again.empty())
    request = read_step_request(dir, flag);
  else if (!scene.empty())
    request.scene_file = scene;
  if (quick && again.empty()) request.overrides = with_preset(quick_step_overrides(), request.overrides);
  StepRunDir r{dir, request, resolve_step_scene(request.scene_file, request.overrides), {}};
  if (again.empty()) start_step_dir(dir, r.request);
  if (!refit.empty())
    r.run = read_step_records(dir, r.step.options.realizations);
  else if (!resume.empty() && fs::exists(dir / "step.checkpoint"))
    r.run.state = load_step_checkpoint(dir, r.run.wall_seconds);
  return r;
}

void save_step_checkpoint(const fs::path& dir, const experiments::StepRunState& state, double wall_seconds) {
  json j = step_records_json(state, wall_seconds);
  j["has_sim"] = state.layer.has_value();
  save_step_checkpoint(dir, j, state.layer ? &*state.layer : nullptr);
}

std::string step_checkpoint_note(const fs::path& dir, std::size_t completed, int realizations) {
  if (!fs::exists(dir / "step.checkpoint")) return "nothing is kept: no realization was completed";
  std::ostringstream os;
  os << (dir / "step.checkpoint").string() << " keeps ";
  if (completed == 0)
    os << "the prepared layer, no realization was completed";
  else
    os << "the " << completed << " of " << realizations << " realizations completed";
  os << "; `gouge dem step --resume " << dir.string() << "` continues from it";
  return os.str();
}

void write_step_curves(OutputSet& out, const experiments::StepCurve& c, int profile_bins) {
  auto& csv = out.open("step.csv");
  const bool momentum = !c.mu_bottom.empty();  // extra columns only when measured
  csv << "x,mu,mu_err,H,H_err" << (momentum ? ",mu_bottom,mu_bottom_err,v_mean,v_mean_err" : "") << "\n";
  for (std::size_t k = 0; k < c.x.size(); ++k) {
    csv << c.x[k] << ',' << c.mu[k] << ',' << c.mu_err[k] << ',' << c.H[k] << ',' << c.H_err[k];
    if (momentum) csv << ',' << c.mu_bottom[k] << ',' << c.mu_bottom_err[k] << ',' << c.v_mean[k] << ',' << c.v_mean_err[k];
    csv << '\n';
  }
  if (profile_bins > 0) {
    auto& prof = out.open("profile.csv");
    prof << "x,z,vx_over_V2\n";
    for (std::size_t k = 0; k < c.profile.size(); ++k)
      for (std::size_t b = 0; b < c.profile_z.size(); ++b)
        prof << c.x[k] << ',' << c.profile_z[b] << ',' << c.profile[k][b] << '\n';
  }
  auto& wait = out.open("wait.csv");
  wait << "x,mu,mu_err,H,H_err\n";
  for (std::size_t k = 0; k < c.wait_x.size(); ++k)
    wait << c.wait_x[k] << ',' << c.wait_mu[k] << ',' << c.wait_mu_err[k] << ',' << c.wait_H[k] << ',' << c.wait_H_err[k]
         << '\n';
}

std::string step_run_revision(const fs::path& dir, const std::string& flag) {
  if (!fs::exists(dir / "fit.json")) return gouge::git_revision;
  const json o = read_run_json(dir / "fit.json", flag, dir.string());
  return o.value("run_git_revision", o.value("git_revision", std::string(gouge::git_revision)));
}

json step_fit_json(const experiments::StepCurve& curve, const experiments::StepAnalysis& a,
                   const experiments::StepOptions& options, const dem::Scene& scene, const StepProvenance& from) {
  const experiments::StepFit& fit = a.fit;
  const experiments::StepSummary& sum = a.summary;
  const auto nullable = [](bool ok, double v) { return ok ? json(v) : json(nullptr); };
  const auto quality = [](const analysis::FitQuality& q, bool resolved) {
    return json{{"chi2", q.chi2}, {"dof", q.dof}, {"r_squared", q.r_squared}, {"resolved", resolved}};
  };
  json j{{"V1", options.V1},
         {"V2", options.V2},
         {"P", scene.P},
         {"H", fit.H.y_inf},
         {"tau_guess", fit.tau_guess},
         {"mu_before", curve.mu_before},
         {"H_before", curve.H_before},
         {"wait_slip", sum.wait_slip},
         {"I1", sum.I1},
         {"I2", sum.I2},
         {"realizations", curve.realizations},
         {"x_peak", fit.x_peak},
         {"mu_peak", fit.mu_peak.y0},
         {"fit_mu", quality(fit.mu.quality, sum.mu_resolved)},
         {"fit_H", quality(fit.H.quality, sum.H_resolved)},
         {"fit_mu_two", two_relaxation_json(fit, curve)},
         {"weighted", curve.realizations > 1}};
  // Each value beside its error, KEY and KEY_err.
  const auto pair = [&](const std::string& key, double value, double err) {
    j[key] = value;
    j[key + "_err"] = err;
  };
  pair("Dc_mu", fit.mu.D_c, fit.mu.D_c_err);
  pair("Dc_H", fit.H.D_c, fit.H.D_c_err);
  pair("tau", fit.tau_mu, fit.tau_mu_err);
  pair("tau_H", fit.tau_H, fit.tau_H_err);
  pair("mu1", fit.mu.y0, fit.mu.y0_err);
  pair("mu2", fit.mu.y_inf, fit.mu.y_inf_err);
  pair("H1", fit.H.y0, fit.H.y0_err);
  pair("H2", fit.H.y_inf, fit.H.y_inf_err);
  pair("mu_wait_drift", sum.mu_wait_drift.mean, sum.mu_wait_drift.err);
  pair("H_wait_drift", sum.H_wait_drift.mean, sum.H_wait_drift.err);
  pair("Dc_mu_peak", fit.mu_peak.D_c, fit.mu_peak.D_c_err);
  pair("tau_peak", fit.tau_mu_peak, fit.tau_mu_peak_err);
  j["mu_before_err"] = sum.mu_before_err;
  j["H_before_err"] = sum.H_before_err;
  j["fit_mu_peak"] = quality(fit.mu_peak.quality, sum.mu_peak_resolved);
  j["fit_mu_peak"].update({{"mu1", fit.mu_peak.y0}, {"mu2", fit.mu_peak.y_inf}, {"mu2_err", fit.mu_peak.y_inf_err}});
  const bool two = fit.mu_two_ok;
  for (const auto& [key, value] : {std::pair{"Dc_mu_slow", fit.mu_two.D_slow},
                                   {"Dc_mu_slow_err", fit.mu_two.D_slow_err},
                                   {"Dc_mu_fast", fit.mu_two.D_fast},
                                   {"Dc_mu_fast_err", fit.mu_two.D_fast_err},
                                   {"tau_slow", fit.tau_mu_slow},
                                   {"tau_slow_err", fit.tau_mu_slow_err}})
    j[key] = nullable(two, value);
  j.update({{"wall_seconds", from.wall_seconds},
            {"threads", from.threads},
            {"seed", scene.seed},
            {"scene", scene_json(scene)},
            {"parameters", from.cfg ? from.cfg->used() : json::object()},
            {"scene_file", from.scene_file},
            {"overrides", from.overrides},
            {"gouge_version", gouge::version},
            {"git_revision", gouge::git_revision},
            {"run_git_revision", from.run_revision}});
  // The momentum balance (step.momentum_balance; on a refit, whenever the records have it): its keys only when
  // measured.
  const bool momentum = !curve.mu_bottom.empty();
  if (momentum) {
    const bool m = fit.has_momentum;
    j.update({{"Dc_mu_bottom", nullable(m, fit.mu_bottom.D_c)},
              {"Dc_mu_bottom_err", nullable(m, fit.mu_bottom.D_c_err)},
              {"tau_mu_bottom", nullable(m, fit.mu_bottom.D_c / options.V2)},
              {"tau_mu_bottom_err", nullable(m, fit.mu_bottom.D_c_err / options.V2)},
              {"mu_bottom_before", curve.mu_bottom_before},
              {"fit_mu_bottom", m ? relaxation_json(fit.mu_bottom, sum.mu_bottom_resolved, "mu") : json(nullptr)},
              {"Dc_v", nullable(m, fit.v_mean.D_c)},
              {"Dc_v_err", nullable(m, fit.v_mean.D_c_err)},
              {"v_mean_before", curve.v_mean_before},
              {"fit_v_mean", m ? relaxation_json(fit.v_mean, sum.v_mean_resolved, "v") : json(nullptr)}});
  }
  // Errors over realizations (delete-one jackknife): they include the correlation along each record and the
  // spread between realizations that the fit's per-sample weights leave out.
  const experiments::StepJackknife& jk = a.jackknife;
  const auto opt = [](const std::optional<double>& e) { return e ? json(*e) : json(nullptr); };
  j["jackknife"] = {{"realizations", jk.realizations},
                    {"Dc_mu_err", opt(jk.Dc_mu_err)},
                    {"Dc_H_err", opt(jk.Dc_H_err)},
                    {"Dc_mu_peak_err", opt(jk.Dc_mu_peak_err)},
                    {"Dc_mu_slow_err", opt(jk.Dc_mu_slow_err)},
                    {"mu2_err", opt(jk.mu2_err)},
                    {"H2_err", opt(jk.H2_err)}};
  if (momentum) {
    j["jackknife"]["Dc_mu_bottom_err"] = opt(jk.Dc_mu_bottom_err);
    j["jackknife"]["Dc_v_err"] = opt(jk.Dc_v_err);
  }
  if (!from.engine.is_null()) j["engine"] = from.engine;
  return j;
}

}  // namespace gouge::io
