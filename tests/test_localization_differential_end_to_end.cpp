// Sensor Resetting Localization against its double reference as a whole:
// the fixed and the double filter on the same readings, their estimates
// compared (the overview of the differential tests is in
// test_localization_differential.cpp).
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

// ------------------------------------------------------------------ the whole filter

// A step of a walk: the truth walks as the odometry says, turning away from
// the walls. Returns the odometry.
Odometry walk_truth(Rng* r, ref::PoseD* truth) {
  Odometry o{q4(uniform(r, -10, 10)), q4(uniform(r, 40, 90)), angle_of(uniform(r, -10, 10))};
  ref::PoseD next = ref::move(*truth, ref::from_core(o));
  if (!ref::inside_field(next.x * 1.15, next.y * 1.25)) {
    o = Odometry{0, 0, angle_of(35)};
    next = ref::move(*truth, ref::from_core(o));
  }
  *truth = next;
  return o;
}

// The noisy readings of a step: a wall, a painted line (odd steps) or an
// unknown line (even steps), and a landmark every third step.
StepReadings step_readings(const ref::PoseD& truth, int step, const FilterParams& params, Rng* r) {
  StepReadings readings{};
  readings.lines[readings.line_count++] = line_reading(truth, LineKind::wall, true, r);
  readings.lines[readings.line_count++] = line_reading(truth, step % 2 ? LineKind::line : LineKind::unknown, true, r);
  if (step % 3 == 0) {
    readings.landmarks[readings.landmark_count++] =
        landmark_reading(truth, static_cast<int>(rng_below(r, kLandmarkCount)), params, true, r);
  }
  return readings;
}

// One step of a walk for both filters: the odometry, the core's readings and
// the same readings in double.
struct WalkStep {
  Odometry odometry;
  StepReadings readings;
  std::vector<ref::LineReadingD> lines;
  std::vector<ref::LandmarkReadingD> landmarks;
};
WalkStep walk_step(Rng* r, ref::PoseD* truth, int step, const FilterParams& params) {
  WalkStep w{};
  w.odometry = walk_truth(r, truth);
  w.readings = step_readings(*truth, step, params, r);
  for (int i = 0; i < w.readings.line_count; ++i) w.lines.push_back(ref::from_core(w.readings.lines[i]));
  for (int i = 0; i < w.readings.landmark_count; ++i) w.landmarks.push_back(ref::from_core(w.readings.landmarks[i]));
  return w;
}

// The two filters' estimates over all steps: how far apart, how far apart
// while the generators are in step, and each one's error from the truth.
struct EndToEndTally {
  long steps = 0, lockstep = 0;
  double worst_lock_xy = 0, worst_lock_theta = 0, worst_xy = 0, worst_theta = 0, worst_norm = 0, worst_norm_theta = 0;
  double sum_xy = 0, sum_err_core = 0, sum_err_ref = 0, sum_herr_core = 0, sum_herr_ref = 0;
  std::vector<double> err_core, err_ref, herr_core, herr_ref;

  void add(const PoseEstimate& e, const ref::EstimateD& d, const ref::PoseD& truth, bool in_step) {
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
};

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
  EndToEndTally t;
  for (int run = 0; run < runs; ++run) {
    ref::PoseD truth = random_truth(&r);
    const FilterParams params = kDefaultFilterParams;
    const auto seed = static_cast<std::uint32_t>(5000 + run);
    const Pose start{q4(truth.x), q4(truth.y), angle_of(truth.theta)};
    ASSERT_EQ(init_gaussian(seed, params, start, 100 * kMmOne, 10 * kQ16One, fx.filter.get()), Status::ok);
    ref::init_gaussian(seed, params, ref::from_core(start), 100, 10, ref_filter.get());
    bool in_step = true;
    for (int step = 0; step < kSteps; ++step) {
      const WalkStep w = walk_step(&r, &truth, step, params);
      StepResult got{};
      ASSERT_EQ(srl_step(w.odometry, w.readings, fx.filter.get(), fx.workspace.get(), &got), Status::ok);
      const ref::StepResultD want = ref::srl_step(w.odometry, w.lines, w.landmarks, ref_filter.get());
      ASSERT_TRUE(want.estimate.ok);
      in_step = in_step && std::memcmp(&fx.filter->rng, &ref_filter->rng, sizeof(Rng)) == 0;
      t.add(got.estimate, want.estimate, truth, in_step);
    }
  }
  const double n = static_cast<double>(t.steps);
  const auto median = [](std::vector<double> v) {
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
    return v[v.size() / 2];
  };
  const double med_core = median(t.err_core), med_ref = median(t.err_ref);
  const double med_hcore = median(t.herr_core), med_href = median(t.herr_ref);
  std::printf("  end to end: %d walks, %ld steps; while the generators are in step (%ld steps) |fixed - double| "
              "estimate worst %.2f mm, %.3f deg;\n    over all steps worst %.1f mm (mean %.2f), %.2f deg, at most "
              "%.2f (%.2f) of the larger cloud's spread in position (heading);\n    error from the truth, median "
              "(mean): fixed %.1f (%.1f) mm %.2f (%.2f) deg, double %.1f (%.1f) mm %.2f (%.2f) deg\n",
              runs, t.steps, t.lockstep, t.worst_lock_xy, t.worst_lock_theta, t.worst_xy, t.sum_xy / n, t.worst_theta,
              t.worst_norm, t.worst_norm_theta, med_core, t.sum_err_core / n, med_hcore, t.sum_herr_core / n, med_ref,
              t.sum_err_ref / n, med_href, t.sum_herr_ref / n);
  EXPECT_GT(t.lockstep, t.steps / 8);  // a re-placement decided differently near the ESS threshold ends it
  // Measured on the host's 16 walks (the MIPS runs take the first 6 of them):
  // in step 20.1 mm and 1.07 deg, 1.26 and 0.57 spreads (docs/localization.md).
  // The in-step worst moves most with the seed (19-43 mm over seeds 909, 911,
  // 913, 917 with sigma_zeta the reading's, 18-67 mm before): its bound is 50
  // mm, not this seed's plus half; the heading's 1.35 deg and the spreads'
  // 2.25 and 1.0 are this seed's plus a quarter to a half (the heading's
  // spread moved between 0.39 and 0.87 in earlier states).
  EXPECT_LE(t.worst_lock_xy, 50.0);
  EXPECT_LE(t.worst_lock_theta, 1.35);
  EXPECT_LE(t.worst_norm, 2.25);
  EXPECT_LE(t.worst_norm_theta, 1.0);
  // Fixed point costs no accuracy: the two filters' median errors agree within a quarter and 5 mm (0.5 deg).
  EXPECT_LE(med_core, 1.25 * med_ref + 5.0);
  EXPECT_LE(med_ref, 1.25 * med_core + 5.0);
  EXPECT_LE(med_hcore, 1.25 * med_href + 0.5);
  EXPECT_LE(med_href, 1.25 * med_hcore + 0.5);
}

// What taking sigma_zeta at the read lambda costs (docs/localization.md,
// "The angle noise at the read distance"): the double filter with it and with
// the thesis's sigma_zeta at each candidate's lambda_j, on the same walks and
// readings as above, each one's median and mean error from the truth.
// Measured (16 walks, the default scale 1.8 on both): medians 15.4 against
// 15.2 mm (means 23.7, 23.3); unscaled, over seeds 909, 911, 913, 917: 14.5
// against 15.0, 12.9 / 13.1, 14.6 / 13.2, 14.0 / 14.2 mm: within the seeds'
// own spread.
TEST(LocalizationDifferential, TheAngleNoiseAtTheReadDistanceCostsNoAccuracy) {
  auto at_read = std::make_unique<ref::Filter>(), at_candidate = std::make_unique<ref::Filter>();
  Rng r{};
  rng_seed(909, &r);
  const int runs = kStride > 1 ? 6 : 16;
  std::vector<double> err[2];
  double sum[2] = {0, 0};
  for (int run = 0; run < runs; ++run) {
    ref::PoseD truth = random_truth(&r);
    const FilterParams params = kDefaultFilterParams;
    const auto seed = static_cast<std::uint32_t>(5000 + run);
    const Pose start{q4(truth.x), q4(truth.y), angle_of(truth.theta)};
    ref::Filter* filters[2] = {at_read.get(), at_candidate.get()};
    for (ref::Filter* f : filters) ref::init_gaussian(seed, params, ref::from_core(start), 100, 10, f);
    at_candidate->zeta_at = ref::ZetaNoiseAt::candidate;
    for (int step = 0; step < 40; ++step) {
      const WalkStep w = walk_step(&r, &truth, step, params);
      for (int k = 0; k < 2; ++k) {
        const ref::StepResultD got = ref::srl_step(w.odometry, w.lines, w.landmarks, filters[k]);
        ASSERT_TRUE(got.estimate.ok);
        err[k].push_back(std::hypot(got.estimate.mean.x - truth.x, got.estimate.mean.y - truth.y));
        sum[k] += err[k].back();
      }
    }
  }
  double median[2] = {0, 0};
  for (int k = 0; k < 2; ++k) {
    std::vector<double> v = err[k];
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
    median[k] = v[v.size() / 2];
  }
  const double n = static_cast<double>(err[0].size());
  std::printf("  sigma_zeta at the read lambda: error from the truth, median (mean) %.1f (%.1f) mm; at each "
              "candidate's lambda_j (the thesis) %.1f (%.1f) mm\n",
              median[0], sum[0] / n, median[1], sum[1] / n);
  // Within a tenth plus 2 mm of the thesis's, median and mean.
  EXPECT_LE(median[0], 1.1 * median[1] + 2.0);
  EXPECT_LE(sum[0], 1.1 * sum[1] + 2.0 * n);
}

}  // namespace
}  // namespace turf
