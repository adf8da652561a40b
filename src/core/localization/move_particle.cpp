// Dead reckoning (thesis sec. 4.2, eq. 4.3.5): one particle moved by a step's
// odometry plus gait noise, and the noise's spread for a step.
#include <cstdint>

#include "core/numerics/grid_trig.hpp"
#include "random_kernel.hpp"
#include "turf/localization.hpp"
#include "turf/numerics.hpp"

namespace turf {

namespace {

// s_r in 2^-16 turn, rounded (localization.hpp: dtheta').
inline std::int32_t rotation_sd_q16_turn(const StepSpread& s) noexcept {
  return static_cast<std::int32_t>((s.rotation_sd_bam >> 16) + ((s.rotation_sd_bam >> 15) & 1u));
}

// move_particle's body, inlined into predict's loop.
inline Pose move(Pose pose, const Odometry& o, const StepNoise& n, mm_q4 translation_sd,
                 std::int32_t rotation_sd) noexcept {
  // |n| < 3.5 * 2^12 and s_t < 2^16, so |n s_t| < 2^30; |o.d| <= 1000 mm q4:
  // |d'| <= 16000 + 229372 < 2^18. |n s_r| < 14336 * 2^16 < 2^30, its 16
  // times taken modulo 2^32 (a turn).
  const std::int32_t dx = o.dx + round_shift32(n.n_x * translation_sd, kQ12Shift);
  const std::int32_t dy = o.dy + round_shift32(n.n_y * translation_sd, kQ12Shift);
  const std::uint32_t dtheta = static_cast<std::uint32_t>(n.n_theta * rotation_sd) << 4;
  const grid_trig::SinCosQ12 t = grid_trig::sincos(pose.theta);
  // Right axis (sin, -cos), forward axis (cos, sin): |dx s + dy c| <=
  // |d'| |(s, c)| < 2^18.5 * 2^12: one MULT a product, the sums in int32.
  const std::int32_t mx = round_shift32(dx * t.sin + dy * t.cos, kQ12Shift);
  const std::int32_t my = round_shift32(dy * t.sin - dx * t.cos, kQ12Shift);
  pose.x = clamp_to_pose_limit(clamp_to_pose_limit(pose.x) + mx);  // a caller's pose beyond the limit starts at it
  pose.y = clamp_to_pose_limit(clamp_to_pose_limit(pose.y) + my);
  pose.theta = pose.theta + o.dtheta + Angle{dtheta};
  return pose;
}

}  // namespace

StepSpread step_spread(const Odometry& o, const FilterParams& p) noexcept {
  const std::int64_t dx = o.dx, dy = o.dy;
  const std::uint32_t length = isqrt64(static_cast<std::uint64_t>(dx * dx + dy * dy));  // mm_q4
  const std::uint32_t turn = abs_u32(o.dtheta.signed_bam());                          // <= 2^31
  const std::uint32_t rotation = angle_from_deg_q16(p.rotation_noise_deg_q16).bam;     // <= 45 deg
  const auto translation = static_cast<mm_q4>(round_shift(std::int64_t{length} * p.translation_noise, kQ16Shift));
  return StepSpread{
      translation > p.translation_noise_min ? translation : p.translation_noise_min,
      rotation + static_cast<std::uint32_t>(round_shift(std::int64_t{turn} * p.rotation_per_turn, kQ16Shift))};
}

Pose move_particle(Pose pose, const Odometry& o, const StepNoise& n, const StepSpread& spread) noexcept {
  // move's 32-bit ranges for any input (move itself reads the position
  // within kPoseLimit): the odometry within predict's +-1000 mm, the deviates
  // within gauss_q12's +-3.5 sd, the translation's sd below 2^16 (4 m).
  const auto limit = [](std::int32_t v, std::int32_t bound) { return v < -bound ? -bound : v > bound ? bound : v; };
  constexpr std::int32_t kNoiseLimit = 14336;  // 3.5 * 4096 > kGaussQuantiles' last entry
  const Odometry odometry{limit(o.dx, 1000 * kMmOne), limit(o.dy, 1000 * kMmOne), o.dtheta};
  const StepNoise noise{limit(n.n_x, kNoiseLimit), limit(n.n_y, kNoiseLimit), limit(n.n_theta, kNoiseLimit)};
  const StepSpread bounded{spread.translation_sd < 0 ? 0 : spread.translation_sd > 0xFFFF ? 0xFFFF : spread.translation_sd,
                           spread.rotation_sd_bam};
  return move(pose, odometry, noise, bounded.translation_sd, rotation_sd_q16_turn(bounded));
}

Status predict(const Odometry& odometry, ParticleFilter* filter) noexcept {
  if (filter == nullptr || !odometry_in_range(odometry)) return Status::invalid_argument;
  const StepSpread spread = step_spread(odometry, filter->params);
  const std::int32_t rotation_sd = rotation_sd_q16_turn(spread);
  Rng rng = filter->rng;  // in registers: the particles' stores cannot alias it
  for (Particle& p : filter->particles) {
    p.pose = move(p.pose, odometry, random_kernel::step_noise(&rng), spread.translation_sd, rotation_sd);
  }
  filter->rng = rng;
  return Status::ok;
}

}  // namespace turf
