// Eq. 4.3.12-4.3.13 at kLineNoise's steps (tables.hpp): the sigmas the
// reset's draws use, computed exactly as tables.cpp computes the table.
#include <cstdint>

#include "line_noise_model.hpp"
#include "turf/numerics.hpp"
#include "turf/tables.hpp"

namespace turf {

std::int32_t line_sigma_lambda_q4(std::int32_t k) noexcept {
  // sigma_lambda in 1e-4 mm at 16 k <= 4096 mm: below 2^25 (32-bit division below).
  const auto sl = static_cast<std::int32_t>(line_noise_model::sigma_lambda_e4(16 * k));
  return (32 * sl + 10000) / 20000;  // round(16 sl / 10^4)
}

std::uint32_t line_sigma_zeta_bam(std::int32_t k) noexcept {
  const std::int64_t sz = line_noise_model::sigma_zeta_e7(16 * k);  // sigma_zeta in 1e-7 deg, < 2^28
  // round(sz 2^32 / (360 10^7)) = round(sz 2^23 / 7031250): below 2^28.
  std::int32_t bam = 0;
  (void)div64_round(sz * (1 << 23), 7031250, &bam);
  return static_cast<std::uint32_t>(bam);
}

}  // namespace turf
