// SPDX-License-Identifier: MIT
// A Simulation's state as a LAMMPS data file (atom_style sphere), and its reader.
#include "gouge/lammps/data_file.hpp"

#include <algorithm>
#include <numbers>
#include <sstream>
#include <unordered_map>

#include "gouge/lammps/errors.hpp"

namespace gouge::lammps {

void write_data(std::ostream& out, const dem::Simulation& sim, std::string_view title) {
  const auto x = sim.positions();
  const auto v = sim.velocities();
  const auto w = sim.angular_velocities();
  const auto r = sim.radii();
  const std::size_t ng = sim.grains(), nb = sim.bottom_wall_grains(), nw = sim.wall_grains();
  const std::size_t nt = nw - nb, n = ng + nw;
  const dem::Scene& s = sim.scene();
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
    out << p + 1 << ' ' << type << ' ' << diam << ' ' << density << ' ' << x[p].x() << ' ' << x[p].y() << ' ' << x[p].z()
        << '\n';
  }
  out << "\nVelocities\n\n";
  for (std::size_t p = 0; p < n; ++p)
    out << p + 1 << ' ' << v[p].x() << ' ' << v[p].y() << ' ' << v[p].z() << ' ' << w[p].x() << ' ' << w[p].y() << ' '
        << w[p].z() << '\n';
  out.precision(precision);
}

namespace {

// The line without its comment (from '#') and surrounding blanks.
std::string strip(const std::string& line) {
  std::string s = line.substr(0, line.find('#'));
  const auto a = s.find_first_not_of(" \t\r");
  if (a == std::string::npos) return {};
  return s.substr(a, s.find_last_not_of(" \t\r") - a + 1);
}

// Exactly n numbers on the line, or DataFileError.
template <class... T>
void parse(const std::string& text, std::size_t line_no, const char* what, T&... values) {
  std::istringstream ls(text);
  (ls >> ... >> values);
  std::string rest;
  if (!ls || (ls >> rest)) throw DataFileError(line_no, std::string("malformed ") + what + " line '" + text + "'");
}

}  // namespace

DataFile read_data(std::istream& in) {
  DataFile d;
  std::string line;
  std::size_t line_no = 0;
  std::int64_t atoms = -1;
  enum class Section { header, atoms, velocities } section = Section::header;
  std::unordered_map<std::int64_t, std::size_t> index;
  std::size_t velocities = 0;
  if (std::getline(in, line)) {
    ++line_no;
    d.title = line;
  }
  while (std::getline(in, line)) {
    ++line_no;
    const std::string s = strip(line);
    if (s.empty()) continue;
    if (line.rfind("Atoms", 0) == 0) {
      if (line.find("sphere") == std::string::npos && line.find('#') != std::string::npos)
        throw DataFileError(line_no, "the Atoms section is not atom_style sphere: '" + line + "'");
      section = Section::atoms;
      continue;
    }
    if (s == "Velocities") {
      section = Section::velocities;
      continue;
    }
    if (section == Section::header) {
      std::istringstream ls(s);
      std::vector<std::string> tok;
      for (std::string t; ls >> t;) tok.push_back(t);
      try {
        if (tok.size() == 2 && tok[1] == "atoms")
          atoms = std::stoll(tok[0]);
        else if (tok.size() == 3 && tok[1] == "atom" && tok[2] == "types")
          d.atom_types = std::stoi(tok[0]);
        else if (tok.size() == 4 && tok[2] == "xlo")
          d.xlo = std::stod(tok[0]), d.xhi = std::stod(tok[1]);
        else if (tok.size() == 4 && tok[2] == "ylo")
          d.ylo = std::stod(tok[0]), d.yhi = std::stod(tok[1]);
        else if (tok.size() == 4 && tok[2] == "zlo")
          d.zlo = std::stod(tok[0]), d.zhi = std::stod(tok[1]);
        else
          throw DataFileError(line_no, "header line '" + s +
                                           "' is not known here (allowed: N atoms, N atom types, "
                                           "LO HI xlo xhi | ylo yhi | zlo zhi)");
      } catch (const std::logic_error&) {
        throw DataFileError(line_no, "malformed header line '" + s + "'");
      }
    } else if (section == Section::atoms) {
      DataFile::Atom a;
      double x = 0, y = 0, z = 0;
      parse(s, line_no, "Atoms", a.id, a.type, a.diameter, a.density, x, y, z);
      a.x = {x, y, z};
      if (!index.emplace(a.id, d.atoms.size()).second)
        throw DataFileError(line_no, "atom id " + std::to_string(a.id) + " appears twice");
      d.atoms.push_back(a);
    } else {
      std::int64_t id = 0;
      double vx = 0, vy = 0, vz = 0, wx = 0, wy = 0, wz = 0;
      parse(s, line_no, "Velocities", id, vx, vy, vz, wx, wy, wz);
      const auto it = index.find(id);
      if (it == index.end())
        throw DataFileError(line_no, "a velocity for atom id " + std::to_string(id) + ", which has no Atoms line");
      d.atoms[it->second].v = {vx, vy, vz};
      d.atoms[it->second].w = {wx, wy, wz};
      ++velocities;
    }
  }
  if (atoms < 0) throw DataFileError(0, "no 'N atoms' line in the header");
  if (static_cast<std::int64_t>(d.atoms.size()) != atoms)
    throw DataFileError(
        0, "the header says " + std::to_string(atoms) + " atoms, the Atoms section has " + std::to_string(d.atoms.size()));
  if (velocities != 0 && velocities != d.atoms.size())
    throw DataFileError(0, "the Velocities section has " + std::to_string(velocities) + " lines for " +
                               std::to_string(d.atoms.size()) + " atoms");
  return d;
}

}  // namespace gouge::lammps
