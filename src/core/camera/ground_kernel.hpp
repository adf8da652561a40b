// Internal: the field point seen at an image point (thesis eq. 3.5.4-3.5.6)
// in 2^-frac_bits mm, shared by ground_point (mm_q4) and the wall/line
// observation (1/256 mm, for the direction of short segments on the field).
#ifndef TURF_CORE_GROUND_KERNEL_HPP
#define TURF_CORE_GROUND_KERNEL_HPP

#include <cstdint>

#include "turf/camera.hpp"

namespace turf {
namespace ground {

// Image points in 1/65536 px (kFinePixelShift; a point between two
// subpx_q8 points stays on the line through them), field points in
// 2^-frac_bits mm, 4 <= frac_bits <= 8. Statuses and the checks on (x, y):
// as ground_point; overflow also when a coordinate does not fit int32.
constexpr int kFinePixelShift = 16;

// The ray (1, u, v) in Sigma_cam of an image point in 1/65536 px (sec. 3.3):
// q16 pixels times q36 slopes (|.| < 2^23 * 2^31), to q30.
inline void pixel_ray(const CameraModel& camera, std::int32_t x, std::int32_t y, q30* u, q30* v) noexcept {
  constexpr int kUp = kFinePixelShift - kSubpxShift;  // q8 to q16
  *u = static_cast<q30>(round_shift((std::int64_t{camera.cx} * (1 << kUp) - x) * camera.ku_q36, 22));
  *v = static_cast<q30>(round_shift((std::int64_t{camera.cy} * (1 << kUp) - y) * camera.kv_q36, 22));
}

// t_i1 + t_i2 u + t_i3 v in q60 (u, v, t in q30): the ray's i-th coordinate
// in Sigma_robot, exact, |.| < 2^62.
constexpr std::int64_t ray_dot(const q30 (&row)[3], q30 u, q30 v) noexcept {
  return std::int64_t{row[0]} * kQ30One + std::int64_t{row[1]} * u + std::int64_t{row[2]} * v;
}

// An image point in q8 pixels to 1/65536 px; false when it is far outside
// any image (4096 px), where the finer unit would overflow.
inline bool fine_point(subpx_q8 x, subpx_q8 y, std::int32_t* fx, std::int32_t* fy) noexcept {
  constexpr subpx_q8 kFar = 4096 * kSubpxOne;
  if (x < -kFar || x > kFar || y < -kFar || y > kFar) return false;
  *fx = x * (1 << (kFinePixelShift - kSubpxShift));
  *fy = y * (1 << (kFinePixelShift - kSubpxShift));
  return true;
}

// Whether an image point in 1/65536 px is in the image: the union of the
// pixels, [-0.5, x_m + 0.5] x [-0.5, y_m + 0.5].
constexpr bool in_image(const CameraModel& camera, std::int32_t x, std::int32_t y) noexcept {
  const std::int32_t half = 1 << (kFinePixelShift - 1);
  return x >= -half && x <= (camera.width - 1) * (1 << kFinePixelShift) + half && y >= -half &&
         y <= (camera.height - 1) * (1 << kFinePixelShift) + half;
}
Status field_point(const CameraTransform& transform, const CameraModel& camera, std::int32_t x_q16,
                   std::int32_t y_q16, int frac_bits, std::int32_t* gx, std::int32_t* gy) noexcept;

}  // namespace ground
}  // namespace turf

#endif  // TURF_CORE_GROUND_KERNEL_HPP
