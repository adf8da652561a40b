// Internal: 2^-f for a fraction f in [0, 1), the kernel of exp_neg_q30 and
// of the likelihoods' table (tables.cpp: kExp2Table), constexpr so that the
// table is built from the very same arithmetic at compile time.
//
// 2^-f = 2^-1/2 * 2^-g with g = f - 1/2 in [-1/2, 1/2), and 2^-g = exp(-g ln 2)
// by Taylor to degree 8: truncation (ln2 / 2)^9 / 9! = 2e-10.
#ifndef TURF_CORE_EXP_KERNEL_HPP
#define TURF_CORE_EXP_KERNEL_HPP

#include <cstdint>

#include "series.hpp"
#include "turf/fixed.hpp"

namespace turf {
namespace exp_kernel {

constexpr auto kExp2Neg = series::taylor<9>(series::kInvSqrt2Q62, series::kLn2Q62, 0, 1, true);

// 2^-f in q30, in (2^29, 2^30], for f in q32 (f = f_q32 / 2^32).
constexpr std::uint32_t exp2_neg_fraction(std::uint32_t f_q32) noexcept {
  // g = f - 1/2 in q32: f offset by 2^31 (a wrap to int32, modulo 2^32 as
  // GCC and Clang define it; C++20 requires it).
  const auto g = static_cast<std::int32_t>(f_q32 ^ 0x80000000u);
  return static_cast<std::uint32_t>(series::horner_q30(kExp2Neg, g));
}

}  // namespace exp_kernel
}  // namespace turf

#endif  // TURF_CORE_EXP_KERNEL_HPP
