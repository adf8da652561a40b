// Sensor input (thesis sec. 4.2, eq. 4.2.1) from a wall/line reading: every
// particle's weight times P(reading | its pose), eq. 4.3.7-4.3.18.
//
// The same sums as line_kernel::likelihood_of, sample by sample, but a
// sample strictly inside the walls adds only the candidates of its window
// (line_kernel: those whose feet, from its zone, are within one 45-deg class
// of its zeta + theta; every other candidate is beyond reach there): at most
// 7 of an unknown reading's 11 candidates, 3 of a wall's 8, the same bits.
#include <cstdint>

#include "line_kernel.hpp"
#include "turf/localization.hpp"
#include "weight_update.hpp"

namespace turf {

Status weigh_line(const LineReading& reading, ParticleFilter* filter, FilterWorkspace* workspace,
                  WeighResult* result) noexcept {
  line_kernel::LineContext c{};
  if (filter == nullptr || workspace == nullptr || result == nullptr ||
      check_filter_params(filter->params) != Status::ok ||
      !line_kernel::make_context(reading, filter->params.line_zeta_sd_scale, &c)) {
    return Status::invalid_argument;
  }
  line_kernel::CandidateWindows windows;  // every entry read is written first: no clear
  line_kernel::make_windows(c, &windows);
  for (int i = 0; i < kParticleCount; ++i) {
    const Pose& pose = filter->particles[i].pose;
    const mm_q4 x = clamp_to_pose_limit(pose.x), y = clamp_to_pose_limit(pose.y);  // read at the limit
    const Angle zeta_plus_theta = c.zeta + pose.theta;
    const int row = line_kernel::window_row(windows, x, y, zeta_plus_theta);
    std::uint32_t sum = 0;
    for (int k = 0; k < windows.count[row]; ++k) {
      sum += line_kernel::density_of(c, kSrlLines.line[windows.line[row][k]], x, y, zeta_plus_theta);
    }
    workspace->likelihood[i] = line_kernel::mixture(c, sum);
  }
  weight_update::apply(workspace->likelihood, c.best, filter, result);
  return Status::ok;
}

}  // namespace turf
