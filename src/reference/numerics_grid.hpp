// The input grids over which the numerics are validated (tests, `turf
// numerics`) and timed (bench/cycle_harness.cpp): one definition, so that the
// cycle figures are medians over exactly the points whose errors are reported.
// Integer-only and deterministic, so every ISA sees the same points.
#ifndef TURF_REFERENCE_NUMERICS_GRID_HPP
#define TURF_REFERENCE_NUMERICS_GRID_HPP

#include <cstdint>

#include "turf/numerics.hpp"

namespace turf {
namespace grid {

// Deterministic scrambling for "random" grid points (a 32-bit LCG step).
constexpr std::uint32_t scramble(std::uint32_t i) noexcept { return i * 1664525u + 1013904223u; }

// ---- sin / cos: the octant boundaries and their neighbours, then 2^18
// angles 2^14 units (0.0014 deg) apart, each nudged by a pseudo-random offset
// so that the low bits vary too.
constexpr std::uint32_t kAngleEdges = 8 * 3;
constexpr std::uint32_t kAnglePoints = kAngleEdges + (1u << 18);
constexpr Angle angle_point(std::uint32_t i) noexcept {
  if (i < kAngleEdges) return Angle{(i / 3) * 0x20000000u + (i % 3) - 1u};
  const std::uint32_t k = i - kAngleEdges;
  return Angle{(k << 14) + (scramble(k) >> 18)};
}

// ---- atan2: the extreme pairs, every pair in a 65x65 box around the origin,
// and 4096 directions on each of 11 circles of radius 1 .. 2^31 - 1.
struct Vector {
  std::int32_t y;
  std::int32_t x;
};
constexpr std::int32_t kExtremes[] = {INT32_MIN, INT32_MIN + 1, -1, 0, 1, INT32_MAX};
constexpr std::uint32_t kExtremePairs = 36;
constexpr std::int32_t kBoxHalf = 32;
constexpr std::uint32_t kBoxPoints = (2 * kBoxHalf + 1) * (2 * kBoxHalf + 1);
constexpr std::int32_t kRadii[] = {1, 2, 3, 7, 100, 1000, 46340, 1 << 20, 1 << 24, 1 << 30, INT32_MAX};
constexpr std::uint32_t kDirections = 4096;
constexpr std::uint32_t kVectorPoints = kExtremePairs + kBoxPoints + 11 * kDirections;
// Includes (0, 0) twice (extremes, box): the domain error case.
inline Vector vector_point(std::uint32_t i) noexcept {
  if (i < kExtremePairs) return Vector{kExtremes[i / 6], kExtremes[i % 6]};
  i -= kExtremePairs;
  if (i < kBoxPoints) {
    const auto side = static_cast<std::int32_t>(2 * kBoxHalf + 1);
    const auto j = static_cast<std::int32_t>(i);
    return Vector{j / side - kBoxHalf, j % side - kBoxHalf};
  }
  i -= kBoxPoints;
  const std::int64_t r = kRadii[i / kDirections];
  const SinCos sc = sincos_q30(Angle{(i % kDirections) * (0xFFFFFFFFu / kDirections + 1u) + (scramble(i) >> 20)});
  return Vector{static_cast<std::int32_t>(round_shift(r * sc.sin, 30)),
                static_cast<std::int32_t>(round_shift(r * sc.cos, 30))};
}

// ---- isqrt32: every n below 2^20; k^2 - 1, k^2, k^2 + 1 for k = 2^10 .. 2^16
// (2^32 for k = 2^16 wraps to 0, 1: harmless); the top value; 2^18 pseudo-random n.
constexpr std::uint32_t kSqrtSmall = 1u << 20;
constexpr std::uint32_t kSqrtSquares = 3 * ((1u << 16) - (1u << 10) + 1);
constexpr std::uint32_t kSqrtRandom = 1u << 18;
constexpr std::uint32_t kSqrtPoints = kSqrtSmall + kSqrtSquares + 1 + kSqrtRandom;
constexpr std::uint32_t sqrt_point(std::uint32_t i) noexcept {
  if (i < kSqrtSmall) return i;
  i -= kSqrtSmall;
  if (i < kSqrtSquares) {
    const std::uint32_t k = (1u << 10) + i / 3;
    return k * k + (i % 3) - 1u;
  }
  i -= kSqrtSquares;
  if (i == 0) return 0xFFFFFFFFu;
  return scramble(scramble(i));
}

// ---- isqrt64: the range ends; k^2 - 1, k^2, k^2 + 1 for pseudo-random k of
// every magnitude up to 2^32 - 1; pseudo-random n of every magnitude.
constexpr std::uint32_t kSqrt64Points = 3 + 3 * (1u << 15) + (1u << 15);
constexpr std::uint64_t sqrt64_point(std::uint32_t i) noexcept {
  if (i < 3) return i == 2 ? ~std::uint64_t{0} : i;
  i -= 3;
  if (i < 3 * (1u << 15)) {
    const std::uint32_t j = i / 3;
    const std::uint64_t k = scramble(j) >> (j % 32);
    return k * k + (i % 3) - 1u;
  }
  i -= 3 * (1u << 15);
  const std::uint64_t n = (std::uint64_t{scramble(i)} << 32) | scramble(scramble(i));
  return n >> (i % 64);
}

// ---- exp(-x): x from 0 to 16 in steps of 4/65536, then 4096 points beyond
// 16 up to the largest argument (where the result underflows to 0).
constexpr std::uint32_t kExpDense = 16 * 65536 / 4 + 1;
constexpr std::uint32_t kExpTail = 4096;
constexpr std::uint32_t kExpPoints = kExpDense + kExpTail;
constexpr uq16 exp_point(std::uint32_t i) noexcept {
  if (i < kExpDense) return 4u * i;
  i -= kExpDense;
  if (i + 1 == kExpTail) return 0xFFFFFFFFu;
  return 16u * 65536u + i * ((0xFFFFFFFFu - 16u * 65536u) / kExpTail);
}
constexpr uq16 kExpBoundedLimit = 16u * 65536u;  // the bound holds on [0, 16]

// ---- udiv64_32 and div_round: pseudo-random operands of every magnitude.
constexpr std::uint32_t kDivPoints = 1u << 16;  // for all three division grids
struct Division {
  std::uint64_t num;
  std::uint32_t den;
};
constexpr Division division_point(std::uint32_t i) noexcept {
  const std::uint32_t a = scramble(i), b = scramble(a), c = scramble(b);
  const std::uint32_t den_bits = 1 + i % 32;
  std::uint32_t den = den_bits == 32 ? c : (c & ((1u << den_bits) - 1u));
  if (den == 0) den = 1;
  // num < den * 2^32: a high word below den, any low word.
  const std::uint32_t hi = (i / 32) % 2 ? a % den : 0;
  return Division{(std::uint64_t{hi} << 32) | b, den};
}

struct RoundedDivision {
  std::int32_t num;
  std::int32_t den;
  int frac_bits;
};
constexpr RoundedDivision rounded_division_point(std::uint32_t i) noexcept {
  const std::uint32_t a = scramble(i + 77u), b = scramble(a), c = scramble(b);
  const int frac_bits = static_cast<int>(c % 32);
  const std::uint32_t num_bits = 1 + (c >> 8) % 31, den_bits = 1 + (c >> 16) % 31;
  auto num = static_cast<std::int32_t>(a & ((1u << num_bits) - 1u));
  auto den = static_cast<std::int32_t>(b & ((1u << den_bits) - 1u));
  if (a & 0x80000000u) num = -num;
  if (b & 0x80000000u) den = -den;
  if (den == 0) den = (i % 2) ? 1 : -3;
  return RoundedDivision{num, den, frac_bits};
}

// div64_round: num = q0 * den + r0 with |r0| < |den|, so the exact result is
// q0 - 1, q0 or q0 + 1; q0 of every magnitude, a few beyond int32 (overflow).
struct WideDivision {
  std::int64_t num;
  std::int32_t den;
};
constexpr WideDivision wide_division_point(std::uint32_t i) noexcept {
  const std::uint32_t a = scramble(i + 991u), b = scramble(a), c = scramble(b);
  std::int64_t den = static_cast<std::int64_t>(b >> (b % 31)) + 1;  // 1 .. 2^32
  if (den > INT32_MAX) den = INT32_MAX;
  if (c & 1u) den = -den;
  std::int64_t q0 = static_cast<std::int64_t>(std::uint64_t{a} >> (c % 32 + 1));  // 0 .. 2^31
  if (c & 2u) q0 = -q0;
  if (i % 64 == 0) q0 *= 3;  // some quotients beyond int32
  const std::int64_t span = den < 0 ? -den : den;
  const std::int64_t r0 = static_cast<std::int64_t>(c % static_cast<std::uint32_t>(span)) * ((c & 4u) ? -1 : 1);
  return WideDivision{q0 * den + r0, static_cast<std::int32_t>(den)};
}

}  // namespace grid
}  // namespace turf

#endif  // TURF_REFERENCE_NUMERICS_GRID_HPP
