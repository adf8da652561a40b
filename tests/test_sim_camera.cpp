// The synthetic camera's own forward camera (src/sim/camera.hpp) against the
// double reference (src/reference/camera_geometry.hpp): two implementations
// of thesis ch. 3 that share no code, so that the reference is an oracle of
// the rendered frames (tests/test_synthetic_camera.cpp). Both take the state
// at the core's resolution, as the renderer does (sim::core_resolution).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <string>
#include <vector>

#include "reference/camera_geometry.hpp"
#include "sim/camera.hpp"
#include "sim/random.hpp"
#include "sim/render.hpp"

namespace turf {
namespace sim {
namespace {

// The two differ by rounding in different orders of operations. Measured on
// the grid below (host and mipsel alike): lens 4.0e-14 mm, axes 3.2e-16,
// rays 7.3e-16, images 2.4e-13 px; the bounds are some 10 to 40 times those.
constexpr double kLensBoundMm = 1e-12;
constexpr double kRayBound = 1e-14;  // a direction (1, u, v) of Sigma_cam in Sigma_robot
constexpr double kPixelBound = 1e-11;

double distance(const Vec3& a, const Vec3& b) { return std::sqrt(dot(a - b, a - b)); }

// Column j of the reference's rTc.
Vec3 column(const ref::Transform& t, int j) { return Vec3{t.t[0][j], t.t[1][j], t.t[2][j]}; }

Status reference_transform(const CameraState& state, ref::Transform* out) {
  return ref::camera_transform(kErs1100, head_angles(state), leg_heights(state), out);
}

// An image point and the reference's (u, v) of it in one camera model.
struct ImagePoint {
  double x, y, u, v;
  bool coarse;  // on the 4-pixel grid
};

// The pixel corners and centres of the whole image, from the outer corner
// (-0.5, -0.5) to (87.5, 59.5): 177 x 121 points, of which every 8th in each
// direction (23 x 16, borders included) make the coarse grid.
std::vector<ImagePoint> image_points(CameraKind kind) {
  std::vector<ImagePoint> points;
  for (int j = 0; j <= 2 * kErs1100Camera.height; ++j) {
    for (int i = 0; i <= 2 * kErs1100Camera.width; ++i) {
      ImagePoint p{-0.5 + 0.5 * i, -0.5 + 0.5 * j, 0, 0, i % 8 == 0 && j % 8 == 0};
      ref::camera_ray(kErs1100Camera, kind, p.x, p.y, &p.u, &p.v);
      points.push_back(p);
    }
  }
  return points;
}

struct Worst {
  double lens = 0, axes = 0, ray = 0, pixel = 0, reprojection = 0;
  long cameras = 0, rays = 0, projections = 0;
};

// One camera state: the lens and the axes; the rays of every image point
// (`every_point`) or of the coarse grid's; and the projections of the points
// 20 mm and 2 m along the coarse grid's rays (both implementations' images,
// and the image point the ray came from), and of the points as far behind
// the lens.
void compare(const CameraState& state, CameraKind kind, const std::vector<ImagePoint>& points, bool every_point,
             Worst* w) {
  ref::Transform t{};
  Camera camera{};
  ASSERT_EQ(reference_transform(state, &t), Status::ok);
  ASSERT_EQ(make_camera(core_resolution(state), kind, &camera), Status::ok);
  ++w->cameras;
  const Vec3 lens = column(t, 3);
  w->lens = std::fmax(w->lens, distance(camera.pose.lens, lens));
  EXPECT_LE(distance(camera.pose.lens, lens), kLensBoundMm);
  const Vec3 axes[3] = {camera.pose.forward, camera.pose.left, camera.pose.up};
  for (int j = 0; j < 3; ++j) {
    w->axes = std::fmax(w->axes, distance(axes[j], column(t, j)));
    EXPECT_LE(distance(axes[j], column(t, j)), kRayBound) << "axis " << j;
  }
  for (const ImagePoint& p : points) {
    if (!every_point && !p.coarse) continue;
    const Vec3 r = column(t, 0) + p.u * column(t, 1) + p.v * column(t, 2);
    const double ray_error = distance(camera.ray(p.x, p.y), r);
    w->ray = std::fmax(w->ray, ray_error);
    ++w->rays;
    ASSERT_LE(ray_error, kRayBound) << p.x << "," << p.y;
    if (!p.coarse) continue;
    for (double depth : {20.0, 2000.0}) {
      const Vec3 q = lens + depth * r;
      const double pr[3] = {q.x, q.y, q.z};
      double x = 0, y = 0, rx = 0, ry = 0;
      ASSERT_EQ(camera.project(q, &x, &y), Status::ok);
      ASSERT_EQ(ref::project(t, kErs1100Camera, kind, pr, &rx, &ry), Status::ok);
      w->pixel = std::fmax(w->pixel, std::fmax(std::fabs(x - rx), std::fabs(y - ry)));
      w->reprojection = std::fmax(w->reprojection, std::fmax(std::fabs(x - p.x), std::fabs(y - p.y)));
      ++w->projections;
      ASSERT_LE(std::fmax(std::fabs(x - rx), std::fabs(y - ry)), kPixelBound) << p.x << "," << p.y;
      ASSERT_LE(std::fmax(std::fabs(x - p.x), std::fabs(y - p.y)), kPixelBound) << p.x << "," << p.y;
      const Vec3 behind = lens - depth * r;
      const double pb[3] = {behind.x, behind.y, behind.z};
      ASSERT_EQ(camera.project(behind, &x, &y), Status::behind_camera);
      ASSERT_EQ(ref::project(t, kErs1100Camera, kind, pb, &rx, &ry), Status::behind_camera);
    }
  }
}

// The thesis's head-angle grid (tilt -35..15 step 5, pan -60..60 step 15;
// docs/geometry.md), with roll -20, 0, 20 as well, in every Table 3.1
// posture and both camera models; every image point at pan = roll = 0, the
// coarse grid elsewhere (every point everywhere took 51 s under qemu, this 9 s).
TEST(SimCamera, MatchesTheReferenceOnTheThesisGrid) {
  Worst w;
  for (CameraKind kind : {CameraKind::pinhole, CameraKind::thesis}) {
    const std::vector<ImagePoint> points = image_points(kind);
    for (const Posture& posture : kThesisPostures) {
      const LegHeights& l = posture.legs;
      for (int tilt = -35; tilt <= 15; tilt += 5) {
        for (int pan = -60; pan <= 60; pan += 15) {
          for (int roll : {-20, 0, 20}) {
            const CameraState state{double(tilt), double(pan), double(roll), {{l.h1 / 16.0, l.h2 / 16.0, l.h3 / 16.0}}};
            compare(state, kind, points, pan == 0 && roll == 0, &w);
            if (HasFatalFailure()) return;
          }
        }
      }
    }
  }
  std::printf("  %ld cameras: worst |lens - reference| %.2e mm, |axis - reference| %.2e;\n"
              "  %ld rays, worst |ray - reference| %.2e (per mm of x_c);\n"
              "  %ld projections, worst |image - reference| %.2e px, |image - the ray's image point| %.2e px\n",
              w.cameras, w.lens, w.axes, w.rays, w.ray, w.projections, w.pixel, w.reprojection);
  EXPECT_EQ(w.cameras, 2 * kThesisPostureCount * 11 * 9 * 3);
  EXPECT_EQ(w.rays, 2 * kThesisPostureCount * 11 * 177 * 121 + (w.cameras - 2 * kThesisPostureCount * 11) * 23 * 16);
  EXPECT_EQ(w.projections, w.cameras * 23 * 16 * 2);
}

// A state at the core's resolution: the same Angle and LegHeights back.
TEST(SimCamera, CoreResolutionIsWhatTheCoreSees) {
  Random rng{20240611};
  for (int k = 0; k < 10000; ++k) {
    const CameraState s{rng.range(-200, 200), rng.range(-200, 200), rng.range(-40, 40),
                        {{rng.range(-10, 420), rng.range(-10, 420), rng.range(-10, 420)}}};
    const CameraState c = core_resolution(s);
    const HeadAngles a = head_angles(s), b = head_angles(c);
    const LegHeights la = leg_heights(s), lb = leg_heights(c);
    ASSERT_TRUE(a.tilt == b.tilt && a.pan == b.pan && a.roll == b.roll) << k;
    ASSERT_TRUE(la.h1 == lb.h1 && la.h2 == lb.h2 && la.h3 == lb.h3) << k;
    ASSERT_EQ(core_resolution(c).tilt_deg, c.tilt_deg) << k;
    ASSERT_LE(std::fabs(c.legs_mm[2] - s.legs_mm[2]), 1.0 / 32) << k;
  }
}

// The same status as the reference's, and the output untouched on failure.
Status checked_status(const CameraState& state, std::map<std::string, int>* seen) {
  ref::Transform t{};
  const Status expected = reference_transform(state, &t);
  Camera camera{};
  std::memset(&camera, 0x5a, sizeof camera);
  Camera before{};
  std::memcpy(&before, &camera, sizeof camera);
  const Status got = make_camera(core_resolution(state), CameraKind::pinhole, &camera);
  EXPECT_EQ(status_name(got), std::string(status_name(expected)))
      << state.tilt_deg << " " << state.pan_deg << " " << state.roll_deg << " legs " << state.legs_mm[0] << " "
      << state.legs_mm[1] << " " << state.legs_mm[2];
  if (got != Status::ok) {
    EXPECT_EQ(std::memcmp(&before, &camera, sizeof camera), 0) << status_name(got);
  }
  ++(*seen)[status_name(got)];
  return got;
}

TEST(SimCamera, StatusesMatchTheReference) {
  std::map<std::string, int> seen;
  const double q16 = 1.0 / 65536, q4 = 1.0 / 16;
  const CameraState forward2{0, 0, 0, {{80, 75, 125}}};
  // Each joint at its limits and one q16 unit beyond them.
  const double limits[3][2] = {{-90, 45}, {-90, 90}, {-30, 30}};
  for (int joint = 0; joint < 3; ++joint) {
    for (int end = 0; end < 2; ++end) {
      for (double step : {0.0, 1.0}) {
        CameraState s = forward2;
        double* angle = joint == 0 ? &s.tilt_deg : joint == 1 ? &s.pan_deg : &s.roll_deg;
        *angle = limits[joint][end] + (end ? step : -step) * q16;
        EXPECT_EQ(checked_status(s, &seen), step ? Status::joint_out_of_range : Status::ok) << joint << " " << end;
      }
    }
  }
  // Legs at (0, 400] mm's ends, beyond them, and a joint out of range too
  // (the joint decides first).
  for (int leg = 0; leg < 3; ++leg) {
    for (double h : {0.0, q4, 400.0, 400.0 + q4, -5.0}) {
      CameraState s{0, 0, 0, {{200, 200, 200}}};  // an end of the range is ok or impossible_posture
      s.legs_mm[static_cast<std::size_t>(leg)] = h;
      const Status status = checked_status(s, &seen);
      EXPECT_EQ(status == Status::invalid_argument, h <= 0 || h > 400) << leg << " " << h;
      s.pan_deg = 91;
      EXPECT_EQ(checked_status(s, &seen), Status::joint_out_of_range);
    }
  }
  // alpha = 1 (h1 - h2 = W1), alpha^2 + beta^2 > 1, and just inside.
  EXPECT_EQ(checked_status(CameraState{0, 0, 0, {{170, 85, 170}}}, &seen), Status::impossible_posture);
  EXPECT_EQ(checked_status(CameraState{0, 0, 0, {{200, 140, 90}}}, &seen), Status::impossible_posture);
  EXPECT_EQ(checked_status(CameraState{0, 0, 0, {{170, 85 + q4, 170}}}, &seen), Status::ok);
  // Random states at q16 degrees and 1/16 mm: angles up to 20 deg beyond
  // their ranges; legs a Table 3.1 posture off by up to 10 mm, or (a third of
  // the cases) anything in [-20, 420] mm, mostly impossible.
  Random rng{19991213};
  for (int k = 0; k < 20000; ++k) {
    const auto angle = [&](double lo, double hi) { return std::floor(rng.range(lo - 20, hi + 20) * 65536) * q16; };
    const LegHeights& l = kThesisPostures[rng.integer(0, kThesisPostureCount - 1)].legs;
    const bool anything = rng.integer(0, 2) == 0;
    const auto height = [&](mm_q4 h) {
      return std::floor((anything ? rng.range(-20, 420) : h / 16.0 + rng.range(-10, 10)) * 16) * q4;
    };
    const CameraState s{angle(-90, 45), angle(-90, 90), angle(-30, 30), {{height(l.h1), height(l.h2), height(l.h3)}}};
    checked_status(s, &seen);
  }
  for (const auto& kv : seen) std::printf("    %-24s %d\n", kv.first.c_str(), kv.second);
  EXPECT_GT(seen["ok"], 1000);
  EXPECT_GT(seen["joint_out_of_range"], 1000);
  EXPECT_GT(seen["invalid_argument"], 300);
  EXPECT_GT(seen["impossible_posture"], 1000);

  Camera untouched{};
  untouched.focal_x_px = 7;
  EXPECT_EQ(make_camera(forward2, static_cast<CameraKind>(2), &untouched), Status::invalid_argument);
  EXPECT_EQ(untouched.focal_x_px, 7.0);
}

}  // namespace
}  // namespace sim
}  // namespace turf
