// Sensor Resetting Localization (include/turf/localization.hpp): predict,
// "move, then turn" (eq. 4.3.5) with the gait noise, on cases worked out by
// hand and on any input.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>

#include "localization_fixtures.hpp"
#include "turf/localization.hpp"

namespace turf {
namespace {

// ------------------------------------------------------------------ predict

TEST(Localization, MoveParticleIsEq435MoveThenTurn) {
  const StepSpread none{0, 0};
  const StepNoise zero{0, 0, 0};
  // theta = 90: forward is +y, right is +x.
  Pose p = move_particle(Pose{q4(100), q4(200), angle_of(90)}, Odometry{q4(10), q4(80), angle_of(30)}, zero, none);
  EXPECT_EQ(p.x, q4(110));
  EXPECT_EQ(p.y, q4(280));
  EXPECT_EQ(p.theta, angle_of(90) + angle_of(30));
  // theta = 0: forward +x, right -y.
  p = move_particle(Pose{q4(0), q4(0), Angle{0}}, Odometry{q4(10), q4(80), Angle{0}}, zero, none);
  EXPECT_EQ(p.x, q4(80));
  EXPECT_EQ(p.y, q4(-10));
  // theta = 180 and -90 (270).
  p = move_particle(Pose{q4(0), q4(0), kAngleHalfTurn}, Odometry{q4(10), q4(80), Angle{0}}, zero, none);
  EXPECT_EQ(p.x, q4(-80));
  EXPECT_EQ(p.y, q4(10));
  p = move_particle(Pose{q4(0), q4(0), angle_of(-90)}, Odometry{q4(10), q4(80), Angle{0}}, zero, none);
  EXPECT_EQ(p.x, q4(-10));
  EXPECT_EQ(p.y, q4(-80));
  // Any heading: the rotation within 0.18 % of the step (84.6 mm: 0.15 mm)
  // and half a 1/16 mm (localization.hpp).
  const double bound = 0.0018 * std::hypot(23.5, 81.25) + 1.0 / 32;
  for (double th = -179; th < 180; th += 7.3) {
    const double t = th * kPi / 180;
    p = move_particle(Pose{q4(-300), q4(250), angle_of(th)}, Odometry{q4(-23.5), q4(81.25), Angle{0}}, zero, none);
    EXPECT_NEAR(mm_of(p.x), -300 + (-23.5) * std::sin(t) + 81.25 * std::cos(t), bound) << th;
    EXPECT_NEAR(mm_of(p.y), 250 - (-23.5) * std::cos(t) + 81.25 * std::sin(t), bound) << th;
  }
}

// The rotation's sine and cosine: for each of the 2,048 directions of the
// grid (and an angle just short of the next one's tie), libm's rounded to
// q12, as a 256 mm step forward and one to the right read them.
TEST(Localization, MoveParticleTurnsByTheGridsSineAndCosine) {
  const StepSpread none{0, 0};
  const StepNoise zero{0, 0, 0};
  for (std::uint32_t k = 0; k < 2048; ++k) {
    const double s = std::round(4096 * std::sin(k * kPi / 1024)), c = std::round(4096 * std::cos(k * kPi / 1024));
    for (const std::uint32_t bam : {k << 21, (k << 21) + (1u << 20) - 1, (k << 21) - (1u << 20)}) {
      const Pose forward = move_particle(Pose{0, 0, Angle{bam}}, Odometry{0, 4096, Angle{0}}, zero, none);
      ASSERT_EQ(forward.x, c) << "direction " << k << ", bam " << bam;
      ASSERT_EQ(forward.y, s) << "direction " << k << ", bam " << bam;
      const Pose right = move_particle(Pose{0, 0, Angle{bam}}, Odometry{4096, 0, Angle{0}}, zero, none);
      ASSERT_EQ(right.x, s) << "direction " << k;
      ASSERT_EQ(right.y, -c) << "direction " << k;
    }
  }
}

// move_particle is public: any input gives a pose within kPoseLimit (and,
// under the sanitizers, no overflow), clamped as localization.hpp says.
TEST(Localization, MoveParticleTakesAnyInput) {
  constexpr std::int32_t kMax = 0x7FFFFFFF, kMin = -kMax - 1;
  const std::int32_t values[] = {kMin, -kPoseLimit - 1, -12345, 0, 777, kPoseLimit + 1, kMax};
  for (std::int32_t a : values) {
    for (std::int32_t b : values) {
      const Pose p = move_particle(Pose{a, b, Angle{static_cast<std::uint32_t>(a)}}, Odometry{b, a, Angle{0x40000000u}},
                                   StepNoise{a, b, a}, StepSpread{b, 0xFFFFFFFFu});
      EXPECT_LE(p.x < 0 ? -std::int64_t{p.x} : p.x, kPoseLimit) << a << " " << b;
      EXPECT_LE(p.y < 0 ? -std::int64_t{p.y} : p.y, kPoseLimit) << a << " " << b;
    }
  }
  // A pose beyond the limit starts at it; the odometry is clamped to 1000 mm.
  const StepSpread none{0, 0};
  const StepNoise zero{0, 0, 0};
  Pose p = move_particle(Pose{kPoseLimit + q4(500), 0, Angle{0}}, Odometry{0, q4(-100), Angle{0}}, zero, none);
  EXPECT_EQ(p.x, kPoseLimit - q4(100));
  p = move_particle(Pose{0, 0, Angle{0}}, Odometry{0, q4(5000), Angle{0}}, zero, none);
  EXPECT_EQ(p.x, q4(1000));
}

// Only a caller can put a particle beyond kPoseLimit; every step reads it
// as at the limit (and, under the sanitizers, nothing overflows).
TEST(Localization, StepsReadAPoseBeyondTheLimitAsAtIt) {
  constexpr std::int32_t kMax = 0x7FFFFFFF, kMin = -kMax - 1;
  const Pose far{kMax, kMin, angle_of(30)}, at_limit{kPoseLimit, -kPoseLimit, angle_of(30)};
  // Goal line 2 (x = 1400 mm) from the limit's x = 100 m, behind-left at 150 deg.
  const LineReading line{LineKind::unknown, q4(98600), angle_of(150)};
  const LandmarkReading landmark{0, q4(900), angle_of(-20)};
  likelihood_q31 a = 1, line_at_limit = 2, b = 3, landmark_at_limit = 4;
  ASSERT_EQ(line_likelihood(far, line, kDefaultFilterParams, &a), Status::ok);
  ASSERT_EQ(line_likelihood(at_limit, line, kDefaultFilterParams, &line_at_limit), Status::ok);
  EXPECT_EQ(a, line_at_limit);
  EXPECT_GT(line_at_limit, 0u);  // read at the limit (100 m), not at 134 km
  ASSERT_EQ(landmark_likelihood(far, landmark, kDefaultFilterParams, &b), Status::ok);
  ASSERT_EQ(landmark_likelihood(at_limit, landmark, kDefaultFilterParams, &landmark_at_limit), Status::ok);
  EXPECT_EQ(b, landmark_at_limit);
  Fixture fx;
  ASSERT_EQ(init_uniform(3, kDefaultFilterParams, fx.filter.get()), Status::ok);
  for (int i = 0; i < kParticleCount; i += 2) fx.filter->particles[i].pose = i % 4 == 0 ? far : Pose{kMin, kMax, Angle{0}};
  WeighResult w{};
  EXPECT_EQ(weigh_line(line, fx.filter.get(), fx.workspace.get(), &w), Status::ok);
  EXPECT_EQ(fx.workspace->likelihood[0], line_at_limit);  // particle 0 is `far`
  EXPECT_EQ(weigh_landmark(landmark, fx.filter.get(), fx.workspace.get(), &w), Status::ok);
  EXPECT_EQ(fx.workspace->likelihood[0], landmark_at_limit);
  for (Particle& p : fx.filter->particles) p.weight = kWeightTotal / kParticleCount;
  PoseEstimate e{};
  ASSERT_EQ(estimate_pose(*fx.filter, &e), Status::ok);
  EXPECT_LE(e.mean.x < 0 ? -std::int64_t{e.mean.x} : e.mean.x, kPoseLimit);
  EXPECT_LE(e.sd_x, 2 * kPoseLimit);
}

TEST(Localization, NoiseScalesBySpread) {
  const StepSpread spread{q4(8), angle_of(2).bam};
  // One sd of each: dx + 8 mm, dy - 8 mm, dtheta + 2 deg.
  const Pose p = move_particle(Pose{0, 0, angle_of(90)}, Odometry{0, q4(80), Angle{0}},
                               StepNoise{4096, -4096, 4096}, spread);
  EXPECT_EQ(p.x, q4(8));
  EXPECT_EQ(p.y, q4(72));
  // s_r to 2^-16 turn (localization.hpp): 2 deg within 0.003 deg.
  const std::uint32_t sd_q16_turn = (spread.rotation_sd_bam + 32768u) >> 16;
  EXPECT_EQ(p.theta, angle_of(90) + Angle{sd_q16_turn << 16});
  EXPECT_NEAR((p.theta - angle_of(90)).bam / kBamPerDeg, 2.0, 0.003);
}

TEST(Localization, StepSpreadIsTenPercentAndTwoDegrees) {
  const StepSpread s = step_spread(Odometry{q4(60), q4(80), angle_of(-20)}, kDefaultFilterParams);
  EXPECT_EQ(s.translation_sd, q4(10));  // 10 % of 100 mm
  EXPECT_NEAR(s.rotation_sd_bam / kBamPerDeg, 2.0 + 0.1 * 20, 2e-3);  // 0.1 is 6554 / 65536
  const StepSpread still = step_spread(Odometry{0, 0, Angle{0}}, kDefaultFilterParams);
  EXPECT_EQ(still.translation_sd, q4(2));  // the floor: a standing robot sways
  EXPECT_NEAR(still.rotation_sd_bam / kBamPerDeg, 2.0, 1e-4);
}

TEST(Localization, PredictSpreadsAParticleCloudAsTheModelSays) {
  Fixture fx;
  const Pose start{q4(0), q4(0), angle_of(90)};
  ASSERT_EQ(init_gaussian(4, kDefaultFilterParams, start, 0, 0, fx.filter.get()), Status::ok);
  ASSERT_EQ(predict(Odometry{0, q4(100), Angle{0}}, fx.filter.get()), Status::ok);
  PoseEstimate e{};
  ASSERT_EQ(estimate_pose(*fx.filter, &e), Status::ok);
  EXPECT_NEAR(mm_of(e.mean.y), 100, 1.5);
  EXPECT_NEAR(mm_of(e.sd_x), 10, 1.2);  // 10 % of the step
  EXPECT_NEAR(mm_of(e.sd_y), 10, 1.2);
  EXPECT_NEAR(e.sd_theta_deg_q16 / 65536.0, 2.0, 0.25);
}

}  // namespace
}  // namespace turf
