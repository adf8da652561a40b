// The filter's estimate (localization.hpp): weighted means and spreads. The
// thesis's stop rule (sec. 5.4) reads mean x + sd x.
#include <cstdint>

#include "core/numerics/bits.hpp"
#include "core/numerics/grid_trig.hpp"
#include "core/numerics/word_sum.hpp"
#include "turf/localization.hpp"
#include "turf/numerics.hpp"
#include "weight_update.hpp"

namespace turf {

namespace {

constexpr int kWeightDrop = 8;  // the weights' low bits left out of the second moments

// round(num / den) for den in (0, 2^32) and |num / den| < 2^31.
std::int32_t divide(std::int64_t num, std::uint32_t den) noexcept {
  const std::uint64_t magnitude = num < 0 ? 0 - static_cast<std::uint64_t>(num) : static_cast<std::uint64_t>(num);
  std::uint32_t q = 0, r = 0;
  udiv64_32(magnitude, den, &q, &r);
  if (r >= den - r) ++q;  // half up in magnitude: ties away from zero
  return num < 0 ? -static_cast<std::int32_t>(q) : static_cast<std::int32_t>(q);
}

// sqrt(sum w_i d_i^2 / sum w_i) for the weights >> kWeightDrop and the
// differences d_i (|d| < 2^15): sum < 2^30 * 2^23 * 400 < 2^64.
std::uint32_t spread(std::uint64_t weighted_squares, std::uint64_t dropped_total) noexcept {
  if (dropped_total == 0) return 0;
  std::uint32_t variance = 0;
  udiv64_32(weighted_squares, static_cast<std::uint32_t>(dropped_total), &variance, nullptr);  // < 2^30
  return isqrt32(variance);
}

}  // namespace

Status estimate_pose(const ParticleFilter& filter, PoseEstimate* out) noexcept {
  if (out == nullptr) return Status::invalid_argument;
  const std::uint64_t total = weight_update::weight_sum(filter);
  if (total == 0) return Status::domain_error;
  // The weights are read shifted so that they sum below 2^31 (the filter's
  // own steps keep the sum at most 2^31): each fits an int32 and every
  // product below is one MULT.
  const int shift = total >= kWeightTotal ? bits::highest_bit64(total) - 30 : 0;
  // Positions and headings in two loops, and the shifted weights' sum (below
  // 2^31) in 32 bits: one loop would keep more sums than the target has
  // registers.
  WordSum<std::int32_t> wx, wy, wc, ws;
  std::uint32_t shifted_total = 0;
  for (const Particle& p : filter.particles) {
    const auto w = static_cast<std::int32_t>(p.weight >> shift);  // |x| <= kPoseLimit < 2^21: sums < 2^52
    shifted_total += static_cast<std::uint32_t>(w);
    wx.add_product(w, clamp_to_pose_limit(p.pose.x));
    wy.add_product(w, clamp_to_pose_limit(p.pose.y));
  }
  for (const Particle& p : filter.particles) {
    const auto w = static_cast<std::int32_t>(p.weight >> shift);
    const grid_trig::SinCosQ12 t = grid_trig::sincos(p.pose.theta);
    wc.add_product(w, t.cos);  // q12: sums < 2^31 * 2^12
    ws.add_product(w, t.sin);
  }
  const auto sx = static_cast<std::int64_t>(wx.bits()), sy = static_cast<std::int64_t>(wy.bits());
  const auto sc = static_cast<std::int64_t>(wc.bits()), ss = static_cast<std::int64_t>(ws.bits());
  if (shifted_total == 0) return Status::domain_error;
  PoseEstimate e{};
  e.mean.x = divide(sx, shifted_total);
  e.mean.y = divide(sy, shifted_total);
  // The circular mean: atan2 of the sums, brought into int32 together.
  const std::uint64_t big = (sc < 0 ? 0 - static_cast<std::uint64_t>(sc) : static_cast<std::uint64_t>(sc)) |
                            (ss < 0 ? 0 - static_cast<std::uint64_t>(ss) : static_cast<std::uint64_t>(ss));
  const int down = big == 0 ? 0 : (bits::highest_bit64(big) > 29 ? bits::highest_bit64(big) - 29 : 0);
  if (atan2_angle(static_cast<std::int32_t>(ss >> down), static_cast<std::int32_t>(sc >> down), &e.mean.theta) !=
      Status::ok) {
    return Status::domain_error;  // the headings cancel exactly
  }
  // Second moments in q2 mm (|d| < 2^15 for |d| < 8 m; clamped beyond) and
  // 2^-16 turns, over the weights >> 8.
  // Again positions and headings apart, and the dropped weights' sum (below
  // 2^23) in 32 bits.
  WordSum<std::uint32_t> wqx, wqy, wqt;
  std::uint32_t dropped = 0;
  const int drop = shift + kWeightDrop;  // (w >> shift) >> kWeightDrop, shift <= 10
  const auto clamp15 = [](std::int32_t d) { return d > 32767 ? 32767 : d < -32767 ? -32767 : d; };
  for (const Particle& p : filter.particles) {
    const std::uint32_t w = p.weight >> drop;  // < 2^23
    dropped += w;
    const std::int32_t dx = clamp15((clamp_to_pose_limit(p.pose.x) - e.mean.x) >> 2);  // < 2^22: int32
    const std::int32_t dy = clamp15((clamp_to_pose_limit(p.pose.y) - e.mean.y) >> 2);
    wqx.add_product(w, static_cast<std::uint32_t>(dx * dx));  // squares < 2^30: one MULTU each
    wqy.add_product(w, static_cast<std::uint32_t>(dy * dy));
  }
  for (const Particle& p : filter.particles) {
    const std::uint32_t w = p.weight >> drop;
    const std::int32_t dt = (p.pose.theta - e.mean.theta).signed_bam() >> 16;  // wrapped
    wqt.add_product(w, static_cast<std::uint32_t>(dt * dt));
  }
  const std::uint64_t qx = wqx.bits(), qy = wqy.bits(), qt = wqt.bits();
  e.sd_x = static_cast<mm_q4>(spread(qx, dropped) << 2);
  e.sd_y = static_cast<mm_q4>(spread(qy, dropped) << 2);
  e.sd_theta_deg_q16 = static_cast<std::int32_t>(spread(qt, dropped) * 360u);  // 2^-16 turn = 360 / 2^16 deg
  *out = e;
  return Status::ok;
}

}  // namespace turf
