// A standard normal deviate by the inverse CDF (localization.hpp): one
// 32-bit output is a sign (bit 31), a bin of the half-distribution (bits
// 22..30: kGaussQuantiles, 512 bins of probability 1/1024) and a position in
// the bin (bits 6..21), between the bin's two quantiles linearly.
#include <cstdint>

#include "turf/localization.hpp"
#include "turf/tables.hpp"

namespace turf {

q12 gauss_q12(Rng* rng) noexcept {
  const std::uint32_t u = rng_next(rng);
  const std::uint32_t bin = (u >> 22) & (kGaussBins - 1);
  const auto f = static_cast<std::int32_t>((u >> 6) & 0xFFFFu);
  const std::int32_t a = kGaussQuantiles.q12[bin], b = kGaussQuantiles.q12[bin + 1];
  const q12 v = a + (((b - a) * f) >> 16);  // (b - a) < 2^11: the product fits 27 bits
  return (u >> 31) != 0 ? -v : v;
}

}  // namespace turf
