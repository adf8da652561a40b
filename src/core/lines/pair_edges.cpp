// A painted line's two edges as one line through its centre (docs/lines.md,
// "One reading a painted line"; kFieldLines' rho is the centre).
#include <cstdint>

#include "turf/lines.hpp"

namespace turf {

Status pair_edges(const LineResult& lines, PaintedLine* out) noexcept {
  if (out == nullptr || lines.count < 0 || lines.count > kMaxLineSegments) return Status::invalid_argument;
  *out = PaintedLine{false, 0, Angle{0}};
  if (lines.count != 2) return Status::ok;
  for (int i = 0; i < 2; ++i) {
    if (lines.observations[i].status != Status::ok || lines.segments[i].kind != LineKind::line) return Status::ok;
  }
  if (lines.observations[0].field_toward_robot == lines.observations[1].field_toward_robot) return Status::ok;
  const int n = lines.observations[0].field_toward_robot ? 0 : 1;
  const LineObservation& near = lines.observations[n];
  const LineObservation& far = lines.observations[1 - n];
  const std::int32_t dzeta = (far.zeta - near.zeta).signed_bam();
  const std::int32_t gap = far.lambda - near.lambda;  // both below 2^31 / 2 (8 km)
  if (dzeta > static_cast<std::int32_t>(kPairZeta.bam) || dzeta < -static_cast<std::int32_t>(kPairZeta.bam) ||
      gap < 0 || gap > kPairGap) {
    return Status::ok;
  }
  *out = PaintedLine{true, near.lambda + gap / 2, near.zeta + Angle{static_cast<std::uint32_t>(dzeta / 2)}};
  return Status::ok;
}

}  // namespace turf
