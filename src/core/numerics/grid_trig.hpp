// Internal: sin and cos in q12 of the nearest of 2,048 directions a turn
// (ties up): kSinTable's entry at the rounded index, rounded to q12. The
// particle filter's per-particle rotations and its circular mean
// (localization.hpp bounds what the grid costs; a test checks all 2,048
// against libm's, rounded).
#ifndef TURF_CORE_GRID_TRIG_HPP
#define TURF_CORE_GRID_TRIG_HPP

#include <cstdint>

#include "core/numerics/fine_trig.hpp"
#include "turf/angle.hpp"
#include "turf/tables.hpp"

namespace turf {
namespace grid_trig {

struct SinCosQ12 {
  std::int32_t sin, cos;
};

inline SinCosQ12 sincos(Angle a) noexcept {
  const std::uint32_t i = ((a.bam & 0x3FFFFFFFu) + (1u << 20)) >> 21;  // 0 .. kSinTableSteps
  const std::int32_t s = (kSinTable.v[i] + (1 << 17)) >> 18, c = (kSinTable.v[kSinTableSteps - i] + (1 << 17)) >> 18;
  return fine_trig::by_quadrant<SinCosQ12>(a.bam >> 30, s, c);
}

}  // namespace grid_trig
}  // namespace turf

#endif  // TURF_CORE_GRID_TRIG_HPP
