// P(wall/line reading | one pose), eq. 4.3.7-4.3.18 (line_kernel.hpp), and
// the noise model of eq. 4.3.12-4.3.13 it uses.
#include "likelihood_kernel.hpp"
#include "line_kernel.hpp"
#include "turf/localization.hpp"

namespace turf {

LineNoise line_noise(mm_q4 lambda_j, mm_q4 lambda, uq16 zeta_sd_scale) noexcept {
  const std::uint32_t inv_lambda = likelihood::inv_lambda_at(lambda_j < 0 ? 0 : lambda_j);
  const likelihood::ZetaNoise z = likelihood::zeta_noise_at(lambda, zeta_sd_scale);
  return LineNoise{inv_lambda, z.inv_zeta_q30, likelihood::peak_of(inv_lambda, z)};
}

Status line_likelihood(const Pose& pose, const LineReading& reading, const FilterParams& params,
                       likelihood_q31* out) noexcept {
  line_kernel::LineContext c{};
  if (out == nullptr || check_filter_params(params) != Status::ok ||
      !line_kernel::make_context(reading, params.line_zeta_sd_scale, &c)) {
    return Status::invalid_argument;
  }
  *out = line_kernel::likelihood_of(c, pose);
  return Status::ok;
}

}  // namespace turf
