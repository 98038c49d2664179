// SPDX-License-Identifier: MIT
// Simulation: the facade that wires the engine's parts (engine.hpp) and steps them; its accessors.
#include <gouge/dem/simulation.hpp>

#include <gouge/dem/errors.hpp>

#include "engine.hpp"
#include "insertion.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <random>
#include <string>
#include <utility>

namespace gouge::dem {

using Eigen::Vector3d;

// ------------------------------------------------------------------------------------ Simulation ----
Simulation::Simulation(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

Simulation::Simulation(const Scene& scene) : impl_(std::make_unique<Impl>(scene)) {
    std::mt19937_64 rng(scene.seed);
    detail::insert_grains(scene, impl_->box, rng, impl_->parts, impl_->walls);
    impl_->initialise_forces();
}

Simulation::Simulation(const Scene& scene, const GrainState& grains) : impl_(std::make_unique<Impl>(scene)) {
    detail::take_grains(scene, impl_->box, grains, impl_->parts, impl_->walls);
    impl_->initialise_forces();
}

Simulation::Simulation(Simulation&&) noexcept = default;
Simulation& Simulation::operator=(Simulation&&) noexcept = default;
Simulation::~Simulation() = default;

void Simulation::step(std::int64_t n) { impl_->advance(n, StepHook{}); }

std::int64_t Simulation::run_observed(std::int64_t n, std::int64_t every, ObserverCall call, void* observer, bool probe) {
    if (n <= 0) return 0;
    Impl& m = *impl_;
    auto* log = probe ? &m.probe_log : nullptr;
    Impl::Sampler sampler{every, n, call, observer, this, false, nullptr, log};
    struct Clear {
        detail::LineVector<WallProbe>& v;
        ~Clear() { v.clear(); }  // probes() is empty outside the observer, also after an exception
    } clear{m.probe_log};
    m.probe_log.clear();
    std::int64_t done = 0;
    if (probe) {
        m.probe_log.reserve(static_cast<std::size_t>(std::min(every, n)));  // not in the time loop
        // on the last thread, after each step's wall force and wall kick (no other thread writes what these read);
        // at most `every` records between two observer calls, so no allocation
        auto record = [this, &m]() noexcept {
            m.probe_log.push_back(
                {steps(), time(), slip(), wall_velocity(), wall_force_x(), wall_force_z(), thickness(), mu()});
        };
        done = m.advance(n, StepHook::of(record), &sampler);
    } else {
        done = m.advance(n, StepHook{}, &sampler);
    }
    if (sampler.error) std::rethrow_exception(sampler.error);
    if (!sampler.stop) call(observer, *this);  // after the last step
    return done;
}

std::span<const WallProbe> Simulation::probes() const noexcept { return impl_->probe_log; }

double Simulation::time() const noexcept { return impl_->t; }
std::int64_t Simulation::steps() const noexcept { return impl_->step_count; }
Phase Simulation::phase() const noexcept { return impl_->phase; }
double Simulation::slip() const noexcept { return impl_->walls.top_X - impl_->walls.slip_origin; }
double Simulation::wall_velocity() const noexcept { return impl_->walls.V_x; }
void Simulation::set_wall_velocity(double V) {
    if (!std::isfinite(V)) throw InvalidParameter("V", V, "finite", "wall velocity");
    impl_->walls.V_x = V;
    for (std::size_t p = impl_->parts.top_begin(); p < impl_->parts.n_total; ++p) impl_->parts.v[p].x() = V;
}
void Simulation::begin_compression() {
    Impl& s = *impl_;
    if (!s.scene.walls) throw InvalidParameter("walls", "false", "true (a compression moves the top wall)");
    s.phase = Phase::Compressing;
    s.walls.V_x = 0.0;
}
void Simulation::begin_shear(double V) {
    Impl& s = *impl_;
    if (!s.scene.walls) throw InvalidParameter("walls", "false", "true (the shear moves the top wall)");
    if (!std::isfinite(V)) throw InvalidParameter("V", V, "finite");
    s.phase = Phase::Shearing;
    s.walls.top_Vz = 0.0;
    s.walls.V_x = V;
    s.walls.slip_origin = s.walls.top_X;
    for (std::size_t p = s.parts.top_begin(); p < s.parts.n_total; ++p) s.parts.v[p].x() = V;
}
double Simulation::wall_velocity_z() const noexcept { return impl_->walls.top_Vz; }
double Simulation::wall_force_x() const noexcept { return impl_->walls.F_x; }
double Simulation::wall_force_z() const noexcept { return impl_->walls.F_z; }
double Simulation::mu() const noexcept { return -impl_->walls.F_x / (impl_->scene.P * impl_->scene.L * impl_->scene.L); }
double Simulation::thickness() const noexcept { return impl_->scene.walls ? impl_->walls.top_Z - 1.0 : 0.0; }
double Simulation::top_wall_z() const noexcept { return impl_->walls.top_Z; }
double Simulation::bottom_wall_z() const noexcept { return 0.0; }
std::size_t Simulation::grains() const noexcept { return impl_->parts.n_grain; }
std::size_t Simulation::wall_grains() const noexcept { return impl_->parts.n_bottom + impl_->parts.n_top; }
std::size_t Simulation::bottom_wall_grains() const noexcept { return impl_->parts.n_bottom; }
std::span<const Vector3d> Simulation::positions() const noexcept { return impl_->parts.x; }
std::span<const Vector3d> Simulation::velocities() const noexcept { return impl_->parts.v; }
std::span<const Vector3d> Simulation::angular_velocities() const noexcept { return impl_->parts.w; }
std::span<const double> Simulation::radii() const noexcept { return impl_->parts.rad; }
std::span<const Vector3d> Simulation::forces() const noexcept { return impl_->parts.f; }
std::span<const Vector3d> Simulation::torques() const noexcept { return impl_->parts.tq; }
double Simulation::kinetic_energy() const noexcept { return impl_->parts.kinetic_energy(impl_->scene.m); }
const Scene& Simulation::scene() const noexcept { return impl_->scene; }
std::int64_t Simulation::neighbour_rebuilds() const noexcept { return impl_->list.rebuilds; }

double Simulation::contacts_per_particle() const noexcept {
    const Impl& s = *impl_;
    std::size_t c = 0;
    for (std::size_t k = 0; k < s.list.pj.size(); ++k)
        if (s.store.touching[k]) c += s.parts.is_wall(s.list.pj[k]) ? 1 : 2;  // pi < pj, so only pj can be a wall grain
    return s.parts.n_grain ? static_cast<double>(c) / static_cast<double>(s.parts.n_grain) : 0.0;
}

std::vector<ContactRecord> Simulation::contacts() const {
    const Impl& s = *impl_;
    s.store.sync_springs(s.list.row_start.data(), s.parts.n_total);
    std::vector<ContactRecord> out(s.list.pj.size());
    for (std::size_t k = 0; k < s.list.pj.size(); ++k)
        out[k] = ContactRecord{s.list.pi[k], s.list.pj[k], s.store.delta[k], s.store.touching[k] != 0};
    return out;
}

void Simulation::rebuild_neighbours() { impl_->rebuild(); }

}  // namespace gouge::dem
