// The core's elementary functions against libm in double (differential
// tests over the grids of numerics_grid.hpp), their exact properties, and
// their statuses on bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>

#include "core/numerics/word_sum.hpp"
#include "eval/numerics_accuracy.hpp"
#include "reference/numerics_grid.hpp"
#include "turf/numerics.hpp"

namespace turf {
namespace {

// Prints the worst error (the figures of docs/numerics.md) and checks it.
void expect_accurate(const eval::Accuracy& a) {
  std::printf("  %-16s worst |error| %.3g %s over %llu points (at %s); promised <= %.3g, required <= %.3g\n",
              a.function.c_str(), a.worst, a.unit.c_str(), static_cast<unsigned long long>(a.points),
              a.worst_at.empty() ? "-" : a.worst_at.c_str(), a.promised, a.required);
  ASSERT_LE(a.promised, a.required) << "the documented bound must meet the requirement";
  EXPECT_LE(a.worst, a.promised) << a.function << " at " << a.worst_at;
  EXPECT_EQ(a.mismatches, 0u) << a.function;
  EXPECT_GT(a.points, 0u);
}

TEST(Numerics, SinMatchesLibm) { expect_accurate(eval::sin_accuracy()); }
TEST(Numerics, CosMatchesLibm) { expect_accurate(eval::cos_accuracy()); }
TEST(Numerics, SincosMatchesLibmAndSinCos) { expect_accurate(eval::sincos_accuracy()); }
TEST(Numerics, Atan2MatchesLibm) { expect_accurate(eval::atan2_accuracy()); }
TEST(Numerics, Isqrt32IsExactFloor) { expect_accurate(eval::isqrt32_accuracy()); }
TEST(Numerics, Isqrt64IsExactFloor) { expect_accurate(eval::isqrt64_accuracy()); }
TEST(Numerics, ExpNegMatchesLibm) { expect_accurate(eval::exp_neg_accuracy()); }
TEST(Numerics, Udiv64By32IsExact) { expect_accurate(eval::udiv64_32_accuracy()); }
TEST(Numerics, Div64RoundIsExactlyRounded) { expect_accurate(eval::div64_round_accuracy()); }
TEST(Numerics, DivRoundIsExactlyRounded) { expect_accurate(eval::div_round_accuracy()); }

// ---- sin / cos: exact identities of the octant reduction

TEST(SinCos, SymmetriesHoldBitForBit) {
  for (std::uint32_t i = 0; i < grid::kAnglePoints; i += 7) {
    const Angle a = grid::angle_point(i);
    ASSERT_EQ(sin_q30(-a), -sin_q30(a)) << a.bam;
    ASSERT_EQ(cos_q30(-a), cos_q30(a)) << a.bam;
    ASSERT_EQ(sin_q30(a + kAngleQuarterTurn), cos_q30(a)) << a.bam;
    ASSERT_EQ(sin_q30(kAngleHalfTurn - a), sin_q30(a)) << a.bam;
  }
}

TEST(SinCos, SincosEqualsSinAndCos) {
  for (std::uint32_t i = 0; i < grid::kAnglePoints; ++i) {
    const Angle a = grid::angle_point(i);
    const SinCos sc = sincos_q30(a);
    ASSERT_EQ(sc.sin, sin_q30(a)) << a.bam;
    ASSERT_EQ(sc.cos, cos_q30(a)) << a.bam;
  }
}

TEST(SinCos, ExactAtTheAxes) {
  EXPECT_EQ(sin_q30(Angle{0}), 0);
  EXPECT_EQ(cos_q30(Angle{0}), kQ30One);
  EXPECT_EQ(sin_q30(kAngleQuarterTurn), kQ30One);
  EXPECT_EQ(cos_q30(kAngleHalfTurn), -kQ30One);
  EXPECT_EQ(sin_q30(-kAngleQuarterTurn), -kQ30One);
}

TEST(SinCos, PythagoreanIdentity) {
  for (std::uint32_t i = 0; i < grid::kAnglePoints; i += 3) {
    const SinCos sc = sincos_q30(grid::angle_point(i));
    const double s = sc.sin / 1073741824.0, c = sc.cos / 1073741824.0;
    ASSERT_NEAR(s * s + c * c, 1.0, std::ldexp(1.0, -27)) << i;
  }
}

// ---- atan2

TEST(Atan2, ExactOnTheAxesAndDiagonals) {
  Angle a{123};
  ASSERT_EQ(atan2_angle(0, 5, &a), Status::ok);
  EXPECT_EQ(a.bam, 0u);
  ASSERT_EQ(atan2_angle(5, 0, &a), Status::ok);
  EXPECT_EQ(a, kAngleQuarterTurn);
  ASSERT_EQ(atan2_angle(0, -5, &a), Status::ok);
  EXPECT_EQ(a, kAngleHalfTurn);
  EXPECT_EQ(angle_to_deg_q16(a), 180 * 65536) << "the thesis's range is (-180, 180]";
  ASSERT_EQ(atan2_angle(-5, 0, &a), Status::ok);
  EXPECT_EQ(a, -kAngleQuarterTurn);
  ASSERT_EQ(atan2_angle(INT32_MIN, INT32_MIN, &a), Status::ok);
  EXPECT_NEAR(angle_to_deg_q16(a) / 65536.0, -135.0, 1e-6);
}

TEST(Atan2, InvertsSinCos) {
  for (std::uint32_t i = 0; i < grid::kAnglePoints; i += 5) {
    const Angle a = grid::angle_point(i);
    const SinCos sc = sincos_q30(a);
    Angle back{0};
    ASSERT_EQ(atan2_angle(sc.sin, sc.cos, &back), Status::ok);
    const std::int32_t diff = (back - a).signed_bam();
    ASSERT_LE(std::abs(diff), 16) << a.bam;  // 16 units = 1.3e-6 deg
  }
}

TEST(Atan2, RejectsTheOriginAndLeavesTheOutputAlone) {
  Angle a{0xDEADBEEFu};
  EXPECT_EQ(atan2_angle(0, 0, &a), Status::domain_error);
  EXPECT_EQ(a.bam, 0xDEADBEEFu);
  EXPECT_EQ(atan2_angle(1, 1, nullptr), Status::invalid_argument);
}

// ---- isqrt32

TEST(Isqrt32, RangeEnds) {
  EXPECT_EQ(isqrt32(0), 0u);
  EXPECT_EQ(isqrt32(1), 1u);
  EXPECT_EQ(isqrt32(3), 1u);
  EXPECT_EQ(isqrt32(4), 2u);
  EXPECT_EQ(isqrt32(0xFFFFFFFFu), 65535u);
  EXPECT_EQ(isqrt32(0xFFFE0001u), 65535u);  // 65535^2
  EXPECT_EQ(isqrt32(0xFFFE0000u), 65534u);
}

TEST(Isqrt64, RangeEnds) {
  EXPECT_EQ(isqrt64(0), 0u);
  EXPECT_EQ(isqrt64(~std::uint64_t{0}), 0xFFFFFFFFu);
  EXPECT_EQ(isqrt64(0xFFFFFFFE00000001ull), 0xFFFFFFFFu);  // (2^32 - 1)^2
  EXPECT_EQ(isqrt64(0xFFFFFFFE00000000ull), 0xFFFFFFFEu);
  EXPECT_EQ(isqrt64(std::uint64_t{1} << 60), 1u << 30);  // sqrt(1.0) in q30
}

// ---- exp(-x)

TEST(ExpNeg, EndsOfTheRange) {
  EXPECT_NEAR(exp_neg_q30(0), kQ30One, 1);
  EXPECT_EQ(exp_neg_q30(0xFFFFFFFFu), 0);
  EXPECT_EQ(exp_neg_q30(22u * 65536u), 0);  // exp(-22) < 2^-31
  EXPECT_GT(exp_neg_q30(20u * 65536u), 0);  // exp(-20) = 2.1e-9 = 2.2 units
}

TEST(ExpNeg, NeverIncreases) {
  q30 prev = exp_neg_q30(0);
  for (uq16 x = 1; x <= 24u * 65536u; ++x) {
    const q30 v = exp_neg_q30(x);
    ASSERT_LE(v, prev) << "x_uq16 " << x;
    prev = v;
  }
}

// ---- udiv64_32

TEST(Udiv64By32, StatusesAndUntouchedOutputs) {
  std::uint32_t q = 7, r = 9;
  EXPECT_EQ(udiv64_32(10, 0, &q, &r), Status::division_by_zero);
  EXPECT_EQ(udiv64_32(std::uint64_t{5} << 32, 5, &q, &r), Status::overflow);
  EXPECT_EQ(q, 7u);
  EXPECT_EQ(r, 9u);
  EXPECT_EQ(udiv64_32(10, 3, nullptr, &r), Status::invalid_argument);
  EXPECT_EQ(udiv64_32((std::uint64_t{5} << 32) - 1, 5, &q, nullptr), Status::ok);
  EXPECT_EQ(q, 0xFFFFFFFFu);
}

TEST(Udiv64By32, KnuthCorrectionCases) {
  // Divisors whose top half makes the first digit estimate too large.
  const std::uint64_t num = 0x7FFFFFFFFFFFFFFFull;
  std::uint32_t q = 0, r = 0;
  ASSERT_EQ(udiv64_32(num, 0x80000001u, &q, &r), Status::ok);
  EXPECT_EQ(std::uint64_t{q} * 0x80000001u + r, num);
  EXPECT_LT(r, 0x80000001u);
  ASSERT_EQ(udiv64_32(0xFFFFFFFEFFFFFFFFull, 0xFFFFFFFFu, &q, &r), Status::ok);
  EXPECT_EQ(q, 0xFFFFFFFFu);
  EXPECT_EQ(r, 0xFFFFFFFEu);
}

// ---- div_round

TEST(DivRound, TiesGoTowardPlusInfinity) {
  std::int32_t v = 0;
  ASSERT_EQ(div_round(1, 2, 0, &v), Status::ok);
  EXPECT_EQ(v, 1);
  ASSERT_EQ(div_round(-1, 2, 0, &v), Status::ok);
  EXPECT_EQ(v, 0);
  ASSERT_EQ(div_round(3, -2, 0, &v), Status::ok);
  EXPECT_EQ(v, -1);
  ASSERT_EQ(div_round(-5, 4, 0, &v), Status::ok);
  EXPECT_EQ(v, -1);
  ASSERT_EQ(div_round(1, 3, 30, &v), Status::ok);
  EXPECT_EQ(v, 357913941);  // round(2^30 / 3)
}

TEST(Div64Round, RangeEndsAndStatuses) {
  std::int32_t v = 42;
  ASSERT_EQ(div64_round(INT64_MIN / 4, INT32_MIN, &v), Status::ok);  // -2^61 / -2^31
  EXPECT_EQ(v, 1 << 30);
  EXPECT_EQ(div64_round(INT64_MIN / 2, INT32_MIN, &v), Status::overflow);  // 2^31
  ASSERT_EQ(div64_round(-3, 2, &v), Status::ok);
  EXPECT_EQ(v, -1);
  v = 42;
  EXPECT_EQ(div64_round(INT64_MIN, 1, &v), Status::overflow);
  EXPECT_EQ(div64_round(INT64_MAX, -1, &v), Status::overflow);
  EXPECT_EQ(div64_round(std::int64_t{1} << 31, 1, &v), Status::overflow);
  EXPECT_EQ(div64_round(1, 0, &v), Status::division_by_zero);
  EXPECT_EQ(div64_round(1, 1, nullptr), Status::invalid_argument);
  EXPECT_EQ(v, 42);
  ASSERT_EQ(div64_round(-(std::int64_t{1} << 31), 1, &v), Status::ok);
  EXPECT_EQ(v, INT32_MIN);
}

TEST(DivRound, RangeEndsAndStatuses) {
  std::int32_t v = 42;
  ASSERT_EQ(div_round(INT32_MIN, 1, 0, &v), Status::ok);
  EXPECT_EQ(v, INT32_MIN);
  ASSERT_EQ(div_round(INT32_MAX, 1, 0, &v), Status::ok);
  EXPECT_EQ(v, INT32_MAX);
  v = 42;
  EXPECT_EQ(div_round(INT32_MIN, -1, 0, &v), Status::overflow);
  EXPECT_EQ(div_round(1, 1, 31, &v), Status::overflow);  // 2^31
  EXPECT_EQ(div_round(-1, 1, 31, &v), Status::ok);
  EXPECT_EQ(v, INT32_MIN);
  v = 42;
  EXPECT_EQ(div_round(1, 0, 0, &v), Status::division_by_zero);
  EXPECT_EQ(div_round(1, 1, 32, &v), Status::invalid_argument);
  EXPECT_EQ(div_round(1, 1, -1, &v), Status::invalid_argument);
  EXPECT_EQ(div_round(1, 1, 0, nullptr), Status::invalid_argument);
  EXPECT_EQ(v, 42);
}

TEST(WordSum, IsTheSixtyFourBitSumSignedOrNot) {
  // Products of every sign and size, sums that cross zero and 2^32 both ways,
  // against int64 and uint64 sums (the SRL's weights, means and moments).
  std::uint64_t state = 0x9E3779B97F4A7C15ull;
  const auto next = [&state]() {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<std::uint32_t>(state >> 32);
  };
  for (int trial = 0; trial < 200; ++trial) {
    WordSum<std::int32_t> s;
    WordSum<std::uint32_t> u;
    std::int64_t s_plain = 0;
    std::uint64_t u_plain = 0;
    for (int k = 0; k < 400; ++k) {
      // |a b| < 2^51 (a position's 21 bits times a weight's 31): the sums
      // stay far inside int64, as WordSum requires.
      const auto a = static_cast<std::int32_t>(next()) >> (trial % 31), b = static_cast<std::int32_t>(next()) >> 11;
      s.add_product(a, b);
      s_plain += std::int64_t{a} * b;
      const std::uint32_t c = next() >> (trial % 32), d = next() >> 8;
      u.add_product(c, d);
      u.add(c);
      u_plain += std::uint64_t{c} * d + c;
    }
    EXPECT_EQ(static_cast<std::int64_t>(s.bits()), s_plain);
    EXPECT_EQ(u.bits(), u_plain);
  }
  WordSum<std::int32_t> back;  // below zero and back: -1 + 1
  back.add_product(-1, 1);
  EXPECT_EQ(back.bits(), 0xFFFFFFFFFFFFFFFFull);
  back.add_product(1, 1);
  EXPECT_EQ(back.bits(), 0u);
}

}  // namespace
}  // namespace turf
