// Sensor input (thesis sec. 4.2, eq. 4.2.1) from a landmark reading, and
// P(landmark reading | one pose) (landmark_kernel.hpp).
#include <cstdint>

#include "core/numerics/fine_trig.hpp"
#include "landmark_kernel.hpp"
#include "turf/localization.hpp"
#include "weight_update.hpp"

namespace turf {

namespace landmark_kernel {

bool make_context(const LandmarkReading& r, const FilterParams& p, LandmarkContext* c) noexcept {
  if (!valid(r)) return false;
  const Landmark& l = kLandmarks[r.landmark];
  c->x = static_cast<mm_q4>(round_shift(l.x, kMm16Shift - kMmShift));
  c->y = static_cast<mm_q4>(round_shift(l.y, kMm16Shift - kMmShift));
  c->distance = r.distance;
  c->bearing = r.bearing;
  c->distance_sd = p.landmark_distance_sd;
  c->distance_sd_min = p.landmark_distance_sd_min;
  const auto d = static_cast<std::uint32_t>(r.distance);
  // sigma_d = max(share d, floor) in 2^-8 of 1/16 mm, not rounded to whole units (the exponent would move
  // by up to 2 %, docs/localization.md); for it a distance beyond 1 km counts as 1 km, so that it fits 32 bits.
  const std::uint64_t share = (std::uint64_t{d < (1u << 24) ? d : 1u << 24} * c->distance_sd) >> 8;  // <= 2^32
  const std::uint64_t floor = std::uint64_t{static_cast<std::uint32_t>(c->distance_sd_min)} << 8;
  const std::uint64_t sigma = share > floor ? share : floor;
  const auto sigma_d = static_cast<std::uint32_t>(sigma > 0xFFFFFFFFu ? 0xFFFFFFFFu : sigma);  // >= 320 * 2^8
  udiv64_32(std::uint64_t{kInvSqrt2Q30} << 8, sigma_d, &c->inv_distance_q30, nullptr);  // < 2^22
  // 1 / (sqrt 2 d sigma_b) per 1/256 mm, sigma_b in radians (q30: deg_q16 pi / 180 2^14, below 2^31), by
  // two divisions so that nothing is rounded to whole units of d sigma_b: (K 2^24 / sigma_b) 2^2 / d, K =
  // 2^30 / sqrt 2, d in 1/16 mm; the first quotient is below 2^30 for sigma_b >= 1 deg. A distance so
  // short that the second does not fit 32 bits (d < 1/16 mm) takes the largest.
  constexpr std::uint64_t kRadPerDegQ30 = 18740330;  // round(pi / 180 * 2^30)
  const auto sigma_b_rad_q30 = static_cast<std::uint32_t>(
      (std::uint64_t{static_cast<std::uint32_t>(p.landmark_bearing_sd_deg_q16)} * kRadPerDegQ30 + (1u << 15)) >> 16);
  std::uint32_t per_rad = 0;
  udiv64_32(std::uint64_t{kInvSqrt2Q30} << 24, sigma_b_rad_q30, &per_rad, nullptr);
  if (udiv64_32(std::uint64_t{per_rad} << 2, d, &c->inv_lateral_q30, nullptr) != Status::ok) {
    c->inv_lateral_q30 = 0xFFFFFFFFu;
  }
  // peak = 2^31 / (2 pi (sigma_d / 16) (deg_q16 / 2^16)) = 16 (2^47 / (2 pi deg_q16)) / sigma_d (2 pi ~
  // 710 / 113): two divisions, each quotient within 32 bits (deg_q16 >= 2^16, sigma_d >= 320 / 16 mm).
  constexpr std::uint64_t kNumerator = (std::uint64_t{1} << 47) * 113 / 710;
  std::uint32_t per_sd = 0;  // < 2^29
  udiv64_32(kNumerator, static_cast<std::uint32_t>(p.landmark_bearing_sd_deg_q16), &per_sd, nullptr);
  std::uint32_t peak = 0;  // < 2^25
  udiv64_32(std::uint64_t{per_sd} << 12, sigma_d, &peak, nullptr);
  constexpr std::uint32_t kCap = (1u << 24) - 1;  // the format's bound, reached only with both sds at their smallest
  c->best = peak > kCap ? kCap : peak;
  return true;
}

// The reading's direction in the field is u = theta + bearing; v = landmark -
// pose. Along u the landmark should be at the read distance (v.u = d), across
// it on the line (u x v = 0): the distance's error d - v.u with sigma_d and the
// bearing's as the distance across, u x v, with d sigma_b. For the errors that
// matter (a few sds) both are the exact distance and bearing errors to within
// the small angle's cosine (docs/localization.md, "Weighing by a landmark"),
// without an atan2, a square root or a division a sample.
likelihood_q31 likelihood_of(const LandmarkContext& c, const Pose& pose) noexcept {
  // |v| < 2^22 (a landmark's position, a pose within kPoseLimit): int32, so
  // that each product below is one 32 x 32 multiply.
  const std::int32_t vx = c.x - clamp_to_pose_limit(pose.x);
  const std::int32_t vy = c.y - clamp_to_pose_limit(pose.y);
  const SinCos u = fine_trig::sincos(pose.theta + c.bearing);  // q30
  // Across first (in 1/256 mm, so that its rounding is far below d sigma_b): it rejects most of a spread cloud.
  const std::int64_t across =
      round_shift(std::int64_t{vy} * u.cos - std::int64_t{vx} * u.sin, kQ30Shift - 4);  // < 2^27
  std::uint32_t b = 0;
  if (!likelihood::t_squared(static_cast<std::uint32_t>(across < 0 ? -across : across), c.inv_lateral_q30, &b)) {
    return 0;
  }
  const std::int64_t along = round_shift(std::int64_t{vx} * u.cos + std::int64_t{vy} * u.sin, kQ30Shift);
  const std::int64_t error = c.distance - along;  // |.| < 2^31 + 2^23
  const std::uint64_t magnitude = static_cast<std::uint64_t>(error < 0 ? -error : error);
  std::uint32_t a = 0;
  if (magnitude > 0xFFFFFFFFu ||
      !likelihood::t_squared(static_cast<std::uint32_t>(magnitude), c.inv_distance_q30, &a)) {
    return 0;
  }
  return likelihood::density(c.best, a, b);
}

}  // namespace landmark_kernel

Status landmark_likelihood(const Pose& pose, const LandmarkReading& reading, const FilterParams& params,
                           likelihood_q31* out) noexcept {
  landmark_kernel::LandmarkContext c{};
  if (out == nullptr || check_filter_params(params) != Status::ok ||
      !landmark_kernel::make_context(reading, params, &c)) {
    return Status::invalid_argument;
  }
  *out = landmark_kernel::likelihood_of(c, pose);
  return Status::ok;
}

Status weigh_landmark(const LandmarkReading& reading, ParticleFilter* filter, FilterWorkspace* workspace,
                      WeighResult* result) noexcept {
  landmark_kernel::LandmarkContext c{};
  if (filter == nullptr || workspace == nullptr || result == nullptr ||
      check_filter_params(filter->params) != Status::ok ||
      !landmark_kernel::make_context(reading, filter->params, &c)) {
    return Status::invalid_argument;
  }
  for (int i = 0; i < kParticleCount; ++i) {
    workspace->likelihood[i] = landmark_kernel::likelihood_of(c, filter->particles[i].pose);
  }
  weight_update::apply(workspace->likelihood, c.best, filter, result);
  return Status::ok;
}

}  // namespace turf
