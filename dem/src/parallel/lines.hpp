// SPDX-License-Identifier: MIT
// Internal to the engine (not installed): arrays of whole cache lines, for the data that one thread of a team
// writes while another reads nearby data.
#pragma once

#include <cstddef>
#include <new>
#include <vector>

namespace gouge::dem::detail {

/// Allocator of whole cache lines: an array shares no line with another heap block. A std::vector's block would
/// otherwise begin or end on a line that holds the neighbouring block's end or start: e.g. the top wall's grains in
/// one array, which the last thread of a team writes every step, beside grain 0's in the next, which the first
/// thread reads. A line that two cores use, one of them writing, travels between them at every use (~80 ns on
/// the 2-vCPU benchmark host).
template <class T>
struct LineAllocator {
    using value_type = T;
    static constexpr std::size_t line = 64;
    LineAllocator() noexcept = default;
    template <class U>
    LineAllocator(const LineAllocator<U>&) noexcept {}  // NOLINT: converting, as the standard allocators
    [[nodiscard]] T* allocate(std::size_t n) {
        if (n > (static_cast<std::size_t>(-1) - line) / sizeof(T)) throw std::bad_array_new_length();
        return static_cast<T*>(::operator new (bytes(n), std::align_val_t{line}));
    }
    void deallocate(T* p, std::size_t n) noexcept { ::operator delete (p, bytes(n), std::align_val_t{line}); }
    template <class U>
    bool operator==(const LineAllocator<U>&) const noexcept {
        return true;
    }

private:
    static std::size_t bytes(std::size_t n) noexcept { return (n * sizeof(T) + line - 1) / line * line; }
};

/// A std::vector of whole cache lines.
template <class T>
using LineVector = std::vector<T, LineAllocator<T>>;

}  // namespace gouge::dem::detail
