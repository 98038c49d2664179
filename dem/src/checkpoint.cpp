// SPDX-License-Identifier: MIT
// Checkpoints: Simulation::save and Simulation::load (binary, versioned, native endianness; complete, so that a
// loaded simulation continues bit-identically). Format 4: a header (magic, version, the payload's length, the
// particle and pair counts, the CRC-32 of the payload), then the payload (the body of format 3). Formats 1 to 3
// (no header, no checksum) are still read.
#include <gouge/dem/simulation.hpp>

#include <gouge/dem/checksum.hpp>
#include <gouge/dem/errors.hpp>

#include "engine.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <istream>
#include <memory>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <zlib.h>

namespace gouge::dem {

using detail::index_t;
using Eigen::Vector3d;

std::uint32_t checksum(std::uint32_t crc, const char* data, std::size_t n) {
    constexpr std::size_t piece = std::size_t{1} << 30;  // zlib takes a uInt length
    for (std::size_t done = 0; done < n;) {
        const std::size_t take = std::min(piece, n - done);
        crc = static_cast<std::uint32_t>(::crc32(crc, reinterpret_cast<const Bytef*>(data + done), static_cast<uInt>(take)));
        done += take;
    }
    return crc;
}

// ------------------------------------------------------------------------------------ checkpoint ----
namespace {
constexpr char magic[8] = {'G', 'O', 'U', 'G', 'E', 'D', 'E', 'M'};
// Version 4 adds the header with the counts and the payload's CRC-32; version 3 holds the scene's sliding rule
// (files of versions 1 and 2 are read with the paper's rule, the only one then); version 1 also held a per-pair
// force store, which is read and dropped.
constexpr std::uint32_t checkpoint_version = 4;
constexpr std::uint32_t body_version = 3;  // the payload of version 4 is the body of version 3

// The header of version 4, after the magic and the version.
struct Header {
    std::uint64_t payload_bytes = 0, n_grain = 0, n_bottom = 0, n_top = 0, pairs = 0;
    std::uint32_t crc = 0;  // zlib's crc32 of the payload
};

template <class T>
void put(std::ostream& o, const T& v) {
    o.write(reinterpret_cast<const char*>(&v), sizeof(T));
}
template <class T, class A>
void put_vec(std::ostream& o, const std::vector<T, A>& v) {
    put<std::uint64_t>(o, v.size());
    o.write(reinterpret_cast<const char*>(v.data()), static_cast<std::streamsize>(v.size() * sizeof(T)));
}
[[noreturn]] void refuse(const std::string& why) { throw CheckpointError("checkpoint refused: " + why); }

template <class T>
void get(std::istream& in, T& v, const char* what) {
    in.read(reinterpret_cast<char*>(&v), sizeof(T));
    if (!in) refuse(std::string("truncated in ") + what);
}
// a bool is stored as one byte, 0 or 1 (any other byte read into a bool would be undefined)
void get(std::istream& in, bool& v, const char* what) {
    std::uint8_t byte = 0;
    get(in, byte, what);
    if (byte > 1) refuse(std::string(what) + " = " + std::to_string(byte) + "; allowed: 0 or 1");
    v = byte != 0;
}
// An array of `expected` entries (none: any number up to `most`). Read in pieces, so that a corrupt length in a
// short file fails as truncated instead of allocating what the length says.
template <class T, class A>
void get_vec(std::istream& in, std::vector<T, A>& v, const char* what, std::uint64_t expected, std::uint64_t most = 0) {
    std::uint64_t n = 0;
    get(in, n, what);
    if (most == 0 ? n != expected : n > most)
        refuse(std::string(what) + " has " + std::to_string(n) +
               " entries; allowed: " + (most == 0 ? std::to_string(expected) : "at most " + std::to_string(most)));
    constexpr std::uint64_t piece = std::uint64_t{1} << 16;
    v.clear();
    for (std::uint64_t done = 0; done < n;) {
        const std::uint64_t take = std::min(piece, n - done);
        v.resize(done + take);
        in.read(reinterpret_cast<char*>(v.data() + done), static_cast<std::streamsize>(take * sizeof(T)));
        if (!in) refuse(std::string("truncated in ") + what);
        done += take;
    }
}

bool finite(const Vector3d& a) noexcept { return std::isfinite(a.x()) && std::isfinite(a.y()) && std::isfinite(a.z()); }
template <class V>
void require_finite(const V& v, const char* what) {
    for (std::size_t q = 0; q < v.size(); ++q)
        if (!finite(v[q])) refuse(std::string(what) + "[" + std::to_string(q) + "] is not finite");
}
void require_finite(double x, const char* what) {
    if (!std::isfinite(x)) refuse(std::string(what) + " is not finite");
}

template <class Io, class S>
void scene_fields(Io&& io, S& s, std::uint32_t version) {
    io(s.L);
    io(s.H);
    io(s.n_grains);
    io(s.packing_fraction);
    io(s.walls);
    io(s.P);
    io(s.V);
    io(s.wall_mass);
    io(s.k);
    io(s.k_t);
    io(s.mu_e);
    io(s.zeta);
    io(s.m);
    io(s.dt);
    io(s.skin);
    io(s.seed);
    io(s.max_overlap);
    io(s.wall_jitter);
    io(s.insert_packing_fraction);
    io(s.prepare_max_time);
    io(s.settle_time);
    io(s.settle_pressure_tol);
    io(s.settle_kinetic_energy);
    io(s.compress_speed_max);
    io(s.compress_wall_mass);
    if (version >= 3) io(s.sliding_rule);
}

// The length of a payload of format 3 with n particles (nw of them wall grains) and `pairs` pairs: what the
// header's counts say the file must hold.
std::uint64_t body_bytes(std::uint64_t n, std::uint64_t nw, std::uint64_t pairs) {
    std::uint64_t scene = 0;
    Scene probe;
    scene_fields([&](const auto& f) { scene += sizeof(f); }, probe, body_version);
    constexpr std::uint64_t len = sizeof(std::uint64_t), v3 = sizeof(Vector3d);
    const std::uint64_t fixed = scene + 3 * len + 7 * sizeof(double) + 1 + sizeof(std::int64_t) + sizeof(double) +
                                2 * sizeof(double) + sizeof(std::int64_t);
    return fixed + 5 * (len + v3 * n) + (len + sizeof(double) * n) + (len + v3 * nw) + (len + sizeof(index_t) * (n + 1)) +
           2 * (len + sizeof(index_t) * pairs) + (len + v3 * pairs) + (len + sizeof(std::uint8_t) * pairs) + (len + v3 * n);
}
}  // namespace

void Simulation::save(std::ostream& out) const {
    const Impl& s = *impl_;
    std::ostringstream o(std::ios::binary);
    scene_fields([&](const auto& f) { put(o, f); }, s.scene, body_version);
    put<std::uint64_t>(o, s.parts.n_grain);
    put<std::uint64_t>(o, s.parts.n_bottom);
    put<std::uint64_t>(o, s.parts.n_top);
    put(o, s.walls.top_X);
    put(o, s.walls.top_Z);
    put(o, s.walls.top_Vz);
    put(o, s.walls.V_x);
    put(o, s.walls.slip_origin);
    put(o, s.walls.F_x);
    put(o, s.walls.F_z);
    put(o, static_cast<std::uint8_t>(s.phase));
    put(o, s.step_count);
    put(o, s.t);
    put(o, s.walls.top_X_build);
    put(o, s.walls.top_Z_build);
    put(o, s.list.rebuilds);
    put_vec(o, s.parts.x);
    put_vec(o, s.parts.v);
    put_vec(o, s.parts.w);
    put_vec(o, s.parts.f);
    put_vec(o, s.parts.tq);
    put_vec(o, s.parts.rad);
    put_vec(o, s.walls.local);
    s.store.sync_springs(s.list.row_start.data(), s.parts.n_total);
    put_vec(o, s.list.row_start);
    put_vec(o, s.list.pi);
    put_vec(o, s.list.pj);
    put_vec(o, s.store.delta);
    put_vec(o, s.store.touching);
    {
        std::vector<Vector3d> xb(s.parts.n_total);  // stored as doubles (the format of version 2; exact)
        for (std::size_t p = 0; p < s.parts.n_total; ++p)
            xb[p] = Vector3d(s.list.x_build[3 * p], s.list.x_build[3 * p + 1], s.list.x_build[3 * p + 2]);
        put_vec(o, xb);
    }
    const std::string body = std::move(o).str();
    Header h{body.size(),   s.parts.n_grain,  s.parts.n_bottom,
             s.parts.n_top, s.list.pj.size(), checksum(0, body.data(), body.size())};
    if (h.payload_bytes != body_bytes(s.parts.n_total, h.n_bottom + h.n_top, h.pairs))
        throw std::logic_error("Simulation::save: the payload's length does not match body_bytes()");
    out.write(magic, sizeof magic);
    put(out, checkpoint_version);
    put(out, h.payload_bytes);
    put(out, h.n_grain);
    put(out, h.n_bottom);
    put(out, h.n_top);
    put(out, h.pairs);
    put(out, h.crc);
    out.write(body.data(), static_cast<std::streamsize>(body.size()));
    if (!out) throw CheckpointError("checkpoint write failed");
}

// Every count and index is checked against the sizes before it is used, so that a truncated or corrupt file is
// refused with a CheckpointError naming what is wrong; in format 4 the header's counts and the payload's CRC-32
// are checked first, so that a changed value is refused too.
Simulation Simulation::load(std::istream& in) {
    // The body (formats 1 to 3, and the payload of 4); throws CheckpointError.
    const auto read_body = [](std::istream& in, std::uint32_t version) -> std::unique_ptr<Impl> {
        Scene scene;
        scene_fields([&](auto& f) { get(in, f, "the scene"); }, scene, version);
        std::unique_ptr<Impl> impl;
        try {
            impl = std::make_unique<Impl>(scene);
        } catch (const InvalidParameter& e) {
            refuse(std::string("its scene is invalid: ") + e.what());
        }
        Impl& s = *impl;
        detail::Particles& P = s.parts;
        std::uint64_t ng = 0, nb = 0, nt = 0;
        get(in, ng, "the grain count");
        get(in, nb, "the bottom-wall count");
        get(in, nt, "the top-wall count");
        // validate() allows at most 1e8 grains; the walls are floor(L)^2 grains each, or none
        const std::uint64_t per_wall = scene.walls ? static_cast<std::uint64_t>(std::floor(scene.L)) *
                                                         static_cast<std::uint64_t>(std::floor(scene.L))
                                                   : 0;
        if (ng < 1 || ng > 100'000'000) refuse("grain count " + std::to_string(ng) + "; allowed: 1 to 1e8");
        if (nb != per_wall || nt != per_wall)
            refuse("wall grains " + std::to_string(nb) + " + " + std::to_string(nt) +
                   "; allowed: " + std::to_string(per_wall) + " per wall for L = " + std::to_string(scene.L));
        P.n_grain = ng;
        P.n_bottom = nb;
        P.n_top = nt;
        P.n_total = ng + nb + nt;
        const std::uint64_t n = P.n_total;
        std::uint8_t phase = 0;
        get(in, s.walls.top_X, "the wall state");
        get(in, s.walls.top_Z, "the wall state");
        get(in, s.walls.top_Vz, "the wall state");
        get(in, s.walls.V_x, "the wall state");
        get(in, s.walls.slip_origin, "the wall state");
        get(in, s.walls.F_x, "the wall state");
        get(in, s.walls.F_z, "the wall state");
        get(in, phase, "the phase");
        get(in, s.step_count, "the step count");
        get(in, s.t, "the time");
        get(in, s.walls.top_X_build, "the wall state");
        get(in, s.walls.top_Z_build, "the wall state");
        get(in, s.list.rebuilds, "the rebuild count");
        if (phase > 2) refuse("phase " + std::to_string(phase) + "; allowed: 0, 1, 2");
        s.phase = static_cast<Phase>(phase);
        if (s.step_count < 0 || s.list.rebuilds < 0) refuse("negative step or rebuild count");
        for (const double q : {s.walls.top_X, s.walls.top_Z, s.walls.top_Vz, s.walls.V_x, s.walls.slip_origin, s.walls.F_x,
                               s.walls.F_z, s.t, s.walls.top_X_build, s.walls.top_Z_build})
            require_finite(q, "a wall or time value");
        get_vec(in, P.x, "the positions", n);
        get_vec(in, P.v, "the velocities", n);
        get_vec(in, P.w, "the angular velocities", n);
        get_vec(in, P.f, "the forces", n);
        get_vec(in, P.tq, "the torques", n);
        get_vec(in, P.rad, "the radii", n);
        get_vec(in, s.walls.local, "the wall grains", nb + nt);
        // the pairs: each particle lists fewer partners than there are particles
        const std::uint64_t most_pairs = n * (n - 1) / 2 + 1;
        get_vec(in, s.list.row_start, "the neighbour list's rows", n + 1);
        get_vec(in, s.list.pi, "the neighbour list's rows of the pairs", 0, most_pairs);
        const std::uint64_t np = s.list.pi.size();
        get_vec(in, s.list.pj, "the neighbour list's partners", np);
        get_vec(in, s.store.delta, "the springs", np);
        std::vector<Vector3d> pf, pc;  // version 1 only: read and dropped
        if (version == 1) {
            get_vec(in, pf, "the pair forces", np);
            get_vec(in, pc, "the pair torques", np);
        }
        get_vec(in, s.store.touching, "the contact flags", np);
        std::vector<Vector3d> xb;
        get_vec(in, xb, "the positions at the last rebuild", n);
        // the values: finite, the grains in the box, radii as built
        require_finite(P.x, "position");
        require_finite(P.v, "velocity");
        require_finite(P.w, "angular velocity");
        require_finite(P.f, "force");
        require_finite(P.tq, "torque");
        require_finite(s.walls.local, "wall grain");
        require_finite(s.store.delta, "spring");
        require_finite(xb, "position at the last rebuild");
        for (std::size_t p = 0; p < n; ++p) {
            if (!(P.x[p].x() >= 0.0 && P.x[p].x() < scene.L && P.x[p].y() >= 0.0 && P.x[p].y() < scene.L))
                refuse("position " + std::to_string(p) + " outside [0, L) in x or y");
            const double r = P.rad[p];
            if (p < ng ? !(r > 0.0 && r <= 0.5) : r != detail::wall_radius)
                refuse("radius " + std::to_string(p) + " = " + std::to_string(r) +
                       "; allowed: (0, 0.5] for grains, 0.5 for walls");
        }
        // the neighbour list: rows ascending from 0 to the pair count, each row's partners above it, ascending, and no
        // wall-wall pair; the flags 0 or 1, a pair that does not touch without a spring
        const auto& rs = s.list.row_start;
        if (rs[0] != 0 || rs[n] != np) refuse("the neighbour list's rows do not span its " + std::to_string(np) + " pairs");
        for (std::size_t i = 0; i < n; ++i)
            if (rs[i + 1] < rs[i]) refuse("the neighbour list's row " + std::to_string(i) + " ends before it starts");
        for (std::size_t i = 0; i < n; ++i) {
            for (std::size_t k = rs[i]; k < rs[i + 1]; ++k) {
                const std::size_t j = s.list.pj[k];
                if (s.list.pi[k] != i || j <= i || j >= n || (k > rs[i] && j <= s.list.pj[k - 1]) ||
                    (P.is_wall(i) && P.is_wall(j)))
                    refuse("the neighbour list's pair " + std::to_string(k) + " (" + std::to_string(s.list.pi[k]) + ", " +
                           std::to_string(j) + ") in row " + std::to_string(i) + " is not a pair of that row");
                if (s.store.touching[k] > 1 || (s.store.touching[k] == 0 && s.store.delta[k] != Vector3d::Zero()))
                    refuse("the contact store's pair " + std::to_string(k) + " has flag " +
                           std::to_string(s.store.touching[k]) + " and a spring that do not go together");
            }
        }
        // rounded to float as at a rebuild (exact for files of this engine; older ones stored the doubles, whose
        // rounding the rebuild limit allows for)
        s.list.set_x_build(xb, s.scene.skin);
        P.set_inertia(s.scene.m, s.scene.dt);
        s.store.reset_packed_lists(s.list.row_start.data(), s.list.pj.size(), P.n_total);
        return impl;
    };
    char m[8] = {};
    in.read(m, sizeof m);
    if (!in || std::memcmp(m, magic, sizeof m) != 0) throw CheckpointError("not a gouge DEM checkpoint (bad magic)");
    std::uint32_t version = 0;
    get(in, version, "the version");
    if (version < 1 || version > checkpoint_version)
        throw CheckpointError("unsupported checkpoint version " + std::to_string(version) + "; supported: 1 to " +
                              std::to_string(checkpoint_version));
    if (version < 4) return Simulation(read_body(in, version));
    Header h;
    get(in, h.payload_bytes, "the header");
    get(in, h.n_grain, "the header");
    get(in, h.n_bottom, "the header");
    get(in, h.n_top, "the header");
    get(in, h.pairs, "the header");
    get(in, h.crc, "the header");
    // validate() allows at most 1e8 grains; walls of floor(L)^2 grains each, L < 1e4 (so far below 2^32)
    if (h.n_grain < 1 || h.n_grain > 100'000'000)
        refuse("header: grain count " + std::to_string(h.n_grain) + "; allowed: 1 to 1e8");
    if (h.n_bottom != h.n_top || h.n_bottom > 100'000'000)
        refuse("header: wall grains " + std::to_string(h.n_bottom) + " + " + std::to_string(h.n_top) +
               "; allowed: equal counts up to 1e8");
    const std::uint64_t n = h.n_grain + h.n_bottom + h.n_top;
    if (h.pairs > n * (n - 1) / 2)
        refuse("header: " + std::to_string(h.pairs) + " pairs of " + std::to_string(n) +
               " particles; allowed: at most n (n - 1) / 2");
    const std::uint64_t expected = body_bytes(n, h.n_bottom + h.n_top, h.pairs);
    if (h.payload_bytes != expected)
        refuse("header: payload of " + std::to_string(h.payload_bytes) + " bytes; the counts in the header need " +
               std::to_string(expected));
    // read in pieces, so that a corrupt length in a short file fails as truncated instead of allocating it
    std::string payload;
    std::uint32_t crc = 0;
    constexpr std::uint64_t piece = std::uint64_t{1} << 20;
    for (std::uint64_t done = 0; done < h.payload_bytes;) {
        const std::uint64_t take = std::min(piece, h.payload_bytes - done);
        payload.resize(done + take);
        in.read(payload.data() + done, static_cast<std::streamsize>(take));
        if (!in)
            refuse("truncated: the payload has " + std::to_string(done + static_cast<std::uint64_t>(in.gcount())) + " of " +
                   std::to_string(h.payload_bytes) + " bytes");
        crc = checksum(crc, payload.data() + done, take);
        done += take;
    }
    if (crc != h.crc) refuse("the payload's CRC-32 does not match the header's (the file was changed or damaged)");
    std::istringstream body(std::move(payload), std::ios::binary);
    std::unique_ptr<Impl> impl = read_body(body, body_version);
    if (impl->parts.n_grain != h.n_grain || impl->parts.n_bottom != h.n_bottom || impl->parts.n_top != h.n_top ||
        impl->list.pj.size() != h.pairs)
        refuse("the payload's counts differ from the header's");
    return Simulation(std::move(impl));
}

}  // namespace gouge::dem
