// Sensor Resetting Localization (include/turf/localization.hpp): each step on
// cases worked out by hand, the filter on simulated walks (tracking, global
// convergence, kidnapping), and bad input. The double reference's
// stage-by-stage comparison is tests/test_localization_differential.cpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>
#include <vector>

#include "turf/localization.hpp"
#include "turf/tables.hpp"

namespace turf {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kBamPerDeg = 4294967296.0 / 360.0;

double deg_of(Angle a) { return static_cast<double>(a.signed_bam()) / kBamPerDeg; }
Angle angle_of(double deg) {
  return Angle{static_cast<std::uint32_t>(static_cast<std::int64_t>(std::llround(deg * kBamPerDeg)))};
}
mm_q4 q4(double mm) { return static_cast<mm_q4>(std::lround(mm * 16)); }
double mm_of(mm_q4 v) { return v / 16.0; }

std::uint64_t weight_sum(const ParticleFilter& f) {
  std::uint64_t s = 0;
  for (const Particle& p : f.particles) s += p.weight;
  return s;
}

// The filter and its workspace live on the heap here (56 KB; the target
// places them in static storage).
struct Fixture {
  std::unique_ptr<ParticleFilter> filter = std::make_unique<ParticleFilter>();
  std::unique_ptr<FilterWorkspace> workspace = std::make_unique<FilterWorkspace>();
};

// ------------------------------------------------------------------ a true robot and exact readings

struct TruePose {
  double x, y, theta;  // mm, deg
};

// The exact (lambda, zeta) of line j from a pose (eq. 4.3.7-4.3.10 in double).
LineReading exact_line_reading(const TruePose& p, int j, LineKind kind) {
  const FieldLine& l = kFieldLines[j];
  const double k = static_cast<double>(l.kappa.signed_bam()) * 2 * kPi / 4294967296.0, rho = l.rho / 65536.0;
  const double s = rho - (p.y * std::cos(k) - p.x * std::sin(k));
  const double foot = (s >= 0 ? k + kPi / 2 : k - kPi / 2) * 180 / kPi;
  return LineReading{kind, q4(std::fabs(s)), angle_of(foot - p.theta)};
}

// The nearest line of a kind (walls 0..7, painted lines 8..10).
int nearest_line(const TruePose& p, bool wall) {
  int best = -1;
  double best_d = 1e9;
  for (int j = wall ? 0 : 8; j < (wall ? 8 : kFieldLineCount); ++j) {
    const LineReading r = exact_line_reading(p, j, LineKind::unknown);
    if (mm_of(r.lambda) < best_d) {
      best_d = mm_of(r.lambda);
      best = j;
    }
  }
  return best;
}

LandmarkReading exact_landmark_reading(const TruePose& p, int k) {
  const double lx = kLandmarks[k].x / 65536.0, ly = kLandmarks[k].y / 65536.0;
  const double d = std::hypot(lx - p.x, ly - p.y);
  const double direction = std::atan2(ly - p.y, lx - p.x) * 180 / kPi;
  return LandmarkReading{k, q4(d), angle_of(direction - p.theta)};
}

// "Move, then turn", as the odometry says (the truth has no gait noise here).
void walk(TruePose* p, double dx, double dy, double dtheta) {
  const double t = p->theta * kPi / 180;
  p->x += dx * std::sin(t) + dy * std::cos(t);
  p->y += -dx * std::cos(t) + dy * std::sin(t);
  p->theta += dtheta;
}

double heading_error(const PoseEstimate& e, const TruePose& p) {
  double d = deg_of(e.mean.theta) - p.theta;
  d = std::fmod(d + 540.0, 360.0) - 180.0;
  return std::fabs(d);
}
double position_error(const PoseEstimate& e, const TruePose& p) {
  return std::hypot(mm_of(e.mean.x) - p.x, mm_of(e.mean.y) - p.y);
}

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
  // Any heading: the rotation to within one 1/16 mm.
  for (double th = -179; th < 180; th += 7.3) {
    const double t = th * kPi / 180;
    p = move_particle(Pose{q4(-300), q4(250), angle_of(th)}, Odometry{q4(-23.5), q4(81.25), Angle{0}}, zero, none);
    EXPECT_NEAR(mm_of(p.x), -300 + (-23.5) * std::sin(t) + 81.25 * std::cos(t), 1.0 / 16) << th;
    EXPECT_NEAR(mm_of(p.y), 250 - (-23.5) * std::cos(t) + 81.25 * std::sin(t), 1.0 / 16) << th;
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
  ASSERT_EQ(line_likelihood(far, line, &a), Status::ok);
  ASSERT_EQ(line_likelihood(at_limit, line, &line_at_limit), Status::ok);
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
  EXPECT_EQ(p.theta, angle_of(90) + angle_of(2));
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

// ------------------------------------------------------------------ weigh

TEST(Localization, LineLikelihoodPeaksAtTheTruthAndFollowsEq4314) {
  const TruePose truth{-500, 200, 70};
  const LineReading r = exact_line_reading(truth, 0, LineKind::wall);  // touch line 1, 700 mm away
  const Pose at{q4(truth.x), q4(truth.y), angle_of(truth.theta)};
  likelihood_q31 l0 = 0;
  ASSERT_EQ(line_likelihood(at, r, &l0), Status::ok);
  // At the truth: the candidate's peak over the 8 walls, 1 / (2 pi s_l s_z) / 8.
  const double sl = 0.0002 * 700 * 700 - 0.0869 * 700 + 19.695, sz = 0.0000007 * 700 * 700 + 0.0007 * 700 + 3.3993;
  const double peak = 1.0 / (2 * kPi * sl * sz) / 8 * 2147483648.0;
  EXPECT_NEAR(l0, peak, peak * 2e-3);
  // One sigma_lambda nearer the wall: exp(-1/2) of it (sigma at the new lambda_j).
  const Pose nearer{q4(truth.x), q4(truth.y + sl), at.theta};
  likelihood_q31 l1 = 0;
  ASSERT_EQ(line_likelihood(nearer, r, &l1), Status::ok);
  const double lj = 700 - sl, slj = 0.0002 * lj * lj - 0.0869 * lj + 19.695,
               szj = 0.0000007 * lj * lj + 0.0007 * lj + 3.3993;
  const double expected = 1.0 / (2 * kPi * slj * szj) / 8 * std::exp(-sl * sl / (2 * slj * slj)) * 2147483648.0;
  EXPECT_NEAR(l1, expected, expected * 5e-3);
  // Turned by 2 sigma_zeta: exp(-2).
  const Pose turned{at.x, at.y, angle_of(truth.theta + 2 * sz)};
  likelihood_q31 l2 = 0;
  ASSERT_EQ(line_likelihood(turned, r, &l2), Status::ok);
  EXPECT_NEAR(l2, peak * std::exp(-2.0), peak * std::exp(-2.0) * 5e-3);
  // 400 mm nearer (34 sd at lambda_j = 300 mm): 0.
  const Pose far{q4(truth.x), q4(truth.y + 400), at.theta};
  likelihood_q31 l3 = 1;
  ASSERT_EQ(line_likelihood(far, r, &l3), Status::ok);
  EXPECT_EQ(l3, 0u);
}

TEST(Localization, ZetaDifferencesWrapAroundTheCircle) {
  // A reading at zeta = 179.9 deg against a candidate predicted at -179.9:
  // 0.2 deg apart, not 359.8 (spec NOTE).
  const TruePose truth{0, 0, -90 - 0.1};  // facing down: touch line 1 (y = 900) is behind, at 180 - 0.1
  const LineReading exact = exact_line_reading(truth, 0, LineKind::wall);
  const LineReading off{LineKind::wall, exact.lambda, exact.zeta + angle_of(0.2)};
  likelihood_q31 a = 0, b = 0;
  const Pose at{q4(truth.x), q4(truth.y), angle_of(truth.theta)};
  ASSERT_EQ(line_likelihood(at, exact, &a), Status::ok);
  ASSERT_EQ(line_likelihood(at, off, &b), Status::ok);
  EXPECT_GT(deg_of(exact.zeta) * deg_of(off.zeta), -1e9);  // (both defined)
  EXPECT_GT(b, a * 0.99);  // 0.2 deg is 0.05 sigma_zeta: exp(-0.001)
  EXPECT_LE(b, a);
}

TEST(Localization, EachKindWeighsItsOwnCandidates) {
  const TruePose truth{-700, -100, 0};
  const Pose at{q4(truth.x), q4(truth.y), angle_of(truth.theta)};
  const LineReading line = exact_line_reading(truth, 8, LineKind::line);  // penalty line 1 (x = -950), 250 mm
  likelihood_q31 as_line = 0, as_unknown = 0, as_wall = 1;
  ASSERT_EQ(line_likelihood(at, line, &as_line), Status::ok);
  ASSERT_EQ(line_likelihood(at, LineReading{LineKind::unknown, line.lambda, line.zeta}, &as_unknown), Status::ok);
  ASSERT_EQ(line_likelihood(at, LineReading{LineKind::wall, line.lambda, line.zeta}, &as_wall), Status::ok);
  EXPECT_NEAR(as_unknown, as_line * 3.0 / 11.0, as_line * 0.01);  // 1/11 of the sum against 1/3
  EXPECT_EQ(as_wall, 0u);  // no wall 250 mm away in that direction
}

TEST(Localization, WeighMultipliesTheWeightsByTheLikelihoods) {
  Fixture fx;
  ASSERT_EQ(init_uniform(9, kDefaultFilterParams, fx.filter.get()), Status::ok);
  const LineReading r = exact_line_reading(TruePose{300, -200, 45}, 0, LineKind::wall);
  WeighResult w{};
  ASSERT_EQ(weigh_line(r, fx.filter.get(), fx.workspace.get(), &w), Status::ok);
  ASSERT_GT(w.nonzero, 0);
  EXPECT_GT(w.best, 0u);
  EXPECT_LT(w.mean, w.best);
  // w_i proportional to L_i (equal weights before): compare the largest two.
  int a = -1, b = -1;
  for (int i = 0; i < kParticleCount; ++i) {
    if (fx.workspace->likelihood[i] == 0) {
      EXPECT_EQ(fx.filter->particles[i].weight, 0u);
      continue;
    }
    if (a < 0 || fx.workspace->likelihood[i] > fx.workspace->likelihood[a]) { b = a; a = i; }
    else if (b < 0 || fx.workspace->likelihood[i] > fx.workspace->likelihood[b]) b = i;
  }
  ASSERT_GE(b, 0);
  const double ratio_l = static_cast<double>(fx.workspace->likelihood[a]) / fx.workspace->likelihood[b];
  const double ratio_w = static_cast<double>(fx.filter->particles[a].weight) / fx.filter->particles[b].weight;
  EXPECT_NEAR(ratio_w, ratio_l, ratio_l * 1e-6);
  const std::uint64_t sum = weight_sum(*fx.filter);
  EXPECT_GE(sum, std::uint64_t{1} << 30);
  EXPECT_LT(sum, std::uint64_t{1} << 31);
}

// kLineReach: for each interval, the least difference whose t reaches 4 at
// the interval's smaller 1 / (sqrt 2 sigma), so that a pair at or beyond it
// has t >= 4 whatever the interpolation gives, and one below it may not.
TEST(Localization, LineReachIsTheLeastDifferenceWithTFour) {
  constexpr std::uint64_t kFour = std::uint64_t{1} << 32;  // t = 4 in q30
  for (int k = 0; k <= kLineNoiseSteps; ++k) {
    const LineNoiseEntry &e = kLineNoise.e[k], &next = kLineNoise.e[k < kLineNoiseSteps ? k + 1 : k];
    const std::uint64_t inv_l = std::min(e.inv_lambda_q30, next.inv_lambda_q30);
    const std::uint64_t inv_z = std::min(e.inv_zeta_q30, next.inv_zeta_q30);
    const LineReach& r = kLineReach.r[k];
    EXPECT_GE(r.lambda_q4 * inv_l, kFour) << k;
    EXPECT_LT((r.lambda_q4 - 1) * inv_l, kFour) << k;
    EXPECT_GE(r.zeta * inv_z, kFour) << k;
    EXPECT_LT((r.zeta - 1) * inv_z, kFour) << k;
  }
  // At 1 m: sigma_lambda 132.8 mm, sigma_zeta 4.80 deg; t = 4 at 5.66 sigma.
  EXPECT_NEAR(kLineReach.r[62].lambda_q4 / 16.0, 4 * std::sqrt(2.0) * 132.8, 4 * std::sqrt(2.0) * 3.0);
  EXPECT_NEAR(kLineReach.r[62].zeta * 360.0 / 1048576.0, 4 * std::sqrt(2.0) * 4.80, 0.2);
}

// weigh_line sums candidate by candidate over the cloud (weigh_line.cpp),
// line_likelihood particle by particle: the same likelihoods to the bit.
TEST(Localization, WeighLineGivesEachParticleItsLineLikelihood) {
  Fixture fx;
  ASSERT_EQ(init_uniform(21, kDefaultFilterParams, fx.filter.get()), Status::ok);
  const TruePose truth{-250, 380, 160};
  int nonzero = 0;
  for (int j = 0; j < kFieldLineCount; ++j) {
    for (LineKind kind : {LineKind::wall, LineKind::line, LineKind::unknown}) {
      const LineReading r = exact_line_reading(truth, j, kind);
      const ParticleFilter before = *fx.filter;
      WeighResult w{};
      ASSERT_EQ(weigh_line(r, fx.filter.get(), fx.workspace.get(), &w), Status::ok);
      for (int i = 0; i < kParticleCount; ++i) {
        likelihood_q31 one = 0;
        ASSERT_EQ(line_likelihood(before.particles[i].pose, r, &one), Status::ok);
        ASSERT_EQ(fx.workspace->likelihood[i], one) << "line " << j << " particle " << i;
        nonzero += one != 0 ? 1 : 0;
      }
      *fx.filter = before;
    }
  }
  EXPECT_GT(nonzero, 1000);  // the comparison saw real likelihoods, not only zeros
}

TEST(Localization, LandmarkLikelihoodPeaksAtTheTruth) {
  const TruePose truth{200, 100, 30};
  const LandmarkReading r = exact_landmark_reading(truth, 2);  // pink/yellow at (1350, 1100)
  const Pose at{q4(truth.x), q4(truth.y), angle_of(truth.theta)};
  likelihood_q31 l0 = 0, l1 = 0, l2 = 0;
  ASSERT_EQ(landmark_likelihood(at, r, kDefaultFilterParams, &l0), Status::ok);
  const double d = mm_of(r.distance), sd = 0.15 * d, sb = 5.0;
  const double peak = 1.0 / (2 * kPi * sd * sb) * 2147483648.0;
  EXPECT_NEAR(l0, peak, peak * 3e-3);
  // Turned by one bearing sd: exp(-1/2).
  ASSERT_EQ(landmark_likelihood(Pose{at.x, at.y, angle_of(truth.theta + 5)}, r, kDefaultFilterParams, &l1),
            Status::ok);
  EXPECT_NEAR(l1, peak * std::exp(-0.5), peak * 5e-3);
  // Another landmark's reading from here: nothing.
  ASSERT_EQ(landmark_likelihood(at, exact_landmark_reading(truth, 3), kDefaultFilterParams, &l2), Status::ok);
  likelihood_q31 other = 0;
  ASSERT_EQ(landmark_likelihood(at, LandmarkReading{2, exact_landmark_reading(truth, 3).distance,
                                                    exact_landmark_reading(truth, 3).bearing},
                                kDefaultFilterParams, &other),
            Status::ok);
  EXPECT_EQ(other, 0u);
}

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

// ------------------------------------------------------------------ drawing from readings, reset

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

TEST(Localization, DrawsFromALineReadingReproduceIt) {
  Rng rng{};
  rng_seed(21, &rng);
  const LineReading r{LineKind::wall, q4(500), angle_of(-20)};
  for (int i = 0; i < 200; ++i) {
    Pose p{};
    ASSERT_EQ(draw_from_line(r, 8, &rng, &p), Status::ok);
    EXPECT_TRUE(inside_field(p.x, p.y));
    likelihood_q31 l = 0;
    ASSERT_EQ(line_likelihood(p, r, &l), Status::ok);
    EXPECT_GT(l, 0u);  // drawn with the reading's own noise: within 5.66 sd of one wall
  }
  Pose untouched{1, 2, Angle{3}};
  EXPECT_EQ(draw_from_line(LineReading{LineKind::line, q4(100000), Angle{0}}, 8, &rng, &untouched),
            Status::out_of_range);
  EXPECT_EQ(untouched.x, 1);
  // Fuzz finding (tests/fuzz/fuzz_srl.cpp, docs/reliability.md): any number of
  // attempts was taken, so that a call with 2^31 of them ran for minutes.
  const Rng before = rng;
  EXPECT_EQ(draw_from_line(r, kMaxDrawAttempts + 1, &rng, &untouched), Status::invalid_argument);
  EXPECT_EQ(draw_from_landmark(LandmarkReading{0, q4(900), angle_of(35)}, kDefaultFilterParams, 0x7FFFFFFF, &rng,
                               &untouched),
            Status::invalid_argument);
  EXPECT_EQ(rng.s[0], before.s[0]);
  EXPECT_EQ(untouched.x, 1);
  EXPECT_EQ(draw_from_line(r, kMaxDrawAttempts, &rng, &untouched), Status::ok);
}

TEST(Localization, DrawsFromALandmarkReadingReproduceIt) {
  Rng rng{};
  rng_seed(22, &rng);
  // Landmark 0 is outside the field's corner: of the half circle of 900 mm
  // towards the field, about two thirds is inside it.
  const LandmarkReading r{0, q4(900), angle_of(35)};
  int drawn = 0;
  for (int i = 0; i < 200; ++i) {
    Pose p{};
    const Status s = draw_from_landmark(r, kDefaultFilterParams, 8, &rng, &p);
    ASSERT_TRUE(s == Status::ok || s == Status::out_of_range);
    if (s != Status::ok) continue;
    ++drawn;
    EXPECT_TRUE(inside_field(p.x, p.y));
    // The reading from the drawn pose: within the draw's noise (3.49 sd) of the reading.
    const TruePose at{mm_of(p.x), mm_of(p.y), deg_of(p.theta)};
    const LandmarkReading seen = exact_landmark_reading(at, 0);
    EXPECT_NEAR(mm_of(seen.distance), 900, 3.49 * 0.15 * 900 + 0.1);
    EXPECT_NEAR(deg_of(seen.bearing - r.bearing), 0, 3.49 * 5 + 0.01);
  }
  EXPECT_GE(drawn, 198);
}

TEST(Localization, ResetRulesReplaceTheDocumentedCounts) {
  Fixture fx;
  FilterParams thesis = kDefaultFilterParams;
  thesis.line_reset = ResetRule::thesis;
  const LineReading r{LineKind::wall, q4(400), Angle{0}};
  ASSERT_EQ(init_uniform(3, thesis, fx.filter.get()), Status::ok);
  std::int32_t replaced = -1;
  // The thesis: nothing while some particle could have made the reading.
  ASSERT_EQ(reset_from_line(r, WeighResult{10, 1000, 5}, fx.filter.get(), &replaced), Status::ok);
  EXPECT_EQ(replaced, 0);
  // Every rule: all when none could.
  ASSERT_EQ(reset_from_line(r, WeighResult{0, 1000, 0}, fx.filter.get(), &replaced), Status::ok);
  EXPECT_EQ(replaced, kParticleCount);
  EXPECT_EQ(fx.filter->resets, kParticleCount);
  // Lenser: N (1 - mean / threshold), threshold = 0.01 best.
  ASSERT_EQ(init_uniform(3, kDefaultFilterParams, fx.filter.get()), Status::ok);
  const likelihood_q31 best = 6553600;  // threshold (best * 655) >> 16 = 65500
  ASSERT_EQ(reset_from_line(r, WeighResult{16375, best, 100}, fx.filter.get(), &replaced), Status::ok);
  EXPECT_EQ(replaced, kParticleCount - 100);  // mean / threshold = 1/4
  ASSERT_EQ(reset_from_line(r, WeighResult{65500, best, 100}, fx.filter.get(), &replaced), Status::ok);
  EXPECT_EQ(replaced, 0);
  // Never: none, even when no particle could have made the reading; each
  // kind of reading follows its own rule.
  FilterParams never = kDefaultFilterParams;
  never.line_reset = ResetRule::never;
  ASSERT_EQ(init_uniform(3, never, fx.filter.get()), Status::ok);
  const ParticleFilter before = *fx.filter;
  ASSERT_EQ(reset_from_line(r, WeighResult{0, 1000, 0}, fx.filter.get(), &replaced), Status::ok);
  EXPECT_EQ(replaced, 0);
  EXPECT_EQ(std::memcmp(&before, fx.filter.get(), sizeof before), 0);
  const LandmarkReading seen{0, q4(900), Angle{0}};
  ASSERT_EQ(reset_from_landmark(seen, WeighResult{0, 1000, 0}, fx.filter.get(), &replaced), Status::ok);
  EXPECT_GT(replaced, kParticleCount / 2);  // the landmark's rule (lenser): all but draws outside the field
  // A rule with no name is refused.
  FilterParams bad = kDefaultFilterParams;
  bad.line_reset = static_cast<ResetRule>(7);
  EXPECT_EQ(check_filter_params(bad), Status::invalid_argument);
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

// ------------------------------------------------------------------ the filter on walks

// A walk round the field's middle: steps of 80 mm, turning 6 deg a step, with
// the nearest wall and the nearest painted line read exactly each step.
TEST(Localization, SeededAtTheTruthItTracksExactReadingsWithin20mmAnd2deg) {
  Fixture fx;
  TruePose truth{-600, -300, 20};
  ASSERT_EQ(init_gaussian(17, kDefaultFilterParams, Pose{q4(truth.x), q4(truth.y), angle_of(truth.theta)}, q4(100),
                          10 * kQ16One, fx.filter.get()),
            Status::ok);
  double worst_mm = 0, worst_deg = 0;
  for (int step = 0; step < 60; ++step) {
    walk(&truth, 0, 80, 6);
    StepReadings r{};
    r.line_count = 2;
    r.lines[0] = exact_line_reading(truth, nearest_line(truth, true), LineKind::wall);
    r.lines[1] = exact_line_reading(truth, nearest_line(truth, false), LineKind::line);
    StepResult out{};
    ASSERT_EQ(srl_step(Odometry{0, q4(80), angle_of(6)}, r, fx.filter.get(), fx.workspace.get(), &out), Status::ok);
    if (step < 5) continue;  // the start's 100 mm / 10 deg spread first
    worst_mm = std::fmax(worst_mm, position_error(out.estimate, truth));
    worst_deg = std::fmax(worst_deg, heading_error(out.estimate, truth));
  }
  std::printf("  tracking, steps 5..59: worst %.1f mm, %.2f deg\n", worst_mm, worst_deg);
  EXPECT_LT(worst_mm, 20.0);
  EXPECT_LT(worst_deg, 2.0);
}

TEST(Localization, FromUniformThirtyLandmarkStepsConvergeWithin100mm) {
  Fixture fx;
  TruePose truth{400, -250, -60};
  ASSERT_EQ(init_uniform(23, kDefaultFilterParams, fx.filter.get()), Status::ok);
  StepResult out{};
  for (int step = 0; step < 30; ++step) {
    walk(&truth, 0, 40, 12);
    StepReadings r{};
    r.landmark_count = 1;
    r.landmarks[0] = exact_landmark_reading(truth, step % kLandmarkCount);
    ASSERT_EQ(srl_step(Odometry{0, q4(40), angle_of(12)}, r, fx.filter.get(), fx.workspace.get(), &out), Status::ok);
  }
  std::printf("  from uniform, after 30 landmark steps: %.1f mm, %.2f deg off\n", position_error(out.estimate, truth),
              heading_error(out.estimate, truth));
  EXPECT_LT(position_error(out.estimate, truth), 100.0);
}

TEST(Localization, AKidnappedRobotIsFoundAgainThroughTheReset) {
  Fixture fx;
  TruePose truth{-400, 300, 0};
  ASSERT_EQ(init_gaussian(29, kDefaultFilterParams, Pose{q4(truth.x), q4(truth.y), angle_of(truth.theta)}, q4(50),
                          5 * kQ16One, fx.filter.get()),
            Status::ok);
  const auto step = [&](int k) {
    StepReadings r{};
    r.landmark_count = 2;
    r.landmarks[0] = exact_landmark_reading(truth, k % kLandmarkCount);
    r.landmarks[1] = exact_landmark_reading(truth, (k + 3) % kLandmarkCount);
    StepResult out{};
    EXPECT_EQ(srl_step(Odometry{0, 0, Angle{0}}, r, fx.filter.get(), fx.workspace.get(), &out), Status::ok);
    return out;
  };
  for (int k = 0; k < 5; ++k) step(k);
  truth = TruePose{700, -400, 120};  // carried away: the odometry says nothing
  int found_at = -1;
  for (int k = 0; k < 30 && found_at < 0; ++k) {
    const StepResult out = step(k);
    if (position_error(out.estimate, truth) < 100 && heading_error(out.estimate, truth) < 10) found_at = k + 1;
  }
  std::printf("  kidnapped: found again after %d steps\n", found_at);
  ASSERT_GT(found_at, 0);
  EXPECT_LE(found_at, 10);
  EXPECT_GT(fx.filter->resets, 0);
}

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
  // A step with a reading: no particle can have made it, so all are re-placed from it.
  const TruePose truth{100, 100, 45};
  StepReadings r{};
  r.line_count = 1;
  r.lines[0] = exact_line_reading(truth, nearest_line(truth, true), LineKind::wall);
  StepResult out{};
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
  ASSERT_EQ(srl_step(Odometry{}, r, fx.filter.get(), fx.workspace.get(), &out), Status::ok);
  EXPECT_EQ(out.rejected, 1);
  EXPECT_EQ(out.replaced, 0);
  for (const Particle& p : fx.filter->particles) EXPECT_EQ(p.weight, kWeightTotal / kParticleCount);
  // A reading with no candidate in reach but possible in the field (a wall
  // 1.5 m away while every particle sits at the centre facing it) re-places samples.
  for (Particle& p : fx.filter->particles) p.pose = Pose{0, 0, Angle{0}};
  r.lines[0] = LineReading{LineKind::wall, q4(250), Angle{0}};
  ASSERT_EQ(srl_step(Odometry{}, r, fx.filter.get(), fx.workspace.get(), &out), Status::ok);
  EXPECT_EQ(out.rejected, 0);
  EXPECT_EQ(out.replaced, kParticleCount);
}

}  // namespace
}  // namespace turf
