// The wall/line step on frames built by hand, where every answer can be
// worked out on paper: sub-pixel positions (eq. 2.3.2-2.3.3 from the correct
// side), both polarity rules, the peak and its tie rule, segments, the 30 /
// 1000 rule, observation; then bad input and the bound on a Hough cell.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <set>

#include "turf/lines.hpp"

namespace turf {
namespace {

constexpr std::uint8_t kCarpetY = 60, kWhiteY = 220;

// A frame of carpet (dark green, Y = 60) to be painted on.
std::unique_ptr<Frame> carpet() {
  auto f = std::make_unique<Frame>();
  std::memset(f->y, kCarpetY, sizeof f->y);
  std::memset(f->u, 128, sizeof f->u);
  std::memset(f->v, 128, sizeof f->v);
  std::memset(f->c, kCdtDarkGreen, sizeof f->c);
  return f;
}

void paint(Frame* f, int x, int y, std::uint8_t lum, bool field) {
  f->y[y][x] = lum;
  f->c[y][x] = field ? kCdtDarkGreen : 0;
}

// White (not field) right of x = edge, in every row; the pixel the edge
// crosses is the area mix of the two (dark green when mostly carpet, as a
// CDT tuned to the carpet would say).
std::unique_ptr<Frame> vertical_edge(double edge) {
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
Camera camera(int tilt_deg, const LegHeights& legs) {
  Camera c{};
  EXPECT_EQ(make_camera_model(kErs1100Camera, CameraKind::pinhole, &c.model), Status::ok);
  EXPECT_EQ(camera_transform(kErs1100, HeadAngles{angle_from_deg(tilt_deg), Angle{0}, Angle{0}}, legs, &c.transform),
            Status::ok);
  return c;
}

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

TEST(Lines, FramesWithoutEdgesGiveEmptyResults) {
  const Camera cam = camera(-20, kThesisPostures[1].legs);
  const CameraModel& model = cam.model;
  const CameraTransform& t = cam.transform;
  auto w = std::make_unique<LineWorkspace>();
  const auto all = [&](std::uint8_t lum, std::uint8_t c) {
    auto f = carpet();
    std::memset(f->y, lum, sizeof f->y);
    std::memset(f->c, c, sizeof f->c);
    return f;
  };
  struct Case {
    const char* name;
    std::unique_ptr<Frame> frame;
  } cases[] = {{"all carpet", all(kCarpetY, kCdtDarkGreen)},
               {"all white", all(255, 0)},
               {"no dark green", all(kCarpetY, kCdtGreen | kCdtRed)},
               {"saturated carpet", all(255, kCdtDarkGreen)},
               {"black", all(0, 0)}};
  for (const Case& c : cases) {
    LineResult r{};
    ASSERT_EQ(extract_lines(*c.frame, t, model, kDefaultLineParams, w.get(), &r), Status::ok) << c.name;
    EXPECT_EQ(r.edge_points, 0) << c.name;
    EXPECT_EQ(r.count, 0) << c.name;
    EXPECT_EQ(r.peaks[0].votes + r.peaks[1].votes, 0) << c.name;
  }
  // One lone white pixel: four points around it, each its own polarity side.
  auto lone = carpet();
  paint(lone.get(), 50, 20, kWhiteY, false);
  LineResult r{};
  ASSERT_EQ(extract_lines(*lone, t, model, kDefaultLineParams, w.get(), &r), Status::ok);
  EXPECT_EQ(r.edge_points, 4);
  EXPECT_LE(r.count, 2);
  for (int i = 0; i < r.count; ++i) EXPECT_EQ(r.segments[i].reliability, 2);
}

TEST(Lines, EveryPixelAnEdgeFillsThePointsAndCountsTheRest) {
  // Stripes two carpet, two white: every carpet pixel is a boundary pixel
  // with a strong step to one side: 2,580 edge points (those of column 0
  // have no left neighbour to measure with) for 1,024 places.
  // (A checkerboard has none: each carpet pixel is as bright on its left as
  // on its right, so no axis crosses an edge.)
  auto f = carpet();
  for (int y = 0; y < kImageHeight; ++y) {
    for (int x = 0; x < kImageWidth; ++x) {
      if (x % 4 >= 2) paint(f.get(), x, y, kWhiteY, false);
    }
  }
  const Camera cam = camera(-20, kThesisPostures[1].legs);
  const CameraModel& model = cam.model;
  const CameraTransform& t = cam.transform;
  auto w = std::make_unique<LineWorkspace>();
  LineResult r{};
  ASSERT_EQ(extract_lines(*f, t, model, kDefaultLineParams, w.get(), &r), Status::ok);
  EXPECT_EQ(r.edge_points, kMaxEdgePoints);
  EXPECT_EQ(r.edge_points + r.edge_points_dropped, 43 * kImageHeight);
  // Every point is in its own pixel and polarity, so no cell exceeds the bound.
  for (int p = 0; p < kPolarities; ++p) EXPECT_LE(r.peaks[p].votes, kHoughMaxCellVotes);
  EXPECT_LE(r.count, 2);
}

// Garbage frames (random luminance and C bytes, at several densities of dark
// green), through the whole step with random head angles: every output in
// its documented range, every status from the documented set.
TEST(Lines, GarbageFramesGiveResultsInTheirRanges) {
  std::uint32_t state = 12345;
  const auto next = [&state]() {
    state = state * 1664525u + 1013904223u;
    return state >> 8;
  };
  auto f = carpet();
  auto w = std::make_unique<LineWorkspace>();
  int segments = 0, usable = 0;
  for (int frame = 0; frame < 60; ++frame) {
    const std::uint32_t density = next() % 5;  // dark green in 0, 1/4, ... all of the pixels
    for (int y = 0; y < kImageHeight; ++y) {
      for (int x = 0; x < kImageWidth; ++x) {
        f->y[y][x] = static_cast<std::uint8_t>(next());
        const std::uint8_t c = static_cast<std::uint8_t>(next()) & static_cast<std::uint8_t>(~kCdtDarkGreen);
        f->c[y][x] = static_cast<std::uint8_t>(c | (next() % 4 < density ? kCdtDarkGreen : 0));
      }
    }
    const Camera cam = camera(-35 + static_cast<int>(next() % 50), kThesisPostures[next() % 5].legs);
    const LineParams& params = frame % 2 ? kDefaultLineParams : kThesisLineParams;
    LineResult r{};
    ASSERT_EQ(extract_lines(*f, cam.transform, cam.model, params, w.get(), &r), Status::ok);
    ASSERT_GE(r.edge_points, 0);
    ASSERT_LE(r.edge_points, kMaxEdgePoints);
    ASSERT_GE(r.edge_points_dropped, 0);
    ASSERT_LE(r.count, kMaxLineSegments);
    for (int k = 0; k < r.count; ++k) {
      const LineSegment& s = r.segments[k];
      EXPECT_TRUE(s.m >= 0 && s.m < kHoughAngles && s.rho >= kHoughRhoMin && s.rho <= kHoughRhoMax);
      EXPECT_TRUE(s.votes >= 1 && s.votes <= kHoughMaxCellVotes && s.reliability >= 2 &&
                  s.reliability <= r.edge_points);
      EXPECT_TRUE(s.kind == LineKind::wall || s.kind == LineKind::line || s.kind == LineKind::unknown);
      const LineObservation& o = r.observations[k];
      const Status st = o.status;
      EXPECT_TRUE(st == Status::ok || st == Status::behind_camera || st == Status::out_of_range ||
                  st == Status::degenerate_segment)
          << status_name(st);
      ++segments;
      if (st != Status::ok) continue;
      ++usable;
      EXPECT_GE(o.lambda, 0);
      EXPECT_LE(o.lambda, params.max_range);  // the foot is no farther than the nearer endpoint
      for (const GroundPoint& g : o.end) {
        EXPECT_LE(std::hypot(g.x, g.y), params.max_range + 1.0);
      }
    }
  }
  std::printf("  60 garbage frames: %d segments, %d usable\n", segments, usable);
  EXPECT_GT(segments, 0);
}

TEST(Lines, BadArgumentsAreRejectedAndChangeNothing) {
  const auto f = vertical_edge(40.3);
  auto w = std::make_unique<LineWorkspace>();
  EdgePoints& points = w->points;
  points.count = -7;
  LineParams bad[6] = {kDefaultLineParams, kDefaultLineParams, kDefaultLineParams,
                       kDefaultLineParams, kDefaultLineParams, kDefaultLineParams};
  bad[0].edge_contrast = 0;
  bad[1].near_distance_q4 = 0;
  bad[2].min_reliability = 1;
  bad[3].max_range = 0;
  bad[4].polarity = static_cast<PolarityRule>(7);
  bad[5].wall_field_pixels = -1;
  for (const LineParams& p : bad) {
    EXPECT_EQ(check_line_params(p), Status::invalid_argument);
    EXPECT_EQ(extract_edge_points(*f, w->field, p, &w->edge_scratch, &points), Status::invalid_argument);
    EXPECT_EQ(points.count, -7);
  }
  EXPECT_EQ(check_line_params(kDefaultLineParams), Status::ok);
  EXPECT_EQ(check_line_params(kThesisLineParams), Status::ok);
  EXPECT_EQ(make_field_mask(*f, nullptr), Status::invalid_argument);
  ASSERT_EQ(make_field_mask(*f, &w->field), Status::ok);
  EXPECT_EQ(extract_edge_points(*f, w->field, kDefaultLineParams, nullptr, &points), Status::invalid_argument);
  EXPECT_EQ(extract_edge_points(*f, w->field, kDefaultLineParams, &w->edge_scratch, nullptr), Status::invalid_argument);

  // The Hough takes only points as extract_edge_points makes them.
  ASSERT_EQ(extract_edge_points(*f, w->field, kDefaultLineParams, &w->edge_scratch, &points), Status::ok);
  HoughPeak peaks[kPolarities] = {{-1, -1, -1}, {-1, -1, -1}};
  EXPECT_EQ(hough_transform(points, nullptr, peaks), Status::invalid_argument);
  EXPECT_EQ(hough_transform(points, &w->hough, nullptr), Status::invalid_argument);
  const auto corrupt = [&](void (*edit)(EdgePoint*)) {
    const EdgePoint kept = points.points[3];
    edit(&points.points[3]);
    const Status s = hough_transform(points, &w->hough, peaks);
    points.points[3] = kept;
    return s;
  };
  EXPECT_EQ(corrupt([](EdgePoint* e) { e->x += 8; }), Status::invalid_argument);        // off the grid
  EXPECT_EQ(corrupt([](EdgePoint* e) { e->x += 9 * 16; }), Status::invalid_argument);   // outside its pixel
  EXPECT_EQ(corrupt([](EdgePoint* e) { e->y += 16; }), Status::invalid_argument);       // off its axis
  EXPECT_EQ(corrupt([](EdgePoint* e) { e->px = 88; }), Status::invalid_argument);       // outside the image
  EXPECT_EQ(corrupt([](EdgePoint* e) { e->py = 4; }), Status::invalid_argument);        // a second point in pixel 40,4
  EXPECT_EQ(corrupt([](EdgePoint* e) { e->polarity = static_cast<Polarity>(2); }), Status::invalid_argument);
  EXPECT_EQ(peaks[0].votes, -1);  // untouched by every failure
  points.count = kMaxEdgePoints + 1;
  EXPECT_EQ(hough_transform(points, &w->hough, peaks), Status::invalid_argument);
  points.count = kImageHeight;

  LineSegment seg{};
  seg.reliability = -3;
  EXPECT_EQ(segment_from_peak(points, Polarity::right, HoughPeak{60, 90, 40}, kDefaultLineParams, &seg),
            Status::invalid_argument);
  EXPECT_EQ(segment_from_peak(points, Polarity::right, HoughPeak{60, 0, 200}, kDefaultLineParams, &seg),
            Status::invalid_argument);
  EXPECT_EQ(segment_from_peak(points, static_cast<Polarity>(5), HoughPeak{60, 0, 40}, kDefaultLineParams, &seg),
            Status::invalid_argument);
  EXPECT_EQ(seg.reliability, -3);
  // Too few points near the line for the parameters: no segment.
  LineParams strict = kDefaultLineParams;
  strict.min_reliability = kImageHeight + 1;
  EXPECT_EQ(segment_from_peak(points, Polarity::right, HoughPeak{60, 0, 40}, strict, &seg), Status::no_segment);
  EXPECT_EQ(seg.reliability, -3);

  seg.m = 90;
  EXPECT_EQ(classify_segment(w->field, kDefaultLineParams, &seg), Status::invalid_argument);
  EXPECT_EQ(classify_segment(w->field, kDefaultLineParams, nullptr), Status::invalid_argument);

  const Camera cam = camera(-20, kThesisPostures[1].legs);
  const CameraModel& model = cam.model;
  const CameraTransform& t = cam.transform;
  seg.m = 0;
  seg.bright = 1;
  seg.x0 = seg.x1 = 40 * 256;
  seg.y0 = 0;
  seg.y1 = 60 * 256;  // outside the image (59.5 is its edge)
  LineObservation o{};
  o.lambda = 77;
  EXPECT_EQ(observe_segment(seg, t, model, kDefaultLineParams, &o), Status::invalid_argument);
  seg.y1 = 59 * 256;
  seg.bright = 0;
  EXPECT_EQ(observe_segment(seg, t, model, kDefaultLineParams, &o), Status::invalid_argument);
  EXPECT_EQ(observe_segment(seg, t, model, kDefaultLineParams, nullptr), Status::invalid_argument);
  EXPECT_EQ(o.lambda, 77);

  LineResult r{};
  r.count = 9;
  EXPECT_EQ(extract_lines(*f, t, model, bad[0], w.get(), &r), Status::invalid_argument);
  EXPECT_EQ(extract_lines(*f, t, model, kDefaultLineParams, nullptr, &r), Status::invalid_argument);
  EXPECT_EQ(extract_lines(*f, t, model, kDefaultLineParams, w.get(), nullptr), Status::invalid_argument);
  EXPECT_EQ(r.count, 9);
}

// The counter width: a cell counts one vote per point, at most one point
// per pixel and polarity (extract_edge_points and hough_transform enforce
// it), and every point lies on its pixel's cross {centre + (e, 0)} or
// {centre + (0, e)}, |e| <= 8/16 px. So no cell can count more votes than
// there are pixels whose cross reaches it: counted here for every cell.
TEST(Lines, NoHoughCellCanExceedItsEightBitCounter) {
  std::vector<int> reach(kHoughAngles * kHoughRhoCells, 0);
  int worst = 0, worst_m = 0, worst_rho = 0;
  for (int m = 0; m < kHoughAngles; ++m) {
    std::fill(reach.begin(), reach.end(), 0);
    const int c = kHoughTrig.cos[m], s = kHoughTrig.sin[m];
    for (int y = 0; y < kImageHeight; ++y) {
      for (int x = 0; x < kImageWidth; ++x) {
        std::set<int> cells;
        for (int e = -8; e <= 8; ++e) {
          cells.insert(((16 * x + e) * c + 16 * y * s + (1 << 17)) >> 18);
          cells.insert((16 * x * c + (16 * y + e) * s + (1 << 17)) >> 18);
        }
        for (int rho : cells) {
          ASSERT_GE(rho, kHoughRhoMin);
          ASSERT_LE(rho, kHoughRhoMax);
          const int n = ++reach[static_cast<std::size_t>(m * kHoughRhoCells + rho - kHoughRhoMin)];
          if (n > worst) {
            worst = n;
            worst_m = m;
            worst_rho = rho;
          }
        }
      }
    }
  }
  std::printf("  a Hough cell can get at most %d votes (at theta %d deg, rho %d): the counter holds %d\n", worst,
              2 * worst_m, worst_rho, kHoughMaxCellVotes);
  EXPECT_LE(worst, kHoughMaxCellVotes);
}

}  // namespace
}  // namespace turf
