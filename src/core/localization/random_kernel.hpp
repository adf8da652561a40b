// Internal: the generator's step and the inverse-CDF Gaussian inline, for
// the loops that draw three deviates a particle (predict); rng_next and
// gauss_q12 are these (localization.hpp documents both).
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

}  // namespace random_kernel
}  // namespace turf

#endif  // TURF_CORE_RANDOM_KERNEL_HPP
