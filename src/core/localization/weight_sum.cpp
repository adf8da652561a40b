// The sum of the filter's weights (weight_update.hpp), out of line: every
// stage that weighs, normalizes, re-places or estimates calls it once or twice.
#include <cstdint>

#include "weight_update.hpp"

namespace turf {
namespace weight_update {

// As its low word and the carries out of it, four weights a turn: a 64-bit
// sum moves its register pairs at every add on the target (twice the
// instructions).
std::uint64_t weight_sum(const ParticleFilter& f) noexcept {
  static_assert(kParticleCount % 4 == 0, "four weights a turn");
  std::uint32_t low = 0, carries = 0;
  for (int i = 0; i < kParticleCount; i += 4) {
    const std::uint32_t a = f.particles[i].weight, b = f.particles[i + 1].weight, c = f.particles[i + 2].weight,
                        d = f.particles[i + 3].weight;
    low += a, carries += low < a ? 1u : 0u;
    low += b, carries += low < b ? 1u : 0u;
    low += c, carries += low < c ? 1u : 0u;
    low += d, carries += low < d ? 1u : 0u;
  }
  return std::uint64_t{carries} << 32 | low;
}

}  // namespace weight_update
}  // namespace turf
