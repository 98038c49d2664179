// SPDX-License-Identifier: MIT
// gouge.dem: the DEM Scene (every field), and a Simulation to build from it, prepare, step and read (mu, H,
// positions, velocities, contacts) -- for exploring; production runs are `gouge dem run|step|sweep`.
#include <pybind11/stl.h>

#include <sstream>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "gouge/dem/scene.hpp"
#include "gouge/dem/simulation.hpp"
#include "gouge/experiments/prepare.hpp"

namespace gouge::python {

namespace dm = gouge::dem;

namespace {

// An n x 3 array of vectors.
py::array_t<double> vectors(std::span<const Eigen::Vector3d> v) {
  py::array_t<double> out({static_cast<py::ssize_t>(v.size()), py::ssize_t{3}});
  auto a = out.mutable_unchecked<2>();
  for (std::size_t i = 0; i < v.size(); ++i)
    for (int k = 0; k < 3; ++k) a(static_cast<py::ssize_t>(i), k) = v[i][k];
  return out;
}

std::vector<Eigen::Vector3d> from_vectors(const Array& a, const char* field, std::size_t n) {
  if (a.size() == 0 && n > 0) return {};
  if (a.ndim() != 2 || a.shape(1) != 3 || static_cast<std::size_t>(a.shape(0)) != n)
    invalid(field, "an array of shape (" + std::to_string(a.ndim() > 0 ? a.shape(0) : 0) + ", ...)",
            "shape (" + std::to_string(n) + ", 3), one row per grain", "GrainState");
  std::vector<Eigen::Vector3d> out(n);
  auto r = a.unchecked<2>();
  for (std::size_t i = 0; i < n; ++i) out[i] = {r(i, 0), r(i, 1), r(i, 2)};
  return out;
}

// The wall series recorded by run(): one row every `every` steps and after the last.
py::dict run_series(dm::Simulation& sim, std::int64_t n, std::int64_t every) {
  std::vector<double> step, time, slip, mu, H, fx, fz, ke;
  {
    py::gil_scoped_release release;
    sim.run(
        n,
        [&](const dm::Simulation& s) {
          step.push_back(static_cast<double>(s.steps()));
          time.push_back(s.time());
          slip.push_back(s.slip());
          mu.push_back(s.mu());
          H.push_back(s.thickness());
          fx.push_back(s.wall_force_x());
          fz.push_back(s.wall_force_z());
          ke.push_back(s.kinetic_energy());
        },
        every);
  }
  return py::dict(py::arg("step") = to_numpy(step), py::arg("time") = to_numpy(time), py::arg("slip") = to_numpy(slip),
                  py::arg("mu") = to_numpy(mu), py::arg("H") = to_numpy(H), py::arg("wall_force_x") = to_numpy(fx),
                  py::arg("wall_force_z") = to_numpy(fz), py::arg("kinetic_energy") = to_numpy(ke));
}

}  // namespace

void bind_dem(py::module_& m) {
  py::enum_<dm::SlidingRule>(m, "SlidingRule", "The tangential spring at the Coulomb limit.")
      .value("paper", dm::SlidingRule::paper)
      .value("linear_history", dm::SlidingRule::linear_history);

  py::class_<dm::Scene> scene(m, "Scene",
                              "Every parameter of a DEM shear run, dimensionless with d = k = m = 1 (Hatano 2009, "
                              "Model). Scene(**fields) sets fields by name; validate() checks them all.");
  scene.def(py::init([](const py::kwargs& kw) { return from_kwargs<dm::Scene>(kw, "Scene"); }))
      .def_readwrite("L", &dm::Scene::L, "box edge in x and y (periodic) [d], >= 3")
      .def_readwrite("H", &dm::Scene::H, "target thickness that sets n_grains [d], > 0")
      .def_readwrite("n_grains", &dm::Scene::n_grains, "gouge grains (half 0.7 d, half 1.0 d); 0 = from H")
      .def_readwrite("packing_fraction", &dm::Scene::packing_fraction, "to derive n_grains from H, (0, 0.74]")
      .def_readwrite("walls", &dm::Scene::walls, "False: no walls, open in z")
      .def_readwrite("P", &dm::Scene::P, "normal pressure on the top wall [k/d], > 0")
      .def_readwrite("V", &dm::Scene::V, "top-wall x velocity during shear [d sqrt(k/m)]")
      .def_readwrite("wall_mass", &dm::Scene::wall_mass, "top-wall mass M [m], > 0")
      .def_readwrite("k", &dm::Scene::k, "normal spring stiffness [k], > 0")
      .def_readwrite("k_t", &dm::Scene::k_t, "tangential spring stiffness [k], >= 0")
      .def_readwrite("mu_e", &dm::Scene::mu_e, "grain Coulomb friction, >= 0")
      .def_readwrite("zeta", &dm::Scene::zeta, "normal viscous damping [sqrt(k m)], >= 0")
      .def_readwrite("m", &dm::Scene::m, "grain mass [m], > 0")
      .def_readwrite("sliding_rule", &dm::Scene::sliding_rule, "SlidingRule.paper or SlidingRule.linear_history")
      .def_readwrite("dt", &dm::Scene::dt, "time step [sqrt(m/k)], (0, 0.2]")
      .def_readwrite("skin", &dm::Scene::skin, "Verlet-list skin [d]")
      .def_readwrite("seed", &dm::Scene::seed, "seed of the insertion and wall RNG")
      .def_readwrite("max_overlap", &dm::Scene::max_overlap, "overlap beyond max_overlap d raises PhysicsFailure")
      .def_readwrite("wall_jitter", &dm::Scene::wall_jitter, "random z offset of wall grains [d], [0, 0.5)")
      .def_readwrite("insert_packing_fraction", &dm::Scene::insert_packing_fraction, "loose insertion, (0, 0.4]")
      .def_readwrite("prepare_max_time", &dm::Scene::prepare_max_time, "give up compressing after this time")
      .def_readwrite("settle_time", &dm::Scene::settle_time, "settle criteria must hold this long")
      .def_readwrite("settle_pressure_tol", &dm::Scene::settle_pressure_tol, "|F_z/L^2 - P| < tol P")
      .def_readwrite("settle_kinetic_energy", &dm::Scene::settle_kinetic_energy, "kinetic energy per grain < this P d^3")
      .def_readwrite("compress_speed_max", &dm::Scene::compress_speed_max, "top-wall z speed cap while compressing")
      .def_readwrite("compress_wall_mass", &dm::Scene::compress_wall_mass, "top-wall mass while compressing")
      .def(
          "validate", [](const dm::Scene& s) { dm::validate(s); }, "Raises InvalidParameter naming the field.")
      .def("__repr__",
           [](const dm::Scene& s) {
             return "Scene(L=" + shortest(s.L) + ", H=" + shortest(s.H) + ", P=" + shortest(s.P) + ", V=" + shortest(s.V) +
                    ", seed=" + std::to_string(s.seed) + ", ...)";
           })
      .def_property_readonly(
          "grain_count", [](const dm::Scene& s) { return dm::grain_count(s); },
          "the number of gouge grains the scene produces");

  py::class_<dm::Simulation>(m, "Simulation",
                             "A DEM shear cell (gouge::dem::Simulation): Simulation(scene) inserts the grains at "
                             "random; prepare() compresses to P and starts the shear; step(n) and run(n, every) advance. "
                             "OpenMP threads: OMP_NUM_THREADS (results are the same for any count).")
      .def(py::init([](const dm::Scene& s) {
             py::gil_scoped_release release;
             return dm::Simulation(s);
           }),
           py::arg("scene"))
      .def(py::init([](const dm::Scene& s, const Array& position, const Array& radius, const Array& velocity) {
             const auto r = as_span(radius, "radius");
             dm::GrainState g;
             g.radius.assign(r.begin(), r.end());
             g.position = from_vectors(position, "position", r.size());
             g.velocity = from_vectors(velocity, "velocity", r.size());
             return dm::Simulation(s, g);
           }),
           py::arg("scene"), py::arg("position"), py::arg("radius"), py::arg("velocity") = Array(),
           "Hand-placed grains: position (n, 3), radius (n), velocity (n, 3) or empty.")
      .def(
          "prepare",
          [](dm::Simulation& s) {
            py::gil_scoped_release release;
            return gouge::experiments::prepare(s).settled;
          },
          "Compress to P until settled (or prepare_max_time), then start the shear at scene.V; True if settled.")
      .def(
          "step",
          [](dm::Simulation& s, std::int64_t n) {
            py::gil_scoped_release release;
            s.step(n);
          },
          py::arg("n") = 1, "Advance n time steps (velocity Verlet). Raises PhysicsFailure.")
      .def("run", &run_series, py::arg("n"), py::arg("every") = 1,
           "Advance n steps and return the wall series (dict of arrays step, time, slip, mu, H, wall_force_x, "
           "wall_force_z, kinetic_energy), one row every `every` steps and after the last.")
      .def_property_readonly("time", &dm::Simulation::time)
      .def_property_readonly("steps", &dm::Simulation::steps)
      .def_property_readonly("phase",
                             [](const dm::Simulation& s) {
                               switch (s.phase()) {
                                 case dm::Phase::Compressing: return "compressing";
                                 case dm::Phase::Shearing: return "shearing";
                                 default: return "created";
                               }
                             })
      .def_property_readonly("slip", &dm::Simulation::slip, "top-wall x displacement since the shear started")
      .def_property("wall_velocity", &dm::Simulation::wall_velocity, &dm::Simulation::set_wall_velocity,
                    "the imposed top-wall x velocity (set it for a velocity step)")
      .def_property_readonly("wall_velocity_z", &dm::Simulation::wall_velocity_z, "dH/dt")
      .def_property_readonly("wall_force_x", &dm::Simulation::wall_force_x)
      .def_property_readonly("wall_force_z", &dm::Simulation::wall_force_z)
      .def_property_readonly("mu", &dm::Simulation::mu, "friction coefficient -F_x / (P L^2)")
      .def_property_readonly("H", &dm::Simulation::thickness, "gouge thickness Z_top - Z_bottom - d")
      .def_property_readonly("top_wall_z", &dm::Simulation::top_wall_z)
      .def_property_readonly("bottom_wall_z", &dm::Simulation::bottom_wall_z)
      .def_property_readonly("grains", &dm::Simulation::grains, "gouge grains: rows [0, grains) of the arrays")
      .def_property_readonly("wall_grains", &dm::Simulation::wall_grains, "bottom then top wall grains, after them")
      .def_property_readonly("bottom_wall_grains", &dm::Simulation::bottom_wall_grains)
      .def_property_readonly(
          "positions", [](const dm::Simulation& s) { return vectors(s.positions()); },
          "(n, 3) array, x and y wrapped to [0, L)")
      .def_property_readonly("velocities", [](const dm::Simulation& s) { return vectors(s.velocities()); })
      .def_property_readonly("angular_velocities", [](const dm::Simulation& s) { return vectors(s.angular_velocities()); })
      .def_property_readonly("forces", [](const dm::Simulation& s) { return vectors(s.forces()); })
      .def_property_readonly("torques", [](const dm::Simulation& s) { return vectors(s.torques()); })
      .def_property_readonly("radii",
                             [](const dm::Simulation& s) {
                               const auto r = s.radii();
                               return to_numpy({r.begin(), r.end()});
                             })
      .def_property_readonly("kinetic_energy", &dm::Simulation::kinetic_energy, "gouge grains only")
      .def_property_readonly("contacts_per_particle", &dm::Simulation::contacts_per_particle)
      .def_property_readonly("neighbour_rebuilds", &dm::Simulation::neighbour_rebuilds)
      .def(
          "contacts",
          [](const dm::Simulation& s) {
            const auto c = s.contacts();
            std::vector<double> i, j, touching;
            std::vector<Eigen::Vector3d> delta;
            for (const auto& r : c) {
              i.push_back(static_cast<double>(r.i));
              j.push_back(static_cast<double>(r.j));
              touching.push_back(r.touching ? 1.0 : 0.0);
              delta.push_back(r.delta);
            }
            return py::dict(
                py::arg("i") = to_numpy(i).attr("astype")("int64"), py::arg("j") = to_numpy(j).attr("astype")("int64"),
                py::arg("touching") = to_numpy(touching).attr("astype")("bool"), py::arg("delta") = vectors(delta));
          },
          "The contact store: dict of arrays i, j, touching, delta (n, 3).")
      .def_property_readonly("scene", &dm::Simulation::scene)
      .def(
          "save",
          [](const dm::Simulation& s) {
            std::ostringstream os;
            s.save(os);
            return py::bytes(os.str());
          },
          "The checkpoint as bytes (complete: a loaded simulation continues bit-identically).")
      .def_static(
          "load",
          [](const py::bytes& b) {
            std::istringstream is{std::string(b)};
            return dm::Simulation::load(is);
          },
          py::arg("checkpoint"), "A simulation from save()'s bytes. Raises CheckpointError.");
}

}  // namespace gouge::python
