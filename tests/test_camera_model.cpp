// make_camera_model's limits: the cameras the fixed-point projection can
// hold (fuzz finding 16), against the double reference.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>

#include "reference/camera_geometry.hpp"
#include "turf/camera.hpp"

namespace turf {
namespace {

// Fuzz finding 16 (docs/reliability.md): a 298 x 128 pinhole camera of 117 x
// 118 deg reached ground points 180 mm off the reference: its corner rays
// (1, u, v) are 2.6 long, and the projection holds them in q30 (|.| < 2).
// make_camera_model refuses a camera whose corner ray is 1.984 or longer;
// every camera it accepts projects its corners and centre as the reference.
TEST(CameraGeometry, CamerasTooWideForQ30RaysAreRefused) {
  CameraModel untouched{};
  untouched.width = 7;
  EXPECT_EQ(make_camera_model(CameraConstants{298, 128, 117, 118}, CameraKind::pinhole, &untouched),
            Status::invalid_argument);
  EXPECT_EQ(untouched.width, 7);

  const LegHeights level{80 * kMmOne, 80 * kMmOne, 80 * kMmOne};
  const HeadAngles down{angle_from_deg(-90), Angle{0}, Angle{0}};  // the corners land within 3 m
  CameraTransform t{};
  ref::Transform exact{};
  ASSERT_EQ(camera_transform(kErs1100, down, level, &t), Status::ok);
  ASSERT_EQ(ref::camera_transform(kErs1100, down, level, &exact), Status::ok);
  const CameraConstants sizes[] = {{2, 2, 0, 0}, {88, 60, 0, 0}, {298, 128, 0, 0}, {640, 480, 0, 0}};
  long accepted = 0, refused_for_the_ray = 0, compared = 0;
  double worst = 0.0;
  for (const CameraConstants& size : sizes) {
    for (CameraKind kind : {CameraKind::pinhole, CameraKind::thesis}) {
      for (std::int32_t h = 1; h < 120; ++h) {
        for (std::int32_t v = 1; v < 120; ++v) {
          const CameraConstants c{size.width, size.height, h, v};
          double u_corner = 0.0, v_corner = 0.0;
          ref::camera_ray(c, kind, -0.5, -0.5, &u_corner, &v_corner);
          const double norm_sq = 1.0 + u_corner * u_corner + v_corner * v_corner;
          // The slopes K = tan(angle) / L (sec. 3.3) fit when the tangent is in (0, 2) (q30) and K in q36.
          const bool pinhole = kind == CameraKind::pinhole;
          const auto fits = [pinhole](std::int32_t fov_deg, std::int32_t pixels) {
            const double tangent = std::tan((pinhole ? fov_deg / 2.0 : fov_deg) * M_PI / 180.0);
            const double l = pinhole ? (pixels - 1) / 2.0 : pixels - 1;
            return tangent > 0.0 && tangent < 2.0 && tangent / l * 0x1p36 < 0x1p31 - 1;
          };
          const bool slopes_fit = fits(h, size.width) && fits(v, size.height);
          CameraModel m{};
          const Status s = make_camera_model(c, kind, &m);
          if (s != Status::ok) {
            // Refused for its slopes or its corner ray (1.984 long, 3.9375 squared, at the margin).
            EXPECT_TRUE(!slopes_fit || norm_sq > 3.9374) << size.width << "x" << size.height << " " << h << "/" << v;
            refused_for_the_ray += slopes_fit;
            continue;
          }
          ++accepted;
          EXPECT_TRUE(slopes_fit) << size.width << "x" << size.height << " " << h << "/" << v;
          EXPECT_LT(norm_sq, 3.9376) << size.width << "x" << size.height << " " << h << "/" << v;
          const subpx_q8 xs[3] = {-128, m.cx, (size.width - 1) * 256 + 128};
          const subpx_q8 ys[3] = {-128, m.cy, (size.height - 1) * 256 + 128};
          for (subpx_q8 x : xs) {
            for (subpx_q8 y : ys) {
              GroundPoint g{};
              double gx = 0.0, gy = 0.0;
              const Status gs = ground_point(t, m, x, y, &g);
              ASSERT_EQ(gs, ref::ground_point(exact, c, kind, x / 256.0, y / 256.0, &gx, &gy));
              ASSERT_EQ(gs, Status::ok);
              const double error = std::hypot(g.x / 16.0 - gx, g.y / 16.0 - gy);
              worst = std::fmax(worst, error);
              ++compared;
              EXPECT_LE(error, 0.1) << size.width << "x" << size.height << " " << h << "/" << v << " at " << x << ","
                                    << y;
            }
          }
        }
      }
    }
  }
  std::printf("  %ld cameras accepted (%ld ground points, worst %.4f mm), %ld refused for the corner ray\n", accepted,
              compared, worst, refused_for_the_ray);
  EXPECT_GT(refused_for_the_ray, 1000);
  EXPECT_GT(accepted, 40000);
}

}  // namespace
}  // namespace turf
