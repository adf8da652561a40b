#include <cstdint>

#include "exp_kernel.hpp"
#include "turf/numerics.hpp"

namespace turf {

namespace {

// exp(-x) = 2^-y with y = x log2(e) = n + f, n integer, 0 <= f < 1; 2^-f by
// exp_kernel.hpp.
constexpr std::uint64_t kLog2eUq31 = 3098164009u;  // log2(e) * 2^31, < 2^32

}  // namespace

q30 exp_neg_q30(uq16 x) noexcept {
  const std::uint64_t y = x * kLog2eUq31;  // q47; < 2^32 * 2^31.53 < 2^64
  const auto n = static_cast<std::uint32_t>(y >> 47);
  if (n > 31) return 0;  // exp(-x) < 2^-32: below half a q30 unit
  const std::uint32_t p = exp_kernel::exp2_neg_fraction(static_cast<std::uint32_t>(y >> 15));  // 2^-f in (2^29, 2^30]
  if (n == 0) return static_cast<q30>(p);
  return static_cast<q30>((p + (1u << (n - 1))) >> n);  // round(p / 2^n), half up
}

}  // namespace turf
