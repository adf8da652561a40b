// Eq. 4.3.12-4.3.13 at the 16 mm steps of tables.hpp: the sigmas the reset's
// draws use (likelihood_kernel.hpp: line_sigma_at interpolates between them).
#include <cstdint>

#include "line_noise_model.hpp"
#include "turf/numerics.hpp"
#include "turf/tables.hpp"

namespace turf {

namespace {

// sigma_lambda in 1e-4 mm at 16 k <= 4096 mm is below 2^25: 32-bit division.
constexpr std::int32_t sigma_lambda_q4_at(std::int32_t k) {
  const auto sl = static_cast<std::int32_t>(line_noise_model::sigma_lambda_e4(16 * k));
  return (32 * sl + 10000) / 20000;  // round(16 sl / 10^4)
}
// round(sz 2^32 / (360 10^7)) = round(sz 2^23 / 7031250), sz (sigma_zeta in
// 1e-7 deg) below 2^28: the result below 2^28.
constexpr std::int64_t sigma_zeta_bam_at(std::int32_t k) {
  return (line_noise_model::sigma_zeta_e7(16 * k) * (1 << 23) * 2 + 7031250) / (2 * 7031250);
}

// likelihood::interpolate multiplies a step's difference by up to 255 in 32
// bits: every step differs by less than 2^23.
constexpr bool steps_small() {
  for (std::int32_t k = 0; k < kLineNoiseSteps; ++k) {
    const std::int64_t dl = sigma_lambda_q4_at(k + 1) - sigma_lambda_q4_at(k);
    const std::int64_t dz = sigma_zeta_bam_at(k + 1) - sigma_zeta_bam_at(k);
    if (dl <= -(1 << 23) || dl >= (1 << 23) || dz <= -(1 << 23) || dz >= (1 << 23)) return false;
  }
  return true;
}
static_assert(steps_small(), "the reset's sigmas interpolate in 32 bits");

}  // namespace

std::int32_t line_sigma_lambda_q4(std::int32_t k) noexcept { return sigma_lambda_q4_at(k); }

std::uint32_t line_sigma_zeta_bam(std::int32_t k) noexcept {
  const std::int64_t sz = line_noise_model::sigma_zeta_e7(16 * k);
  std::int32_t bam = 0;
  (void)div64_round(sz * (1 << 23), 7031250, &bam);
  return static_cast<std::uint32_t>(bam);
}

}  // namespace turf
