// Sensor Resetting Localization (include/turf/localization.hpp): bad input:
// readings and arguments refused with the filter unchanged, all-zero
// weights, absurd readings.
#include <gtest/gtest.h>

#include <cstring>
#include <memory>

#include "localization_fixtures.hpp"
#include "turf/localization.hpp"

namespace turf {
namespace {

// ------------------------------------------------------------------ bad input

TEST(Localization, BadReadingsAreRejectedAndChangeNothing) {
  Fixture fx;
  ASSERT_EQ(init_uniform(31, kDefaultFilterParams, fx.filter.get()), Status::ok);
  const auto copy = std::make_unique<ParticleFilter>(*fx.filter);
  WeighResult w{};
  StepResult out{};
  StepReadings negative{};
  negative.line_count = 1;
  negative.lines[0] = LineReading{LineKind::wall, -1, Angle{0}};
  EXPECT_EQ(weigh_line(negative.lines[0], fx.filter.get(), fx.workspace.get(), &w), Status::invalid_argument);
  EXPECT_EQ(srl_step(Odometry{}, negative, fx.filter.get(), fx.workspace.get(), &out), Status::invalid_argument);
  StepReadings unknown_landmark{};
  unknown_landmark.landmark_count = 1;
  unknown_landmark.landmarks[0] = LandmarkReading{kLandmarkCount, q4(500), Angle{0}};
  EXPECT_EQ(srl_step(Odometry{}, unknown_landmark, fx.filter.get(), fx.workspace.get(), &out), Status::invalid_argument);
  StepReadings bad_kind{};
  bad_kind.line_count = 1;
  bad_kind.lines[0] = LineReading{static_cast<LineKind>(7), q4(500), Angle{0}};
  EXPECT_EQ(srl_step(Odometry{}, bad_kind, fx.filter.get(), fx.workspace.get(), &out), Status::invalid_argument);
  StepReadings too_many{};
  too_many.line_count = kMaxReadings + 1;
  EXPECT_EQ(srl_step(Odometry{}, too_many, fx.filter.get(), fx.workspace.get(), &out), Status::invalid_argument);
  EXPECT_EQ(srl_step(Odometry{q4(1001), 0, Angle{0}}, StepReadings{}, fx.filter.get(), fx.workspace.get(), &out),
            Status::invalid_argument);
  EXPECT_EQ(std::memcmp(copy.get(), fx.filter.get(), sizeof(ParticleFilter)), 0);
  // Null pointers and bad parameters.
  EXPECT_EQ(srl_step(Odometry{}, StepReadings{}, nullptr, fx.workspace.get(), &out), Status::invalid_argument);
  EXPECT_EQ(predict(Odometry{}, nullptr), Status::invalid_argument);
  // The generator's draws take a null generator and give 0 (localization.hpp).
  rng_seed(1, nullptr);
  EXPECT_EQ(rng_next(nullptr), 0u);
  EXPECT_EQ(rng_below(nullptr, 10), 0u);
  EXPECT_EQ(gauss_q12(nullptr), 0);
  const StepNoise none = step_noise(nullptr);
  EXPECT_EQ(none.n_x | none.n_y | none.n_theta, 0);
  EXPECT_EQ(normalize_weights(nullptr), Status::invalid_argument);
  EXPECT_EQ(estimate_pose(*fx.filter, nullptr), Status::invalid_argument);
  FilterParams bad = kDefaultFilterParams;
  bad.draw_attempts = 0;
  EXPECT_EQ(init_uniform(1, bad, fx.filter.get()), Status::invalid_argument);
  EXPECT_EQ(init_gaussian(1, kDefaultFilterParams, Pose{}, -1, 0, fx.filter.get()), Status::invalid_argument);
  EXPECT_EQ(std::memcmp(copy.get(), fx.filter.get(), sizeof(ParticleFilter)), 0);
}

TEST(Localization, AllZeroWeightsAreAStatusOrAReset) {
  Fixture fx;
  ASSERT_EQ(init_uniform(37, kDefaultFilterParams, fx.filter.get()), Status::ok);
  for (Particle& p : fx.filter->particles) p.weight = 0;
  const auto copy = std::make_unique<ParticleFilter>(*fx.filter);
  PoseEstimate e{};
  EXPECT_EQ(normalize_weights(fx.filter.get()), Status::domain_error);
  EXPECT_EQ(replace_particles(fx.filter.get(), fx.workspace.get()), Status::domain_error);
  EXPECT_EQ(estimate_pose(*fx.filter, &e), Status::domain_error);
  EXPECT_EQ(std::memcmp(copy.get(), fx.filter.get(), sizeof(ParticleFilter)), 0);
  // A step with a wall/line reading, by the default rule (never): nothing is
  // re-placed, so the estimate stays undefined and the step says so.
  const TruePose truth{100, 100, 45};
  StepReadings r{};
  r.line_count = 1;
  r.lines[0] = exact_line_reading(truth, nearest_line(truth, true), LineKind::wall);
  StepResult out{};
  EXPECT_EQ(srl_step(Odometry{}, r, fx.filter.get(), fx.workspace.get(), &out), Status::domain_error);
  EXPECT_EQ(out.replaced, 0);
  EXPECT_EQ(weight_sum(*fx.filter), 0u);
  // By Lenser's rule no particle can have made it, so all are re-placed from it.
  fx.filter->params.line_reset = ResetRule::lenser;
  ASSERT_EQ(srl_step(Odometry{}, r, fx.filter.get(), fx.workspace.get(), &out), Status::ok);
  EXPECT_EQ(out.replaced, kParticleCount);
  EXPECT_GT(weight_sum(*fx.filter), 0u);
}

TEST(Localization, AnAbsurdReadingIsCountedAndChangesNoWeight) {
  Fixture fx;
  ASSERT_EQ(init_uniform(41, kDefaultFilterParams, fx.filter.get()), Status::ok);
  StepReadings r{};
  r.line_count = 1;
  r.lines[0] = LineReading{LineKind::unknown, q4(100000), angle_of(10)};  // 100 m
  StepResult out{};
  // The default rule for walls/lines (never) tries no reset: nothing to count.
  ASSERT_EQ(srl_step(Odometry{}, r, fx.filter.get(), fx.workspace.get(), &out), Status::ok);
  EXPECT_EQ(out.rejected, 0);
  EXPECT_EQ(out.replaced, 0);
  for (const Particle& p : fx.filter->particles) EXPECT_EQ(p.weight, kWeightTotal / kParticleCount);
  // Lenser's rule tries one and draws no sample from it: counted.
  fx.filter->params.line_reset = ResetRule::lenser;
  ASSERT_EQ(srl_step(Odometry{}, r, fx.filter.get(), fx.workspace.get(), &out), Status::ok);
  EXPECT_EQ(out.rejected, 1);
  EXPECT_EQ(out.replaced, 0);
  for (const Particle& p : fx.filter->particles) EXPECT_EQ(p.weight, kWeightTotal / kParticleCount);
  // A reading with no candidate in reach but possible in the field (a wall
  // 1.5 m away while every particle sits at the centre facing it) re-places
  // samples by Lenser's rule.
  for (Particle& p : fx.filter->particles) p.pose = Pose{0, 0, Angle{0}};
  r.lines[0] = LineReading{LineKind::wall, q4(250), Angle{0}};
  ASSERT_EQ(srl_step(Odometry{}, r, fx.filter.get(), fx.workspace.get(), &out), Status::ok);
  EXPECT_EQ(out.rejected, 0);
  EXPECT_EQ(out.replaced, kParticleCount);
}

}  // namespace
}  // namespace turf
