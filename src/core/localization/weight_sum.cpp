// The sum of the filter's weights (weight_update.hpp), out of line: every
// stage that weighs, normalizes, re-places or estimates calls it once or twice.
#include <cstdint>

#include "core/numerics/word_sum.hpp"
#include "weight_update.hpp"

namespace turf {
namespace weight_update {

// Four weights a turn, as two words (word_sum.hpp).
std::uint64_t weight_sum(const ParticleFilter& f) noexcept {
  static_assert(kParticleCount % 4 == 0, "four weights a turn");
  WordSum<std::uint32_t> sum;
  for (int i = 0; i < kParticleCount; i += 4) {
    sum.add(f.particles[i].weight), sum.add(f.particles[i + 1].weight);
    sum.add(f.particles[i + 2].weight), sum.add(f.particles[i + 3].weight);
  }
  return sum.bits();
}

}  // namespace weight_update
}  // namespace turf
