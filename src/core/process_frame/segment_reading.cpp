// The SRL reading one segment of a frame gives (process_frame.hpp).
#include <cstdint>

#include "turf/field.hpp"
#include "turf/process_frame.hpp"

namespace turf {

Status segment_reading(const LineResult& lines, std::int32_t i, LineReading* out) noexcept {
  if (out == nullptr || lines.count < 0 || lines.count > kMaxLineSegments || i < 0 || i >= lines.count) {
    return Status::invalid_argument;
  }
  const LineObservation& o = lines.observations[i];
  if (o.status != Status::ok) return Status::no_segment;
  if (lines.painted.paired) {
    if (i > 0) return Status::no_segment;  // a pair is both segments: the first speaks for it
    *out = LineReading{LineKind::line, lines.painted.lambda, lines.painted.zeta};
    return Status::ok;
  }
  const LineKind kind = lines.segments[i].kind;
  if (kind != LineKind::line) {
    *out = LineReading{kind, o.lambda, o.zeta};
    return Status::ok;
  }
  // The centre line lies half a width beyond a near edge, before a far one,
  // along the foot's direction: at lambda +- 12.5 mm, through the robot's
  // side to the other (zeta + 180 deg) when the robot stands on the band.
  constexpr mm_q4 kHalfWidth = kPaintedLineWidth >> (kMm16Shift - kMmShift + 1);
  const mm_q4 centre = o.field_toward_robot ? o.lambda + kHalfWidth : o.lambda - kHalfWidth;
  *out = centre >= 0 ? LineReading{kind, centre, o.zeta} : LineReading{kind, -centre, o.zeta + Angle{1u << 31}};
  return Status::ok;
}

}  // namespace turf
