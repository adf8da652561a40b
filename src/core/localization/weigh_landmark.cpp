// Sensor input (thesis sec. 4.2, eq. 4.2.1) from a landmark reading, and
// P(landmark reading | one pose) (landmark_kernel.hpp).
#include "landmark_kernel.hpp"
#include "turf/localization.hpp"
#include "weight_update.hpp"

namespace turf {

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
