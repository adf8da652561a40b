#include <cstdint>

#include "turf/numerics.hpp"

namespace turf {

Status div_round(std::int32_t num, std::int32_t den, int frac_bits, std::int32_t* out) noexcept {
  if (frac_bits < 0 || frac_bits > 31) return Status::invalid_argument;
  // |num| * 2^frac_bits <= 2^62: exact in 64 bits.
  return div64_round(std::int64_t{num} * (std::int64_t{1} << frac_bits), den, out);
}

}  // namespace turf
