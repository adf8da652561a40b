// Internal: P(landmark reading | pose) (localization.hpp): where the reading
// puts kLandmarks[k] seen from the pose against where it is, along the read
// direction and across it, each Gaussian (FilterParams: the distance's sd a
// share of the read distance, with a floor; the bearing's sd). The thesis
// gives no model; docs/localization.md.
#ifndef TURF_CORE_LANDMARK_KERNEL_HPP
#define TURF_CORE_LANDMARK_KERNEL_HPP

#include <cstdint>

#include "likelihood_kernel.hpp"
#include "turf/field.hpp"
#include "turf/localization.hpp"
#include "turf/numerics.hpp"

namespace turf {
namespace landmark_kernel {

using likelihood::kInvSqrt2Q30;

struct LandmarkContext {
  mm_q4 x, y;                 // the landmark
  mm_q4 distance;             // read
  Angle bearing;              // read
  uq16 distance_sd;           // share of the distance
  mm_q4 distance_sd_min;
  std::uint32_t inv_distance_q30;  // 1 / (sqrt 2 sigma_d), sigma_d at the read distance, per 1/16 mm
  std::uint32_t inv_lateral_q30;   // 1 / (sqrt 2 d sigma_b), sigma_b in radians, per 1/256 mm
  likelihood_q31 best;             // the peak 1 / (2 pi sigma_d sigma_b) at the read distance
};

// sigma_d at a distance (mm_q4).
inline std::uint32_t distance_sd(const LandmarkContext& c, std::uint32_t d) noexcept {
  const auto s = static_cast<std::uint32_t>((std::uint64_t{d} * c.distance_sd + (1u << 15)) >> 16);
  return s < static_cast<std::uint32_t>(c.distance_sd_min) ? static_cast<std::uint32_t>(c.distance_sd_min) : s;
}

// The readings every landmark step refuses: an unknown landmark, a distance <= 0.
inline bool valid(const LandmarkReading& r) noexcept {
  return r.landmark >= 0 && r.landmark < kLandmarkCount && r.distance > 0;
}

// The reading's context (its landmark, the sds' factors and its best
// likelihood); false for a reading that is not valid(). weigh_landmark.cpp.
bool make_context(const LandmarkReading& r, const FilterParams& p, LandmarkContext* c) noexcept;

// P(reading | pose) in the context (weigh_landmark.cpp): see there.
likelihood_q31 likelihood_of(const LandmarkContext& c, const Pose& pose) noexcept;

}  // namespace landmark_kernel
}  // namespace turf

#endif  // TURF_CORE_LANDMARK_KERNEL_HPP
