// The readings srl_step takes (localization.hpp), checked before a step
// changes anything.
#include <cstdint>

#include "landmark_kernel.hpp"
#include "line_kernel.hpp"
#include "turf/localization.hpp"

namespace turf {

Status check_step_readings(const StepReadings& r, const FilterParams& params) noexcept {
  (void)params;  // no reading's validity depends on them (srl_step checks them on their own)
  if (r.line_count < 0 || r.line_count > kMaxReadings || r.landmark_count < 0 || r.landmark_count > kMaxReadings) {
    return Status::invalid_argument;
  }
  for (std::int32_t i = 0; i < r.line_count; ++i) {
    if (!line_kernel::valid(r.lines[i])) return Status::invalid_argument;
  }
  for (std::int32_t i = 0; i < r.landmark_count; ++i) {
    if (!landmark_kernel::valid(r.landmarks[i])) return Status::invalid_argument;
  }
  return Status::ok;
}

}  // namespace turf
