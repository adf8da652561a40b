// Sensor Resetting Localization (include/turf/localization.hpp): weigh, the
// line and landmark likelihoods (eq. 4.3.14-4.3.18) on cases worked out by
// hand, and their tables.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/localization/likelihood_kernel.hpp"
#include "core/localization/line_kernel.hpp"
#include "core/localization/weight_update.hpp"
#include "localization_fixtures.hpp"
#include "turf/localization.hpp"
#include "turf/tables.hpp"

namespace turf {
namespace {

// ------------------------------------------------------------------ weigh

TEST(Localization, LineLikelihoodPeaksAtTheTruthAndFollowsEq4314) {
  FilterParams thesis = kDefaultFilterParams;  // sigma_zeta as eq. 4.3.13 prints it
  thesis.line_zeta_sd_scale = kQ16One;
  const TruePose truth{-500, 200, 70};
  const LineReading r = exact_line_reading(truth, 0, LineKind::wall);  // touch line 1, 700 mm away
  const Pose at{q4(truth.x), q4(truth.y), angle_of(truth.theta)};
  likelihood_q31 l0 = 0;
  ASSERT_EQ(line_likelihood(at, r, thesis, &l0), Status::ok);
  // At the truth: the candidate's peak over the 8 walls, 1 / (2 pi s_l s_z) / 8.
  const double sl = 0.0002 * 700 * 700 - 0.0869 * 700 + 19.695, sz = 0.0000007 * 700 * 700 + 0.0007 * 700 + 3.3993;
  const double peak = 1.0 / (2 * kPi * sl * sz) / 8 * 2147483648.0;
  EXPECT_NEAR(l0, peak, peak * 2e-3);
  // One sigma_lambda nearer the wall: exp(-1/2) of it, sigma_lambda at the
  // new lambda_j, sigma_zeta at the read lambda.
  const Pose nearer{q4(truth.x), q4(truth.y + sl), at.theta};
  likelihood_q31 l1 = 0;
  ASSERT_EQ(line_likelihood(nearer, r, thesis, &l1), Status::ok);
  const double lj = 700 - sl, slj = 0.0002 * lj * lj - 0.0869 * lj + 19.695;
  const double expected = 1.0 / (2 * kPi * slj * sz) / 8 * std::exp(-sl * sl / (2 * slj * slj)) * 2147483648.0;
  EXPECT_NEAR(l1, expected, expected * 5e-3);
  // Turned by 2 sigma_zeta: exp(-2).
  const Pose turned{at.x, at.y, angle_of(truth.theta + 2 * sz)};
  likelihood_q31 l2 = 0;
  ASSERT_EQ(line_likelihood(turned, r, thesis, &l2), Status::ok);
  EXPECT_NEAR(l2, peak * std::exp(-2.0), peak * std::exp(-2.0) * 5e-3);
  // 400 mm nearer (34 sd at lambda_j = 300 mm): 0.
  const Pose far{q4(truth.x), q4(truth.y + 400), at.theta};
  likelihood_q31 l3 = 1;
  ASSERT_EQ(line_likelihood(far, r, thesis, &l3), Status::ok);
  EXPECT_EQ(l3, 0u);
  // The default scale widens sigma_zeta: turned by 2 sigma_zeta is exp(-2 / 1.8^2), the peak 1 / 1.8.
  const double scale = kDefaultFilterParams.line_zeta_sd_scale / 65536.0;
  likelihood_q31 l4 = 0, l5 = 0;
  ASSERT_EQ(line_likelihood(at, r, kDefaultFilterParams, &l4), Status::ok);
  ASSERT_EQ(line_likelihood(turned, r, kDefaultFilterParams, &l5), Status::ok);
  EXPECT_NEAR(l4, peak / scale, peak / scale * 2e-3);
  EXPECT_NEAR(l5, peak / scale * std::exp(-2.0 / (scale * scale)), peak / scale * 5e-3);
}

TEST(Localization, ZetaDifferencesWrapAroundTheCircle) {
  // A reading at zeta = 179.9 deg against a candidate predicted at -179.9:
  // 0.2 deg apart, not 359.8 (spec NOTE).
  const TruePose truth{0, 0, -90 - 0.1};  // facing down: touch line 1 (y = 900) is behind, at 180.1 = -179.9 deg
  const LineReading exact = exact_line_reading(truth, 0, LineKind::wall);
  const LineReading off{LineKind::wall, exact.lambda, exact.zeta - angle_of(0.2)};
  likelihood_q31 a = 0, b = 0;
  const Pose at{q4(truth.x), q4(truth.y), angle_of(truth.theta)};
  ASSERT_EQ(line_likelihood(at, exact, kDefaultFilterParams, &a), Status::ok);
  ASSERT_EQ(line_likelihood(at, off, kDefaultFilterParams, &b), Status::ok);
  // The pair straddles +-180 deg: the candidate just above -180, the reading just below +180.
  EXPECT_NEAR(deg_of(exact.zeta), -179.9, 1e-3);
  EXPECT_NEAR(deg_of(off.zeta), 179.9, 1e-3);
  EXPECT_GT(b, a * 0.99);  // 0.2 deg is 0.05 sigma_zeta: exp(-0.001)
  EXPECT_LE(b, a);
}

TEST(Localization, EachKindWeighsItsOwnCandidates) {
  const TruePose truth{-700, -100, 0};
  const Pose at{q4(truth.x), q4(truth.y), angle_of(truth.theta)};
  const LineReading line = exact_line_reading(truth, 8, LineKind::line);  // penalty line 1 (x = -950), 250 mm
  likelihood_q31 as_line = 0, as_unknown = 0, as_wall = 1;
  ASSERT_EQ(line_likelihood(at, line, kDefaultFilterParams, &as_line), Status::ok);
  ASSERT_EQ(line_likelihood(at, LineReading{LineKind::unknown, line.lambda, line.zeta}, kDefaultFilterParams, &as_unknown), Status::ok);
  ASSERT_EQ(line_likelihood(at, LineReading{LineKind::wall, line.lambda, line.zeta}, kDefaultFilterParams, &as_wall), Status::ok);
  EXPECT_NEAR(as_unknown, as_line * 3.0 / 11.0, as_line * 0.01);  // 1/11 of the sum against 1/3
  EXPECT_EQ(as_wall, 0u);  // no wall 250 mm away in that direction
}

TEST(Localization, TheStagesWeightSumCarriesOutOfItsLowWord) {
  // weight_update::weight_sum adds in 32 bits and counts the carries: every
  // weight 2^32 - 1 (399 carries), sums that reach 2^32 exactly once, at the
  // last weight or the first pair, and any weights, against a 64-bit sum.
  Fixture fx;
  ParticleFilter& f = *fx.filter;
  Rng rng;
  rng_seed(31, &rng);
  const auto check = [&f]() {
    std::uint64_t plain = 0;
    for (const Particle& p : f.particles) plain += p.weight;
    EXPECT_EQ(weight_update::weight_sum(f), plain);
  };
  for (Particle& p : f.particles) p.weight = 0xFFFFFFFFu;
  check();
  EXPECT_EQ(weight_update::weight_sum(f), 400 * std::uint64_t{0xFFFFFFFFu});
  for (Particle& p : f.particles) p.weight = 0;
  EXPECT_EQ(weight_update::weight_sum(f), 0u);
  f.particles[kParticleCount - 1].weight = 1;
  f.particles[0].weight = 0xFFFFFFFFu;
  EXPECT_EQ(weight_update::weight_sum(f), std::uint64_t{1} << 32);
  f.particles[kParticleCount - 1].weight = 0, f.particles[1].weight = 1;
  EXPECT_EQ(weight_update::weight_sum(f), std::uint64_t{1} << 32);
  for (int trial = 0; trial < 50; ++trial) {
    for (Particle& p : f.particles) p.weight = rng_next(&rng) >> (trial % 32);
    check();
  }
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

// The reaches: for each kLineNoise interval, the least |lambda - lambda_j|
// whose t reaches 4 at the interval's smaller 1 / (sqrt 2 sigma_lambda), so
// that a pair at or beyond it has t >= 4 whatever the interpolation gives,
// and one below it may not; for each reading the least |zeta - zeta_j| whose
// t reaches 4 at its 1 / (sqrt 2 sigma_zeta); the window's half width from it.
TEST(Localization, LineReachIsTheLeastDifferenceWithTFour) {
  constexpr std::uint64_t kFour = std::uint64_t{1} << 32;  // t = 4 in q30
  for (int k = 0; k <= kLineNoiseSteps; ++k) {
    const LineNoiseEntry &e = kLineNoise.e[k], &next = kLineNoise.e[k < kLineNoiseSteps ? k + 1 : k];
    const std::uint64_t inv_l = std::min(e.inv_lambda_q30, next.inv_lambda_q30);
    EXPECT_GE(e.reach_lambda_q4 * inv_l, kFour) << k;
    EXPECT_LT((e.reach_lambda_q4 - 1) * inv_l, kFour) << k;
  }
  for (const uq16 scale : {uq16{kQ16One}, kDefaultFilterParams.line_zeta_sd_scale, uq16{4 * kQ16One}}) {
    for (mm_q4 l = 0; l <= kLineNoiseLimit; l += 7) {
      line_kernel::LineContext c{};
      ASSERT_TRUE(line_kernel::make_context(LineReading{LineKind::unknown, l, Angle{0}}, scale, &c));
      const std::uint64_t inv_z = c.zeta_noise.inv_zeta_q30, reach = c.zeta_noise.reach_zeta;
      EXPECT_GE(reach * inv_z, kFour) << l;
      EXPECT_LT((reach - 1) * inv_z, kFour) << l;
    }
  }
  // The window's half width: a foot k classes off is at least (2k - 1) 22.5
  // deg away. With the thesis's sigma_zeta its own class alone below 537
  // mm (reach 22.5 deg), one class on each side below 3,027 mm (67.5 deg);
  // with the default scale 1.8 one class below 1,705 mm, two below 2,850.
  const auto width_at = [](double mm, uq16 scale) {
    line_kernel::LineContext c{};
    EXPECT_TRUE(line_kernel::make_context(LineReading{LineKind::wall, q4(mm), Angle{0}}, scale, &c));
    return line_kernel::window_half_width(c);
  };
  EXPECT_EQ(width_at(530, kQ16One), 0);
  EXPECT_EQ(width_at(545, kQ16One), 1);
  EXPECT_EQ(width_at(3020, kQ16One), 1);
  EXPECT_EQ(width_at(3035, kQ16One), 2);
  const uq16 d = kDefaultFilterParams.line_zeta_sd_scale;
  EXPECT_EQ(width_at(0, d), 1);
  EXPECT_EQ(width_at(1700, d), 1);
  EXPECT_EQ(width_at(1710, d), 2);
  EXPECT_EQ(width_at(2840, d), 2);
  EXPECT_EQ(width_at(2860, d), 3);
  EXPECT_EQ(width_at(4096, 4 * kQ16One), line_kernel::kWindowAll);
  // At 1 m: sigma_lambda 132.8 mm, sigma_zeta 4.80 deg; t = 4 at 5.66 sigma.
  EXPECT_NEAR(kLineNoise.e[62].reach_lambda_q4 / 16.0, 4 * std::sqrt(2.0) * 132.8, 4 * std::sqrt(2.0) * 3.0);
  line_kernel::LineContext c{};
  ASSERT_TRUE(line_kernel::make_context(LineReading{LineKind::wall, 1000 * 16, Angle{0}}, kQ16One, &c));
  EXPECT_NEAR(c.zeta_noise.reach_zeta * 360.0 / 1048576.0, 4 * std::sqrt(2.0) * 4.80, 0.01);
}

// weigh_line sums candidate by candidate over the cloud (weigh_line.cpp),
// line_likelihood particle by particle: the same likelihoods to the bit.
// weigh_line's likelihood of every particle against line_likelihood's of its
// pose (every candidate), the filter left as it was: the count of non-zero
// likelihoods compared, or -1 (with a failure) at the first that differs.
int weigh_matches_line_likelihood(const LineReading& r, Fixture* fx) {
  const ParticleFilter before = *fx->filter;
  WeighResult w{};
  const Status status = weigh_line(r, fx->filter.get(), fx->workspace.get(), &w);
  *fx->filter = before;
  if (status != Status::ok) {
    ADD_FAILURE() << "weigh_line refused the reading";
    return -1;
  }
  int nonzero = 0;
  for (int i = 0; i < kParticleCount; ++i) {
    likelihood_q31 one = 0;
    const Pose& p = before.particles[i].pose;
    if (line_likelihood(p, r, before.params, &one) != Status::ok || fx->workspace->likelihood[i] != one) {
      ADD_FAILURE() << "particle " << i << " at (" << p.x << ", " << p.y << ") theta " << p.theta.bam << ": "
                    << fx->workspace->likelihood[i] << " against " << one << " (kind " << static_cast<int>(r.kind)
                    << ", lambda " << r.lambda << ", zeta " << r.zeta.bam << ")";
      return -1;
    }
    nonzero += one != 0 ? 1 : 0;
  }
  return nonzero;
}

TEST(Localization, WeighLineGivesEachParticleItsLineLikelihood) {
  Fixture fx;
  ASSERT_EQ(init_uniform(21, kDefaultFilterParams, fx.filter.get()), Status::ok);
  const TruePose truth{-250, 380, 160};
  int nonzero = 0;
  for (int j = 0; j < kFieldLineCount; ++j) {
    for (LineKind kind : {LineKind::wall, LineKind::line, LineKind::unknown}) {
      const int n = weigh_matches_line_likelihood(exact_line_reading(truth, j, kind), &fx);
      ASSERT_GE(n, 0) << "line " << j;
      nonzero += n;
    }
  }
  EXPECT_GT(nonzero, 1000);  // the comparison saw real likelihoods, not only zeros
}

// weigh_line tests a sample strictly inside the walls against its window
// only (line_kernel.hpp): samples on and 1/16 mm beside every edge its rows
// depend on (the walls, the cut corners, the zones' x = -950, 0, 950), and
// zeta + theta on and 1 unit beside every boundary of the foot classes,
// against readings near and far (windows of every width, with the thesis's
// sigma_zeta and the default scale), get the bits of all the candidates; so
// do samples outside, which take every candidate.
TEST(Localization, WeighLineWindowGivesTheBitsOfEveryCandidate) {
  std::vector<Pose> at;
  const std::int32_t xs[] = {-1400 * 16 - 1, -1400 * 16, -1400 * 16 + 1, -1200 * 16, -950 * 16 - 1, -950 * 16, -1,
                             0, 300 * 16 + 7, 950 * 16 - 1, 950 * 16, 1400 * 16 - 1, 1400 * 16, 1500 * 16,
                             1500 * 16 + 1, -1500 * 16};
  const std::int32_t ys[] = {-900 * 16 - 1, -900 * 16, -900 * 16 + 1, -600 * 16, 0, 550 * 16 + 3, 900 * 16 - 1,
                             900 * 16, 1000 * 16, 1000 * 16 + 1, -1000 * 16};
  for (const std::int32_t x : xs) {
    for (const std::int32_t y : ys) at.push_back(Pose{x, y, Angle{0}});
  }
  // On the cut corners' lines and the region's corners, and 1/16 mm either side (2 inside).
  for (const std::int32_t sum : {2000 * 16, 2100 * 16}) {
    for (const std::int32_t x : {1100 * 16, 1250 * 16, -1300 * 16}) {
      for (const std::int32_t d : {-2, -1, 0, 1}) {
        const std::int32_t y = sum - (x < 0 ? -x : x) + d;
        at.push_back(Pose{x, y, Angle{0}});
        at.push_back(Pose{x, -y, Angle{0}});
      }
    }
  }
  // zeta + theta: each class boundary (22.5 deg past a multiple of 45) and
  // one unit either side, and each class's own direction.
  std::vector<std::uint32_t> directions;
  for (std::uint32_t k = 0; k < 8; ++k) {
    for (const std::uint32_t d : {0xFFFFFFFFu, 0u, 1u}) directions.push_back((k << 29) + (1u << 28) + d);
    directions.push_back(k << 29);
  }
  Fixture fx;
  ASSERT_EQ(init_uniform(3, kDefaultFilterParams, fx.filter.get()), Status::ok);
  std::int64_t compared = 0, nonzero = 0;
  for (const uq16 scale : {uq16{kQ16One}, kDefaultFilterParams.line_zeta_sd_scale})
  for (LineKind kind : {LineKind::wall, LineKind::line, LineKind::unknown}) {
    fx.filter->params.line_zeta_sd_scale = scale;
    for (const double lambda_mm : {0.0, 300.0, 1200.0, 1750.0, 2800.0, 4500.0}) {
      for (const double zeta_deg : {-80.0, -30.0, 0.0, 45.0, 90.0}) {
        const LineReading r{kind, q4(lambda_mm), angle_of(zeta_deg)};
        std::size_t next = 0;
        while (next < at.size() * directions.size()) {
          for (int i = 0; i < kParticleCount; ++i, ++next) {
            const std::size_t n = next % (at.size() * directions.size());
            Pose p = at[n / directions.size()];
            p.theta = Angle{directions[n % directions.size()]} - r.zeta;
            fx.filter->particles[i] = Particle{p, kWeightTotal / kParticleCount};
          }
          const int n = weigh_matches_line_likelihood(r, &fx);
          ASSERT_GE(n, 0) << "lambda " << lambda_mm << " mm, zeta " << zeta_deg << " deg, scale " << scale;
          compared += kParticleCount;
          nonzero += n;
        }
      }
    }
  }
  EXPECT_GT(compared, 400000);
  EXPECT_GT(nonzero, compared / 20);  // real likelihoods, not only zeros
}

TEST(Localization, LandmarkLikelihoodPeaksAtTheTruth) {
  const TruePose truth{200, 100, 30};
  const LandmarkReading r = exact_landmark_reading(truth, 2);  // pink/yellow at (1350, 1100)
  const Pose at{q4(truth.x), q4(truth.y), angle_of(truth.theta)};
  likelihood_q31 l0 = 0, l1 = 0, l2 = 0;
  ASSERT_EQ(landmark_likelihood(at, r, kDefaultFilterParams, &l0), Status::ok);
  const double d = mm_of(r.distance), sd = kDefaultFilterParams.landmark_distance_sd / 65536.0 * d,
               sb = kDefaultFilterParams.landmark_bearing_sd_deg_q16 / 65536.0;
  ASSERT_GT(sd, kDefaultFilterParams.landmark_distance_sd_min / 16.0);  // the share, not the floor, at this distance
  const double peak = 1.0 / (2 * kPi * sd * sb) * 2147483648.0;
  EXPECT_NEAR(l0, peak, peak * 3e-3);
  // Turned by one bearing sd: exp(-1/2).
  ASSERT_EQ(landmark_likelihood(Pose{at.x, at.y, angle_of(truth.theta + sb)}, r, kDefaultFilterParams, &l1),
            Status::ok);
  EXPECT_NEAR(l1, peak * std::exp(-0.5), peak * 5e-3);
  // One distance sd farther from the landmark, along the read direction: exp(-1/2) too.
  const double direction = (truth.theta + angle_to_deg_q16(r.bearing) / 65536.0) * kPi / 180;
  const Pose back{q4(truth.x - sd * std::cos(direction)), q4(truth.y - sd * std::sin(direction)), at.theta};
  likelihood_q31 l3 = 0;
  ASSERT_EQ(landmark_likelihood(back, r, kDefaultFilterParams, &l3), Status::ok);
  EXPECT_NEAR(l3, peak * std::exp(-0.5), peak * 5e-3);
  // One bearing sd's distance across it (d sigma_b, the model's reading of a bearing error): the same.
  const double across = d * sb * kPi / 180;
  const Pose aside{q4(truth.x + across * std::sin(direction)), q4(truth.y - across * std::cos(direction)), at.theta};
  likelihood_q31 l4 = 0;
  ASSERT_EQ(landmark_likelihood(aside, r, kDefaultFilterParams, &l4), Status::ok);
  EXPECT_NEAR(l4, peak * std::exp(-0.5), peak * 5e-3);
  // Another landmark's reading from here: nothing.
  ASSERT_EQ(landmark_likelihood(at, exact_landmark_reading(truth, 3), kDefaultFilterParams, &l2), Status::ok);
  likelihood_q31 other = 0;
  ASSERT_EQ(landmark_likelihood(at, LandmarkReading{2, exact_landmark_reading(truth, 3).distance,
                                                    exact_landmark_reading(truth, 3).bearing},
                                kDefaultFilterParams, &other),
            Status::ok);
  EXPECT_EQ(other, 0u);
}

}  // namespace
}  // namespace turf
