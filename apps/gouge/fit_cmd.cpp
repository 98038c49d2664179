// SPDX-License-Identifier: MIT
// `gouge fit DIR`: the scaling laws of Hatano (2009) and mu_ss(I) from a sweep table (gouge::io fit_sweep.hpp), or
// the relaxation law and mu_ss(I) from a velocity-step campaign or a branched sweep's origins (fit_layers.hpp);
// here: the options, the checks of --out and --tables, the lines printed and the exit status.
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <gouge/io/campaign.hpp>
#include <gouge/io/fit_layers.hpp>
#include <gouge/io/fit_sweep.hpp>

#include "commands.hpp"
#include "errors.hpp"

namespace gouge::cli {

namespace {

namespace fs = std::filesystem;

// params.json was written, but a fit in it is flagged (params.json "flags"): degenerate or unresolved.
constexpr int exit_fit_flagged = 4;

struct FitCliOptions {
  std::string dir, out;
  io::SweepFitRequest sweep;       // --tau, --errors, --steady (dir set from DIR)
  std::string tables;              // campaign fits: where analysis.json, cases.csv, scaling.csv go (default DIR)
  bool origins_as_layers = false;  // a branched sweep through the campaign analysis (--out is a directory)
};

// Returns whether a fit is flagged.
bool run_fit(FitCliOptions o) {
  const std::string& dir = o.dir;
  o.sweep.dir = dir;
  if (o.origins_as_layers) {
    std::cout << io::fit_origins_dir(dir, o.out) << "\n";
    return false;
  }
  if (!o.tables.empty() && !io::is_campaign_dir(dir))
    throw InputError("--tables '" + o.tables + "': only a campaign directory (holding campaign.json) has tables to write");
  const fs::path out = o.out.empty() ? fs::path(dir) / "params.json" : fs::path(o.out);
  if (fs::is_directory(out))
    throw InputError("--out '" + out.string() + "' is a directory: give the parameter file's name, e.g. " +
                     (out / "params.json").string());
  if (io::is_campaign_dir(dir)) {
    std::cout << io::fit_campaign_dir(dir, o.out, o.tables) << "\n";
    return false;
  }
  const io::SweepFit fit = io::fit_sweep_dir(o.sweep);
  io::write_params(out, fit.params);
  std::cout << io::sweep_fit_summary(fit.params, out) << "\n";
  for (const auto& f : fit.flags)
    std::cerr << "gouge fit: flagged: " << f.fit << " " << f.problem << ": " << f.detail << "\n";
  return !fit.flags.empty();
}

}  // namespace

void add_fit_command(CLI::App& app) {
  auto opts = std::make_shared<FitCliOptions>();
  CLI::App* cmd = app.add_subcommand("fit", "Fit the scaling laws and mu_ss(I) from a sweep directory into params.json");
  cmd->add_option("dir", opts->dir, "Sweep output directory (holding sweep.csv and cases/)")->required();
  cmd->add_option("--out", opts->out, "Parameter file to write (default DIR/params.json)");
  cmd->add_option("--steady", opts->sweep.steady,
                  "A `gouge dem run` directory (steady shear at one V) adding a mu_ss(I) point; repeatable");
  cmd->add_option("--tau", opts->sweep.tau,
                  "Relaxation behind a, b, h, c: mu_slow (default), mu_peak, H or mu; a table without its columns "
                  "(tau_slow, Dc_mu_slow, ...) is refused, naming the sources it has");
  cmd->add_option("--tables", opts->tables,
                  "A campaign's fit: the directory for analysis.json, cases.csv and scaling.csv (default DIR itself)");
  cmd->add_flag("--origins-as-layers", opts->origins_as_layers,
                "A sweep of branched velocity steps through the campaign analysis, each case's time origins as "
                "pseudo-layers (correlated: its errors understate); --out DIR gets analysis.json, cases.csv, "
                "scaling.csv and params.json");
  cmd->add_option("--errors", opts->sweep.errors,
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
