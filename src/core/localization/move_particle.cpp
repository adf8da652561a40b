// Dead reckoning (thesis sec. 4.2, eq. 4.3.5): one particle moved by a step's
// odometry plus gait noise, and the noise's spread for a step.
#include <cstdint>

#include "core/numerics/fine_trig.hpp"
#include "random_kernel.hpp"
#include "turf/localization.hpp"
#include "turf/numerics.hpp"

namespace turf {

namespace {

// move_particle's body, inlined into predict's loop.
inline Pose move(Pose pose, const Odometry& o, const StepNoise& n, const StepSpread& spread) noexcept {
  // The noisy odometry in 32 bits: |n| < 3.5 * 2^12 and s_t < 2^16, so
  // |n s_t| < 2^30; |o.d| <= 1000 mm q4 < 2^14: |d'| < 2^19.
  const std::int32_t dx = o.dx + round_shift32(n.n_x * spread.translation_sd, kQ12Shift);
  const std::int32_t dy = o.dy + round_shift32(n.n_y * spread.translation_sd, kQ12Shift);
  // round(n_theta s_r / 4096) with s_r < 2^31 + 2^29 unsigned: the magnitude's
  // product in one MULTU, rounded half up as round_shift does (for a negative
  // product -m that is -floor((m + 2047) / 4096)); taken modulo 2^32 (a turn).
  const std::uint64_t m = std::uint64_t{abs_u32(n.n_theta)} * spread.rotation_sd_bam;
  const auto dtheta = n.n_theta >= 0 ? static_cast<std::uint32_t>((m + 2048) >> kQ12Shift)
                                     : 0u - static_cast<std::uint32_t>((m + 2047) >> kQ12Shift);
  const SinCos sc = fine_trig::sincos(pose.theta);
  // Right axis (sin, -cos), forward axis (cos, sin): |d'| < 2^19, trig <= 2^30,
  // so the sums < 2^50 and their rounded shift < 2^20; |x| <= kPoseLimit < 2^21.
  const auto mx = static_cast<std::int32_t>(
      round_shift(std::int64_t{dx} * sc.sin + std::int64_t{dy} * sc.cos, kQ30Shift));
  const auto my = static_cast<std::int32_t>(
      round_shift(std::int64_t{dy} * sc.sin - std::int64_t{dx} * sc.cos, kQ30Shift));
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
  return move(pose, odometry, noise, bounded);
}

Status predict(const Odometry& odometry, ParticleFilter* filter) noexcept {
  if (filter == nullptr || !odometry_in_range(odometry)) return Status::invalid_argument;
  const StepSpread spread = step_spread(odometry, filter->params);
  Rng rng = filter->rng;  // in registers: the particles' stores cannot alias it
  for (Particle& p : filter->particles) {
    StepNoise n{};
    n.n_x = random_kernel::gauss(&rng);
    n.n_y = random_kernel::gauss(&rng);
    n.n_theta = random_kernel::gauss(&rng);
    p.pose = move(p.pose, odometry, n, spread);
  }
  filter->rng = rng;
  return Status::ok;
}

}  // namespace turf
