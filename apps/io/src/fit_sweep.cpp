// SPDX-License-Identifier: MIT
// The sweep table's fit into params.json (fit_sweep.hpp).
#include "gouge/io/fit_sweep.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <ctime>

#include "gouge/analysis/steady_law.hpp"
#include "gouge/analysis/sweep.hpp"
#include "gouge/io/errors.hpp"
#include "gouge/io/output.hpp"
#include "gouge_version.hpp"

namespace gouge::io {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// What every source needs besides its own columns.
const std::vector<std::string> state_columns{"V2", "P", "H_target", "H2", "H2_err"};

// The columns of names the table lacks.
std::vector<std::string> missing_columns(const SweepTable& t, const std::vector<std::string>& names) {
  std::vector<std::string> missing;
  for (const std::string& n : names)
    if (!t.columns.count(n)) missing.push_back(n);
  return missing;
}

std::string joined(const std::vector<std::string>& v, const std::string& sep) {
  std::string s;
  for (const std::string& x : v) s += (s.empty() ? "" : sep) + x;
  return s;
}

json number_or_null(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

json group_json(const analysis::ExponentFit& e, const char* key1, const char* key2) {
  json detail = json::array();
  for (const analysis::GroupExponent& g : e.groups) {
    if (g.fit)
      detail.push_back({{key1, g.key1},
                        {key2, g.key2},
                        {"exponent", g.fit->a},
                        {"exponent_err", number_or_null(g.exponent_err)},
                        {"prefactor", g.fit->A},
                        {"points", g.points},
                        {"chi2", g.fit->quality.chi2},
                        {"dof", g.fit->quality.dof}});
    else
      detail.push_back({{key1, g.key1}, {key2, g.key2}, {"error", g.error}});
  }
  return detail;
}

// One source's a, b, h (with their per-group fits and scaled errors) and c.
json scaling_json(const analysis::SweepScaling& f) {
  json p;
  const auto exponent = [&](const char* name, const analysis::ExponentFit& e, const char* key1, const char* key2) {
    const std::string n = name;
    p[n + "_groups"] = group_json(e, key1, key2);
    p[n] = number_or_null(e.value ? e.value->value : NAN);
    p[n + "_err"] = number_or_null(e.value ? e.value->err : NAN);
    // The same error times the scale factor of the scatter between groups (PDG): what the quoted error
    // becomes when the groups' disagreement is taken as unexplained noise.
    p[n + "_err_scaled"] = number_or_null(e.value ? e.value->err * e.scale : NAN);
  };
  exponent("a", f.a, "P", "H_target");
  exponent("b", f.b, "H_target", "one");
  exponent("h", f.h, "P", "one");
  if (f.c.fit) {
    p["c"] = f.c.fit->A;
    p["c_err"] = number_or_null(f.c.fit->A_err);
    p["c_err_scaled"] = number_or_null(f.c.fit->A_err * f.c.scale);
    p["c_fit"] = {
        {"chi2", f.c.fit->quality.chi2}, {"dof", f.c.fit->quality.dof}, {"weighted", f.c.weighted}, {"points", f.c.points}};
  } else {
    p["c"] = p["c_err"] = p["c_err_scaled"] = nullptr;
    p["c_fit"] = {{"error", f.c.error}};
  }
  return p;
}

// The steady law's parameters into params, its flag into flags; returns the GDR MiDi form's record.
json steady_law_json(const analysis::SteadyLawFit& f, json& params, std::vector<analysis::FitFlag>& flags) {
  if (f.power) {
    const analysis::OffsetPowerFit& p = *f.power;
    params["mu0"] = p.mu0;
    params["mu0_err"] = p.mu0_err;
    params["s"] = p.s;
    params["s_err"] = p.s_err;
    params["phi"] = p.phi;
    params["phi_err"] = p.phi_err;
    params["power_fit"] = {{"chi2", p.quality.chi2},
                           {"dof", p.quality.dof},
                           {"rms_residual", std::sqrt(p.quality.chi2 / std::max(1, p.quality.dof))},
                           {"weighted", f.weighted},
                           {"well_determined", f.well_determined}};
  } else {
    for (const char* k : {"mu0", "mu0_err", "s", "s_err", "phi", "phi_err"}) params[k] = nullptr;
    params["power_fit"] = {{"error", f.power_error}};
  }
  if (const auto flag = analysis::steady_law_flag(f)) flags.push_back(*flag);
  if (f.midi)
    return {{"mu_1", f.midi->mu_1},
            {"mu_1_err", f.midi->mu_1_err},
            {"mu_2", f.midi->mu_2},
            {"mu_2_err", f.midi->mu_2_err},
            {"I0", f.midi->I0},
            {"I0_err", f.midi->I0_err},
            {"chi2", f.midi->quality.chi2},
            {"dof", f.midi->quality.dof},
            {"weighted", f.weighted}};
  return {{"error", f.midi_error}};
}

json flags_json(const std::vector<analysis::FitFlag>& flags) {
  json out = json::array();
  for (const auto& f : flags) out.push_back({{"fit", f.fit}, {"problem", f.problem}, {"detail", f.detail}});
  return out;
}

}  // namespace

const std::vector<TauSource>& tau_sources() {
  static const std::vector<TauSource> sources{
      {"mu_peak", "Dc_mu_peak", "tau_peak",
       "mu relaxing from its peak after the switch (single exponential, paper eq. 1, the elastic rise before the peak "
       "excluded)"},
      {"mu_slow", "Dc_mu_slow", "tau_slow", "the slower of two relaxations fitted to mu from its peak on"},
      {"H", "Dc_H", "tau_H", "the relaxation of the layer thickness H (single exponential, paper eq. 2)"},
      {"mu", "Dc_mu", "tau", "a single exponential fitted to mu (paper eq. 1), fast drop included"}};
  return sources;
}

void require_source_columns(const SweepTable& t, const TauSource& src, const fs::path& file) {
  if (const auto m = missing_columns(t, state_columns); !m.empty())
    throw InputError("'" + file.string() + "' has no column '" + m.front() + "' (every fit needs " +
                     joined(state_columns, ", ") + ")");
  const auto m = missing_columns(t, src.columns());
  if (m.empty()) return;
  std::vector<std::string> usable;
  for (const TauSource& s : tau_sources())
    if (missing_columns(t, s.columns()).empty()) usable.push_back(s.name);
  throw InputError("--tau " + src.name + " needs the column '" + m.front() + "' (" + src.meaning + "), which '" +
                   file.string() + "' lacks: " +
                   (usable.empty() ? "no --tau source works with this table"
                                   : "--tau " + joined(usable, " or --tau ") + " works with this table"));
}

SweepFit fit_sweep_dir(const SweepFitRequest& o) {
  // Which errors weight the fits: the relaxation fits' own (per-sample weights, samples independent) or the
  // jackknife over each case's realizations (fit.json "jackknife", sweep.csv jk_* columns), which also sees
  // noise correlated along a record. auto: the jackknife when every case has it.
  if (o.errors != "auto" && o.errors != "fit" && o.errors != "jackknife")
    throw InputError("--errors '" + o.errors + "' is not allowed (allowed: auto, fit, jackknife)");
  const auto& sources = tau_sources();
  const auto src_it = std::find_if(sources.begin(), sources.end(), [&](const TauSource& t) { return t.name == o.tau; });
  if (src_it == sources.end())
    throw InputError("--tau '" + o.tau + "' is not a tau source (allowed: mu_peak, mu_slow, H, mu)");
  const fs::path& dir = o.dir;
  const fs::path table_file = dir / "sweep.csv";
  const SweepTable table = read_sweep_table(table_file);
  const std::vector<SweepRow>& rows = table.rows;
  if (rows.empty()) throw InputError("'" + table_file.string() + "' has no finished cases");
  require_source_columns(table, *src_it, table_file);
  SweepFit out;
  json& params = out.params;
  const bool all_jk = std::all_of(rows.begin(), rows.end(),
                                  [](const SweepRow& r) { return std::isfinite(r.at("jk_Dc_H_err")); });
  if (o.errors == "jackknife" && !all_jk)
    throw InputError(
        "--errors 'jackknife': some cases of '" + table_file.string() +
        "' have no jackknife errors (jk_Dc_H_err; refit them with `gouge dem step --refit` and --collect again)");
  const bool jackknife = o.errors == "jackknife" || (o.errors == "auto" && all_jk);
  json missing = json::object();
  // One source's relaxation of a row, with the jackknife's D_c error where it weights the fits (NaN where a
  // subset's fit failed: the case drops out of that source).
  const auto relaxation = [&](const SweepRow& r, const TauSource& src) {
    const analysis::Relaxation own{r.at(src.dc), r.at(src.dc + "_err"), r.at(src.tau), r.at(src.tau + "_err")};
    return jackknife ? analysis::with_slip_error(own, r.at("V2"), r.at("jk_" + src.dc + "_err")) : own;
  };
  if (jackknife)
    for (const auto& r : rows)
      for (const TauSource& src : sources)
        if (!std::isfinite(r.at("jk_" + src.dc + "_err"))) missing[src.name].push_back(r.id);
  params["errors"] = jackknife ? "jackknife" : "fit";
  if (jackknife) params["errors_missing"] = missing;
  // For every tau source: a (D_c ∝ V2^a per (P, H) group), b (tau ∝ P^b per H group, tau averaged over
  // V2), h (tau ∝ H^h per P group, H = fitted steady thickness H2), c (tau = c (H/d) sqrt(m/(P d))).
  // The chosen source (--tau) gives the top-level a, b, h, c; every source is under "by_source".
  json by_source = json::object();
  for (const TauSource& src : sources) {
    std::vector<analysis::SweepCase> cases;
    for (const auto& r : rows)
      cases.push_back({r.at("V2"), r.at("P"), r.at("H_target"), r.at("H2"), jackknife ? r.at("jk_H2_err") : r.at("H2_err"),
                       relaxation(r, src)});
    const analysis::SweepScaling f = analysis::fit_sweep_scaling(cases);
    if (src.name == src_it->name)
      for (auto& flag : analysis::scaling_flags(f, src.name)) out.flags.push_back(std::move(flag));
    json p = scaling_json(f);
    p["meaning"] = src.meaning;
    by_source[src.name] = p;
  }
  const json& chosen = by_source[src_it->name];
  for (const char* k : {"a", "a_err", "b", "b_err", "h", "h_err", "c", "c_err", "a_err_scaled", "b_err_scaled",
                        "h_err_scaled", "c_err_scaled", "a_groups", "b_groups", "h_groups", "c_fit"})
    params[k] = chosen[k];
  params["tau_source"] = src_it->name;
  params["tau_source_meaning"] = src_it->meaning;
  params["by_source"] = by_source;
  // Kept for readers of earlier params.json: the same from the relaxation of H.
  params["a_H"] = by_source["H"]["a"];
  params["a_H_err"] = by_source["H"]["a_err"];
  params["a_H_groups"] = by_source["H"]["a_groups"];
  params["c_H"] = by_source["H"]["c"];
  params["c_H_err"] = by_source["H"]["c_err"];
  params["c_H_fit"] = by_source["H"]["c_fit"];
  params["a_meaning"] = "D_c ∝ V2^a within each (P, H) group, inverse-variance mean over groups (paper: a = 1)";
  params["b_meaning"] = "tau ∝ P^b within each H group, tau averaged over V2 (paper: b = -1/2)";
  params["h_meaning"] = "tau ∝ H^h within each P group, H = fitted steady thickness H2 (paper: h = 1)";
  params["c_meaning"] = "tau = c (H/d) sqrt(m/(P d)), weighted proportional fit over cases (paper: c = 1.0 +- 0.1)";
  params["err_scaled_meaning"] =
      "X_err times the PDG scale factor sqrt(chi2/dof) where that exceeds 1 (for a, b, h the chi2 of the group "
      "exponents about their weighted mean, for c that of the proportional fit): the error when the scatter the "
      "errors do not explain is taken as noise";

  // mu_ss(I) from steady shear runs (--steady) and the steady segments of the steps: after the step (I2,
  // mu2) and before it (I1, mu_before).
  json steady_runs = json::array();
  std::vector<analysis::SteadyPoint> points;
  std::vector<std::string> source;
  for (const auto& d : o.steady) {
    const SteadyRun run = read_steady_run(d);
    source.push_back("steady run " + d);
    points.push_back(run.point);
    steady_runs.push_back(run.provenance);
  }
  std::vector<analysis::StepSteadyStates> steps;
  for (const auto& r : rows)
    steps.push_back({r.at("I1"), r.at("mu_before"), r.at("mu_before_err"), r.at("I2"), r.at("mu2"), r.at("mu2_err")});
  for (const analysis::StepSteadyPoint& p : analysis::step_steady_points(steps)) {
    source.push_back(rows[p.step].id + (p.segment == analysis::StepSegment::after ? " after the step" : " before the step"));
    points.push_back(p.point);
  }
  json mu_ss_points = json::array();
  for (std::size_t k = 0; k < points.size(); ++k)
    mu_ss_points.push_back({{"I", points[k].I}, {"mu", points[k].mu}, {"mu_err", points[k].mu_err}, {"source", source[k]}});
  params["mu_ss_points"] = mu_ss_points;
  params["midi"] = steady_law_json(analysis::fit_steady_law(points), params, out.flags);

  // Provenance of every run behind the numbers.
  json runs = json::array();
  for (const auto& r : rows) {
    json run{{"case", r.id}};
    const fs::path fit_json = dir / "cases" / r.id / "fit.json";
    if (fs::exists(fit_json)) {
      const json j = read_json_for(fit_json, "case '" + r.id + "'");
      for (const char* k :
           {"scene_file", "overrides", "seed", "git_revision", "gouge_version", "realizations", "wall_seconds"})
        if (j.contains(k)) run[k] = j[k];
    }
    runs.push_back(run);
  }
  const std::time_t now = std::time(nullptr);
  char date[32];
  std::strftime(date, sizeof date, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  params["provenance"] = {{"sweep_table", table_file.string()},
                          {"runs", runs},
                          {"steady_runs", steady_runs},
                          {"date", date},
                          {"git_revision", gouge::git_revision},
                          {"gouge_version", gouge::version},
                          {"units", "DEM units d = k = m = 1 (c uses d = m = 1)"}};
  params["flags"] = flags_json(out.flags);
  return out;
}

std::string sweep_fit_summary(const json& params, const fs::path& out) {
  const auto show = [&](const char* k) {
    return params[k].is_null() ? std::string("n/a") : std::to_string(params[k].get<double>());
  };
  return "c = " + show("c") + " +- " + show("c_err") + " (c_H = " + show("c_H") + " +- " + show("c_H_err") +
         "), a = " + show("a") + " +- " + show("a_err") + ", b = " + show("b") + " +- " + show("b_err") +
         ", h = " + show("h") + " +- " + show("h_err") + ", mu0 = " + show("mu0") + ", s = " + show("s") +
         ", phi = " + show("phi") + " (tau from " + params["tau_source"].get<std::string>() + ") -> " + out.string();
}

void write_params(const fs::path& out, const json& params) {
  errno = 0;
  try {
    atomic_write(out, params.dump(2) + "\n");
  } catch (const std::exception& e) {
    std::string why = e.what();
    if (errno != 0 && why.find(std::strerror(errno)) == std::string::npos) why += std::string(": ") + std::strerror(errno);
    throw OutputError("cannot write '" + out.string() + "': " + why, out.string(), why);
  }
}

}  // namespace gouge::io
