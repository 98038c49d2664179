// SPDX-License-Identifier: MIT
// The files a shear run appends to (series.csv, profile.csv): opened fresh, or for a resume checked against what
// the checkpoint recorded and truncated back to it; and their fsync before a checkpoint records their length.
#pragma once

#include <filesystem>
#include <fstream>

#include "gouge/experiments/shear_run.hpp"

namespace gouge::io {

// Fresh (resumed == nullptr): created empty. Resumed: checked with experiments::verify_output (a mismatch is an
// InputError "--resume refused: ..." naming the file) and truncated to resumed->bytes, then opened for appending.
// A file that cannot be truncated or opened is an OutputError with the path and the OS's reason.
[[nodiscard]] std::ofstream open_appended(const std::filesystem::path& path, const experiments::AppendedOutput* resumed);

// fsync of a file written through a stream that has been flushed; OutputError with the path and the reason.
void sync_file(const std::filesystem::path& path);

}  // namespace gouge::io
