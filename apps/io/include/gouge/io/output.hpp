// SPDX-License-Identifier: MIT
// Output files that appear only when complete: written under a temporary name, renamed at commit.
#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <ostream>
#include <string>

#include <gouge/experiments/shear_output.hpp>
#include <nlohmann/json.hpp>

namespace gouge::io {

// The shortest decimal that reads back to the same double (0.3, not 0.29999999999999999; "nan" for NaN): every
// number gouge writes into a CSV or shows in a message (one definition, gouge::experiments').
inline std::string shortest(double v) { return experiments::shortest_text(v); }

// The two ways an output path fails, with the path and the OS's reason:
//  - it cannot be an output at all (an existing file where a directory is wanted, a directory where a file is
//    wanted, a directory that cannot be created, a file that cannot be opened): InputError, exit 2;
//  - writing, syncing or renaming fails once the file is open (a full disk, an I/O error): OutputError (the CLI's
//    exit 3).
// Neither leaves a temporary file behind.

// Creates dir (and its parents) for output; InputError naming what = dir and the reason if it cannot.
void make_output_dir(const std::filesystem::path& dir, const std::string& what = "output directory");

// --out DIR checked (and created) before a run: an existing non-directory, or a directory that cannot be created
// or written, is an InputError with the path and the system's reason.
void check_out_dir(const std::filesystem::path& dir);

// The bytes of the file at path, "" if it cannot be opened (for files a caller has checked or written).
[[nodiscard]] std::string read_file(const std::filesystem::path& path);

// Writes text to path atomically: a temporary file beside it, flushed with fsync, then renamed over
// path (and the directory fsynced), so a reader or a killed run never sees a partial file. On any failure
// the temporary file is removed.
void atomic_write(const std::filesystem::path& path, const std::string& text);

class OutputFile;

// The set of files one command writes into its output directory. Files are streamed to
// "DIR/.NAME.partial" and renamed to "DIR/NAME" only by commit(); if the command fails (an
// exception unwinds past the OutputSet), the partial files are removed and nothing is left that
// looks complete. The directory is created on the first open().
class OutputSet {
 public:
  explicit OutputSet(std::filesystem::path dir);
  OutputSet(const OutputSet&) = delete;
  OutputSet& operator=(const OutputSet&) = delete;
  ~OutputSet();

  std::ostream& open(const std::string& name);
  void write_json(const std::string& name, const nlohmann::json& value);
  // Flushes, fsyncs and renames every open file into place.
  void commit();
  [[nodiscard]] const std::filesystem::path& dir() const { return dir_; }
  [[nodiscard]] std::filesystem::path final_path(const std::string& name) const { return dir_ / name; }

 private:
  std::filesystem::path dir_;
  std::map<std::string, std::unique_ptr<OutputFile>> files_;
  bool committed_ = false;
};

}  // namespace gouge::io
