// Re-placement (thesis sec. 4.2): systematic (low-variance) resampling. With
// W the weights' sum and C_i the cumulative sums, the k-th new sample is the
// first particle i with N C_i > r + k W, for one r uniform in [0, W): N
// equally spaced pointers, all in integers (N C_i < 2^41). A particle of
// weight w is copied floor or ceil of N w / W times.
#include <cstdint>

#include "core/numerics/bits.hpp"
#include "core/numerics/word_sum.hpp"
#include "turf/localization.hpp"
#include "turf/numerics.hpp"
#include "weight_update.hpp"

namespace turf {

Status replace_particles(ParticleFilter* filter, FilterWorkspace* workspace) noexcept {
  if (filter == nullptr || workspace == nullptr) return Status::invalid_argument;
  std::uint64_t total = weight_update::weight_sum(*filter);
  if (total == 0) return Status::domain_error;
  // A caller's weights may sum to 2^32 or more: then compare them shifted.
  const int shift = total > 0xFFFFFFFFu ? bits::highest_bit64(total) - 31 : 0;
  if (shift > 0) {
    total = 0;
    for (const Particle& p : filter->particles) total += p.weight >> shift;
  }
  const std::uint64_t n = kParticleCount;
  std::uint64_t pointer = (std::uint64_t{rng_next(&filter->rng)} * total) >> 32;  // r in [0, W)
  int i = 0;
  std::uint64_t cumulative = n * (filter->particles[0].weight >> shift);
  for (int k = 0; k < kParticleCount; ++k, pointer += total) {
    // pointer < N W = N C_(N-1): the walk stops at a particle (i < N).
    while (cumulative <= pointer && i + 1 < kParticleCount) cumulative += n * (filter->particles[++i].weight >> shift);
    workspace->poses[k] = filter->particles[i].pose;
  }
  constexpr weight_q31 kEqualWeight = kWeightTotal / kParticleCount;
  for (int k = 0; k < kParticleCount; ++k) {
    filter->particles[k].pose = workspace->poses[k];
    filter->particles[k].weight = kEqualWeight;
  }
  return Status::ok;
}

std::int32_t effective_sample_size(const ParticleFilter& filter) noexcept {
  // w >> 16 < 2^16 for every weight: the sum < 2^25, its square < 2^50, the
  // squares' sum < 400 * 2^32; one division.
  std::uint32_t sum = 0;
  WordSum<std::uint32_t> sum_of_squares;
  for (const Particle& p : filter.particles) {
    const std::uint32_t w = p.weight >> 16;
    sum += w;
    sum_of_squares.add(w * w);
  }
  const std::uint64_t squares = sum_of_squares.bits();
  if (squares == 0) return 0;
  // ESS <= N: the quotient fits; udiv64_32 needs a 32-bit divisor.
  int shift = 0;
  while ((squares >> shift) > 0xFFFFFFFFu) ++shift;
  std::uint32_t ess = 0;
  udiv64_32((std::uint64_t{sum} * sum) >> shift, static_cast<std::uint32_t>(squares >> shift), &ess, nullptr);
  return static_cast<std::int32_t>(ess);
}

bool needs_replacement(const ParticleFilter& filter) noexcept {
  const std::uint32_t share = filter.params.replace_below_ess;
  if (share >= kQ16One) return true;
  const auto below = static_cast<std::int32_t>((share * kParticleCount) >> 16);
  return effective_sample_size(filter) < below;
}

}  // namespace turf
