// The landmark step on frames built by hand, where every answer can be worked
// out on paper: the blobs' statistics, order and capacities, the pairing and
// naming of pillars, the statuses of unusable sightings, the distance of a
// pillar on the optical axis of a level camera; then bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <memory>

#include "landmarks_fixtures.hpp"

namespace turf {
namespace {

std::unique_ptr<LandmarkResult> landmarks_of(const Frame& f, const LevelCamera& c) {
  auto ws = std::make_unique<ColourWorkspace>();
  auto r = std::make_unique<LandmarkResult>();
  EXPECT_EQ(extract_landmarks(f, c.transform, c.model, ws.get(), r.get()), Status::ok);
  return r;
}

std::unique_ptr<ColourBlobs> blobs_of(const Frame& f) {
  auto ws = std::make_unique<ColourWorkspace>();
  auto b = std::make_unique<ColourBlobs>();
  EXPECT_EQ(find_colour_blobs(f, ws.get(), b.get()), Status::ok);
  return b;
}

TEST(Landmarks, BlobsHaveTheirStatisticsInRasterOrder) {
  auto f = carpet();
  const std::uint8_t pk = kCdtPink;
  f->c[5][10] = f->c[5][11] = f->c[6][10] = f->c[7][10] = pk;  // an L of 4 pink pixels
  f->c[5][30] = f->c[5][31] = f->c[5][32] = kCdtGreen;        // 3: noise, not a blob
  for (int k = 0; k < 4; ++k) f->c[3 + k][50 + k] = kCdtSkyBlue;  // a diagonal: 8-connected
  paint_box(f.get(), 70, 5, 71, 6, kCdtPink | kCdtYellow);   // both colours: a blob of each
  paint_box(f.get(), 20, 20, 21, 21, pk);                    // two 2x2 blocks one column apart
  paint_box(f.get(), 23, 20, 24, 21, pk);
  paint_box(f.get(), 40, 40, 60, 50, kCdtOrange | kCdtRed | kCdtDarkBlue);  // bits not read
  const auto b = blobs_of(*f);
  ASSERT_EQ(b->count, 6);
  EXPECT_EQ(b->runs_dropped, 0);
  EXPECT_EQ(b->blobs_dropped, 0);
  const ColourBlob& sky = b->blobs[0];  // first pixel in row 3
  EXPECT_EQ(sky.colour, kCdtSkyBlue);
  EXPECT_EQ(sky.pixels, 4);
  EXPECT_TRUE(sky.x_min == 50 && sky.x_max == 53 && sky.y_min == 3 && sky.y_max == 6);
  const ColourBlob& l = b->blobs[1];  // row 5, x 10
  EXPECT_EQ(l.colour, kCdtPink);
  EXPECT_EQ(l.pixels, 4);
  EXPECT_TRUE(l.x_min == 10 && l.x_max == 11 && l.y_min == 5 && l.y_max == 7);
  EXPECT_EQ(l.sum_x, 41);
  EXPECT_EQ(l.sum_y, 23);
  EXPECT_EQ(l.sum_xx, 421);
  EXPECT_EQ(l.sum_yy, 135);
  EXPECT_EQ(l.sum_xy, 235);
  // Row 5, x 70: pink before yellow (colour order), the same statistics.
  EXPECT_EQ(b->blobs[2].colour, kCdtPink);
  EXPECT_EQ(b->blobs[3].colour, kCdtYellow);
  EXPECT_EQ(b->blobs[2].sum_xy, b->blobs[3].sum_xy);
  EXPECT_EQ(b->blobs[2].sum_xy, 70 * 5 + 71 * 5 + 70 * 6 + 71 * 6);
  EXPECT_EQ(b->blobs[4].x_min, 20);  // row 20: two blobs, an empty column between them
  EXPECT_EQ(b->blobs[4].x_max, 21);
  EXPECT_EQ(b->blobs[5].x_min, 23);
}

TEST(Landmarks, RunsAndBlobsBeyondTheCapacitiesAreCounted) {
  // Pink in every even column of every row: 44 runs a row, 2640 in all. The
  // first 512 are rows 0..10 (484) and 28 of row 11 (x = 0..54): the column
  // of x = 2k has 12 pixels for k < 28, 11 after; 44 blobs, 32 kept.
  auto f = carpet();
  for (int y = 0; y < kImageHeight; ++y) {
    for (int x = 0; x < kImageWidth; x += 2) f->c[y][x] = kCdtPink;
  }
  const auto b = blobs_of(*f);
  EXPECT_EQ(b->runs_dropped, kImageHeight * kImageWidth / 2 - kMaxColourRuns);
  ASSERT_EQ(b->count, kMaxColourBlobs);
  EXPECT_EQ(b->blobs_dropped, kImageWidth / 2 - kMaxColourBlobs);
  for (int k = 0; k < kMaxColourBlobs; ++k) {
    EXPECT_EQ(b->blobs[k].x_min, 2 * k);
    EXPECT_EQ(b->blobs[k].pixels, k < 28 ? 12 : 11) << k;
    EXPECT_EQ(b->blobs[k].y_max, k < 28 ? 11 : 10) << k;
  }
}

// A pillar on the optical axis of the level camera (columns 40..47, centre
// 43.5): 8 rows a band from row 10, so T = (43.5, 9.5), B = (43.5, 25.5). The
// rays there are (1, 0, v) turned to Sigma_robot, tan e = v = (29.5 - y) K_v.
TEST(Landmarks, PinkOverYellowIsNamedAndMeasured) {
  const LevelCamera cam = level_camera();
  auto f = carpet();
  paint_pillar(f.get(), 40, 47, 10, 8, kCdtPink, kCdtYellow);
  const auto r = landmarks_of(*f, cam);
  EXPECT_EQ(r->blobs.count, 2);
  EXPECT_EQ(r->sightings.tilt, Status::ok);
  ASSERT_EQ(r->sightings.count, 1);
  EXPECT_EQ(r->sightings.dropped, 0);
  const LandmarkSighting& s = r->sightings.sightings[0];
  ASSERT_EQ(s.landmark, landmark_index(kCdtPink, kCdtYellow));
  EXPECT_STREQ(kLandmarks[s.landmark].name, "pink/yellow");
  EXPECT_EQ(r->blobs.blobs[s.top_blob].colour, kCdtPink);
  EXPECT_EQ(r->blobs.blobs[s.bottom_blob].colour, kCdtYellow);
  EXPECT_EQ(s.pixels, 128);
  EXPECT_FALSE(s.clipped);
  ASSERT_EQ(s.status, Status::ok);
  EXPECT_NEAR(s.top_x / 256.0, 43.5, 2 / 256.0);
  EXPECT_NEAR(s.top_y / 256.0, 9.5, 2 / 256.0);
  EXPECT_NEAR(s.bottom_x / 256.0, 43.5, 2 / 256.0);
  EXPECT_NEAR(s.bottom_y / 256.0, 25.5, 2 / 256.0);
  EXPECT_NEAR(s.centre_y / 256.0, 17.5, 2 / 256.0);
  const double kv = std::tan(20.5 * M_PI / 180) / 29.5;
  const double front = 200.0 / (16 * kv), depth = kLandmarkFrontDepth / 16.0;  // straight ahead (+y)
  const double lx = cam.transform.t[0] / 65536.0, ly = cam.transform.t[1] / 65536.0 + front + depth;
  EXPECT_EQ(s.reading.landmark, s.landmark);
  EXPECT_NEAR(s.reading.distance / 16.0, std::hypot(lx, ly), 2.0);
  EXPECT_NEAR(s.reading.bearing.signed_bam() * (360.0 / 4294967296.0), std::atan2(-lx, ly) * 180 / M_PI, 0.05);
  // Twice the height in the image: the front half as far.
  auto g = carpet();
  paint_pillar(g.get(), 40, 47, 2, 16, kCdtPink, kCdtYellow);
  const auto near = landmarks_of(*g, cam);
  ASSERT_EQ(near->sightings.count, 1);
  ASSERT_EQ(near->sightings.sightings[0].status, Status::ok);
  EXPECT_NEAR(near->sightings.sightings[0].reading.distance / 16.0, std::hypot(lx, ly - front / 2), 2.0);
  // Upside down: yellow over pink is the other pillar.
  auto h = carpet();
  paint_pillar(h.get(), 40, 47, 10, 8, kCdtYellow, kCdtPink);
  const auto flipped = landmarks_of(*h, cam);
  ASSERT_EQ(flipped->sightings.count, 1);
  const LandmarkSighting& t = flipped->sightings.sightings[0];
  EXPECT_EQ(t.landmark, landmark_index(kCdtYellow, kCdtPink));
  EXPECT_EQ(flipped->blobs.blobs[t.top_blob].colour, kCdtYellow);
  EXPECT_NEAR(t.reading.distance, s.reading.distance, 2);
}

TEST(Landmarks, ClutterAndLoneBandsMakeNoLandmark) {
  const LevelCamera cam = level_camera();
  auto f = carpet();
  paint_pillar(f.get(), 2, 9, 5, 8, kCdtOrange, kCdtRed);       // ball orange over sticker red
  paint_pillar(f.get(), 14, 21, 5, 8, kCdtDarkBlue, kCdtRed);   // the stickers' colours
  paint_pillar(f.get(), 26, 33, 5, 8, kCdtPink, kCdtOrange);    // pink over a colour not read
  paint_box(f.get(), 40, 30, 47, 37, kCdtGreen);                 // a lone green band
  paint_box(f.get(), 60, 30, 67, 37, kCdtPink);                  // pink beside sky blue:
  paint_box(f.get(), 69, 30, 76, 37, kCdtSkyBlue);               // across the vertical, not along
  const auto r = landmarks_of(*f, cam);
  EXPECT_EQ(r->blobs.count, 4);  // pink, green, pink, sky blue
  for (int k = 0; k < r->blobs.count; ++k) EXPECT_NE(r->blobs.blobs[k].colour & kLandmarkColourBits, 0);
  EXPECT_EQ(r->sightings.tilt, Status::ok);
  EXPECT_EQ(r->sightings.count, 0);
  EXPECT_EQ(r->sightings.dropped, 0);
}

// The status of the one sighting of a frame holding one pillar.
Status status_of(void (*paint)(Frame*), bool* clipped = nullptr) {
  auto f = carpet();
  paint(f.get());
  const auto r = landmarks_of(*f, level_camera());
  EXPECT_EQ(r->sightings.count, 1);
  if (r->sightings.count != 1) return Status::invalid_argument;
  const LandmarkSighting& s = r->sightings.sightings[0];
  if (clipped != nullptr) *clipped = s.clipped;
  if (s.status != Status::ok) {
    EXPECT_EQ(s.reading.distance, 0) << "an unusable sighting is not measured";
  }
  return s.status;
}

TEST(Landmarks, UnusableSightingsSayWhy) {
  bool clipped = false;
  EXPECT_EQ(status_of([](Frame* f) { paint_pillar(f, 0, 7, 10, 8, kCdtPink, kCdtGreen); }, &clipped),
            Status::clipped_by_border);
  EXPECT_TRUE(clipped);
  EXPECT_EQ(status_of([](Frame* f) { paint_pillar(f, 40, 47, 44, 8, kCdtSkyBlue, kCdtPink); }, &clipped),
            Status::clipped_by_border);  // down to row 59
  EXPECT_EQ(status_of([](Frame* f) { paint_pillar(f, 40, 41, 10, 3, kCdtPink, kCdtGreen); }, &clipped),
            Status::too_few_pixels);  // 6 pixels a band
  EXPECT_FALSE(clipped);
  // Clipped comes first: a tiny band at the border.
  EXPECT_EQ(status_of([](Frame* f) { paint_pillar(f, 86, 87, 10, 3, kCdtPink, kCdtGreen); }), Status::clipped_by_border);
  // Widths 10 over 6 (4 * 100 > 9 * 36): one band is not the other's width.
  EXPECT_EQ(status_of([](Frame* f) {
              paint_box(f, 30, 10, 39, 17, kCdtPink);
              paint_box(f, 32, 18, 37, 25, kCdtGreen);
            }),
            Status::bands_disagree);
  // 8 over 6 is within 3/2.
  EXPECT_EQ(status_of([](Frame* f) {
              paint_box(f, 30, 10, 37, 17, kCdtPink);
              paint_box(f, 31, 18, 36, 25, kCdtGreen);
            }),
            Status::ok);
}

TEST(Landmarks, EachPinkBlobTakesTheLargestFreePartner) {
  const LevelCamera cam = level_camera();
  // Yellow (6 x 8) above pink, green (8 x 8) below: green has more pixels.
  auto f = carpet();
  paint_box(f.get(), 41, 12, 46, 19, kCdtYellow);
  paint_pillar(f.get(), 40, 47, 20, 8, kCdtPink, kCdtGreen);
  auto r = landmarks_of(*f, cam);
  ASSERT_EQ(r->sightings.count, 1);
  EXPECT_EQ(r->sightings.sightings[0].landmark, landmark_index(kCdtPink, kCdtGreen));
  // Pink, green, pink: the first pink (blob order) takes the green, the second has none.
  auto g = carpet();
  paint_pillar(g.get(), 40, 47, 10, 8, kCdtPink, kCdtGreen);
  paint_box(g.get(), 40, 26, 47, 33, kCdtPink);
  r = landmarks_of(*g, cam);
  ASSERT_EQ(r->sightings.count, 1);
  EXPECT_EQ(r->sightings.sightings[0].landmark, landmark_index(kCdtPink, kCdtGreen));
  EXPECT_EQ(r->blobs.blobs[r->sightings.sightings[0].top_blob].y_min, 10);
  // Seven pillars: six reported, in the order of their pink blobs, one dropped.
  auto h = carpet();
  for (int k = 0; k < 7; ++k) paint_pillar(h.get(), 2 + 12 * k, 7 + 12 * k, 10, 8, kCdtPink, kCdtSkyBlue);
  r = landmarks_of(*h, cam);
  ASSERT_EQ(r->sightings.count, kMaxLandmarkSightings);
  EXPECT_EQ(r->sightings.dropped, 1);
  for (int k = 0; k < kMaxLandmarkSightings; ++k) {
    EXPECT_EQ(r->blobs.blobs[r->sightings.sightings[k].top_blob].x_min, 2 + 12 * k);
  }
}

TEST(Landmarks, PairsOnTheEdgesOfTheRules) {
  const auto r = landmarks_of(*edge_stacks(), level_camera());
  ASSERT_EQ(r->sightings.count, 3);
  const auto top = [&](int k) { return r->blobs.blobs[r->sightings.sightings[k].top_blob]; };
  const auto bottom = [&](int k) { return r->blobs.blobs[r->sightings.sightings[k].bottom_blob]; };
  // Equal partners: the yellow above comes first in blob order.
  EXPECT_EQ(r->sightings.sightings[0].landmark, landmark_index(kCdtYellow, kCdtPink));
  EXPECT_EQ(top(0).x_min, 2);
  EXPECT_EQ(top(0).y_min, 2);
  // Two empty rows pair, three do not.
  EXPECT_EQ(top(1).x_min, 20);
  EXPECT_EQ(bottom(1).y_min, 20);
  // Offset (2, 4): |along| = 2 |across| pairs; (3, 4) does not.
  EXPECT_EQ(top(2).x_min, 50);
  EXPECT_EQ(bottom(2).x_min, 52);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(r->sightings.sightings[k].status, Status::ok) << k;
}

TEST(Landmarks, TheImageTiltSetsTheVertical) {
  auto f = carpet();
  paint_pillar(f.get(), 40, 47, 10, 8, kCdtPink, kCdtGreen);
  const auto b = blobs_of(*f);
  auto s = std::make_unique<LandmarkSightings>();
  const auto pairs = [&](int phi_deg) {
    EXPECT_EQ(pair_landmarks(*b, angle_from_deg(phi_deg), s.get()), Status::ok);
    return s->count;
  };
  EXPECT_EQ(pairs(20), 1);  // within 26.6 deg of the vertical
  EXPECT_EQ(pairs(-20), 1);
  EXPECT_EQ(pairs(30), 0);
  EXPECT_EQ(pairs(-30), 0);
  EXPECT_EQ(pairs(180), 1);  // the image upside down: pink is at the bottom
  EXPECT_EQ(s->sightings[0].landmark, landmark_index(kCdtGreen, kCdtPink));
  EXPECT_EQ(pairs(0), 1);
  EXPECT_EQ(s->sightings[0].landmark, landmark_index(kCdtPink, kCdtGreen));
  EXPECT_EQ(s->sightings[0].reading.distance, 0) << "pair_landmarks does not measure";
  // The camera straight down: no vertical, no pairs; the blobs are still found.
  LevelCamera down = level_camera();
  ASSERT_EQ(camera_transform(kErs1100, {angle_from_deg(-90), Angle{0}, Angle{0}}, down.legs, &down.transform),
            Status::ok);
  const auto r = landmarks_of(*f, down);
  EXPECT_EQ(r->blobs.count, 2);
  EXPECT_EQ(r->sightings.tilt, Status::camera_vertical);
  EXPECT_EQ(r->sightings.count, 0);
}

TEST(Landmarks, BadInputIsRefused) {
  const LevelCamera cam = level_camera();
  auto f = carpet();
  paint_pillar(f.get(), 40, 47, 10, 8, kCdtPink, kCdtGreen);
  auto ws = std::make_unique<ColourWorkspace>();
  auto r = std::make_unique<LandmarkResult>();
  EXPECT_EQ(find_colour_blobs(*f, nullptr, &r->blobs), Status::invalid_argument);
  EXPECT_EQ(find_colour_blobs(*f, ws.get(), nullptr), Status::invalid_argument);
  EXPECT_EQ(extract_landmarks(*f, cam.transform, cam.model, nullptr, r.get()), Status::invalid_argument);
  EXPECT_EQ(extract_landmarks(*f, cam.transform, cam.model, ws.get(), nullptr), Status::invalid_argument);
  ASSERT_EQ(find_colour_blobs(*f, ws.get(), &r->blobs), Status::ok);
  EXPECT_EQ(pair_landmarks(r->blobs, Angle{0}, nullptr), Status::invalid_argument);
  ColourBlobs bad = r->blobs;
  for (const std::int32_t count : {-1, kMaxColourBlobs + 1}) {
    bad.count = count;
    EXPECT_EQ(pair_landmarks(bad, Angle{0}, &r->sightings), Status::invalid_argument) << count;
  }
  // Blobs no frame can make (a caller's own): refused, the sightings untouched.
  bad = r->blobs;
  r->sightings.count = 77;
  bad.blobs[0].pixels = 0;
  EXPECT_EQ(pair_landmarks(bad, Angle{0}, &r->sightings), Status::invalid_argument);
  bad = r->blobs;
  bad.blobs[1].sum_x = INT32_MAX;
  EXPECT_EQ(pair_landmarks(bad, Angle{0}, &r->sightings), Status::invalid_argument);
  EXPECT_EQ(r->sightings.count, 77);
  ASSERT_EQ(pair_landmarks(r->blobs, Angle{0}, &r->sightings), Status::ok);
  ASSERT_EQ(r->sightings.count, 1);
  EXPECT_EQ(measure_landmark(cam.transform, cam.model, nullptr), Status::invalid_argument);
  // Points far off any image (whose 1/65536 px would overflow): outside_image.
  LandmarkSighting far = r->sightings.sightings[0];
  far.centre_x = INT32_MAX;
  EXPECT_EQ(measure_landmark(cam.transform, cam.model, &far), Status::outside_image);
  // A point off the image: outside_image, in the status too.
  LandmarkSighting s = r->sightings.sightings[0];
  s.top_y = -200;
  EXPECT_EQ(measure_landmark(cam.transform, cam.model, &s), Status::outside_image);
  EXPECT_EQ(s.status, Status::outside_image);
  // One that is not ok is left as it is.
  s = r->sightings.sightings[0];
  s.status = Status::bands_disagree;
  measure_landmark(cam.transform, cam.model, &s);
  EXPECT_EQ(s.status, Status::bands_disagree);
  EXPECT_EQ(s.reading.distance, 0);
  EXPECT_EQ(s.reading.bearing, Angle{0});
}

}  // namespace
}  // namespace turf
