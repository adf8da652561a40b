// turf: fixed-point number formats and the one rounding rule.
//
// Every format the library uses is defined here, once, with its scale in its
// name (CMSIS habit): a value of type q30 is an int32_t holding x * 2^30.
//
//   q30       dimensionless, 1.0 = 2^30, range [-2, 2): trig results, matrix
//             entries, exp(-x)
//   q16       dimensionless, 1.0 = 2^16: general signed 16.16 values
//   uq16      the same, unsigned (the exp(-x) argument, x >= 0)
//   q14       dimensionless, 1.0 = 2^14, in int16_t: the Hough trig table
//   subpx_q8  image coordinate in pixels, 1/256 px; pixel centres are k * 256
//   mm_q4     length in millimetres, 1/16 mm (range +-134 km)
//   Angle     binary fraction of a turn, 2^32 units = 360 deg (angle.hpp)
//
// Rounding rule, used everywhere a value is narrowed: **to nearest, ties toward
// +infinity** ("round half up"): round(v / 2^s) = floor(v / 2^s + 1/2). It is
// what (v + 2^(s-1)) >> s computes with an arithmetic shift, the cheapest
// correct rounding on the target. The double reference rounds its decisions
// with the same rule (std::floor(v + 0.5)), so decisions compare bit for bit.
#ifndef TURF_FIXED_HPP
#define TURF_FIXED_HPP

#include <cstdint>

namespace turf {

using q30 = std::int32_t;
using q16 = std::int32_t;
using uq16 = std::uint32_t;
using q14 = std::int16_t;
using subpx_q8 = std::int32_t;
using mm_q4 = std::int32_t;

constexpr int kQ30Shift = 30;
constexpr q30 kQ30One = q30{1} << kQ30Shift;
constexpr int kQ16Shift = 16;
constexpr q16 kQ16One = q16{1} << kQ16Shift;
constexpr int kQ14Shift = 14;
constexpr int kSubpxShift = 8;
constexpr subpx_q8 kSubpxOne = subpx_q8{1} << kSubpxShift;
constexpr int kMmShift = 4;
constexpr mm_q4 kMmOne = mm_q4{1} << kMmShift;

// GCC and Clang shift signed values arithmetically (C++20 requires it; C++17
// leaves it implementation-defined). The rounding below relies on it.
static_assert((-1 >> 1) == -1, "arithmetic right shift required");
static_assert((std::int64_t{-3} >> 1) == -2, "arithmetic right shift required");

// round(v / 2^shift), ties toward +infinity. 1 <= shift <= 62, and v must be
// at most INT64_MAX - 2^(shift-1) (always true for products of two int32).
constexpr std::int64_t round_shift(std::int64_t v, int shift) noexcept {
  return (v + (std::int64_t{1} << (shift - 1))) >> shift;
}

// round(v / 2^shift) for 32-bit v, ties toward +infinity; 1 <= shift <= 30 and
// v <= INT32_MAX - 2^(shift-1).
constexpr std::int32_t round_shift32(std::int32_t v, int shift) noexcept {
  return (v + (std::int32_t{1} << (shift - 1))) >> shift;
}

// a * b / 2^30 rounded, for q30 operands, or a q30 factor times a value of
// any format (the result keeps that format). A single 32x32->64 MULT on the
// target. The caller guarantees the rounded result fits int32 (true whenever
// |a| <= 2^30 or |b| <= 2^30, i.e. one factor is at most 1.0 in magnitude).
constexpr q30 mul_q30(q30 a, q30 b) noexcept {
  return static_cast<q30>(round_shift(std::int64_t{a} * b, kQ30Shift));
}

// Number of leading zero bits of x (32 for x == 0). The VR4300 has no CLZ
// instruction (MIPS32 only), so this is a 5-step binary search.
constexpr int clz32(std::uint32_t x) noexcept {
  if (x == 0) return 32;
  int n = 0;
  if ((x & 0xFFFF0000u) == 0) { n += 16; x <<= 16; }
  if ((x & 0xFF000000u) == 0) { n += 8; x <<= 8; }
  if ((x & 0xF0000000u) == 0) { n += 4; x <<= 4; }
  if ((x & 0xC0000000u) == 0) { n += 2; x <<= 2; }
  if ((x & 0x80000000u) == 0) { n += 1; }
  return n;
}

// |v| as an unsigned value, defined for INT32_MIN too.
constexpr std::uint32_t abs_u32(std::int32_t v) noexcept {
  return v < 0 ? 0u - static_cast<std::uint32_t>(v) : static_cast<std::uint32_t>(v);
}

}  // namespace turf

#endif  // TURF_FIXED_HPP
