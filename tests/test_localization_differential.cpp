// Sensor Resetting Localization against its double reference
// (src/reference/localization.hpp), stage by stage with identical inputs: the
// core's particles, readings and random draws converted exactly to double.
//
//   tables    kSinTable, kGaussQuantiles, kExp2Table, kLineNoise against libm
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
// are divided by kStride.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <memory>
#include <vector>

#include "reference/localization.hpp"
#include "turf/localization.hpp"
#include "turf/tables.hpp"

namespace turf {
namespace {

#if defined(__mips__)
constexpr int kStride = 5;  // qemu is 20-50 times slower
#else
constexpr int kStride = 1;
#endif

constexpr double kPi = 3.14159265358979323846;
constexpr double kTwo31 = 2147483648.0;
constexpr double kTwo32 = 4294967296.0;

mm_q4 q4(double mm) { return static_cast<mm_q4>(std::floor(mm * 16 + 0.5)); }
Angle angle_of(double deg) { return Angle{ref::bam_of(deg)}; }
double uniform(Rng* r) { return rng_next(r) / kTwo32; }
double uniform(Rng* r, double lo, double hi) { return lo + (hi - lo) * uniform(r); }
double normal(Rng* r) { return gauss_q12(r) / 4096.0; }

struct Fixture {
  std::unique_ptr<ParticleFilter> filter = std::make_unique<ParticleFilter>();
  std::unique_ptr<FilterWorkspace> workspace = std::make_unique<FilterWorkspace>();
};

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

// A true pose inside the field, 100 mm from its edges.
ref::PoseD random_truth(Rng* r) {
  for (;;) {
    const double x = uniform(r, -1300, 1300), y = uniform(r, -800, 800);
    if (std::fabs(x) + std::fabs(y) <= 1850) return ref::PoseD{x, y, uniform(r, -180, 180)};
  }
}

// The candidates of a kind, as eq. 4.3.16-4.3.18.
void candidates(LineKind kind, int* first, int* count) {
  *first = kind == LineKind::line ? 8 : 0;
  *count = kind == LineKind::wall ? 8 : kind == LineKind::line ? 3 : kFieldLineCount;
}

// A reading of a line of `kind` seen from the truth: one in front of the
// robot (|zeta| < 80 deg) within 2.5 m if any, else the nearest; lambda and
// zeta with the noise of eq. 4.3.12-4.3.13 when `noisy`.
LineReading line_reading(const ref::PoseD& truth, LineKind kind, bool noisy, Rng* r) {
  int first = 0, count = 0;
  candidates(kind, &first, &count);
  std::vector<int> visible;
  int nearest = first;
  for (int j = first; j < first + count; ++j) {
    const ref::CandidateD c = ref::line_candidate(truth, j);
    if (c.lambda_j < 2500 && std::fabs(ref::wrap_deg(c.zeta_j)) < 80) visible.push_back(j);
    if (c.lambda_j < ref::line_candidate(truth, nearest).lambda_j) nearest = j;
  }
  const int j = visible.empty() ? nearest
                                : visible[static_cast<std::size_t>(rng_below(r, static_cast<std::uint32_t>(visible.size())))];
  const ref::CandidateD c = ref::line_candidate(truth, j);
  const ref::LineSigmaD s = ref::line_sigma(c.lambda_j);
  const double lambda = std::max(0.0, c.lambda_j + (noisy ? normal(r) * s.lambda : 0.0));
  const double zeta = c.zeta_j + (noisy ? normal(r) * s.zeta : 0.0);
  return LineReading{kind, q4(lambda), angle_of(zeta)};
}

// A landmark reading with the landmark model's noise (FilterParams) when `noisy`.
LandmarkReading landmark_reading(const ref::PoseD& truth, int k, const FilterParams& p, bool noisy, Rng* r) {
  const double lx = kLandmarks[k].x / 65536.0, ly = kLandmarks[k].y / 65536.0;
  const double d = std::hypot(lx - truth.x, ly - truth.y);
  const double bearing = std::atan2(ly - truth.y, lx - truth.x) * 180 / kPi - truth.theta;
  const double sd = std::max(p.landmark_distance_sd / 65536.0 * d, p.landmark_distance_sd_min / 16.0);
  const double sb = p.landmark_bearing_sd_deg_q16 / 65536.0;
  return LandmarkReading{k, q4(d + (noisy ? normal(r) * sd : 0.0)), angle_of(bearing + (noisy ? normal(r) * sb : 0.0))};
}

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

// ------------------------------------------------------------------ tables

// Phi^-1(p) for p in [1/2, 1): bisection on libm's erfc (to 1e-15).
double inverse_normal(double p) {
  double lo = 0, hi = 10;
  for (int i = 0; i < 200 && hi - lo > 1e-15; ++i) {
    const double mid = (lo + hi) / 2;
    if (0.5 * std::erfc(-mid / std::sqrt(2.0)) < p) lo = mid; else hi = mid;
  }
  return (lo + hi) / 2;
}

TEST(LocalizationTables, SinTableIsLibmWithinOneUnit) {
  double worst = 0;
  for (int k = 0; k <= kSinTableSteps; ++k) {
    const double exact = std::sin(k * (kPi / 2) / kSinTableSteps) * 1073741824.0;
    worst = std::max(worst, std::fabs(kSinTable.v[k] - exact));
  }
  std::printf("  kSinTable: worst |entry - 2^30 sin| %.3f q30 units\n", worst);
  EXPECT_LE(worst, 1.0);
}

TEST(LocalizationTables, GaussQuantilesAreTheRoundedInverseNormal) {
  double worst = 0;
  for (int i = 0; i <= kGaussBins; ++i) {
    const double p = 0.5 + (i < kGaussBins ? i : 511.75) / 1024.0;
    const double exact = inverse_normal(p) * 4096.0;
    const double err = std::fabs(kGaussQuantiles.q12[i] - exact);
    worst = std::max(worst, err);
    EXPECT_LE(err, 0.5 + 1e-6) << "bin " << i << ": " << kGaussQuantiles.q12[i] << " vs " << exact;
  }
  std::printf("  kGaussQuantiles: worst |entry - 4096 Phi^-1| %.4f q12 units (rounded to nearest: <= 0.5)\n", worst);
}

TEST(LocalizationTables, Exp2TableIsLibmWithinOneAndAHalfUnits) {
  double worst = 0;
  for (int k = 0; k <= kExp2Steps; ++k) {
    const double exact = std::exp2(-k / 256.0) * 1073741824.0;
    worst = std::max(worst, std::fabs(kExp2Table.v[k] - exact));
  }
  std::printf("  kExp2Table: worst |entry - 2^30 2^-k/256| %.3f q30 units\n", worst);
  EXPECT_LE(worst, 1.5);
}

TEST(LocalizationTables, LineNoiseIsEq4312And4313) {
  double worst_inv_l = 0, worst_inv_z = 0, worst_peak = 0, worst_sl = 0, worst_sz = 0;
  for (int k = 0; k <= kLineNoiseSteps; ++k) {
    const LineNoiseEntry& e = kLineNoise.e[k];
    const ref::LineSigmaD s = ref::line_sigma(16.0 * k);
    const double inv_l = 1073741824.0 / (std::sqrt(2.0) * 16 * s.lambda);
    const double inv_z = 1073741824.0 / (std::sqrt(2.0) * s.zeta * 1048576.0 / 360.0);
    const double peak = 1.0 / (2 * kPi * s.lambda * s.zeta) * kTwo31;
    // Units off the rounded value, beyond the relative error of the
    // constants (2 pi as 710 / 113: 8.5e-8; 1 / sqrt 2 in q30: 7e-10).
    worst_inv_l = std::max(worst_inv_l, std::fabs(e.inv_lambda_q30 - inv_l) - 1e-9 * inv_l);
    worst_inv_z = std::max(worst_inv_z, std::fabs(e.inv_zeta_q30 - inv_z) - 1e-9 * inv_z);
    worst_peak = std::max(worst_peak, std::fabs(e.peak - peak) - 1e-7 * peak);
    worst_sl = std::max(worst_sl, std::fabs(e.sigma_lambda_q4 - 16 * s.lambda));
    worst_sz = std::max(worst_sz, std::fabs(e.sigma_zeta_bam - s.zeta * kTwo32 / 360.0));
  }
  std::printf("  kLineNoise: worst units off (beyond the constants' relative error): 1/sigma_lambda %.3f, "
              "1/sigma_zeta %.3f, peak %.3f, sigma_lambda %.3f, sigma_zeta %.3f\n",
              worst_inv_l, worst_inv_z, worst_peak, worst_sl, worst_sz);
  EXPECT_LE(worst_inv_l, 0.5 + 1e-6);
  EXPECT_LE(worst_inv_z, 0.5 + 1e-6);
  EXPECT_LE(worst_peak, 1.0);
  EXPECT_LE(worst_sl, 0.5 + 1e-6);
  EXPECT_LE(worst_sz, 0.5 + 1e-3);
}

// ------------------------------------------------------------------ predict

FilterParams params_variant(int v) {
  FilterParams p = kDefaultFilterParams;
  if (v == 1) {  // the largest noise
    p.translation_noise = kQ16One;
    p.rotation_noise_deg_q16 = 45 * kQ16One;
    p.rotation_per_turn = kQ16One;
  } else if (v == 2) {  // odd figures
    p.translation_noise = 12345;
    p.rotation_noise_deg_q16 = 77777;
    p.rotation_per_turn = 33333;
  }
  return p;
}

Odometry random_odometry(Rng* r, bool extreme) {
  if (extreme) {
    return Odometry{q4(uniform(r, -1000, 1000)), q4(uniform(r, -1000, 1000)), Angle{rng_next(r)}};
  }
  return Odometry{q4(uniform(r, -60, 60)), q4(uniform(r, -100, 200)), angle_of(uniform(r, -40, 40))};
}

TEST(LocalizationDifferential, StepSpreadIsTheRoundedFormula) {
  Rng r{};
  rng_seed(101, &r);
  long cases = 0, off_formula_t = 0, off_formula_r = 0;
  double worst_t = 0, worst_r = 0;
  for (int v = 0; v < 3; ++v) {
    const FilterParams p = params_variant(v);
    for (int i = 0; i < 20000 / kStride; ++i) {
      Odometry o = random_odometry(&r, i % 2 == 0);
      if (i < 8) o = Odometry{i * 1000 / 8 * kMmOne, -1000 * kMmOne, angle_of(-180.0 + 45 * i)};  // edges
      const StepSpread s = step_spread(o, p);
      const ref::SpreadD d = ref::step_spread(o, p);
      // Documented (localization.hpp): s_t = round(translation_noise * |(dx, dy)|), |.| truncated to 1/16 mm;
      // s_r = round(rotation_noise in bam) + round(rotation_per_turn * |dtheta|). Every value is exact in double.
      const double length_q4 = std::floor(std::sqrt(static_cast<double>(o.dx) * o.dx + static_cast<double>(o.dy) * o.dy));
      const double t = std::max(std::floor(p.translation_noise * length_q4 / 65536.0 + 0.5),
                                static_cast<double>(p.translation_noise_min));
      const double turn = std::fabs(static_cast<double>(o.dtheta.signed_bam()));
      const double rot = std::floor(p.rotation_noise_deg_q16 * 8192.0 / 45.0 + 0.5) +
                         std::floor(p.rotation_per_turn * turn / 65536.0 + 0.5);
      ASSERT_EQ(s.translation_sd, t) << "dx " << o.dx << " dy " << o.dy;
      ASSERT_EQ(s.rotation_sd_bam, rot) << "dtheta " << o.dtheta.bam;
      // Against the formula itself: within half a unit plus the truncation's share.
      const double et = std::fabs(s.translation_sd - 16 * d.translation_mm);
      const double er = std::fabs(s.rotation_sd_bam - d.rotation_deg * kTwo32 / 360.0);
      off_formula_t += s.translation_sd != std::floor(16 * d.translation_mm + 0.5);
      off_formula_r += s.rotation_sd_bam != std::floor(d.rotation_deg * kTwo32 / 360.0 + 0.5);
      worst_t = std::max(worst_t, et);
      worst_r = std::max(worst_r, er);
      ++cases;
    }
  }
  std::printf("  step_spread: %ld odometries x params, equal to the documented rounding; against the formula "
              "worst %.3f q4 (%ld not round(formula): |.| truncated), %.3f bam (%ld: two roundings)\n",
              cases, worst_t, off_formula_t, worst_r, off_formula_r);
  EXPECT_LE(worst_t, 1.5);
  EXPECT_LE(worst_r, 1.0);
}

TEST(LocalizationDifferential, PredictIsEq435RoundedToTheGrid) {
  Fixture fx;
  Rng r{};
  rng_seed(202, &r);
  long poses = 0, ties = 0;
  double worst = 0, worst_tie_eps = 0;
  for (int step = 0; step < 120 / kStride; ++step) {
    const int v = step % 3;
    if (step % 10 == 0) {
      ASSERT_EQ(init_uniform(static_cast<std::uint32_t>(step), params_variant(v), fx.filter.get()), Status::ok);
    }
    fx.filter->params = params_variant(v);
    const Odometry o = random_odometry(&r, step % 4 == 3);
    const StepSpread spread = step_spread(o, fx.filter->params);
    std::vector<Pose> before;
    for (const Particle& p : fx.filter->particles) before.push_back(p.pose);
    Rng draws = fx.filter->rng;  // predict's deviates: n_x, n_y, n_theta a particle
    ASSERT_EQ(predict(o, fx.filter.get()), Status::ok);
    for (int i = 0; i < kParticleCount; ++i) {
      StepNoise n{};
      n.n_x = gauss_q12(&draws);
      n.n_y = gauss_q12(&draws);
      n.n_theta = gauss_q12(&draws);
      const ref::OdometryD noisy = ref::noisy_odometry(o, n, spread);
      const ref::PoseD e = ref::move(ref::from_core(before[static_cast<std::size_t>(i)]), noisy);
      const Pose& got = fx.filter->particles[i].pose;
      // The core's sin and cos are within 1.2e-6 (+ 1/2 q30 unit) of libm's: the
      // sum before rounding within that times |dx'| + |dy'| (q4).
      const double eps = (std::fabs(noisy.dx) + std::fabs(noisy.dy)) * 16 * 1.25e-6 + 1e-9;
      for (int c = 0; c < 2; ++c) {
        const double exact = 16 * (c == 0 ? e.x : e.y);
        const mm_q4 core = c == 0 ? got.x : got.y;
        const double frac = exact - std::floor(exact);
        worst = std::max(worst, std::fabs(core - exact));
        if (std::fabs(frac - 0.5) < eps) {
          ++ties;
          worst_tie_eps = std::max(worst_tie_eps, eps);
          ASSERT_LE(std::fabs(core - exact), 0.5 + eps) << "particle " << i;
        } else {
          ASSERT_EQ(core, std::floor(exact + 0.5)) << "particle " << i << " coordinate " << c << ": exact " << exact / 16;
        }
      }
      ASSERT_EQ(got.theta.bam, ref::bam_of(e.theta)) << "particle " << i;
      ++poses;
    }
  }
  std::printf("  predict: %ld poses equal to eq. 4.3.5 rounded to 1/16 mm (theta bit for bit), worst |core - exact| "
              "%.4f q4; %ld coordinates (%.2f %%) within the trig error (<= %.4f q4) of a rounding tie\n",
              poses, worst, ties, 50.0 * static_cast<double>(ties) / static_cast<double>(poses), worst_tie_eps);
  EXPECT_GT(poses, 40000 / kStride);
  EXPECT_LE(ties, poses / 20);  // 2 coordinates a pose: < 2.5 % of them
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
      const double best = ref::line_best(rd) * ref::kLikelihoodScale;
      WeighResult w{};
      ASSERT_EQ(weigh_line(reading, fx.filter.get(), fx.workspace.get(), &w), Status::ok);
      t.worst_best_rel = std::max(t.worst_best_rel, std::fabs(w.best - best) / best);
      ++t.readings;
      for (int i = 0; i < kParticleCount; ++i) {
        likelihood_q31 l = 0;
        ASSERT_EQ(line_likelihood(fx.filter->particles[i].pose, reading, &l), Status::ok);
        ASSERT_EQ(l, fx.workspace->likelihood[i]);  // weigh_line's likelihoods are line_likelihood's
        t.add(l, ref::line_likelihood(ref::from_core(fx.filter->particles[i].pose), rd) * ref::kLikelihoodScale, best);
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
  EXPECT_LE(t.worst_best_rel, 1e-3);  // sigma_d on the 1/16 mm grid, 2 pi as 710 / 113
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

// ------------------------------------------------------------------ the whole filter

// The fixed and the double filter (ref::Filter) from the same seed on the
// same noisy readings (walls, painted lines, unknown lines, landmarks every
// third step) along walks over the field. Their generators stay in step
// until the two take one discrete decision differently (how many samples a
// reset re-places, a draw just outside the field); resampling pointers that
// fall between slightly different cumulative weights pick neighbouring
// samples even before that, so the two clouds drift apart as two runs of one
// particle filter do. Compared: the estimates step by step (in mm, and in
// units of the larger of the two clouds' spreads), and each filter's error
// from the truth.
TEST(LocalizationDifferential, EndToEndTheFixedFilterFollowsTheDoubleOne) {
  Fixture fx;
  auto ref_filter = std::make_unique<ref::Filter>();
  Rng r{};
  rng_seed(909, &r);
  const int runs = kStride > 1 ? 6 : 16;
  constexpr int kSteps = 40;
  long steps = 0, lockstep = 0;
  double worst_lock_xy = 0, worst_lock_theta = 0, worst_xy = 0, worst_theta = 0, worst_norm = 0, worst_norm_theta = 0;
  double sum_xy = 0, sum_err_core = 0, sum_err_ref = 0, sum_herr_core = 0, sum_herr_ref = 0;
  std::vector<double> err_core, err_ref, herr_core, herr_ref;
  for (int run = 0; run < runs; ++run) {
    ref::PoseD truth = random_truth(&r);
    const FilterParams params = kDefaultFilterParams;
    const auto seed = static_cast<std::uint32_t>(5000 + run);
    const Pose start{q4(truth.x), q4(truth.y), angle_of(truth.theta)};
    ASSERT_EQ(init_gaussian(seed, params, start, 100 * kMmOne, 10 * kQ16One, fx.filter.get()), Status::ok);
    ref::init_gaussian(seed, params, ref::from_core(start), 100, 10, ref_filter.get());
    bool in_step = true;
    for (int step = 0; step < kSteps; ++step) {
      // The truth walks as the odometry says, turning away from the walls.
      Odometry o{q4(uniform(&r, -10, 10)), q4(uniform(&r, 40, 90)), angle_of(uniform(&r, -10, 10))};
      ref::PoseD next = ref::move(truth, ref::from_core(o));
      if (!ref::inside_field(next.x * 1.15, next.y * 1.25)) {
        o = Odometry{0, 0, angle_of(35)};
        next = ref::move(truth, ref::from_core(o));
      }
      truth = next;
      StepReadings readings{};
      readings.lines[readings.line_count++] = line_reading(truth, LineKind::wall, true, &r);
      readings.lines[readings.line_count++] = line_reading(truth, step % 2 ? LineKind::line : LineKind::unknown, true, &r);
      if (step % 3 == 0) {
        readings.landmarks[readings.landmark_count++] =
            landmark_reading(truth, static_cast<int>(rng_below(&r, kLandmarkCount)), params, true, &r);
      }
      std::vector<ref::LineReadingD> lines;
      std::vector<ref::LandmarkReadingD> landmarks;
      for (int i = 0; i < readings.line_count; ++i) lines.push_back(ref::from_core(readings.lines[i]));
      for (int i = 0; i < readings.landmark_count; ++i) landmarks.push_back(ref::from_core(readings.landmarks[i]));
      StepResult got{};
      ASSERT_EQ(srl_step(o, readings, fx.filter.get(), fx.workspace.get(), &got), Status::ok);
      const ref::StepResultD want = ref::srl_step(o, lines, landmarks, ref_filter.get());
      ASSERT_TRUE(want.estimate.ok);
      const PoseEstimate& e = got.estimate;
      const ref::EstimateD& d = want.estimate;
      in_step = in_step && std::memcmp(&fx.filter->rng, &ref_filter->rng, sizeof(Rng)) == 0;
      const double dxy = std::hypot(e.mean.x / 16.0 - d.mean.x, e.mean.y / 16.0 - d.mean.y);
      const double dtheta = std::fabs(ref::wrap_deg(ref::deg_of(e.mean.theta) - d.mean.theta));
      const double spread = std::max(std::hypot(e.sd_x / 16.0, e.sd_y / 16.0), std::hypot(d.sd_x, d.sd_y));
      const double spread_theta = std::max(e.sd_theta_deg_q16 / 65536.0, d.sd_theta);
      if (in_step) {
        ++lockstep;
        worst_lock_xy = std::max(worst_lock_xy, dxy);
        worst_lock_theta = std::max(worst_lock_theta, dtheta);
      }
      worst_xy = std::max(worst_xy, dxy);
      worst_theta = std::max(worst_theta, dtheta);
      worst_norm = std::max(worst_norm, dxy / spread);
      worst_norm_theta = std::max(worst_norm_theta, dtheta / spread_theta);
      sum_xy += dxy;
      err_core.push_back(std::hypot(e.mean.x / 16.0 - truth.x, e.mean.y / 16.0 - truth.y));
      err_ref.push_back(std::hypot(d.mean.x - truth.x, d.mean.y - truth.y));
      herr_core.push_back(std::fabs(ref::wrap_deg(ref::deg_of(e.mean.theta) - truth.theta)));
      herr_ref.push_back(std::fabs(ref::wrap_deg(d.mean.theta - truth.theta)));
      sum_err_core += err_core.back();
      sum_err_ref += err_ref.back();
      sum_herr_core += herr_core.back();
      sum_herr_ref += herr_ref.back();
      ++steps;
    }
  }
  const double n = static_cast<double>(steps);
  const auto median = [](std::vector<double> v) {
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
    return v[v.size() / 2];
  };
  const double med_core = median(err_core), med_ref = median(err_ref);
  const double med_hcore = median(herr_core), med_href = median(herr_ref);
  std::printf("  end to end: %d walks, %ld steps; while the generators are in step (%ld steps) |fixed - double| "
              "estimate worst %.2f mm, %.3f deg;\n    over all steps worst %.1f mm (mean %.2f), %.2f deg, at most "
              "%.2f (%.2f) of the larger cloud's spread in position (heading);\n    error from the truth, median "
              "(mean): fixed %.1f (%.1f) mm %.2f (%.2f) deg, double %.1f (%.1f) mm %.2f (%.2f) deg\n",
              runs, steps, lockstep, worst_lock_xy, worst_lock_theta, worst_xy, sum_xy / n, worst_theta, worst_norm,
              worst_norm_theta, med_core, sum_err_core / n, med_hcore, sum_herr_core / n, med_ref, sum_err_ref / n, med_href,
              sum_herr_ref / n);
  EXPECT_GT(lockstep, steps / 8);  // a re-placement decided differently near the ESS threshold ends it
  EXPECT_LE(worst_lock_xy, 60.0);
  EXPECT_LE(worst_lock_theta, 2.0);
  EXPECT_LE(worst_norm, 5.0);
  EXPECT_LE(worst_norm_theta, 5.0);
  // Fixed point costs no accuracy: the two filters' median errors agree within a quarter and 5 mm (0.5 deg).
  EXPECT_LE(med_core, 1.25 * med_ref + 5.0);
  EXPECT_LE(med_ref, 1.25 * med_core + 5.0);
  EXPECT_LE(med_hcore, 1.25 * med_href + 0.5);
  EXPECT_LE(med_href, 1.25 * med_hcore + 0.5);
}

}  // namespace
}  // namespace turf
