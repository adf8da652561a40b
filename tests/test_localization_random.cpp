// Sensor Resetting Localization (include/turf/localization.hpp): the
// generator and its uniform and Gaussian draws.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>

#include "localization_fixtures.hpp"
#include "turf/localization.hpp"
#include "turf/tables.hpp"

namespace turf {
namespace {

// ------------------------------------------------------------------ randomness

TEST(Localization, GeneratorIsXoshiro128PlusPlus) {
  Rng r{{1, 2, 3, 4}};
  // The reference implementation's first outputs from the state {1, 2, 3, 4}.
  const std::uint32_t expected[] = {0x281u, 0x180387u, 0xc0183387u, 0xd1ae3b02u, 0x31e2310au, 0xfd275ab0u};
  for (std::uint32_t e : expected) EXPECT_EQ(rng_next(&r), e);
}

TEST(Localization, SeedsAreReproducibleAndNeverAllZero) {
  Rng a{}, b{}, c{};
  rng_seed(7, &a);
  rng_seed(7, &b);
  rng_seed(8, &c);
  EXPECT_EQ(std::memcmp(&a, &b, sizeof a), 0);
  EXPECT_NE(std::memcmp(&a, &c, sizeof a), 0);
  Rng z{};
  rng_seed(0, &z);
  EXPECT_NE(z.s[0] | z.s[1] | z.s[2] | z.s[3], 0u);
}

TEST(Localization, BelowIsInRangeAndRoughlyUniform) {
  Rng r{};
  rng_seed(3, &r);
  int counts[11] = {};
  for (int i = 0; i < 110000; ++i) {
    const std::uint32_t v = rng_below(&r, 11);
    ASSERT_LT(v, 11u);
    ++counts[v];
  }
  for (int c : counts) EXPECT_NEAR(c, 10000, 400);  // 4 sd of a binomial
  EXPECT_EQ(rng_below(&r, 0), 0u);
}

TEST(Localization, GaussianHasTheTablesMoments) {
  Rng r{};
  rng_seed(11, &r);
  double sum = 0, sum2 = 0, sum4 = 0;
  int beyond1 = 0;
  constexpr int kDraws = 400000;
  for (int i = 0; i < kDraws; ++i) {
    const q12 v = gauss_q12(&r);
    ASSERT_LE(std::abs(v), kGaussQuantiles.q12[kGaussBins]);
    const double x = v / 4096.0;
    sum += x;
    sum2 += x * x;
    sum4 += x * x * x * x;
    beyond1 += std::fabs(x) > 1.0 ? 1 : 0;
  }
  const double mean = sum / kDraws, var = sum2 / kDraws - mean * mean;
  EXPECT_NEAR(mean, 0.0, 0.006);   // 4 sd of the sample mean
  EXPECT_NEAR(var, 0.9991, 0.009);  // the table's variance (docs/localization.md)
  EXPECT_NEAR(sum4 / kDraws, 3.0, 0.08);  // a normal's kurtosis: 3
  EXPECT_NEAR(static_cast<double>(beyond1) / kDraws, 0.3173, 0.003);
}

}  // namespace
}  // namespace turf
