// Internal: bit counting for the field mask (lines.hpp) and the particle
// filter's weights (localization.hpp). MIPS II has no
// population count and no count-leading-zeros instruction.
#ifndef TURF_CORE_BITS_HPP
#define TURF_CORE_BITS_HPP

#include <cstdint>

#include "turf/fixed.hpp"

namespace turf {
namespace bits {

// The number of set bits (Hacker's Delight 5-1): 12 operations, no table.
constexpr int popcount32(std::uint32_t v) noexcept {
  v = v - ((v >> 1) & 0x55555555u);
  v = (v & 0x33333333u) + ((v >> 2) & 0x33333333u);
  v = (v + (v >> 4)) & 0x0F0F0F0Fu;
  v = v + (v >> 8);
  v = v + (v >> 16);
  return static_cast<int>(v & 0x3Fu);
}

// Bits 0 .. n-1 set, 0 <= n <= 32.
constexpr std::uint32_t low_bits(int n) noexcept { return n >= 32 ? 0xFFFFFFFFu : (1u << n) - 1u; }

// The index of the highest set bit of v > 0 (0 .. 63).
constexpr int highest_bit64(std::uint64_t v) noexcept {
  const auto hi = static_cast<std::uint32_t>(v >> 32);
  return hi != 0 ? 63 - clz32(hi) : 31 - clz32(static_cast<std::uint32_t>(v));
}

}  // namespace bits
}  // namespace turf

#endif  // TURF_CORE_BITS_HPP
