// The region the particles are drawn in (localization.hpp): inside the walls
// and the cut corners of kFieldLines.
#include <cstdint>

#include "turf/field.hpp"
#include "turf/localization.hpp"

namespace turf {

bool inside_field(mm_q4 x, mm_q4 y) noexcept {
  const std::int64_t ax = x < 0 ? -std::int64_t{x} : x, ay = y < 0 ? -std::int64_t{y} : y;
  return ax <= kFieldHalfLengthMm * kMmOne && ay <= kFieldHalfWidthMm * kMmOne && ax + ay <= kFieldCornerMm * kMmOne;
}

}  // namespace turf
