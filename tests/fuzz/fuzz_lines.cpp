// Fuzz target: the wall/line step (lines.hpp) on an arbitrary frame and
// camera state: extract_lines, against its double reference run end to end
// (src/reference/lines, Flavour::reference).
// Properties: parameters check_line_params refuses give invalid_argument and
// an untouched result; otherwise the status is ok and the result within its
// documented ranges (counts, polarity order, kinds, observation statuses,
// endpoints inside the image, lambda >= 0 and within max_range); the edge
// points, the two peaks, every segment's decisions and every observation's
// status equal the reference's (degenerate_segment: except where the segment
// is shorter on the field than its endpoints' error); lambda within 0.5 mm
// and zeta within 0.05 deg of it (the differential test's bounds), plus what
// a short segment's endpoint error adds, zeta taken modulo 180 deg for a line
// through the robot's origin (below).
#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>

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
  if (rules >= 224) {
    params = LineParams{in->i32(), static_cast<PolarityRule>(in->u8() % 3), static_cast<EdgePixelRule>(in->u8() % 4),
                        in->i32(), in->i32(), in->i32(), in->i32(), in->i32()};
  }
  return params;
}

// The result within its documented ranges.
void check_ranges(const LineResult& r, const LineParams& params) {
  FUZZ_CHECK(r.edge_points >= 0 && r.edge_points <= kMaxEdgePoints && r.edge_points_dropped >= 0);
  FUZZ_CHECK(r.count >= 0 && r.count <= kMaxLineSegments);
  for (int k = 0; k < r.count; ++k) {
    const LineSegment& g = r.segments[k];
    const LineObservation& o = r.observations[k];
    FUZZ_CHECK(k == 0 || static_cast<int>(r.segments[k - 1].polarity) < static_cast<int>(g.polarity));
    FUZZ_CHECK(g.kind == LineKind::wall || g.kind == LineKind::line || g.kind == LineKind::unknown);
    FUZZ_CHECK(g.reliability >= params.min_reliability && g.m >= 0 && g.m < kHoughAngles);
    for (const subpx_q8 v : {g.x0, g.x1}) FUZZ_CHECK(v >= -128 && v <= (kImageWidth - 1) * 256 + 128);
    for (const subpx_q8 v : {g.y0, g.y1}) FUZZ_CHECK(v >= -128 && v <= (kImageHeight - 1) * 256 + 128);
    FUZZ_CHECK(is_one_of(o.status, {Status::ok, Status::behind_camera, Status::out_of_range,
                                    Status::degenerate_segment, Status::camera_below_ground}));
    if (o.status == Status::ok) FUZZ_CHECK(o.lambda >= 0 && o.lambda <= params.max_range);
  }
}

// One observation against the reference's (its segment's decisions equal).
void check_observation(const LineObservation& o, const ref::ObservationD& qo) {
  // The segment's length on the field, mm (the reference's).
  const double length = std::hypot(qo.end_mm[2] - qo.end_mm[0], qo.end_mm[3] - qo.end_mm[1]);
  // degenerate_segment is decided on the core's 1/256 mm grid, the
  // reference's on exact equality: where the endpoints meet the field
  // closer than their error (0.1 mm each), either may say it, and the side
  // that says ok must see at most 0.2 mm (a fuzz finding: a segment 1/16 px
  // and 0.004 mm long, seen from a lens 0.6 mm above the field).
  if (o.status != qo.status && is_one_of(o.status, {Status::ok, Status::degenerate_segment}) &&
      is_one_of(qo.status, {Status::ok, Status::degenerate_segment})) {
    const double core_length = std::hypot(o.end[1].x - o.end[0].x, o.end[1].y - o.end[0].y) / 16.0;
    FUZZ_CHECK((o.status == Status::ok ? core_length : length) <= 0.2);
    return;
  }
  FUZZ_CHECK(o.status == qo.status);
  if (o.status != Status::ok) return;
  double dz = angle_to_deg_q16(o.zeta) / 65536.0 - qo.zeta_deg;
  while (dz > 180) dz -= 360;
  while (dz <= -180) dz += 360;
  // The bounds of the corpus's segments, and beyond them what the endpoints'
  // error (their 1/16 mm grid, ground_point's 0.1 mm) makes of a short one:
  // zeta turns by about 0.2 mm / L (a fuzz finding: a one-pixel segment
  // 3.7 mm long, zeta 0.09 deg off), and the line turns about a point of the
  // segment, so lambda moves by up to that times the segment's farther end's
  // distance from the robot (another: a 0.48 mm segment 346 mm away, lambda
  // 1.0 mm off).
  const double turn = length > 0 ? 0.2 / length : 3.2;  // radians
  const double reach = std::fmax(std::hypot(qo.end_mm[0], qo.end_mm[1]), std::hypot(qo.end_mm[2], qo.end_mm[3]));
  const double lambda = o.lambda / 16.0, lambda_bound = 0.5 + turn * reach;
  FUZZ_CHECK(std::fabs(lambda - qo.lambda_mm) <= lambda_bound);
  // A line through the robot's origin to within that bound has two normals:
  // (lambda, zeta) and (-lambda, zeta + 180 deg) are the same line, and the
  // core and the reference may take either (a fuzz finding: lambda 0 and
  // 1.4 mm, zeta 179.3 deg apart).
  if (std::fabs(dz) > 90.0 && lambda <= lambda_bound && qo.lambda_mm <= lambda_bound) {
    FUZZ_CHECK(lambda + qo.lambda_mm <= lambda_bound);
    dz -= std::copysign(180.0, dz);
  }
  FUZZ_CHECK(std::fabs(dz) <= 0.05 + turn * 180.0 / 3.14159265358979);
}

// The reference, end to end: every decision equal, the observations within bounds.
void check_against_reference(const LineResult& r, const ref::LinesD& d) {
  FUZZ_CHECK(static_cast<long>(d.points.size()) == r.edge_points + r.edge_points_dropped);
  for (int p = 0; p < kPolarities; ++p) {
    FUZZ_CHECK(d.hough.peaks[p].votes == r.peaks[p].votes && d.hough.peaks[p].m == r.peaks[p].m &&
               d.hough.peaks[p].rho == r.peaks[p].rho);
  }
  FUZZ_CHECK(static_cast<long>(d.segments.size()) == r.count);
  for (int k = 0; k < r.count; ++k) {
    const LineSegment& g = r.segments[k];
    const ref::SegmentD& q = d.segments[static_cast<std::size_t>(k)];
    FUZZ_CHECK(g.polarity == q.polarity && g.reliability == q.reliability && g.first == q.first && g.last == q.last &&
               g.kind == q.kind && g.field_pixels[0] == q.field_pixels[0] && g.field_pixels[1] == q.field_pixels[1]);
    check_observation(r.observations[k], d.observations[static_cast<std::size_t>(k)]);
  }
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
      g_result, ref::extract_lines(g_frame, cams.exact, kErs1100Camera, camera.kind, params, ref::Flavour::reference));
  return 0;
}
