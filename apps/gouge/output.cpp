// SPDX-License-Identifier: MIT
// Atomic output files.
#include "output.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

namespace gouge::cli {

namespace {

void fsync_path(const std::filesystem::path& path, bool directory) {
  const int fd = ::open(path.c_str(), directory ? O_RDONLY | O_DIRECTORY : O_RDONLY);
  if (fd < 0) throw std::runtime_error("cannot open '" + path.string() + "' to sync: " + std::strerror(errno));
  const int rc = ::fsync(fd);
  ::close(fd);
  if (rc != 0) throw std::runtime_error("cannot sync '" + path.string() + "': " + std::strerror(errno));
}

std::filesystem::path partial_name(const std::filesystem::path& path) {
  // Built with append, not operator+: GCC 12 at -O3 warns falsely (-Wrestrict) on the + chain.
  std::string name(".");
  name.append(path.filename().string()).append(".partial");
  return path.parent_path() / name;
}

}  // namespace

bool progress_on_terminal() {
  const char* ci = std::getenv("CI");
  return ::isatty(STDERR_FILENO) == 1 && (ci == nullptr || *ci == '\0');
}

void atomic_write(const std::filesystem::path& path, const std::string& text) {
  const auto dir = path.parent_path().empty() ? std::filesystem::path(".") : path.parent_path();
  std::filesystem::create_directories(dir);
  const auto tmp = partial_name(path);
  {
    std::ofstream os(tmp, std::ios::binary | std::ios::trunc);
    if (!os) throw std::runtime_error("cannot write '" + tmp.string() + "'");
    os.write(text.data(), static_cast<std::streamsize>(text.size()));
    os.flush();
    if (!os) throw std::runtime_error("writing '" + tmp.string() + "' failed");
  }
  fsync_path(tmp, false);
  std::filesystem::rename(tmp, path);
  fsync_path(dir, true);
}

OutputSet::OutputSet(std::filesystem::path dir) : dir_(std::move(dir)) {}

OutputSet::~OutputSet() {
  if (committed_) return;
  std::error_code ec;
  for (auto& [name, file] : files_) {
    file->close();
    std::filesystem::remove(partial_name(dir_ / name), ec);
  }
}

std::ofstream& OutputSet::open(const std::string& name) {
  std::filesystem::create_directories(dir_);
  auto file = std::make_unique<std::ofstream>(partial_name(dir_ / name), std::ios::trunc);
  if (!*file) throw std::runtime_error("cannot write into output directory '" + dir_.string() + "'");
  file->precision(17);
  auto& ref = *file;
  files_[name] = std::move(file);
  return ref;
}

void OutputSet::write_json(const std::string& name, const nlohmann::json& value) { open(name) << value.dump(2) << "\n"; }

void OutputSet::commit() {
  for (auto& [name, file] : files_) {
    file->flush();
    if (!*file) throw std::runtime_error("writing '" + (dir_ / name).string() + "' failed");
    file->close();
    fsync_path(partial_name(dir_ / name), false);
    std::filesystem::rename(partial_name(dir_ / name), dir_ / name);
  }
  if (!files_.empty()) fsync_path(dir_, true);
  committed_ = true;
}

}  // namespace gouge::cli
