#include "sim/view.hpp"

#include <algorithm>
#include <cmath>

#include "turf/field.hpp"

namespace turf {
namespace sim {

namespace {


double rad(double deg) { return deg * kPi / 180.0; }

// The field as half-planes a x + b y <= c (field.hpp: the walls and the cut corners).
struct HalfPlane {
  double a, b, c;
};
constexpr HalfPlane kFieldHalfPlanes[] = {
    {1, 0, 1400}, {-1, 0, 1400}, {0, 1, 900}, {0, -1, 900},
    {1, 1, 2000}, {1, -1, 2000}, {-1, 1, 2000}, {-1, -1, 2000},
};

// A footprint in its robot's frame (world.hpp's parts: legs, body, head).
constexpr double kFootprintX0 = -55, kFootprintX1 = 55, kFootprintY0 = -160, kFootprintY1 = 90;

// The footprint's corners in the field.
void footprint_corners(const FieldPose& r, double (&x)[4], double (&y)[4]) {
  const double cx[4] = {kFootprintX0, kFootprintX1, kFootprintX1, kFootprintX0};
  const double cy[4] = {kFootprintY0, kFootprintY0, kFootprintY1, kFootprintY1};
  for (int k = 0; k < 4; ++k) robot_to_field(r, cx[k], cy[k], &x[k], &y[k]);
}

}  // namespace

FloorSegment feature_segment(int index) {
  double nx = 0, ny = 0, rho = 0;
  field_line_normal(kFieldLines[index], &nx, &ny, &rho);
  // p(s) = rho n + s d, d = (ny, -nx) along the line; clipped by every
  // half-plane (a wall's own line lies on its boundary: a tolerance keeps it).
  const double dx = ny, dy = -nx;
  double lo = -1e9, hi = 1e9;
  for (const HalfPlane& h : kFieldHalfPlanes) {
    const double base = h.a * rho * nx + h.b * rho * ny - h.c;  // <= 0 inside
    const double slope = h.a * dx + h.b * dy;
    if (std::fabs(slope) < 1e-12) continue;  // parallel: inside or on it
    const double s = -(base - 1e-6) / slope;
    if (slope > 0) hi = std::min(hi, s);
    else lo = std::max(lo, s);
  }
  return FloorSegment{rho * nx + lo * dx, rho * ny + lo * dy, rho * nx + hi * dx, rho * ny + hi * dy};
}

void line_from_pose(const FieldPose& pose, int index, double* lambda_mm, double* zeta_deg) {
  double nx = 0, ny = 0, rho = 0;
  field_line_normal(kFieldLines[index], &nx, &ny, &rho);
  // The foot of the perpendicular from the robot (eq. 4.3.3-4.3.4), then in
  // the robot frame (eq. 4.3.7-4.3.8).
  const double off = rho - (nx * pose.x_mm + ny * pose.y_mm);
  double xr = 0, yr = 0;
  field_to_robot(pose, pose.x_mm + off * nx, pose.y_mm + off * ny, &xr, &yr);
  *lambda_mm = std::hypot(xr, yr);
  *zeta_deg = std::atan2(-xr, yr) * 180.0 / kPi;
}

double sigma_lambda_mm(double l) { return 0.0002 * l * l - 0.0869 * l + 19.695; }
double sigma_zeta_deg(double l) { return 0.0000007 * l * l + 0.0007 * l + 3.3993; }

bool make_view(const CameraState& state, CameraKind kind, View* out) {
  // The state as the renderer takes it (render.cpp), so that --observe model
  // and --observe frames see the floor through the same camera.
  return make_camera(core_resolution(state), kind, &out->camera) == Status::ok;
}

bool sees_point(const View& view, double x_mm, double y_mm, double z_mm) {
  double u = 0, v = 0;
  if (view.camera.project(Vec3{x_mm, y_mm, z_mm}, &u, &v) != Status::ok) return false;
  return u >= -0.5 && u <= kErs1100Camera.width - 0.5 && v >= -0.5 && v <= kErs1100Camera.height - 0.5;
}

double visible_length_mm(const View& view, const FieldPose& pose, int index) {
  const FloorSegment s = feature_segment(index);
  const double length = std::hypot(s.x1 - s.x0, s.y1 - s.y0);
  const int samples = static_cast<int>(length / kViewSampleMm);
  int seen = 0;
  for (int k = 0; k < samples; ++k) {
    const double f = (k + 0.5) / samples;
    double xr = 0, yr = 0;
    field_to_robot(pose, s.x0 + f * (s.x1 - s.x0), s.y0 + f * (s.y1 - s.y0), &xr, &yr);
    if (std::hypot(xr, yr) <= kViewRangeMm && sees_point(view, xr, yr, 0.0)) ++seen;
  }
  return samples > 0 ? seen * length / samples : 0.0;
}

void nearest_footprint_point(const FieldPose& robot, double px, double py, double* x, double* y) {
  double xr = 0, yr = 0;
  field_to_robot(robot, px, py, &xr, &yr);
  robot_to_field(robot, std::clamp(xr, kFootprintX0, kFootprintX1), std::clamp(yr, kFootprintY0, kFootprintY1), x,
                 y);
}

void footprint_outline_point(const FieldPose& robot, int k, double* x, double* y) {
  // The perimeter, 2 (110 + 250) = 720 mm, walked from the rear right corner.
  const double w = kFootprintX1 - kFootprintX0, h = kFootprintY1 - kFootprintY0;
  double s = (k % kFootprintOutlinePoints) * 2 * (w + h) / kFootprintOutlinePoints;
  double xr = kFootprintX1, yr = kFootprintY0;
  if (s < h) {
    yr += s;
  } else if ((s -= h) < w) {
    yr = kFootprintY1, xr -= s;
  } else if ((s -= w) < h) {
    xr = kFootprintX0, yr = kFootprintY1 - s;
  } else {
    xr = kFootprintX0 + (s - h);
  }
  robot_to_field(robot, xr, yr, x, y);
}

bool footprints_overlap(const FieldPose& a, const FieldPose& b) {
  // Separating axes: the two rectangles' own axes.
  double ax[4], ay[4], bx[4], by[4];
  footprint_corners(a, ax, ay);
  footprint_corners(b, bx, by);
  for (const FieldPose* p : {&a, &b}) {
    const double s = std::sin(rad(p->theta_deg)), c = std::cos(rad(p->theta_deg));
    const double axes[2][2] = {{s, -c}, {c, s}};  // the robot's x and y axes in the field
    for (const auto& n : axes) {
      double amin = 1e300, amax = -1e300, bmin = 1e300, bmax = -1e300;
      for (int k = 0; k < 4; ++k) {
        const double pa = n[0] * ax[k] + n[1] * ay[k], pb = n[0] * bx[k] + n[1] * by[k];
        amin = std::min(amin, pa), amax = std::max(amax, pa);
        bmin = std::min(bmin, pb), bmax = std::max(bmax, pb);
      }
      if (amax < bmin || bmax < amin) return false;
    }
  }
  return true;
}

double signed_distance_mm(int index, double x, double y) {
  double nx = 0, ny = 0, rho = 0;
  field_line_normal(kFieldLines[index], &nx, &ny, &rho);
  return nx * x + ny * y - rho;
}

double distance_to_feature_mm(int index, double x, double y) {
  const FloorSegment s = feature_segment(index);
  const double dx = s.x1 - s.x0, dy = s.y1 - s.y0;
  const double f = std::clamp(((x - s.x0) * dx + (y - s.y0) * dy) / (dx * dx + dy * dy), 0.0, 1.0);
  return std::hypot(x - (s.x0 + f * dx), y - (s.y0 + f * dy));
}

}  // namespace sim
}  // namespace turf
