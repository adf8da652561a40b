// Sensor Resetting Localization (include/turf/localization.hpp): the filter
// on simulated walks with readings computed exactly from the true pose:
// tracking, global convergence, kidnapping.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "localization_fixtures.hpp"
#include "turf/localization.hpp"

namespace turf {
namespace {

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

}  // namespace
}  // namespace turf
