// SPDX-License-Identifier: MIT
// Checkpoints: Simulation::save and Simulation::load (binary, versioned, native endianness; complete, so that a
// loaded simulation continues bit-identically).
#include <gouge/dem/simulation.hpp>

#include <gouge/dem/errors.hpp>

#include "engine.hpp"

#include <cstdint>
#include <cstring>
#include <istream>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

namespace gouge::dem {

using Eigen::Vector3d;
using detail::index_t;

// ------------------------------------------------------------------------------------ checkpoint ----
namespace {
constexpr char magic[8] = {'G', 'O', 'U', 'G', 'E', 'D', 'E', 'M'};
// Version 3 holds the scene's sliding rule (files of versions 1 and 2 are read with the paper's rule, the only one
// then); version 1 also held a per-pair force store, which is read and dropped.
constexpr std::uint32_t checkpoint_version = 3;

template <class T>
void put(std::ostream& o, const T& v) {
    o.write(reinterpret_cast<const char*>(&v), sizeof(T));
}
template <class T, class A>
void put_vec(std::ostream& o, const std::vector<T, A>& v) {
    put<std::uint64_t>(o, v.size());
    o.write(reinterpret_cast<const char*>(v.data()), static_cast<std::streamsize>(v.size() * sizeof(T)));
}
template <class T>
void get(std::istream& in, T& v) {
    in.read(reinterpret_cast<char*>(&v), sizeof(T));
    if (!in) throw CheckpointError("checkpoint truncated");
}
template <class T, class A>
void get_vec(std::istream& in, std::vector<T, A>& v) {
    std::uint64_t n = 0;
    get(in, n);
    if (n > (std::uint64_t{1} << 34)) throw CheckpointError("checkpoint corrupt: array size " + std::to_string(n));
    v.resize(n);
    in.read(reinterpret_cast<char*>(v.data()), static_cast<std::streamsize>(n * sizeof(T)));
    if (!in) throw CheckpointError("checkpoint truncated");
}

template <class Io, class S>
void scene_fields(Io&& io, S& s, std::uint32_t version) {
    io(s.L); io(s.H); io(s.n_grains); io(s.packing_fraction); io(s.walls); io(s.P); io(s.V); io(s.wall_mass);
    io(s.k); io(s.k_t); io(s.mu_e); io(s.zeta); io(s.m); io(s.dt); io(s.skin); io(s.seed); io(s.max_overlap);
    io(s.wall_jitter); io(s.insert_packing_fraction); io(s.prepare_max_time); io(s.settle_time);
    io(s.settle_pressure_tol); io(s.settle_kinetic_energy); io(s.compress_speed_max); io(s.compress_wall_mass);
    if (version >= 3) io(s.sliding_rule);
}
}  // namespace

void Simulation::save(std::ostream& o) const {
    const Impl& s = *impl_;
    o.write(magic, sizeof magic);
    put(o, checkpoint_version);
    scene_fields([&](const auto& f) { put(o, f); }, s.scene, checkpoint_version);
    put<std::uint64_t>(o, s.parts.n_grain); put<std::uint64_t>(o, s.parts.n_bottom); put<std::uint64_t>(o, s.parts.n_top);
    put(o, s.walls.top_X); put(o, s.walls.top_Z); put(o, s.walls.top_Vz); put(o, s.walls.V_x); put(o, s.walls.slip_origin);
    put(o, s.walls.F_x); put(o, s.walls.F_z); put(o, static_cast<std::uint8_t>(s.phase)); put(o, s.step_count); put(o, s.t);
    put(o, s.walls.top_X_build); put(o, s.walls.top_Z_build); put(o, s.list.rebuilds);
    put_vec(o, s.parts.x); put_vec(o, s.parts.v); put_vec(o, s.parts.w); put_vec(o, s.parts.f); put_vec(o, s.parts.tq);
    put_vec(o, s.parts.rad); put_vec(o, s.walls.local);
    s.store.sync_springs(s.list.row_start.data(), s.parts.n_total);
    put_vec(o, s.list.row_start); put_vec(o, s.list.pi); put_vec(o, s.list.pj); put_vec(o, s.store.delta);
    put_vec(o, s.store.touching);
    {
        std::vector<Vector3d> xb(s.parts.n_total);  // stored as doubles (the format of version 2; exact)
        for (std::size_t p = 0; p < s.parts.n_total; ++p)
            xb[p] = Vector3d(s.list.x_build[3 * p], s.list.x_build[3 * p + 1], s.list.x_build[3 * p + 2]);
        put_vec(o, xb);
    }
    if (!o) throw CheckpointError("checkpoint write failed");
}

Simulation Simulation::load(std::istream& in) {
    char m[8] = {};
    in.read(m, sizeof m);
    if (!in || std::memcmp(m, magic, sizeof m) != 0) throw CheckpointError("not a gouge DEM checkpoint (bad magic)");
    std::uint32_t version = 0;
    get(in, version);
    if (version < 1 || version > checkpoint_version)
        throw CheckpointError("unsupported checkpoint version " + std::to_string(version) + "; supported: 1 to " +
                              std::to_string(checkpoint_version));
    Scene scene;
    scene_fields([&](auto& f) { get(in, f); }, scene, version);
    std::unique_ptr<Impl> impl;
    try {
        impl = std::make_unique<Impl>(scene);
    } catch (const InvalidParameter& e) {
        throw CheckpointError(std::string("checkpoint corrupt: its scene is invalid: ") + e.what());
    }
    Impl& s = *impl;
    std::uint64_t ng = 0, nb = 0, nt = 0;
    get(in, ng); get(in, nb); get(in, nt);
    s.parts.n_grain = ng; s.parts.n_bottom = nb; s.parts.n_top = nt; s.parts.n_total = ng + nb + nt;
    std::uint8_t phase = 0;
    get(in, s.walls.top_X); get(in, s.walls.top_Z); get(in, s.walls.top_Vz); get(in, s.walls.V_x); get(in, s.walls.slip_origin);
    get(in, s.walls.F_x); get(in, s.walls.F_z); get(in, phase); get(in, s.step_count); get(in, s.t);
    get(in, s.walls.top_X_build); get(in, s.walls.top_Z_build); get(in, s.list.rebuilds);
    if (phase > 2) throw CheckpointError("checkpoint corrupt: phase " + std::to_string(phase));
    s.phase = static_cast<Phase>(phase);
    get_vec(in, s.parts.x); get_vec(in, s.parts.v); get_vec(in, s.parts.w); get_vec(in, s.parts.f); get_vec(in, s.parts.tq);
    get_vec(in, s.parts.rad); get_vec(in, s.walls.local);
    get_vec(in, s.list.row_start); get_vec(in, s.list.pi); get_vec(in, s.list.pj); get_vec(in, s.store.delta);
    std::vector<Vector3d> pf, pc;  // version 1 only: read and dropped
    if (version == 1) { get_vec(in, pf); get_vec(in, pc); }
    get_vec(in, s.store.touching);
    std::vector<Vector3d> xb;
    get_vec(in, xb);
    const std::size_t np = s.list.pj.size();
    if (s.parts.x.size() != s.parts.n_total || s.parts.v.size() != s.parts.n_total || s.parts.w.size() != s.parts.n_total || s.parts.f.size() != s.parts.n_total ||
        s.parts.tq.size() != s.parts.n_total || s.parts.rad.size() != s.parts.n_total || s.walls.local.size() != nb + nt ||
        s.list.row_start.size() != s.parts.n_total + 1 || s.list.pi.size() != np || s.store.delta.size() != np ||
        (version == 1 && (pf.size() != np || pc.size() != np)) || s.store.touching.size() != np ||
        xb.size() != s.parts.n_total || s.list.row_start.back() != np)
        throw CheckpointError("checkpoint corrupt: inconsistent array sizes");
    for (index_t q : s.list.pj)
        if (q >= s.parts.n_total) throw CheckpointError("checkpoint corrupt: pair index out of range");
    // rounded to float as at a rebuild (exact for files of this engine; older ones stored the doubles, whose
    // rounding the rebuild limit allows for)
    s.list.set_x_build(xb, s.scene.skin);
    s.parts.set_inertia(s.scene.m, s.scene.dt);
    s.store.reset_packed_lists(s.list.row_start.data(), s.list.pj.size(), s.parts.n_total);
    return Simulation(std::move(impl));
}

}  // namespace gouge::dem
