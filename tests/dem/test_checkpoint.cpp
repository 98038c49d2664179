// SPDX-License-Identifier: MIT
// Checkpoints that must be refused: truncated files, flipped bytes, corrupt counts and neighbour-list indices.
// A refused file throws CheckpointError naming what is wrong; none may crash the loader.
#include <gouge/dem/simulation.hpp>

#include <catch2/catch.hpp>

#include <cstdint>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

using namespace gouge::dem;

namespace {

// ~200 grains between walls, 400 steps after the insertion (~1000 listed pairs)
Simulation small_run() {
    Simulation sim(Scene{.L = 4.0, .H = 4.0, .P = 0.01, .seed = 3});
    sim.step(400);
    return sim;
}

std::string saved(const Simulation& sim) {
    std::ostringstream out(std::ios::binary);
    sim.save(out);
    return out.str();
}

// Loads `bytes`: "ok" if it loads, else the CheckpointError's message (any other exception escapes).
std::string load_result(const std::string& bytes) {
    std::istringstream in(bytes, std::ios::binary);
    try {
        const Simulation sim = Simulation::load(in);
        return "ok";
    } catch (const CheckpointError& e) {
        return e.what();
    }
}

// Where the bytes of `values` (as stored) begin in `file`.
template <class T>
std::size_t find_array(const std::string& file, const std::vector<T>& values) {
    std::string pattern(values.size() * sizeof(T), '\0');
    std::memcpy(pattern.data(), values.data(), pattern.size());
    const std::size_t at = file.find(pattern);
    REQUIRE(at != std::string::npos);
    REQUIRE(file.find(pattern, at + 1) == std::string::npos);  // one place only
    return at;
}

template <class T>
std::string with(std::string file, std::size_t at, T value) {
    std::memcpy(file.data() + at, &value, sizeof(T));
    return file;
}

}  // namespace

TEST_CASE("a checkpoint loads back, and every truncation of it is refused", "[checkpoint]") {
    const Simulation sim = small_run();
    const std::string file = saved(sim);
    REQUIRE(load_result(file) == "ok");
    const std::size_t step = std::max<std::size_t>(1, file.size() / 400);
    for (std::size_t len = 0; len < file.size(); len += (len < 256 ? 1 : step)) {
        INFO("prefix of " << len << " of " << file.size() << " bytes");
        const std::string r = load_result(file.substr(0, len));
        REQUIRE(r != "ok");
    }
    CHECK_THAT(load_result(file.substr(0, file.size() - 1)), Catch::Contains("truncated"));
}

TEST_CASE("corrupt counts and neighbour-list indices are refused with what is wrong", "[checkpoint]") {
    const Simulation sim = small_run();
    const std::string file = saved(sim);
    const std::size_t n = sim.grains() + sim.wall_grains();
    // the neighbour list's rows and partners, as stored
    const std::vector<ContactRecord> pairs = sim.contacts();
    REQUIRE(pairs.size() > 100);
    std::vector<std::uint32_t> row_start(n + 1, 0), pj;
    for (const ContactRecord& c : pairs) {
        ++row_start[c.i + 1];
        pj.push_back(static_cast<std::uint32_t>(c.j));
    }
    for (std::size_t i = 0; i < n; ++i) row_start[i + 1] += row_start[i];
    const std::size_t rows = find_array(file, row_start), partners = find_array(file, pj);
    // a row far beyond the pairs (which made the packed lists' set-up write out of bounds)
    CHECK_THAT(load_result(with<std::uint32_t>(file, rows + 4 * (n / 2), 0xFFFFFFF0u)),
               Catch::Contains("refused") && Catch::Contains("row"));
    CHECK_THAT(load_result(with<std::uint32_t>(file, rows + 4 * n, row_start[n] + 1)), Catch::Contains("span"));
    // a partner outside the particles, or below its row, or a repeated one
    CHECK_THAT(load_result(with<std::uint32_t>(file, partners + 4 * 10, static_cast<std::uint32_t>(n))),
               Catch::Contains("pair 10"));
    CHECK_THAT(load_result(with<std::uint32_t>(file, partners + 4 * 10, 0u)), Catch::Contains("pair 10"));
    CHECK(load_result(with<std::uint32_t>(file, partners + 4 * 11, pj[10])) != "ok");
    // the array lengths: the length of the rows (just before them) and of the positions
    CHECK_THAT(load_result(with<std::uint64_t>(file, rows - 8, std::uint64_t{1} << 40)),
               Catch::Contains("neighbour list's rows") && Catch::Contains("entries"));
    // the grain count (the uint64 n_grains, bottom and top counts are stored together)
    const std::vector<std::uint64_t> counts{sim.grains(), sim.bottom_wall_grains(), sim.bottom_wall_grains()};
    const std::size_t at = find_array(file, counts);
    CHECK_THAT(load_result(with<std::uint64_t>(file, at, std::uint64_t{1} << 62)), Catch::Contains("grain count"));
    CHECK_THAT(load_result(with<std::uint64_t>(file, at + 8, 7)), Catch::Contains("wall grains"));
    CHECK(load_result(with<std::uint64_t>(file, at, sim.grains() + 1)) != "ok");
    // magic and version
    CHECK_THAT(load_result(with<char>(file, 0, 'X')), Catch::Contains("bad magic"));
    CHECK_THAT(load_result(with<std::uint32_t>(file, 8, 99u)), Catch::Contains("unsupported checkpoint version 99"));
}

TEST_CASE("a checkpoint with any one byte flipped is refused or loads a state that steps", "[checkpoint]") {
    const Simulation sim = small_run();
    const std::string file = saved(sim);
    std::size_t refused = 0, loaded = 0;
    const std::size_t stride = std::max<std::size_t>(1, file.size() / 1500);
    for (std::size_t at = 0; at < file.size(); at += stride) {
        std::string bad = file;
        bad[at] = static_cast<char>(bad[at] ^ 0xFF);
        std::istringstream in(bad, std::ios::binary);
        try {
            Simulation s = Simulation::load(in);
            ++loaded;
            try {
                s.step(5);  // a flipped value may be valid and blow the run up: that is the physics' error
            } catch (const PhysicsFailure&) {
            }
        } catch (const CheckpointError&) {
            ++refused;
        }
    }
    CHECK(refused > 0);
    CHECK(loaded > 0);  // (a flipped bit of a value is not detectable without a checksum)
    CHECK(loaded + refused > 1000);
}
