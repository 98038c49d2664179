// SPDX-License-Identifier: MIT
// gouge::io's layer fits: the tables and params.json of a campaign analysis built by hand (one case, the
// pre-registered measure with a verdict), the record of an analysis without one, and the refusals of the
// origins-as-layers fit.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <sstream>

#include "gouge/io/errors.hpp"
#include "gouge/io/fit_layers.hpp"
#include "scratch.hpp"

using namespace gouge;
namespace fs = std::filesystem;

namespace {

const io::LayerFitSource source{"gouge fit DIR", "campaign", nlohmann::json{{"groups", 1}}, "mu of the walls"};

std::size_t lines(const std::string& text) { return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')); }

}  // namespace

TEST_CASE("layer_fit_tables: without cases or a verdict, the law is undetermined and mu_ss not fitted", "[io][fit_layers]") {
  const io::LayerFitTables t = io::layer_fit_tables({}, experiments::CampaignAnalysis{}, source);
  CHECK(t.cases_csv == "group,V1,V2,P,L,H,H_err,layers,origins,measure,D,D_err_fit,D_err_jackknife,usable,reasons\n");
  CHECK(lines(t.scaling_csv) == 1);
  CHECK(t.analysis["cases"] == nlohmann::json::array());
  CHECK(t.params["source"] == "gouge fit DIR");
  CHECK(t.params["campaign"] == source.provenance);
  CHECK(t.params["relaxation"]["model"].is_null());
  CHECK(t.params["relaxation"]["measure"] == io::law_measure);
  CHECK(t.params["relaxation"]["observable"] == "mu of the walls");
  CHECK(t.params["relaxation"]["why"] == "too few usable cases of mu.1 to test the hypotheses");
  CHECK(t.params["mu_ss_fit"]["error"] == "fewer than 4 points");
  CHECK_FALSE(t.params.contains("mu0"));
}

TEST_CASE("layer_fit_tables: a case's measures in cases.csv, the verdict in scaling.csv and params.json",
          "[io][fit_layers]") {
  const auto& names = experiments::measure_names();
  experiments::CampaignAnalysis a;
  experiments::CaseAnalysis c;
  c.curve.group = "g";
  c.curve.V1 = 1e-3, c.curve.V2 = 1e-2, c.curve.P = 1e-2, c.curve.L = 10, c.curve.H = 6, c.curve.H_err = 0.1;
  c.curve.layers = {0, 1, 2};
  c.curve.origins = 4;
  c.measures.resize(names.size());
  c.measures[0].ok = c.measures[0].usable = true;
  c.measures[0].D = 0.5, c.measures[0].D_err = 0.05;
  c.measures[1].reasons = "window_limited, at_bound";
  a.cases.push_back(c);
  a.jackknife_err.push_back(std::vector<double>(names.size(), NAN));
  a.jackknife_err[0][0] = 0.07;
  experiments::MeasureScaling s;
  s.measure = io::law_measure;
  analysis::HypothesisComparison h;
  h.A.values = {{0.1, 0.01}};
  h.B.values = {{0.4, 0.02}};
  h.mixed.values = {{0.3, 0.03}, {0.05, 0.005}};
  h.A.chi2 = 40, h.A.dof = 8, h.B.chi2 = 7, h.B.dof = 8;
  h.verdict = analysis::Verdict::slip_controlled;
  h.explanation = "A rejected";
  s.hypotheses = h;
  a.scaling.push_back(s);

  const io::LayerFitTables t = io::layer_fit_tables({}, a, source);
  std::istringstream cases(t.cases_csv);
  std::string header, first, second;
  std::getline(cases, header), std::getline(cases, first), std::getline(cases, second);
  CHECK(lines(t.cases_csv) == 1 + names.size());
  CHECK(first == "g,0.001,0.01,0.01,10,6,0.1,3,4," + names[0] + ",0.5,0.05,0.07,1,\"\"");
  CHECK(second == "g,0.001,0.01,0.01,10,6,0.1,3,4," + names[1] + ",,,,0,\"window_limited; at_bound\"");
  const auto& m0 = t.analysis["cases"][0]["measures"][names[0]];
  CHECK(m0["D"] == 0.5);
  CHECK(m0["D_err_jackknife"] == 0.07);
  CHECK(t.analysis["cases"][0]["measures"][names[1]]["D_err_jackknife"].is_null());

  CHECK(t.scaling_csv.find("\nmu.1,0,,,,,,,,,0.1,,40,8,") != std::string::npos);
  CHECK(t.scaling_csv.substr(t.scaling_csv.size() - 17) == ",slip_controlled\n");
  CHECK(t.analysis["scaling"]["mu.1"]["hypotheses"]["verdict"] == "slip_controlled");
  const auto& relax = t.params["relaxation"];
  CHECK(relax["model"] == "slip-controlled");
  CHECK(relax["verdict"] == "slip_controlled");
  CHECK(relax["k"] == 0.4);
  CHECK(relax["k_err"] == 0.02);
  CHECK_FALSE(relax.contains("c"));
  CHECK(relax["chi2"]["A"] == 40.0);
  CHECK(relax["why"] == "the time-controlled hypothesis is rejected and the slip-controlled one is not: A rejected");
}

TEST_CASE("fit_origins_dir: --out is required, the directory must be a branched sweep", "[io][fit_layers]") {
  const fs::path dir = io::test::scratch_dir("fit_layers_origins");
  CHECK_THROWS_WITH(io::fit_origins_dir(dir, ""), Catch::StartsWith("--origins-as-layers needs --out DIR"));
  CHECK_THROWS_WITH(io::fit_origins_dir(dir, dir / "out"), Catch::Contains("has no cases/ folder"));
  fs::create_directories(dir / "cases" / "c0");
  nlohmann::json cases;
  CHECK_THROWS_WITH(io::read_origins_layers(dir, cases), Catch::Contains("holds no case with records.json"));
  CHECK_FALSE(fs::exists(dir / "out"));  // nothing written for a refused fit
  fs::remove_all(dir);
}
