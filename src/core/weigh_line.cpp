// Sensor input (thesis sec. 4.2, eq. 4.2.1) from a wall/line reading: every
// particle's weight times P(reading | its pose), eq. 4.3.7-4.3.18.
#include "line_kernel.hpp"
#include "turf/localization.hpp"
#include "weight_update.hpp"

namespace turf {

Status weigh_line(const LineReading& reading, ParticleFilter* filter, FilterWorkspace* workspace,
                  WeighResult* result) noexcept {
  line_kernel::LineContext c{};
  if (filter == nullptr || workspace == nullptr || result == nullptr || !line_kernel::make_context(reading, &c)) {
    return Status::invalid_argument;
  }
  for (int i = 0; i < kParticleCount; ++i) {
    workspace->likelihood[i] = line_kernel::likelihood_of(c, filter->particles[i].pose);
  }
  weight_update::apply(workspace->likelihood, c.best, filter, result);
  return Status::ok;
}

}  // namespace turf
