// The valid LineParams (lines.hpp): every stage of the wall/line step checks
// the whole set, so that one bad field fails the same way everywhere.
#include "turf/lines.hpp"

namespace turf {

Status check_line_params(const LineParams& p) noexcept {
  const bool rules = (p.polarity == PolarityRule::thesis || p.polarity == PolarityRule::gradient) &&
                     (p.edge_pixel == EdgePixelRule::boundary || p.edge_pixel == EdgePixelRule::mixed) &&
                     (p.kind_rule == KindRule::thesis || p.kind_rule == KindRule::band) &&
                     (p.hough == HoughRule::full || p.hough == HoughRule::windowed);
  const bool ok = rules && p.edge_contrast >= 1 && p.near_distance_q4 >= 1 && p.near_distance_q4 <= 1024 &&
                  p.min_reliability >= 2 && p.wall_field_pixels >= 0 && p.line_field_pixels >= 0 &&
                  p.max_range > 0 && p.max_range <= 8000 * kMmOne && p.min_length >= 0 &&
                  p.min_length <= 1000 * kMmOne;
  return ok ? Status::ok : Status::invalid_argument;
}

}  // namespace turf
