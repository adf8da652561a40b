// The SRL filter states and readings of the localization step's cycle counts
// (bench/cycle_harness.cpp srl_*, bench/srl_cycles) and benchmarks
// (bench/bench_localization.cpp): kSrlStateCount filters, kSrlStatesPerScenario
// each of "uniform" (init_uniform), "converging" (init_uniform and
// kSrlConvergingSteps steps) and "converged" (init_gaussian at 100 mm, 10 deg
// around the true pose and kSrlConvergedSteps steps). State k walks from true
// pose kSrlPoses[k % kSrlPoseCount]; every step's odometry is kSrlOdometry
// (20 mm forward) and its readings are the true pose's wall, painted line and
// landmark, exact (lambda, zeta, distance, bearing from the true pose, which
// moves without noise).
#ifndef TURF_BENCH_SRL_STATES_HPP
#define TURF_BENCH_SRL_STATES_HPP

#include <cstdint>

#include "turf/field.hpp"
#include "turf/localization.hpp"
#include "turf/numerics.hpp"
#include "turf/tables.hpp"

namespace turf {
namespace bench {

// True poses (mm, deg) and the readings each gives: a wall, a painted line
// (kFieldLines indices) and a landmark (kLandmarks), all in front of or beside
// the robot, at 350 .. 1,600 mm.
struct SrlPose {
  const char* name;
  std::int32_t x_mm, y_mm, theta_deg;
  std::int32_t wall, line, landmark;
};
constexpr SrlPose kSrlPoses[] = {
    {"A", -600, 200, 180, 2, 8, 0},   // goal line 1 800 mm, penalty line 1 350 mm, pink/sky blue 1,171 mm
    {"B", 300, -400, 60, 0, 9, 2},    // touch line 1 1,300 mm, penalty line 2 650 mm, pink/yellow 1,831 mm
    {"C", -200, 500, -10, 3, 9, 2},   // goal line 2 1,600 mm, penalty line 2 1,150 mm, pink/yellow 1,662 mm
    {"D", 600, 500, 60, 0, 9, 2},     // touch line 1 400 mm, penalty line 2 350 mm, pink/yellow 960 mm
};
constexpr int kSrlPoseCount = 4;
constexpr const char* kSrlScenarios[] = {"uniform", "converging", "converged"};
constexpr int kSrlScenarioCount = 3;
constexpr int kSrlStatesPerScenario = 8;
constexpr int kSrlStateCount = kSrlScenarioCount * kSrlStatesPerScenario;
constexpr Odometry kSrlOdometry{0, 20 * kMmOne, Angle{0}};
constexpr int kSrlConvergingSteps = 3, kSrlConvergedSteps = 8;

struct SrlState {
  ParticleFilter filter;
  Pose truth;  // the true pose the readings of the state's build came from
  std::int32_t scenario, pose;
};

inline Pose srl_true_pose(const SrlPose& p) {
  return Pose{p.x_mm * kMmOne, p.y_mm * kMmOne, angle_from_deg(p.theta_deg)};
}

// The true pose after one step of kSrlOdometry, without noise.
inline Pose srl_walk(const Pose& truth, const FilterParams& params) {
  return move_particle(truth, kSrlOdometry, StepNoise{0, 0, 0}, step_spread(kSrlOdometry, params));
}

// The exact reading of line j (kSrlLines, as the line kernel computes it) from a pose.
inline LineReading srl_line_reading(const Pose& pose, std::int32_t j, LineKind kind) {
  const SrlLine& l = kSrlLines.line[j];
  const auto u = static_cast<mm_q4>(round_shift(
      std::int64_t{pose.y} * kSrlLines.cos[l.direction] - std::int64_t{pose.x} * kSrlLines.sin[l.direction],
      kQ30Shift));
  const mm_q4 s = l.rho - u;
  return LineReading{kind, s < 0 ? -s : s, (s >= 0 ? l.foot_if_below : l.foot_if_above) - pose.theta};
}

inline LandmarkReading srl_landmark_reading(const Pose& pose, std::int32_t k) {
  const auto lx = static_cast<mm_q4>(round_shift(kLandmarks[k].x, kMm16Shift - kMmShift));
  const auto ly = static_cast<mm_q4>(round_shift(kLandmarks[k].y, kMm16Shift - kMmShift));
  const std::int64_t dx = lx - pose.x, dy = ly - pose.y;
  Angle direction{0};
  (void)atan2_angle(static_cast<std::int32_t>(dy), static_cast<std::int32_t>(dx), &direction);
  return LandmarkReading{k, static_cast<mm_q4>(isqrt64(static_cast<std::uint64_t>(dx * dx + dy * dy))),
                         direction - pose.theta};
}

// A step's readings from a true pose: its wall and painted line (their own
// kinds) and its landmark.
inline StepReadings srl_build_readings(const Pose& truth, const SrlPose& p) {
  StepReadings r{};
  r.line_count = 2;
  r.lines[0] = srl_line_reading(truth, p.wall, LineKind::wall);
  r.lines[1] = srl_line_reading(truth, p.line, LineKind::line);
  r.landmark_count = 1;
  r.landmarks[0] = srl_landmark_reading(truth, p.landmark);
  return r;
}

// State k (seed 1 + k), built with the core's srl_step; false if a step fails.
inline bool srl_build_state(int k, SrlState* s, FilterWorkspace* workspace) {
  s->scenario = k / kSrlStatesPerScenario;
  s->pose = k % kSrlPoseCount;
  const SrlPose& p = kSrlPoses[s->pose];
  s->truth = srl_true_pose(p);
  const auto seed = static_cast<std::uint32_t>(1 + k);
  const Status init = s->scenario == 2 ? init_gaussian(seed, kDefaultFilterParams, s->truth, 100 * kMmOne,
                                                       10 * kQ16One, &s->filter)
                                       : init_uniform(seed, kDefaultFilterParams, &s->filter);
  if (init != Status::ok) return false;
  const int steps = s->scenario == 0 ? 0 : s->scenario == 1 ? kSrlConvergingSteps : kSrlConvergedSteps;
  for (int t = 0; t < steps; ++t) {
    s->truth = srl_walk(s->truth, kDefaultFilterParams);
    StepResult result{};
    if (srl_step(kSrlOdometry, srl_build_readings(s->truth, p), &s->filter, workspace, &result) != Status::ok) {
      return false;
    }
  }
  return true;
}

}  // namespace bench
}  // namespace turf

#endif  // TURF_BENCH_SRL_STATES_HPP
