// The wall/line step against its double reference, stage by stage, on the
// rendered corpus (build/corpus; every frame on the host, every 10th under
// qemu): each stage of the reference gets exactly the input the core's stage
// got. Decisions and grid values must be equal bit for bit; observations
// agree within 0.5 mm and 0.05 deg. Then the ideal reference (libm trig,
// nothing quantized): what fixed point costs.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "corpus_files.hpp"
#include "reference/lines.hpp"
#include "turf/lines.hpp"

namespace turf {
namespace {

using testing::CorpusFile;

ref::SegmentD to_reference(const LineSegment& s) {
  return ref::SegmentD{s.polarity, s.m, s.rho, s.votes, s.reliability, s.first, s.last,
                       s.x0 / 256.0, s.y0 / 256.0, s.x1 / 256.0, s.y1 / 256.0, s.bright, s.kind,
                       {s.field_pixels[0], s.field_pixels[1]}, {s.band[0], s.band[1], s.band[2]}, 0};
}

double wrap_deg(double d) {
  while (d > 180) d -= 360;
  while (d <= -180) d += 360;
  return d;
}

struct Tally {
  long frames = 0, points = 0, cells = 0, segments = 0, observations = 0, clipped = 0, side_mismatch = 0, pairs = 0;
  long kinds[3] = {0, 0, 0};  // usable segments by kind: wall, line, unknown
  double worst_lambda = 0, worst_zeta = 0;
  std::string worst_lambda_at, worst_zeta_at;
};

// Edge pixels, polarity, axis, sub-pixel positions on the grid.
void compare_points(const CorpusFile& f, const FieldMask& field, const LineParams& params, EdgePoints* points,
                    Tally* tally) {
  const std::string& at = f.name;
  EdgeWorkspace scratch;
  ASSERT_EQ(extract_edge_points(f.frame, field, params, &scratch, points), Status::ok);
  const std::vector<ref::EdgePointD> ref_points = ref::edge_points(f.frame, params, ref::Flavour::reference);
  ASSERT_EQ(static_cast<long>(ref_points.size()), points->count + points->dropped) << at;
  for (int i = 0; i < points->count; ++i) {
    const EdgePoint& e = points->points[i];
    const ref::EdgePointD& r = ref_points[static_cast<std::size_t>(i)];
    ASSERT_TRUE(e.px == r.px && e.py == r.py && e.axis == r.axis && e.bright == r.bright && e.polarity == r.polarity &&
                e.x == r.x * 256.0 && e.y == r.y * 256.0)
        << at << " point " << i << ": core (" << e.x / 256.0 << ", " << e.y / 256.0 << ") pixel " << int(e.px) << ","
        << int(e.py) << " vs reference (" << r.x << ", " << r.y << ")";
  }
  tally->points += points->count;
}

// Every accumulator cell (of the rows voted) and both peaks, from the core's
// points, with the rule's Hough.
void compare_hough(const CorpusFile& f, HoughRule rule, const EdgePoints& points,
                   const std::vector<ref::EdgePointD>& same_points, HoughWorkspace* hough, HoughPeak* peaks,
                   Tally* tally) {
  const std::string& at = f.name;
  ref::Hough h;
  std::array<std::vector<bool>, kPolarities> voted;
  if (rule == HoughRule::full) {
    ASSERT_EQ(hough_transform(points, hough, peaks), Status::ok);
    h = ref::hough(same_points, ref::Flavour::reference);
    voted.fill(std::vector<bool>(kHoughAngles, true));
  } else {
    ASSERT_EQ(hough_transform_windowed(f.frame, points, hough, peaks), Status::ok);
    const ref::WindowedHough w = ref::hough_windowed(f.frame, same_points, ref::Flavour::reference);
    h = w.hough;
    voted = w.voted;
  }
  for (int p = 0; p < kPolarities; ++p) {
    for (int m = 0; m < kHoughAngles; ++m) {
      if (!voted[p][static_cast<std::size_t>(m)]) continue;
      for (int r = 0; r < kHoughRhoCells; ++r) {
        ++tally->cells;
        ASSERT_EQ(hough->acc[p].cells[m][r], h.cells[p][static_cast<std::size_t>(m * kHoughRhoCells + r)])
            << at << " polarity " << p << " m " << m << " rho " << r + kHoughRhoMin;
      }
    }
    ASSERT_TRUE(peaks[p].votes == h.peaks[p].votes && peaks[p].m == h.peaks[p].m && peaks[p].rho == h.peaks[p].rho)
        << at << " peak " << p << ": core " << peaks[p].votes << "@" << peaks[p].m << "," << peaks[p].rho
        << " reference " << h.peaks[p].votes << "@" << h.peaks[p].m << "," << h.peaks[p].rho;
  }
}

// What the core and the reference make of one frame's camera reading.
struct Cameras {
  CameraModel model{};
  CameraTransform transform{};
  ref::Transform ref_transform{};
};

// The core's observation in the reference's units, exactly.
ref::ObservationD to_reference(const LineObservation& o) {
  ref::ObservationD r{o.status, {o.clipped[0], o.clipped[1]}, {}, {}, o.lambda / 16.0,
                      angle_to_deg_q16(o.zeta) / 65536.0, o.field_toward_robot};
  for (int i = 0; i < 4; ++i) r.end_px[i] = o.end_px[i] / 256.0;
  for (int i = 0; i < 2; ++i) {
    r.end_mm[2 * i] = o.end[i].x / 16.0;
    r.end_mm[2 * i + 1] = o.end[i].y / 16.0;
  }
  return r;
}

// A segment's observation (into *o): the same status and clipping, lambda
// and zeta into the tally's worst.
void compare_observation(const CorpusFile& f, const LineSegment& seg, const Cameras& c, const LineParams& params, int p,
                         Tally* tally, LineObservation* out) {
  const std::string& at = f.name;
  LineObservation& o = *out;
  const Status so = observe_segment(seg, c.transform, c.model, params, &o);
  const ref::ObservationD ro =
      ref::observe(to_reference(seg), c.ref_transform, kErs1100Camera, f.kind, params, ref::Flavour::reference);
  ASSERT_EQ(so, ro.status) << at << " observation " << p;
  ASSERT_TRUE(o.clipped[0] == ro.clipped[0] && o.clipped[1] == ro.clipped[1]) << at;
  if (so != Status::ok) return;
  ++tally->observations;
  tally->clipped += o.clipped[0] || o.clipped[1];
  tally->side_mismatch += o.field_toward_robot != ro.field_toward_robot;
  const double dl = std::fabs(o.lambda / 16.0 - ro.lambda_mm);
  const double dz = std::fabs(wrap_deg(angle_to_deg_q16(o.zeta) / 65536.0 - ro.zeta_deg));
  if (dl > tally->worst_lambda) {
    tally->worst_lambda = dl;
    tally->worst_lambda_at = at;
  }
  if (dz > tally->worst_zeta) {
    tally->worst_zeta = dz;
    tally->worst_zeta_at = at;
  }
}

// Segments, kind and observation, each from the core's previous stage.
void compare_segments(const CorpusFile& f, const FieldMask& field, const LineParams& params, const EdgePoints& points,
                      const std::vector<ref::EdgePointD>& same_points, const HoughPeak* peaks, Tally* tally,
                      LineResult* lines) {
  const std::string& at = f.name;
  Cameras c;
  const HeadAngles head = host::head_angles(f.reading);
  const LegHeights legs = host::leg_heights(f.reading);
  ASSERT_EQ(make_camera_model(kErs1100Camera, f.kind, &c.model), Status::ok);
  ASSERT_EQ(camera_transform(kErs1100, head, legs, &c.transform), Status::ok) << at;
  ASSERT_EQ(ref::camera_transform(kErs1100, head, legs, &c.ref_transform), Status::ok) << at;
  for (int p = 0; p < kPolarities; ++p) {
    const Polarity polarity = static_cast<Polarity>(p);
    LineSegment seg{};
    ref::SegmentD ref_seg{};
    const Status s = segment_from_peak(points, polarity, peaks[p], params, &seg);
    ASSERT_EQ(s, ref::segment(same_points, polarity, peaks[p], params, ref::Flavour::reference, &ref_seg)) << at;
    if (s != Status::ok) continue;
    ASSERT_TRUE(seg.reliability == ref_seg.reliability && seg.first == ref_seg.first && seg.last == ref_seg.last &&
                seg.bright == ref_seg.bright && seg.x0 == ref_seg.x0 * 256 && seg.y1 == ref_seg.y1 * 256)
        << at << " segment " << p;
    ++tally->segments;
    LineObservation& o = lines->observations[lines->count];
    ASSERT_NO_FATAL_FAILURE(compare_observation(f, seg, c, params, p, tally, &o));
    ref::SegmentD ref_kind = to_reference(seg);
    if (params.kind_rule == KindRule::thesis) {
      ASSERT_EQ(classify_segment(field, params, &seg), Status::ok);
      ref::classify(f.frame, params, ref::Flavour::reference, &ref_kind);
    } else {
      ASSERT_EQ(classify_band(field, c.transform, c.model, o, &seg), Status::ok);
      ref::classify_band(f.frame, c.ref_transform, kErs1100Camera, f.kind, to_reference(o), &ref_kind);
    }
    ASSERT_TRUE(seg.kind == ref_kind.kind && seg.field_pixels[0] == ref_kind.field_pixels[0] &&
                seg.field_pixels[1] == ref_kind.field_pixels[1] && seg.band[0] == ref_kind.band[0] &&
                seg.band[1] == ref_kind.band[1] && seg.band[2] == ref_kind.band[2])
        << at << " kind " << p << ": core " << seg.field_pixels[0] << "/" << seg.field_pixels[1] << " band "
        << int(seg.band[0]) << "/" << int(seg.band[1]) << "/" << int(seg.band[2]) << ", reference "
        << ref_kind.field_pixels[0] << "/" << ref_kind.field_pixels[1] << " band " << ref_kind.band[0] << "/"
        << ref_kind.band[1] << "/" << ref_kind.band[2];
    tally->kinds[static_cast<int>(seg.kind)] += o.status == Status::ok;
    lines->segments[lines->count++] = seg;
  }
}

// The painted pair of a frame's segments, from the same segments and observations.
void compare_pair(const std::string& at, const LineResult& lines, Tally* tally) {
  PaintedLine painted{};
  ASSERT_EQ(pair_edges(lines, &painted), Status::ok);
  std::vector<ref::SegmentD> segments;
  std::vector<ref::ObservationD> observations;
  for (int k = 0; k < lines.count; ++k) {
    segments.push_back(to_reference(lines.segments[k]));
    observations.push_back(to_reference(lines.observations[k]));
  }
  const ref::PaintedLineD r = ref::pair_edges(segments, observations);
  ASSERT_EQ(painted.paired, r.paired) << at;
  if (!painted.paired) return;
  ++tally->pairs;
  EXPECT_LE(std::fabs(painted.lambda / 16.0 - r.lambda_mm), 0.1) << at;
  EXPECT_LE(std::fabs(wrap_deg(angle_to_deg_q16(painted.zeta) / 65536.0 - r.zeta_deg)), 0.001) << at;
}

// One frame through every stage of both, with `params`.
void compare_frame(const CorpusFile& f, const LineParams& params, HoughWorkspace* hough, Tally* tally) {
  FieldMask field;
  ASSERT_EQ(make_field_mask(f.frame, &field), Status::ok);
  auto points = std::make_unique<EdgePoints>();
  ASSERT_NO_FATAL_FAILURE(compare_points(f, field, params, points.get(), tally));
  HoughPeak peaks[kPolarities];
  const std::vector<ref::EdgePointD> same_points = ref::from_core(*points);
  ASSERT_NO_FATAL_FAILURE(compare_hough(f, params.hough, *points, same_points, hough, peaks, tally));
  LineResult lines{};
  ASSERT_NO_FATAL_FAILURE(compare_segments(f, field, params, *points, same_points, peaks, tally, &lines));
  ASSERT_NO_FATAL_FAILURE(compare_pair(f.name, lines, tally));
  ++tally->frames;
}

void run_corpus(const LineParams& params, const char* label) {
  std::vector<std::string> names;
  std::string error;
  ASSERT_TRUE(testing::corpus_names(testing::kCorpusDir, &names, &error)) << error;
  ASSERT_GT(names.size(), 2000u);
  auto hough = std::make_unique<HoughWorkspace>();
  auto file = std::make_unique<CorpusFile>();
  Tally tally;
  for (std::size_t i = 0; i < names.size(); i += static_cast<std::size_t>(testing::corpus_stride())) {
    ASSERT_TRUE(testing::load_corpus_file(testing::kCorpusDir, names[i], file.get(), &error)) << error;
    compare_frame(*file, params, hough.get(), &tally);
    if (::testing::Test::HasFatalFailure()) return;
  }
  std::printf("  %s: %ld frames, %ld edge points, %ld cells, %ld segments equal; %ld observations (%ld clipped):\n"
              "    worst |lambda| %.4f mm (%s), worst |zeta| %.5f deg (%s); field side differs in %ld\n"
              "    usable kinds equal: %ld wall, %ld line, %ld unknown; %ld painted pairs equal\n",
              label, tally.frames, tally.points, tally.cells, tally.segments, tally.observations, tally.clipped,
              tally.worst_lambda, tally.worst_lambda_at.c_str(), tally.worst_zeta, tally.worst_zeta_at.c_str(),
              tally.side_mismatch, tally.kinds[0], tally.kinds[1], tally.kinds[2], tally.pairs);
  EXPECT_LE(tally.worst_lambda, 0.5);
  EXPECT_LE(tally.worst_zeta, 0.05);
  EXPECT_EQ(tally.side_mismatch, 0);
}

TEST(LinesDifferential, CoreMatchesTheReferenceStageByStage) { run_corpus(kDefaultLineParams, "default rules"); }

TEST(LinesDifferential, CoreMatchesTheReferenceWithTheThesisRules) {
  run_corpus(kThesisLineParams, "thesis rules");
}

TEST(LinesDifferential, CoreMatchesTheReferenceWithTheFullHough) {
  LineParams params = kDefaultLineParams;
  params.hough = HoughRule::full;
  run_corpus(params, "default rules, full Hough");
}

// The fast Hough's promise (docs/lines.md, "The windowed Hough"): on the
// corpus, the frame's segments as the full Hough's (same polarity and kind,
// both unusable or both usable with lambda within 1 mm and zeta within 0.1
// deg) on at least 99 % of the frames (measured 99.45 % over all 2,703).
TEST(LinesDifferential, TheWindowedHoughFindsTheFullHoughsSegments) {
  std::vector<std::string> names;
  std::string error;
  ASSERT_TRUE(testing::corpus_names(testing::kCorpusDir, &names, &error)) << error;
  auto w = std::make_unique<LineWorkspace>();
  auto file = std::make_unique<CorpusFile>();
  LineParams full = kDefaultLineParams;
  full.hough = HoughRule::full;
  ASSERT_EQ(kDefaultLineParams.hough, HoughRule::windowed);
  long frames = 0, same_frames = 0, segments = 0;
  for (std::size_t i = 0; i < names.size(); i += static_cast<std::size_t>(testing::corpus_stride())) {
    ASSERT_TRUE(testing::load_corpus_file(testing::kCorpusDir, names[i], file.get(), &error)) << error;
    CameraModel model{};
    CameraTransform t{};
    ASSERT_EQ(make_camera_model(kErs1100Camera, file->kind, &model), Status::ok);
    ASSERT_EQ(camera_transform(kErs1100, host::head_angles(file->reading), host::leg_heights(file->reading), &t),
              Status::ok);
    LineResult a{}, b{};
    ASSERT_EQ(extract_lines(file->frame, t, model, kDefaultLineParams, w.get(), &a), Status::ok);
    ASSERT_EQ(extract_lines(file->frame, t, model, full, w.get(), &b), Status::ok);
    bool same = a.count == b.count;
    for (int k = 0; same && k < a.count; ++k) {
      const LineObservation &oa = a.observations[k], &ob = b.observations[k];
      same = a.segments[k].polarity == b.segments[k].polarity && a.segments[k].kind == b.segments[k].kind &&
             (oa.status == Status::ok) == (ob.status == Status::ok);
      if (same && oa.status == Status::ok) {
        same = std::abs(oa.lambda - ob.lambda) <= kMmOne &&
               std::fabs(static_cast<double>((oa.zeta - ob.zeta).signed_bam())) * 360.0 / 4294967296.0 <= 0.1;
      }
    }
    ++frames;
    same_frames += same;
    segments += b.count;
  }
  std::printf("  windowed Hough: %ld of %ld frames (%.2f %%) with the full Hough's segments (%ld segments)\n",
              same_frames, frames, 100.0 * static_cast<double>(same_frames) / static_cast<double>(frames), segments);
  ASSERT_GT(segments, frames / 2);
  EXPECT_GE(same_frames * 100, frames * 99);
}

// What fixed point costs: the core against the ideal reference (unrounded
// sub-pixel offsets, libm cos/sin), each from the frame. A peak moves to a
// neighbouring cell where a few votes round the other way (peaks are often
// near ties in an 88 x 60 image); it rarely moves to another line. Where the
// peaks agree or are neighbours, the observations differ by what the
// 1/16 px grid and the q14 table move a segment's two extreme points.
TEST(LinesDifferential, WhatFixedPointCostsAgainstTheIdealReference) {
  std::vector<std::string> names;
  std::string error;
  ASSERT_TRUE(testing::corpus_names(testing::kCorpusDir, &names, &error)) << error;
  auto w = std::make_unique<LineWorkspace>();
  auto file = std::make_unique<CorpusFile>();
  long peaks = 0, equal = 0, neighbour = 0, compared = 0;
  std::vector<double> lambda_diffs, zeta_diffs;
  for (std::size_t i = 0; i < names.size(); i += static_cast<std::size_t>(testing::corpus_stride())) {
    ASSERT_TRUE(testing::load_corpus_file(testing::kCorpusDir, names[i], file.get(), &error)) << error;
    const HeadAngles head = host::head_angles(file->reading);
    const LegHeights legs = host::leg_heights(file->reading);
    CameraModel model{};
    CameraTransform t{};
    ref::Transform rt{};
    ASSERT_EQ(make_camera_model(kErs1100Camera, file->kind, &model), Status::ok);
    ASSERT_EQ(camera_transform(kErs1100, head, legs, &t), Status::ok);
    ASSERT_EQ(ref::camera_transform(kErs1100, head, legs, &rt), Status::ok);
    LineResult r{};
    ASSERT_EQ(extract_lines(file->frame, t, model, kDefaultLineParams, w.get(), &r), Status::ok);
    const ref::LinesD ideal =
        ref::extract_lines(file->frame, rt, kErs1100Camera, file->kind, kDefaultLineParams, ref::Flavour::ideal);
    for (int p = 0; p < kPolarities; ++p) {
      const HoughPeak& a = r.peaks[p];
      const HoughPeak& b = ideal.hough.peaks[p];
      if (a.votes < 10 && b.votes < 10) continue;  // no line the thesis would keep
      ++peaks;
      const int dm = std::abs(a.m - b.m), dr = std::abs(a.rho - b.rho);
      const bool same = dm == 0 && dr == 0, near = (dm <= 1 || dm == kHoughAngles - 1) && dr <= 1;
      equal += same;
      neighbour += near && !same;
      if (!near) continue;
      // The two segments of this polarity, when both are usable.
      const LineObservation* o = nullptr;
      const ref::ObservationD* q = nullptr;
      for (int k = 0; k < r.count; ++k) {
        if (static_cast<int>(r.segments[k].polarity) == p) o = &r.observations[k];
      }
      for (std::size_t k = 0; k < ideal.segments.size(); ++k) {
        if (static_cast<int>(ideal.segments[k].polarity) == p) q = &ideal.observations[k];
      }
      if (o == nullptr || q == nullptr || o->status != Status::ok || q->status != Status::ok) continue;
      ++compared;
      lambda_diffs.push_back(std::fabs(o->lambda / 16.0 - q->lambda_mm));
      zeta_diffs.push_back(std::fabs(wrap_deg(angle_to_deg_q16(o->zeta) / 65536.0 - q->zeta_deg)));
    }
  }
  ASSERT_GT(compared, 0);
  std::sort(lambda_diffs.begin(), lambda_diffs.end());
  std::sort(zeta_diffs.begin(), zeta_diffs.end());
  const auto at = [](const std::vector<double>& v, double q) {
    return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1))];
  };
  std::printf("  ideal reference: of %ld peaks with 10 votes or more, %ld in the same cell, %ld in a neighbouring one,"
              " %ld elsewhere;\n    %ld observations of same or neighbouring peaks: |lambda| median %.3f, 95%% %.3f,"
              " worst %.3f mm; |zeta| median %.4f, 95%% %.4f, worst %.4f deg\n",
              peaks, equal, neighbour, peaks - equal - neighbour, compared, at(lambda_diffs, 0.5),
              at(lambda_diffs, 0.95), lambda_diffs.back(), at(zeta_diffs, 0.5), at(zeta_diffs, 0.95),
              zeta_diffs.back());
  EXPECT_LE((peaks - equal - neighbour) * 20, peaks);  // another line: at most one peak in twenty
  EXPECT_LE(at(lambda_diffs, 0.95), 5.0);
  EXPECT_LE(at(zeta_diffs, 0.95), 0.5);
}

}  // namespace
}  // namespace turf
