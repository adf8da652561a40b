// Internal: what make_head_view and choose_head share (docs/head.md).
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
  // The top bit to bit 63 by constant shifts (cheap in 32-bit registers).
  std::int32_t top = 63;
  for (int step = 32; step > 0; step >>= 1) {
    if (v >> (64 - step) == 0) v <<= step, top -= step;
  }
  // 12 bits of mantissa below the top bit: 4 pick the piece, 8 interpolate.
  const auto m = static_cast<std::uint32_t>(v >> 51) & 0xFFFu;
  const std::uint32_t k = m >> 8, f = m & 0xFFu;
  return top * 256 + static_cast<std::int32_t>(kPiece[k] + (((kPiece[k + 1] - kPiece[k]) * f + 128) >> 8));
}

// 1/2 log2(1 + a / s) in q8 bits for a >= 0, s > 0 (both below 2^62).
inline std::int32_t half_log2_ratio(std::uint64_t a, std::uint64_t s) noexcept {
  return (log2_q8(a + s) - log2_q8(s) + 1) >> 1;
}

}  // namespace head_kernel
}  // namespace turf

#endif  // TURF_CORE_HEAD_KERNEL_HPP
