// The whole wall/line step of a frame (thesis sec. 2.3, 4.3.1): every stage of
// lines.hpp in order.
#include <cstdint>

#include "turf/lines.hpp"

namespace turf {

Status extract_lines(const Frame& frame, const CameraTransform& transform, const CameraModel& camera,
                     const LineParams& params, LineWorkspace* workspace, LineResult* out) noexcept {
  if (workspace == nullptr || out == nullptr || check_line_params(params) != Status::ok) {
    return Status::invalid_argument;
  }
  LineWorkspace& w = *workspace;
  Status s = make_field_mask(frame, &w.field);
  if (s != Status::ok) return s;
  s = extract_edge_points(frame, w.field, params, &w.edge_scratch, &w.points);
  if (s != Status::ok) return s;
  out->edge_points = w.points.count;
  out->edge_points_dropped = w.points.dropped;
  if (w.points.dropped > 0) {  // too many to be a field scene's edges (lines.hpp): not measured
    for (HoughPeak& p : out->peaks) p = HoughPeak{0, 0, 0};
    out->count = 0;
    return pair_edges(*out, &out->painted);
  }
  HoughPeak peaks[kPolarities];
  s = params.hough == HoughRule::windowed ? hough_transform_windowed(frame, w.points, &w.hough, peaks)
                                          : hough_transform(w.points, &w.hough, peaks);
  if (s != Status::ok) return s;
  std::int32_t count = 0;
  for (int p = 0; p < kPolarities; ++p) {
    out->peaks[p] = peaks[p];
    LineSegment& seg = out->segments[count];
    s = segment_from_peak(w.points, static_cast<Polarity>(p), peaks[p], params, &seg);
    if (s == Status::no_segment) continue;
    if (s != Status::ok) return s;
    LineObservation& o = out->observations[count];
    s = observe_segment(seg, transform, camera, params, &o);
    if (s == Status::invalid_argument) return s;  // anything else is the observation's own status
    s = params.kind_rule == KindRule::thesis ? classify_segment(w.field, params, &seg)
                                             : classify_band(w.field, transform, camera, o, &seg);
    if (s != Status::ok) return s;
    ++count;
  }
  out->count = count;
  return pair_edges(*out, &out->painted);
}

}  // namespace turf
