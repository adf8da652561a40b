// Thesis sec. 2.3.4: a peak's line to a segment; reliability (sec. 2.3.5).
#include <cstdint>

#include "turf/lines.hpp"

namespace turf {

Status segment_from_peak(const EdgePoints& points, Polarity polarity, const HoughPeak& peak,
                         const LineParams& params, LineSegment* out) noexcept {
  if (out == nullptr || check_line_params(params) != Status::ok || points.count < 0 || points.count > kMaxEdgePoints ||
      (polarity != Polarity::left && polarity != Polarity::right)) {
    return Status::invalid_argument;
  }
  if (peak.votes <= 0) return Status::no_segment;
  if (peak.m < 0 || peak.m >= kHoughAngles || peak.rho < kHoughRhoMin || peak.rho > kHoughRhoMax) {
    return Status::invalid_argument;
  }
  // In 1/16 px times q14 (2^-18 px): the point's signed distance from the
  // line, x c + y s - rho, and its position along t = (-s, c). Coordinates
  // of points in the image are below 2^15 in 1/16 px: every product fits.
  const std::int32_t c = kHoughTrig.cos[peak.m], s = kHoughTrig.sin[peak.m];
  const std::int32_t rho = peak.rho * (1 << (kEdgeSubpxShift + kQ14Shift));
  const std::int32_t near = params.near_distance_q4 * (1 << kQ14Shift);
  std::int32_t count = 0, first = -1, last = -1, t_min = 0, t_max = 0, bright = 0;
  for (std::int32_t i = 0; i < points.count; ++i) {
    const EdgePoint& e = points.points[i];
    if (e.polarity != polarity) continue;
    const std::int32_t x = e.x >> (kSubpxShift - kEdgeSubpxShift), y = e.y >> (kSubpxShift - kEdgeSubpxShift);
    const std::int32_t distance = x * c + y * s - rho;
    if (distance > near || distance < -near) continue;
    const std::int32_t t = y * c - x * s;
    if (count == 0 || t < t_min) {
      t_min = t;
      first = i;
    }
    if (count == 0 || t > t_max) {
      t_max = t;
      last = i;
    }
    // Which side of the line the brighter neighbour is on: the sign of the
    // point's step to it along (c, s).
    const std::int32_t toward = e.bright * (e.axis == EdgeAxis::horizontal ? c : s);
    bright += toward > 0 ? 1 : toward < 0 ? -1 : 0;
    ++count;
  }
  if (count < params.min_reliability) return Status::no_segment;
  LineSegment seg;  // every member set below (a {} would call memset)
  seg.polarity = polarity;
  seg.m = peak.m;
  seg.rho = peak.rho;
  seg.votes = peak.votes;
  seg.reliability = count;
  seg.first = first;
  seg.last = last;
  seg.x0 = points.points[first].x;
  seg.y0 = points.points[first].y;
  seg.x1 = points.points[last].x;
  seg.y1 = points.points[last].y;
  seg.bright = static_cast<std::int8_t>(bright >= 0 ? 1 : -1);
  seg.kind = LineKind::unknown;
  seg.field_pixels[0] = seg.field_pixels[1] = 0;
  seg.band[0] = seg.band[1] = seg.band[2] = 0;
  *out = seg;
  return Status::ok;
}

}  // namespace turf
