#include <cstdint>

#include "isqrt_kernel.hpp"
#include "turf/numerics.hpp"

namespace turf {

// floor(sqrt(n)). Above 32 bits, with n = 2^(2k) m + low (m < 2^32) and r =
// isqrt32(m): (2^k r)^2 <= n < (2^k (r + 1))^2, so the root is 2^k r plus a
// k-bit number, found bit by bit (each (s + b)^2 < 2^64: s + b < 2^32). All
// in 32-bit digits and k squarings: about half the digit-by-digit cycles in
// 64 bits (the particle filter takes one a sample for a landmark distance).
std::uint32_t isqrt64(std::uint64_t n) noexcept {
  const auto high = static_cast<std::uint32_t>(n >> 32);
  if (high == 0) {
    const auto low = static_cast<std::uint32_t>(n);
    return low == 0 ? 0 : detail::isqrt_digits(low, std::uint32_t{1} << ((31 - clz32(low)) & ~1));
  }
  const int k = (32 - clz32(high) + 1) >> 1;  // n >> 2k < 2^32
  const auto m = static_cast<std::uint32_t>(n >> (2 * k));
  std::uint32_t s = detail::isqrt_digits(m, std::uint32_t{1} << ((31 - clz32(m)) & ~1)) << k;
  for (std::uint32_t b = std::uint32_t{1} << (k - 1); b != 0; b >>= 1) {
    const std::uint64_t t = s + b;
    if (t * t <= n) s += b;
  }
  return s;
}

}  // namespace turf
