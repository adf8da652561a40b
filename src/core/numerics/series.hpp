// Internal: compile-time construction of the polynomial coefficients used by
// the elementary functions. Everything here runs in the compiler (constexpr
// variables only), so its 64x64-bit arithmetic never reaches the target.
//
// The mathematical constants are given once, in q62, correctly rounded
// (computed with 60 decimal digits); each coefficient is then derived from
// them by exact integer recurrences and rounded once to q30.
#ifndef TURF_CORE_SERIES_HPP
#define TURF_CORE_SERIES_HPP

#include <cstdint>

#include "turf/fixed.hpp"

namespace turf {
namespace series {

constexpr std::uint64_t kOneQ62 = std::uint64_t{1} << 62;
constexpr std::uint64_t kPiOver4Q62 = 3622009729038561421u;     // pi / 4
constexpr std::uint64_t kPiOver2Q62 = 2 * kPiOver4Q62;            // pi / 2 (twice pi/4: no new rounding)
constexpr std::uint64_t kTwoOverPiQ62 = 2935890503282001226u;   // 2 / pi
constexpr std::uint64_t kLn2Q62 = 3196577161300663915u;         // ln 2
constexpr std::uint64_t kInvSqrt2Q62 = 3260954456333195553u;    // 1 / sqrt 2

// (a * b) / 2^62 for q62 operands, truncated: the high part of the 128-bit
// product assembled from 32-bit limbs (portable to any compiler's constexpr).
constexpr std::uint64_t mul_q62(std::uint64_t a, std::uint64_t b) {
  const std::uint64_t a_lo = a & 0xFFFFFFFFu, a_hi = a >> 32;
  const std::uint64_t b_lo = b & 0xFFFFFFFFu, b_hi = b >> 32;
  const std::uint64_t lo_lo = a_lo * b_lo;
  const std::uint64_t mid = a_hi * b_lo + (lo_lo >> 32);  // < 2^64
  const std::uint64_t mid2 = (mid & 0xFFFFFFFFu) + a_lo * b_hi;  // < 2^64
  const std::uint64_t high = a_hi * b_hi + (mid >> 32) + (mid2 >> 32);
  const std::uint64_t low = (mid2 << 32) | (lo_lo & 0xFFFFFFFFu);
  return (high << 2) | (low >> 62);
}

// A q62 value (< 2) rounded to q30, with a sign.
constexpr q30 to_q30(std::uint64_t v_q62, bool negative) {
  const auto v = static_cast<std::int32_t>((v_q62 + (std::uint64_t{1} << 31)) >> 32);
  return negative ? -v : v;
}

template <int N>
struct Coefficients {
  q30 c[N];
};

// c[k] = scale * (+-x)^(first + step*k) / (first + step*k)!, the signs
// alternating from + when `alternate`: the Taylor coefficients of
// scale * sin, cos or exp, by the recurrence t_n = t_(n-1) * x / n in q62.
template <int N>
constexpr Coefficients<N> taylor(std::uint64_t scale_q62, std::uint64_t x_q62, int first, int step,
                                 bool alternate) {
  Coefficients<N> out{};
  std::uint64_t term = scale_q62;  // scale * x^n / n!, n = 0
  int n = 0;
  for (int k = 0; k < N; ++k) {
    const int target = first + step * k;
    for (; n < target; ++n) term = mul_q62(term, x_q62) / static_cast<std::uint64_t>(n + 1);
    out.c[k] = to_q30(term, alternate && (k % 2 == 1));
  }
  return out;
}

// c[k] = (-1)^k * scale / (2k + 1): the arctangent series, scaled.
template <int N>
constexpr Coefficients<N> arctan_series(std::uint64_t scale_q62) {
  Coefficients<N> out{};
  for (int k = 0; k < N; ++k) {
    out.c[k] = to_q30(scale_q62 / static_cast<std::uint64_t>(2 * k + 1), k % 2 == 1);
  }
  return out;
}

// hi(a * b) = floor(a * b / 2^32): one MULT and one MFHI on the target. With
// b a fraction in q32 (b = beta * 2^32, |beta| < 1/2 for a signed b), the
// result keeps a's format: a * beta, truncated toward -infinity.
constexpr std::int32_t mul_hi(std::int32_t a, std::int32_t b) noexcept {
  return static_cast<std::int32_t>((std::int64_t{a} * b) >> 32);
}
constexpr std::uint32_t mul_hi_u(std::uint32_t a, std::uint32_t b) noexcept {
  return static_cast<std::uint32_t>((std::uint64_t{a} * b) >> 32);
}

// p(w) = c[0] + c[1] w + ... + c[N-1] w^(N-1) by Horner's rule, c in q30 and
// w in q32 (|w| < 1/2): each step is c[k] + hi(acc * w), a MULT, an MFHI
// and an ADDU. Unrolled at compile time, so the coefficients are immediates.
template <int N, int K = 0>
constexpr q30 horner_q30(const Coefficients<N>& p, std::int32_t w_q32) noexcept {
  if constexpr (K == N - 1) {
    return p.c[K];
  } else {
    return p.c[K] + mul_hi(horner_q30<N, K + 1>(p, w_q32), w_q32);
  }
}

// The same for an alternating series (c[0] > 0, signs alternating, every
// partial Horner sum positive, as for sin and cos on one octant):
//   p(w) = |c0| - w (|c1| - w (|c2| - ...)),
// all in unsigned arithmetic with w in q32 (0 <= w < 1). Unsigned MULTU keeps
// GCC from the two-multiply signed-by-unsigned expansion it picks for a
// signed accumulator times a provably non-negative w.
template <int N, int K = 0>
constexpr std::uint32_t horner_alternating_q30(const Coefficients<N>& p, std::uint32_t w_q32) noexcept {
  const auto magnitude = static_cast<std::uint32_t>(p.c[K] < 0 ? -p.c[K] : p.c[K]);
  if constexpr (K == N - 1) {
    return magnitude;
  } else {
    return magnitude - mul_hi_u(horner_alternating_q30<N, K + 1>(p, w_q32), w_q32);
  }
}

template <int N>
constexpr bool alternates_from_positive(const Coefficients<N>& p) {
  for (int k = 0; k < N; ++k) {
    if ((p.c[k] > 0) != (k % 2 == 0)) return false;
  }
  return true;
}

}  // namespace series
}  // namespace turf

#endif  // TURF_CORE_SERIES_HPP
