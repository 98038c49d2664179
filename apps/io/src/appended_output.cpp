// SPDX-License-Identifier: MIT
// The files a shear run appends to (see appended_output.hpp).
#include "gouge/io/appended_output.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <optional>
#include <string>

#include "gouge/io/errors.hpp"

namespace gouge::io {

namespace fs = std::filesystem;

std::ofstream open_appended(const fs::path& path, const experiments::AppendedOutput* resumed) {
  if (resumed != nullptr) {
    std::optional<std::ifstream> in;
    if (fs::is_regular_file(path)) in.emplace(path, std::ios::binary);
    try {
      experiments::verify_output(in ? &*in : nullptr, *resumed, path.string());
    } catch (const experiments::OutputMismatch& e) {
      throw InputError(std::string("--resume refused: ") + e.what());
    }
    std::error_code ec;
    fs::resize_file(path, resumed->bytes, ec);  // drops what was written after the checkpoint
    if (ec) throw OutputError("cannot truncate '" + path.string() + "': " + ec.message(), path.string(), ec.message());
  }
  std::ofstream out(path, std::ios::binary | (resumed != nullptr ? std::ios::app : std::ios::trunc));
  if (!out) {
    const std::string why = std::strerror(errno);
    throw OutputError("cannot write '" + path.string() + "': " + why, path.string(), why);
  }
  return out;
}

void sync_file(const fs::path& path) {
  const int fd = ::open(path.c_str(), O_RDONLY);
  if (fd < 0 || ::fsync(fd) != 0) {
    const std::string why = std::strerror(errno);
    if (fd >= 0) ::close(fd);
    throw OutputError("cannot sync '" + path.string() + "': " + why, path.string(), why);
  }
  ::close(fd);
}

}  // namespace gouge::io
