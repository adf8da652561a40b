// Internal: the image tilt phi (eq. 3.6.7) on the Hough table's 2 deg grid,
// with its cosine and sine from kHoughTrig (q14; the thesis's table at 0, 2,
// ..., 178 deg), as the robot step's foot search and the landmark step's
// vertical use it. The double references read the same declared table.
#ifndef TURF_CORE_TILT_TRIG_KERNEL_HPP
#define TURF_CORE_TILT_TRIG_KERNEL_HPP

#include <cstdint>

#include "turf/angle.hpp"
#include "turf/fixed.hpp"
#include "turf/tables.hpp"

namespace turf {
namespace tilt {

// phi in 2 deg steps, rounded half up: k = round(phi_bam 180 / 2^32) =
// round(phi_bam 45 / 2^30), in -89 .. 90 (-180 deg is 180).
inline int step_of(Angle phi) noexcept {
  const int k = static_cast<int>(round_shift(std::int64_t{phi.signed_bam()} * 45, 30));
  return k == -kHoughAngles ? kHoughAngles : k;
}

// cos and sin of 2k deg, k in -90 .. 90: cos(-t) = cos t, sin(-t) = -sin t,
// and 180 deg is (-1, 0).
inline void trig_of_step(int k, std::int32_t* c, std::int32_t* s) noexcept {
  const int m = k < 0 ? -k : k;
  if (m >= kHoughAngles) {
    *c = -(1 << kQ14Shift);
    *s = 0;
    return;
  }
  *c = kHoughTrig.cos[m];
  *s = k < 0 ? -kHoughTrig.sin[m] : kHoughTrig.sin[m];
}

}  // namespace tilt
}  // namespace turf

#endif  // TURF_CORE_TILT_TRIG_KERNEL_HPP
