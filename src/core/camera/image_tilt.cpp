// Thesis sec. 3.6: the image tilt phi (eq. 3.6.7).
#include <cstdint>

#include "turf/camera.hpp"
#include "turf/numerics.hpp"

namespace turf {

// The thesis: phi = -+acos((t11 t22 - t21 t12) / sqrt(t11^2 + t21^2)), minus
// when t32 >= 0. The sine of the same angle is -t32 / sqrt(t11^2 + t21^2)
// (docs/geometry.md), so phi = atan2(-t32, t11 t22 - t21 t12): the same value
// with no acos, which is ill-conditioned near phi = 0, and no square root.
Status image_tilt(const CameraTransform& transform, Angle* phi) noexcept {
  if (phi == nullptr) return Status::invalid_argument;
  const q30(&t)[3][3] = transform.r;
  if (t[1][0] < 0) return Status::looking_backwards;
  const auto cos_term = static_cast<std::int32_t>(
      round_shift(std::int64_t{t[0][0]} * t[1][1] - std::int64_t{t[1][0]} * t[0][1], kQ30Shift));
  Angle a{0};
  if (atan2_angle(-t[2][1], cos_term, &a) != Status::ok) return Status::camera_vertical;
  *phi = a;
  return Status::ok;
}

}  // namespace turf
