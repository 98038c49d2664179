// SPDX-License-Identifier: MIT
// `gouge dem export-lammps` / `gouge dem import-lammps`: hand a scene to LAMMPS (MPI domain decomposition, for layers
// too large for one machine) and read its output back (gouge::io's lammps_export.hpp over gouge::lammps).
#include <omp.h>

#include <iostream>
#include <memory>
#include <optional>

#include "commands.hpp"
#include "errors.hpp"
#include <gouge/io/lammps_export.hpp>
#include <gouge/io/output.hpp>

namespace gouge::cli {

namespace {

constexpr const char* export_help =
    "Prepare a scene with gouge (compress to P) and write a LAMMPS deck for its shear phase: DIR/in.gouge, "
    "DIR/data.gouge (the prepared packing), DIR/run.sh and DIR/README (the mpirun line), DIR/export.json. "
    "For layers too large for one machine: LAMMPS decomposes the domain over MPI ranks. A velocity-step "
    "scene ([step] keys) gets a deck that runs gouge dem step's protocol as successive steps on one layer "
    "(step.branch, step.ramp_tau and step.independent_seeds are refused; step.profile_bins is not exported) "
    "and records mu and H every step. The deck's contact law is LAMMPS's tangential linear_history: the scene "
    "must set contact.sliding_rule = linear_history (the paper's rule, the default, is refused). Contact-model "
    "differences: docs/lammps.md.";
constexpr const char* import_help =
    "Read the output of an exported deck (DIR/series.lammps, DIR/log.lammps, DIR/export.json) into gouge's "
    "series.csv layout (t,slip,V,mu,H,strain,step,contacts_per_particle,kinetic_energy) and a summary.json "
    "(mu_mean, H_mean with std and batch-means errors after run.transient_strain). For a velocity-step "
    "export: DIR/wait_R.lammps and DIR/record_R.lammps, binned as gouge dem step bins its own, into "
    "records.json, request.json and scene.toml (gouge dem step's layout): then `gouge dem step --refit DIR` "
    "writes step.csv, wait.csv and fit.json.";

struct ExportOptions {
  io::LammpsExportRequest request;
  std::optional<int> threads;
};

struct ImportOptions {
  std::string dir, out;
};

io::LammpsNotes notes(const char* command) {
  return [command](const std::string& note) { std::cerr << "gouge dem " << command << ": " << note << "\n"; };
}

void run_export(const ExportOptions& o) {
  if (o.threads && *o.threads > 0) omp_set_num_threads(*o.threads);
  const io::LammpsExport x = io::export_lammps(o.request, notes("export-lammps"));
  const std::string out = o.request.out.string();
  std::cout << "gouge dem export-lammps: " << x.grains << " grains + " << x.wall_grains << " wall grains, H0 = " << x.H0
            << ", " << x.total_steps
            << (x.realizations > 0 ? " steps (velocity step, " + std::to_string(x.realizations) + " realizations)"
                                   : std::string(" shear steps"))
            << " -> " << out << "\n  run: (cd " << out << " && " << x.lammps_command
            << ")\n  then: " << io::lammps_then_text(x.realizations > 0, out) << "\n";
}

void run_import(const ImportOptions& o) {
  const io::LammpsImport x = io::import_lammps(o.dir, o.out, notes("import-lammps"));
  if (x.step)
    std::cout << "gouge dem import-lammps: " << x.count << " realizations of the velocity step " << io::shortest(x.V1)
              << " -> " << io::shortest(x.V2) << " -> " << (x.out / "records.json").string()
              << "\n  then: gouge dem step --refit " << x.out.string() << "   # step.csv, fit.json\n";
  else
    std::cout << "gouge dem import-lammps: " << x.count << " samples -> " << (x.out / "series.csv").string()
              << "; mu_mean = " << x.mu_mean << ", H_mean = " << x.H_mean << "\n";
}

}  // namespace

void add_dem_lammps_commands(CLI::App& dem) {
  auto eo = std::make_shared<ExportOptions>();
  CLI::App& ex = *dem.add_subcommand("export-lammps", export_help);
  add_scene_options(ex, eo->request.scene, eo->request.overrides,
                    "scene file (TOML): a `gouge dem run` scene ([run] sets the shear length and sampling; profile "
                    "and snapshots are not exported) or a `gouge dem step` scene ([step] keys)");
  ex.add_option("--out", eo->request.out, "output directory")->required();
  ex.add_option("--threads", eo->threads, "OpenMP threads for gouge's preparation")->transform(thread_count());
  ex.add_option("--np", eo->request.np, "MPI ranks written into run.sh and README")->capture_default_str();
  ex.add_flag("--overwrite", eo->request.overwrite, "replace an export already in --out");
  ex.callback([eo] { with_errors("lammps", [&] { run_export(*eo); }); });

  auto io = std::make_shared<ImportOptions>();
  CLI::App& im = *dem.add_subcommand("import-lammps", import_help);
  im.add_option("dir", io->dir, "directory written by export-lammps, after the LAMMPS run")->required();
  im.add_option("--out", io->out, "where the imported files go (default: DIR)");
  im.callback([io] { with_errors("lammps", [&] { run_import(*io); }); });
}

}  // namespace gouge::cli
