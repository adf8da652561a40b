#include "reference/camera_geometry.hpp"

#include <cmath>

namespace turf {
namespace ref {

namespace {

constexpr double kPi = 3.14159265358979323846;

void multiply(const double (&a)[4][4], const double (&b)[4][4], double (&out)[4][4]) {
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) {
      double sum = 0.0;
      for (int k = 0; k < 4; ++k) sum += a[i][k] * b[k][j];
      out[i][j] = sum;
    }
  }
}

// The same decision as the core: the angle's binary units against the
// limit's, rounded to the nearest unit.
bool within(Angle a, std::int32_t min_deg, std::int32_t max_deg) {
  const double v = a.signed_bam();
  const auto limit = [](std::int32_t deg) { return std::floor(deg * (4294967296.0 / 360.0) + 0.5); };
  return v >= limit(min_deg) && v <= limit(max_deg);
}

}  // namespace

double radians(Angle a) { return a.signed_bam() * (2.0 * kPi / 4294967296.0); }
double mm(mm_q4 v) { return v / 16.0; }
double mm16(mm_q16 v) { return v / 65536.0; }

Status camera_transform(const RobotConstants& robot, const HeadAngles& head, const LegHeights& legs,
                        Transform* out) {
  if (!within(head.tilt, robot.tilt_min_deg, robot.tilt_max_deg) ||
      !within(head.pan, robot.pan_min_deg, robot.pan_max_deg) ||
      !within(head.roll, robot.roll_min_deg, robot.roll_max_deg)) {
    return Status::joint_out_of_range;
  }
  const mm_q4 heights[3] = {legs.h1, legs.h2, legs.h3};
  for (mm_q4 h : heights) {
    if (h <= 0 || h > robot.leg_max) return Status::invalid_argument;
  }
  const double h1 = mm(legs.h1), h2 = mm(legs.h2), h3 = mm(legs.h3);
  const double a = (h1 - h2) / mm16(robot.w1);  // (3.4.5)
  const double b = (h1 - h3) / mm16(robot.w2);  // (3.4.6)
  if (1.0 - a * a - b * b <= 0.0) return Status::impossible_posture;
  const double s1 = std::sqrt(1.0 - a * a), s2 = std::sqrt(1.0 - a * a - b * b);
  const double robot_t_body[4][4] = {{a * b / s1, -s1, a * s2 / s1, 0.0},  // (3.4.12)
                                     {s2 / s1, 0.0, -b / s1, 0.0},
                                     {b, a, s2, (h1 + h2) / 2.0},
                                     {0.0, 0.0, 0.0, 1.0}};
  const double t = radians(head.tilt), p = radians(head.pan), r = radians(head.roll);
  const double l1 = mm16(robot.l1), l2 = mm16(robot.l2), l3 = mm16(robot.l3), l4 = mm16(robot.l4);
  const double tilt[4][4] = {{std::cos(t), 0.0, -std::sin(t), l4},  // (3.4.1)
                             {0.0, 1.0, 0.0, 0.0},
                             {std::sin(t), 0.0, std::cos(t), l3},
                             {0.0, 0.0, 0.0, 1.0}};
  const double pan[4][4] = {{std::cos(p), -std::sin(p), 0.0, 0.0},
                            {std::sin(p), std::cos(p), 0.0, 0.0},
                            {0.0, 0.0, 1.0, l2},
                            {0.0, 0.0, 0.0, 1.0}};
  const double roll[4][4] = {{1.0, 0.0, 0.0, l1},
                             {0.0, std::cos(r), -std::sin(r), 0.0},
                             {0.0, std::sin(r), std::cos(r), 0.0},
                             {0.0, 0.0, 0.0, 1.0}};
  double tilt_pan[4][4], body_t_cam[4][4];
  multiply(tilt, pan, tilt_pan);
  multiply(tilt_pan, roll, body_t_cam);
  multiply(robot_t_body, body_t_cam, out->t);  // rTc (sec. 3.5.1)
  return Status::ok;
}

namespace {

// K_u, K_v of the spec's pinhole and printed models (sec. 3.3).
void slopes(const CameraConstants& camera, CameraKind kind, double* ku, double* kv) {
  const double xm = camera.width - 1, ym = camera.height - 1;
  const double hm = camera.h_fov_deg * kPi / 180.0, vm = camera.v_fov_deg * kPi / 180.0;
  *ku = kind == CameraKind::pinhole ? std::tan(hm / 2) / (xm / 2) : std::tan(hm) / xm;
  *kv = kind == CameraKind::pinhole ? std::tan(vm / 2) / (ym / 2) : std::tan(vm) / ym;
}

}  // namespace

void camera_ray(const CameraConstants& camera, CameraKind kind, double x_px, double y_px, double* u, double* v) {
  double ku = 0, kv = 0;
  slopes(camera, kind, &ku, &kv);
  *u = ((camera.width - 1) / 2.0 - x_px) * ku;   // (3.3.3)
  *v = ((camera.height - 1) / 2.0 - y_px) * kv;  // (3.3.4)
}

void image_point(const CameraConstants& camera, CameraKind kind, double u, double v, double* x_px, double* y_px) {
  double ku = 0, kv = 0;
  slopes(camera, kind, &ku, &kv);
  *x_px = (camera.width - 1) / 2.0 - u / ku;
  *y_px = (camera.height - 1) / 2.0 - v / kv;
}

Status project(const Transform& transform, const CameraConstants& camera, CameraKind kind, const double (&p)[3],
               double* x_px, double* y_px) {
  const double (&t)[4][4] = transform.t;
  double c[3];  // Sigma_cam = R^T (p - t)
  for (int j = 0; j < 3; ++j) {
    c[j] = t[0][j] * (p[0] - t[0][3]) + t[1][j] * (p[1] - t[1][3]) + t[2][j] * (p[2] - t[2][3]);
  }
  if (c[0] <= 0.0) return Status::behind_camera;
  image_point(camera, kind, c[1] / c[0], c[2] / c[0], x_px, y_px);
  return Status::ok;
}

Status ground_point(const Transform& transform, const CameraConstants& camera, CameraKind kind, double x_px,
                    double y_px, double* x_mm, double* y_mm) {
  const double xm = camera.width - 1, ym = camera.height - 1;
  if (x_px < -0.5 || x_px > xm + 0.5 || y_px < -0.5 || y_px > ym + 0.5) return Status::outside_image;
  const double (&t)[4][4] = transform.t;
  if (t[2][3] <= 0.0) return Status::camera_below_ground;
  double u = 0, v = 0;
  camera_ray(camera, kind, x_px, y_px, &u, &v);
  const double den = t[2][0] + t[2][1] * u + t[2][2] * v;
  if (den == 0.0) return Status::ray_parallel;
  const double xc = -t[2][3] / den;  // (3.5.4)
  if (xc <= 0.0) return Status::behind_camera;
  if (xc >= 2147483648.0 / 256.0) return Status::overflow;  // the core's range: x_c < 8.4 km
  const double xr = t[0][3] - (t[0][0] + t[0][1] * u + t[0][2] * v) / den * t[2][3];  // (3.5.5)
  const double yr = t[1][3] - (t[1][0] + t[1][1] * u + t[1][2] * v) / den * t[2][3];  // (3.5.6)
  *x_mm = xr;
  *y_mm = yr;
  return Status::ok;
}

double ground_point_far_error_mm(double range_mm, double lens_height_mm) {
  return 0x1p-25 * range_mm * range_mm / lens_height_mm;
}

Status image_tilt(const Transform& transform, double* phi_deg) {
  const double (&t)[4][4] = transform.t;
  // Backwards to within the core's resolution, as the vertical below: the
  // core's t21 is rounded to q30, so a t21 that libm leaves at -2e-17 where
  // it is 0 (pan -90, tilt -90) is 0 there (a fuzz finding: docs/reliability.md).
  if (t[1][0] < -0x1p-31) return Status::looking_backwards;
  const double n = std::sqrt(t[0][0] * t[0][0] + t[1][0] * t[1][0]);
  // Vertical to within the core's resolution (2^-30): libm's cos(-pi/2) is
  // 6e-17, not 0, so an exact test would miss the camera looking straight down.
  if (n < 0x1p-30) return Status::camera_vertical;
  const double c = std::fmax(-1.0, std::fmin(1.0, (t[0][0] * t[1][1] - t[1][0] * t[0][1]) / n));
  const double phi = t[2][1] >= 0.0 ? -std::acos(c) : std::acos(c);  // (3.6.7)
  *phi_deg = phi * 180.0 / kPi;
  return Status::ok;
}

}  // namespace ref
}  // namespace turf
