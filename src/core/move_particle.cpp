// Dead reckoning (thesis sec. 4.2, eq. 4.3.5): one particle moved by a step's
// odometry plus gait noise, and the noise's spread for a step.
#include <cstdint>

#include "fine_trig.hpp"
#include "turf/localization.hpp"
#include "turf/numerics.hpp"

namespace turf {

namespace {

std::int32_t clamp_position(std::int64_t v) noexcept {
  return static_cast<std::int32_t>(v < -kPoseLimit ? -kPoseLimit : v > kPoseLimit ? kPoseLimit : v);
}

}  // namespace

StepSpread step_spread(const Odometry& o, const FilterParams& p) noexcept {
  const std::int64_t dx = o.dx, dy = o.dy;
  const std::uint32_t length = isqrt64(static_cast<std::uint64_t>(dx * dx + dy * dy));  // mm_q4
  const std::uint32_t turn = abs_u32(o.dtheta.signed_bam());                          // <= 2^31
  const std::uint32_t rotation = angle_from_deg_q16(p.rotation_noise_deg_q16).bam;     // <= 45 deg
  return StepSpread{
      static_cast<mm_q4>(round_shift(std::int64_t{length} * p.translation_noise, kQ16Shift)),
      rotation + static_cast<std::uint32_t>(round_shift(std::int64_t{turn} * p.rotation_per_turn, kQ16Shift))};
}

Pose move_particle(Pose pose, const Odometry& o, const StepNoise& n, const StepSpread& spread) noexcept {
  // The noisy odometry: |n| < 3.5 * 2^12, s_t < 2^16 (|d| <= 1414 mm q4 times
  // <= 1.0), s_r < 2^31 + 2^29: the products fit int64.
  const std::int64_t dx = o.dx + round_shift(std::int64_t{n.n_x} * spread.translation_sd, kQ12Shift);
  const std::int64_t dy = o.dy + round_shift(std::int64_t{n.n_y} * spread.translation_sd, kQ12Shift);
  const std::int64_t dtheta = round_shift(std::int64_t{n.n_theta} * spread.rotation_sd_bam, kQ12Shift);
  const SinCos sc = fine_trig::sincos(pose.theta);
  // Right axis (sin, -cos), forward axis (cos, sin): |d'| < 2^17, trig <= 2^30.
  pose.x = clamp_position(pose.x + round_shift(dx * sc.sin + dy * sc.cos, kQ30Shift));
  pose.y = clamp_position(pose.y + round_shift(dy * sc.sin - dx * sc.cos, kQ30Shift));
  pose.theta = pose.theta + o.dtheta + Angle{static_cast<std::uint32_t>(dtheta)};
  return pose;
}

Status predict(const Odometry& odometry, ParticleFilter* filter) noexcept {
  if (filter == nullptr || odometry.dx < -1000 * kMmOne || odometry.dx > 1000 * kMmOne ||
      odometry.dy < -1000 * kMmOne || odometry.dy > 1000 * kMmOne) {
    return Status::invalid_argument;
  }
  const StepSpread spread = step_spread(odometry, filter->params);
  for (Particle& p : filter->particles) {
    StepNoise n{};
    n.n_x = gauss_q12(&filter->rng);
    n.n_y = gauss_q12(&filter->rng);
    n.n_theta = gauss_q12(&filter->rng);
    p.pose = move_particle(p.pose, odometry, n, spread);
  }
  return Status::ok;
}

}  // namespace turf
