// The thesis's avoidance experiments in closed loop (sec. 6.2, host only):
// walls and lines (Table 6.1: walking between the halfway and the penalty
// line, stopping when a wall/line is seen within 200 mm) and other robots
// (Table 6.2: a stop-type and a side-step-type robot, L_f = 500, L_s = 300 mm).
// The robots perceive by the model or by rendered frames (observe.hpp); the
// truth decides what an encounter is and whether it was avoided
// (docs/experiments.md).
#ifndef TURF_SIM_AVOIDANCE_HPP
#define TURF_SIM_AVOIDANCE_HPP

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "sim/faults.hpp"
#include "sim/observe.hpp"
#include "sim/return_task.hpp"
#include "sim/walker.hpp"

namespace turf {
namespace sim {

// Fig. 6.1 (its details assumed): a wall/line within this distance once the
// step being walked is done, its foot of perpendicular ahead (|zeta| < 90
// deg), stops the robot, which then turns on the spot until the line is
// behind it (180 - |zeta| deg away from it, plus up to kTurnJitterDeg at
// random) and walks on.
constexpr double kAvoidLineMm = 200.0;
constexpr double kTurnJitterDeg = 30.0;

// Encounters, from the truth. A wall/line encounter begins when the robot's
// origin (below its front shoulders) comes within kEncounterMm of the
// feature while heading for it (the foot of perpendicular within 60 deg of
// straight ahead) and ends when it is kEncounterEndMm away again. It failed when two
// or more feet got beyond a painted line (past its far edge: sec. 6.2.1's
// "two legs out of the line") or the robot's footprint met a wall.
constexpr double kEncounterMm = 250.0, kEncounterEndMm = 350.0;
// A robot encounter begins when the two footprints come within
// kRobotEncounterMm of each other and ends at kRobotEncounterEndMm; it
// failed when they touched.
constexpr double kRobotEncounterMm = 150.0, kRobotEncounterEndMm = 400.0;

struct AvoidOptions {
  ObserveMode observe = ObserveMode::model;
  std::uint64_t seed = 1;
  double minutes = 30;
  GaitModel gait;
  RenderSettings render = RenderSettings::thesis_conditions();
  // avoid-lines: a fault (sim/faults.hpp) injected every kFaultPeriodSteps
  // steps, kFaultPhaseSteps into each period (a kidnap: every period too).
  FaultClass fault = FaultClass::none;
  std::function<void(double t_s)> progress;  // called every simulated second, when set
};
constexpr int kFaultPeriodSteps = 60, kFaultPhaseSteps = 20;  // 30 s, 10 s

struct LineAvoidance {
  int steps = 0;
  int line_encounters = 0, line_avoided = 0;  // the penalty and halfway lines
  int wall_encounters = 0, wall_avoided = 0;  // the touch lines
  int feet_out = 0;         // encounters with two or more feet beyond the line
  int wall_hits = 0;        // encounters in which the footprint met the wall
  int stops = 0;            // stops commanded (a wall/line seen within 200 mm)
  int early_stops = 0;      // stops with the true distance above 200 mm + one step
  // Faults: the windows injected; the encounters begun in one (or within
  // kFaultSteps steps after it) and of them the avoided.
  int fault_windows = 0, fault_encounters = 0, fault_avoided = 0;
  // Core calls whose status broke their contract (Percept::broken); the first few described.
  long broken = 0;
  std::vector<std::string> first_broken;
};

struct RobotAvoidance {
  int steps = 0;
  int encounters = 0, avoided = 0, collisions = 0;
  int stops = 0, side_steps = 0;  // the avoidance moves made, of either robot
  int waits = 0;                  // turns held back by a robot too near
  // Of the failed encounters, at the first touch: one robot was turning on
  // the spot; neither robot remembered having seen the other.
  int touch_turning = 0, touch_unseen = 0;
  int line_stops = 0;             // wall/line stops of either robot
};

// Table 6.1: one robot for options.minutes. False with a message when a run fails.
bool run_avoid_lines(const AvoidOptions& options, LineAvoidance* out, std::string* error);
// Table 6.2: the two robots for options.minutes.
bool run_avoid_robots(const AvoidOptions& options, RobotAvoidance* out, std::string* error);

}  // namespace sim
}  // namespace turf

#endif  // TURF_SIM_AVOIDANCE_HPP
