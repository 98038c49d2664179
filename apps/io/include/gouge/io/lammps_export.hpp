// SPDX-License-Identifier: MIT
// The files of a scene handed to LAMMPS (`gouge dem export-lammps`, `import-lammps`): a directory with the deck,
// the data file of the packing gouge prepared, run.sh, README and export.json (the manifest: scene, counts,
// provenance), and LAMMPS's output of such a directory read back into gouge's series.csv + summary.json or, for a
// velocity step, gouge dem step's records.json + request.json + scene.toml (then `gouge dem step --refit`).
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace gouge::io {

inline constexpr const char* lammps_export_file_name = "export.json";

// Notes and warnings for the user ("note: ...", "warning: ..."), handed over as they arise.
using LammpsNotes = std::function<void(const std::string&)>;

struct LammpsExportRequest {
  std::string scene;                   // the scene file; "" for every key at its default
  std::vector<std::string> overrides;  // --set KEY=VALUE
  std::filesystem::path out;           // the directory to write
  int np = 1;                          // MPI ranks of the mpirun line in run.sh and README, >= 1
  bool overwrite = false;              // replace an export already in out
};

struct LammpsExport {
  std::size_t grains = 0, wall_grains = 0;
  double H0 = 0.0;               // prepared thickness [d]
  std::int64_t total_steps = 0;  // shear steps, or every step of a velocity step
  int realizations = 0;          // of a velocity step ([step] keys); 0 for a shear
  std::string lammps_command;    // run in out: lammps::run_command(np)
};

// Reads the scene (a velocity step when it has [step] keys), refuses what a deck does not run (InputError naming
// the key), prepares the layer (experiments::prepare; dem::PhysicsFailure "DEM preparation blew up: ..."), writes
// the directory atomically and removes what an earlier import or run left there. OpenMP threads: the caller's.
LammpsExport export_lammps(const LammpsExportRequest& request, const LammpsNotes& notes = {});

// What to run in dir after LAMMPS: the import, and for a velocity step the refit.
[[nodiscard]] std::string lammps_then_text(bool step, const std::string& dir);

struct LammpsImport {
  bool step = false;            // a velocity step: records.json; else a shear: series.csv and summary.json
  std::size_t count = 0;        // realizations, or samples
  double V1 = 0.0, V2 = 0.0;    // of a velocity step
  std::string mu_mean, H_mean;  // of a shear: the steady means as summary.json has them ("null" without samples)
  std::filesystem::path out;    // where records.json, or series.csv, was written
};

// Reads dir (export.json, log.lammps, series.lammps or wait_R/record_R.lammps) and writes into out (dir when
// empty). A missing, malformed or cut-short file is an InputError naming it; a non-finite value in the series is a
// dem::PhysicsFailure (the run blew up).
LammpsImport import_lammps(const std::filesystem::path& dir, const std::filesystem::path& out,
                           const LammpsNotes& notes = {});

}  // namespace gouge::io
