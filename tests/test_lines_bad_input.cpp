// The wall/line step on bad input: frames without edges, a frame that is all
// edges, garbage frames, every bad argument of every stage; and the bound that
// keeps any input within a Hough cell's 8-bit counter.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <memory>
#include <set>
#include <vector>

#include "lines_fixtures.hpp"
#include "turf/lines.hpp"

namespace turf {
namespace {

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
  std::memset(&r, 0x5A, sizeof r);
  ASSERT_EQ(extract_lines(*f, t, model, kDefaultLineParams, w.get(), &r), Status::ok);
  EXPECT_EQ(r.edge_points, kMaxEdgePoints);
  EXPECT_EQ(r.edge_points + r.edge_points_dropped, 43 * kImageHeight);
  // Too many to be a field scene's edges: not measured (lines.hpp).
  EXPECT_EQ(r.count, 0);
  EXPECT_FALSE(r.painted.paired);
  for (int p = 0; p < kPolarities; ++p) EXPECT_EQ(r.peaks[p].votes, 0);
  // The Hough over the kept points: every point is in its own pixel and
  // polarity, so no cell exceeds the bound.
  HoughPeak peaks[kPolarities];
  ASSERT_EQ(hough_transform(w->points, &w->hough, peaks), Status::ok);
  for (int p = 0; p < kPolarities; ++p) {
    EXPECT_GT(peaks[p].votes, 0);
    EXPECT_LE(peaks[p].votes, kHoughMaxCellVotes);
  }
}

// A frame of noise (every byte uniform at random, the faults' noise-frame):
// more edge points than any field scene (292 over the corpus), so the step
// measures nothing from it; before the rule, both polarities gave a usable
// painted line 200-360 mm away.
TEST(Lines, AFrameOfNoiseIsNotMeasured) {
  const Camera cam = camera(-20, kThesisPostures[1].legs);
  auto f = carpet();
  auto w = std::make_unique<LineWorkspace>();
  std::uint32_t state = 777;
  for (int frame = 0; frame < 20; ++frame) {
    auto* bytes = reinterpret_cast<std::uint8_t*>(f.get());
    for (std::size_t i = 0; i < sizeof(Frame); ++i) {
      state = state * 1664525u + 1013904223u;
      bytes[i] = static_cast<std::uint8_t>(state >> 24);
    }
    LineResult r{};
    ASSERT_EQ(extract_lines(*f, cam.transform, cam.model, kDefaultLineParams, w.get(), &r), Status::ok);
    EXPECT_GT(r.edge_points_dropped, 300) << frame;
    EXPECT_EQ(r.count, 0) << frame;
  }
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

// Every bad parameter, refused by check_line_params and by
// extract_edge_points (which leaves the points as they were); null pointers.
void expect_edge_point_arguments_checked(const Frame& f, const LineParams (&bad)[7], LineWorkspace* w) {
  EdgePoints& points = w->points;
  for (const LineParams& p : bad) {
    EXPECT_EQ(check_line_params(p), Status::invalid_argument);
    EXPECT_EQ(extract_edge_points(f, w->field, p, &w->edge_scratch, &points), Status::invalid_argument);
    EXPECT_EQ(points.count, -7);
  }
  EXPECT_EQ(check_line_params(kDefaultLineParams), Status::ok);
  EXPECT_EQ(check_line_params(kThesisLineParams), Status::ok);
  EXPECT_EQ(make_field_mask(f, nullptr), Status::invalid_argument);
  ASSERT_EQ(make_field_mask(f, &w->field), Status::ok);
  EXPECT_EQ(extract_edge_points(f, w->field, kDefaultLineParams, nullptr, &points), Status::invalid_argument);
  EXPECT_EQ(extract_edge_points(f, w->field, kDefaultLineParams, &w->edge_scratch, nullptr), Status::invalid_argument);
}

// Both Houghs take only points as extract_edge_points makes them.
void expect_hough_arguments_checked(const Frame& f, HoughRule rule, LineWorkspace* w) {
  EdgePoints& points = w->points;
  ASSERT_EQ(extract_edge_points(f, w->field, kDefaultLineParams, &w->edge_scratch, &points), Status::ok);
  HoughPeak peaks[kPolarities] = {{-1, -1, -1}, {-1, -1, -1}};
  const auto hough = [&](HoughWorkspace* workspace, HoughPeak* out) {
    return rule == HoughRule::full ? hough_transform(points, workspace, out)
                                   : hough_transform_windowed(f, points, workspace, out);
  };
  EXPECT_EQ(hough(nullptr, peaks), Status::invalid_argument);
  EXPECT_EQ(hough(&w->hough, nullptr), Status::invalid_argument);
  const auto corrupt = [&](void (*edit)(EdgePoint*)) {
    const EdgePoint kept = points.points[3];
    edit(&points.points[3]);
    const Status s = hough(&w->hough, peaks);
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
  EXPECT_EQ(hough(&w->hough, peaks), Status::invalid_argument);
  points.count = -1;
  EXPECT_EQ(hough(&w->hough, peaks), Status::invalid_argument);
  EXPECT_EQ(peaks[0].votes, -1);
  points.count = kImageHeight;
  EXPECT_EQ(hough(&w->hough, peaks), Status::ok);
  EXPECT_GT(peaks[0].votes + peaks[1].votes, 0);
}

// segment_from_peak refuses a bad peak or polarity and classify_segment a bad
// segment, leaving the segment as it was.
void expect_segment_arguments_checked(const EdgePoints& points, const FieldMask& field, LineSegment* s) {
  LineSegment& seg = *s;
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
  EXPECT_EQ(classify_segment(field, kDefaultLineParams, &seg), Status::invalid_argument);
  EXPECT_EQ(classify_segment(field, kDefaultLineParams, nullptr), Status::invalid_argument);
}

// observe_segment refuses an end outside the image, a segment with no bright
// side and a null output, leaving the observation as it was.
void expect_observation_arguments_checked(const CameraTransform& t, const CameraModel& model, LineSegment* s) {
  LineSegment& seg = *s;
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

  // classify_band refuses a segment with no bright side or off the
  // accumulator and a null segment, leaving the segment as it was.
  FieldMask field{};
  o.status = Status::ok;
  seg.kind = LineKind::wall;
  seg.band[0] = 7;
  EXPECT_EQ(classify_band(field, t, model, o, &seg), Status::invalid_argument);  // bright 0
  seg.bright = 1;
  seg.m = kHoughAngles;
  EXPECT_EQ(classify_band(field, t, model, o, &seg), Status::invalid_argument);
  EXPECT_EQ(classify_band(field, t, model, o, nullptr), Status::invalid_argument);
  seg.m = 0;
  o.end_px[2] = 88 * 256;  // a usable observation's endpoint outside the image
  EXPECT_EQ(classify_band(field, t, model, o, &seg), Status::invalid_argument);
  o.end_px[2] = 0;
  o.end[1].x = 8001 * kMmOne;  // or beyond 8 m on the field
  EXPECT_EQ(classify_band(field, t, model, o, &seg), Status::invalid_argument);
  o.end[1].x = 0;
  EXPECT_EQ(seg.kind, LineKind::wall);
  EXPECT_EQ(seg.band[0], 7);
  // An unusable observation: nothing to measure against, unknown.
  seg.m = 0;
  o.status = Status::out_of_range;
  EXPECT_EQ(classify_band(field, t, model, o, &seg), Status::ok);
  EXPECT_EQ(seg.kind, LineKind::unknown);
  EXPECT_EQ(seg.band[0] + seg.band[1] + seg.band[2], 0);
}

TEST(Lines, BadArgumentsAreRejectedAndChangeNothing) {
  const auto f = vertical_edge(40.3);
  auto w = std::make_unique<LineWorkspace>();
  EdgePoints& points = w->points;
  points.count = -7;
  LineParams bad[7] = {kDefaultLineParams, kDefaultLineParams, kDefaultLineParams, kDefaultLineParams,
                       kDefaultLineParams, kDefaultLineParams, kDefaultLineParams};
  bad[0].edge_contrast = 0;
  bad[1].near_distance_q4 = 0;
  bad[2].min_reliability = 1;
  bad[3].max_range = 0;
  bad[4].polarity = static_cast<PolarityRule>(7);
  bad[5].wall_field_pixels = -1;
  bad[6].hough = static_cast<HoughRule>(2);
  ASSERT_NO_FATAL_FAILURE(expect_edge_point_arguments_checked(*f, bad, w.get()));
  ASSERT_NO_FATAL_FAILURE(expect_hough_arguments_checked(*f, HoughRule::full, w.get()));
  ASSERT_NO_FATAL_FAILURE(expect_hough_arguments_checked(*f, HoughRule::windowed, w.get()));
  LineSegment seg{};
  expect_segment_arguments_checked(points, w->field, &seg);
  const Camera cam = camera(-20, kThesisPostures[1].legs);
  const CameraModel& model = cam.model;
  const CameraTransform& t = cam.transform;
  expect_observation_arguments_checked(t, model, &seg);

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
