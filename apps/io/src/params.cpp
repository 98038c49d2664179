// SPDX-License-Identifier: MIT
// A params.json of the DEM analysis: the relaxation model and the steady law, read into a record and scene keys.
#include "gouge/io/params.hpp"

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "gouge/io/errors.hpp"
#include "gouge/io/output.hpp"

namespace gouge::io {

namespace {

// A number as Python's "{:g}" shows it (the value of a refused well_determined, as data).
std::string general(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  // The message names the file and the key; the data are the key, the value as JSON and what is allowed.
  [[noreturn]] void bad(const std::string& key, const std::string& what, const std::string& value,
                        const std::string& allowed) const {
    throw InputError("--params '" + file_ + "': key '" + key + "' " + what, key, value, allowed);
  }
  // The number node[key] (shown as prefix + key), which must be present; > 0 if asked.
  double number(const nlohmann::json& node, const std::string& prefix, const std::string& key, bool positive,
                const std::string& meaning) const {
    const std::string full = prefix + key;
    const std::string number = "a number (" + meaning + ")";
    if (!node.contains(key) || node[key].is_null()) bad(full, "is missing: allowed " + number, "missing", number);
    if (!node[key].is_number())
      bad(full, "= " + node[key].dump() + " is not a number: allowed " + number, node[key].dump(), number);
    const double v = node[key].get<double>();
    if (positive && !(v > 0.0))
      bad(full, "= " + shortest(v) + " is not allowed: allowed > 0 (" + meaning + ")", node[key].dump(),
          "> 0 (" + meaning + ")");
    return v;
  }
  // An optional uncertainty: absent, null or a number >= 0.
  nlohmann::json error(const nlohmann::json& node, const std::string& prefix, const std::string& key) const {
    if (!node.contains(key) || node[key].is_null()) return nullptr;
    const std::string allowed = "a number >= 0 or null (a standard error)";
    if (!node[key].is_number() || !(node[key].get<double>() >= 0.0))
      bad(prefix + key, "= " + node[key].dump() + " is not allowed: allowed " + allowed, node[key].dump(), allowed);
    return node[key];
  }

 private:
  std::string file_;
};

}  // namespace

ParamsLaw read_params_law(const std::string& file) {
  std::ifstream is(file);
  if (!is) throw InputError("--params '" + file + "' cannot be read", "params", "'" + file + "'", "a readable file");
  std::ostringstream text;
  text << is.rdbuf();
  return parse_params_law(text.str(), file);
}

ParamsLaw parse_params_law(const std::string& text, const std::string& file, bool require_model) {
  nlohmann::json p;
  try {
    p = nlohmann::json::parse(text);
  } catch (const std::exception& e) {
    throw InputError("--params '" + file + "' is not JSON: " + e.what(), "params", "'" + file + "'",
                     std::string("a JSON file (") + e.what() + ")");
  }
  if (!p.is_object())
    throw InputError("--params '" + file + "' is not a JSON object (a params.json of the DEM analysis)", "params", p.dump(),
                     "a JSON object (a params.json of the DEM analysis)");
  const Reader r(file);

  ParamsLaw out;
  out.source = {{"params_file", file}};
  std::string why, relaxation_text;
  nlohmann::json model;
  double c = 0.0, k = 0.0;
  if (p.contains("relaxation")) {
    const auto& rel = p["relaxation"];
    const std::string rel_allowed = "{\"model\": ..., \"c\" or \"k\", \"why\": ...}";
    if (!rel.is_object())
      r.bad("relaxation", "= " + rel.dump() + " is not an object: allowed " + rel_allowed, rel.dump(), rel_allowed);
    const std::string models = "\"time-controlled\", \"slip-controlled\", \"mixed\"", allowed = "allowed " + models;
    const bool absent = !rel.contains("model") || rel["model"].is_null();
    if (absent && require_model) r.bad("relaxation.model", "is missing: " + allowed, "missing", models);
    if (!absent) {
      if (!rel["model"].is_string())
        r.bad("relaxation.model", "= " + rel["model"].dump() + " is not a string: " + allowed, rel["model"].dump(), models);
      model = rel["model"].get<std::string>();
      if (model != "time-controlled" && model != "slip-controlled" && model != "mixed")
        r.bad("relaxation.model", "= " + model.dump() + " is not allowed: " + allowed, model.dump(), models);
    }
    if (rel.contains("why") && !rel["why"].is_null() && !rel["why"].is_string())
      r.bad("relaxation.why", "= " + rel["why"].dump() + " is not a string: allowed a text (why this model)",
            rel["why"].dump(), "a text (why this model)");
    why = rel.contains("why") && rel["why"].is_string() ? rel["why"].get<std::string>() : "(the file gives no reason)";
    out.source["schema"] = "relaxation";
    if (model == "time-controlled" || model == "mixed") {
      c = r.number(rel, "relaxation.", "c", true, "tau = c (H/d) sqrt(m/(P d)), eq. 6");
      out.source["c"] = c;
      out.source["c_err"] = r.error(rel, "relaxation.", "c_err");
    }
    if (model == "slip-controlled" || model == "mixed") {
      k = r.number(rel, "relaxation.", "k", true, "D_c = k H");
      out.source["k"] = k;
      out.source["k_err"] = r.error(rel, "relaxation.", "k_err");
    }
  } else {
    model = "time-controlled";
    why =
        "the file has no \"relaxation\" object (the legacy schema): its top-level c is the time-controlled, "
        "length-free law";
    c = r.number(p, "", "c", true, "tau = c (H/d) sqrt(m/(P d)), eq. 6");
    out.source["schema"] = "legacy";
    out.source["c"] = c;
    out.source["c_err"] = r.error(p, "", "c_err");
  }
  const double mu0 = r.number(p, "", "mu0", false, "mu_ss = mu0 + s I^phi, eq. 14");
  const double s = r.number(p, "", "s", false, "mu_ss = mu0 + s I^phi, eq. 14");
  const double phi = r.number(p, "", "phi", false, "mu_ss = mu0 + s I^phi, eq. 14");
  for (const char* e : {"mu0_err", "s_err", "phi_err"}) out.source[e] = r.error(p, "", e);
  if (p.contains("power_fit") && p["power_fit"].is_object() && p["power_fit"].contains("well_determined") &&
      p["power_fit"]["well_determined"] == false)
    throw InputError("--params '" + file +
                         "': the mu_ss(I) power-law fit is not well determined (power_fit.well_determined "
                         "= false: mu0 = " +
                         shortest(mu0) + ", s = " + shortest(s) + ", phi = " + shortest(phi) +
                         "); give friction.* in the scene instead",
                     "power_fit.well_determined", "false",
                     "true: the mu_ss(I) power-law fit (mu0 = " + general(mu0) + ", s = " + general(s) +
                         ", phi = " + general(phi) + ") is not well determined; give the steady law yourself");
  out.source["model"] = model;
  out.source["why"] = why;
  out.source.update({{"mu0", mu0}, {"s", s}, {"phi", phi}});
  if (model.is_null()) return out;

  const std::string name = model.get<std::string>();
  const std::string evolution = name == "time-controlled" ? "length-free" : name;
  out.overrides = {"friction.evolution=\"" + evolution + "\"", "friction.law=\"power\"", "friction.mu0=" + shortest(mu0),
                   "friction.s=" + shortest(s), "friction.phi=" + shortest(phi)};
  if (name != "slip-controlled") {
    out.overrides.push_back("layer.c=" + shortest(c));
    relaxation_text = "tau = c (H/d) sqrt(m/(P d)) with c = " + shortest(c);
  }
  if (name != "time-controlled") {
    out.overrides.push_back("layer.k=" + shortest(k));
    relaxation_text += std::string(relaxation_text.empty() ? "" : ", ") + "D_c = k H with k = " + shortest(k);
  }
  out.message = "gouge slider: --params " + file + ": " + name + " relaxation (friction.evolution = \"" + evolution +
                "\", " + relaxation_text + "), mu_ss = " + shortest(mu0) + " + " + shortest(s) + " I^" + shortest(phi) +
                "; why: " + why;
  return out;
}

}  // namespace gouge::io
