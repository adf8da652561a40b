// docs/landmarks.md, "Distance": the pillar's distance from the apparent
// height of its two bands, its bearing from the ray where they meet.
#include <cstdint>

#include "core/camera/ground_kernel.hpp"
#include "turf/landmarks.hpp"
#include "turf/numerics.hpp"

namespace turf {

namespace {

// An image point's ray in Sigma_robot (q30), with its horizontal length.
struct Ray {
  q30 x, y, z;
  std::int32_t horizontal;  // |(x, y)|, q30
};

Status ray_of(const CameraTransform& transform, const CameraModel& camera, subpx_q8 px, subpx_q8 py, Ray* out) {
  std::int32_t x = 0, y = 0;
  if (!ground::fine_point(px, py, &x, &y) || !ground::in_image(camera, x, y)) return Status::outside_image;
  q30 u = 0, v = 0;
  ground::pixel_ray(camera, x, y, &u, &v);
  out->x = static_cast<q30>(round_shift(ground::ray_dot(transform.r[0], u, v), kQ30Shift));
  out->y = static_cast<q30>(round_shift(ground::ray_dot(transform.r[1], u, v), kQ30Shift));
  out->z = static_cast<q30>(round_shift(ground::ray_dot(transform.r[2], u, v), kQ30Shift));
  // |N| < 1.3 (the slopes are below 0.5): the length fits int32 in q30.
  out->horizontal = static_cast<std::int32_t>(isqrt64(static_cast<std::uint64_t>(std::int64_t{out->x} * out->x) +
                                                      static_cast<std::uint64_t>(std::int64_t{out->y} * out->y)));
  return out->horizontal == 0 ? Status::domain_error : Status::ok;
}

// tan e = N_z / |N_xy| in q30; overflow from 63 deg (tan e >= 2).
Status elevation(const Ray& r, std::int32_t* tan_q30) {
  return div64_round(std::int64_t{r.z} * kQ30One, r.horizontal, tan_q30);
}

// The lens-to-axis distance along the ray, d + radius (mm_q4), to the reading.
Status reading_at(const CameraTransform& transform, const Ray& m, std::int64_t axis_q4, LandmarkReading* out) {
  std::int32_t dx = 0, dy = 0;
  if (axis_q4 > INT32_MAX || div64_round(axis_q4 * m.x, m.horizontal, &dx) != Status::ok ||
      div64_round(axis_q4 * m.y, m.horizontal, &dy) != Status::ok) {
    return Status::overflow;
  }
  const std::int64_t px = round_shift(transform.t[0], kMm16Shift - kMmShift) + dx;
  const std::int64_t py = round_shift(transform.t[1], kMm16Shift - kMmShift) + dy;
  if (px <= INT32_MIN || px > INT32_MAX || py < INT32_MIN || py > INT32_MAX) return Status::overflow;
  const auto distance = isqrt64(static_cast<std::uint64_t>(px * px) + static_cast<std::uint64_t>(py * py));
  if (distance == 0 || distance > INT32_MAX) return distance == 0 ? Status::domain_error : Status::overflow;
  out->distance = static_cast<mm_q4>(distance);
  return atan2_angle(static_cast<std::int32_t>(-px), static_cast<std::int32_t>(py), &out->bearing);
}

}  // namespace

Status measure_landmark(const CameraTransform& transform, const CameraModel& camera,
                        LandmarkSighting* sighting) noexcept {
  if (sighting == nullptr) return Status::invalid_argument;
  LandmarkSighting& s = *sighting;
  if (s.status != Status::ok) return s.status;
  Ray top{}, bottom{}, centre{};
  std::int32_t tan_top = 0, tan_bottom = 0;
  Status status = ray_of(transform, camera, s.top_x, s.top_y, &top);
  if (status == Status::ok) status = ray_of(transform, camera, s.bottom_x, s.bottom_y, &bottom);
  if (status == Status::ok) status = ray_of(transform, camera, s.centre_x, s.centre_y, &centre);
  if (status == Status::ok) status = elevation(top, &tan_top);
  if (status == Status::ok) status = elevation(bottom, &tan_bottom);
  const std::int64_t spread = std::int64_t{tan_top} - tan_bottom;
  if (status == Status::ok && spread <= 0) status = Status::domain_error;
  if (status == Status::ok && spread > INT32_MAX) status = Status::overflow;
  // d = 200 mm / (tan e_T - tan e_B), then the front's depth to the axis.
  std::int32_t front_q4 = 0;
  if (status == Status::ok) {
    status = div64_round(std::int64_t{kLandmarkBandsHeight} * kQ30One, static_cast<std::int32_t>(spread), &front_q4);
  }
  LandmarkReading reading{s.landmark, 0, Angle{0}};
  if (status == Status::ok) status = reading_at(transform, centre, std::int64_t{front_q4} + kLandmarkFrontDepth, &reading);
  if (status == Status::ok) s.reading = reading;
  s.status = status;
  return status;
}

}  // namespace turf
