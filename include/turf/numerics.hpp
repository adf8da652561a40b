// turf: integer-only elementary functions (sin, cos, atan2, sqrt, exp(-x),
// division without 64-bit division). No libm, no floating point, no tables
// beyond const data; every function is deterministic to the bit on every ISA.
//
// Total functions (defined for every input) return their value; functions
// that can fail return a Status and write their result through a pointer only
// on success. Error bounds are measured against libm in double by the tests
// and listed, with cycle counts on the VR4300, in docs/numerics.md.
#ifndef TURF_NUMERICS_HPP
#define TURF_NUMERICS_HPP

#include <cstdint>

#include "turf/angle.hpp"
#include "turf/fixed.hpp"
#include "turf/status.hpp"

namespace turf {

struct SinCos {
  q30 sin;
  q30 cos;
};

// sin(a), cos(a) in q30 for any angle; |error| < 2^-28.
q30 sin_q30(Angle a) noexcept;
q30 cos_q30(Angle a) noexcept;
// Both at once, sharing the argument reduction.
SinCos sincos_q30(Angle a) noexcept;

// The direction of the vector (x, y), i.e. atan2(y, x), for any int32 pair but
// (0, 0), which gives Status::domain_error. The result is in (-180, 180] deg
// read as angle_to_deg_q16; |error| < 1e-6 deg.
// Statuses: domain_error (x == y == 0), invalid_argument (out == nullptr).
Status atan2_angle(std::int32_t y, std::int32_t x, Angle* out) noexcept;

// floor(sqrt(n)) exactly, for every 32-bit n.
std::uint32_t isqrt32(std::uint32_t n) noexcept;

// floor(sqrt(n)) exactly, for every 64-bit n (the root fits 32 bits). E.g.
// isqrt64(uint64(v_q30) << 30) is sqrt(v) in q30, truncated.
std::uint32_t isqrt64(std::uint64_t n) noexcept;

// exp(-x) in q30 for x >= 0 in uq16 (x = x_uq16 / 65536, up to 65536);
// |error| < 2^-28. Underflows to 0 for x > 21.5 (exp(-x) < 2^-31).
q30 exp_neg_q30(uq16 x) noexcept;

// quot = floor(num / den), rem = num - quot * den, for a 64-bit numerator and
// a 32-bit divisor with a 32-bit quotient, using two 32-bit DIVU instead of
// libgcc's 64-bit division (Knuth's algorithm D with 16-bit digits; Hacker's
// Delight 9-3). rem may be nullptr.
// Statuses: division_by_zero (den == 0), overflow (num >= den * 2^32),
// invalid_argument (quot == nullptr).
Status udiv64_32(std::uint64_t num, std::uint32_t den, std::uint32_t* quot,
                 std::uint32_t* rem) noexcept;

// round(num / den) in int32, rounded to nearest, ties toward +infinity, for a
// 64-bit numerator, without 64-bit division (udiv64_32 on the magnitudes).
// Statuses: division_by_zero, overflow (result outside int32),
// invalid_argument (out == nullptr).
Status div64_round(std::int64_t num, std::int32_t den, std::int32_t* out) noexcept;

// round(num * 2^frac_bits / den) in int32, rounded to nearest, ties toward
// +infinity (the library's rule, fixed.hpp); 0 <= frac_bits <= 31.
// E.g. frac_bits = 30 gives the q30 ratio of two integers.
// Statuses: division_by_zero, overflow (result outside int32),
// invalid_argument (frac_bits out of range, out == nullptr).
Status div_round(std::int32_t num, std::int32_t den, int frac_bits, std::int32_t* out) noexcept;

}  // namespace turf

#endif  // TURF_NUMERICS_HPP
