// Sensor Resetting Localization against its double reference: step_spread
// equal to the documented rounding of the formula, predict equal to eq. 4.3.5
// in double on the documented grid (the overview of the differential tests is in
// test_localization_differential.cpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <vector>

#include "localization_differential_fixtures.hpp"
#include "reference/localization.hpp"
#include "turf/localization.hpp"

namespace turf {
namespace {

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

TEST(LocalizationDifferential, PredictIsEq435OnTheDocumentedGrid) {
  Fixture fx;
  Rng r{};
  rng_seed(202, &r);
  long poses = 0;
  double worst_libm = 0, worst_libm_bound = -1e9;  // the largest off - bound (<= 0)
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
    Rng draws = fx.filter->rng;  // predict's deviates: one step_noise a particle
    ASSERT_EQ(predict(o, fx.filter.get()), Status::ok);
    for (int i = 0; i < kParticleCount; ++i) {
      const StepNoise n = step_noise(&draws);
      const ref::OdometryD noisy = ref::noisy_odometry(o, n, spread);
      const ref::PoseD start = ref::from_core(before[static_cast<std::size_t>(i)]);
      const ref::PoseD e = ref::move_on_grid(start, noisy);
      const Pose& got = fx.filter->particles[i].pose;
      ASSERT_EQ(got.x, 16 * e.x) << "particle " << i;
      ASSERT_EQ(got.y, 16 * e.y) << "particle " << i;
      ASSERT_EQ(got.theta.bam, ref::bam_of(e.theta)) << "particle " << i;
      // The grid against eq. 4.3.5 with libm: within 0.18 % of the step plus
      // two halves of 1/16 mm (localization.hpp).
      const ref::PoseD exact = ref::move(start, noisy);
      const double step_mm = std::hypot(noisy.dx, noisy.dy);
      const double off = std::hypot(got.x / 16.0 - exact.x, got.y / 16.0 - exact.y);
      if (step_mm >= 100) worst_libm = std::max(worst_libm, off / step_mm);
      worst_libm_bound = std::max(worst_libm_bound, off - (0.0018 * step_mm + 1.0 / 16));
      ASSERT_LE(off, 0.0018 * step_mm + 1.0 / 16) << "particle " << i << ", a step of " << step_mm << " mm";
      ++poses;
    }
  }
  std::printf("  predict: %ld poses equal to eq. 4.3.5 on the documented grid (x, y, theta bit for bit); against "
              "libm's sin and cos worst %.5f of a step of 100 mm or more (bound 0.0018 of the step + 1/16 mm: "
              "its closest approach %.4f mm)\n",
              poses, worst_libm, -worst_libm_bound);
  EXPECT_GT(poses, 40000 / kStride);
}

}  // namespace
}  // namespace turf
