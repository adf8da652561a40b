// Internal: the fixed-point Gaussian of the particle filter's likelihoods
// (localization.hpp), shared by the wall/line and the landmark readings.
//
// A reading's two coordinates enter as t = |difference| / (sqrt 2 sigma),
// each in q30 (the difference times a table's or a division's 1 / (sqrt 2
// sigma)); the exponent is e = t_1^2 + t_2^2 and the density peak * exp(-e).
// A coordinate with t >= 4 (e >= 16, 5.66 sd) contributes 0: exp(-16) is
// 1.1e-7 of the peak.
#ifndef TURF_CORE_LIKELIHOOD_KERNEL_HPP
#define TURF_CORE_LIKELIHOOD_KERNEL_HPP

#include <cstdint>

#include "turf/localization.hpp"
#include "turf/tables.hpp"

namespace turf {
namespace likelihood {

constexpr std::uint64_t kTLimitQ30 = std::uint64_t{4} << 30;  // t < 4
constexpr std::uint32_t kELimitQ16 = 16u << 16;              // e < 16
constexpr std::uint64_t kLog2eQ30 = 1549082005u;             // log2(e) * 2^30
constexpr std::uint32_t kInvSqrt2Q30 = 759250125u;           // 2^30 / sqrt 2, rounded

// exp(-e) in q30 for e in uq16 below 16: exp(-e) = 2^-y, y = e log2(e), from
// kExp2Table (2^-k/256) interpolated linearly over 16 bits of y's fraction;
// relative error < 1e-6.
inline std::uint32_t exp_neg(std::uint32_t e_q16) noexcept {
  const std::uint64_t y = (e_q16 * kLog2eQ30) >> 22;  // q24, < 23.1 * 2^24
  const auto n = static_cast<std::uint32_t>(y >> 24);
  const auto k = static_cast<std::uint32_t>(y >> 16) & (kExp2Steps - 1);
  const auto g = static_cast<std::uint32_t>(y) & 0xFFFFu;
  const std::uint32_t a = static_cast<std::uint32_t>(kExp2Table.v[k]);
  const std::uint32_t b = static_cast<std::uint32_t>(kExp2Table.v[k + 1]);
  const std::uint32_t v = a - static_cast<std::uint32_t>((std::uint64_t{a - b} * g) >> 16);  // in (2^29, 2^30]
  return n == 0 ? v : (v + (1u << (n - 1))) >> n;
}

// The squared t of a difference `d` (>= 0) and its 1 / (sqrt 2 sigma) in q30,
// in q16; false when t >= 4.
inline bool t_squared(std::uint32_t d, std::uint32_t inv_q30, std::uint32_t* out_q16) noexcept {
  const std::uint64_t t = std::uint64_t{d} * inv_q30;  // q30
  if (t >= kTLimitQ30) return false;
  const auto t14 = static_cast<std::uint32_t>(t >> 16);  // q14, < 2^16
  *out_q16 = (t14 * t14) >> 12;                          // q28 to q16, < 2^20
  return true;
}

// peak * exp(-(a + b)) for squared t's a, b in q16; 0 when a + b >= 16.
inline likelihood_q31 density(likelihood_q31 peak, std::uint32_t a_q16, std::uint32_t b_q16) noexcept {
  const std::uint32_t e = a_q16 + b_q16;  // < 2^21
  if (e >= kELimitQ16) return 0;
  return static_cast<likelihood_q31>((std::uint64_t{peak} * exp_neg(e)) >> 30);
}

// a + (b - a) f / 256, rounded down, for f < 256: kLineNoise between its
// 16 mm steps, and the reset's sigmas (line_sigma_at).
inline std::uint32_t interpolate(std::uint32_t a, std::uint32_t b, std::uint32_t f) noexcept {
  // Adjacent steps differ by less than 2^23 (tables.cpp, line_sigma.cpp), so
  // with f < 256 the product fits an int32.
  const auto step = static_cast<std::int32_t>(b - a);
  return a + static_cast<std::uint32_t>((step * static_cast<std::int32_t>(f)) >> 8);
}
// The kLineNoise entry of lambda_j >= 0's interval: reach_lambda_q4 is the
// interval's; the clamped last entry beyond 4096 mm.
inline const LineNoiseEntry& noise_entry(mm_q4 lambda_j) noexcept {
  const std::uint32_t k = static_cast<std::uint32_t>(lambda_j) >> kLineNoiseStepShift;
  return kLineNoise.e[k < kLineNoiseSteps ? k : kLineNoiseSteps];
}
// 1 / (sqrt 2 sigma_lambda) at lambda_j >= 0 (per 1/16 mm, q30), kLineNoise
// interpolated linearly between its 16 mm steps (clamped beyond 4096 mm).
inline std::uint32_t inv_lambda_at(mm_q4 lambda_j) noexcept {
  const auto l = static_cast<std::uint32_t>(lambda_j);
  const std::uint32_t k = l >> kLineNoiseStepShift;
  if (k >= kLineNoiseSteps) return kLineNoise.e[kLineNoiseSteps].inv_lambda_q30;
  return interpolate(kLineNoise.e[k].inv_lambda_q30, kLineNoise.e[k + 1].inv_lambda_q30,
                     l & ((1u << kLineNoiseStepShift) - 1));
}

// The angle part of the noise model (eq. 4.3.13) at a reading's lambda,
// clamped to [0, kLineNoiseLimit], times zeta_sd_scale (clamped to [1, 4];
// FilterParams::line_zeta_sd_scale) (line_noise.cpp): 1 / (sqrt 2 sigma_zeta)
// per 2^-20 turn in q30 (< 2^17), the least |zeta - zeta_j| whose t is 4
// (ceil(2^32 / it)), and the factor that makes a candidate's 1 / (sqrt 2
// sigma_lambda) its peak 1 / (2 pi sigma_lambda sigma_zeta): 32 sqrt 2 / (2
// pi sigma_zeta) in q24 (< 2^26).
struct ZetaNoise {
  std::uint32_t inv_zeta_q30;
  std::uint32_t reach_zeta;
  std::uint32_t peak_factor_q24;
};
ZetaNoise zeta_noise_at(mm_q4 lambda, uq16 zeta_sd_scale) noexcept;

// The peak of eq. 4.3.14 (likelihood_q31, < 2^24) from a candidate's
// interpolated 1 / (sqrt 2 sigma_lambda) (< 2^23) and the reading's factor.
inline likelihood_q31 peak_of(std::uint32_t inv_lambda_q30, const ZetaNoise& z) noexcept {
  return static_cast<likelihood_q31>((std::uint64_t{inv_lambda_q30} * z.peak_factor_q24 + (1u << 23)) >> 24);
}

// sigma_lambda (mm_q4) and sigma_zeta (binary angle units) at a distance,
// interpolated between the 16 mm steps of line_sigma_lambda_q4 and
// line_sigma_zeta_bam (clamped beyond 4096 mm): the noise drawn into samples
// from a reading.
struct LineSigma {
  std::int32_t lambda_q4;
  std::uint32_t zeta_bam;
};
inline LineSigma line_sigma_at(mm_q4 lambda) noexcept {
  const auto l = static_cast<std::uint32_t>(lambda < 0 ? 0 : lambda);
  const std::uint32_t k = l >> kLineNoiseStepShift;
  const auto a = static_cast<std::int32_t>(k < kLineNoiseSteps ? k : kLineNoiseSteps);
  const std::int32_t b = k < kLineNoiseSteps ? a + 1 : a;
  const std::uint32_t f = k < kLineNoiseSteps ? l & ((1u << kLineNoiseStepShift) - 1) : 0;
  return LineSigma{static_cast<std::int32_t>(interpolate(static_cast<std::uint32_t>(line_sigma_lambda_q4(a)),
                                                         static_cast<std::uint32_t>(line_sigma_lambda_q4(b)), f)),
                   interpolate(line_sigma_zeta_bam(a), line_sigma_zeta_bam(b), f)};
}

}  // namespace likelihood
}  // namespace turf

#endif  // TURF_CORE_LIKELIHOOD_KERNEL_HPP
