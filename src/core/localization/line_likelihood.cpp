// P(wall/line reading | one pose), eq. 4.3.7-4.3.18 (line_kernel.hpp), and
// the noise model of eq. 4.3.12-4.3.13 it uses.
#include "likelihood_kernel.hpp"
#include "line_kernel.hpp"
#include "turf/localization.hpp"

namespace turf {

LineNoise line_noise(mm_q4 lambda_j) noexcept { return likelihood::line_noise_at(lambda_j < 0 ? 0 : lambda_j); }

Status line_likelihood(const Pose& pose, const LineReading& reading, likelihood_q31* out) noexcept {
  line_kernel::LineContext c{};
  if (out == nullptr || !line_kernel::make_context(reading, &c)) return Status::invalid_argument;
  *out = line_kernel::likelihood_of(c, pose);
  return Status::ok;
}

}  // namespace turf
