// The robot step on frames built by hand, where every answer can be worked
// out on paper: the 3x3 binary median of the three planes, the grouping of
// stickers and the equal-halves centre, the 41 searches and the foot, the
// observation; then bad input.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>

#include "turf/robots.hpp"

namespace turf {
namespace {

// A frame of carpet (dark green) to paint on; luminance does not matter here.
std::unique_ptr<Frame> carpet() {
  auto f = std::make_unique<Frame>();
  std::memset(f->y, 60, sizeof f->y);
  std::memset(f->u, 128, sizeof f->u);
  std::memset(f->v, 128, sizeof f->v);
  std::memset(f->c, kCdtDarkGreen, sizeof f->c);
  return f;
}

void fill(Frame* f, int x0, int y0, int x1, int y1, std::uint8_t c) {
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) f->c[y][x] = c;
  }
}

std::unique_ptr<RobotPlanes> filtered(const Frame& f) {
  auto p = std::make_unique<RobotPlanes>();
  EXPECT_EQ(median_filter(f, p.get()), Status::ok);
  return p;
}

TEST(Robots, MedianKeepsWhatFiveOfNineHaveOnAllPlanesAtOnce) {
  auto f = carpet();
  f->c[5][5] = kCdtRed;                    // a lone red pixel (and a hole in the carpet)
  fill(f.get(), 20, 20, 22, 22, kCdtDarkBlue);  // a 3x3 dark-blue block
  for (int y = 0; y < kImageHeight; ++y) f->c[y][60] |= kCdtOrange;  // a bit the step ignores
  const auto p = filtered(*f);
  EXPECT_EQ(p->c[5][5], kCdtDarkGreen);  // the red speck gone, the hole filled: 8 of 9 carpet
  EXPECT_EQ(p->c[21][21], kCdtDarkBlue);  // the block's centre: 9 of 9 blue, 0 carpet
  EXPECT_EQ(p->c[20][21], kCdtDarkBlue);  // an edge: 6 of 9 blue (and 3 carpet: not carpet)
  EXPECT_EQ(p->c[20][20], kCdtDarkGreen);  // a corner: 4 of 9 blue, 5 carpet
  EXPECT_EQ(p->c[19][21], kCdtDarkGreen);  // outside next to it: 3 of 9 blue
  for (int y = 0; y < kImageHeight; ++y) EXPECT_EQ(p->c[y][60] & kCdtOrange, 0);
  // The border repeats: a 2x2 red block in the corner fills all 9 of (0, 0)'s window.
  fill(f.get(), 0, 0, 1, 1, kCdtRed);
  const auto q = filtered(*f);
  EXPECT_EQ(q->c[0][0], kCdtRed);
  EXPECT_EQ(q->c[1][1], kCdtDarkGreen);  // 4 of 9 red there
  // Every pixel against a plain count of its nine (the reference does the same
  // on the whole corpus): a frame of every bit pattern.
  for (int y = 0; y < kImageHeight; ++y) {
    for (int x = 0; x < kImageWidth; ++x) f->c[y][x] = static_cast<std::uint8_t>((x * 7 + y * 13 + x * y) & 0xFF);
  }
  const auto r = filtered(*f);
  for (int y = 0; y < kImageHeight; ++y) {
    for (int x = 0; x < kImageWidth; ++x) {
      std::uint8_t want = 0;
      for (const std::uint8_t bit : {kCdtRed, kCdtDarkBlue, kCdtDarkGreen}) {
        int n = 0;
        for (int dy = -1; dy <= 1; ++dy) {
          for (int dx = -1; dx <= 1; ++dx) {
            const int u = std::min(kImageWidth - 1, std::max(0, x + dx));
            const int v = std::min(kImageHeight - 1, std::max(0, y + dy));
            n += (f->c[v][u] & bit) != 0;
          }
        }
        if (n >= 5) want = static_cast<std::uint8_t>(want | bit);
      }
      ASSERT_EQ(r->c[y][x], want) << x << "," << y;
    }
  }
}

StickerBlobs blobs_of(const Frame& f) {
  const auto p = filtered(f);
  auto ws = std::make_unique<StickerWorkspace>();
  StickerBlobs b{};
  EXPECT_EQ(find_stickers(*p, ws.get(), &b), Status::ok);
  return b;
}

TEST(Robots, CentreSplitsTheStickerIntoEqualHalves) {
  auto f = carpet();
  fill(f.get(), 10, 20, 14, 24, kCdtRed);  // 5 x 5, the median leaves the 3 x 3 ... plus edges
  const StickerBlobs b = blobs_of(*f);
  ASSERT_EQ(b.count, 1);
  EXPECT_EQ(b.blobs[0].team, Team::red);
  // The median rounds the square's corners off: 21 pixels, symmetric about (12, 22).
  EXPECT_EQ(b.blobs[0].pixels, 21);
  EXPECT_EQ(b.blobs[0].centre_x, 12 * 256);
  EXPECT_EQ(b.blobs[0].centre_y, 22 * 256);
  EXPECT_EQ(b.blobs[0].x_min, 10);
  EXPECT_EQ(b.blobs[0].y_max, 24);
  // An even number of pixels: between the two middle ones. A 6 x 4 block
  // filtered is 20 pixels (its 4 corners gone), columns 10..15, rows 30..33.
  auto g = carpet();
  fill(g.get(), 10, 30, 15, 33, kCdtRed);
  const StickerBlobs c = blobs_of(*g);
  ASSERT_EQ(c.count, 1);
  EXPECT_EQ(c.blobs[0].pixels, 20);
  EXPECT_EQ(c.blobs[0].centre_x, 12 * 256 + 128);  // 12.5
  EXPECT_EQ(c.blobs[0].centre_y, 31 * 256 + 128);  // 31.5
}

TEST(Robots, StickersCloserThanTheGapAreOneRobotAndTheLargestTwoCount) {
  // Two red patches 4 px apart: one robot; 6 px apart: two.
  auto f = carpet();
  fill(f.get(), 10, 10, 14, 14, kCdtRed);
  fill(f.get(), 19, 10, 23, 14, kCdtRed);  // columns 15..18 between: a gap of 4
  EXPECT_EQ(blobs_of(*f).count, 1);
  auto g = carpet();
  fill(g.get(), 10, 10, 14, 14, kCdtRed);
  fill(g.get(), 21, 10, 25, 14, kCdtRed);  // gap of 6
  EXPECT_EQ(blobs_of(*g).count, 2);
  // Three red robots and one blue: the two largest red ones, largest first, then the blue.
  fill(g.get(), 40, 30, 47, 37, kCdtRed);   // 8 x 8: the largest
  fill(g.get(), 70, 50, 72, 52, kCdtRed);   // 3 x 3: its median is 5 pixels, the smallest
  fill(g.get(), 60, 5, 65, 10, kCdtDarkBlue);
  fill(g.get(), 80, 40, 80, 40, kCdtDarkBlue);  // a speck: gone in the median
  const StickerBlobs b = blobs_of(*g);
  ASSERT_EQ(b.count, 3);
  EXPECT_EQ(b.blobs[0].team, Team::red);
  EXPECT_EQ(b.blobs[0].x_min, 40);
  EXPECT_EQ(b.blobs[1].team, Team::red);
  EXPECT_EQ(b.blobs[1].x_min, 10);  // tied in size with the one at 21: the first in raster order
  EXPECT_EQ(b.blobs[2].team, Team::blue);
  EXPECT_EQ(b.runs_dropped, 0);
}

// A team with more sticker runs than kMaxStickerRuns gives no blob (its
// first runs would be the image's top only), the other team's stand: red
// stripes 3 px wide every 5 px over rows 0..29 (18 stripes x 30 rows = 540
// runs after the median, 284 beyond the 256 kept) and a blue patch below.
TEST(Robots, ATeamWithTooManyRunsGivesNoBlob) {
  const auto red_stripes = [](Frame* frame, int last_row) {
    for (int x = 0; x < kImageWidth; x += 5) fill(frame, x, 0, std::min(x + 2, kImageWidth - 1), last_row, kCdtRed);
  };
  auto f = carpet();
  red_stripes(f.get(), 29);
  fill(f.get(), 40, 40, 47, 47, kCdtDarkBlue);
  const StickerBlobs b = blobs_of(*f);
  EXPECT_EQ(b.runs_dropped, 540 - kMaxStickerRuns);
  ASSERT_EQ(b.count, 1);
  EXPECT_EQ(b.blobs[0].team, Team::blue);
  // Over rows 0..13 (252 runs) every run is kept: one red robot.
  auto g = carpet();
  red_stripes(g.get(), 13);
  const StickerBlobs c = blobs_of(*g);
  EXPECT_EQ(c.runs_dropped, 0);
  ASSERT_EQ(c.count, 1);
  EXPECT_EQ(c.blobs[0].team, Team::red);
}

// A robot standing on the carpet, seen level: a grey body (rows 10..20,
// columns 36..51) with a red sticker (rows 12..16, 40..47), two legs (columns
// 38..40 and 47..49) down to row 30.
std::unique_ptr<Frame> standing_robot() {
  auto f = carpet();
  fill(f.get(), 36, 10, 51, 20, 0);
  fill(f.get(), 40, 12, 47, 16, kCdtRed);
  fill(f.get(), 38, 21, 40, 30, 0);
  fill(f.get(), 47, 21, 49, 30, 0);
  return f;
}

TEST(Robots, TheFarthestSearchFindsTheFoot) {
  const auto f = standing_robot();
  const auto p = filtered(*f);
  auto ws = std::make_unique<StickerWorkspace>();
  StickerBlobs b{};
  ASSERT_EQ(find_stickers(*p, ws.get(), &b), Status::ok);
  ASSERT_EQ(b.count, 1);
  EXPECT_EQ(b.blobs[0].centre_x, 43 * 256 + 128);
  EXPECT_EQ(b.blobs[0].centre_y, 14 * 256);
  FootSearch s{};
  ASSERT_EQ(search_foot(*f, *p, b.blobs[0], Angle{0}, &s), Status::ok);
  EXPECT_EQ(s.phi_step, 0);
  // Start points: (43.5 + u, 14), rounded half up to columns 24 .. 64.
  EXPECT_EQ(s.start_x[0], (43 * 16384 + 8192) - 20 * 16384);
  EXPECT_EQ(s.start_y[20], 14 * 16384);
  // Beside the body the carpet is at the start (distance 0); under the body's
  // middle at row 21 (7 steps); down a leg at row 31 (17 steps): that one.
  EXPECT_EQ(s.result[0], SearchResult::found);
  EXPECT_EQ(s.distance[0], 0);
  EXPECT_EQ(s.distance[20], 7);  // column 44 (43.5 rounds up): between the legs
  EXPECT_TRUE(s.found);
  EXPECT_EQ(s.foot_y, 31);
  EXPECT_EQ(s.foot_x, 39);  // the legs' columns tie at 17 steps: the smallest u (the median ate column 38)
  EXPECT_EQ(s.distance[s.chosen], 17);
  EXPECT_EQ(s.carpet_distance, 17);  // the unfiltered frame agrees: carpet from row 31
  // Carpet nowhere below: every search runs to the border, the farthest flagged.
  auto g = standing_robot();
  fill(g.get(), 0, 21, kImageWidth - 1, kImageHeight - 1, 0);
  fill(g.get(), 0, 0, kImageWidth - 1, 9, 0);
  for (int y = 10; y <= 20; ++y) {
    for (int x = 0; x < kImageWidth; ++x) {
      if (x < 36 || x > 51) g->c[y][x] = 0;
    }
  }
  const auto q = filtered(*g);
  ASSERT_EQ(search_foot(*g, *q, b.blobs[0], Angle{0}, &s), Status::ok);
  EXPECT_FALSE(s.found);
  EXPECT_EQ(s.foot_y, kImageHeight - 1);
  EXPECT_EQ(s.chosen, 0);  // all tie at 45 steps: the smallest u
}

TEST(Robots, ThePhiOfTheSearchIsRoundedToTheTableAngles) {
  const auto f = carpet();
  const auto p = filtered(*f);
  StickerBlob blob{Team::red, 9, 40, 20, 42, 22, 41 * 256, 21 * 256};
  FootSearch s{};
  const auto step = [&](double deg) {
    EXPECT_EQ(search_foot(*f, *p, blob, angle_from_deg_q16(static_cast<std::int32_t>(deg * 65536)), &s), Status::ok);
    return s.phi_step;
  };
  EXPECT_EQ(step(3.1), 2);      // 1.55 steps
  EXPECT_EQ(step(2.9), 1);
  EXPECT_EQ(step(-2.9), -1);
  EXPECT_EQ(step(-3.1), -2);
  EXPECT_EQ(step(179.5), 90);   // 180 deg
  EXPECT_EQ(step(-179.5), 90);  // -89.75 steps round to -90: -180 deg, which is 180
  EXPECT_EQ(step(-178.9), -89);
  // phi = 90 deg: the start line is vertical, the search goes left.
  step(90);
  EXPECT_EQ(s.step_x, -16384);
  EXPECT_EQ(s.step_y, 0);
  EXPECT_EQ(s.start_x[0], 41 * 16384);
  EXPECT_EQ(s.start_y[0], 1 * 16384);
  // 180 deg: the image upside down, the search goes up.
  step(180);
  EXPECT_EQ(s.step_y, -16384);
}

TEST(Robots, TheFootOnTheFieldByEitherRule) {
  const auto f = standing_robot();
  CameraModel model{};
  CameraTransform t{};
  ASSERT_EQ(make_camera_model(kErs1100Camera, CameraKind::pinhole, &model), Status::ok);
  ASSERT_EQ(camera_transform(kErs1100, HeadAngles{angle_from_deg(-20), Angle{0}, Angle{0}},
                             LegHeights{80 * kMmOne, 80 * kMmOne, 80 * kMmOne}, &t),
            Status::ok);
  auto ws = std::make_unique<RobotWorkspace>();
  auto r = std::make_unique<RobotResult>();
  ASSERT_EQ(extract_robots(*f, t, model, FootRule::pixel, ws.get(), r.get()), Status::ok);
  ASSERT_EQ(r->count, 1);
  EXPECT_EQ(r->tilt, Status::ok);
  const RobotObservation pixel = r->observations[0];
  ASSERT_EQ(pixel.status, Status::ok);
  GroundPoint g{};
  ASSERT_EQ(ground_point(t, model, 39 * 256, 31 * 256, &g), Status::ok);
  EXPECT_EQ(pixel.position.x, g.x);
  EXPECT_EQ(pixel.position.y, g.y);
  EXPECT_NEAR(pixel.distance, std::hypot(g.x, g.y), 1.0);
  EXPECT_TRUE(pixel.found);
  // The edge rule: half a step up, (39, 30.5): farther away on the field.
  ASSERT_EQ(extract_robots(*f, t, model, FootRule::edge, ws.get(), r.get()), Status::ok);
  const RobotObservation edge = r->observations[0];
  ASSERT_EQ(ground_point(t, model, 39 * 256, 30 * 256 + 128, &g), Status::ok);
  EXPECT_EQ(edge.position.y, g.y);
  EXPECT_GT(edge.distance, pixel.distance);
}

TEST(Robots, BadInputGivesValidResultsOrStatuses) {
  CameraModel model{};
  CameraTransform t{}, down{};
  ASSERT_EQ(make_camera_model(kErs1100Camera, CameraKind::pinhole, &model), Status::ok);
  const LegHeights level{80 * kMmOne, 80 * kMmOne, 80 * kMmOne};
  ASSERT_EQ(camera_transform(kErs1100, HeadAngles{angle_from_deg(-20), Angle{0}, Angle{0}}, level, &t), Status::ok);
  ASSERT_EQ(camera_transform(kErs1100, HeadAngles{angle_from_deg(-90), Angle{0}, Angle{0}}, level, &down), Status::ok);
  auto ws = std::make_unique<RobotWorkspace>();
  auto r = std::make_unique<RobotResult>();
  // No stickers.
  auto f = carpet();
  ASSERT_EQ(extract_robots(*f, t, model, kDefaultFootRule, ws.get(), r.get()), Status::ok);
  EXPECT_EQ(r->count, 0);
  // Stickers everywhere: one robot, the whole image; no carpet to find.
  std::memset(f->c, kCdtRed, sizeof f->c);
  ASSERT_EQ(extract_robots(*f, t, model, kDefaultFootRule, ws.get(), r.get()), Status::ok);
  ASSERT_EQ(r->count, 1);
  EXPECT_EQ(r->blobs[0].pixels, kImageWidth * kImageHeight);
  EXPECT_EQ(r->blobs[0].centre_x, 43 * 256 + 128);
  EXPECT_FALSE(r->observations[0].found);
  // A robot cut by the image's left border: start points off the image are not searched.
  auto g = standing_robot();
  fill(g.get(), 0, 10, 5, 16, kCdtRed);
  ASSERT_EQ(extract_robots(*g, t, model, kDefaultFootRule, ws.get(), r.get()), Status::ok);
  ASSERT_EQ(r->count, 2);
  const int cut = r->blobs[0].x_min == 0 ? 0 : 1;
  EXPECT_EQ(r->blobs[cut].x_min, 0);
  EXPECT_EQ(r->searches[cut].result[0], SearchResult::outside);
  EXPECT_NE(r->searches[cut].result[kFootSearches - 1], SearchResult::outside);
  // The camera straight down: phi undefined, each robot says so.
  ASSERT_EQ(extract_robots(*g, down, model, kDefaultFootRule, ws.get(), r.get()), Status::ok);
  EXPECT_EQ(r->tilt, Status::camera_vertical);
  EXPECT_EQ(r->observations[0].status, Status::camera_vertical);
  // Noise: random C bytes in every pixel.
  std::uint32_t state = 99;
  for (int y = 0; y < kImageHeight; ++y) {
    for (int x = 0; x < kImageWidth; ++x) {
      state = state * 1664525u + 1013904223u;
      f->c[y][x] = static_cast<std::uint8_t>(state >> 24);
    }
  }
  ASSERT_EQ(extract_robots(*f, t, model, kDefaultFootRule, ws.get(), r.get()), Status::ok);
  EXPECT_GT(r->runs_dropped, 0);  // more runs than any field scene: no robot (robots.hpp)
  EXPECT_EQ(r->count, 0);
  for (int k = 0; k < r->count; ++k) {
    EXPECT_TRUE(r->blobs[k].pixels >= kMinStickerPixels && r->blobs[k].centre_x >= 0 &&
                r->blobs[k].centre_x <= 87 * 256 && r->blobs[k].centre_y <= 59 * 256);
    EXPECT_TRUE(r->searches[k].foot_x < kImageWidth && r->searches[k].foot_y < kImageHeight);
  }
  // Null pointers, a rule with no name, a blob outside the image.
  EXPECT_EQ(median_filter(*f, nullptr), Status::invalid_argument);
  EXPECT_EQ(find_stickers(ws->planes, nullptr, nullptr), Status::invalid_argument);
  EXPECT_EQ(extract_robots(*f, t, model, kDefaultFootRule, nullptr, r.get()), Status::invalid_argument);
  EXPECT_EQ(extract_robots(*f, t, model, static_cast<FootRule>(9), ws.get(), r.get()), Status::invalid_argument);
  FootSearch s{};
  s.phi_step = 77;
  const StickerBlob outside{Team::red, 9, 0, 0, 0, 0, 88 * 256, 10 * 256};
  EXPECT_EQ(search_foot(*f, ws->planes, outside, Angle{0}, &s), Status::invalid_argument);
  EXPECT_EQ(s.phi_step, 77);
  EXPECT_EQ(search_foot(*f, ws->planes, r->blobs[0], Angle{0}, nullptr), Status::invalid_argument);
  RobotObservation o{};
  EXPECT_EQ(observe_foot(s, static_cast<FootRule>(9), t, model, &o), Status::invalid_argument);
  EXPECT_EQ(observe_foot(s, FootRule::pixel, t, model, nullptr), Status::invalid_argument);
}

}  // namespace
}  // namespace turf
