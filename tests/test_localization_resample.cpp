// Sensor Resetting Localization (include/turf/localization.hpp): the stages
// after weighing: normalize, re-place (systematic resampling, when the
// effective sample size says so), and the estimate of the cloud.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "localization_fixtures.hpp"
#include "turf/localization.hpp"

namespace turf {
namespace {

// ------------------------------------------------------------------ normalize, re-place

TEST(Localization, NormalizeBringsTheSumToTheTotal) {
  Fixture fx;
  ASSERT_EQ(init_uniform(1, kDefaultFilterParams, fx.filter.get()), Status::ok);
  for (int i = 0; i < kParticleCount; ++i) fx.filter->particles[i].weight = static_cast<weight_q31>(i * 977u + 3u);
  const weight_q31 w10 = fx.filter->particles[10].weight, w300 = fx.filter->particles[300].weight;
  ASSERT_EQ(normalize_weights(fx.filter.get()), Status::ok);
  const std::uint64_t sum = weight_sum(*fx.filter);
  EXPECT_LE(sum, kWeightTotal);
  EXPECT_GT(sum, kWeightTotal - 2u * kParticleCount);
  EXPECT_NEAR(static_cast<double>(fx.filter->particles[300].weight) / fx.filter->particles[10].weight,
              static_cast<double>(w300) / w10, static_cast<double>(w300) / w10 * 1e-5);  // w10 ~ 2^18 after scaling
}

TEST(Localization, ReplaceCopiesByWeight) {
  Fixture fx;
  ASSERT_EQ(init_uniform(1, kDefaultFilterParams, fx.filter.get()), Status::ok);
  // Equal weights: systematic resampling keeps every particle exactly once.
  std::vector<Pose> before;
  for (const Particle& p : fx.filter->particles) before.push_back(p.pose);
  ASSERT_EQ(replace_particles(fx.filter.get(), fx.workspace.get()), Status::ok);
  for (int i = 0; i < kParticleCount; ++i) {
    EXPECT_EQ(fx.filter->particles[i].pose.x, before[static_cast<std::size_t>(i)].x);
    EXPECT_EQ(fx.filter->particles[i].weight, kWeightTotal / kParticleCount);
  }
  // One particle with 3/4 of the weight: it gets 300 of the 400, the others
  // (1/1596 each of the rest) one or none.
  for (int i = 0; i < kParticleCount; ++i) fx.filter->particles[i].weight = 1000;
  fx.filter->particles[123].weight = 1197000;  // 3 * 399 * 1000
  ASSERT_EQ(replace_particles(fx.filter.get(), fx.workspace.get()), Status::ok);
  int copies = 0;
  for (const Particle& p : fx.filter->particles) copies += p.pose.x == before[123].x && p.pose.y == before[123].y;
  EXPECT_EQ(copies, 300);
}

TEST(Localization, EffectiveSampleSizeDecidesTheReplacement) {
  Fixture fx;
  ASSERT_EQ(init_uniform(5, kDefaultFilterParams, fx.filter.get()), Status::ok);
  EXPECT_EQ(effective_sample_size(*fx.filter), kParticleCount);  // equal weights
  EXPECT_FALSE(needs_replacement(*fx.filter));
  // Half the samples carry everything: (N/2 w)^2 / (N/2 w^2) = N/2, not below N/2.
  for (int i = 0; i < kParticleCount; ++i) fx.filter->particles[i].weight = i % 2 == 0 ? 1u << 22 : 0u;
  EXPECT_EQ(effective_sample_size(*fx.filter), kParticleCount / 2);
  EXPECT_FALSE(needs_replacement(*fx.filter));
  fx.filter->particles[1].weight = 0;
  fx.filter->particles[0].weight = 1u << 24;  // one heavier sample: below N/2
  EXPECT_LT(effective_sample_size(*fx.filter), kParticleCount / 2);
  EXPECT_TRUE(needs_replacement(*fx.filter));
  for (Particle& p : fx.filter->particles) p.weight = 0;
  fx.filter->particles[7].weight = 1u << 30;  // one sample carries everything
  EXPECT_EQ(effective_sample_size(*fx.filter), 1);
  for (Particle& p : fx.filter->particles) p.weight = 0;
  EXPECT_EQ(effective_sample_size(*fx.filter), 0);
  // The thesis's rule (1.0): re-place after every reading, even equal weights.
  ASSERT_EQ(init_uniform(5, kDefaultFilterParams, fx.filter.get()), Status::ok);
  fx.filter->params.replace_below_ess = kQ16One;
  EXPECT_TRUE(needs_replacement(*fx.filter));
}

// ------------------------------------------------------------------ estimate

TEST(Localization, EstimateAveragesHeadingsOnTheCircle) {
  Fixture fx;
  ASSERT_EQ(init_uniform(1, kDefaultFilterParams, fx.filter.get()), Status::ok);
  for (int i = 0; i < kParticleCount; ++i) {
    fx.filter->particles[i].pose = Pose{q4(i % 2 == 0 ? 100 : 300), q4(-50), angle_of(i % 2 == 0 ? 179 : -179)};
  }
  PoseEstimate e{};
  ASSERT_EQ(estimate_pose(*fx.filter, &e), Status::ok);
  EXPECT_EQ(e.mean.x, q4(200));
  EXPECT_EQ(e.mean.y, q4(-50));
  EXPECT_NEAR(std::fabs(deg_of(e.mean.theta)), 180, 1e-3);
  EXPECT_NEAR(mm_of(e.sd_x), 100, 0.3);
  EXPECT_EQ(e.sd_y, 0);
  EXPECT_NEAR(e.sd_theta_deg_q16 / 65536.0, 1.0, 0.01);
}

// The circular mean on the grid (localization.hpp): a cloud of one heading
// comes back within 0.1 deg of it, the worst just short of a grid tie
// (0.088 deg away from its direction), and exactly on the grid's directions;
// the spread of such a cloud is its distance from the mean.
TEST(Localization, EstimateOfOneHeadingIsWithinTheGrid) {
  Fixture fx;
  ASSERT_EQ(init_uniform(1, kDefaultFilterParams, fx.filter.get()), Status::ok);
  double worst = 0;
  for (std::uint32_t k = 0; k < 2048; k += 7) {
    for (const std::uint32_t bam : {k << 21, (k << 21) + (1u << 20) - 1, (k << 21) + 12345u}) {
      for (Particle& p : fx.filter->particles) p.pose = Pose{0, 0, Angle{bam}};
      PoseEstimate e{};
      ASSERT_EQ(estimate_pose(*fx.filter, &e), Status::ok);
      const double off = std::fabs(deg_of(e.mean.theta - Angle{bam}));
      if (bam == k << 21) {
        EXPECT_LE(off, 0.01) << "direction " << k;  // atan2 of the q12 vector
      }
      worst = std::max(worst, off);
      EXPECT_NEAR(e.sd_theta_deg_q16 / 65536.0, off, 0.0056) << bam;  // its distance from the mean, in 2^-16 turn
    }
  }
  EXPECT_LE(worst, 0.1);
  EXPECT_GT(worst, 0.08);  // the grid's half step is reached: the bound is the grid's
}

}  // namespace
}  // namespace turf
