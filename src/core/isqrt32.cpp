#include <cstdint>

#include "turf/numerics.hpp"

namespace turf {

// Digit-by-digit square root in base 4 (no multiply, no divide): each step
// decides one bit of the root, from the highest set 2-bit pair of n down.
std::uint32_t isqrt32(std::uint32_t n) noexcept {
  if (n == 0) return 0;
  std::uint32_t bit = 1u << ((31 - clz32(n)) & ~1);  // highest power of 4 <= n
  std::uint32_t root = 0;
  while (bit != 0) {
    if (n >= root + bit) {
      n -= root + bit;
      root = (root >> 1) + bit;
    } else {
      root >>= 1;
    }
    bit >>= 2;
  }
  return root;
}

}  // namespace turf
