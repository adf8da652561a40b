// Thesis sec. 3.5: an image point to the field (eq. 3.5.4-3.5.6).
#include <cstdint>

#include "turf/camera.hpp"
#include "turf/numerics.hpp"

namespace turf {

namespace {

// t_i1 + t_i2 u + t_i3 v in q60 (u, v, t in q30): exact, |.| < 2^62.
constexpr std::int64_t ray_dot(const q30 (&row)[3], q30 u, q30 v) noexcept {
  return std::int64_t{row[0]} * kQ30One + std::int64_t{row[1]} * u + std::int64_t{row[2]} * v;
}

// t_i4 + N_i x_c in mm_q4 (eq. 3.5.5-3.5.6 with x_c from 3.5.4): N_i in
// q30 times x_c in 1/256 mm is q38; t_i4 is mm_q16.
constexpr mm_q4 coordinate(mm_q16 t_i4, q30 n_i, std::int32_t xc_q8) noexcept {
  return static_cast<mm_q4>(round_shift(std::int64_t{t_i4} * (1 << 22) + std::int64_t{n_i} * xc_q8, 34));
}

}  // namespace

Status ground_point(const CameraTransform& transform, const CameraModel& camera, subpx_q8 x, subpx_q8 y,
                    GroundPoint* out) noexcept {
  if (out == nullptr) return Status::invalid_argument;
  const subpx_q8 half = kSubpxOne / 2;
  if (x < -half || x > (camera.width - 1) * kSubpxOne + half || y < -half ||
      y > (camera.height - 1) * kSubpxOne + half) {
    return Status::outside_image;
  }
  const mm_q16 t34 = transform.t[2];
  if (t34 <= 0) return Status::camera_below_ground;
  // The ray (1, u, v) in Sigma_cam (sec. 3.3): q8 pixels times q36 slopes, to q30.
  const auto u = static_cast<q30>(round_shift(std::int64_t{camera.cx - x} * camera.ku_q36, 14));
  const auto v = static_cast<q30>(round_shift(std::int64_t{camera.cy - y} * camera.kv_q36, 14));
  // The ray meets z_r = 0 at x_c = -t34 / D (eq. 3.5.4): in front of the lens iff D < 0.
  const std::int64_t d60 = ray_dot(transform.r[2], u, v);
  if (d60 == 0) return Status::ray_parallel;
  if (d60 > 0) return Status::behind_camera;
  const auto d = static_cast<q30>(round_shift(d60, kQ30Shift));
  // x_c = -t34 / D, the distance along the optical axis, in 1/256 mm: one
  // division serves both coordinates. Beyond 8.4 km it does not fit.
  std::int32_t xc_q8 = 0;
  if (d == 0 || div64_round(-std::int64_t{t34} * (1 << 22), d, &xc_q8) != Status::ok) return Status::overflow;
  const auto nx = static_cast<q30>(round_shift(ray_dot(transform.r[0], u, v), kQ30Shift));
  const auto ny = static_cast<q30>(round_shift(ray_dot(transform.r[1], u, v), kQ30Shift));
  *out = GroundPoint{coordinate(transform.t[0], nx, xc_q8), coordinate(transform.t[1], ny, xc_q8)};
  return Status::ok;
}

}  // namespace turf
