// Internal: the generator's step, the inverse-CDF Gaussian and predict's
// three coarse deviates inline, for the loops that draw them a particle;
// rng_next, gauss_q12 and step_noise are these (localization.hpp documents
// all three).
#ifndef TURF_CORE_RANDOM_KERNEL_HPP
#define TURF_CORE_RANDOM_KERNEL_HPP

#include <cstdint>

#include "turf/localization.hpp"
#include "turf/tables.hpp"

namespace turf {
namespace random_kernel {

constexpr std::uint32_t rotl(std::uint32_t x, int k) noexcept { return (x << k) | (x >> (32 - k)); }

// xoshiro128++ 1.0 (D. Blackman, S. Vigna, 2019, public domain).
inline std::uint32_t next(Rng* rng) noexcept {
  std::uint32_t* s = rng->s;
  const std::uint32_t result = rotl(s[0] + s[3], 7) + s[0];
  const std::uint32_t t = s[1] << 9;
  s[2] ^= s[0];
  s[3] ^= s[1];
  s[1] ^= s[2];
  s[0] ^= s[3];
  s[2] ^= t;
  s[3] = rotl(s[3], 11);
  return result;
}

// One 32-bit output is a sign (bit 31), a bin of the half-distribution (bits
// 22..30: kGaussQuantiles, 512 bins of probability 1/1024) and a position in
// the bin (bits 6..21), between the bin's two quantiles linearly.
inline q12 gauss(Rng* rng) noexcept {
  const std::uint32_t u = next(rng);
  const std::uint32_t bin = (u >> 22) & (kGaussBins - 1);
  const auto f = static_cast<std::int32_t>((u >> 6) & 0xFFFFu);
  const std::int32_t a = kGaussQuantiles.q12[bin], b = kGaussQuantiles.q12[bin + 1];
  const q12 v = a + (((b - a) * f) >> 16);  // (b - a) < 2^11: the product fits 27 bits
  return (u >> 31) != 0 ? -v : v;
}

// A 10-bit field (bit 9 the sign, bits 0..8 a bin of kGaussQuantiles) as
// the bin's midpoint, rounded half up: the variance is 0.9991 as gauss's.
inline q12 coarse_gauss(std::uint32_t field) noexcept {
  const std::uint32_t bin = field & (kGaussBins - 1);
  const q12 v = (kGaussQuantiles.q12[bin] + kGaussQuantiles.q12[bin + 1] + 1) >> 1;
  return (field & kGaussBins) != 0 ? -v : v;
}

// One output's bits 22..31, 12..21 and 2..11 as n_x, n_y, n_theta.
inline StepNoise step_noise(Rng* rng) noexcept {
  const std::uint32_t u = next(rng);
  return StepNoise{coarse_gauss(u >> 22), coarse_gauss(u >> 12), coarse_gauss(u >> 2)};
}

}  // namespace random_kernel
}  // namespace turf

#endif  // TURF_CORE_RANDOM_KERNEL_HPP
