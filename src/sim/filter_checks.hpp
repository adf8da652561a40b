// The library's promises about a particle filter after a step
// (localization.hpp), checked by the soak and by the fault runs (host only),
// each broken promise described in one line; and how both keep them.
#ifndef TURF_SIM_FILTER_CHECKS_HPP
#define TURF_SIM_FILTER_CHECKS_HPP

#include <cstddef>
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

// One broken promise counted in *count, and described as "WHERE: WHAT" in
// *first while it holds fewer than kFirstBrokenKept.
constexpr std::size_t kFirstBrokenKept = 10;
void keep_broken(const std::string& where, const std::string& what, long* count, std::vector<std::string>* first);

}  // namespace sim
}  // namespace turf

#endif  // TURF_SIM_FILTER_CHECKS_HPP
