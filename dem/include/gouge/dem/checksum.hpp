// SPDX-License-Identifier: MIT
// The CRC-32 that guards the engine's checkpoints, for callers that write checksummed files of their own.
#pragma once

#include <cstddef>
#include <cstdint>

namespace gouge::dem {

/// zlib's CRC-32 (the polynomial of gzip and PNG) of the n bytes at data, continued from crc: 0 starts a new
/// sum, and checksum(checksum(0, a), b) is the sum of a followed by b. Any n (zlib itself takes at most 4 GiB a call).
[[nodiscard]] std::uint32_t checksum(std::uint32_t crc, const char* data, std::size_t n);

}  // namespace gouge::dem
