// Eq. 4.3.12-4.3.13 at kLineNoise's steps (tables.hpp): the sigmas the
// reset's draws use, computed exactly as tables.cpp computes the table.
#include <cstdint>

#include "turf/numerics.hpp"
#include "turf/tables.hpp"

namespace turf {

std::int32_t line_sigma_lambda_q4(std::int32_t k) noexcept {
  const std::int32_t l = 16 * k;                     // mm, <= 4096
  const std::int32_t sl = 2 * l * l - 869 * l + 196950;  // sigma_lambda in 1e-4 mm, < 2^25
  return (32 * sl + 10000) / 20000;                   // round(16 sl / 10^4)
}

std::uint32_t line_sigma_zeta_bam(std::int32_t k) noexcept {
  const std::int64_t l = 16 * k;
  const std::int64_t sz = 7 * l * l + 7000 * l + 33993000;  // sigma_zeta in 1e-7 deg, < 2^28
  // round(sz 2^32 / (360 10^7)) = round(sz 2^23 / 7031250): below 2^28.
  std::int32_t bam = 0;
  (void)div64_round(sz * (1 << 23), 7031250, &bam);
  return static_cast<std::uint32_t>(bam);
}

}  // namespace turf
