// turf: angles as a binary fraction of a turn.
//
// An Angle holds `bam` ("binary angular measurement"): 2^32 units per turn, so
// 2^30 is 90 deg and one unit is 8.38e-8 deg. Sums and differences wrap
// around the circle for free (unsigned arithmetic), which is why the library
// never needs to normalise an angle. Read as signed, bam covers [-180, 180);
// angle_to_deg_q16 reports the thesis's range (-180, 180].
#ifndef TURF_ANGLE_HPP
#define TURF_ANGLE_HPP

#include <cstdint>

#include "turf/fixed.hpp"

namespace turf {

struct Angle {
  std::uint32_t bam;  // 2^32 units per turn

  // bam read as a signed value in [-2^31, 2^31), i.e. [-180, 180) deg.
  constexpr std::int32_t signed_bam() const noexcept {
    return bam >= 0x80000000u ? -static_cast<std::int32_t>(~bam) - 1
                              : static_cast<std::int32_t>(bam);
  }
};

constexpr Angle operator+(Angle a, Angle b) noexcept { return Angle{a.bam + b.bam}; }
constexpr Angle operator-(Angle a, Angle b) noexcept { return Angle{a.bam - b.bam}; }
constexpr Angle operator-(Angle a) noexcept { return Angle{0u - a.bam}; }
constexpr bool operator==(Angle a, Angle b) noexcept { return a.bam == b.bam; }
constexpr bool operator!=(Angle a, Angle b) noexcept { return a.bam != b.bam; }

constexpr Angle kAngleQuarterTurn{0x40000000u};
constexpr Angle kAngleHalfTurn{0x80000000u};

// Degrees in q16 (1 deg = 65536) to an Angle, rounded to the nearest unit
// (ties toward +infinity). Any int32 input is valid; it wraps modulo 360 deg.
//   bam = round(deg_q16 * 2^32 / (360 * 2^16)) = round(deg_q16 * 8192 / 45).
// Splitting deg_q16 = 45 q + r (floor division, 0 <= r < 45) keeps every
// product in 32 bits: bam = 8192 q + round(8192 r / 45), modulo 2^32.
constexpr Angle angle_from_deg_q16(std::int32_t deg_q16) noexcept {
  std::int32_t quot = deg_q16 / 45;
  std::int32_t rem = deg_q16 - quot * 45;
  if (rem < 0) {
    rem += 45;
    --quot;
  }
  const std::uint32_t frac = (static_cast<std::uint32_t>(rem) * 16384u + 45u) / 90u;
  return Angle{static_cast<std::uint32_t>(quot) * 8192u + frac};
}

// Whole degrees to an Angle; |deg| < 32768.
constexpr Angle angle_from_deg(std::int32_t deg) noexcept {
  return angle_from_deg_q16(deg * kQ16One);
}

// An Angle in degrees, q16, rounded to nearest (ties toward +infinity), in the
// thesis's range (-180, 180] deg: -180 is reported as +180.
constexpr std::int32_t angle_to_deg_q16(Angle a) noexcept {
  // round(s * 360 * 2^16 / 2^32) = round(s * 45 / 2^13); one 32x32 multiply.
  const auto deg = static_cast<std::int32_t>(round_shift(std::int64_t{a.signed_bam()} * 45, 13));
  constexpr std::int32_t kHalfTurnDeg = 180 * kQ16One;
  return deg == -kHalfTurnDeg ? kHalfTurnDeg : deg;
}

}  // namespace turf

#endif  // TURF_ANGLE_HPP
