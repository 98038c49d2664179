// SPDX-License-Identifier: MIT
// The text of a shear run's outputs (see shear_output.hpp).
#include "gouge/experiments/shear_output.hpp"

#include <charconv>
#include <cmath>

namespace gouge::experiments {

std::string shortest_text(double v) {
  if (std::isnan(v)) return "nan";
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string series_header() { return "t,slip,V,mu,H,strain,step,contacts_per_particle,kinetic_energy\n"; }

std::string series_row(const dem::Simulation& sim, double t, std::int64_t step, double H0) {
  const auto f = shortest_text;
  const double slip = sim.slip();
  std::string r;
  r.reserve(200);
  r += f(t) + ',' + f(slip) + ',' + f(sim.wall_velocity()) + ',' + f(sim.mu()) + ',' + f(sim.thickness()) + ',' +
       f(slip / H0) + ',' + std::to_string(step) + ',' + f(sim.contacts_per_particle()) + ',' + f(sim.kinetic_energy()) +
       '\n';
  return r;
}

std::string profile_header() { return "t,slip,z,vx,n\n"; }

std::string profile_rows(const VelocityProfile& p, double t, double slip) {
  std::string out;
  const std::string head = shortest_text(t) + ',' + shortest_text(slip) + ',';
  for (std::size_t b = 0; b < p.vx.size(); ++b)
    out += head + shortest_text(p.z[b]) + ',' + shortest_text(p.vx[b]) + ',' + std::to_string(p.count[b]) + '\n';
  return out;
}

void write_vtk(std::ostream& os, const Snapshot& s) {
  const std::size_t n = s.x.size();
  const auto &x = s.x, &v = s.v, &w = s.w;
  const auto old = os.precision(9);
  os << "# vtk DataFile Version 3.0\n"
     << "gouge dem snapshot t=" << shortest_text(s.t) << " slip=" << shortest_text(s.slip) << " H=" << shortest_text(s.H)
     << " L=" << shortest_text(s.L) << "\nASCII\nDATASET POLYDATA\nPOINTS " << n << " double\n";
  for (std::size_t p = 0; p < n; ++p) os << x[p].x() << ' ' << x[p].y() << ' ' << x[p].z() << '\n';
  os << "VERTICES " << n << ' ' << 2 * n << '\n';
  for (std::size_t p = 0; p < n; ++p) os << "1 " << p << '\n';
  os << "POINT_DATA " << n << "\nSCALARS radius double 1\nLOOKUP_TABLE default\n";
  for (std::size_t p = 0; p < n; ++p) os << s.r[p] << '\n';
  os << "SCALARS type int 1\nLOOKUP_TABLE default\n";
  for (std::size_t p = 0; p < n; ++p) os << static_cast<int>(s.kind[p]) << '\n';
  os << "VECTORS velocity double\n";
  for (std::size_t p = 0; p < n; ++p) os << v[p].x() << ' ' << v[p].y() << ' ' << v[p].z() << '\n';
  os << "VECTORS angular_velocity double\n";
  for (std::size_t p = 0; p < n; ++p) os << w[p].x() << ' ' << w[p].y() << ' ' << w[p].z() << '\n';
  os.precision(old);
}

void write_xyz(std::ostream& os, const Snapshot& s) {
  const std::size_t n = s.x.size();
  const auto &x = s.x, &v = s.v, &w = s.w;
  const double L = s.L;
  const double Lz = s.top_wall_z + 1.0;  // the cell spans the walls: a visual box, not periodic in z
  const auto old = os.precision(9);
  os << n << "\nLattice=\"" << L << " 0 0 0 " << L << " 0 0 0 " << Lz << "\" pbc=\"T T F\" "
     << "Properties=species:S:1:pos:R:3:velo:R:3:omega:R:3:radius:R:1 Time=" << shortest_text(s.t)
     << " slip=" << shortest_text(s.slip) << " H=" << shortest_text(s.H) << "\n";
  for (std::size_t p = 0; p < n; ++p)
    os << "GBT"[static_cast<int>(s.kind[p])] << ' ' << x[p].x() << ' ' << x[p].y() << ' ' << x[p].z() << ' ' << v[p].x()
       << ' ' << v[p].y() << ' ' << v[p].z() << ' ' << w[p].x() << ' ' << w[p].y() << ' ' << w[p].z() << ' ' << s.r[p]
       << '\n';
  os.precision(old);
}

}  // namespace gouge::experiments
