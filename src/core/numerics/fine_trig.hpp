// Internal: sin and cos of any Angle from kSinTable (a quarter wave at 512
// steps), interpolated linearly: |error| < (pi / 1024)^2 / 8 = 1.2e-6 (plus
// half a q30 unit). About a fifth of sincos_q30's cycles: the particle
// filter's per-particle rotations (localization.hpp) use it.
#ifndef TURF_CORE_FINE_TRIG_HPP
#define TURF_CORE_FINE_TRIG_HPP

#include <cstdint>

#include "turf/angle.hpp"
#include "turf/fixed.hpp"
#include "turf/numerics.hpp"
#include "turf/tables.hpp"

namespace turf {
namespace fine_trig {

// sin of an angle in [0, 90] deg given as r = bam in [0, 2^30]: 9 bits of
// table index, the next 16 bits interpolate (the 5 below are dropped).
inline q30 sin_quarter(std::uint32_t r) noexcept {
  const std::uint32_t i = r >> 21;
  if (i >= kSinTableSteps) return kSinTable.v[kSinTableSteps];
  const q30 a = kSinTable.v[i], b = kSinTable.v[i + 1];
  const std::uint32_t f = (r >> 5) & 0xFFFFu;
  // 0 <= b - a < 2^22 (sin rises over the quarter) times f < 2^16: one MULTU,
  // and the product's >> 16 fits an int32.
  return a + static_cast<q30>((std::uint64_t{static_cast<std::uint32_t>(b - a)} * f) >> 16);
}

// The sin and cos of quadrant * 90 deg + r from s = sin r, c = cos r (any
// struct of two int32: sin, cos).
template <typename SinAndCos>
inline SinAndCos by_quadrant(std::uint32_t quadrant, std::int32_t s, std::int32_t c) noexcept {
  switch (quadrant) {
    case 0: return {s, c};
    case 1: return {c, -s};
    case 2: return {-s, -c};
    default: return {-c, s};
  }
}

inline SinCos sincos(Angle a) noexcept {
  const std::uint32_t r = a.bam & 0x3FFFFFFFu;
  return by_quadrant<SinCos>(a.bam >> 30, sin_quarter(r), sin_quarter(0x40000000u - r));  // sin r, cos r
}

}  // namespace fine_trig
}  // namespace turf

#endif  // TURF_CORE_FINE_TRIG_HPP
