// SPDX-License-Identifier: MIT
// `gouge fit DIR` on a velocity-step campaign (`gouge dem campaign`): reads DIR/campaign.json and every layer
// file, runs gouge::experiments::analyse_campaign, and writes DIR/analysis.json, DIR/cases.csv,
// DIR/scaling.csv (or into --tables) and the parameter file (params.json: the relaxation law the data support and
// mu_ss(I)). `gouge fit SWEEP --origins-as-layers --out DIR`: the same analysis on a branched sweep's cases, each
// case's time origins as pseudo-layers (experiments::origins_as_layers).
#include "fit_campaign.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include <gouge/analysis/fits.hpp>
#include <gouge/dem/errors.hpp>
#include <gouge/experiments/branch_origins.hpp>
#include <gouge/experiments/campaign.hpp>
#include <nlohmann/json.hpp>

#include "errors.hpp"
#include "gouge_version.hpp"
#include <gouge/io/campaign.hpp>
#include <gouge/io/dem_scene.hpp>
#include <gouge/io/step_records.hpp>
#include <gouge/io/output.hpp>

namespace gouge::cli {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// The measure whose verdict becomes the slider's relaxation law: mu (the walls' mean) past 2 D_v, one mode.
constexpr const char* law_measure = "mu.1";

json finite(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

json mode_fit_json(const std::optional<analysis::ModeFit>& f) {
  if (!f) return nullptr;
  json modes = json::array();
  for (const auto& m : f->modes) modes.push_back(json{{"A", m.A}, {"A_err", m.A_err}, {"D", m.D}, {"D_err", m.D_err}});
  json refits = json::array();
  for (const auto& r : f->refits) {
    json rm = json::array();
    for (const auto& m : r.modes) rm.push_back(json{{"D", m.D}, {"D_err", m.D_err}});
    refits.push_back(json{{"fraction", r.fraction}, {"window", r.window}, {"ok", r.ok}, {"modes", rm}});
  }
  return json{{"modes", modes},         {"y_inf", f->y_inf},       {"y_inf_err", f->y_inf_err}, {"y0", f->y0},
              {"chi2", f->chi2},        {"dof", f->dof},           {"chi2_dof", f->chi2_dof},   {"p_value", f->p_value},
              {"x_lo", f->x_lo},        {"x_hi", f->x_hi},         {"refits", refits},
              {"flags", analysis::flag_names(f->flags)}, {"reasons", f->flags.reasons}};
}
json half_json(const std::optional<analysis::HalfRelaxation>& h) {
  if (!h) return nullptr;
  return json{{"x_half", h->x_half}, {"x_half_err", h->x_half_err}, {"y_start", h->y_start}, {"y_end", h->y_end},
              {"end_slope", h->end_slope}, {"end_slope_err", h->end_slope_err},
              {"flags", analysis::flag_names(h->flags)}, {"reasons", h->flags.reasons}};
}
json estimate(const std::optional<analysis::Estimate>& e) {
  return e ? json{{"value", e->value}, {"err", e->err}} : json(nullptr);
}
json hypothesis_json(const analysis::HypothesisFit& h) {
  json values = json::object();
  for (std::size_t i = 0; i < h.parameters.size(); ++i)
    values[h.parameters[i]] = json{{"value", h.values[i].value}, {"err", h.values[i].err}};
  return json{{"formula", h.formula}, {"values", values}, {"chi2", h.chi2}, {"dof", h.dof},
              {"p_value", h.p_value}, {"rejected", h.rejected}};
}
json jackknife_json(const std::optional<analysis::JackknifeResult>& j, const std::vector<std::string>& names) {
  if (!j) return nullptr;
  json out = json::object();
  for (std::size_t i = 0; i < names.size() && i < j->error.size(); ++i)
    out[names[i]] = j->error[i] ? json(*j->error[i]) : json(nullptr);
  out["clusters"] = j->clusters;
  out["failed"] = j->failed;
  return out;
}

}  // namespace

namespace {

// What the fit of a set of layer groups writes: tables_dir/{analysis.json, cases.csv, scaling.csv} and the
// parameter file out. source names the command; observable says what "mu" is in these records.
void write_layer_fit(const std::vector<experiments::LayerGroup>& groups, const json& provenance,
                     const experiments::CaseAnalysisOptions& options, const fs::path& tables_dir, const fs::path& out,
                     const std::string& source, const std::string& provenance_key, const std::string& observable) {
  const fs::path& dir = tables_dir;
  const experiments::CampaignAnalysis a = experiments::analyse_campaign(groups, options);
  const auto& names = experiments::measure_names();

  // Per case: the curve's provenance and every measure with its fit error and jackknife error.
  json cases = json::array();
  std::ostringstream csv;
  csv.precision(10);
  csv << "group,V1,V2,P,L,H,H_err,layers,origins,measure,D,D_err_fit,D_err_jackknife,usable,reasons\n";
  for (std::size_t ci = 0; ci < a.cases.size(); ++ci) {
    const auto& c = a.cases[ci];
    const auto& k = c.curve;
    json measures = json::object();
    for (std::size_t m = 0; m < names.size(); ++m) {
      const auto& me = c.measures[m];
      measures[names[m]] = json{{"D", me.ok ? json(me.D) : json(nullptr)}, {"D_err_fit", me.ok ? json(me.D_err) : json(nullptr)},
                                {"D_err_jackknife", finite(a.jackknife_err[ci][m])}, {"usable", me.usable},
                                {"reasons", me.reasons}};
      std::string reasons = me.reasons;
      for (char& ch : reasons)
        if (ch == ',' || ch == '\n') ch = ';';
      csv << k.group << "," << k.V1 << "," << k.V2 << "," << k.P << "," << k.L << "," << k.H << "," << k.H_err << ","
          << k.layers.size() << "," << k.origins << "," << names[m] << ",";
      if (me.ok) csv << me.D << "," << me.D_err;
      else csv << ",";
      csv << ",";
      if (std::isfinite(a.jackknife_err[ci][m])) csv << a.jackknife_err[ci][m];
      csv << "," << (me.usable ? 1 : 0) << ",\"" << reasons << "\"\n";
    }
    json curve{{"x", k.x},           {"t", k.t},         {"H", k.H_curve.y},   {"H_err", k.H_curve.err},
               {"mu", k.mu.y},       {"mu_err", k.mu.err}, {"mu_top", k.mu_top.y}, {"mu_top_err", k.mu_top.err},
               {"mu_bottom", k.mu_bottom.y}, {"mu_bottom_err", k.mu_bottom.err}, {"v", k.v.y}, {"v_err", k.v.err}};
    cases.push_back(json{{"group", k.group},       {"V1", k.V1},
                         {"V2", k.V2},             {"P", k.P},
                         {"L", k.L},               {"H_target", k.H_target},
                         {"H", k.H},               {"H_err", k.H_err},
                         {"mu_before", k.mu_before}, {"mu_before_err", k.mu_before_err},
                         {"layers", k.layers},     {"origins", k.origins},
                         {"excluded", k.excluded}, {"failures", c.failures},
                         {"mu_x_min", c.mu_x_min}, {"measures", measures},
                         {"fits", json{{"H1", mode_fit_json(c.H1)}, {"H2", mode_fit_json(c.H2)}, {"mu1", mode_fit_json(c.mu1)},
                                       {"mu2", mode_fit_json(c.mu2)}, {"v1", mode_fit_json(c.v1)},
                                       {"H_half", half_json(c.H_half)}, {"mu_half", half_json(c.mu_half)},
                                       {"v_half", half_json(c.v_half)}}},
                         {"curve", curve}});
  }

  // Across cases, per measure.
  json scaling = json::object();
  std::ostringstream scsv;
  scsv.precision(10);
  scsv << "measure,points,a,a_err_jk,b,b_err_jk,h,h_err_jk,joint_chi2,joint_dof,c_A,c_A_err_jk,chi2_A,dof_A,p_A,"
          "k_B,k_B_err_jk,chi2_B,dof_B,p_B,k_mixed,c_mixed,chi2_mixed,dof_mixed,p_mixed,verdict\n";
  for (const auto& s : a.scaling) {
    json points = json::array();
    for (std::size_t i = 0; i < s.points.size(); ++i)
      points.push_back(json{{"case", s.point_cases[i]}, {"V2", s.points[i].V2}, {"P", s.points[i].P},
                            {"H", s.points[i].H}, {"D", s.points[i].D}, {"D_err", s.points[i].D_err}});
    json entry{{"points", points}, {"excluded", s.excluded}, {"failures", s.failures}, {"notes", s.notes}};
    std::vector<std::string> joint_names{"ln_C"};
    if (s.joint) {
      for (const char* n : {"a", "b", "h"})
        if ((n[0] == 'a' && s.joint->a) || (n[0] == 'b' && s.joint->b) || (n[0] == 'h' && s.joint->h)) joint_names.push_back(n);
      entry["joint"] = json{{"C", s.joint->C}, {"C_err", s.joint->C_err}, {"a", estimate(s.joint->a)},
                            {"b", estimate(s.joint->b)}, {"h", estimate(s.joint->h)}, {"chi2", s.joint->chi2},
                            {"dof", s.joint->dof}, {"p_value", s.joint->p_value}, {"notes", s.joint->notes},
                            {"jackknife_err", jackknife_json(s.joint_jackknife, joint_names)}};
    }
    if (s.hypotheses) {
      const auto& h = *s.hypotheses;
      entry["hypotheses"] = json{{"A", hypothesis_json(h.A)}, {"B", hypothesis_json(h.B)}, {"mixed", hypothesis_json(h.mixed)},
                                 {"F_vs_A", h.F_vs_A}, {"p_F_vs_A", h.p_F_vs_A}, {"F_vs_B", h.F_vs_B},
                                 {"p_F_vs_B", h.p_F_vs_B}, {"verdict", analysis::verdict_name(h.verdict)},
                                 {"explanation", h.explanation},
                                 {"jackknife_err", jackknife_json(s.hypotheses_jackknife, {"c_A", "k_B", "k_mixed", "c_mixed"})}};
    }
    scaling[s.measure] = entry;
    auto jk = [&](const std::optional<analysis::JackknifeResult>& j, const std::vector<std::string>& nm, const std::string& want) -> std::string {
      if (!j) return "";
      for (std::size_t i = 0; i < nm.size() && i < j->error.size(); ++i)
        if (nm[i] == want && j->error[i]) {
          std::ostringstream os;
          os.precision(6);
          os << *j->error[i];
          return os.str();
        }
      return "";
    };
    auto est = [](const std::optional<analysis::Estimate>& e) -> std::string {
      if (!e) return "";
      std::ostringstream os;
      os.precision(6);
      os << e->value;
      return os.str();
    };
    scsv << s.measure << "," << s.points.size() << ",";
    if (s.joint)
      scsv << est(s.joint->a) << "," << jk(s.joint_jackknife, joint_names, "a") << "," << est(s.joint->b) << ","
           << jk(s.joint_jackknife, joint_names, "b") << "," << est(s.joint->h) << "," << jk(s.joint_jackknife, joint_names, "h")
           << "," << s.joint->chi2 << "," << s.joint->dof << ",";
    else
      scsv << ",,,,,,,,";
    if (s.hypotheses) {
      const auto& h = *s.hypotheses;
      const std::vector<std::string> hn{"c_A", "k_B", "k_mixed", "c_mixed"};
      scsv << h.A.values[0].value << "," << jk(s.hypotheses_jackknife, hn, "c_A") << "," << h.A.chi2 << "," << h.A.dof << ","
           << h.A.p_value << "," << h.B.values[0].value << "," << jk(s.hypotheses_jackknife, hn, "k_B") << "," << h.B.chi2
           << "," << h.B.dof << "," << h.B.p_value << "," << h.mixed.values[0].value << "," << h.mixed.values[1].value << ","
           << h.mixed.chi2 << "," << h.mixed.dof << "," << h.mixed.p_value << "," << analysis::verdict_name(h.verdict) << "\n";
    } else {
      scsv << ",,,,,,,,,,,,,,,\n";
    }
  }

  // The steady law mu_ss(I) = mu0 + s I^phi (eq. 14).
  const std::vector<experiments::SteadyPoint> steady = experiments::steady_points(groups, a);
  json steady_json = json::array();
  std::vector<double> I, mu, mu_err;
  for (const auto& p : steady) {
    steady_json.push_back(json{{"I", p.I}, {"mu", p.mu}, {"mu_err", p.mu_err}, {"source", p.source}});
    I.push_back(p.I), mu.push_back(p.mu), mu_err.push_back(p.mu_err);
  }

  json params{{"source", source}, {"git_revision", gouge::git_revision}, {provenance_key, provenance}};
  // The relaxation law: the verdict of the pre-registered measure.
  json relax{{"measure", law_measure}, {"observable", observable}};
  const auto law = std::find_if(a.scaling.begin(), a.scaling.end(), [](const auto& s) { return s.measure == law_measure; });
  if (law != a.scaling.end() && law->hypotheses) {
    const auto& h = *law->hypotheses;
    const std::string v(analysis::verdict_name(h.verdict));
    relax["verdict"] = v;
    relax["explanation"] = h.explanation;
    relax["chi2"] = json{{"A", h.A.chi2}, {"B", h.B.chi2}, {"mixed", h.mixed.chi2}};
    relax["dof"] = json{{"A", h.A.dof}, {"B", h.B.dof}, {"mixed", h.mixed.dof}};
    relax["p_value"] = json{{"A", h.A.p_value}, {"B", h.B.p_value}, {"mixed", h.mixed.p_value}};
    auto jkerr = [&](std::size_t i, double fallback) {
      return law->hypotheses_jackknife && i < law->hypotheses_jackknife->error.size() && law->hypotheses_jackknife->error[i]
                 ? *law->hypotheses_jackknife->error[i]
                 : fallback;
    };
    if (v == "time_controlled") {
      relax["model"] = "time-controlled";
      relax["c"] = h.A.values[0].value, relax["c_err"] = jkerr(0, h.A.values[0].err);
      relax["why"] = "the slip-controlled hypothesis is rejected and the time-controlled one is not: " + h.explanation;
    } else if (v == "slip_controlled") {
      relax["model"] = "slip-controlled";
      relax["k"] = h.B.values[0].value, relax["k_err"] = jkerr(1, h.B.values[0].err);
      relax["why"] = "the time-controlled hypothesis is rejected and the slip-controlled one is not: " + h.explanation;
    } else {
      // mixed, indistinguishable or none: the two-term law, which contains both, with both coefficients fitted.
      relax["model"] = "mixed";
      relax["k"] = h.mixed.values[0].value, relax["k_err"] = jkerr(2, h.mixed.values[0].err);
      relax["c"] = h.mixed.values[1].value, relax["c_err"] = jkerr(3, h.mixed.values[1].err);
      relax["why"] = "verdict '" + v + "': the two-term law D = k H + c V2 H sqrt(m/(P d)) with both coefficients fitted (" +
                     h.explanation + ")";
    }
  } else {
    relax["model"] = nullptr;
    relax["why"] = "too few usable cases of " + std::string(law_measure) + " to test the hypotheses";
  }
  params["relaxation"] = relax;
  if (I.size() >= 4) {
    try {
      const analysis::OffsetPowerFit f = analysis::fit_offset_power(I, mu, mu_err);
      params["mu0"] = f.mu0, params["mu0_err"] = f.mu0_err;
      params["s"] = f.s, params["s_err"] = f.s_err;
      params["phi"] = f.phi, params["phi_err"] = f.phi_err;
      params["mu_ss_fit"] = json{{"chi2", f.quality.chi2}, {"dof", f.quality.dof}, {"points", steady_json}};
    } catch (const analysis::FitError& e) {
      params["mu_ss_fit"] = json{{"error", e.what()}, {"points", steady_json}};
    }
  } else {
    params["mu_ss_fit"] = json{{"error", "fewer than 4 points"}, {"points", steady_json}};
  }

  io::atomic_write(dir / "analysis.json", json{{"cases", cases}, {"scaling", scaling}, {"steady", steady_json},
                                           {"git_revision", gouge::git_revision}}.dump(1) + "\n");
  io::atomic_write(dir / "cases.csv", csv.str());
  io::atomic_write(dir / "scaling.csv", scsv.str());
  io::atomic_write(out, params.dump(2) + "\n");
  std::cout << (provenance_key == "campaign" ? "campaign fit: " : "origins-as-layers fit: ") << a.cases.size() << " cases; relaxation (" << law_measure << "): "
            << (relax["model"].is_null() ? std::string("undetermined") : relax["model"].get<std::string>()) << " -> "
            << out.string() << " (tables: analysis.json, cases.csv, scaling.csv in " << dir.string() << ")\n";
}

}  // namespace

void run_fit_campaign(const std::string& dir_text, const std::string& out_text, const std::string& tables_text) {
  const fs::path dir = dir_text;
  const fs::path tables = tables_text.empty() ? dir : fs::path(tables_text);
  io::make_output_dir(tables, "--tables");
  json provenance = json::object();
  const std::vector<experiments::LayerGroup> groups = io::read_campaign_layers(dir, provenance);
  write_layer_fit(groups, provenance, experiments::CaseAnalysisOptions{}, tables,
                  out_text.empty() ? dir / "params.json" : fs::path(out_text), "gouge fit " + dir.string(), "campaign",
                  "mu (mean of the two walls), fitted past max(0.05 d, 2 D_v)");
}

void run_fit_origins(const std::string& dir_text, const std::string& out_text) {
  const fs::path dir = dir_text, cases = dir / "cases";
  if (out_text.empty())
    throw InputError("--origins-as-layers needs --out DIR: the directory for analysis.json, cases.csv, scaling.csv and "
                     "params.json");
  if (!fs::is_directory(cases))
    throw InputError("'" + dir.string() + "' has no cases/ folder: --origins-as-layers reads a `gouge dem sweep` "
                     "directory whose cases were run with step.branch = true");
  std::vector<fs::path> case_dirs;
  for (const auto& e : fs::directory_iterator(cases))
    if (e.is_directory() && fs::exists(e.path() / "records.json")) case_dirs.push_back(e.path());
  std::sort(case_dirs.begin(), case_dirs.end());
  if (case_dirs.empty()) throw InputError("'" + cases.string() + "' holds no case with records.json");
  std::vector<experiments::LayerGroup> groups;
  json list = json::array();
  for (const fs::path& c : case_dirs) {
    const json request = io::read_json_file(c / "request.json");
    std::vector<std::string> overrides;
    try {
      overrides = request.at("overrides").get<std::vector<std::string>>();
    } catch (const json::exception& e) {
      throw InputError("'" + (c / "request.json").string() + "': no list 'overrides' (" + e.what() + ")");
    }
    const io::ResolvedStep step = io::resolve_step_scene(c / "scene.toml", overrides);
    experiments::BranchRun run;
    run.name = c.filename().string();
    run.scene = step.spec.scene;
    run.options = step.options;
    const json records = io::read_json_file(c / "records.json");
    try {
      for (const auto& r : records.at("records")) run.records.push_back(io::step_record_from_json(r));
    } catch (const json::exception& e) {
      throw InputError("'" + (c / "records.json").string() + "': not a step record file (" + e.what() + ")");
    }
    try {
      groups.push_back(experiments::origins_as_layers(run));
    } catch (const dem::InvalidParameter& e) {
      throw InputError("case '" + run.name + "': " + e.what());
    }
    list.push_back(json{{"case", run.name}, {"overrides", overrides}, {"origins", run.records.size()},
                        {"run_git_revision", records.value("git_revision", request.value("git_revision", ""))}});
  }
  const fs::path out = out_text;
  io::make_output_dir(out, "--out");
  const json provenance{
      {"sweep", dir.string()},
      {"cases", list},
      {"replicates",
       "pseudo-layers: the time origins of one layer per case (0.5 d of slip apart on one run at V1; H decorrelates over "
       "about 1 d), not independent layers. Every error over them, and the window check built on those errors, "
       "understates the scatter between independent layers (by 2-3 times on these records)."}};
  experiments::CaseAnalysisOptions options;
  options.stationarity.window_slip = 0.0;  // each pseudo-layer's gate is the correlated test over the waits before it
  write_layer_fit(groups, provenance, options, out, out / "params.json", "gouge fit " + dir.string() + " --origins-as-layers",
                  "origins_as_layers", "mu (the top wall: these records have no bottom-wall traction), fitted past max(0.05 d, 2 D_v)");
}

}  // namespace gouge::cli
