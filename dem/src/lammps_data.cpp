// SPDX-License-Identifier: MIT
// A Simulation's state as a LAMMPS data file (atom_style sphere).
#include "gouge/dem/lammps_data.hpp"

#include <algorithm>
#include <numbers>

namespace gouge::dem {

void write_lammps_data(std::ostream& out, const Simulation& sim, std::string_view title) {
  const auto x = sim.positions();
  const auto v = sim.velocities();
  const auto w = sim.angular_velocities();
  const auto r = sim.radii();
  const std::size_t ng = sim.grains(), nb = sim.bottom_wall_grains(), nw = sim.wall_grains();
  const std::size_t nt = nw - nb, n = ng + nw;
  const Scene& s = sim.scene();
  const double m_top = s.wall_mass / static_cast<double>(nt);
  double z_lo = 1e300, z_hi = -1e300;
  for (std::size_t p = 0; p < n; ++p) {
    z_lo = std::min(z_lo, x[p].z() - r[p]);
    z_hi = std::max(z_hi, x[p].z() + r[p]);
  }
  const auto precision = out.precision(17);
  out << title << "\n\n"
      << n << " atoms\n3 atom types\n\n"
      << "0 " << s.L << " xlo xhi\n0 " << s.L << " ylo yhi\n"
      << z_lo - 1.0 << " " << z_hi + 1.0 << " zlo zhi\n\nAtoms # sphere\n\n";
  for (std::size_t p = 0; p < n; ++p) {
    const int type = p < ng ? 1 : (p < ng + nb ? 2 : 3);
    const double diam = 2.0 * r[p];
    const double mass = type == 3 ? m_top : s.m;
    const double density = mass / (std::numbers::pi / 6.0 * diam * diam * diam);
    out << p + 1 << ' ' << type << ' ' << diam << ' ' << density << ' ' << x[p].x() << ' ' << x[p].y() << ' '
        << x[p].z() << '\n';
  }
  out << "\nVelocities\n\n";
  for (std::size_t p = 0; p < n; ++p)
    out << p + 1 << ' ' << v[p].x() << ' ' << v[p].y() << ' ' << v[p].z() << ' ' << w[p].x() << ' ' << w[p].y()
        << ' ' << w[p].z() << '\n';
  out.precision(precision);
}

}  // namespace gouge::dem
