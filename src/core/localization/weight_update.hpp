// Internal: eq. 4.2.1 over the filter, w_i <- w_i L_i, from the likelihoods a
// weigh step put in the workspace, rescaled so that the weights keep 31 bits
// (their sum in [2^30 - kParticleCount, 2^31): each product shifted down loses
// its fraction); and the weighted mean likelihood Lenser's reset reads.
#ifndef TURF_CORE_WEIGHT_UPDATE_HPP
#define TURF_CORE_WEIGHT_UPDATE_HPP

#include <cstdint>

#include "core/numerics/bits.hpp"
#include "core/numerics/word_sum.hpp"
#include "turf/localization.hpp"
#include "turf/numerics.hpp"

namespace turf {
namespace weight_update {

// The sum of the weights (each < 2^32: the sum fits 41 bits); weight_sum.cpp.
std::uint64_t weight_sum(const ParticleFilter& f) noexcept;

inline void apply(const likelihood_q31* likelihood, likelihood_q31 best, ParticleFilter* f, WeighResult* out) noexcept {
  // Bring the weights' sum W below 2^32 (every step keeps it <= 2^31; a
  // caller's own weights may not): then sum w_i L_i <= W max L < 2^56.
  std::uint64_t w_total = weight_sum(*f);
  if (w_total > 0xFFFFFFFFu) {
    const int shift = bits::highest_bit64(w_total) - 31;
    for (Particle& p : f->particles) p.weight >>= shift;
    w_total = weight_sum(*f);
  }
  WordSum<std::uint32_t> sum;
  std::int32_t nonzero = 0;
  for (int i = 0; i < kParticleCount; ++i) {
    const std::uint32_t w = f->particles[i].weight, l = likelihood[i];
    sum.add_product(w, l);
    nonzero += w != 0 && l != 0 ? 1 : 0;
  }
  const std::uint64_t total = sum.bits();
  out->best = best;
  out->nonzero = nonzero;
  out->mean = 0;
  if (total == 0) return;  // the weights stay: the reset decides
  std::uint32_t mean = 0;
  udiv64_32(total, static_cast<std::uint32_t>(w_total), &mean, nullptr);  // < max L < 2^24
  out->mean = mean;
  // Scale the products so that their sum has its top bit at 2^30. Each
  // product is at most the sum, so a product shifted down keeps 31 bits and
  // comes from its two words by 32-bit shifts (1 .. 25 places: the sum is
  // below 2^56), and one shifted up was below 2^31 already.
  const int top = bits::highest_bit64(total);
  if (top > 30) {
    const int down = top - 30;
    for (int i = 0; i < kParticleCount; ++i) {
      const std::uint64_t v = std::uint64_t{f->particles[i].weight} * likelihood[i];
      f->particles[i].weight = static_cast<weight_q31>(static_cast<std::uint32_t>(v) >> down |
                                                       static_cast<std::uint32_t>(v >> 32) << (32 - down));
    }
  } else {
    const int up = 30 - top;
    for (int i = 0; i < kParticleCount; ++i) {
      f->particles[i].weight = static_cast<weight_q31>((f->particles[i].weight * likelihood[i]) << up);
    }
  }
}

}  // namespace weight_update
}  // namespace turf

#endif  // TURF_CORE_WEIGHT_UPDATE_HPP
