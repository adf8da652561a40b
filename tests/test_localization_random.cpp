// Sensor Resetting Localization (include/turf/localization.hpp): the
// generator and its uniform and Gaussian draws, and predict's gait noise.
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

// The moments of 400,000 deviates from `draw` (q12, each within `bound`)
// against the normal's, with the tables' variance 0.9991 (docs/localization.md).
template <typename Draw>
void expect_table_moments(Draw draw, q12 bound) {
  double sum = 0, sum2 = 0, sum4 = 0;
  int beyond1 = 0;
  constexpr int kDraws = 400000;
  for (int i = 0; i < kDraws; ++i) {
    const q12 v = draw();
    ASSERT_LE(std::abs(v), bound);
    const double x = v / 4096.0;
    sum += x;
    sum2 += x * x;
    sum4 += x * x * x * x;
    beyond1 += std::fabs(x) > 1.0 ? 1 : 0;
  }
  const double mean = sum / kDraws, var = sum2 / kDraws - mean * mean;
  EXPECT_NEAR(mean, 0.0, 0.006);   // 4 sd of the sample mean
  EXPECT_NEAR(var, 0.9991, 0.009);  // the table's variance
  EXPECT_NEAR(sum4 / kDraws, 3.0, 0.08);  // a normal's kurtosis: 3
  EXPECT_NEAR(static_cast<double>(beyond1) / kDraws, 0.3173, 0.003);
}

TEST(Localization, GaussianHasTheTablesMoments) {
  Rng r{};
  rng_seed(11, &r);
  expect_table_moments([&r] { return gauss_q12(&r); }, kGaussQuantiles.q12[kGaussBins]);
}

// step_noise: one output a particle, its three 10-bit fields read as
// localization.hpp says, each a deviate with the tables' moments.
TEST(Localization, StepNoiseIsThreeBinMidpointsFromOneOutput) {
  Rng a{}, b{};
  rng_seed(12, &a);
  rng_seed(12, &b);
  const auto midpoint = [](std::uint32_t field) {
    const std::uint32_t bin = field & 511u;
    const q12 v = (kGaussQuantiles.q12[bin] + kGaussQuantiles.q12[bin + 1] + 1) / 2;
    return (field >> 9 & 1u) != 0 ? -v : v;
  };
  for (int i = 0; i < 1000; ++i) {
    const StepNoise n = step_noise(&a);
    const std::uint32_t u = rng_next(&b);
    ASSERT_EQ(n.n_x, midpoint(u >> 22 & 1023u));
    ASSERT_EQ(n.n_y, midpoint(u >> 12 & 1023u));
    ASSERT_EQ(n.n_theta, midpoint(u >> 2 & 1023u));
  }
  EXPECT_EQ(std::memcmp(&a, &b, sizeof a), 0);  // one output each
  const q12 top = (kGaussQuantiles.q12[kGaussBins - 1] + kGaussQuantiles.q12[kGaussBins] + 1) / 2;  // 3.29
  for (int field = 0; field < 3; ++field) {
    Rng r{};
    rng_seed(13 + static_cast<std::uint32_t>(field), &r);
    expect_table_moments(
        [&r, field] {
          const StepNoise n = step_noise(&r);
          return field == 0 ? n.n_x : field == 1 ? n.n_y : n.n_theta;
        },
        top);
  }
}

}  // namespace
}  // namespace turf
