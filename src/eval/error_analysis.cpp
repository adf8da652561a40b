#include "eval/error_analysis.hpp"

#include <algorithm>
#include <cmath>

#include "reference/camera_geometry.hpp"

namespace turf {
namespace eval {

namespace {

constexpr double kMaxDistance = 4000.0;  // mm: the plots' range and a little more
const LegHeights kPosture{80 * kMmOne, 75 * kMmOne, 125 * kMmOne};  // the thesis's "forward" posture

HeadAngles head_at(double tilt_deg) {
  return HeadAngles{angle_from_deg_q16(static_cast<std::int32_t>(std::floor(tilt_deg * 65536.0 + 0.5))), Angle{0},
                    Angle{0}};
}

// The field point seen at (x, y) px, false where there is none.
bool see(const LegHeights& legs, double tilt_deg, CameraKind kind, double x, double y, double* gx, double* gy) {
  ref::Transform t{};
  return ref::camera_transform(kErs1100, head_at(tilt_deg), legs, &t) == Status::ok &&
         ref::ground_point(t, kErs1100Camera, kind, x, y, gx, gy) == Status::ok;
}

template <class Error>
std::vector<ErrorSample> sweep(CameraKind kind, double step, const LegHeights& true_legs, Error error) {
  const double cx = (kErs1100Camera.width - 1) / 2.0, cy = (kErs1100Camera.height - 1) / 2.0;
  std::vector<ErrorSample> out;
  for (double tilt = kErs1100.tilt_min_deg; tilt <= kErs1100.tilt_max_deg; tilt += step) {
    double x = 0, y = 0;
    if (!see(true_legs, tilt, kind, cx, cy, &x, &y)) continue;
    const double distance = std::hypot(x, y);
    double e = 0;
    if (distance > kMaxDistance || !error(tilt, y, &e)) continue;
    out.push_back(ErrorSample{tilt, distance, e});
  }
  return out;
}

}  // namespace

std::vector<ErrorSample> pixel_shift_errors(CameraKind kind, double tilt_step_deg) {
  const double cx = (kErs1100Camera.width - 1) / 2.0, cy = (kErs1100Camera.height - 1) / 2.0;
  return sweep(kind, tilt_step_deg, kPosture, [&](double tilt, double true_y, double* e) {
    double x = 0, y = 0;
    if (!see(kPosture, tilt, kind, cx, cy + 1.0, &x, &y)) return false;
    *e = std::fabs(y - true_y);
    return true;
  });
}

std::vector<ErrorSample> leg_height_errors(CameraKind kind, LegShift shift, double dh_mm, double tilt_step_deg) {
  const double cx = (kErs1100Camera.width - 1) / 2.0, cy = (kErs1100Camera.height - 1) / 2.0;
  const auto dh = static_cast<mm_q4>(std::floor(dh_mm * kMmOne + 0.5));
  LegHeights actual = kPosture;
  if (shift == LegShift::right_front_down_left_rear_up) {
    actual.h2 -= dh;
    actual.h3 += dh;
  } else {
    actual.h1 -= dh;
    actual.h2 -= dh;
  }
  return sweep(kind, tilt_step_deg, actual, [&](double tilt, double true_y, double* e) {
    double x = 0, y = 0;  // what the robot computes: the table's heights
    if (!see(kPosture, tilt, kind, cx, cy, &x, &y)) return false;
    *e = std::fabs(y - true_y);
    return true;
  });
}

double ten_percent_distance(std::vector<ErrorSample> samples) {
  std::sort(samples.begin(), samples.end(),
            [](const ErrorSample& a, const ErrorSample& b) { return a.distance_mm < b.distance_mm; });
  double reach = 0.0;
  for (const ErrorSample& s : samples) {
    if (s.error_mm > 0.1 * s.distance_mm) break;
    reach = s.distance_mm;
  }
  return reach;
}

}  // namespace eval
}  // namespace turf
