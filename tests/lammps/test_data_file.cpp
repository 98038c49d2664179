// SPDX-License-Identifier: MIT
// The LAMMPS data file: a tiny layer written and read back is the same state, number for number.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <sstream>

#include "gouge/experiments/prepare.hpp"
#include "gouge/lammps/data_file.hpp"
#include "gouge/lammps/errors.hpp"
#include "tiny_layer.hpp"

using namespace gouge;

TEST_CASE("data file round trip: every atom's type, size, mass, position and velocities", "[lammps]") {
  dem::Simulation sim(experiments::test::tiny_scene());
  experiments::prepare(sim);
  sim.step(50);  // sheared: grains moving and spinning, so the Velocities section is not all zeros
  std::stringstream file;
  lammps::write_data(file, sim, "tiny layer");
  const lammps::DataFile d = lammps::read_data(file);

  const std::size_t ng = sim.grains(), nb = sim.bottom_wall_grains(), n = ng + sim.wall_grains();
  const dem::Scene& s = sim.scene();
  CHECK(d.title == "tiny layer");
  CHECK(d.atom_types == 3);
  REQUIRE(d.atoms.size() == n);
  CHECK(d.xlo == 0.0);
  CHECK(d.xhi == s.L);
  CHECK(d.yhi == s.L);
  const auto x = sim.positions(), v = sim.velocities(), w = sim.angular_velocities();
  const auto r = sim.radii();
  const double m_top = s.wall_mass / static_cast<double>(n - ng - nb);
  double w_max = 0.0;
  for (std::size_t p = 0; p < n; ++p) {
    const lammps::DataFile::Atom& a = d.atoms[p];
    CHECK(a.id == static_cast<std::int64_t>(p + 1));
    CHECK(a.type == (p < ng ? 1 : p < ng + nb ? 2 : 3));
    CHECK(a.diameter == 2.0 * r[p]);  // 17 significant digits read back as the same double
    CHECK(a.x == x[p]);
    CHECK(a.v == v[p]);
    CHECK(a.w == w[p]);
    const double mass = a.density * std::numbers::pi / 6.0 * std::pow(a.diameter, 3);
    CHECK(mass == Approx(a.type == 3 ? m_top : s.m).epsilon(1e-14));
    CHECK(d.zlo <= x[p].z() - r[p] - 1.0 + 1e-12);
    CHECK(d.zhi >= x[p].z() + r[p] + 1.0 - 1e-12);
    w_max = std::max(w_max, a.w.norm());
  }
  CHECK(w_max > 0.0);
}

TEST_CASE("a malformed data file names its line", "[lammps]") {
  std::istringstream bad("title\n\n2 atoms\n3 atom types\n\nAtoms # sphere\n\n1 1 1.0 1.9 0 0 0\n2 1 1.0\n");
  try {
    (void)lammps::read_data(bad);
    FAIL("no DataFileError");
  } catch (const lammps::DataFileError& e) {
    CHECK(e.line == 9);
    CHECK_THAT(e.what(), Catch::Contains("Atoms"));
  }
  std::istringstream short_file("title\n\n3 atoms\n\nAtoms # sphere\n\n1 1 1.0 1.9 0 0 0\n");
  CHECK_THROWS_WITH(lammps::read_data(short_file), Catch::Contains("3 atoms") && Catch::Contains("has 1"));
}
