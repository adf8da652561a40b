// The library's promises about a particle filter after a step
// (localization.hpp), checked by the soak and by the fault runs (host only):
// each broken promise is described in one line.
#ifndef TURF_SIM_FILTER_CHECKS_HPP
#define TURF_SIM_FILTER_CHECKS_HPP

#include <string>
#include <vector>

#include "turf/localization.hpp"

namespace turf {
namespace sim {

// The filter: weights not summing to 0 (only their ratios matter, and a
// reset may raise the sum), every particle within +-kPoseLimit, the
// generator's state not all zero.
void check_filter_state(const ParticleFilter& filter, std::vector<std::string>* broken);

// An estimate srl_step returned with ok: spreads not negative, the mean
// within +-kPoseLimit.
void check_estimate(const PoseEstimate& estimate, std::vector<std::string>* broken);

}  // namespace sim
}  // namespace turf

#endif  // TURF_SIM_FILTER_CHECKS_HPP
