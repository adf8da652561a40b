// Thesis sec. 3.5: an image point to the field (eq. 3.5.4-3.5.6).
#include <cstdint>

#include "ground_kernel.hpp"
#include "turf/camera.hpp"
#include "turf/numerics.hpp"

namespace turf {

namespace {

// t_i4 + N_i x_c in 2^-frac_bits mm (eq. 3.5.5-3.5.6 with x_c from 3.5.4):
// N_i in q30 times x_c in 1/256 mm is q38; t_i4 is mm_q16. False when the
// value does not fit int32 (never for mm_q4, which holds 134 km).
constexpr bool coordinate(mm_q16 t_i4, q30 n_i, std::int32_t xc_q8, int frac_bits, std::int32_t* out) noexcept {
  const std::int64_t v = round_shift(std::int64_t{t_i4} * (1 << 22) + std::int64_t{n_i} * xc_q8, 38 - frac_bits);
  *out = static_cast<std::int32_t>(v);
  return v >= INT32_MIN && v <= INT32_MAX;
}

}  // namespace

namespace ground {

Status field_point(const CameraTransform& transform, const CameraModel& camera, std::int32_t x, std::int32_t y,
                   int frac_bits, std::int32_t* gx, std::int32_t* gy) noexcept {
  if (!in_image(camera, x, y)) return Status::outside_image;
  const mm_q16 t34 = transform.t[2];
  if (t34 <= 0) return Status::camera_below_ground;
  q30 u = 0, v = 0;
  pixel_ray(camera, x, y, &u, &v);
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
  std::int32_t x_out = 0, y_out = 0;
  if (!coordinate(transform.t[0], nx, xc_q8, frac_bits, &x_out) ||
      !coordinate(transform.t[1], ny, xc_q8, frac_bits, &y_out)) {
    return Status::overflow;
  }
  *gx = x_out;
  *gy = y_out;
  return Status::ok;
}

}  // namespace ground

Status ground_point(const CameraTransform& transform, const CameraModel& camera, subpx_q8 x, subpx_q8 y,
                    GroundPoint* out) noexcept {
  if (out == nullptr) return Status::invalid_argument;
  std::int32_t fx = 0, fy = 0, gx = 0, gy = 0;
  if (!ground::fine_point(x, y, &fx, &fy)) return Status::outside_image;
  const Status s = ground::field_point(transform, camera, fx, fy, kMmShift, &gx, &gy);
  if (s == Status::ok) *out = GroundPoint{gx, gy};
  return s;
}

}  // namespace turf
