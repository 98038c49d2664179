// SPDX-License-Identifier: MIT
// gouge::io's sweep fit: a synthetic sweep.csv made from the laws themselves (D_c = tau V2, tau = c H sqrt(m/(P d)),
// mu_ss = mu0 + s I^phi) gives back a = 1, b = -1/2, h = 1, c, mu0, s, phi; the refusals name the flag and the
// column; params.json is written whole or an OutputError says why.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "gouge/io/errors.hpp"
#include "gouge/io/fit_sweep.hpp"
#include "scratch.hpp"

using namespace gouge;
namespace fs = std::filesystem;

namespace {

constexpr double c_true = 0.12;

double mu_ss(double I) { return 0.35 + 0.8 * std::pow(I, 0.6); }

// Six cases over (P, H) in {(0.01, 6), (0.02, 6), (0.01, 8)} and V2 in {0.01, 0.03}; with_slow = false leaves
// out the columns of mu_slow (and mu_peak, mu), as in tables made before them.
fs::path sweep_dir(const std::string& name, bool with_slow = true) {
  const fs::path dir = io::test::scratch_dir("fit_sweep_" + name);
  fs::create_directories(dir / "cases" / "k0");
  std::ofstream(dir / "cases" / "k0" / "fit.json") << R"({"seed": 7, "git_revision": "abc", "unrelated": 1})";
  std::ofstream csv(dir / "sweep.csv");
  csv.precision(17);
  csv << "case,V2,P,H_target,H2,H2_err,Dc_H,Dc_H_err,tau_H,tau_H_err,I1,mu_before,mu_before_err,I2,mu2,mu2_err";
  if (with_slow)
    csv << ",Dc_mu_slow,Dc_mu_slow_err,tau_slow,tau_slow_err,Dc_mu_peak,Dc_mu_peak_err,tau_peak,tau_peak_err,Dc_mu,Dc_mu_"
           "err,tau,tau_err";
  csv << "\n";
  int k = 0;
  for (const auto& [P, H] : {std::pair{0.01, 6.0}, {0.02, 6.0}, {0.01, 8.0}})
    for (const double V2 : {0.01, 0.03}) {
      const double tau = c_true * H / std::sqrt(P), D = tau * V2, I1 = 1e-4 * (k + 1), I2 = 1e-2 * (k + 1);
      csv << "k" << k++ << "," << V2 << "," << P << "," << H << "," << H << "," << 0.01 * H;
      std::ostringstream rel;
      rel.precision(17);
      rel << "," << D << "," << 0.01 * D << "," << tau << "," << 0.01 * tau;
      const std::string relaxation = rel.str();
      csv << relaxation << "," << I1 << "," << mu_ss(I1) << ",1e-4," << I2 << "," << mu_ss(I2) << ",1e-4";
      if (with_slow) csv << relaxation << relaxation << relaxation;
      csv << "\n";
    }
  return dir;
}

std::string message_of(const io::SweepFitRequest& r) {
  try {
    (void)io::fit_sweep_dir(r);
  } catch (const io::InputError& e) {
    return e.what();
  }
  return "no InputError";
}

}  // namespace

TEST_CASE("fit_sweep_dir: the laws a synthetic sweep was made from come back", "[io][fit_sweep]") {
  const fs::path dir = sweep_dir("laws");
  io::SweepFitRequest r;
  r.dir = dir;
  const io::SweepFit fit = io::fit_sweep_dir(r);
  const nlohmann::json& p = fit.params;
  CHECK(fit.flags.empty());
  CHECK(p["flags"] == nlohmann::json::array());
  CHECK(p["errors"] == "fit");  // no jackknife columns
  CHECK(p["tau_source"] == "mu_slow");
  CHECK(p["a"].get<double>() == Approx(1.0).epsilon(1e-4));
  CHECK(p["b"].get<double>() == Approx(-0.5).epsilon(1e-4));
  CHECK(p["h"].get<double>() == Approx(1.0).epsilon(1e-4));
  CHECK(p["c"].get<double>() == Approx(c_true).epsilon(1e-4));
  CHECK(p["c_H"] == p["by_source"]["H"]["c"]);
  for (const auto& s : io::tau_sources()) CHECK(p["by_source"].contains(s.name));
  CHECK(p["mu0"].get<double>() == Approx(0.35).epsilon(1e-3));
  CHECK(p["phi"].get<double>() == Approx(0.6).epsilon(1e-3));
  CHECK(p["mu_ss_points"].size() == 12);
  CHECK(p["mu_ss_points"][0]["source"] == "k0 after the step");
  const auto& runs = p["provenance"]["runs"];
  REQUIRE(runs.size() == 6);
  CHECK(runs[0] == nlohmann::json{{"case", "k0"}, {"seed", 7}, {"git_revision", "abc"}});
  CHECK(runs[1] == nlohmann::json{{"case", "k1"}});
  const std::string line = io::sweep_fit_summary(p, dir / "params.json");
  CHECK(line.rfind("c = 0.120000 +- ", 0) == 0);
  CHECK(line.find("(tau from mu_slow) -> " + (dir / "params.json").string()) != std::string::npos);

  io::write_params(dir / "params.json", p);
  std::ifstream is(dir / "params.json");
  CHECK(nlohmann::json::parse(is) == p);
  try {
    io::write_params(dir / "cases", p);  // a directory
    FAIL("no OutputError");
  } catch (const io::OutputError& e) {
    CHECK(std::string(e.what()).rfind("cannot write '" + (dir / "cases").string() + "': ", 0) == 0);
    CHECK(e.path() == (dir / "cases").string());
  }
  fs::remove_all(dir);
}

TEST_CASE("fit_sweep_dir: --tau, --errors and the table's columns refused naming what is allowed", "[io][fit_sweep]") {
  const fs::path dir = sweep_dir("refused", false);
  io::SweepFitRequest r;
  r.dir = dir;
  const std::string file = (dir / "sweep.csv").string();
  CHECK(message_of(r) ==
        "--tau mu_slow needs the column 'Dc_mu_slow' (the slower of two relaxations fitted to mu from its "
        "peak on), which '" +
            file + "' lacks: --tau H works with this table");
  r.tau = "H";
  CHECK(io::fit_sweep_dir(r).params["tau_source"] == "H");
  r.errors = "jackknife";
  CHECK(message_of(r).rfind("--errors 'jackknife': some cases of '" + file + "' have no jackknife errors", 0) == 0);
  r.errors = "both";
  CHECK(message_of(r) == "--errors 'both' is not allowed (allowed: auto, fit, jackknife)");
  r.errors = "auto";
  r.tau = "slow";
  CHECK(message_of(r) == "--tau 'slow' is not a tau source (allowed: mu_peak, mu_slow, H, mu)");
  io::SweepTable t;
  t.columns = {"case", "V2", "P"};
  CHECK_THROWS_WITH(io::require_source_columns(t, io::tau_sources()[2], "t.csv"),
                    "'t.csv' has no column 'H_target' (every fit needs V2, P, H_target, H2, H2_err)");
  fs::remove_all(dir);
}
