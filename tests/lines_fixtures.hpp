// What the wall/line tests on frames built by hand share (tests/test_lines.cpp,
// tests/test_lines_bad_input.cpp): a frame of carpet to paint on, a vertical
// edge, the pinhole camera.
//
// The helpers stand in the anonymous namespace the tests stand in, as they did
// when each suite was one file: every test file has its own copy.
#ifndef TURF_TESTS_LINES_FIXTURES_HPP
#define TURF_TESTS_LINES_FIXTURES_HPP

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <memory>

#include "turf/lines.hpp"

namespace turf {
namespace {

constexpr std::uint8_t kCarpetY = 60, kWhiteY = 220;

// A frame of carpet (dark green, Y = 60) to be painted on.
inline std::unique_ptr<Frame> carpet() {
  auto f = std::make_unique<Frame>();
  std::memset(f->y, kCarpetY, sizeof f->y);
  std::memset(f->u, 128, sizeof f->u);
  std::memset(f->v, 128, sizeof f->v);
  std::memset(f->c, kCdtDarkGreen, sizeof f->c);
  return f;
}

inline void paint(Frame* f, int x, int y, std::uint8_t lum, bool field) {
  f->y[y][x] = lum;
  f->c[y][x] = field ? kCdtDarkGreen : 0;
}

// White (not field) right of x = edge, in every row; the pixel the edge
// crosses is the area mix of the two (dark green when mostly carpet, as a
// CDT tuned to the carpet would say).
inline std::unique_ptr<Frame> vertical_edge(double edge) {
  auto f = carpet();
  for (int y = 0; y < kImageHeight; ++y) {
    for (int x = 0; x < kImageWidth; ++x) {
      const double white = std::min(1.0, std::max(0.0, x + 0.5 - edge));
      const double lum = kCarpetY + white * (kWhiteY - kCarpetY);
      paint(f.get(), x, y, static_cast<std::uint8_t>(lum + 0.5), white < 0.5);
    }
  }
  return f;
}

// The pinhole camera with the head at (tilt, 0, 0) on the given legs.
struct Camera {
  CameraModel model;
  CameraTransform transform;
};
inline Camera camera(int tilt_deg, const LegHeights& legs) {
  Camera c{};
  EXPECT_EQ(make_camera_model(kErs1100Camera, CameraKind::pinhole, &c.model), Status::ok);
  EXPECT_EQ(camera_transform(kErs1100, HeadAngles{angle_from_deg(tilt_deg), Angle{0}, Angle{0}}, legs, &c.transform),
            Status::ok);
  return c;
}

}  // namespace
}  // namespace turf

#endif  // TURF_TESTS_LINES_FIXTURES_HPP
