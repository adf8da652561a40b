#include <cstdint>

#include "turf/numerics.hpp"

namespace turf {

// isqrt32's digit-by-digit method on 64 bits, one bit of the root per step.
// Used where a q30 square root is needed (sqrt(v_q30 * 2^30) = sqrt(v) in
// q30), a few times per camera transform, not in a per-pixel loop.
std::uint32_t isqrt64(std::uint64_t n) noexcept {
  if (n == 0) return 0;
  const auto high = static_cast<std::uint32_t>(n >> 32);
  const int top_bit = high != 0 ? 63 - clz32(high) : 31 - clz32(static_cast<std::uint32_t>(n));
  std::uint64_t bit = std::uint64_t{1} << (top_bit & ~1);  // highest power of 4 <= n
  std::uint64_t root = 0;
  while (bit != 0) {
    if (n >= root + bit) {
      n -= root + bit;
      root = (root >> 1) + bit;
    } else {
      root >>= 1;
    }
    bit >>= 2;
  }
  return static_cast<std::uint32_t>(root);
}

}  // namespace turf
