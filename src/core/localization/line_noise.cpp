// The angle part of the wall/line noise model, eq. 4.3.13, at a reading's
// distance (likelihood_kernel.hpp): computed once a reading from the
// equation's exact decimal coefficients (line_noise_model.hpp), with 32-bit
// divisors only (udiv64_32: no libgcc 64-bit division on the target).
#include <cstdint>

#include "likelihood_kernel.hpp"
#include "line_noise_model.hpp"
#include "turf/localization.hpp"
#include "turf/numerics.hpp"

namespace turf {
namespace likelihood {

namespace {

constexpr std::uint64_t kInvSqrt2 = kInvSqrt2Q30;  // in 64 bits for the products below

// 2^30 / sqrt 2 * 113 * 10^7 / 710, truncated (relative error 1e-15): the
// peak factor's numerator (2 pi ~ 710 / 113, 8.5e-8 relative).
constexpr std::uint64_t kPeakFactorNumerator = kInvSqrt2 * 113 * 10000000 / 710;

}  // namespace

ZetaNoise zeta_noise_at(mm_q4 lambda, uq16 zeta_sd_scale) noexcept {
  const auto l = static_cast<std::uint64_t>(lambda < 0 ? 0 : lambda > kLineNoiseLimit ? kLineNoiseLimit : lambda);
  const std::uint64_t scale = zeta_sd_scale < kQ16One ? kQ16One : zeta_sd_scale > 4 * kQ16One ? 4 * kQ16One : zeta_sd_scale;
  // The scaled sigma_zeta in 1e-7 deg, rounded (1.5e-8 of itself at most):
  // below 2^30 (eq. 4.3.13 below 2^28 to 4096 mm, the scale at most 4; the
  // product below 2^54).
  const auto sz = static_cast<std::uint32_t>((line_noise_model::sigma_zeta_e7_x256(l) * scale + (1u << 23)) >> 24);
  ZetaNoise z{};
  // 2^30 / (sqrt 2 * sigma_zeta * 2^20 / 360) per 2^-20 turn = (2^30 / sqrt
  // 2) * 3515625 / (sz * 2^10) (3.6e9 = 3515625 * 2^10), rounded: floor(q /
  // 2^10 + 1/2) of the quotient q by sz alone is the same (its fraction
  // cannot carry). Below 2^17 (sz at least eq. 4.3.13's).
  // Every quotient below fits 32 bits (udiv64_32, div64_round: no status to see).
  std::uint32_t q = 0;
  (void)udiv64_32(kInvSqrt2 * 3515625, sz, &q, nullptr);
  z.inv_zeta_q30 = (q + 512) >> 10;
  (void)udiv64_32((std::uint64_t{1} << 32) + z.inv_zeta_q30 - 1, z.inv_zeta_q30, &z.reach_zeta, nullptr);
  // peak = 2^31 / (2 pi sigma_lambda sigma_zeta) = inv_lambda * 32 sqrt 2 /
  // (2 pi sigma_zeta) (inv_lambda = 2^30 / (16 sqrt 2 sigma_lambda)), and
  // 2^24 * 32 sqrt 2 = 2^30 / sqrt 2: the factor in q24 is (2^30 / sqrt 2) *
  // 113 / (710 sigma_zeta), below 2^26: the peak below 2^24 as at the scale 1.
  std::int32_t factor = 0;  // round(), ties up: sz < 2^30 fits the divisor
  (void)div64_round(static_cast<std::int64_t>(kPeakFactorNumerator), static_cast<std::int32_t>(sz), &factor);
  z.peak_factor_q24 = static_cast<std::uint32_t>(factor);
  return z;
}

}  // namespace likelihood
}  // namespace turf
