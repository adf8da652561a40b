// The tables of Sensor Resetting Localization (include/turf/tables.hpp)
// against libm and the printed formulas, each within its stated bound; the
// overview of the differential tests is in test_localization_differential.cpp.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "localization_differential_fixtures.hpp"
#include "reference/localization.hpp"
#include "turf/tables.hpp"

namespace turf {
namespace {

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

// The noise model against eq. 4.3.12-4.3.13 in double: kLineNoise's 1 /
// (sqrt 2 sigma_lambda) at its 16 mm steps; the reading's 1 / (sqrt 2
// sigma_zeta) at every 1/16 mm from 0 to kLineNoiseLimit (from sigma_zeta
// rounded to 1e-7 deg: 1.5e-8 of itself, 0.001 unit at most) and the peak of
// line_noise(lambda_j, lambda, kQ16One) at lambda_j = lambda there, against the
// exact peak at the interpolated sigma_lambda (rounded to a unit; its factor
// from sigma_zeta rounded to 1e-7 of itself); the reset's sigmas at their
// steps; clamping.
TEST(LocalizationTables, LineNoiseIsEq4312And4313) {
  double worst_inv_l = 0, worst_inv_z = 0, worst_peak = 0, worst_sl = 0, worst_sz = 0;
  const auto inv_lambda_of = [](double sigma) { return 1073741824.0 / (std::sqrt(2.0) * 16 * sigma); };
  for (int k = 0; k <= kLineNoiseSteps; ++k) {
    const ref::LineSigmaD s = ref::line_sigma(16.0 * k);
    const double inv_l = inv_lambda_of(s.lambda);
    // Units off the rounded value, beyond the relative error of 1 / sqrt 2 in q30 (7e-10).
    worst_inv_l = std::max(worst_inv_l, std::fabs(kLineNoise.e[k].inv_lambda_q30 - inv_l) - 1e-9 * inv_l);
    worst_sl = std::max(worst_sl, std::fabs(line_sigma_lambda_q4(k) - 16 * s.lambda));
    worst_sz = std::max(worst_sz, std::fabs(line_sigma_zeta_bam(k) - s.zeta * kTwo32 / 360.0));
  }
  for (mm_q4 l = 0; l <= kLineNoiseLimit; ++l) {
    const LineNoise n = line_noise(l, l, kQ16One);
    const ref::LineSigmaD s = ref::line_sigma(l / 16.0);
    const double inv_z = 1073741824.0 / (std::sqrt(2.0) * s.zeta * 1048576.0 / 360.0);
    const double peak = 1.0 / (2 * kPi * s.lambda * s.zeta) * kTwo31;
    worst_inv_z = std::max(worst_inv_z, std::fabs(n.inv_zeta_q30 - inv_z) - 1e-9 * inv_z);
    // Beyond the interpolation's own error (sigma_lambda between the steps)
    // and the constants' relative error (2 pi as 710 / 113: 8.5e-8).
    const double exact_peak_of_table = peak * n.inv_lambda_q30 / inv_lambda_of(s.lambda);
    worst_peak = std::max(worst_peak, std::fabs(n.peak - exact_peak_of_table) - 1e-7 * exact_peak_of_table);
    ASSERT_TRUE(n.peak > 0 && n.peak < (1u << 24) && n.inv_lambda_q30 < (1u << 23) && n.inv_zeta_q30 < (1u << 17)) << l;
  }
  std::printf("  line noise: worst units off: kLineNoise 1/sigma_lambda %.3f, 1/sigma_zeta %.4f, the peak %.3f; "
              "the reset's sigma_lambda %.3f, sigma_zeta %.3f\n",
              worst_inv_l, worst_inv_z, worst_peak, worst_sl, worst_sz);
  EXPECT_LE(worst_inv_l, 0.5 + 1e-6);
  EXPECT_LE(worst_inv_z, 0.5 + 1e-3);
  EXPECT_LE(worst_peak, 0.5 + 0.1);
  EXPECT_LE(worst_sl, 0.5 + 1e-6);
  EXPECT_LE(worst_sz, 0.5 + 1e-3);
  // Clamped: below 0 as at 0, beyond the limit as at it.
  const LineNoise at0 = line_noise(0, 0, kQ16One), below = line_noise(-5, -5, kQ16One), end = line_noise(kLineNoiseLimit, kLineNoiseLimit, kQ16One);
  const LineNoise beyond = line_noise(kLineNoiseLimit + 1000, kLineNoiseLimit + 1000, kQ16One);
  EXPECT_EQ(below.peak, at0.peak);
  EXPECT_EQ(below.inv_lambda_q30, at0.inv_lambda_q30);
  EXPECT_EQ(below.inv_zeta_q30, at0.inv_zeta_q30);
  EXPECT_EQ(beyond.peak, end.peak);
  EXPECT_EQ(beyond.inv_lambda_q30, end.inv_lambda_q30);
  EXPECT_EQ(beyond.inv_zeta_q30, end.inv_zeta_q30);
  // The scale multiplies sigma_zeta: 1 / (sqrt 2 sigma_zeta) and the peak
  // divided by it (within their rounding); clamped to [1, 4].
  const LineNoise thesis = line_noise(1000 * 16, 1000 * 16, kQ16One), wide = line_noise(1000 * 16, 1000 * 16, 117965);
  EXPECT_NEAR(wide.inv_zeta_q30, thesis.inv_zeta_q30 / 1.8, 1.0);
  EXPECT_NEAR(wide.peak, thesis.peak / 1.8, 1.0);
  EXPECT_EQ(line_noise(100, 100, 0).peak, line_noise(100, 100, kQ16One).peak);
  EXPECT_EQ(line_noise(100, 100, 9 * kQ16One).peak, line_noise(100, 100, 4 * kQ16One).peak);
  // The two parts are the candidate's and the reading's.
  EXPECT_EQ(line_noise(1000 * 16, 200 * 16, kQ16One).inv_lambda_q30, line_noise(1000 * 16, 1500 * 16, kQ16One).inv_lambda_q30);
  EXPECT_EQ(line_noise(200 * 16, 1000 * 16, kQ16One).inv_zeta_q30, line_noise(1500 * 16, 1000 * 16, kQ16One).inv_zeta_q30);
}

}  // namespace
}  // namespace turf
