// Sensor Resetting Localization against its double reference
// (src/reference/localization.hpp), stage by stage with identical inputs: the
// core's particles, readings and random draws converted exactly to double.
//
//   tables    kSinTable, kGaussQuantiles, kExp2Table, line_noise against libm
//             and the printed formulas, each within its stated bound
//   spread    step_spread equal to the documented rounding of the formula
//   predict   every pose equal to eq. 4.3.5 in double rounded to 1/16 mm,
//             theta bit for bit, except where the double value lies within
//             the core's trig error of a rounding tie (counted)
//   weigh     likelihoods within the stated relative bound where they
//             matter (at least 1e-3 of the reading's best), within the
//             stated share of the best everywhere
//   normalize weights within the stated bound of eq. 4.2.1-4.2.2 in double
//   re-place  the chosen samples bit for bit
//   estimate  within 1 mm and 0.1 deg
//   draws     the samples drawn from readings within 0.3 mm and 0.001 deg
//   whole     the fixed and the double filter on the same readings: their
//             estimates compared (the ideal end-to-end comparison)
//
// Every worst error is printed. Under qemu (mips, mipsel) the scenario counts
// are divided by kStride. Here: weigh, normalize, re-place, estimate and the
// draws; the tables in test_localization_differential_tables.cpp, spread and
// predict in test_localization_differential_predict.cpp, the whole filter in
// test_localization_differential_end_to_end.cpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <memory>
#include <vector>

#include "localization_differential_fixtures.hpp"
#include "reference/localization.hpp"
#include "turf/localization.hpp"

namespace turf {
namespace {

std::vector<ref::PoseD> poses_of(const ParticleFilter& f) {
  std::vector<ref::PoseD> out;
  for (const Particle& p : f.particles) out.push_back(ref::from_core(p.pose));
  return out;
}
std::vector<double> weights_of(const ParticleFilter& f) {
  std::vector<double> out;
  for (const Particle& p : f.particles) out.push_back(p.weight);
  return out;
}

// ------------------------------------------------------------------ scenarios

// Particles around a truth and over the whole field: the first half Gaussian
// (sd 150 mm, 15 deg), the second uniform.
void spread_particles(std::uint32_t seed, const ref::PoseD& truth, ParticleFilter* f) {
  auto other = std::make_unique<ParticleFilter>();
  ASSERT_EQ(init_uniform(seed + 1, kDefaultFilterParams, other.get()), Status::ok);
  ASSERT_EQ(init_gaussian(seed, kDefaultFilterParams, Pose{q4(truth.x), q4(truth.y), angle_of(truth.theta)},
                          150 * kMmOne, 15 * kQ16One, f),
            Status::ok);
  for (int i = kParticleCount / 2; i < kParticleCount; ++i) f->particles[i] = other->particles[i];
}

// ------------------------------------------------------------------ weigh

// Likelihood errors over many (reading, particle) pairs.
struct LikelihoodTally {
  long pairs = 0, mattering = 0, readings = 0, zero_where_ref_matters = 0;
  double worst_rel = 0, worst_abs_share = 0, worst_best_rel = 0;
  void add(double core, double exact, double best) {
    ++pairs;
    worst_abs_share = std::max(worst_abs_share, std::fabs(core - exact) / best);
    if (exact >= 1e-3 * best) {
      ++mattering;
      // Beyond 2 units of the format (the density's and the mixture's truncations).
      worst_rel = std::max(worst_rel, (std::fabs(core - exact) - 2) / exact);
      if (core == 0) ++zero_where_ref_matters;
    }
  }
};

constexpr double kMatterShare = 1e-3;  // "where it matters": at least this share of the reading's best
// At 1e-3 of the best the exponent is 6.9 and t_lambda up to 2.63: lambda_j
// on the 1/16 mm grid (u rounded, the corners' rho 1000 sqrt 2 rounded to
// 1414.1875 mm: up to 0.057 mm off) moves the exponent by up to 2 t 0.057 /
// (sqrt 2 sigma_lambda) = 0.021 at the smallest sigma_lambda (10.25 mm), the
// interpolated 1 / sigma by up to 1e-3 more.
constexpr double kLineRelativeBound = 0.03;

TEST(LocalizationDifferential, LineLikelihoodsWithinTheStatedBound) {
  Fixture fx;
  Rng r{};
  rng_seed(303, &r);
  LikelihoodTally kinds[3];
  for (int s = 0; s < 60 / kStride; ++s) {
    const ref::PoseD truth = random_truth(&r);
    spread_particles(static_cast<std::uint32_t>(1000 + s), truth, fx.filter.get());
    for (const LineKind kind : {LineKind::wall, LineKind::line, LineKind::unknown}) {
      LikelihoodTally& t = kinds[static_cast<int>(kind)];
      const LineReading reading = line_reading(truth, kind, s % 4 != 0, &r);
      const ref::LineReadingD rd = ref::from_core(reading);
      const double best = ref::line_best(rd, kDefaultFilterParams) * ref::kLikelihoodScale;
      WeighResult w{};
      ASSERT_EQ(weigh_line(reading, fx.filter.get(), fx.workspace.get(), &w), Status::ok);
      t.worst_best_rel = std::max(t.worst_best_rel, std::fabs(w.best - best) / best);
      ++t.readings;
      for (int i = 0; i < kParticleCount; ++i) {
        likelihood_q31 l = 0;
        ASSERT_EQ(line_likelihood(fx.filter->particles[i].pose, reading, kDefaultFilterParams, &l), Status::ok);
        ASSERT_EQ(l, fx.workspace->likelihood[i]);  // weigh_line's likelihoods are line_likelihood's
        t.add(l, ref::line_likelihood(ref::from_core(fx.filter->particles[i].pose), rd, kDefaultFilterParams) * ref::kLikelihoodScale, best);
      }
      for (Particle& p : fx.filter->particles) p.weight = kWeightTotal / kParticleCount;
    }
  }
  const char* names[3] = {"wall", "line", "unknown"};
  for (int k = 0; k < 3; ++k) {
    const LikelihoodTally& t = kinds[k];
    std::printf("  line likelihood (%s): %ld readings, %ld particles; %ld at >= %.0e of the best: worst relative error "
                "beyond 2 units %.2e (%ld of them 0 in the core); everywhere worst |core - exact| %.2e of the best; "
                "the best within %.2e\n",
                names[k], t.readings, t.pairs, t.mattering, kMatterShare, t.worst_rel, t.zero_where_ref_matters,
                t.worst_abs_share, t.worst_best_rel);
    EXPECT_GT(t.mattering, t.readings * 20);
    EXPECT_LE(t.worst_rel, kLineRelativeBound);
    EXPECT_EQ(t.zero_where_ref_matters, 0);
    EXPECT_LE(t.worst_abs_share, 2e-3);
    EXPECT_LE(t.worst_best_rel, 2e-3);  // the peak interpolated linearly over 16 mm
  }
}

TEST(LocalizationDifferential, LandmarkLikelihoodsWithinTheStatedBound) {
  Fixture fx;
  Rng r{};
  rng_seed(404, &r);
  LikelihoodTally t;
  FilterParams other = kDefaultFilterParams;
  other.landmark_bearing_sd_deg_q16 = 10 * kQ16One;
  other.landmark_distance_sd = 3277;  // 5 %
  other.landmark_distance_sd_min = 50 * kMmOne;
  for (int s = 0; s < 60 / kStride; ++s) {
    const ref::PoseD truth = random_truth(&r);
    spread_particles(static_cast<std::uint32_t>(2000 + s), truth, fx.filter.get());
    for (int k = 0; k < kLandmarkCount; k += 2) {
      const FilterParams& p = (s + k) % 3 == 0 ? other : kDefaultFilterParams;
      fx.filter->params = p;
      const LandmarkReading reading = landmark_reading(truth, (k + s) % kLandmarkCount, p, s % 4 != 0, &r);
      const ref::LandmarkReadingD rd = ref::from_core(reading);
      const double best = ref::landmark_best(rd, p) * ref::kLikelihoodScale;
      WeighResult w{};
      ASSERT_EQ(weigh_landmark(reading, fx.filter.get(), fx.workspace.get(), &w), Status::ok);
      t.worst_best_rel = std::max(t.worst_best_rel, std::fabs(w.best - best) / best);
      ++t.readings;
      for (int i = 0; i < kParticleCount; ++i) {
        likelihood_q31 l = 0;
        ASSERT_EQ(landmark_likelihood(fx.filter->particles[i].pose, reading, p, &l), Status::ok);
        ASSERT_EQ(l, fx.workspace->likelihood[i]);
        t.add(l, ref::landmark_likelihood(ref::from_core(fx.filter->particles[i].pose), rd, p) * ref::kLikelihoodScale,
              best);
      }
      for (Particle& q : fx.filter->particles) q.weight = kWeightTotal / kParticleCount;
    }
  }
  std::printf("  landmark likelihood: %ld readings, %ld particles; %ld at >= %.0e of the best: worst relative error "
              "beyond 2 units %.2e (%ld of them 0 in the core); everywhere worst |core - exact| %.2e of the best; "
              "the best within %.2e\n",
              t.readings, t.pairs, t.mattering, kMatterShare, t.worst_rel, t.zero_where_ref_matters, t.worst_abs_share,
              t.worst_best_rel);
  EXPECT_GT(t.mattering, t.readings * 20);
  EXPECT_LE(t.worst_rel, 0.015);
  EXPECT_EQ(t.zero_where_ref_matters, 0);
  EXPECT_LE(t.worst_abs_share, 2e-3);
  // sigma_d on the 1/16 mm grid: half a unit in 320 at the 20 mm floor, 1.56e-3 (2 pi as 710 / 113: 8.5e-8).
  EXPECT_LE(t.worst_best_rel, 1.6e-3);
}

// ------------------------------------------------------------------ normalize, re-place, estimate

// The weighed filters of the three checks below: particles spread around a
// truth with uneven weights, weighed by one reading (line or landmark).
struct Weighed {
  WeighResult result;
  std::vector<double> weights_before, likelihoods;
};

Weighed weigh_scenario(int s, Rng* r, Fixture* fx) {
  Weighed out{};
  const ref::PoseD truth = random_truth(r);
  spread_particles(static_cast<std::uint32_t>(3000 + s), truth, fx->filter.get());
  for (Particle& p : fx->filter->particles) p.weight = static_cast<weight_q31>(2684354 + rng_below(r, 5368709));
  out.weights_before = weights_of(*fx->filter);
  if (s % 3 == 2) {
    weigh_landmark(landmark_reading(truth, s % kLandmarkCount, kDefaultFilterParams, true, r), fx->filter.get(),
                   fx->workspace.get(), &out.result);
  } else {
    weigh_line(line_reading(truth, static_cast<LineKind>(s % 3 == 0 ? 0 : 2), true, r), fx->filter.get(),
               fx->workspace.get(), &out.result);
  }
  for (int i = 0; i < kParticleCount; ++i) out.likelihoods.push_back(fx->workspace->likelihood[i]);
  return out;
}

TEST(LocalizationDifferential, WeighAndNormalizeFollowEq421And422) {
  Fixture fx;
  Rng r{};
  rng_seed(505, &r);
  long filters = 0, weights = 0;
  double worst_abs = 0, worst_rel_big = 0, worst_mean = 0, worst_excess = -1e9;
  for (int s = 0; s < 90 / kStride; ++s) {
    const Weighed w = weigh_scenario(s, &r, &fx);
    const ref::WeighD e = ref::weigh(w.weights_before, w.likelihoods, kTwo31);
    ASSERT_EQ(w.result.nonzero, e.nonzero);
    if (e.nonzero == 0) continue;
    worst_mean = std::max(worst_mean, std::fabs(w.result.mean - e.mean));
    ASSERT_EQ(normalize_weights(fx.filter.get()), Status::ok);
    std::uint64_t sum = 0;
    for (int i = 0; i < kParticleCount; ++i) {
      const double core = fx.filter->particles[i].weight, exact = e.weights[static_cast<std::size_t>(i)];
      sum += fx.filter->particles[i].weight;
      worst_abs = std::max(worst_abs, std::fabs(core - exact));
      // The products' scaling truncates each (< 1 unit after the scale), their
      // sum by < N units of 2^30 (3.7e-7 relative), the reciprocal and the
      // last product by < 1 unit each: |core - exact| < 3.8e-7 exact + 3.
      worst_excess = std::max(worst_excess, std::fabs(core - exact) - 3.8e-7 * exact - 3);
      if (exact >= kTwo31 / kParticleCount / 100) worst_rel_big = std::max(worst_rel_big, std::fabs(core - exact) / exact);
      ++weights;
    }
    ASSERT_LE(sum, kWeightTotal);
    ASSERT_GE(sum, kWeightTotal - 2u * kParticleCount);
    ++filters;
  }
  std::printf("  weigh + normalize: %ld filters, %ld weights: worst |core - exact| %.1f units of 2^-31 (relative "
              "%.2e where >= 1/%d of the mean; worst |core - exact| - (3.8e-7 exact + 3) %.2f); weighted mean "
              "likelihood within %.2f units\n",
              filters, weights, worst_abs, worst_rel_big, 100, worst_excess, worst_mean);
  EXPECT_LE(worst_excess, 0.0);
  EXPECT_LE(worst_mean, 1.0);
}

TEST(LocalizationDifferential, ResamplingIsBitForBit) {
  Fixture fx;
  Rng r{};
  rng_seed(606, &r);
  long filters = 0, samples = 0, distinct = 0;
  for (int s = 0; s < 150 / kStride; ++s) {
    if (s % 3 == 0) {
      const Weighed w = weigh_scenario(s, &r, &fx);
      if (w.result.nonzero == 0) continue;
      ASSERT_EQ(normalize_weights(fx.filter.get()), Status::ok);
    } else {
      // A caller's own weights: small, with zeros, or summing far beyond 2^32.
      ASSERT_EQ(init_uniform(static_cast<std::uint32_t>(s), kDefaultFilterParams, fx.filter.get()), Status::ok);
      for (Particle& p : fx.filter->particles) {
        const std::uint32_t u = rng_next(&r);
        p.weight = s % 3 == 1 ? (u % 7 == 0 ? 0u : u % 1000u) : u;
      }
    }
    std::vector<std::uint32_t> weights;
    for (const Particle& p : fx.filter->particles) weights.push_back(p.weight);
    std::vector<Pose> before;
    for (const Particle& p : fx.filter->particles) before.push_back(p.pose);
    Rng offset = fx.filter->rng;
    const std::vector<int> idx = ref::resample_indices(weights, rng_next(&offset));
    ASSERT_EQ(idx.size(), static_cast<std::size_t>(kParticleCount));
    ASSERT_EQ(replace_particles(fx.filter.get(), fx.workspace.get()), Status::ok);
    ASSERT_EQ(std::memcmp(&offset, &fx.filter->rng, sizeof offset), 0);  // one draw
    for (int k = 0; k < kParticleCount; ++k) {
      const Pose& want = before[static_cast<std::size_t>(idx[static_cast<std::size_t>(k)])];
      const Pose& got = fx.filter->particles[k].pose;
      ASSERT_TRUE(got.x == want.x && got.y == want.y && got.theta == want.theta) << "filter " << s << " sample " << k;
      ASSERT_EQ(fx.filter->particles[k].weight, kWeightTotal / kParticleCount);
      distinct += k == 0 || idx[static_cast<std::size_t>(k)] != idx[static_cast<std::size_t>(k - 1)];
      ++samples;
    }
    ++filters;
  }
  std::printf("  re-place: %ld filters, %ld samples chosen bit for bit (%ld distinct parents)\n", filters, samples,
              distinct);
  EXPECT_GT(filters, 100 / kStride);
}

TEST(LocalizationDifferential, EstimateWithin1mmAnd0p1deg) {
  Fixture fx;
  Rng r{};
  rng_seed(707, &r);
  long filters = 0;
  double worst_xy = 0, worst_theta = 0, worst_sd_xy = 0, worst_sd_theta = 0;
  for (int s = 0; s < 120 / kStride; ++s) {
    if (s % 2 == 0) {
      const Weighed w = weigh_scenario(s, &r, &fx);
      if (w.result.nonzero == 0) continue;
      ASSERT_EQ(normalize_weights(fx.filter.get()), Status::ok);
    } else {
      // Clouds of every spread, some straddling +-180 deg, with uneven weights.
      const ref::PoseD centre{uniform(&r, -1200, 1200), uniform(&r, -700, 700), s % 4 == 1 ? 179.0 : uniform(&r, -180, 180)};
      ASSERT_EQ(init_gaussian(static_cast<std::uint32_t>(s), kDefaultFilterParams,
                              Pose{q4(centre.x), q4(centre.y), angle_of(centre.theta)},
                              static_cast<mm_q4>(rng_below(&r, 800 * kMmOne)), static_cast<std::int32_t>(rng_below(&r, 60 * kQ16One)),
                              fx.filter.get()),
                Status::ok);
      for (Particle& p : fx.filter->particles) p.weight = rng_below(&r, 10000000);
    }
    PoseEstimate e{};
    ASSERT_EQ(estimate_pose(*fx.filter, &e), Status::ok);
    const ref::EstimateD d = ref::estimate(poses_of(*fx.filter), weights_of(*fx.filter));
    ASSERT_TRUE(d.ok);
    worst_xy = std::max({worst_xy, std::fabs(e.mean.x / 16.0 - d.mean.x), std::fabs(e.mean.y / 16.0 - d.mean.y)});
    worst_theta = std::max(worst_theta, std::fabs(ref::wrap_deg(ref::deg_of(e.mean.theta) - d.mean.theta)));
    worst_sd_xy = std::max({worst_sd_xy, std::fabs(e.sd_x / 16.0 - d.sd_x), std::fabs(e.sd_y / 16.0 - d.sd_y)});
    worst_sd_theta = std::max(worst_sd_theta, std::fabs(e.sd_theta_deg_q16 / 65536.0 - d.sd_theta));
    ++filters;
  }
  std::printf("  estimate: %ld filters: worst |core - exact| mean %.4f mm, %.5f deg; sd %.4f mm, %.5f deg\n", filters,
              worst_xy, worst_theta, worst_sd_xy, worst_sd_theta);
  EXPECT_LE(worst_xy, 1.0);
  EXPECT_LE(worst_theta, 0.1);
  EXPECT_LE(worst_sd_xy, 1.0);
  EXPECT_LE(worst_sd_theta, 0.1);
}

// ------------------------------------------------------------------ draws from readings

TEST(LocalizationDifferential, DrawsFromReadingsWithin0p3mmAnd0p001deg) {
  Rng r{};
  rng_seed(808, &r);
  long draws = 0, both_failed = 0, disagreed = 0;
  double worst_xy = 0, worst_theta = 0;
  for (int s = 0; s < 4000 / kStride; ++s) {
    const ref::PoseD truth = random_truth(&r);
    Rng core_rng{}, ref_rng{};
    rng_seed(static_cast<std::uint32_t>(s), &core_rng);
    ref_rng = core_rng;
    Pose p{};
    ref::PoseD q{0, 0, 0};
    Status got = Status::ok;
    bool want = false;
    if (s % 4 == 3) {
      const LandmarkReading reading = landmark_reading(truth, s % kLandmarkCount, kDefaultFilterParams, true, &r);
      got = draw_from_landmark(reading, kDefaultFilterParams, 8, &core_rng, &p);
      want = ref::draw_from_landmark(ref::from_core(reading), kDefaultFilterParams, 8, &ref_rng, &q);
    } else {
      const LineReading reading = line_reading(truth, static_cast<LineKind>(s % 3), true, &r);
      got = draw_from_line(reading, 8, &core_rng, &p);
      want = ref::draw_from_line(ref::from_core(reading), 8, &ref_rng, &q);
    }
    const bool same_draws = std::memcmp(&core_rng, &ref_rng, sizeof core_rng) == 0;
    if ((got == Status::ok) != want || !same_draws) {
      ++disagreed;  // a sample within the rounding of the field's edge
      continue;
    }
    if (!want) {
      ++both_failed;
      continue;
    }
    worst_xy = std::max({worst_xy, std::fabs(p.x / 16.0 - q.x), std::fabs(p.y / 16.0 - q.y)});
    worst_theta = std::max(worst_theta, std::fabs(ref::wrap_deg(ref::deg_of(p.theta) - q.theta)));
    ++draws;
  }
  std::printf("  draws: %ld samples within %.4f mm, %.6f deg; %ld readings drew nothing in either; %ld disagreed on "
              "the field's edge\n",
              draws, worst_xy, worst_theta, both_failed, disagreed);
  EXPECT_LE(worst_xy, 0.3);
  EXPECT_LE(worst_theta, 0.001);
  EXPECT_LE(disagreed, draws / 500 + 1);
}

}  // namespace
}  // namespace turf
