// SPDX-License-Identifier: MIT
// gouge::io's progress line of a DEM run: written only when enabled, the first line at once, ended by finish.
#include <catch2/catch.hpp>

#include <sstream>

#include "gouge/io/run_progress.hpp"

TEST_CASE("run progress: a line only when enabled, ended by finish", "[io]") {
  gouge::experiments::PrepareStatus s;
  s.time = 10.0;
  s.max_time = 300.0;
  s.pressure_ratio = 0.9;
  s.needed_windows = 2;
  std::ostringstream off_text;
  gouge::io::RunProgress off(false, off_text);
  off.prepare(s);
  off.finish();
  CHECK_FALSE(off.enabled());
  CHECK(off_text.str().empty());
  std::ostringstream on_text;
  gouge::io::RunProgress on(true, on_text);
  on.prepare(s);  // the first line at once
  on.finish();
  CHECK(on_text.str() == "\r preparing: t 10/300  F_z/(P L^2) 0.9000  KE/P 0  settled windows 0/3   \n");
  on.finish();  // nothing more to end
  CHECK(on_text.str().back() == '\n');
  CHECK(on_text.str().find('\n') == on_text.str().size() - 1);
}
