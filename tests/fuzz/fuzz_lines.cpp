// Fuzz target: the wall/line step (lines.hpp) on an arbitrary frame and
// camera state: extract_lines, against its double reference run end to end
// (src/reference/lines, Flavour::reference).
// Properties: parameters check_line_params refuses give invalid_argument and
// an untouched result; otherwise the status is ok and the result within its
// documented ranges (counts, polarity order, kinds, observation statuses,
// endpoints inside the image, lambda >= 0 and within max_range, a usable
// segment at least min_length long, the kind the rule's counts give, a
// painted pair only of two such line edges; nothing measured from a frame
// with more than kMaxEdgePoints edge points); the edge points, the two peaks,
// every segment's decisions and every observation's status equal the
// reference's (degenerate_segment and too_short: except where the segment's
// length on the field is within its endpoints' error of the limit; the band
// rule's counts: except where a sample's width is within the core's
// ground-point error of 50 mm, and then the kinds follow each side's counts);
// lambda within 0.5 mm and zeta within 0.05 deg of it (the differential
// test's bounds), plus what a short segment's endpoint error adds, zeta taken
// modulo 180 deg for a line through the robot's origin (below); the painted
// pair the same where every decision is, within its edges' bounds.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>

#include "../lines_observation_bounds.hpp"
#include "fuzz_input.hpp"
#include "reference/lines.hpp"
#include "turf/lines.hpp"

namespace {

using namespace turf;
using fuzz::is_one_of;

Frame g_frame;
LineWorkspace g_workspace;
LineResult g_result, g_sentinel;

// The default rules, the other polarity or edge-pixel rule, or (rules >= 224)
// any parameters at all.
LineParams params_from(fuzz::Input* in) {
  LineParams params = kDefaultLineParams;
  const std::uint8_t rules = in->u8();
  if (rules >= 128) params.polarity = PolarityRule::thesis;
  if (rules % 2 == 1) params.edge_pixel = EdgePixelRule::boundary;
  if ((rules >> 1) % 2 == 1) params.kind_rule = KindRule::thesis;
  if ((rules >> 2) % 2 == 1) params.min_length = 0;
  if ((rules >> 3) % 2 == 1) params.hough = HoughRule::full;
  if (rules >= 224) {
    params = LineParams{in->i32(), static_cast<PolarityRule>(in->u8() % 3), static_cast<EdgePixelRule>(in->u8() % 4),
                        in->i32(),  in->i32(), in->i32(), in->i32(), in->i32(), static_cast<KindRule>(in->u8() % 3),
                        in->i32(),  static_cast<HoughRule>(in->u8() % 3)};
  }
  return params;
}

// The kind the rule gives from its counts (docs/lines.md, "Kind"); the other
// rule's counts 0.
bool kind_follows_counts(const LineSegment& g, const LineObservation& o, const LineParams& params) {
  if (params.kind_rule == KindRule::thesis) {
    const std::int32_t fewer = std::min(g.field_pixels[0], g.field_pixels[1]);
    const LineKind kind = fewer < params.wall_field_pixels   ? LineKind::wall
                          : fewer >= params.line_field_pixels ? LineKind::line
                                                              : LineKind::unknown;
    return g.kind == kind && g.band[0] == 0 && g.band[1] == 0 && g.band[2] == 0;
  }
  const int samples = g.band[0] + g.band[1] + g.band[2];
  if (g.field_pixels[0] != 0 || g.field_pixels[1] != 0 || samples > kBandSamples) return false;
  if (o.status != Status::ok) return g.kind == LineKind::unknown && samples == 0;
  const LineKind kind = g.band[0] >= kBandLine ? LineKind::line
                        : g.band[1] >= kBandWall && g.band[0] == 0 && o.field_toward_robot ? LineKind::wall
                                                                                          : LineKind::unknown;
  return g.kind == kind;
}

// The result within its documented ranges.
void check_ranges(const LineResult& r, const LineParams& params) {
  FUZZ_CHECK(r.edge_points >= 0 && r.edge_points <= kMaxEdgePoints && r.edge_points_dropped >= 0);
  FUZZ_CHECK(r.count >= 0 && r.count <= kMaxLineSegments);
  // Too many edge points: not measured (lines.hpp).
  if (r.edge_points_dropped > 0) FUZZ_CHECK(r.count == 0 && r.peaks[0].votes == 0 && r.peaks[1].votes == 0 && !r.painted.paired);
  for (int k = 0; k < r.count; ++k) {
    const LineSegment& g = r.segments[k];
    const LineObservation& o = r.observations[k];
    FUZZ_CHECK(k == 0 || static_cast<int>(r.segments[k - 1].polarity) < static_cast<int>(g.polarity));
    FUZZ_CHECK(g.kind == LineKind::wall || g.kind == LineKind::line || g.kind == LineKind::unknown);
    FUZZ_CHECK(g.reliability >= params.min_reliability && g.m >= 0 && g.m < kHoughAngles);
    for (const subpx_q8 v : {g.x0, g.x1}) FUZZ_CHECK(v >= -128 && v <= (kImageWidth - 1) * 256 + 128);
    for (const subpx_q8 v : {g.y0, g.y1}) FUZZ_CHECK(v >= -128 && v <= (kImageHeight - 1) * 256 + 128);
    FUZZ_CHECK(is_one_of(o.status, {Status::ok, Status::behind_camera, Status::out_of_range,
                                    Status::degenerate_segment, Status::too_short, Status::camera_below_ground}));
    if (o.status == Status::ok) {
      FUZZ_CHECK(o.lambda >= 0 && o.lambda <= params.max_range);
      // mm_q4 endpoints: each within 1/32 mm of the 1/256 mm ones the length was taken from.
      FUZZ_CHECK(std::hypot(o.end[1].x - o.end[0].x, o.end[1].y - o.end[0].y) >= params.min_length - 1.0);
    }
    FUZZ_CHECK(kind_follows_counts(g, o, params));
  }
  const PaintedLine& p = r.painted;
  if (!p.paired) return;
  FUZZ_CHECK(r.count == 2);
  const LineObservation& a = r.observations[0];
  const LineObservation& b = r.observations[1];
  FUZZ_CHECK(a.status == Status::ok && b.status == Status::ok && r.segments[0].kind == LineKind::line &&
             r.segments[1].kind == LineKind::line && a.field_toward_robot != b.field_toward_robot);
  const LineObservation& near = a.field_toward_robot ? a : b;
  const LineObservation& far = a.field_toward_robot ? b : a;
  FUZZ_CHECK(far.lambda >= near.lambda && far.lambda - near.lambda <= kPairGap);
  FUZZ_CHECK(p.lambda >= near.lambda && p.lambda <= far.lambda);
  const std::int32_t dz = (far.zeta - near.zeta).signed_bam();
  FUZZ_CHECK(dz <= static_cast<std::int32_t>(kPairZeta.bam) && dz >= -static_cast<std::int32_t>(kPairZeta.bam));
}

// One observation against the reference's (its segment's decisions equal),
// to tests/lines_observation_bounds.hpp's bounds; false where the statuses
// may differ and do. *bound, *zeta_bound: how far lambda (mm) and zeta (deg)
// may be from the reference's.
bool check_observation(const LineObservation& o, const ref::ObservationD& qo, const LineParams& params,
                       double* bound, double* zeta_bound) {
  const testing::ObservationComparison c = testing::compare_observation(o, qo, params);
  FUZZ_CHECK(c.within());
  *bound = c.lambda_bound_mm;
  *zeta_bound = c.zeta_bound_deg;
  return !c.length_decision_differs;
}

// The reference, end to end: every decision equal, the observations within bounds.
void check_against_reference(const LineResult& r, const ref::LinesD& d, const LineParams& params) {
  FUZZ_CHECK(static_cast<long>(d.points.size()) == r.edge_points + r.edge_points_dropped);
  for (int p = 0; p < kPolarities; ++p) {
    FUZZ_CHECK(d.hough.peaks[p].votes == r.peaks[p].votes && d.hough.peaks[p].m == r.peaks[p].m &&
               d.hough.peaks[p].rho == r.peaks[p].rho);
  }
  FUZZ_CHECK(static_cast<long>(d.segments.size()) == r.count);
  bool same = true;  // every decision the pair depends on
  double bound = 0, zeta_bound = 0;
  for (int k = 0; k < r.count; ++k) {
    const LineSegment& g = r.segments[k];
    const ref::SegmentD& q = d.segments[static_cast<std::size_t>(k)];
    FUZZ_CHECK(g.polarity == q.polarity && g.reliability == q.reliability && g.first == q.first && g.last == q.last &&
               g.field_pixels[0] == q.field_pixels[0] && g.field_pixels[1] == q.field_pixels[1]);
    double b = 0, zb = 0;
    const bool status_same =
        check_observation(r.observations[k], d.observations[static_cast<std::size_t>(k)], params, &b, &zb);
    bound = std::fmax(bound, b);
    zeta_bound = std::fmax(zeta_bound, zb);
    const bool counts_same = g.band[0] == q.band[0] && g.band[1] == q.band[1] && g.band[2] == q.band[2];
    // A sample may count otherwise only where its width is within the core's error of the threshold.
    if (status_same) FUZZ_CHECK(counts_same || q.band_margin_mm <= 0);
    if (status_same && counts_same) FUZZ_CHECK(g.kind == q.kind);
    same = same && status_same && counts_same;
  }
  if (!same) return;
  if (r.painted.paired != d.painted.paired) {
    // The pair's limits (gap 0 .. 100 mm, zeta within 10 deg) on the core's
    // lambdas and zetas: either may pair where the reference's gap or zeta
    // difference is within the edges' bounds of a limit (a fuzz finding: two
    // edges on one line, gap -0.02 mm in the reference and 0 in the core).
    FUZZ_CHECK(r.count == 2);
    const ref::ObservationD &a = d.observations[0], &b = d.observations[1];
    const ref::ObservationD& near = a.field_toward_robot ? a : b;
    const ref::ObservationD& far = a.field_toward_robot ? b : a;
    const double gap = far.lambda_mm - near.lambda_mm;
    const double dz = std::remainder(far.zeta_deg - near.zeta_deg, 360.0);
    const bool at_gap = std::fabs(gap) <= 2 * bound || std::fabs(gap - kPairGap / 16.0) <= 2 * bound;
    FUZZ_CHECK(at_gap || std::fabs(std::fabs(dz) - 10.0) <= 2 * zeta_bound);
    return;
  }
  if (!r.painted.paired) return;
  FUZZ_CHECK(std::fabs(r.painted.lambda / 16.0 - d.painted.lambda_mm) <= bound);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  fuzz::Input in(data, size);
  const fuzz::CameraState camera = fuzz::camera_state(&in);
  const LineParams params = params_from(&in);
  in.bytes(&g_frame, sizeof g_frame);

  fuzz::Cameras cams{};
  if (!fuzz::cameras_of(camera, &cams)) return 0;
  std::memset(&g_result, 0x3C, sizeof g_result);
  std::memset(&g_sentinel, 0x3C, sizeof g_sentinel);
  const Status s = extract_lines(g_frame, cams.transform, cams.model, params, &g_workspace, &g_result);
  if (check_line_params(params) != Status::ok) {
    FUZZ_CHECK(s == Status::invalid_argument);
    FUZZ_CHECK(std::memcmp(&g_result, &g_sentinel, sizeof g_result) == 0);
    return 0;
  }
  FUZZ_CHECK(s == Status::ok);
  check_ranges(g_result, params);
  check_against_reference(
      g_result, ref::extract_lines(g_frame, cams.exact, kErs1100Camera, camera.kind, params, ref::Flavour::reference),
      params);
  return 0;
}
