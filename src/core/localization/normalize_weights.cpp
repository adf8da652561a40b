// Eq. 4.2.2: the weights scaled to sum to kWeightTotal, with one division for
// the whole filter (a reciprocal) and a multiply a particle.
#include <cstdint>

#include "core/numerics/bits.hpp"
#include "turf/localization.hpp"
#include "turf/numerics.hpp"
#include "weight_update.hpp"

namespace turf {

Status normalize_weights(ParticleFilter* filter) noexcept {
  if (filter == nullptr) return Status::invalid_argument;
  std::uint64_t total = weight_update::weight_sum(*filter);
  if (total == 0) return Status::domain_error;
  // Bring the sum into [2^30, 2^31): right for a larger sum (the low bits
  // go), left for a smaller one (each weight <= the sum: no overflow).
  const int top = bits::highest_bit64(total);
  if (top != 30) {  // a weigh step leaves the sum there (weight_update::apply): nothing to shift
    for (Particle& p : filter->particles) p.weight = top > 30 ? p.weight >> (top - 30) : p.weight << (30 - top);
    total = weight_update::weight_sum(*filter);
  }
  // R = floor(2^61 / W) in [2^30, 2^31]; w R / 2^30 ~ w 2^31 / W, from below.
  std::uint32_t reciprocal = 0;
  udiv64_32(std::uint64_t{1} << 61, static_cast<std::uint32_t>(total), &reciprocal, nullptr);
  for (Particle& p : filter->particles) {
    p.weight = static_cast<weight_q31>((std::uint64_t{p.weight} * reciprocal) >> 30);
  }
  return Status::ok;
}

}  // namespace turf
