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
    worst_sl = std::max(worst_sl, std::fabs(line_sigma_lambda_q4(k) - 16 * s.lambda));
    worst_sz = std::max(worst_sz, std::fabs(line_sigma_zeta_bam(k) - s.zeta * kTwo32 / 360.0));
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

}  // namespace
}  // namespace turf
