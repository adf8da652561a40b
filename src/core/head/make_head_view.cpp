// The active head (thesis sec. 7.2.1): what one head pose shows, from the
// camera geometry of ch. 3 (docs/head.md, "Views").
#include <cstdint>

#include "core/camera/ground_kernel.hpp"
#include "head_kernel.hpp"
#include "turf/head.hpp"
#include "turf/numerics.hpp"

namespace turf {

namespace {

// The bearing (counter-clockwise from the forward axis) in which the image's
// edge at column x (1/65536 px) meets the horizon: the horizontal direction
// h = z3 e1 - z1 e3 of the plane through the lens and that column, spanned by
// e1 = R (1, u, 0) and e3 = R (0, 0, 1) (z: their vertical components); the
// edge of the floor in view far away, where the readings are
// (docs/head.md, "Views"). atan2(-h_x, h_y).
Status edge_bearing(const CameraTransform& t, const CameraModel& camera, std::int32_t x, Angle* out) noexcept {
  q30 u = 0, v = 0;
  ground::pixel_ray(camera, x, camera.cy * (1 << (ground::kFinePixelShift - kSubpxShift)), &u, &v);
  std::int64_t e1[3], e3[3];
  for (int i = 0; i < 3; ++i) {
    e1[i] = round_shift(ground::ray_dot(t.r[i], u, 0), kQ30Shift);  // q30, below 2^31
    e3[i] = t.r[i][2];
  }
  // q60 below 2^62, to q28.
  const auto hx = static_cast<std::int32_t>(round_shift(e3[2] * e1[0] - e1[2] * e3[0], 32));
  const auto hy = static_cast<std::int32_t>(round_shift(e3[2] * e1[1] - e1[2] * e3[1], 32));
  return atan2_angle(-hx, hy, out) == Status::ok ? Status::ok : Status::invalid_argument;
}

// The distance from the robot's origin of the ground point at the middle of
// row y (q8 px); false when that ray does not meet the field.
bool row_distance(const CameraTransform& t, const CameraModel& camera, subpx_q8 y, mm_q4* out) noexcept {
  GroundPoint g{};
  if (ground_point(t, camera, camera.cx, y, &g) != Status::ok) return false;
  const std::uint64_t d2 = static_cast<std::uint64_t>(std::int64_t{g.x} * g.x + std::int64_t{g.y} * g.y);
  const std::uint32_t d = isqrt64(d2);
  *out = static_cast<mm_q4>(d > 0x7FFFFFFFu ? 0x7FFFFFFFu : d);
  return true;
}

}  // namespace

Status make_head_view(const RobotConstants& robot, const CameraModel& camera, const HeadAngles& head,
                      const LegHeights& legs, const HeadLooks& looks, HeadView* out) noexcept {
  if (out == nullptr || looks.line_far < 0 || looks.landmark_near < 0 || looks.landmark_near > looks.landmark_far) {
    return Status::invalid_argument;
  }
  CameraTransform t{};
  const Status s = camera_transform(robot, head, legs, &t);
  if (s != Status::ok) return s;
  HeadView v{};
  v.head = head;
  const std::int32_t half_px = 1 << (ground::kFinePixelShift - 1);
  if (edge_bearing(t, camera, (camera.width - 1) * (1 << ground::kFinePixelShift) + half_px, &v.bearing_right) !=
          Status::ok ||
      edge_bearing(t, camera, -half_px, &v.bearing_left) != Status::ok) {
    return Status::invalid_argument;
  }
  v.landmarks = looks.landmarks;
  v.landmark_near = looks.landmark_near;
  v.landmark_far = looks.landmark_far;
  v.line_far = looks.line_far;
  const subpx_q8 bottom = (camera.height - 1) * kSubpxOne + kSubpxOne / 2, top = -kSubpxOne / 2;
  mm_q4 top_distance = 0;
  if (row_distance(t, camera, top, &top_distance) && top_distance < v.line_far) v.line_far = top_distance;
  const bool floor_in_view = row_distance(t, camera, bottom, &v.line_near) && v.line_near <= v.line_far;
  v.walls = looks.walls && floor_in_view;
  v.painted_lines = looks.painted_lines && floor_in_view;
  if (!floor_in_view) v.line_near = v.line_far;
  if (!head_kernel::view_is_valid(v)) return Status::invalid_argument;
  *out = v;
  return Status::ok;
}

}  // namespace turf
