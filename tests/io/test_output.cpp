// SPDX-License-Identifier: MIT
// gouge::io's atomic outputs: files appear under their names only at commit, and a set that unwinds leaves none.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "gouge/io/errors.hpp"
#include "gouge/io/output.hpp"
#include "files.hpp"

namespace fs = std::filesystem;

using gouge::io::test::fresh_dir;
using gouge::io::test::text_of;

TEST_CASE("output: an OutputSet's files appear at commit, none before", "[io]") {
  const auto dir = fresh_dir("commit");
  {
    gouge::io::OutputSet out(dir);
    out.open("a.csv") << "x\n1\n";
    out.write_json("b.json", {{"k", 1}});
    CHECK_FALSE(fs::exists(dir / "a.csv"));
    CHECK(fs::exists(dir / ".a.csv.partial"));
    out.commit();
  }
  CHECK(text_of(dir / "a.csv") == "x\n1\n");
  CHECK(text_of(dir / "b.json") == "{\n  \"k\": 1\n}\n");
  CHECK_FALSE(fs::exists(dir / ".a.csv.partial"));
  fs::remove_all(dir);
}

TEST_CASE("output: an OutputSet that unwinds removes its partial files", "[io]") {
  const auto dir = fresh_dir("unwind");
  try {
    gouge::io::OutputSet out(dir);
    out.open("a.csv") << "x\n";
    throw std::runtime_error("a failure before commit");
  } catch (const std::runtime_error&) {
  }
  CHECK(fs::is_directory(dir));
  CHECK(fs::is_empty(dir));
  fs::remove_all(dir);
}

TEST_CASE("output: atomic_write replaces a file whole, read_file reads it back; an unusable path is an InputError", "[io]") {
  const auto dir = fresh_dir("atomic");
  gouge::io::atomic_write(dir / "f.txt", "one\n");
  gouge::io::atomic_write(dir / "f.txt", "two\n");
  CHECK(text_of(dir / "f.txt") == "two\n");
  gouge::io::atomic_write(dir / "bytes", std::string("a\0b\r\n", 5));
  CHECK(gouge::io::read_file(dir / "bytes") == std::string("a\0b\r\n", 5));  // every byte, as written
  CHECK(gouge::io::read_file(dir / "absent").empty());
  std::ofstream(dir / "plain") << "a file";
  CHECK_THROWS_AS(gouge::io::make_output_dir(dir / "plain"), gouge::io::InputError);
  CHECK_THROWS_AS(gouge::io::atomic_write(dir / "plain" / "g.txt", "x"), gouge::io::InputError);
  fs::remove_all(dir);
}

TEST_CASE("output: shortest decimals read back to the same double", "[io]") {
  CHECK(gouge::io::shortest(0.3) == "0.3");
  CHECK(gouge::io::shortest(1e-300) == "1e-300");
  CHECK(gouge::io::shortest(std::nan("")) == "nan");
  CHECK(std::stod(gouge::io::shortest(0.1 + 0.2)) == 0.1 + 0.2);
}
