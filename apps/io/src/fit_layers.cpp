// SPDX-License-Identifier: MIT
// The campaign analysis of layers written as analysis.json, cases.csv, scaling.csv and params.json (fit_layers.hpp).
#include "gouge/io/fit_layers.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "gouge/analysis/fit_outcomes.hpp"
#include "gouge/dem/errors.hpp"
#include "gouge/experiments/branch_origins.hpp"
#include "gouge/io/campaign.hpp"
#include "gouge/io/dem_scene.hpp"
#include "gouge/io/errors.hpp"
#include "gouge/io/output.hpp"
#include "gouge/io/step_records.hpp"
#include "gouge_version.hpp"

namespace gouge::io {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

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
  return json{{"modes", modes},
              {"y_inf", f->y_inf},
              {"y_inf_err", f->y_inf_err},
              {"y0", f->y0},
              {"chi2", f->chi2},
              {"dof", f->dof},
              {"chi2_dof", f->chi2_dof},
              {"p_value", f->p_value},
              {"x_lo", f->x_lo},
              {"x_hi", f->x_hi},
              {"refits", refits},
              {"flags", analysis::flag_names(f->flags)},
              {"reasons", f->flags.reasons}};
}
json half_json(const std::optional<analysis::HalfRelaxation>& h) {
  if (!h) return nullptr;
  return json{{"x_half", h->x_half},
              {"x_half_err", h->x_half_err},
              {"y_start", h->y_start},
              {"y_end", h->y_end},
              {"end_slope", h->end_slope},
              {"end_slope_err", h->end_slope_err},
              {"flags", analysis::flag_names(h->flags)},
              {"reasons", h->flags.reasons}};
}
json estimate(const std::optional<analysis::Estimate>& e) {
  return e ? json{{"value", e->value}, {"err", e->err}} : json(nullptr);
}
json hypothesis_json(const analysis::HypothesisFit& h) {
  json values = json::object();
  for (std::size_t i = 0; i < h.parameters.size(); ++i)
    values[h.parameters[i]] = json{{"value", h.values[i].value}, {"err", h.values[i].err}};
  return json{{"formula", h.formula}, {"values", values},     {"chi2", h.chi2},
              {"dof", h.dof},         {"p_value", h.p_value}, {"rejected", h.rejected}};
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
// A number as scaling.csv writes it (6 significant digits); empty when absent.
std::string cell(const std::optional<double>& v) {
  if (!v) return "";
  std::ostringstream os;
  os.precision(6);
  os << *v;
  return os.str();
}
// The jackknife error of the quantity named want (names: the jackknife's quantities in order).
std::optional<double> jk_error(const std::optional<analysis::JackknifeResult>& j, const std::vector<std::string>& names,
                               const std::string& want) {
  if (j)
    for (std::size_t i = 0; i < names.size() && i < j->error.size(); ++i)
      if (names[i] == want && j->error[i]) return *j->error[i];
  return std::nullopt;
}
std::optional<double> value_of(const std::optional<analysis::Estimate>& e) {
  return e ? std::optional<double>(e->value) : std::nullopt;
}

// Per case: the curve's provenance and every measure with its fit error and jackknife error.
void write_cases(const experiments::CampaignAnalysis& a, json& cases, std::string& text) {
  const auto& names = experiments::measure_names();
  cases = json::array();
  std::ostringstream csv;
  csv.precision(10);
  csv << "group,V1,V2,P,L,H,H_err,layers,origins,measure,D,D_err_fit,D_err_jackknife,usable,reasons\n";
  for (std::size_t ci = 0; ci < a.cases.size(); ++ci) {
    const auto& c = a.cases[ci];
    const auto& k = c.curve;
    json measures = json::object();
    for (std::size_t m = 0; m < names.size(); ++m) {
      const auto& me = c.measures[m];
      measures[names[m]] = json{{"D", me.ok ? json(me.D) : json(nullptr)},
                                {"D_err_fit", me.ok ? json(me.D_err) : json(nullptr)},
                                {"D_err_jackknife", finite(a.jackknife_err[ci][m])},
                                {"usable", me.usable},
                                {"reasons", me.reasons}};
      std::string reasons = me.reasons;
      for (char& ch : reasons)
        if (ch == ',' || ch == '\n') ch = ';';
      csv << k.group << "," << k.V1 << "," << k.V2 << "," << k.P << "," << k.L << "," << k.H << "," << k.H_err << ","
          << k.layers.size() << "," << k.origins << "," << names[m] << ",";
      if (me.ok)
        csv << me.D << "," << me.D_err;
      else
        csv << ",";
      csv << ",";
      if (std::isfinite(a.jackknife_err[ci][m])) csv << a.jackknife_err[ci][m];
      csv << "," << (me.usable ? 1 : 0) << ",\"" << reasons << "\"\n";
    }
    json curve{{"x", k.x},
               {"t", k.t},
               {"H", k.H_curve.y},
               {"H_err", k.H_curve.err},
               {"mu", k.mu.y},
               {"mu_err", k.mu.err},
               {"mu_top", k.mu_top.y},
               {"mu_top_err", k.mu_top.err},
               {"mu_bottom", k.mu_bottom.y},
               {"mu_bottom_err", k.mu_bottom.err},
               {"v", k.v.y},
               {"v_err", k.v.err}};
    cases.push_back(json{{"group", k.group},
                         {"V1", k.V1},
                         {"V2", k.V2},
                         {"P", k.P},
                         {"L", k.L},
                         {"H_target", k.H_target},
                         {"H", k.H},
                         {"H_err", k.H_err},
                         {"mu_before", k.mu_before},
                         {"mu_before_err", k.mu_before_err},
                         {"layers", k.layers},
                         {"origins", k.origins},
                         {"excluded", k.excluded},
                         {"failures", c.failures},
                         {"mu_x_min", c.mu_x_min},
                         {"measures", measures},
                         {"fits", json{{"H1", mode_fit_json(c.H1)},
                                       {"H2", mode_fit_json(c.H2)},
                                       {"mu1", mode_fit_json(c.mu1)},
                                       {"mu2", mode_fit_json(c.mu2)},
                                       {"v1", mode_fit_json(c.v1)},
                                       {"H_half", half_json(c.H_half)},
                                       {"mu_half", half_json(c.mu_half)},
                                       {"v_half", half_json(c.v_half)}}},
                         {"curve", curve}});
  }
  text = csv.str();
}

// Across cases, per measure.
void write_scaling(const experiments::CampaignAnalysis& a, json& scaling, std::string& text) {
  scaling = json::object();
  std::ostringstream scsv;
  scsv.precision(10);
  scsv << "measure,points,a,a_err_jk,b,b_err_jk,h,h_err_jk,joint_chi2,joint_dof,c_A,c_A_err_jk,chi2_A,dof_A,p_A,"
          "k_B,k_B_err_jk,chi2_B,dof_B,p_B,k_mixed,c_mixed,chi2_mixed,dof_mixed,p_mixed,verdict\n";
  const std::vector<std::string> hn{"c_A", "k_B", "k_mixed", "c_mixed"};
  for (const auto& s : a.scaling) {
    json points = json::array();
    for (std::size_t i = 0; i < s.points.size(); ++i)
      points.push_back(json{{"case", s.point_cases[i]},
                            {"V2", s.points[i].V2},
                            {"P", s.points[i].P},
                            {"H", s.points[i].H},
                            {"D", s.points[i].D},
                            {"D_err", s.points[i].D_err}});
    json entry{{"points", points}, {"excluded", s.excluded}, {"failures", s.failures}, {"notes", s.notes}};
    std::vector<std::string> joint_names{"ln_C"};
    if (s.joint) {
      for (const char* n : {"a", "b", "h"})
        if ((n[0] == 'a' && s.joint->a) || (n[0] == 'b' && s.joint->b) || (n[0] == 'h' && s.joint->h))
          joint_names.push_back(n);
      entry["joint"] = json{{"C", s.joint->C},           {"C_err", s.joint->C_err},
                            {"a", estimate(s.joint->a)}, {"b", estimate(s.joint->b)},
                            {"h", estimate(s.joint->h)}, {"chi2", s.joint->chi2},
                            {"dof", s.joint->dof},       {"p_value", s.joint->p_value},
                            {"notes", s.joint->notes},   {"jackknife_err", jackknife_json(s.joint_jackknife, joint_names)}};
    }
    if (s.hypotheses) {
      const auto& h = *s.hypotheses;
      entry["hypotheses"] = json{{"A", hypothesis_json(h.A)},
                                 {"B", hypothesis_json(h.B)},
                                 {"mixed", hypothesis_json(h.mixed)},
                                 {"F_vs_A", h.F_vs_A},
                                 {"p_F_vs_A", h.p_F_vs_A},
                                 {"F_vs_B", h.F_vs_B},
                                 {"p_F_vs_B", h.p_F_vs_B},
                                 {"verdict", analysis::verdict_name(h.verdict)},
                                 {"explanation", h.explanation},
                                 {"jackknife_err", jackknife_json(s.hypotheses_jackknife, hn)}};
    }
    scaling[s.measure] = entry;
    const auto jk = [&](const std::string& want) { return cell(jk_error(s.joint_jackknife, joint_names, want)); };
    const auto hjk = [&](const std::string& want) { return cell(jk_error(s.hypotheses_jackknife, hn, want)); };
    scsv << s.measure << "," << s.points.size() << ",";
    if (s.joint)
      scsv << cell(value_of(s.joint->a)) << "," << jk("a") << "," << cell(value_of(s.joint->b)) << "," << jk("b") << ","
           << cell(value_of(s.joint->h)) << "," << jk("h") << "," << s.joint->chi2 << "," << s.joint->dof << ",";
    else
      scsv << ",,,,,,,,";
    if (s.hypotheses) {
      const auto& h = *s.hypotheses;
      scsv << h.A.values[0].value << "," << hjk("c_A") << "," << h.A.chi2 << "," << h.A.dof << "," << h.A.p_value << ","
           << h.B.values[0].value << "," << hjk("k_B") << "," << h.B.chi2 << "," << h.B.dof << "," << h.B.p_value << ","
           << h.mixed.values[0].value << "," << h.mixed.values[1].value << "," << h.mixed.chi2 << "," << h.mixed.dof << ","
           << h.mixed.p_value << "," << analysis::verdict_name(h.verdict) << "\n";
    } else {
      scsv << ",,,,,,,,,,,,,,,\n";
    }
  }
  text = scsv.str();
}

// The relaxation law: the verdict of the pre-registered measure.
json relaxation_json(const experiments::CampaignAnalysis& a, const std::string& observable) {
  json relax{{"measure", law_measure}, {"observable", observable}};
  const auto law = std::find_if(a.scaling.begin(), a.scaling.end(), [](const auto& s) { return s.measure == law_measure; });
  const bool tested = law != a.scaling.end() && law->hypotheses;
  const analysis::RelaxationLaw r = analysis::relaxation_law(tested ? law->hypotheses : std::nullopt,
                                                             tested ? law->hypotheses_jackknife : std::nullopt, law_measure);
  relax["why"] = r.why;
  if (!tested) {
    relax["model"] = nullptr;
    return relax;
  }
  const auto& h = *law->hypotheses;
  relax["verdict"] = r.verdict;
  relax["explanation"] = h.explanation;
  relax["chi2"] = json{{"A", h.A.chi2}, {"B", h.B.chi2}, {"mixed", h.mixed.chi2}};
  relax["dof"] = json{{"A", h.A.dof}, {"B", h.B.dof}, {"mixed", h.mixed.dof}};
  relax["p_value"] = json{{"A", h.A.p_value}, {"B", h.B.p_value}, {"mixed", h.mixed.p_value}};
  relax["model"] = r.model;
  if (r.c) relax["c"] = r.c->value, relax["c_err"] = r.c->err;
  if (r.k) relax["k"] = r.k->value, relax["k_err"] = r.k->err;
  return relax;
}

}  // namespace

LayerFitTables layer_fit_tables(const std::vector<experiments::LayerGroup>& groups, const experiments::CampaignAnalysis& a,
                                const LayerFitSource& source) {
  LayerFitTables t;
  json cases, scaling;
  write_cases(a, cases, t.cases_csv);
  write_scaling(a, scaling, t.scaling_csv);
  // The steady law mu_ss(I) = mu0 + s I^phi (eq. 14).
  json steady_json = json::array();
  std::vector<analysis::SteadyPoint> points;
  for (const auto& p : experiments::steady_points(groups, a)) {
    steady_json.push_back(json{{"I", p.I}, {"mu", p.mu}, {"mu_err", p.mu_err}, {"source", p.source}});
    points.push_back({p.I, p.mu, p.mu_err});
  }
  t.params = json{
      {"source", source.source}, {"git_revision", gouge::git_revision}, {source.provenance_key, source.provenance}};
  t.params["relaxation"] = relaxation_json(a, source.observable);
  const analysis::SteadyPowerOutcome power = analysis::fit_steady_power(points);
  if (const auto& f = power.fit) {
    t.params["mu0"] = f->mu0, t.params["mu0_err"] = f->mu0_err;
    t.params["s"] = f->s, t.params["s_err"] = f->s_err;
    t.params["phi"] = f->phi, t.params["phi_err"] = f->phi_err;
    t.params["mu_ss_fit"] = json{{"chi2", f->quality.chi2}, {"dof", f->quality.dof}, {"points", steady_json}};
  } else {
    t.params["mu_ss_fit"] = json{{"error", power.error}, {"points", steady_json}};
  }
  t.analysis = json{{"cases", cases}, {"scaling", scaling}, {"steady", steady_json}, {"git_revision", gouge::git_revision}};
  return t;
}

std::string write_layer_fit(const std::vector<experiments::LayerGroup>& groups,
                            const experiments::CaseAnalysisOptions& options, const LayerFitSource& source,
                            const fs::path& dir, const fs::path& out) {
  const experiments::CampaignAnalysis a = experiments::analyse_campaign(groups, options);
  const LayerFitTables t = layer_fit_tables(groups, a, source);
  atomic_write(dir / "analysis.json", t.analysis.dump(1) + "\n");
  atomic_write(dir / "cases.csv", t.cases_csv);
  atomic_write(dir / "scaling.csv", t.scaling_csv);
  atomic_write(out, t.params.dump(2) + "\n");
  const json& model = t.params["relaxation"]["model"];
  return std::string(source.provenance_key == "campaign" ? "campaign fit: " : "origins-as-layers fit: ") +
         std::to_string(a.cases.size()) + " cases; relaxation (" + law_measure +
         "): " + (model.is_null() ? std::string("undetermined") : model.get<std::string>()) + " -> " + out.string() +
         " (tables: analysis.json, cases.csv, scaling.csv in " + dir.string() + ")";
}

std::string fit_campaign_dir(const fs::path& dir, const fs::path& out, const fs::path& tables_dir) {
  const fs::path tables = tables_dir.empty() ? dir : tables_dir;
  make_output_dir(tables, "--tables");
  json provenance = json::object();
  const std::vector<experiments::LayerGroup> groups = read_campaign_layers(dir, provenance);
  return write_layer_fit(
      groups, experiments::CaseAnalysisOptions{},
      {"gouge fit " + dir.string(), "campaign", provenance, "mu (mean of the two walls), fitted past max(0.05 d, 2 D_v)"},
      tables, out.empty() ? dir / "params.json" : out);
}

std::vector<experiments::LayerGroup> read_origins_layers(const fs::path& dir, json& list) {
  const fs::path cases = dir / "cases";
  if (!fs::is_directory(cases))
    throw InputError("'" + dir.string() +
                     "' has no cases/ folder: --origins-as-layers reads a `gouge dem sweep` "
                     "directory whose cases were run with step.branch = true");
  std::vector<fs::path> case_dirs;
  for (const auto& e : fs::directory_iterator(cases))
    if (e.is_directory() && fs::exists(e.path() / "records.json")) case_dirs.push_back(e.path());
  std::sort(case_dirs.begin(), case_dirs.end());
  if (case_dirs.empty()) throw InputError("'" + cases.string() + "' holds no case with records.json");
  std::vector<experiments::LayerGroup> groups;
  list = json::array();
  for (const fs::path& c : case_dirs) {
    const json request = read_json_file(c / "request.json");
    std::vector<std::string> overrides;
    try {
      overrides = request.at("overrides").get<std::vector<std::string>>();
    } catch (const json::exception& e) {
      throw InputError("'" + (c / "request.json").string() + "': no list 'overrides' (" + e.what() + ")");
    }
    const ResolvedStep step = resolve_step_scene(c / "scene.toml", overrides);
    experiments::BranchRun run;
    run.name = c.filename().string();
    run.scene = step.spec.scene;
    run.options = step.options;
    const json records = read_json_file(c / "records.json");
    try {
      for (const auto& r : records.at("records")) run.records.push_back(step_record_from_json(r));
    } catch (const json::exception& e) {
      throw InputError("'" + (c / "records.json").string() + "': not a step record file (" + e.what() + ")");
    }
    try {
      groups.push_back(experiments::origins_as_layers(run));
    } catch (const dem::InvalidParameter& e) {
      throw with_context("case '" + run.name + "': ", e);
    }
    list.push_back(json{{"case", run.name},
                        {"overrides", overrides},
                        {"origins", run.records.size()},
                        {"run_git_revision", records.value("git_revision", request.value("git_revision", ""))}});
  }
  return groups;
}

std::string fit_origins_dir(const fs::path& dir, const fs::path& out) {
  if (out.empty())
    throw InputError(
        "--origins-as-layers needs --out DIR: the directory for analysis.json, cases.csv, scaling.csv and "
        "params.json");
  json list;
  const std::vector<experiments::LayerGroup> groups = read_origins_layers(dir, list);
  make_output_dir(out, "--out");
  const json provenance{
      {"sweep", dir.string()},
      {"cases", list},
      {"replicates",
       "pseudo-layers: the time origins of one layer per case (0.5 d of slip apart on one run at V1; H decorrelates over "
       "about 1 d), not independent layers. Every error over them, and the window check built on those errors, "
       "understates the scatter between independent layers (by 2-3 times on these records)."}};
  experiments::CaseAnalysisOptions options;
  options.stationarity.window_slip = 0.0;  // each pseudo-layer's gate is the correlated test over the waits before it
  return write_layer_fit(groups, options,
                         {"gouge fit " + dir.string() + " --origins-as-layers", "origins_as_layers", provenance,
                          "mu (the top wall: these records have no bottom-wall traction), fitted past max(0.05 d, 2 D_v)"},
                         out, out / "params.json");
}

}  // namespace gouge::io
