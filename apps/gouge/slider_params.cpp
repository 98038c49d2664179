// SPDX-License-Identifier: MIT
// `gouge slider --params FILE`: reads the relaxation model and the steady law of a params.json into scene keys.
#include "slider_params.hpp"

#include <fstream>
#include <string>

#include "errors.hpp"
#include <gouge/io/output.hpp>

namespace gouge::cli {

namespace {

class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void bad(const std::string& key, const std::string& what) const {
    throw InputError("--params '" + file_ + "': key '" + key + "' " + what);
  }
  // The number node[key] (shown as prefix + key), which must be present; > 0 if asked.
  double number(const nlohmann::json& node, const std::string& prefix, const std::string& key, bool positive,
                const std::string& meaning) const {
    const std::string full = prefix + key;
    if (!node.contains(key) || node[key].is_null()) bad(full, "is missing: allowed a number (" + meaning + ")");
    if (!node[key].is_number()) bad(full, "= " + node[key].dump() + " is not a number: allowed a number (" + meaning + ")");
    const double v = node[key].get<double>();
    if (positive && !(v > 0.0)) bad(full, "= " + io::shortest(v) + " is not allowed: allowed > 0 (" + meaning + ")");
    return v;
  }
  // An optional uncertainty: absent, null or a number >= 0.
  nlohmann::json error(const nlohmann::json& node, const std::string& prefix, const std::string& key) const {
    if (!node.contains(key) || node[key].is_null()) return nullptr;
    if (!node[key].is_number() || !(node[key].get<double>() >= 0.0))
      bad(prefix + key, "= " + node[key].dump() + " is not allowed: allowed a number >= 0 or null (a standard error)");
    return node[key];
  }

 private:
  std::string file_;
};

}  // namespace

ParamsLaw read_params_law(const std::string& file) {
  std::ifstream is(file);
  if (!is) throw InputError("--params '" + file + "' cannot be read");
  nlohmann::json p;
  try {
    p = nlohmann::json::parse(is);
  } catch (const std::exception& e) {
    throw InputError("--params '" + file + "' is not JSON: " + e.what());
  }
  if (!p.is_object()) throw InputError("--params '" + file + "' is not a JSON object (a params.json of the DEM analysis)");
  const Reader r(file);

  ParamsLaw out;
  out.source = {{"params_file", file}};
  std::string model, why, relaxation_text;
  double c = 0.0, k = 0.0;
  if (p.contains("relaxation")) {
    const auto& rel = p["relaxation"];
    if (!rel.is_object())
      r.bad("relaxation", "= " + rel.dump() + " is not an object: allowed {\"model\": ..., \"c\" or \"k\", \"why\": ...}");
    const std::string allowed = "allowed \"time-controlled\", \"slip-controlled\", \"mixed\"";
    if (!rel.contains("model") || rel["model"].is_null()) r.bad("relaxation.model", "is missing: " + allowed);
    if (!rel["model"].is_string()) r.bad("relaxation.model", "= " + rel["model"].dump() + " is not a string: " + allowed);
    model = rel["model"].get<std::string>();
    if (model != "time-controlled" && model != "slip-controlled" && model != "mixed")
      r.bad("relaxation.model", "= \"" + model + "\" is not allowed: " + allowed);
    if (rel.contains("why") && !rel["why"].is_null() && !rel["why"].is_string())
      r.bad("relaxation.why", "= " + rel["why"].dump() + " is not a string: allowed a text (why this model)");
    why = rel.contains("why") && rel["why"].is_string() ? rel["why"].get<std::string>() : "(the file gives no reason)";
    const bool time = model != "slip-controlled", slip = model != "time-controlled";
    out.source["schema"] = "relaxation";
    if (time) {
      c = r.number(rel, "relaxation.", "c", true, "tau = c (H/d) sqrt(m/(P d)), eq. 6");
      out.source["c"] = c;
      out.source["c_err"] = r.error(rel, "relaxation.", "c_err");
    }
    if (slip) {
      k = r.number(rel, "relaxation.", "k", true, "D_c = k H");
      out.source["k"] = k;
      out.source["k_err"] = r.error(rel, "relaxation.", "k_err");
    }
  } else {
    model = "time-controlled";
    why = "the file has no \"relaxation\" object (the legacy schema): its top-level c is the time-controlled, "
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
  if (p.contains("power_fit") && p["power_fit"].is_object() && p["power_fit"].value("well_determined", true) == false)
    throw InputError("--params '" + file + "': the mu_ss(I) power-law fit is not well determined (power_fit.well_determined "
                     "= false: mu0 = " + io::shortest(mu0) + ", s = " + io::shortest(s) + ", phi = " + io::shortest(phi) +
                     "); give friction.* in the scene instead");
  out.source["model"] = model;
  out.source["why"] = why;
  out.source.update({{"mu0", mu0}, {"s", s}, {"phi", phi}});

  const std::string evolution = model == "time-controlled" ? "length-free" : model;
  out.overrides = {"friction.evolution=\"" + evolution + "\"", "friction.law=\"power\"", "friction.mu0=" + io::shortest(mu0),
                   "friction.s=" + io::shortest(s), "friction.phi=" + io::shortest(phi)};
  if (model != "slip-controlled") {
    out.overrides.push_back("layer.c=" + io::shortest(c));
    relaxation_text = "tau = c (H/d) sqrt(m/(P d)) with c = " + io::shortest(c);
  }
  if (model != "time-controlled") {
    out.overrides.push_back("layer.k=" + io::shortest(k));
    relaxation_text += std::string(relaxation_text.empty() ? "" : ", ") + "D_c = k H with k = " + io::shortest(k);
  }
  out.message = "gouge slider: --params " + file + ": " + model + " relaxation (friction.evolution = \"" + evolution +
                "\", " + relaxation_text + "), mu_ss = " + io::shortest(mu0) + " + " + io::shortest(s) + " I^" + io::shortest(phi) +
                "; why: " + why;
  return out;
}

}  // namespace gouge::cli
