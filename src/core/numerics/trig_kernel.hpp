// Internal: sin and cos of any Angle from two short Taylor polynomials on one
// octant. constexpr so that the Hough table (tables.cpp) is built from the very
// same arithmetic at compile time.
//
// Reduction: octant o = bam >> 29; inside it the angle, mirrored in odd
// octants, is theta = (pi/2) u with u in [0, 1/2], held in q32 as u32 = r << 2
// (r = the 29 low bits of bam). On [0, pi/4], with w = u^2 (q32, <= 1/4):
//   sin theta = u (S0 + S1 w + ... + S5 w^5),  S_k = (-1)^k (pi/2)^(2k+1)/(2k+1)!
//   cos theta =    C0 + C1 w + ... + C5 w^5,   C_k = (-1)^k (pi/2)^(2k)/(2k)!
// Truncation errors (pi/4)^13/13! = 7e-12 and (pi/4)^12/12! = 1.2e-10, far
// below the q30 steps of the Horner evaluation (series.hpp); the total stays
// below 2^-28 (measured: docs/numerics.md).
#ifndef TURF_CORE_TRIG_KERNEL_HPP
#define TURF_CORE_TRIG_KERNEL_HPP

#include <cstdint>

#include "series.hpp"
#include "turf/angle.hpp"
#include "turf/fixed.hpp"
#include "turf/numerics.hpp"

namespace turf {
namespace trig {

constexpr auto kSin = series::taylor<6>(series::kOneQ62, series::kPiOver2Q62, 1, 2, true);
constexpr auto kCos = series::taylor<6>(series::kOneQ62, series::kPiOver2Q62, 0, 2, true);
static_assert(kCos.c[0] == kQ30One, "cos(0) must be exactly 1");
static_assert(series::alternates_from_positive(kSin) && series::alternates_from_positive(kCos),
              "evaluated as alternating series");

struct Octant {
  std::uint32_t index;  // 0..7, counter-clockwise from 0 deg
  std::uint32_t u;      // angle inside the octant in quarter turns, q32, [0, 2^31]
  std::uint32_t w;      // u^2 in q32, [0, 2^30]
};

constexpr Octant reduce(Angle a) noexcept {
  const std::uint32_t index = a.bam >> 29;
  std::uint32_t r = a.bam & 0x1FFFFFFFu;
  if (index & 1u) r = 0x20000000u - r;  // odd octants measure from their far end
  const std::uint32_t u = r << 2;
  return Octant{index, u, series::mul_hi_u(u, u)};
}

// Both polynomials are alternating series with positive partial sums, so
// they are evaluated unsigned; u, which may be exactly 1/2 = 2^31, too.
constexpr q30 sin_octant(const Octant& o) noexcept {
  return static_cast<q30>(series::mul_hi_u(series::horner_alternating_q30(kSin, o.w), o.u));
}
constexpr q30 cos_octant(const Octant& o) noexcept {
  return static_cast<q30>(series::horner_alternating_q30(kCos, o.w));
}

// Octants 1, 2, 5, 6 exchange sin and cos; sin is negative in octants 4-7,
// cos in octants 2-5.
constexpr bool swaps(std::uint32_t o) noexcept { return ((o + 1u) & 2u) != 0; }
constexpr bool sin_negative(std::uint32_t o) noexcept { return o >= 4u; }
constexpr bool cos_negative(std::uint32_t o) noexcept { return ((o + 2u) & 4u) != 0; }

constexpr q30 sin(Angle a) noexcept {
  const Octant o = reduce(a);
  const q30 v = swaps(o.index) ? cos_octant(o) : sin_octant(o);
  return sin_negative(o.index) ? -v : v;
}

constexpr q30 cos(Angle a) noexcept {
  const Octant o = reduce(a);
  const q30 v = swaps(o.index) ? sin_octant(o) : cos_octant(o);
  return cos_negative(o.index) ? -v : v;
}

constexpr SinCos sincos(Angle a) noexcept {
  const Octant o = reduce(a);
  const q30 s = sin_octant(o);
  const q30 c = cos_octant(o);
  const q30 sin_v = swaps(o.index) ? c : s;
  const q30 cos_v = swaps(o.index) ? s : c;
  return SinCos{sin_negative(o.index) ? -sin_v : sin_v, cos_negative(o.index) ? -cos_v : cos_v};
}

}  // namespace trig
}  // namespace turf

#endif  // TURF_CORE_TRIG_KERNEL_HPP
