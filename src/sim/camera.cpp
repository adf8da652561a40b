#include "sim/camera.hpp"

#include <cmath>

namespace turf {
namespace sim {

namespace {

double radians(double deg) { return deg * (kPi / 180.0); }
double mm_from_q16(mm_q16 v) { return v / 65536.0; }

// A homogeneous point (p, w) of one frame in another: w = 1 moves a point
// with the frames' offset, w = 0 turns a direction only. The transforms of
// chapter 3 are 4x4 homogeneous matrices; this keeps their translation
// column where the thesis has it without a 4x4 product.
struct Homogeneous {
  Vec3 p;
  double w;
};

// bodyTcam (eq. 3.4.1): tilt * pan * roll, each a rotation and an offset
// along the neck and head (l1..l4), applied to a point right to left.
struct Head {
  double ct, st, cp, sp, cr, sr;
  double l1, l2, l3, l4;

  Vec3 to_body(const Homogeneous& c) const {
    const Vec3& p = c.p;
    const Vec3 rolled{p.x + c.w * l1, cr * p.y - sr * p.z, sr * p.y + cr * p.z};
    const Vec3 panned{cp * rolled.x - sp * rolled.y, sp * rolled.x + cp * rolled.y, rolled.z + c.w * l2};
    return Vec3{ct * panned.x - st * panned.z + c.w * l4, panned.y, st * panned.x + ct * panned.z + c.w * l3};
  }
};

Head make_head(const CameraState& s) {
  const double t = radians(s.tilt_deg), p = radians(s.pan_deg), r = radians(s.roll_deg);
  return Head{std::cos(t), std::sin(t), std::cos(p), std::sin(p), std::cos(r), std::sin(r),
              mm_from_q16(kErs1100.l1), mm_from_q16(kErs1100.l2), mm_from_q16(kErs1100.l3), mm_from_q16(kErs1100.l4)};
}

// robotTbody (eq. 3.4.12): Sigma_body's axes in Sigma_robot and the height
// of its origin, the midpoint of the front shoulders, above the field.
struct Body {
  Vec3 x, y, z;
  double height;

  Vec3 to_robot(const Homogeneous& b) const {
    return b.p.x * x + b.p.y * y + b.p.z * z + Vec3{0, 0, b.w * height};
  }
};

// The body's axes (eq. 3.4.9-3.4.11) from the shoulders' heights (sec.
// 3.4.2), each built from what it is rather than typed in from eq. 3.4.12;
// false when no body has them (1 - alpha^2 - beta^2 <= 0).
bool make_body(const std::array<double, 3>& h, Body* out) {
  const double alpha = (h[0] - h[1]) / mm_from_q16(kErs1100.w1);  // (3.4.5)
  const double beta = (h[0] - h[2]) / mm_from_q16(kErs1100.w2);   // (3.4.6)
  const double level = 1.0 - alpha * alpha - beta * beta;
  if (!(level > 0.0)) return false;
  const double s1 = std::sqrt(1.0 - alpha * alpha), s2 = std::sqrt(level);
  // e_by runs from P2 to P1: along the robot's -x (the robot frame's
  // y is forward, square to the shoulders), rising alpha per unit length.
  const Vec3 ey{-s1, 0.0, alpha};
  // e_bx runs from P3 to P1, rising beta per unit length, square to
  // e_by, and forward.
  const Vec3 ex{alpha * beta / s1, s2 / s1, beta};
  // e_bz = e_bx x e_by completes the right-handed frame: up from the body.
  *out = Body{ex, ey, cross(ex, ey), (h[0] + h[1]) / 2.0};
  return true;
}

bool joint_within(double deg, std::int32_t min_deg, std::int32_t max_deg) { return deg >= min_deg && deg <= max_deg; }

// The focal lengths in pixels of a camera model (sec. 3.3); false for a kind
// with no name.
bool focal_lengths(CameraKind kind, double* fx, double* fy) {
  const double xm = kErs1100Camera.width - 1, ym = kErs1100Camera.height - 1;
  const double hm = radians(kErs1100Camera.h_fov_deg), vm = radians(kErs1100Camera.v_fov_deg);
  switch (kind) {
    case CameraKind::pinhole:  // the edge pixels' centres are the edges of the field of view
      *fx = (xm / 2) / std::tan(hm / 2);
      *fy = (ym / 2) / std::tan(vm / 2);
      return true;
    case CameraKind::thesis:  // eq. 3.3.3-3.3.4 as printed
      *fx = xm / std::tan(hm);
      *fy = ym / std::tan(vm);
      return true;
  }
  return false;
}

constexpr double kCentreX = (kErs1100Camera.width - 1) / 2.0;   // x_m / 2
constexpr double kCentreY = (kErs1100Camera.height - 1) / 2.0;  // y_m / 2

}  // namespace

Status camera_pose(const CameraState& state, CameraPose* out) {
  const RobotConstants& robot = kErs1100;
  if (!joint_within(state.tilt_deg, robot.tilt_min_deg, robot.tilt_max_deg) ||
      !joint_within(state.pan_deg, robot.pan_min_deg, robot.pan_max_deg) ||
      !joint_within(state.roll_deg, robot.roll_min_deg, robot.roll_max_deg)) {
    return Status::joint_out_of_range;
  }
  const double leg_max_mm = static_cast<double>(robot.leg_max) / kMmOne;
  for (double h : state.legs_mm) {
    if (!(h > 0.0 && h <= leg_max_mm)) return Status::invalid_argument;
  }
  Body body{};
  if (!make_body(state.legs_mm, &body)) return Status::impossible_posture;
  const Head head = make_head(state);
  // rTc = robotTbody * bodyTcam: Sigma_cam's axes and origin taken through both.
  const auto to_robot = [&](const Vec3& p, double w) { return body.to_robot({head.to_body({p, w}), w}); };
  *out = CameraPose{to_robot({1, 0, 0}, 0), to_robot({0, 1, 0}, 0), to_robot({0, 0, 1}, 0), to_robot({0, 0, 0}, 1)};
  return Status::ok;
}

Status make_camera(const CameraState& state, CameraKind kind, Camera* out) {
  double fx = 0, fy = 0;
  if (!focal_lengths(kind, &fx, &fy)) return Status::invalid_argument;
  CameraPose pose{};
  const Status status = camera_pose(state, &pose);
  if (status != Status::ok) return status;
  *out = Camera{pose, kind, fx, fy};
  return Status::ok;
}

Vec3 Camera::ray(double x_px, double y_px) const {
  const double u = (kCentreX - x_px) / focal_x_px, v = (kCentreY - y_px) / focal_y_px;  // (3.3.3), (3.3.4)
  return pose.forward + u * pose.left + v * pose.up;
}

double Camera::depth(const Vec3& p) const { return dot(pose.forward, p - pose.lens); }

Status Camera::project(const Vec3& p, double* x_px, double* y_px) const {
  // Sigma_cam = rTc^-1 p: the rotation is orthonormal, its inverse its transpose.
  const Vec3 d = p - pose.lens;
  const double xc = dot(pose.forward, d);
  if (!(xc > 0.0)) return Status::behind_camera;
  *x_px = kCentreX - focal_x_px * dot(pose.left, d) / xc;
  *y_px = kCentreY - focal_y_px * dot(pose.up, d) / xc;
  return Status::ok;
}

}  // namespace sim
}  // namespace turf
