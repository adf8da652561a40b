// A robot's foot pixel to the field (thesis sec. 2.4.3, 3.5): its position
// in Sigma_robot and its distance.
#include <cstdint>

#include "turf/numerics.hpp"
#include "turf/robots.hpp"

namespace turf {

Status observe_foot(const FootSearch& search, FootRule rule, const CameraTransform& transform,
                    const CameraModel& camera, RobotObservation* out) noexcept {
  if (out == nullptr || (rule != FootRule::pixel && rule != FootRule::edge)) return Status::invalid_argument;
  RobotObservation o{Status::ok, GroundPoint{0, 0}, 0, search.found};
  subpx_q8 x = search.foot_x * kSubpxOne, y = search.foot_y * kSubpxOne;
  if (rule == FootRule::edge && search.found) {
    // The carpet's first sample is start + t step (t = carpet_distance); it
    // begins between it and the one before: (2 t - 1) / 2 steps from the
    // start, from 1/16384 px to 1/256 px rounded half up (|.| < 2^22: fits).
    const int i = search.chosen, t2 = 2 * search.carpet_distance - 1;
    constexpr int kDown = kPxQ14Shift - kSubpxShift + 1;  // and the / 2
    x = round_shift32(2 * search.start_x[i] + t2 * search.step_x, kDown);
    y = round_shift32(2 * search.start_y[i] + t2 * search.step_y, kDown);
  }
  o.status = ground_point(transform, camera, x, y, &o.position);
  if (o.status == Status::ok) {
    const std::int64_t gx = o.position.x, gy = o.position.y;  // mm_q4
    // Within 8.4 km along the optical axis (ground_point), so |.| < 2^28: fits.
    o.distance = static_cast<mm_q4>(isqrt64(static_cast<std::uint64_t>(gx * gx + gy * gy)));
  }
  *out = o;
  return o.status;
}

}  // namespace turf
