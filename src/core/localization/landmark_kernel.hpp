// Internal: P(landmark reading | pose) (localization.hpp), the distance and
// the bearing from the pose to kLandmarks[k] against the reading's, each
// Gaussian (FilterParams: bearing sd; distance sd a share of the predicted
// distance, with a floor). The thesis gives no model; docs/localization.md.
#ifndef TURF_CORE_LANDMARK_KERNEL_HPP
#define TURF_CORE_LANDMARK_KERNEL_HPP

#include <cstdint>

#include "likelihood_kernel.hpp"
#include "turf/field.hpp"
#include "turf/localization.hpp"
#include "turf/numerics.hpp"

namespace turf {
namespace landmark_kernel {

constexpr std::uint32_t kInvSqrt2Q30 = 759250125u;  // 2^30 / sqrt 2

struct LandmarkContext {
  mm_q4 x, y;                 // the landmark
  mm_q4 distance;             // read
  Angle bearing;              // read
  uq16 distance_sd;           // share of the predicted distance
  mm_q4 distance_sd_min;
  std::uint32_t inv_bearing_q30;  // 1 / (sqrt 2 sigma_b), per 2^-20 turn
  std::uint32_t peak_per_inv;     // the peak over 1 / (sqrt 2 sigma_d), q28 (see distance_noise)
  likelihood_q31 best;            // the peak at the read distance
};

// sigma_d at a distance (mm_q4).
inline std::uint32_t distance_sd(const LandmarkContext& c, std::uint32_t d) noexcept {
  const auto s = static_cast<std::uint32_t>((std::uint64_t{d} * c.distance_sd + (1u << 15)) >> 16);
  return s < static_cast<std::uint32_t>(c.distance_sd_min) ? static_cast<std::uint32_t>(c.distance_sd_min) : s;
}

// At a distance: 1 / (sqrt 2 sigma_d) per 1/16 mm in q30 (one division:
// sigma_d >= 20 mm, so it is < 2^22) and the peak 1 / (2 pi sigma_d sigma_b)
// as a likelihood_q31 from it by one multiply (relative error below 1 /
// that quotient, the division's truncation: 3.7e-6 for a distance across
// the field at the default 5 %), capped at 2^24 - 1 (the format's bound;
// reached only with both sds at their smallest).
struct DistanceNoise {
  std::uint32_t inv_q30;
  likelihood_q31 peak;
};
inline DistanceNoise distance_noise(const LandmarkContext& c, std::uint32_t d) noexcept {
  const std::uint32_t inv = kInvSqrt2Q30 / distance_sd(c, d);
  const std::uint64_t peak = (std::uint64_t{c.peak_per_inv} * inv) >> 28;  // < 2^32 * 2^22 / 2^28
  constexpr std::uint32_t kCap = (1u << 24) - 1;
  return DistanceNoise{inv, peak > kCap ? kCap : static_cast<likelihood_q31>(peak)};
}

inline bool make_context(const LandmarkReading& r, const FilterParams& p, LandmarkContext* c) noexcept {
  if (r.landmark < 0 || r.landmark >= kLandmarkCount || r.distance <= 0) return false;
  const Landmark& l = kLandmarks[r.landmark];
  c->x = static_cast<mm_q4>(round_shift(l.x, kMm16Shift - kMmShift));
  c->y = static_cast<mm_q4>(round_shift(l.y, kMm16Shift - kMmShift));
  c->distance = r.distance;
  c->bearing = r.bearing;
  c->distance_sd = p.landmark_distance_sd;
  c->distance_sd_min = p.landmark_distance_sd_min;
  // sigma_b in 2^-20 turn = deg_q16 * 2^20 / (360 * 2^16) = deg_q16 * 2 / 45.
  const std::uint64_t sigma_b_u = (std::uint64_t{static_cast<std::uint32_t>(p.landmark_bearing_sd_deg_q16)} * 2 + 22) / 45;
  c->inv_bearing_q30 = kInvSqrt2Q30 / static_cast<std::uint32_t>(sigma_b_u);  // sigma_b >= 1 deg: 364 units
  // peak = 2^31 / (2 pi (sigma_d / 16) (deg_q16 / 2^16)) = 16 (2^47 / (2 pi deg_q16)) / sigma_d
  // (2 pi ~ 710 / 113) and 1 / (sqrt 2 sigma_d) = K / sigma_d with K = 2^30 / sqrt 2, so
  // peak = inv * 16 (2^47 / (2 pi deg_q16)) / K: that factor in q28, below 2^32 for sigma_b >= 1 deg.
  constexpr std::uint64_t kNumerator = (std::uint64_t{1} << 47) * 113 / 710;
  std::uint32_t numerator = 0;  // 2^47 / (2 pi deg_q16) < 2^29
  udiv64_32(kNumerator, static_cast<std::uint32_t>(p.landmark_bearing_sd_deg_q16), &numerator, nullptr);
  std::uint32_t per_inv = 0;
  udiv64_32((std::uint64_t{numerator} << 32) + kInvSqrt2Q30 / 2, kInvSqrt2Q30, &per_inv, nullptr);  // 16 N 2^28 / K
  c->peak_per_inv = per_inv;
  c->best = distance_noise(*c, static_cast<std::uint32_t>(r.distance)).peak;
  return true;
}

inline likelihood_q31 likelihood_of(const LandmarkContext& c, const Pose& pose) noexcept {
  // The bearing first: it rejects most of a spread cloud before the square root.
  const std::int64_t dx = std::int64_t{c.x} - clamp_to_pose_limit(pose.x);  // |.| < 2^22
  const std::int64_t dy = std::int64_t{c.y} - clamp_to_pose_limit(pose.y);
  Angle direction{};
  if (atan2_angle(static_cast<std::int32_t>(dy), static_cast<std::int32_t>(dx), &direction) != Status::ok) {
    return 0;  // on the landmark's axis: no bearing
  }
  // bearing - bearing_j = bearing - (direction - theta), wrapped.
  const std::int32_t db = (c.bearing + pose.theta - direction).signed_bam() >> 12;  // 2^-20 turn
  std::uint32_t b = 0;
  if (!likelihood::t_squared(abs_u32(db), c.inv_bearing_q30, &b)) return 0;
  const auto d = isqrt64(static_cast<std::uint64_t>(dx * dx + dy * dy));  // mm_q4, truncated
  const DistanceNoise noise = distance_noise(c, d);
  std::uint32_t a = 0;
  if (!likelihood::t_squared(abs_u32(c.distance - static_cast<std::int32_t>(d)), noise.inv_q30, &a)) return 0;
  return likelihood::density(noise.peak, a, b);
}

}  // namespace landmark_kernel
}  // namespace turf

#endif  // TURF_CORE_LANDMARK_KERNEL_HPP
