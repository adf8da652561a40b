// Internal: what make_head_view and choose_head share, and choose_head's
// arithmetic the tests check on its own (docs/head.md).
#ifndef TURF_CORE_HEAD_KERNEL_HPP
#define TURF_CORE_HEAD_KERNEL_HPP

#include <cstdint>

#include "turf/head.hpp"

namespace turf {
namespace head_kernel {

// A view choose_head can score: its edges 0 .. 180 deg apart, counter-
// clockwise from the right one, and its distances non-negative and in order.
constexpr bool view_is_valid(const HeadView& v) noexcept {
  const std::uint32_t width = v.bearing_left.bam - v.bearing_right.bam;
  return width > 0 && width < kAngleHalfTurn.bam && v.line_near >= 0 && v.line_far >= v.line_near &&
         v.landmark_near >= 0 && v.landmark_far >= v.landmark_near;
}

// Positions in whole mm (floor), within +-kMaxHeadMm: far enough for any
// field (a sample 32 m away is as lost as one at 100 m), near enough that
// choose_head's products fit 32 bits.
constexpr std::int32_t kMaxHeadMm = 32767;
constexpr std::int32_t clamp_mm(mm_q4 v) noexcept {
  const std::int32_t mm = v >> kMmShift;
  return mm < -kMaxHeadMm ? -kMaxHeadMm : mm > kMaxHeadMm ? kMaxHeadMm : mm;
}

// log2(v) in q8 for v >= 1 (0 gives 0): the top bit's position, then the
// mantissa's log2(1 + f) from 16 linear pieces (error below 0.005 bit).
inline std::int32_t log2_q8(std::uint64_t v) noexcept {
  // round(256 log2(1 + k / 16)), k = 0 .. 16.
  static constexpr std::uint16_t kPiece[17] = {0,   22,  44,  63,  82,  100, 118, 134, 150,
                                              165, 179, 193, 207, 220, 232, 244, 256};
  if (v == 0) return 0;
  // The top bit to bit 31 of the top word, in 32-bit registers (a 64-bit
  // shift is several instructions on the target): the word that holds it,
  // then constant shifts, then the bits shifted in from the low word.
  auto hi = static_cast<std::uint32_t>(v >> 32), lo = static_cast<std::uint32_t>(v);
  std::int32_t top = 63;
  if (hi == 0) hi = lo, lo = 0, top = 31;
  std::int32_t shifted = 0;  // written out: a loop would shift by variables
  if (hi < 1u << 16) hi <<= 16, shifted += 16;
  if (hi < 1u << 24) hi <<= 8, shifted += 8;
  if (hi < 1u << 28) hi <<= 4, shifted += 4;
  if (hi < 1u << 30) hi <<= 2, shifted += 2;
  if (hi < 1u << 31) hi <<= 1, shifted += 1;
  if (shifted > 0) hi |= lo >> (32 - shifted);
  top -= shifted;
  // 12 bits of mantissa below the top bit: 4 pick the piece, 8 interpolate.
  const std::uint32_t m = (hi >> 19) & 0xFFFu;
  const std::uint32_t k = m >> 8, f = m & 0xFFu;
  return top * 256 + static_cast<std::int32_t>(kPiece[k] + (((kPiece[k + 1] - kPiece[k]) * f + 128) >> 8));
}

// 1/2 log2(1 + a / s) in q8 bits for a >= 0, s > 0 (both below 2^62).
inline std::int32_t half_log2_ratio(std::uint64_t a, std::uint64_t s) noexcept {
  return (log2_q8(a + s) - log2_q8(s) + 1) >> 1;
}

// The octants (bit k: directions 45k .. 45(k + 1) deg counter-clockwise from
// the x axis; either bit on a boundary) of (x, y): every bit for (0, 0),
// which choose_head's test by the edges' rays takes at any bearing.
inline std::uint32_t octant_bit(std::int32_t x, std::int32_t y) noexcept {
  if (x == 0 && y == 0) return 0xFFu;
  int k;
  if (y > 0 || (y == 0 && x > 0)) {
    k = x > 0 ? (y < x ? 0 : 1) : (y > -x ? 2 : 3);
  } else {
    k = x < 0 ? (-y < -x ? 4 : 5) : (-y > x ? 6 : 7);
  }
  return 1u << k;
}

// A prefilter for the rays' test of a landmark between the view's edges:
// the octants the wedge from `right` counter-clockwise to `left` meets,
// widened by 0.35 deg on each side, more than the rays' own error (sincos
// rounds the angle to 2^21 and its q12 parts add under 0.01 deg). So a
// landmark the rays take is in one of them. A wedge under 0.35 deg, whose
// rays may coincide (and then take the line both ways), gets every octant.
inline std::uint32_t octants_near(Angle right, Angle left) noexcept {
  constexpr std::uint32_t kSlack = 1u << 22;
  if ((left - right).bam < kSlack) return 0xFFu;
  const std::uint32_t first = (right.bam - kSlack) >> 29, last = (left.bam + kSlack) >> 29;
  const std::uint32_t run = ((2u << ((last - first) & 7u)) - 1u) << first;  // at most 5 bits from first
  return (run | run >> 8) & 0xFFu;
}

}  // namespace head_kernel
}  // namespace turf

#endif  // TURF_CORE_HEAD_KERNEL_HPP
