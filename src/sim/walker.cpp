#include "sim/walker.hpp"

#include <algorithm>
#include <cmath>

#include "sim/view.hpp"

namespace turf {
namespace sim {

int head_phase(double t_s) { return static_cast<int>(std::floor(t_s / kHeadPeriodSeconds + 1e-9)); }

double scheduled_pan_deg(double t_s) { return kHeadPans[head_phase(t_s) % kHeadPanCount]; }

Command forward_step(double turn_deg) {
  return Command{0, kStepLengthMm, std::clamp(turn_deg, -kMaxWalkingTurnDeg, kMaxWalkingTurnDeg)};
}
Command spot_turn(double turn_deg) { return Command{0, 0, std::clamp(turn_deg, -kMaxSpotTurnDeg, kMaxSpotTurnDeg)}; }
Command side_step(double sign) { return Command{sign > 0 ? kSideStepMm : -kSideStepMm, 0, 0}; }
bool is_standing(const Command& c) { return c.dx_mm == 0 && c.dy_mm == 0 && c.dtheta_deg == 0; }

Odometry odometry_of(const Command& c) {
  return Odometry{q4_of_mm(c.dx_mm), q4_of_mm(c.dy_mm), angle_of_deg(c.dtheta_deg)};
}

std::array<double, 3> posture_legs_mm(const Command& c, int step) {
  // Table 3.1 (camera.hpp's kThesisPostures): forward1, forward2, turn1.
  const std::array<double, 3> forward1{{75, 80, 125}}, forward2{{80, 75, 125}}, turn1{{80, 80, 113}};
  if (is_standing(c)) return forward1;
  if (c.dx_mm == 0 && c.dy_mm == 0) return turn1;
  return step % 2 == 0 ? forward1 : forward2;
}

Gait draw_gait(const GaitModel& m, Random* rng) {
  Gait g{};
  g.stride = m.stride_mean + m.stride_sd * rng->normal();
  g.drift_deg = m.drift_sd_deg * rng->normal();
  return g;
}

FieldPose walk(const FieldPose& pose, const Command& c, const GaitModel& m, const Gait& g, Random* rng) {
  if (is_standing(c)) return pose;
  const double length = std::hypot(c.dx_mm, c.dy_mm);
  const double st = std::max(m.translation_noise * length, m.translation_noise_min_mm);
  const double sr = m.rotation_noise_deg + m.rotation_per_turn * std::fabs(c.dtheta_deg);
  const double dx = g.stride * c.dx_mm + st * rng->normal();
  const double dy = g.stride * c.dy_mm + st * rng->normal();
  const double dtheta = c.dtheta_deg + g.drift_deg + sr * rng->normal();
  FieldPose next = pose;
  robot_to_field(pose, dx, dy, &next.x_mm, &next.y_mm);  // move (eq. 4.3.5), then turn
  next.theta_deg = wrap_deg(pose.theta_deg + dtheta);
  return next;
}

void carry_point(const Command& c, double* x, double* y) {
  const FieldPose before{0, 0, 90};  // its robot frame is the field's
  FieldPose after{0, 0, 90 + c.dtheta_deg};
  robot_to_field(before, c.dx_mm, c.dy_mm, &after.x_mm, &after.y_mm);
  field_to_robot(after, *x, *y, x, y);
}

double wrap_deg(double deg) {
  double w = std::fmod(deg, 360.0);
  if (w <= -180.0) w += 360.0;
  if (w > 180.0) w -= 360.0;
  return w;
}

Angle angle_of_deg(double deg) {
  return angle_from_deg_q16(static_cast<std::int32_t>(std::floor(wrap_deg(deg) * 65536.0 + 0.5)));
}
mm_q4 q4_of_mm(double mm) { return static_cast<mm_q4>(std::floor(mm * kMmOne + 0.5)); }

Estimate estimate_of(const PoseEstimate& e) {
  return Estimate{e.mean.x / 16.0, e.mean.y / 16.0, angle_to_deg_q16(e.mean.theta) / 65536.0,
                  e.sd_x / 16.0,   e.sd_y / 16.0,   e.sd_theta_deg_q16 / 65536.0};
}

Blocked walk_unless_blocked(const Command& c, const GaitModel& model, const Gait& gait, const FieldPose& obstacle,
                            Random* rng, FieldPose* pose) {
  const FieldPose moved = walk(*pose, c, model, gait, rng);
  if (footprints_overlap(moved, obstacle)) return Blocked::by_robot;
  if (!inside_field(q4_of_mm(moved.x_mm), q4_of_mm(moved.y_mm))) return Blocked::by_wall;
  *pose = moved;
  return Blocked::no;
}

}  // namespace sim
}  // namespace turf
