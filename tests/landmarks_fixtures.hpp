// What the landmark tests on frames built by hand share (tests/test_landmarks.cpp,
// tests/test_landmarks_differential.cpp), besides the wall/line tests' frame
// of carpet (`carpet()`: dark green, a bit this step does not read): a
// pillar's two bands, a level camera, a pillar's index by its colours,
// speckle.
//
// The helpers stand in the anonymous namespace the tests stand in: every test
// file has its own copy.
#ifndef TURF_TESTS_LANDMARKS_FIXTURES_HPP
#define TURF_TESTS_LANDMARKS_FIXTURES_HPP

#include <gtest/gtest.h>

#include <cstdint>
#include <memory>

#include "lines_fixtures.hpp"
#include "turf/landmarks.hpp"

namespace turf {
namespace {

// The C byte of the pixels x0..x1, y0..y1 set to `c`.
inline void paint_box(Frame* f, int x0, int y0, int x1, int y1, std::uint8_t c) {
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) f->c[y][x] = c;
  }
}

// A pillar's bands over columns x0..x1: `top` in rows y0 .. y0 + rows - 1,
// `bottom` in the next `rows` rows.
inline void paint_pillar(Frame* f, int x0, int x1, int y0, int rows, CdtBit top, CdtBit bottom) {
  paint_box(f, x0, y0, x1, y0 + rows - 1, top);
  paint_box(f, x0, y0 + rows, x1, y0 + 2 * rows - 1, bottom);
}

// The kLandmarks entry with these colours (-1: none).
inline int landmark_index(CdtBit top, CdtBit bottom) {
  for (int k = 0; k < kLandmarkCount; ++k) {
    if (kLandmarks[k].top == top && kLandmarks[k].bottom == bottom) return k;
  }
  return -1;
}

// The pinhole camera, level (all legs 100 mm, head at 0, 0, 0): phi = 0, the
// optical axis horizontal through pixel (43.5, 29.5).
struct LevelCamera {
  CameraModel model;
  CameraTransform transform;
  LegHeights legs;
  HeadAngles head;
};
inline LevelCamera level_camera() {
  LevelCamera c{};
  c.legs = LegHeights{100 * kMmOne, 100 * kMmOne, 100 * kMmOne};
  c.head = HeadAngles{Angle{0}, Angle{0}, Angle{0}};
  EXPECT_EQ(make_camera_model(kErs1100Camera, CameraKind::pinhole, &c.model), Status::ok);
  EXPECT_EQ(camera_transform(kErs1100, c.head, c.legs, &c.transform), Status::ok);
  return c;
}

// Pairs on the edges of the rules (the level camera: phi = 0): a pink band with
// equal partners above and below (the first in blob order wins); partners 2
// and 3 empty rows below (only the first pairs); centroids offset by (2, 4)
// and (3, 4) (on the 26.6 deg limit, pairs; beyond it, not).
inline std::unique_ptr<Frame> edge_stacks() {
  auto f = carpet();
  paint_box(f.get(), 2, 2, 9, 9, kCdtYellow);
  paint_pillar(f.get(), 2, 9, 10, 8, kCdtPink, kCdtGreen);
  paint_box(f.get(), 20, 10, 27, 17, kCdtPink);
  paint_box(f.get(), 20, 20, 27, 27, kCdtSkyBlue);  // 2 empty rows
  paint_box(f.get(), 32, 10, 39, 17, kCdtPink);
  paint_box(f.get(), 32, 21, 39, 28, kCdtSkyBlue);  // 3 empty rows
  paint_box(f.get(), 50, 10, 53, 13, kCdtPink);
  paint_box(f.get(), 52, 14, 55, 17, kCdtGreen);  // offset (2, 4)
  paint_box(f.get(), 70, 10, 73, 13, kCdtPink);
  paint_box(f.get(), 73, 14, 76, 17, kCdtGreen);  // offset (3, 4)
  return f;
}

// A frame of pseudo-random landmark bits (several a pixel at times), each of
// the four set with probability `percent` %, from an LCG seeded by `seed`.
inline std::unique_ptr<Frame> speckled(std::uint32_t seed, int percent) {
  auto f = carpet();
  std::uint32_t r = seed;
  for (int y = 0; y < kImageHeight; ++y) {
    for (int x = 0; x < kImageWidth; ++x) {
      std::uint8_t c = 0;
      for (const CdtBit bit : kLandmarkColour) {
        r = r * 1664525u + 1013904223u;
        if ((r >> 16) % 100 < static_cast<std::uint32_t>(percent)) c = static_cast<std::uint8_t>(c | bit);
      }
      f->c[y][x] = c;
    }
  }
  return f;
}

}  // namespace
}  // namespace turf

#endif  // TURF_TESTS_LANDMARKS_FIXTURES_HPP
