// The wall/line step on frames built by hand, where every answer can be
// worked out on paper: sub-pixel positions (eq. 2.3.2-2.3.3 from the correct
// side), both polarity rules, the peak and its tie rule, segments, the 30 /
// 1000 rule, observation. Bad input and the bound on a Hough cell are in
// tests/test_lines_bad_input.cpp.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <memory>

#include "lines_fixtures.hpp"
#include "turf/lines.hpp"

namespace turf {
namespace {

struct Run {
  FieldMask field;
  EdgeWorkspace scratch;
  EdgePoints points;
  HoughWorkspace hough;
  HoughPeak peaks[kPolarities];
};

std::unique_ptr<Run> run(const Frame& f, const LineParams& params = kDefaultLineParams) {
  auto r = std::make_unique<Run>();
  EXPECT_EQ(make_field_mask(f, &r->field), Status::ok);
  EXPECT_EQ(extract_edge_points(f, r->field, params, &r->scratch, &r->points), Status::ok);
  EXPECT_EQ(hough_transform(r->points, &r->hough, r->peaks), Status::ok);
  return r;
}

TEST(Lines, SubPixelPositionIsMeasuredFromTheDarkSide) {
  // Edge at x = 40.3: pixel 40 is 80% carpet (Y = 92, dark green). The
  // thesis's x_e = (p_c - p_l) / (p_r - p_l) = 0.2 would put the edge at
  // 40.7; from the dark border it is 0.8 px: 40.3, on the 1/16 grid 40.3125.
  const auto f = vertical_edge(40.3);
  ASSERT_EQ(f->y[0][40], 92);
  for (const LineParams& params : {kDefaultLineParams, kThesisLineParams}) {
    const auto r = run(*f, params);
    ASSERT_EQ(r->points.count, kImageHeight);
    for (int i = 0; i < r->points.count; ++i) {
      const EdgePoint& e = r->points.points[i];
      EXPECT_EQ(e.px, 40);
      EXPECT_EQ(e.py, i);
      EXPECT_EQ(e.axis, EdgeAxis::horizontal);
      EXPECT_EQ(e.bright, 1);
      EXPECT_EQ(e.x, 40 * 256 + 5 * 16);  // round(16 * 0.8) - 8 = 5 sixteenths
      EXPECT_EQ(e.y, i * 256);
      EXPECT_EQ(e.polarity, Polarity::right);  // the right neighbour is brighter: both rules
    }
  }
}

TEST(Lines, TheMixedPixelMayBeTheOneTheCImageCallsOffTheField) {
  // Edge at x = 40.9: pixel 41 is 40% carpet (Y = 156, not dark green), so
  // the boundary pixel 40 is pure carpet. On pixel 40 (the thesis) eq. 2.3.2
  // clamps to its border, 40.5; on the mixed pixel 41 it gives 40.9 (grid:
  // 40.875).
  const auto f = vertical_edge(40.9);
  ASSERT_EQ(f->c[0][41], 0);
  ASSERT_EQ(f->c[0][40], kCdtDarkGreen);
  const auto mixed = run(*f, kDefaultLineParams);
  const auto thesis = run(*f, kThesisLineParams);
  ASSERT_EQ(mixed->points.count, kImageHeight);
  ASSERT_EQ(thesis->points.count, kImageHeight);
  EXPECT_EQ(mixed->points.points[7].px, 41);
  EXPECT_EQ(mixed->points.points[7].x, 41 * 256 - 2 * 16);  // round(16 * 0.4) - 8 = -2
  EXPECT_EQ(thesis->points.points[7].px, 40);
  EXPECT_EQ(thesis->points.points[7].x, 40 * 256 + 8 * 16);  // the dark fraction clamps to 1
}

TEST(Lines, PeakSegmentAndWallOfAVerticalEdge) {
  const auto f = vertical_edge(40.3);
  const auto r = run(*f);
  // rho = x cos 0 = 40.3125 -> 40 at m = 0, every point; nothing left.
  EXPECT_EQ(r->peaks[1].votes, kImageHeight);
  EXPECT_EQ(r->peaks[1].m, 0);
  EXPECT_EQ(r->peaks[1].rho, 40);
  EXPECT_EQ(r->peaks[0].votes, 0);
  EXPECT_EQ(r->hough.acc[1].cells[0][40 - kHoughRhoMin], kImageHeight);
  LineSegment seg{};
  EXPECT_EQ(segment_from_peak(r->points, Polarity::left, r->peaks[0], kDefaultLineParams, &seg), Status::no_segment);
  ASSERT_EQ(segment_from_peak(r->points, Polarity::right, r->peaks[1], kDefaultLineParams, &seg), Status::ok);
  EXPECT_EQ(seg.reliability, kImageHeight);
  // Along t = (-sin, cos) = (0, 1): the extremes are the top and bottom rows.
  EXPECT_EQ(seg.first, 0);
  EXPECT_EQ(seg.last, kImageHeight - 1);
  EXPECT_EQ(seg.y0, 0);
  EXPECT_EQ(seg.y1, 59 * 256);
  EXPECT_EQ(seg.bright, 1);  // toward +(cos 0, sin 0) = +x
  ASSERT_EQ(classify_segment(r->field, kDefaultLineParams, &seg), Status::ok);
  // Columns 0..40 are dark green; rho = 40 puts column 40's pixel centres on
  // the line itself, where they count for neither side.
  EXPECT_EQ(seg.field_pixels[0], 40 * kImageHeight);
  EXPECT_EQ(seg.field_pixels[1], 0);
  EXPECT_EQ(seg.kind, LineKind::wall);
}

// A painted line across the image, rows 30 and 31 white: two edges.
std::unique_ptr<Frame> horizontal_line() {
  auto f = carpet();
  for (int x = 0; x < kImageWidth; ++x) {
    paint(f.get(), x, 30, kWhiteY, false);
    paint(f.get(), x, 31, kWhiteY, false);
  }
  return f;
}

TEST(Lines, AHorizontalLineSplitsByTheGradientRuleNotByTheThesisRule) {
  const auto f = horizontal_line();
  // Gradient rule: the upper edge (white below) is right, the lower left;
  // each accumulator holds one whole edge: 88 votes at theta = 90 deg.
  const auto g = run(*f, kDefaultLineParams);
  ASSERT_EQ(g->points.count, 2 * kImageWidth);
  for (int p = 0; p < kPolarities; ++p) {
    EXPECT_EQ(g->peaks[p].votes, kImageWidth);
    EXPECT_EQ(g->peaks[p].m, 45);
  }
  // The boundary pixels of rows 29 and 32 are pure carpet: the edges lie on
  // their borders, y = 29.5 and 31.5, and rho rounds half up to 30 and 32.
  EXPECT_EQ(g->peaks[1].rho, 30);
  EXPECT_EQ(g->peaks[0].rho, 32);
  // The thesis's rule: left and right neighbours are equal, the tie goes to
  // left for every point, and both edges share one accumulator: the
  // near-random polarity of the spec's NOTE at its most extreme.
  const auto t = run(*f, kThesisLineParams);
  ASSERT_EQ(t->points.count, 2 * kImageWidth);
  EXPECT_EQ(t->peaks[1].votes, 0);
  EXPECT_EQ(t->peaks[0].votes, kImageWidth);
  EXPECT_EQ(t->peaks[0].rho, 30);  // the tie rule: the smaller rho of the two equal peaks
}

TEST(Lines, TheLineIsALineByTheThirtyAndThousandRule) {
  const auto f = horizontal_line();
  const auto r = run(*f);
  for (int p = 0; p < kPolarities; ++p) {
    LineSegment seg{};
    ASSERT_EQ(segment_from_peak(r->points, static_cast<Polarity>(p), r->peaks[p], kDefaultLineParams, &seg),
              Status::ok);
    EXPECT_EQ(seg.reliability, kImageWidth);
    ASSERT_EQ(classify_segment(r->field, kDefaultLineParams, &seg), Status::ok);
    // 30 rows of 88 above, 28 below (rows on the line count for neither).
    EXPECT_GE(seg.field_pixels[0], 1000);
    EXPECT_GE(seg.field_pixels[1], 1000);
    EXPECT_EQ(seg.kind, LineKind::line);
    // Bright toward +normal (down) for the upper edge, against it for the lower.
    EXPECT_EQ(seg.bright, p == 1 ? 1 : -1);
  }
}

TEST(Lines, ObservationOfALineStraightAheadOfALevelCamera) {
  // A camera straight ahead and level (p = r = 0, legs 80/80/113 as Table
  // 3.1's turn1 has h1 = h2): the image row y meets the field straight
  // ahead (x_r = 0 at x = 43.5), so a horizontal edge is a line across the
  // robot's path: zeta = 0 and lambda = the ground distance of that row.
  const Camera cam = camera(-20, LegHeights{80 * kMmOne, 80 * kMmOne, 113 * kMmOne});
  const CameraModel& model = cam.model;
  const CameraTransform& t = cam.transform;
  LineSegment seg{};
  seg.polarity = Polarity::left;
  seg.m = 45;
  seg.rho = 40;
  seg.bright = -1;  // white above: a near edge, the field on the robot's side
  seg.x0 = 0;
  seg.y0 = seg.y1 = 40 * 256;
  seg.x1 = 87 * 256;
  LineObservation o{};
  ASSERT_EQ(observe_segment(seg, t, model, kDefaultLineParams, &o), Status::ok);
  GroundPoint centre{};
  ASSERT_EQ(ground_point(t, model, 43 * 256 + 128, 40 * 256, &centre), Status::ok);
  EXPECT_NEAR(o.lambda, centre.y, 2);  // both 1/16 mm: within 1/8 mm
  EXPECT_NEAR(angle_to_deg_q16(o.zeta) / 65536.0, 0.0, 0.01);
  EXPECT_TRUE(o.field_toward_robot);
  EXPECT_FALSE(o.clipped[0] || o.clipped[1]);
  // The same edge with the field beyond it: a far edge.
  seg.bright = 1;
  ASSERT_EQ(observe_segment(seg, t, model, kDefaultLineParams, &o), Status::ok);
  EXPECT_FALSE(o.field_toward_robot);
}

TEST(Lines, ASegmentCrossingTheHorizonIsClippedOrUnusable) {
  // Level body, level camera: the rows above the centre never meet the field.
  const Camera cam = camera(0, LegHeights{80 * kMmOne, 80 * kMmOne, 80 * kMmOne});
  const CameraModel& model = cam.model;
  const CameraTransform& t = cam.transform;
  LineSegment seg{};
  seg.m = 0;
  seg.bright = 1;
  seg.x0 = seg.x1 = 20 * 256;  // a vertical image segment from the top to the bottom row
  seg.y0 = 0;
  seg.y1 = 59 * 256;
  LineObservation o{};
  ASSERT_EQ(observe_segment(seg, t, model, kDefaultLineParams, &o), Status::ok);
  EXPECT_TRUE(o.clipped[0]);
  EXPECT_FALSE(o.clipped[1]);
  // The kept part ends where the field is 4 m away (the range).
  const double far = std::hypot(o.end[0].x, o.end[0].y) / 16.0;
  EXPECT_NEAR(far, 4000.0, 1.0);
  EXPECT_GT(o.end_px[1], 29 * 256 + 128);  // below the horizon, the centre row
  // Wholly above the horizon: unusable, said why, nothing made up.
  seg.y1 = 10 * 256;
  o.lambda = 12345;
  EXPECT_EQ(observe_segment(seg, t, model, kDefaultLineParams, &o), Status::behind_camera);
  EXPECT_EQ(o.status, Status::behind_camera);
  EXPECT_EQ(o.lambda, 0);
  // Within the image rows that meet the field, but all beyond the range.
  LineParams near = kDefaultLineParams;
  near.max_range = 100 * kMmOne;
  seg.y0 = 35 * 256;
  seg.y1 = 36 * 256;
  EXPECT_EQ(observe_segment(seg, t, model, near, &o), Status::out_of_range);
}

// The windowed Hough's gradient row (lines.hpp): the row whose direction is
// most nearly parallel to g, against trying all 90 rows, over every gradient
// with both components within 96 and every 5th of each beyond (202 K of the
// 4.2 M a Sobel can give; all 4.2 M agreed when the rule was written); bad
// input refused.
TEST(Lines, TheGradientRowIsTheNearestOfAllNinetyRows) {
  long checked = 0;
  int rows_seen[kHoughAngles] = {};
  for (std::int32_t gx = -kSobelMax; gx <= kSobelMax; ++gx) {
    for (std::int32_t gy = -kSobelMax; gy <= kSobelMax; ++gy) {
      const bool small = std::abs(gx) <= 96 && std::abs(gy) <= 96;
      if ((gx == 0 && gy == 0) || (!small && (gx % 5 != 0 || gy % 5 != 0))) continue;
      int want = 0;
      long top = -1;
      for (int m = 0; m < kHoughAngles; ++m) {
        const long dot = std::labs(long{kHoughTrig.cos[m]} * gx + long{kHoughTrig.sin[m]} * gy);
        if (dot > top) top = dot, want = m;
      }
      std::int32_t got = -1;
      ASSERT_EQ(gradient_row(gx, gy, &got), Status::ok);
      ASSERT_EQ(got, want) << "g = (" << gx << ", " << gy << ")";
      ++rows_seen[want];
      ++checked;
    }
  }
  EXPECT_GT(checked, 200000);
  for (int m = 0; m < kHoughAngles; ++m) EXPECT_GT(rows_seen[m], 0) << "row " << m;
  std::int32_t row = -7;
  EXPECT_EQ(gradient_row(0, 0, &row), Status::invalid_argument);
  EXPECT_EQ(gradient_row(kSobelMax + 1, 3, &row), Status::invalid_argument);
  EXPECT_EQ(gradient_row(3, -kSobelMax - 1, &row), Status::invalid_argument);
  EXPECT_EQ(gradient_row(3, 4, nullptr), Status::invalid_argument);
  EXPECT_EQ(row, -7);
}

}  // namespace
}  // namespace turf
