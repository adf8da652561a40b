#include <cstdint>

#include "isqrt_kernel.hpp"
#include "turf/numerics.hpp"

namespace turf {

std::uint32_t isqrt32(std::uint32_t n) noexcept {
  if (n == 0) return 0;
  return detail::isqrt_digits(n, std::uint32_t{1} << ((31 - clz32(n)) & ~1));
}

}  // namespace turf
