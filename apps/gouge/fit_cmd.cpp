// SPDX-License-Identifier: MIT
// `gouge fit DIR`: the scaling laws of Hatano (2009) from a sweep table — D_c ∝ V2^a, tau ∝ P^b,
// tau ∝ H^h, tau = c (H/d) sqrt(m/(P d)) — and the steady law mu_ss(I), written to params.json. The fits are
// gouge::analysis (sweep.hpp, steady_law.hpp); here: the table and run files, the choice of columns, the
// flags, params.json and the exit status.
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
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
#include <gouge/analysis/steady_law.hpp>
#include <gouge/analysis/sweep.hpp>
#include <nlohmann/json.hpp>

#include "commands.hpp"
#include <gouge/io/dem_scene.hpp>
#include "errors.hpp"
#include "fit_campaign.hpp"
#include <gouge/io/campaign.hpp>
#include <gouge/io/fit_inputs.hpp>
#include "gouge_version.hpp"
#include <gouge/io/output.hpp>

namespace gouge::cli {

namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// params.json was written, but a fit in it is flagged (params.json "flags"): degenerate or unresolved.
constexpr int exit_fit_flagged = 4;

struct FitCliOptions {
  std::string dir;
  std::string out;
  std::string tau = "mu_slow";
  std::string errors = "auto";
  std::vector<std::string> steady;  // `gouge dem run` directories: steady shear at one V each
  std::string tables;               // campaign fits: where analysis.json, cases.csv, scaling.csv go (default DIR)
  bool origins_as_layers = false;   // a branched sweep through the campaign analysis (--out is a directory)
};

// Where tau and D_c come from: the columns of sweep.csv for each relaxation that is fitted.
struct TauSource {
  std::string name, dc, tau, meaning;
  [[nodiscard]] std::vector<std::string> columns() const { return {dc, dc + "_err", tau, tau + "_err"}; }
};
const std::vector<TauSource> tau_sources{
    {"mu_peak", "Dc_mu_peak", "tau_peak", "mu relaxing from its peak after the switch (single exponential, paper eq. 1, the elastic rise before the peak excluded)"},
    {"mu_slow", "Dc_mu_slow", "tau_slow", "the slower of two relaxations fitted to mu from its peak on"},
    {"H", "Dc_H", "tau_H", "the relaxation of the layer thickness H (single exponential, paper eq. 2)"},
    {"mu", "Dc_mu", "tau", "a single exponential fitted to mu (paper eq. 1), fast drop included"}};
// What every source needs besides its own columns.
const std::vector<std::string> state_columns{"V2", "P", "H_target", "H2", "H2_err"};

// The columns of names the table lacks.
std::vector<std::string> missing_columns(const io::SweepTable& t, const std::vector<std::string>& names) {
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

// Refuses a table that lacks a column the chosen source (or every fit) needs, naming the sources it serves.
void require_source_columns(const io::SweepTable& t, const TauSource& src, const fs::path& file) {
  if (const auto m = missing_columns(t, state_columns); !m.empty())
    throw InputError("'" + file.string() + "' has no column '" + m.front() + "' (every fit needs " + joined(state_columns, ", ") + ")");
  const auto m = missing_columns(t, src.columns());
  if (m.empty()) return;
  std::vector<std::string> usable;
  for (const TauSource& s : tau_sources)
    if (missing_columns(t, s.columns()).empty()) usable.push_back(s.name);
  throw InputError("--tau " + src.name + " needs the column '" + m.front() + "' (" + src.meaning + "), which '" + file.string() +
                   "' lacks: " + (usable.empty() ? "no --tau source works with this table"
                                                 : "--tau " + joined(usable, " or --tau ") + " works with this table"));
}

json number_or_null(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

json group_json(const analysis::ExponentFit& e, const char* key1, const char* key2) {
  json detail = json::array();
  for (const analysis::GroupExponent& g : e.groups) {
    if (g.fit)
      detail.push_back({{key1, g.key1}, {key2, g.key2}, {"exponent", g.fit->a}, {"exponent_err", number_or_null(g.exponent_err)},
                        {"prefactor", g.fit->A}, {"points", g.points}, {"chi2", g.fit->quality.chi2}, {"dof", g.fit->quality.dof}});
    else
      detail.push_back({{key1, g.key1}, {key2, g.key2}, {"error", g.error}});
  }
  return detail;
}

// One source's a, b, h (with their per-group fits and scaled errors) and c into p.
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
    p["c_fit"] = {{"chi2", f.c.fit->quality.chi2}, {"dof", f.c.fit->quality.dof}, {"weighted", f.c.weighted}, {"points", f.c.points}};
  } else {
    p["c"] = p["c_err"] = p["c_err_scaled"] = nullptr;
    p["c_fit"] = {{"error", f.c.error}};
  }
  return p;
}

// The flags of the chosen source's fits: an exponent whose group fits failed, c unresolved.
void flag_scaling(const analysis::SweepScaling& f, const std::string& source, json& flags) {
  for (const auto& [name, e] : {std::pair<const char*, const analysis::ExponentFit*>{"a", &f.a}, {"b", &f.b}, {"h", &f.h}})
    for (const analysis::GroupExponent& g : e->groups)
      if (!g.fit)
        flags.push_back({{"fit", name}, {"problem", "failed"},
                         {"detail", "--tau " + source + ": a group fit failed: " + g.error}});
  if (!f.c.fit && f.c.points > 0)
    flags.push_back({{"fit", "c"}, {"problem", "unresolved"}, {"detail", "--tau " + source + ": " + f.c.error}});
}

json steady_law_json(const analysis::SteadyLawFit& f, json& params, json& flags) {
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
    if (!f.well_determined)
      flags.push_back({{"fit", "mu_ss"}, {"problem", "degenerate"},
                       {"detail", "mu0 = " + io::shortest(p.mu0) + " +- " + io::shortest(p.mu0_err) + ", s = " + io::shortest(p.s) + " +- " +
                                      io::shortest(p.s_err) + ", phi = " + io::shortest(p.phi) + " +- " + io::shortest(p.phi_err) +
                                      ": a parameter is not known to better than 100 % (too few distinct I)"}});
  } else {
    for (const char* k : {"mu0", "mu0_err", "s", "s_err", "phi", "phi_err"}) params[k] = nullptr;
    params["power_fit"] = {{"error", f.power_error}};
    if (f.measured()) flags.push_back({{"fit", "mu_ss"}, {"problem", "unresolved"}, {"detail", f.power_error}});
  }
  if (f.midi)
    return {{"mu_1", f.midi->mu_1}, {"mu_1_err", f.midi->mu_1_err}, {"mu_2", f.midi->mu_2},     {"mu_2_err", f.midi->mu_2_err},
            {"I0", f.midi->I0},     {"I0_err", f.midi->I0_err},     {"chi2", f.midi->quality.chi2}, {"dof", f.midi->quality.dof},
            {"weighted", f.weighted}};
  return {{"error", f.midi_error}};
}

// Writes text to out through the atomic writer: a failure is exit 3 with the path and the OS's reason (errno
// of the call that failed, where the writer's message does not give it).
void write_params(const fs::path& out, const std::string& text) {
  errno = 0;
  try {
    io::atomic_write(out, text);
  } catch (const std::exception& e) {
    std::string why = e.what();
    if (errno != 0 && why.find(std::strerror(errno)) == std::string::npos) why += std::string(": ") + std::strerror(errno);
    throw RunFailure("cannot write '" + out.string() + "': " + why);
  }
}

// Returns whether a fit is flagged.
bool run_fit(const FitCliOptions& o) {
  if (o.origins_as_layers) {
    run_fit_origins(o.dir, o.out);
    return false;
  }
  if (!o.tables.empty() && !io::is_campaign_dir(o.dir))
    throw InputError("--tables '" + o.tables + "': only a campaign directory (holding campaign.json) has tables to write");
  const fs::path out = o.out.empty() ? fs::path(o.dir) / "params.json" : fs::path(o.out);
  if (fs::is_directory(out))
    throw InputError("--out '" + out.string() + "' is a directory: give the parameter file's name, e.g. " + (out / "params.json").string());
  if (io::is_campaign_dir(o.dir)) {
    run_fit_campaign(o.dir, o.out, o.tables);
    return false;
  }
  // Which errors weight the fits: the relaxation fits' own (per-sample weights, samples independent) or the
  // jackknife over each case's realizations (fit.json "jackknife", sweep.csv jk_* columns), which also sees
  // noise correlated along a record. auto: the jackknife when every case has it.
  if (o.errors != "auto" && o.errors != "fit" && o.errors != "jackknife")
    throw InputError("--errors '" + o.errors + "' is not allowed (allowed: auto, fit, jackknife)");
  const auto src_it = std::find_if(tau_sources.begin(), tau_sources.end(), [&](const TauSource& t) { return t.name == o.tau; });
  if (src_it == tau_sources.end()) throw InputError("--tau '" + o.tau + "' is not a tau source (allowed: mu_peak, mu_slow, H, mu)");
  const fs::path dir = o.dir, table_file = dir / "sweep.csv";
  io::SweepTable table = io::read_sweep_table(table_file);
  std::vector<io::SweepRow>& rows = table.rows;
  if (rows.empty()) throw InputError("'" + table_file.string() + "' has no finished cases");
  require_source_columns(table, *src_it, table_file);
  json params, flags = json::array();
  const bool all_jk = std::all_of(rows.begin(), rows.end(), [](const io::SweepRow& r) { return std::isfinite(r.at("jk_Dc_H_err")); });
  if (o.errors == "jackknife" && !all_jk)
    throw InputError("--errors 'jackknife': some cases of '" + table_file.string() +
                     "' have no jackknife errors (jk_Dc_H_err; refit them with `gouge dem step --refit` and --collect again)");
  const bool jackknife = o.errors == "jackknife" || (o.errors == "auto" && all_jk);
  json missing = json::object();
  // One source's relaxation of a row, with the jackknife's D_c error where it weights the fits (NaN where a
  // subset's fit failed: the case drops out of that source).
  const auto relaxation = [&](const io::SweepRow& r, const TauSource& src) {
    const analysis::Relaxation own{r.at(src.dc), r.at(src.dc + "_err"), r.at(src.tau), r.at(src.tau + "_err")};
    return jackknife ? analysis::with_slip_error(own, r.at("V2"), r.at("jk_" + src.dc + "_err")) : own;
  };
  if (jackknife)
    for (const auto& r : rows)
      for (const TauSource& src : tau_sources)
        if (!std::isfinite(r.at("jk_" + src.dc + "_err"))) missing[src.name].push_back(r.id);
  params["errors"] = jackknife ? "jackknife" : "fit";
  if (jackknife) params["errors_missing"] = missing;
  // For every tau source: a (D_c ∝ V2^a per (P, H) group), b (tau ∝ P^b per H group, tau averaged over
  // V2), h (tau ∝ H^h per P group, H = fitted steady thickness H2), c (tau = c (H/d) sqrt(m/(P d))).
  // The chosen source (--tau) gives the top-level a, b, h, c; every source is under "by_source".
  json by_source = json::object();
  for (const TauSource& src : tau_sources) {
    std::vector<analysis::SweepCase> cases;
    for (const auto& r : rows)
      cases.push_back({r.at("V2"), r.at("P"), r.at("H_target"), r.at("H2"), jackknife ? r.at("jk_H2_err") : r.at("H2_err"),
                       relaxation(r, src)});
    const analysis::SweepScaling f = analysis::fit_sweep_scaling(cases);
    if (src.name == src_it->name) flag_scaling(f, src.name, flags);
    json p = scaling_json(f);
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
    const io::SteadyRun run = io::read_steady_run(d);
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
  params["midi"] = steady_law_json(analysis::fit_steady_law(points), params, flags);

  // Provenance of every run behind the numbers.
  json runs = json::array();
  for (const auto& r : rows) {
    json run{{"case", r.id}};
    const fs::path fit_json = dir / "cases" / r.id / "fit.json";
    if (fs::exists(fit_json)) {
      const json j = io::read_json_for(fit_json, "case '" + r.id + "'");
      for (const char* k : {"scene_file", "overrides", "seed", "git_revision", "gouge_version", "realizations", "wall_seconds"})
        if (j.contains(k)) run[k] = j[k];
    }
    runs.push_back(run);
  }
  const std::time_t now = std::time(nullptr);
  char date[32];
  std::strftime(date, sizeof date, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  params["provenance"] = {{"sweep_table", table_file.string()}, {"runs", runs}, {"steady_runs", steady_runs}, {"date", date},
                          {"git_revision", gouge::git_revision}, {"gouge_version", gouge::version},
                          {"units", "DEM units d = k = m = 1 (c uses d = m = 1)"}};
  params["flags"] = flags;
  write_params(out, params.dump(2) + "\n");
  auto show = [&](const char* k) { return params[k].is_null() ? std::string("n/a") : std::to_string(params[k].get<double>()); };
  std::cout << "c = " << show("c") << " +- " << show("c_err") << " (c_H = " << show("c_H") << " +- " << show("c_H_err")
            << "), a = " << show("a") << " +- " << show("a_err") << ", b = " << show("b")
            << " +- " << show("b_err") << ", h = " << show("h") << " +- " << show("h_err") << ", mu0 = " << show("mu0") << ", s = " << show("s")
            << ", phi = " << show("phi") << " (tau from " << src_it->name << ") -> " << out.string() << "\n";
  for (const json& f : flags)
    std::cerr << "gouge fit: flagged: " << f["fit"].get<std::string>() << " " << f["problem"].get<std::string>() << ": "
              << f["detail"].get<std::string>() << "\n";
  return !flags.empty();
}

}  // namespace

void add_fit_command(CLI::App& app) {
  auto opts = std::make_shared<FitCliOptions>();
  CLI::App* cmd = app.add_subcommand("fit", "Fit the scaling laws and mu_ss(I) from a sweep directory into params.json");
  cmd->add_option("dir", opts->dir, "Sweep output directory (holding sweep.csv and cases/)")->required();
  cmd->add_option("--out", opts->out, "Parameter file to write (default DIR/params.json)");
  cmd->add_option("--steady", opts->steady, "A `gouge dem run` directory (steady shear at one V) adding a mu_ss(I) point; repeatable");
  cmd->add_option("--tau", opts->tau,
                  "Relaxation behind a, b, h, c: mu_slow (default), mu_peak, H or mu; a table without its columns "
                  "(tau_slow, Dc_mu_slow, ...) is refused, naming the sources it has");
  cmd->add_option("--tables", opts->tables,
                  "A campaign's fit: the directory for analysis.json, cases.csv and scaling.csv (default DIR itself)");
  cmd->add_flag("--origins-as-layers", opts->origins_as_layers,
                "A sweep of branched velocity steps through the campaign analysis, each case's time origins as "
                "pseudo-layers (correlated: its errors understate); --out DIR gets analysis.json, cases.csv, "
                "scaling.csv and params.json");
  cmd->add_option("--errors", opts->errors,
                  "Errors weighting the fits: jackknife (over each case's realizations), fit (the relaxation fits' own) or "
                  "auto (default: jackknife when every case has it)");
  cmd->footer(
      "params.json keys: c, c_err (tau = c (H/d) sqrt(m/(P d))), a, a_err (D_c ∝ V2^a), b, b_err (tau ∝ P^b),\n"
      "from the relaxation named by --tau (tau_source); by_source holds a, b, h, c from each of mu_peak, mu_slow, H, mu;\n"
      "c_H, c_H_err, a_H, a_H_err (the same from the relaxation of H), a_err_scaled .. c_err_scaled (the errors\n"
      "times the PDG scale factor sqrt(chi2/dof) > 1), errors (jackknife or fit: what weighted the fits),\n"
      "h, h_err (tau ∝ H^h), mu0, mu0_err, s, s_err, phi, phi_err (mu_ss = mu0 + s I^phi), midi (the GDR MiDi\n"
      "form for comparison), the per-group fits, the mu_ss(I) points, flags, and provenance (every case's scene,\n"
      "overrides, seed and git revision; the date). An exponent needs two distinct values of its variable\n"
      "in some group, c a case with tau, mu_ss(I) four points; otherwise it is null (not measured, not flagged).\n"
      "flags: the fits that ran but did not resolve, each {fit, problem, detail}: mu_ss 'degenerate' (a parameter\n"
      "of mu0 + s I^phi not known to better than 100 %, power_fit.well_determined = false) or 'unresolved' (the\n"
      "fit failed); a, b, h 'failed' (a group's fit failed); c 'unresolved'. Each is also printed on stderr.\n"
      "Exit codes: 0 written, nothing flagged; 4 written, with flags; 2 bad input (a missing or malformed file,\n"
      "a table without the columns --tau needs, --out a directory); 3 writing params.json failed (the path and\n"
      "the reason; nothing partial is left).");
  cmd->callback([opts] {
    bool flagged = false;
    with_errors("fit", [&] { flagged = run_fit(*opts); });
    if (flagged) {
      std::cout.flush();
      // The `gouge` entry point maps exceptions to 2 and 3 only; a written, flagged fit ends here.
      std::exit(exit_fit_flagged);
    }
  });
}

}  // namespace gouge::cli
