#include <cstdint>

#include "series.hpp"
#include "turf/numerics.hpp"

namespace turf {

namespace {

// exp(-x) = 2^-y with y = x log2(e) = n + f, n integer, 0 <= f < 1. Then
// 2^-f = 2^-1/2 * 2^-g with g = f - 1/2 in [-1/2, 1/2), and 2^-g = exp(-g ln 2)
// by Taylor to degree 8: truncation (ln2 / 2)^9 / 9! = 2e-10.
constexpr auto kExp2Neg = series::taylor<9>(series::kInvSqrt2Q62, series::kLn2Q62, 0, 1, true);
constexpr std::uint64_t kLog2eUq31 = 3098164009u;  // log2(e) * 2^31, < 2^32

}  // namespace

q30 exp_neg_q30(uq16 x) noexcept {
  const std::uint64_t y = x * kLog2eUq31;  // q47; < 2^32 * 2^31.53 < 2^64
  const auto n = static_cast<std::uint32_t>(y >> 47);
  if (n > 31) return 0;  // exp(-x) < 2^-32: below half a q30 unit
  // g = f - 1/2 in q32: the 32 bits below the binary point, offset by 2^31
  // (a wrap to int32, modulo 2^32 as GCC and Clang define it; C++20 requires it).
  const auto g = static_cast<std::int32_t>(static_cast<std::uint32_t>(y >> 15) ^ 0x80000000u);
  const auto p = static_cast<std::uint32_t>(series::horner_q30(kExp2Neg, g));
  if (n == 0) return static_cast<q30>(p);           // p = 2^-f in (2^29, 2^30]
  return static_cast<q30>((p + (1u << (n - 1))) >> n);  // round(p / 2^n), half up
}

}  // namespace turf
