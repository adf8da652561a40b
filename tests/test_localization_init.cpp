// Sensor Resetting Localization (include/turf/localization.hpp): the
// initial clouds, uniform over the field and Gaussian around a pose.
#include <gtest/gtest.h>

#include <cstdint>

#include "localization_fixtures.hpp"
#include "turf/localization.hpp"

namespace turf {
namespace {

// ------------------------------------------------------------------ init

TEST(Localization, UniformInitFillsTheFieldWithEqualWeights) {
  Fixture fx;
  ASSERT_EQ(init_uniform(5, kDefaultFilterParams, fx.filter.get()), Status::ok);
  int quadrant[4] = {};
  for (const Particle& p : fx.filter->particles) {
    EXPECT_TRUE(inside_field(p.pose.x, p.pose.y));
    EXPECT_EQ(p.weight, kWeightTotal / kParticleCount);
    ++quadrant[(p.pose.x >= 0 ? 1 : 0) + (p.pose.y >= 0 ? 2 : 0)];
  }
  for (int q : quadrant) EXPECT_NEAR(q, 100, 35);
  EXPECT_EQ(fx.filter->resets, 0);
  EXPECT_GT(kWeightTotal - weight_sum(*fx.filter), 0u);
  EXPECT_LE(kWeightTotal - weight_sum(*fx.filter), static_cast<std::uint64_t>(kParticleCount));
}

TEST(Localization, InsideFieldFollowsTheWallsAndCorners) {
  EXPECT_TRUE(inside_field(q4(1400), q4(0)));
  EXPECT_FALSE(inside_field(q4(1400.0625), q4(0)));
  EXPECT_TRUE(inside_field(q4(0), q4(-900)));
  EXPECT_FALSE(inside_field(q4(0), q4(-901)));
  EXPECT_TRUE(inside_field(q4(1100), q4(900)));    // a corner cut's end
  EXPECT_FALSE(inside_field(q4(1300), q4(800)));   // beyond x + y = 2000
  EXPECT_FALSE(inside_field(INT32_MIN, INT32_MIN));
}

TEST(Localization, GaussianInitHasTheAskedSpread) {
  Fixture fx;
  const Pose mean{q4(-950), q4(0), angle_of(90)};
  ASSERT_EQ(init_gaussian(2, kDefaultFilterParams, mean, q4(100), 10 * kQ16One, fx.filter.get()), Status::ok);
  PoseEstimate e{};
  ASSERT_EQ(estimate_pose(*fx.filter, &e), Status::ok);
  EXPECT_NEAR(mm_of(e.mean.x), -950, 15);  // 3 sd of a mean of 400
  EXPECT_NEAR(mm_of(e.mean.y), 0, 15);
  EXPECT_NEAR(deg_of(e.mean.theta), 90, 1.5);
  EXPECT_NEAR(mm_of(e.sd_x), 100, 12);
  EXPECT_NEAR(mm_of(e.sd_y), 100, 12);
  EXPECT_NEAR(e.sd_theta_deg_q16 / 65536.0, 10, 1.2);
}

}  // namespace
}  // namespace turf
