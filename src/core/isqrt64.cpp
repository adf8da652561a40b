#include <cstdint>

#include "isqrt_kernel.hpp"
#include "turf/numerics.hpp"

namespace turf {

// Used where a q30 square root is needed (sqrt(v_q30 * 2^30) = sqrt(v) in
// q30), a few times per camera transform, not in a per-pixel loop.
std::uint32_t isqrt64(std::uint64_t n) noexcept {
  if (n == 0) return 0;
  const auto high = static_cast<std::uint32_t>(n >> 32);
  const int top_bit = high != 0 ? 63 - clz32(high) : 31 - clz32(static_cast<std::uint32_t>(n));
  return static_cast<std::uint32_t>(detail::isqrt_digits(n, std::uint64_t{1} << (top_bit & ~1)));
}

}  // namespace turf
