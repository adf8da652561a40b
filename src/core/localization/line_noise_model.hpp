// Internal: eq. 4.3.12-4.3.13 with the printed coefficients as exact
// integers, lambda in whole mm: sigma_lambda in 1e-4 mm, sigma_zeta in 1e-7
// deg. kLineNoise is computed from the first (tables.cpp), the reset's
// sigmas from both (line_sigma.cpp), and the likelihood's sigma_zeta at a read
// lambda in 1/16 mm from the second (line_noise.cpp).
#ifndef TURF_CORE_LINE_NOISE_MODEL_HPP
#define TURF_CORE_LINE_NOISE_MODEL_HPP

#include <cstdint>

namespace turf {
namespace line_noise_model {

constexpr std::int64_t sigma_lambda_e4(std::int64_t l) noexcept { return 2 * l * l - 869 * l + 196950; }
constexpr std::int64_t sigma_zeta_e7(std::int64_t l) noexcept { return 7 * l * l + 7000 * l + 33993000; }
// 256 sigma_zeta_e7(L / 16) for L in 1/16 mm, 0 <= L <= 2^16: below 2^36.
constexpr std::uint64_t sigma_zeta_e7_x256(std::uint64_t L) noexcept { return 7 * L * L + 112000 * L + 8702208000; }

}  // namespace line_noise_model
}  // namespace turf

#endif  // TURF_CORE_LINE_NOISE_MODEL_HPP
