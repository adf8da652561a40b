// One step of Sensor Resetting Localization (thesis sec. 4.2): predict, then
// each reading weighed, normalized, re-placed and reset; then the estimate.
#include <cstdint>

#include "turf/localization.hpp"

namespace turf {

namespace {

// After a weigh: normalize, and re-place when too few samples carry the
// weight; nothing when no particle could have made the reading (then the
// weights stand and the reset re-places them all).
void update(const WeighResult& w, ParticleFilter* f, FilterWorkspace* ws) noexcept {
  if (w.nonzero == 0) return;
  normalize_weights(f);
  if (needs_replacement(*f)) replace_particles(f, ws);
}

}  // namespace

Status srl_step(const Odometry& odometry, const StepReadings& readings, ParticleFilter* filter,
                FilterWorkspace* workspace, StepResult* out) noexcept {
  if (filter == nullptr || workspace == nullptr || out == nullptr ||
      check_filter_params(filter->params) != Status::ok || check_step_readings(readings, filter->params) != Status::ok) {
    return Status::invalid_argument;
  }
  const Status predicted = predict(odometry, filter);
  if (predicted != Status::ok) return predicted;
  StepResult r{};
  for (std::int32_t i = 0; i < readings.line_count; ++i) {
    WeighResult w{};
    weigh_line(readings.lines[i], filter, workspace, &w);
    update(w, filter, workspace);
    std::int32_t replaced = 0;
    if (reset_from_line(readings.lines[i], w, filter, &replaced) == Status::out_of_range) ++r.rejected;
    r.replaced += replaced;
  }
  for (std::int32_t i = 0; i < readings.landmark_count; ++i) {
    WeighResult w{};
    weigh_landmark(readings.landmarks[i], filter, workspace, &w);
    update(w, filter, workspace);
    std::int32_t replaced = 0;
    if (reset_from_landmark(readings.landmarks[i], w, filter, &replaced) == Status::out_of_range) ++r.rejected;
    r.replaced += replaced;
  }
  const Status estimated = estimate_pose(*filter, &r.estimate);
  *out = r;
  return estimated;
}

}  // namespace turf
