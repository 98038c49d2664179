// SPDX-License-Identifier: MIT
// gouge::io's appended files of a shear run: opened fresh or, for a resume, checked against the checkpoint's
// record and cut back to it.
#include <catch2/catch.hpp>

#include <zlib.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "gouge/io/appended_output.hpp"
#include "gouge/io/errors.hpp"

namespace fs = std::filesystem;

namespace {

std::string text_of(const fs::path& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace

TEST_CASE("appended output: fresh, resumed and refused", "[io]") {
  const auto dir = fs::temp_directory_path() / "gouge_test_io_appended";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const auto file = dir / "series.csv";
  {
    std::ofstream out = gouge::io::open_appended(file, nullptr);
    out << "a,b\n1,2\n";
  }
  gouge::io::sync_file(file);
  const std::string kept = "a,b\n";
  const gouge::experiments::AppendedOutput recorded{
      kept.size(),
      static_cast<std::uint32_t>(crc32(0, reinterpret_cast<const Bytef*>(kept.data()), static_cast<uInt>(kept.size())))};
  {
    std::ofstream out = gouge::io::open_appended(file, &recorded);  // drops "1,2\n", written after the checkpoint
    out << "3,4\n";
  }
  CHECK(text_of(file) == "a,b\n3,4\n");
  const gouge::experiments::AppendedOutput other{kept.size(), recorded.crc ^ 1u};
  CHECK_THROWS_AS(gouge::io::open_appended(file, &other), gouge::io::InputError);
  CHECK_THROWS_WITH(gouge::io::open_appended(file, &other), Catch::StartsWith("--resume refused: "));
  CHECK(text_of(file) == "a,b\n3,4\n");  // a refused resume leaves the file as it was
  CHECK_THROWS_AS(gouge::io::open_appended(dir / "no" / "such.csv", nullptr), gouge::io::OutputError);
  CHECK_THROWS_AS(gouge::io::sync_file(dir / "missing.csv"), gouge::io::OutputError);
  fs::remove_all(dir);
}
