// SPDX-License-Identifier: MIT
// Atomic output files.
#include "gouge/io/output.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <vector>

#include "gouge/io/errors.hpp"

namespace gouge::io {

namespace fs = std::filesystem;

namespace {

std::string reason(int err) { return err != 0 ? std::strerror(err) : "unknown I/O error"; }

[[noreturn]] void write_failed(const fs::path& path, const std::string& what, int err) {
  throw OutputError("writing '" + path.string() + "' failed (" + what + "): " + reason(err), path.string(), reason(err));
}

void fsync_dir(const fs::path& dir) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) write_failed(dir, "opening the directory to sync it", errno);
  const int rc = ::fsync(fd);
  const int err = errno;
  ::close(fd);
  if (rc != 0) write_failed(dir, "syncing the directory", err);
}

fs::path partial_name(const fs::path& path) {
  // Built with append, not operator+: GCC 12 at -O3 warns falsely (-Wrestrict) on the + chain.
  std::string name(".");
  name.append(path.filename().string()).append(".partial");
  return path.parent_path() / name;
}

// Opens tmp for writing (created or truncated); InputError if the path cannot take a file.
int open_partial(const fs::path& tmp, const fs::path& final_path) {
  std::error_code ec;
  if (fs::is_directory(final_path, ec))
    throw InputError("'" + final_path.string() + "' is a directory: a file of that name cannot be written there");
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw InputError("cannot write '" + final_path.string() + "' (as '" + tmp.string() + "'): " + reason(errno));
  return fd;
}

// Writes n bytes; returns 0 or the errno of the failing write.
int write_all(int fd, const char* p, std::size_t n) {
  while (n > 0) {
    const ssize_t w = ::write(fd, p, n);
    if (w < 0) {
      if (errno == EINTR) continue;
      return errno;
    }
    p += w;
    n -= static_cast<std::size_t>(w);
  }
  return 0;
}

// fsync and close fd; OutputError naming final_path on any failure.
void sync_close(int fd, const fs::path& final_path) {
  if (::fsync(fd) != 0) {
    const int err = errno;
    ::close(fd);
    write_failed(final_path, "syncing", err);
  }
  if (::close(fd) != 0) write_failed(final_path, "closing", errno);
}

void rename_into_place(const fs::path& tmp, const fs::path& final_path) {
  if (::rename(tmp.c_str(), final_path.c_str()) != 0) write_failed(final_path, "renaming it into place", errno);
}

// Removes a temporary file unless released: whatever leaves a scope early leaves no .partial behind.
struct RemoveUnlessReleased {
  fs::path path;
  bool armed = true;
  ~RemoveUnlessReleased() {
    std::error_code ec;
    if (armed) fs::remove(path, ec);
  }
};

}  // namespace

void make_output_dir(const fs::path& dir, const std::string& what) {
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
    throw InputError(what + " '" + dir.string() + "' exists and is not a directory");
  fs::create_directories(dir, ec);
  if (ec) throw InputError("cannot create " + what + " '" + dir.string() + "': " + ec.message());
}

void check_out_dir(const fs::path& dir) {
  std::error_code ec;
  if (fs::exists(dir, ec) && !fs::is_directory(dir, ec))
    throw InputError("--out '" + dir.string() + "' is not allowed: it exists and is not a directory");
  fs::create_directories(dir, ec);
  if (ec) throw InputError("--out '" + dir.string() + "' cannot be created: " + ec.message());
  if (::access(dir.c_str(), W_OK | X_OK) != 0)
    throw InputError("--out '" + dir.string() + "' is not writable: " + std::strerror(errno));
}

std::string read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

void atomic_write(const fs::path& path, const std::string& text) {
  const auto dir = path.parent_path().empty() ? fs::path(".") : path.parent_path();
  make_output_dir(dir, "the directory of");
  const auto tmp = partial_name(path);
  const int fd = open_partial(tmp, path);
  RemoveUnlessReleased guard{tmp};
  if (const int err = write_all(fd, text.data(), text.size()); err != 0) {
    ::close(fd);
    write_failed(path, "writing", err);
  }
  sync_close(fd, path);
  rename_into_place(tmp, path);
  guard.armed = false;
  fsync_dir(dir);
}

// One file of an OutputSet: a stream over a POSIX descriptor that keeps the first failing write's errno, so that
// the message of a full disk says so, whenever the buffer happened to be written.
class OutputFile : public std::streambuf {
 public:
  OutputFile(fs::path tmp, fs::path final_path)
      : tmp_(std::move(tmp)), final_(std::move(final_path)), fd_(open_partial(tmp_, final_)), buf_(1 << 16) {
    setp(buf_.data(), buf_.data() + buf_.size());
    os_.precision(17);
  }
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;
  ~OutputFile() override {
    if (fd_ >= 0) ::close(fd_);
  }
  std::ostream& stream() { return os_; }
  const fs::path& partial() const { return tmp_; }
  // Writes out what is buffered, fsyncs and closes; OutputError on any failure.
  void finish() {
    os_.flush();
    drain();
    if (error_ != 0) write_failed(final_, "writing", error_);
    if (!os_) write_failed(final_, "formatting", 0);
    const int fd = fd_;
    fd_ = -1;
    sync_close(fd, final_);
  }
  void rename() { rename_into_place(tmp_, final_); }

 protected:
  int_type overflow(int_type ch) override {
    if (!drain()) return traits_type::eof();
    if (!traits_type::eq_int_type(ch, traits_type::eof())) {
      *pptr() = traits_type::to_char_type(ch);
      pbump(1);
    }
    return traits_type::not_eof(ch);
  }
  int sync() override { return drain() ? 0 : -1; }

 private:
  bool drain() {
    if (error_ == 0) error_ = write_all(fd_, pbase(), static_cast<std::size_t>(pptr() - pbase()));
    setp(buf_.data(), buf_.data() + buf_.size());
    return error_ == 0;
  }
  fs::path tmp_, final_;
  int fd_;
  int error_ = 0;
  std::vector<char> buf_;
  std::ostream os_{this};
};

OutputSet::OutputSet(fs::path dir) : dir_(std::move(dir)) {}

OutputSet::~OutputSet() {
  if (committed_) return;
  std::error_code ec;
  for (auto& [name, file] : files_) {
    const fs::path tmp = file->partial();
    file.reset();
    fs::remove(tmp, ec);
  }
}

std::ostream& OutputSet::open(const std::string& name) {
  make_output_dir(dir_);
  auto file = std::make_unique<OutputFile>(partial_name(dir_ / name), dir_ / name);
  auto& ref = file->stream();
  files_[name] = std::move(file);
  return ref;
}

void OutputSet::write_json(const std::string& name, const nlohmann::json& value) { open(name) << value.dump(2) << "\n"; }

void OutputSet::commit() {
  // Every file complete on disk before any is renamed: a failed write leaves none of the set in place.
  for (auto& [name, file] : files_) file->finish();
  for (auto& [name, file] : files_) file->rename();
  if (!files_.empty()) fsync_dir(dir_);
  committed_ = true;
}

}  // namespace gouge::io
