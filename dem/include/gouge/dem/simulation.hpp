// SPDX-License-Identifier: MIT
// Simulation: wires particles, walls, neighbour lists, contact store and integrator, and steps them.
//
// Model: Hatano (2009), GRL 36, L18304, section "Model" (no numbered equations there); corrections to the
// printed formulas in dem/README.md. Dimensionless units d = k = m = 1: lengths in d (large-grain diameter),
// time in sqrt(m/k), velocity in d sqrt(k/m), force in k d, pressure in k/d.
//   Grains: spheres of diameter 0.7 d and 1.0 d (equal numbers, equal mass m, I = (2/5) m R^2); the contact law
//   of contact.hpp between grains and between grains and wall grains.
//   Box: periodic in x, y (edge L, box.hpp); two rough walls of d = 1 grains bound z. The bottom wall is fixed
//   (centre plane z = 0); the top wall moves at x velocity V, is fixed in y and obeys
//       M Z''_top = F_z - P L^2          (the paper's M H'' = F_z - P L^2; the bottom wall is fixed)
//   with F_z the z force of the grains on the top-wall grains (> 0 pushes the wall up).
//   Friction: mu = -F_x / (P L^2), F_x the x force of the grains on the top wall (< 0 while shearing at V > 0,
//   so mu > 0; the paper prints mu = F_x/L^2/P, see dem/README.md correction 8). Thickness H = Z_top - Z_bottom - d.
//   Integrator: velocity Verlet (half kick, drift, forces with the half-step velocities, half kick) for
//   translation, rotation and the top wall's z.
#pragma once

#include <gouge/dem/contact.hpp>
#include <gouge/dem/errors.hpp>
#include <gouge/dem/scene.hpp>

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <iosfwd>
#include <memory>
#include <span>
#include <type_traits>
#include <vector>

namespace gouge::dem {

/// Hand-placed initial grains (tests, restarts from external data). All vectors have the same length;
/// angular_velocity and velocity may be empty (= zero).
struct GrainState {
    std::vector<Eigen::Vector3d> position;
    std::vector<Eigen::Vector3d> velocity;
    std::vector<Eigen::Vector3d> angular_velocity;
    std::vector<double> radius;
};

/// One entry of the contact store (a pair in the neighbour list with its tangential history).
struct ContactRecord {
    std::size_t i = 0;                                ///< particle index (i < j)
    std::size_t j = 0;                                ///< particle index
    Eigen::Vector3d delta = Eigen::Vector3d::Zero();  ///< tangential spring displacement
    bool touching = false;                            ///< overlap > 0 at the last force evaluation
};

/// The top wall's state after one time step, as run_probed records it (the same values as the accessors of the
/// same names read after that step).
struct WallProbe {
    std::int64_t step = 0;       ///< steps()
    double time = 0.0;           ///< time()
    double slip = 0.0;           ///< slip()
    double wall_velocity = 0.0;  ///< wall_velocity()
    double wall_force_x = 0.0;   ///< wall_force_x()
    double wall_force_z = 0.0;   ///< wall_force_z()
    double thickness = 0.0;      ///< thickness()
    double mu = 0.0;             ///< mu()
};

/// Phase of a simulation.
enum class Phase : std::uint8_t {
    Created = 0,      ///< after construction (loose grains)
    Compressing = 1,  ///< after begin_compression(): the top wall free in z under P
    Shearing = 2,     ///< after begin_shear(): top wall moves at wall_velocity()
};

/// A DEM shear cell. Particle storage (every per-particle span below): indices [0, grains()) are gouge
/// grains, then bottom-wall grains, then top-wall grains (wall_grains() in total). Wall grains have
/// infinite mass, zero angular velocity and the velocity of their wall.
/// Deterministic: the same scene gives bit-identical trajectories for any thread count (each thread owns a
/// block of particles and adds pair forces to both partners of a pair; a pair whose partner belongs to a later
/// block is handed to that block's thread, which adds it in the one-thread order).
/// Move-only. Threads: the caller chooses omp_set_num_threads; step() and run() then keep one OpenMP team
/// for a whole call (its threads meet once or twice per time step; see dem/README.md, Threads).
class Simulation {
public:
    /// Build walls (if scene.walls) and insert grain_count(scene) grains at random without overlaps
    /// (std::mt19937_64 seeded with scene.seed), at scene.insert_packing_fraction. Validates the scene.
    explicit Simulation(const Scene& scene);
    /// Build walls (if scene.walls) and take the given grains as they are (no insertion, no prepare needed).
    /// With walls, the bottom wall centre plane is z = 0 (grains should start above z = 0.5 + wall_jitter + R)
    /// and the top one is placed at the highest grain top + d/2 + wall_jitter (no initial wall overlap).
    /// x, y are wrapped into [0, L). Throws InvalidParameter if the grains are inconsistent (sizes, radii
    /// outside (0, 0.5]); PhysicsFailure if they overlap by more than max_overlap.
    Simulation(const Scene& scene, const GrainState& grains);

    Simulation(Simulation&&) noexcept;
    Simulation& operator=(Simulation&&) noexcept;
    Simulation(const Simulation&) = delete;
    Simulation& operator=(const Simulation&) = delete;
    ~Simulation();

    /// Phase Compressing (the preparation, experiments::prepare): the top wall stops in x and moves freely in z
    /// under P, with the mass compress_wall_mass and its z speed capped at compress_speed_max. Requires walls.
    void begin_compression();
    /// Phase Shearing: the top wall's z velocity set to 0 (the light preparation wall's rattle is not carried
    /// over to the real wall mass), its x velocity (and its grains') to V, and slip() counted from here.
    /// Requires walls; V finite.
    void begin_shear(double V);

    /// Advance n time steps (velocity Verlet). Throws PhysicsFailure on NaN or excessive overlap.
    void step(std::int64_t n = 1);

    /// Advance n steps calling observer(const Simulation&) after every `every` steps and after the last. If the
    /// observer returns bool, false stops the run early. Returns the number of steps taken. The threads stay in
    /// one team for the whole call: the observer runs on one of them while the others wait, so it must not step
    /// this simulation (its exceptions are passed on to the caller, after the step they interrupted).
    template <class Observer>
    std::int64_t run(std::int64_t n, Observer&& observer, std::int64_t every = 1) {
        return run_with(n, observer, every, false);
    }

    /// As run(n, observer, every), and the top wall's state after every step is recorded on the way (WallProbe;
    /// the thread that moves the wall writes it, the team does not stop): inside the observer, probes() holds
    /// the steps since its previous call (at most `every`), oldest first. For time series of the walls at every
    /// step (velocity steps) without stopping the threads at every step. Trajectories are those of run().
    template <class Observer>
    std::int64_t run_probed(std::int64_t n, Observer&& observer, std::int64_t every) {
        return run_with(n, observer, every, true);
    }
    /// The steps recorded for run_probed's observer (see there); empty elsewhere.
    [[nodiscard]] std::span<const WallProbe> probes() const noexcept;

    // --- time ----------------------------------------------------------------------------------------
    [[nodiscard]] double time() const noexcept;         ///< simulated time since construction
    [[nodiscard]] std::int64_t steps() const noexcept;  ///< steps since construction
    [[nodiscard]] Phase phase() const noexcept;

    // --- top wall ------------------------------------------------------------------------------------
    [[nodiscard]] double slip() const noexcept;             ///< top-wall x displacement since shear start
    [[nodiscard]] double wall_velocity() const noexcept;    ///< imposed top-wall x velocity
    void set_wall_velocity(double V);                       ///< change it (velocity steps); must be finite
    [[nodiscard]] double wall_velocity_z() const noexcept;  ///< top-wall z velocity (dH/dt)
    /// Force the grains exert on the top wall, x component (negative while shearing at V > 0).
    [[nodiscard]] double wall_force_x() const noexcept;
    /// Force the grains exert on the top wall, z component (positive = pushing the wall up; ≈ P L^2 settled).
    [[nodiscard]] double wall_force_z() const noexcept;
    /// Friction coefficient mu = -F_x/(P L^2), positive when the grains resist the +x motion of the wall.
    [[nodiscard]] double mu() const noexcept;
    /// Gouge thickness H = Z_top - Z_bottom - d, with Z the centre planes of the wall grains: the distance
    /// between the planes through the inner surfaces (bottom tops, top bottoms) of the wall grains. 0 without walls.
    [[nodiscard]] double thickness() const noexcept;
    [[nodiscard]] double top_wall_z() const noexcept;     ///< Z_top, centre plane of the top wall grains
    [[nodiscard]] double bottom_wall_z() const noexcept;  ///< Z_bottom (= 0)

    // --- particles -----------------------------------------------------------------------------------
    [[nodiscard]] std::size_t grains() const noexcept;       ///< gouge grains
    [[nodiscard]] std::size_t wall_grains() const noexcept;  ///< bottom + top wall grains
    [[nodiscard]] std::size_t bottom_wall_grains() const noexcept;
    [[nodiscard]] std::span<const Eigen::Vector3d> positions() const noexcept;  ///< x, y wrapped to [0, L)
    [[nodiscard]] std::span<const Eigen::Vector3d> velocities() const noexcept;
    [[nodiscard]] std::span<const Eigen::Vector3d> angular_velocities() const noexcept;
    [[nodiscard]] std::span<const double> radii() const noexcept;
    [[nodiscard]] std::span<const Eigen::Vector3d> forces() const noexcept;   ///< total force at the last evaluation
    [[nodiscard]] std::span<const Eigen::Vector3d> torques() const noexcept;  ///< total torque at the last evaluation
    [[nodiscard]] double kinetic_energy() const noexcept;  ///< translational + rotational, gouge grains only

    // --- contacts ------------------------------------------------------------------------------------
    /// Mean number of touching contacts per gouge grain (2 × grain-grain + grain-wall contacts) / grains().
    [[nodiscard]] double contacts_per_particle() const noexcept;
    /// Copy of the contact store (not for hot use). Like save(), it first writes the springs that the force loop
    /// keeps with its packed pairs back into the store: do not call these two on one Simulation from two threads
    /// at once.
    [[nodiscard]] std::vector<ContactRecord> contacts() const;
    void rebuild_neighbours();  ///< force a neighbour-list rebuild now
    [[nodiscard]] std::int64_t neighbour_rebuilds() const noexcept;

    // --- checkpoint ----------------------------------------------------------------------------------
    /// Binary, versioned, complete (scene, all particle state, walls, contact store, counters). A loaded
    /// simulation continues bit-identically to the uninterrupted one (same thread count; in practice any).
    void save(std::ostream& out) const;
    /// Throws CheckpointError on a bad stream: every count and index is checked against the sizes before use, and
    /// the payload against the CRC-32 in its header (streams of versions 1 to 3 have none).
    [[nodiscard]] static Simulation load(std::istream& in);

    [[nodiscard]] const Scene& scene() const noexcept;

private:
    using ObserverCall = bool (*)(void*, const Simulation&);
    // run and run_probed: the observer behind a plain function pointer (a bool result stops the run if false)
    template <class O>
    std::int64_t run_with(std::int64_t n, O& observer, std::int64_t every, bool probe) {
        const ObserverCall call = [](void* p, const Simulation& s) -> bool {
            O& obs = *static_cast<O*>(p);
            if constexpr (std::is_same_v<std::invoke_result_t<O&, const Simulation&>, bool>) {
                return obs(s);
            } else {
                obs(s);
                return true;
            }
        };
        return run_observed(n, every < 1 ? 1 : every, call,
                            const_cast<void*>(static_cast<const void*>(std::addressof(observer))), probe);
    }
    std::int64_t run_observed(std::int64_t n, std::int64_t every, ObserverCall call, void* observer, bool probe);
    struct Impl;
    explicit Simulation(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
};

}  // namespace gouge::dem
