// SPDX-License-Identifier: MIT
// Checkpoints that must be refused: truncated files, flipped bytes (the header's CRC-32), a header that does not
// fit, and, behind the checksum (files resealed with a valid CRC, as a hand-made file would be), corrupt counts
// and neighbour-list indices. A refused file throws CheckpointError naming what is wrong; none may crash the
// loader. Files of format 3 (no header) still load.
#include <gouge/dem/checksum.hpp>
#include <gouge/dem/simulation.hpp>

#include <catch2/catch.hpp>

#include <cstdint>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

#include <zlib.h>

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

// Format 4: magic (8), version (4), payload length, grain, bottom-wall, top-wall and pair counts (8 each), the
// payload's CRC-32 (4), then the payload.
constexpr std::size_t crc_at = 8 + 4 + 5 * 8, payload_at = crc_at + 4;

// The file with the CRC-32 of its (changed) payload written into the header: only the loader's own checks stand
// between such a file and the engine.
std::string resealed(std::string file) {
    const auto crc = static_cast<std::uint32_t>(
        ::crc32(0, reinterpret_cast<const Bytef*>(file.data() + payload_at), static_cast<uInt>(file.size() - payload_at)));
    std::memcpy(file.data() + crc_at, &crc, sizeof crc);
    return file;
}

// Where the bytes of `values` (as stored) begin in the payload of `file`.
template <class T>
std::size_t find_array(const std::string& file, const std::vector<T>& values) {
    std::string pattern(values.size() * sizeof(T), '\0');
    std::memcpy(pattern.data(), values.data(), pattern.size());
    const std::size_t at = file.find(pattern, payload_at);
    REQUIRE(at != std::string::npos);
    REQUIRE(file.find(pattern, at + 1) == std::string::npos);  // one place only
    return at;
}

// `file` with value written at `at`, resealed when `at` lies in the payload.
template <class T>
std::string with(std::string file, std::size_t at, T value) {
    std::memcpy(file.data() + at, &value, sizeof(T));
    return at >= payload_at ? resealed(std::move(file)) : file;
}

}  // namespace

TEST_CASE("checksum is the standard CRC-32, continues across pieces and agrees with zlib", "[checkpoint]") {
    const std::string check = "123456789";  // the catalogue's check string of CRC-32
    CHECK(checksum(0, check.data(), check.size()) == 0xCBF43926u);
    CHECK(checksum(0, nullptr, 0) == 0u);
    const std::string text = saved(small_run());
    const std::uint32_t whole = checksum(0, text.data(), text.size());
    for (const std::size_t cut : {std::size_t{0}, std::size_t{1}, text.size() / 3, text.size() - 1, text.size()})
        CHECK(checksum(checksum(0, text.data(), cut), text.data() + cut, text.size() - cut) == whole);
    CHECK(whole == ::crc32(0, reinterpret_cast<const Bytef*>(text.data()), static_cast<uInt>(text.size())));
}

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

TEST_CASE("a checkpoint's header: counts that do not fit and a payload that does not match are refused", "[checkpoint]") {
    const Simulation sim = small_run();
    const std::string file = saved(sim);
    std::uint64_t ng = 0, pairs = 0, len = 0;
    std::memcpy(&len, file.data() + 12, 8);
    std::memcpy(&ng, file.data() + 20, 8);
    std::memcpy(&pairs, file.data() + 44, 8);
    CHECK(len == file.size() - payload_at);
    CHECK(ng == sim.grains());
    CHECK(pairs == sim.contacts().size());
    CHECK_THAT(load_result(with<std::uint64_t>(file, 20, std::uint64_t{1} << 62)), Catch::Contains("header: grain count"));
    CHECK_THAT(load_result(with<std::uint64_t>(file, 28, 7)), Catch::Contains("header: wall grains"));
    CHECK_THAT(load_result(with<std::uint64_t>(file, 44, pairs + 1)), Catch::Contains("payload of"));
    CHECK_THAT(load_result(with<std::uint64_t>(file, 12, len + 8)), Catch::Contains("payload of"));
    CHECK_THAT(load_result(with<std::uint64_t>(file, 44, std::uint64_t{1} << 60)), Catch::Contains("pairs of"));
    // a header that agrees with itself but not with its payload
    CHECK_THAT(load_result(with<std::uint64_t>(file, 20, ng + 2)), Catch::Contains("payload of"));
    CHECK_THAT(load_result(with<std::uint32_t>(file, crc_at, 0u)), Catch::Contains("CRC-32"));
    std::string flipped = file;
    for (std::size_t b = 0; b < 8; ++b) flipped[file.size() / 2 + b] ^= static_cast<char>(0xde);
    CHECK_THAT(load_result(flipped), Catch::Contains("CRC-32"));
}

TEST_CASE("a checkpoint of format 3 (no header, no checksum) loads and continues bit-identically", "[checkpoint]") {
    Simulation sim = small_run();
    const std::string file = saved(sim);
    std::string v3(file.data(), 8);
    const std::uint32_t three = 3;
    v3.append(reinterpret_cast<const char*>(&three), 4);
    v3.append(file, payload_at);  // the payload of format 4 is the body of format 3
    std::istringstream in(v3, std::ios::binary);
    Simulation old = Simulation::load(in);
    sim.step(50);
    old.step(50);
    CHECK(saved(old) == saved(sim));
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

TEST_CASE("a checkpoint with any one byte flipped is refused; behind the checksum it is refused or steps", "[checkpoint]") {
    const Simulation sim = small_run();
    const std::string file = saved(sim);
    std::size_t refused = 0, loaded = 0, sealed_refused = 0, sealed_loaded = 0;
    const std::size_t stride = std::max<std::size_t>(1, file.size() / 1500);
    for (std::size_t at = 0; at < file.size(); at += stride) {
        std::string bad = file;
        bad[at] = static_cast<char>(bad[at] ^ 0xFF);
        (load_result(bad) == "ok" ? loaded : refused) += 1;
        if (at < payload_at) continue;
        // the same flip with a valid CRC-32: the loader's checks alone
        std::istringstream in(resealed(bad), std::ios::binary);
        try {
            Simulation s = Simulation::load(in);
            ++sealed_loaded;
            try {
                s.step(5);  // a flipped value may be valid and blow the run up: that is the physics' error
            } catch (const PhysicsFailure&) {
            }
        } catch (const CheckpointError&) {
            ++sealed_refused;
        }
    }
    CHECK(loaded == 0);  // CRC-32 finds every burst of up to 32 bits
    CHECK(refused > 1000);
    CHECK(sealed_refused > 0);
    CHECK(sealed_loaded > 0);  // a flipped bit of a value that stays valid, only the checksum finds
}
