// Thesis sec. 2.3.5: wall, line or unknown by the dark-green pixels on each
// side of the edge.
#include <cstdint>

#include "core/numerics/bits.hpp"
#include "core/numerics/floor_div.hpp"
#include "turf/lines.hpp"

namespace turf {

namespace {

constexpr std::int32_t clamp_column(std::int32_t k) noexcept {
  return k < 0 ? 0 : k > kImageWidth ? kImageWidth : k;
}

// Dark-green pixels of row y left of column k, 0 <= k <= 88.
std::int32_t field_before(const FieldMask& field, int y, std::int32_t k) noexcept {
  const int w = k >> 5;
  return field.before[y][w] + (w < kFieldMaskWords ? bits::popcount32(field.bits[y][w] & bits::low_bits(k & 31)) : 0);
}

}  // namespace

Status classify_segment(const FieldMask& field, const LineParams& params, LineSegment* segment) noexcept {
  if (segment == nullptr || check_line_params(params) != Status::ok || segment->m < 0 ||
      segment->m >= kHoughAngles || segment->rho < kHoughRhoMin || segment->rho > kHoughRhoMax) {
    return Status::invalid_argument;
  }
  // A pixel centre (X, Y) is on the + side of the line when X c + Y s >
  // rho * 2^14 (c, s in q14), on the - side when it is less. Per row that is
  // X above or below the crossing w / c, w = rho 2^14 - Y s (|w| < 2^22).
  const std::int32_t c = kHoughTrig.cos[segment->m], s = kHoughTrig.sin[segment->m];
  std::int32_t minus = 0, plus = 0;
  for (int y = 0; y < kImageHeight; ++y) {
    const std::int32_t row = field.before[y][kFieldMaskWords];
    const std::int32_t w = segment->rho * (1 << kQ14Shift) - y * s;
    if (c == 0) {  // horizontal: the sign of Y s - rho 2^14 = -w decides the whole row
      if (w < 0) plus += row;
      if (w > 0) minus += row;
      continue;
    }
    const std::int32_t lo = floor_div(w, c);            // floor(w / c)
    const std::int32_t hi = lo + (lo * c == w ? 0 : 1);  // ceil(w / c)
    const std::int32_t below = field_before(field, y, clamp_column(hi));              // X < w / c
    const std::int32_t above = row - field_before(field, y, clamp_column(lo + 1));  // X > w / c
    if (c > 0) {
      minus += below;
      plus += above;
    } else {
      minus += above;
      plus += below;
    }
  }
  segment->field_pixels[0] = minus;
  segment->field_pixels[1] = plus;
  const std::int32_t fewer = minus < plus ? minus : plus;
  segment->kind = fewer < params.wall_field_pixels  ? LineKind::wall
                  : fewer >= params.line_field_pixels ? LineKind::line
                                                      : LineKind::unknown;
  return Status::ok;
}

}  // namespace turf
