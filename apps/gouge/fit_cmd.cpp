// SPDX-License-Identifier: MIT
// `gouge fit DIR`: the scaling laws of Hatano (2009) from a sweep table — D_c ∝ V2^a, tau ∝ P^b,
// tau ∝ H^h, tau = c (H/d) sqrt(m/(P d)) — and the steady law mu_ss(I), written to params.json.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <gouge/analysis/fits.hpp>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include "errors.hpp"
#include "fit_campaign.hpp"
#include "gouge_version.hpp"
#include "output.hpp"

namespace gouge::cli {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

struct FitCliOptions {
  std::string dir;
  std::string out;
  std::string tau = "mu_slow";
  std::string errors = "auto";
  std::vector<std::string> steady;  // `gouge dem run` directories: steady shear at one V each
};

// A steady shear run (`gouge dem run`): mu_ss at I = V/H sqrt(m/(P d)) from summary.json; its error is the
// batch-means standard error (10 batches) of mu over the steady part of series.csv (strain >=
// transient_strain), because successive samples are correlated.
struct SteadyPoint {
  double I = 0.0, mu = 0.0, mu_err = 0.0;
  json provenance;
};
SteadyPoint read_steady(const fs::path& dir) {
  std::ifstream is(dir / "summary.json");
  if (!is) throw InputError("--steady '" + dir.string() + "': no summary.json in it (a finished `gouge dem run` directory)");
  const json j = json::parse(is);
  if (!j.value("complete", false)) throw InputError("--steady '" + dir.string() + "': the run is not complete");
  SteadyPoint p;
  p.I = j.at("inertial_number").get<double>();
  p.mu = j.at("mu_mean").get<double>();
  const double transient = j.value("transient_strain", 0.0);
  std::ifstream cs(dir / "series.csv");
  std::string line;
  std::getline(cs, line);
  std::vector<std::string> header;
  std::stringstream hs(line);
  for (std::string c; std::getline(hs, c, ',');) header.push_back(c);
  const auto col = [&](const char* name) {
    const auto it = std::find(header.begin(), header.end(), name);
    if (it == header.end()) throw InputError("--steady '" + dir.string() + "': series.csv has no '" + name + "' column");
    return static_cast<std::size_t>(it - header.begin());
  };
  const std::size_t i_mu = col("mu"), i_strain = col("strain");
  std::vector<double> mu;
  while (std::getline(cs, line)) {
    std::vector<double> v;
    std::stringstream ls(line);
    for (std::string c; std::getline(ls, c, ',');) v.push_back(std::stod(c));
    if (v.size() > std::max(i_mu, i_strain) && v[i_strain] >= transient) mu.push_back(v[i_mu]);
  }
  try {
    p.mu_err = analysis::batch_mean(mu, 10).std_error;
  } catch (const analysis::FitError& e) {
    throw InputError("--steady '" + dir.string() + "': " + e.what());
  }
  p.provenance = {{"dir", dir.string()}, {"I", p.I}, {"mu", p.mu}, {"mu_err", p.mu_err}};
  for (const char* k : {"scene_file", "overrides", "seed", "git_revision", "gouge_version", "slip"})
    if (j.contains(k)) p.provenance[k] = j[k];
  return p;
}

// Where tau and D_c come from: the columns of sweep.csv for each relaxation that is fitted.
struct TauSource {
  std::string name, dc, tau, meaning;
};
const std::vector<TauSource> tau_sources{
    {"mu_peak", "Dc_mu_peak", "tau_peak", "mu relaxing from its peak after the switch (single exponential, paper eq. 1, the elastic rise before the peak excluded)"},
    {"mu_slow", "Dc_mu_slow", "tau_slow", "the slower of two relaxations fitted to mu from its peak on"},
    {"H", "Dc_H", "tau_H", "the relaxation of the layer thickness H (single exponential, paper eq. 2)"},
    {"mu", "Dc_mu", "tau", "a single exponential fitted to mu (paper eq. 1), fast drop included"}};

struct Row {
  std::string id;
  std::map<std::string, double> v;
  double at(const std::string& k) const {
    const auto it = v.find(k);
    return it == v.end() ? NAN : it->second;
  }
};

std::vector<Row> read_table(const fs::path& file) {
  std::ifstream is(file);
  if (!is) throw InputError("'" + file.string() + "' does not exist: run `gouge dem sweep` (or --collect) first");
  std::string line;
  std::getline(is, line);
  std::vector<std::string> header;
  std::stringstream hs(line);
  for (std::string c; std::getline(hs, c, ',');) header.push_back(c);
  if (header.empty() || header[0] != "case") throw InputError("'" + file.string() + "' is not a gouge sweep table (no 'case' column)");
  std::vector<Row> rows;
  while (std::getline(is, line)) {
    if (line.empty()) continue;
    std::stringstream ls(line);
    Row r;
    std::string cell;
    for (std::size_t k = 0; std::getline(ls, cell, ','); ++k) {
      if (k == 0)
        r.id = cell;
      else if (k < header.size() && !cell.empty())
        r.v[header[k]] = std::stod(cell);
    }
    rows.push_back(r);
  }
  return rows;
}

// Inverse-variance weighted mean of group estimates.
std::pair<double, double> combine(const std::vector<std::pair<double, double>>& est) {
  double w = 0.0, s = 0.0;
  for (const auto& [v, e] : est) {
    const double wi = e > 0 ? 1.0 / (e * e) : 0.0;
    w += wi;
    s += wi * v;
  }
  if (w == 0.0) {
    double mean = 0.0;
    for (const auto& [v, e] : est) mean += v / static_cast<double>(est.size());
    return {mean, NAN};
  }
  return {s / w, std::sqrt(1.0 / w)};
}

// The PDG scale factor of a weighted mean or fit: sqrt(chi2/dof) when that exceeds 1 (the estimates scatter
// more than their errors explain), else 1; NaN when there are no degrees of freedom.
double scale_factor(double chi2, double dof) { return dof > 0 ? std::sqrt(std::max(1.0, chi2 / dof)) : NAN; }

// chi2 of the group estimates about their weighted mean.
double scatter_chi2(const std::vector<std::pair<double, double>>& est, double mean) {
  double chi2 = 0.0;
  for (const auto& [v, e] : est)
    if (e > 0) chi2 += (v - mean) * (v - mean) / (e * e);
  return chi2;
}

// Every standard error usable as a weight (finite, > 0): otherwise the fit is unweighted.
bool usable_errors(const std::vector<double>& s) {
  return std::all_of(s.begin(), s.end(), [](double e) { return std::isfinite(e) && e > 0; });
}

json number_or_null(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

// Exponent of y ∝ x^e within each group (rows sharing the group key), combined over groups.
json exponent(const std::vector<Row>& rows, const std::string& group_by_a, const std::string& group_by_b, const std::string& x_col,
              const std::string& y_col, const std::string& err_col, double& value, double& error, double& scale) {
  std::map<std::pair<double, double>, std::vector<const Row*>> groups;
  for (const auto& r : rows)
    if (std::isfinite(r.at(y_col)) && r.at(y_col) > 0) groups[{r.at(group_by_a), r.at(group_by_b)}].push_back(&r);
  json detail = json::array();
  std::vector<std::pair<double, double>> est;
  for (const auto& [key, members] : groups) {
    std::vector<double> x, y, s;
    std::set<double> distinct;
    for (const Row* r : members) {
      x.push_back(r->at(x_col));
      y.push_back(r->at(y_col));
      s.push_back(r->at(err_col));
      distinct.insert(r->at(x_col));
    }
    if (distinct.size() < 2) continue;
    const bool weighted = usable_errors(s);
    try {
      const auto f = analysis::fit_power_law(x, y, weighted ? std::span<const double>(s) : std::span<const double>{});
      // With only two points an unweighted fit has no residual: its error is undefined.
      const double err = (x.size() > 2 || weighted) ? f.a_err : NAN;
      est.emplace_back(f.a, err);
      detail.push_back({{group_by_a, key.first}, {group_by_b, key.second}, {"exponent", f.a}, {"exponent_err", number_or_null(err)},
                        {"prefactor", f.A}, {"points", x.size()}, {"chi2", f.quality.chi2}, {"dof", f.quality.dof}});
    } catch (const analysis::FitError& e) {
      detail.push_back({{group_by_a, key.first}, {group_by_b, key.second}, {"error", e.what()}});
    }
  }
  if (est.empty()) {
    value = error = scale = NAN;
  } else {
    std::tie(value, error) = combine(est);
    scale = scale_factor(scatter_chi2(est, value), static_cast<double>(est.size()) - 1.0);
  }
  return detail;
}

void run_fit(const FitCliOptions& o) {
  if (is_campaign_dir(o.dir)) {
    run_fit_campaign(o.dir, o.out);
    return;
  }
  const fs::path dir = o.dir;
  std::vector<Row> rows = read_table(dir / "sweep.csv");
  if (rows.empty()) throw InputError("'" + (dir / "sweep.csv").string() + "' has no finished cases");
  json params;
  // Which errors weight the fits: the relaxation fits' own (per-sample weights, samples independent) or the
  // jackknife over each case's realizations (fit.json "jackknife", sweep.csv jk_* columns), which also sees
  // noise correlated along a record. auto: the jackknife when every case has it.
  if (o.errors != "auto" && o.errors != "fit" && o.errors != "jackknife")
    throw InputError("--errors '" + o.errors + "' is not allowed (allowed: auto, fit, jackknife)");
  const bool all_jk = std::all_of(rows.begin(), rows.end(), [](const Row& r) { return std::isfinite(r.at("jk_Dc_H_err")); });
  if (o.errors == "jackknife" && !all_jk)
    throw InputError("--errors 'jackknife': some cases of '" + (dir / "sweep.csv").string() +
                     "' have no jackknife errors (jk_Dc_H_err; refit them with `gouge dem step --refit` and --collect again)");
  const bool jackknife = o.errors == "jackknife" || (o.errors == "auto" && all_jk);
  json missing = json::object();
  if (jackknife) {
    for (auto& r : rows) {
      for (const TauSource& src : tau_sources) {
        const double e = r.at("jk_" + src.dc + "_err");  // NaN where a subset's fit failed: the case drops out of that source
        if (!std::isfinite(e)) missing[src.name].push_back(r.id);
        r.v[src.dc + "_err"] = e;
        r.v[src.tau + "_err"] = e / r.at("V2");
      }
      r.v["H2_err"] = r.at("jk_H2_err");
    }
  }
  params["errors"] = jackknife ? "jackknife" : "fit";
  if (jackknife) params["errors_missing"] = missing;
  const auto src_it = std::find_if(tau_sources.begin(), tau_sources.end(), [&](const TauSource& t) { return t.name == o.tau; });
  if (src_it == tau_sources.end()) throw InputError("--tau '" + o.tau + "' is not a tau source (allowed: mu_peak, mu_slow, H, mu)");
  // For every tau source: a (D_c ∝ V2^a per (P, H) group), b (tau ∝ P^b per H group, tau averaged over
  // V2), h (tau ∝ H^h per P group, H = fitted steady thickness H2), c (tau = c (H/d) sqrt(m/(P d))).
  // The chosen source (--tau) gives the top-level a, b, h, c; every source is under "by_source".
  struct Key {
    double P, Ht;
    bool operator<(const Key& o) const { return std::tie(P, Ht) < std::tie(o.P, o.Ht); }
  };
  std::map<Key, std::vector<const Row*>> by_state;
  for (const auto& r : rows) by_state[{r.at("P"), r.at("H_target")}].push_back(&r);
  json by_source = json::object();
  for (const TauSource& src : tau_sources) {
    json p;
    std::vector<Row> state_rows;  // one per (P, H_target): tau averaged over V2 and seeds
    for (const auto& [k, members] : by_state) {
      std::vector<std::pair<double, double>> t, hh;
      for (const Row* r : members) {
        if (std::isfinite(r->at(src.tau)) && std::isfinite(r->at(src.tau + "_err"))) t.emplace_back(r->at(src.tau), r->at(src.tau + "_err"));
        hh.emplace_back(r->at("H2"), r->at("H2_err"));
      }
      if (t.empty()) continue;
      Row s;
      s.id = "P=" + std::to_string(k.P) + ",H_target=" + std::to_string(k.Ht);
      std::tie(s.v["tau"], s.v["tau_err"]) = combine(t);
      std::tie(s.v["H2"], s.v["H2_err"]) = combine(hh);
      s.v["P"] = k.P;
      s.v["H_target"] = k.Ht;
      s.v["one"] = 1.0;
      state_rows.push_back(s);
    }
    double a, a_err, b, b_err, h, h_err, a_scale, b_scale, h_scale;
    p["a_groups"] = exponent(rows, "P", "H_target", "V2", src.dc, src.dc + "_err", a, a_err, a_scale);
    p["b_groups"] = exponent(state_rows, "H_target", "one", "P", "tau", "tau_err", b, b_err, b_scale);
    p["h_groups"] = exponent(state_rows, "P", "one", "H2", "tau", "tau_err", h, h_err, h_scale);
    // The same errors times the scale factor of the scatter between groups (PDG): what the quoted error
    // becomes when the groups' disagreement is taken as unexplained noise.
    p["a_err_scaled"] = number_or_null(a_err * a_scale);
    p["b_err_scaled"] = number_or_null(b_err * b_scale);
    p["h_err_scaled"] = number_or_null(h_err * h_scale);
    p["a"] = number_or_null(a);
    p["a_err"] = number_or_null(a_err);
    p["b"] = number_or_null(b);
    p["b_err"] = number_or_null(b_err);
    p["h"] = number_or_null(h);
    p["h_err"] = number_or_null(h_err);
    // c in DEM units (d = m = 1), H = H2 of each case.
    std::vector<double> x, y, s;
    for (const auto& r : rows)
      if (std::isfinite(r.at(src.tau)) && std::isfinite(r.at(src.tau + "_err"))) {
        x.push_back(r.at("H2") * std::sqrt(1.0 / r.at("P")));
        y.push_back(r.at(src.tau));
        s.push_back(r.at(src.tau + "_err"));
      }
    try {
      const bool weighted = usable_errors(s);
      const auto f = analysis::fit_proportional(x, y, weighted ? std::span<const double>(s) : std::span<const double>{});
      p["c"] = f.A;
      p["c_err"] = number_or_null(f.A_err);
      p["c_err_scaled"] = number_or_null(f.A_err * scale_factor(f.quality.chi2, f.quality.dof));
      p["c_fit"] = {{"chi2", f.quality.chi2}, {"dof", f.quality.dof}, {"weighted", weighted}, {"points", x.size()}};
    } catch (const analysis::FitError& e) {
      p["c"] = p["c_err"] = p["c_err_scaled"] = nullptr;
      p["c_fit"] = {{"error", e.what()}};
    }
    p["meaning"] = src.meaning;
    by_source[src.name] = p;
  }
  const json& chosen = by_source[src_it->name];
  for (const char* k : {"a", "a_err", "b", "b_err", "h", "h_err", "c", "c_err", "a_err_scaled", "b_err_scaled", "h_err_scaled",
                        "c_err_scaled", "a_groups", "b_groups", "h_groups", "c_fit"})
    params[k] = chosen[k];
  params["tau_source"] = src_it->name;
  params["tau_source_meaning"] = src_it->meaning;
  params["by_source"] = by_source;
  // Kept for readers of earlier params.json: the same from the relaxation of H.
  params["a_H"] = by_source["H"]["a"];
  params["a_H_err"] = by_source["H"]["a_err"];
  params["c_H"] = by_source["H"]["c"];
  params["c_H_err"] = by_source["H"]["c_err"];
  params["a_meaning"] = "D_c ∝ V2^a within each (P, H) group, inverse-variance mean over groups (paper: a = 1)";
  params["b_meaning"] = "tau ∝ P^b within each H group, tau averaged over V2 (paper: b = -1/2)";
  params["h_meaning"] = "tau ∝ H^h within each P group, H = fitted steady thickness H2 (paper: h = 1)";
  params["c_meaning"] = "tau = c (H/d) sqrt(m/(P d)), weighted proportional fit over cases (paper: c = 1.0 +- 0.1)";
  params["err_scaled_meaning"] =
      "X_err times the PDG scale factor sqrt(chi2/dof) where that exceeds 1 (for a, b, h the chi2 of the group "
      "exponents about their weighted mean, for c that of the proportional fit): the error when the scatter the "
      "errors do not explain is taken as noise";

  // mu_ss(I) from the steady segments: after the step (I2, mu2) and before it (I1, mu_before), and
  // from steady shear runs (--steady).
  json steady_runs = json::array();
  {
    std::vector<double> I, mu, s;
    std::vector<std::string> source;
    for (const auto& d : o.steady) {
      const SteadyPoint p = read_steady(d);
      source.push_back("steady run " + d);
      I.push_back(p.I);
      mu.push_back(p.mu);
      s.push_back(p.mu_err);
      steady_runs.push_back(p.provenance);
    }
    for (const auto& r : rows) {
      if (std::isfinite(r.at("I2")) && r.at("I2") > 0) {
        source.push_back(r.id + " after the step");
        I.push_back(r.at("I2"));
        mu.push_back(r.at("mu2"));
        s.push_back(r.at("mu2_err"));
      }
      if (std::isfinite(r.at("I1")) && r.at("I1") > 0) {
        source.push_back(r.id + " before the step");
        I.push_back(r.at("I1"));
        mu.push_back(r.at("mu_before"));
        s.push_back(r.at("mu_before_err"));
      }
    }
    const bool weighted = usable_errors(s);
    const std::span<const double> w = weighted ? std::span<const double>(s) : std::span<const double>{};
    json points = json::array();
    for (std::size_t k = 0; k < I.size(); ++k) points.push_back({{"I", I[k]}, {"mu", mu[k]}, {"mu_err", s[k]}, {"source", source[k]}});
    params["mu_ss_points"] = points;
    try {
      const auto f = analysis::fit_offset_power(I, mu, w);
      params["mu0"] = f.mu0;
      params["mu0_err"] = f.mu0_err;
      params["s"] = f.s;
      params["s_err"] = f.s_err;
      params["phi"] = f.phi;
      params["phi_err"] = f.phi_err;
      // Well determined: every parameter known to better than 100 %. With few distinct I the three
      // parameters trade off (phi -> 0 with s -> infinity is a logarithm), and the flag says so.
      const bool well = std::abs(f.mu0_err) < std::abs(f.mu0) && std::abs(f.s_err) < std::abs(f.s) && std::abs(f.phi_err) < std::abs(f.phi);
      params["power_fit"] = {{"chi2", f.quality.chi2}, {"dof", f.quality.dof}, {"rms_residual", std::sqrt(f.quality.chi2 / std::max(1, f.quality.dof))},
                             {"weighted", weighted}, {"well_determined", well}};
    } catch (const analysis::FitError& e) {
      for (const char* k : {"mu0", "mu0_err", "s", "s_err", "phi", "phi_err"}) params[k] = nullptr;
      params["power_fit"] = {{"error", e.what()}};
    }
    try {
      const auto f = analysis::fit_midi(I, mu, w);
      params["midi"] = {{"mu_1", f.mu_1}, {"mu_1_err", f.mu_1_err}, {"mu_2", f.mu_2}, {"mu_2_err", f.mu_2_err},
                        {"I0", f.I0},     {"I0_err", f.I0_err},     {"chi2", f.quality.chi2}, {"dof", f.quality.dof},
                        {"weighted", weighted}};
    } catch (const analysis::FitError& e) {
      params["midi"] = {{"error", e.what()}};
    }
  }
  // Provenance of every run behind the numbers.
  json runs = json::array();
  for (const auto& r : rows) {
    json run{{"case", r.id}};
    std::ifstream is(dir / "cases" / r.id / "fit.json");
    if (is) {
      const json j = json::parse(is);
      for (const char* k : {"scene_file", "overrides", "seed", "git_revision", "gouge_version", "realizations", "wall_seconds"})
        if (j.contains(k)) run[k] = j[k];
    }
    runs.push_back(run);
  }
  const std::time_t now = std::time(nullptr);
  char date[32];
  std::strftime(date, sizeof date, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  params["provenance"] = {{"sweep_table", (dir / "sweep.csv").string()}, {"runs", runs}, {"steady_runs", steady_runs}, {"date", date},
                          {"git_revision", gouge::git_revision}, {"gouge_version", gouge::version},
                          {"units", "DEM units d = k = m = 1 (c uses d = m = 1)"}};
  const fs::path out = o.out.empty() ? dir / "params.json" : fs::path(o.out);
  atomic_write(out, params.dump(2) + "\n");
  auto show = [&](const char* k) { return params[k].is_null() ? std::string("n/a") : std::to_string(params[k].get<double>()); };
  std::cout << "c = " << show("c") << " +- " << show("c_err") << " (c_H = " << show("c_H") << " +- " << show("c_H_err")
            << "), a = " << show("a") << " +- " << show("a_err") << ", b = " << show("b")
            << " +- " << show("b_err") << ", h = " << show("h") << " +- " << show("h_err") << ", mu0 = " << show("mu0") << ", s = " << show("s")
            << ", phi = " << show("phi") << " -> " << out.string() << "\n";
}

}  // namespace

void add_fit_command(CLI::App& app) {
  auto opts = std::make_shared<FitCliOptions>();
  CLI::App* cmd = app.add_subcommand("fit", "Fit the scaling laws and mu_ss(I) from a sweep directory into params.json");
  cmd->add_option("dir", opts->dir, "Sweep output directory (holding sweep.csv and cases/)")->required();
  cmd->add_option("--out", opts->out, "Parameter file to write (default DIR/params.json)");
  cmd->add_option("--steady", opts->steady, "A `gouge dem run` directory (steady shear at one V) adding a mu_ss(I) point; repeatable");
  cmd->add_option("--tau", opts->tau, "Relaxation behind a, b, h, c: mu_slow (default), mu_peak, H or mu");
  cmd->add_option("--errors", opts->errors,
                  "Errors weighting the fits: jackknife (over each case's realizations), fit (the relaxation fits' own) or "
                  "auto (default: jackknife when every case has it)");
  cmd->footer(
      "params.json keys: c, c_err (tau = c (H/d) sqrt(m/(P d))), a, a_err (D_c ∝ V2^a), b, b_err (tau ∝ P^b),\n"
      "from the relaxation named by --tau (tau_source); by_source holds a, b, h, c from each of mu_peak, mu_slow, H, mu;\n"
      "c_H, c_H_err, a_H, a_H_err (the same from the relaxation of H), a_err_scaled .. c_err_scaled (the errors\n"
      "times the PDG scale factor sqrt(chi2/dof) > 1), errors (jackknife or fit: what weighted the fits),\n"
      "h, h_err (tau ∝ H^h), mu0, mu0_err, s, s_err, phi, phi_err (mu_ss = mu0 + s I^phi), midi (the GDR MiDi\n"
      "form for comparison), the per-group fits, the mu_ss(I) points, and provenance (every case's scene,\n"
      "overrides, seed and git revision; the date). An exponent needs two distinct values of its variable\n"
      "in some group; otherwise it is null.");
  cmd->callback([opts] { run_fit(*opts); });
}

}  // namespace gouge::cli
