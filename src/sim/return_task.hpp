// The thesis's localization task in closed loop (sec. 5.4.2 and 6.3, Fig. 5.20,
// Table 6.3): walk back from the opponent's half to one's own penalty line
// (x = 950) through the whole of turf: the walker, what it perceives (model or
// frames), the core's Sensor Resetting Localization, and the thesis's
// behaviour rules read from the filter's estimate. Host only.
#ifndef TURF_SIM_RETURN_TASK_HPP
#define TURF_SIM_RETURN_TASK_HPP

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "sim/faults.hpp"
#include "sim/observe.hpp"
#include "sim/walker.hpp"
#include "turf/head.hpp"
#include "turf/localization.hpp"
#include "turf/names.hpp"

namespace turf {
namespace sim {

// What the filter is given (sec. 5.4.2): odometry alone, and landmarks, walls/lines or both.
enum class ReturnCondition : std::uint8_t { dead_reckoning, landmarks, lines, both };
extern const EnumName<ReturnCondition> kReturnConditionNames[4];  // dead-reckoning, landmarks, lines, both
inline const char* condition_name(ReturnCondition c) { return name_in(kReturnConditionNames, c); }

// Where the head looks once the samples are weighed (sec. 6.3, 7.2.1): the
// thesis's pan schedule, or the active head (choose_head over
// return_head_views, docs/head.md).
enum class HeadMode : std::uint8_t { schedule, active };
extern const EnumName<HeadMode> kHeadModeNames[2];  // schedule, active
inline const char* head_mode_name(HeadMode m) { return name_in(kHeadModeNames, m); }

// The active head's poses for a condition: pans -60 .. 60 deg by 30, at the
// wall/line tilt (walls/lines, looking kViewRangeMm far) and at the landmark
// tilt (landmarks from kHeadLandmarkNearMm to kViewRangeMm), the standing
// posture's legs; straight ahead first (it wins ties). Walls count only where
// they are read (frames; the model reads painted lines only, sec. 5.4.2).
// Empty for dead reckoning.
constexpr double kHeadLandmarkNearMm = 300.0;
std::vector<HeadView> return_head_views(ReturnCondition condition, ObserveMode observe, CameraKind camera);

// Where a run starts: the thesis's set-up (below: the samples around the
// truth at (-950, 0), measuring from mean x = 0, the stop rule), or global
// localization (issue 25): the truth anywhere in the field, the samples
// uniform (init_uniform), measuring from the first step, the return
// behaviour and its stop rule, but the run goes on (standing, looking) for
// max_seconds; a run is localized from the step after which the estimate
// stays within kLocalizedMm and kLocalizedDeg of the truth.
enum class ReturnStart : std::uint8_t { thesis, uniform };
extern const EnumName<ReturnStart> kReturnStartNames[2];  // thesis, uniform
inline const char* start_name(ReturnStart s) { return name_in(kReturnStartNames, s); }
constexpr double kLocalizedMm = 100.0, kLocalizedDeg = 10.0;

// The thesis's set-up (sec. 6.3).
constexpr FieldPose kReturnStart{-950, 0, 90};
constexpr double kStartSdMm = 100.0, kStartSdDeg = 10.0;
constexpr FieldPose kStandingRobot{0, 0, 90};  // the robot to avoid (Fig. 6.10)
constexpr double kGoalX = 950.0;
constexpr double kStopX = 870.0;          // stop when mean x + sd x > 870
constexpr double kWallAvoidY = 700.0;     // avoid the wall when |mean y| >= 700
constexpr double kAvoidAheadMm = 500.0, kAvoidSideMm = 300.0;  // L_f, L_s (sec. 6.2.2)
constexpr double kLandmarkTiltDeg = 25.0, kLineTiltDeg = -10.0;
// Assumed (docs/experiments.md): a robot seen is remembered this long; a run
// that stands this long after its last stop is over.
constexpr double kRobotMemorySeconds = 3.0;
constexpr double kSettledSeconds = 5.0;
// Line confusion (Fig. 6.11-6.12): the estimate off by more than this while
// its spread sqrt(sd_x^2 + sd_y^2) is below kConfusionSpreadMm.
constexpr double kConfusionErrorMm = 500.0, kConfusionSpreadMm = 100.0;
// Faults (ReturnOptions::fault): when one begins, and what recovered means
// (the estimate's position within this of the truth).
constexpr int kFaultDelayMaxSteps = 6;
constexpr double kRecoveredMm = 100.0;

struct ReturnOptions {
  ReturnCondition condition = ReturnCondition::lines;
  ObserveMode observe = ObserveMode::model;
  std::uint64_t seed = 1;
  // The thesis's remedy for line confusion (sec. 6.3, b): walls/lines are
  // weighed only while the spread sqrt(sd_x^2 + sd_y^2) is below this; 0: always.
  double line_gate_mm = 0;
  double max_seconds = 600;
  // model: whether a reading says "line" (true) or "unknown" (false, the
  // thesis's simulator, sec. 5.4.2). frames: the wall/line step decides.
  bool model_kinds_known = true;
  // The stop rule also asks sd x <= this (0: the rule as printed, mean x +
  // sd x > 870 alone, which a reset spreading the samples over the field
  // meets anywhere; docs/experiments.md).
  double stop_max_sd_mm = 300;
  // The filter: the library's defaults (a wall/line reading re-places no
  // sample, ResetRule::never: the remedy for line confusion, docs/experiments.md).
  FilterParams filter = kDefaultFilterParams;
  GaitModel gait;
  RenderSettings render = RenderSettings::thesis_conditions();
  // A fault injected into the run (sim/faults.hpp, docs/reliability.md):
  // it begins 0 .. kFaultDelayMaxSteps steps (drawn) after the first
  // measuring step. none: the same window is drawn, with no effect.
  FaultClass fault = FaultClass::none;
  HeadMode head = HeadMode::schedule;
  ReturnStart start = ReturnStart::thesis;
  bool trace = false;  // keep every step, with its particles (for the pictures)
  std::function<void(int step, double t_s)> progress;  // called after every step, when set
};

struct ReturnStep {
  double t_s;
  FieldPose truth, estimate;
  double sd_x_mm, sd_y_mm, sd_theta_deg;
  Command command;
  CameraState head;
  std::vector<SeenLine> lines;  // the readings weighed in this step
  int landmarks, robots_seen, replaced;
  std::vector<FieldPose> particles;  // trace only
};

struct ReturnRun {
  int run = 0;
  FieldPose start = kReturnStart;  // the true pose the run started from
  double final_x_mm = 0, final_y_mm = 0, e_x_mm = 0;
  double t_g_s = -1;     // the time of the last stop; -1 when it never stopped
  bool stopped = false;  // stopped (and stayed) before max_seconds
  int resets = 0;        // samples re-placed from readings, over the run
  bool confused = false; // line confusion seen at some step
  int collisions = 0;    // steps blocked by the standing robot
  int wall_contacts = 0; // steps blocked by a wall
  int steps = 0;
  // The fault's window of steps [first, end) (-1: the run never measured);
  // whether its last step was walked before the run was over; the steps
  // after it until the estimate was within kRecoveredMm (0: at once; -1: not
  // in the run).
  int fault_first_step = -1, fault_end_step = -1;
  bool fault_ended = false;
  int recovery_steps = -1;
  // ReturnStart::uniform: the steps walked until the estimate was within
  // kLocalizedMm and kLocalizedDeg of the truth and stayed there to the
  // run's end (-1: not at the end).
  int localized_steps = -1;
  // Promises broken: a core call's status outside its contract, the
  // filter's invariants (sim/filter_checks.hpp); the first few described.
  long broken = 0;
  std::vector<std::string> first_broken;
  std::vector<ReturnStep> trace;
};

// The walking robot's decision from its estimated pose (sec. 6.3): side-step
// away from a robot within L_f ahead and L_s aside (obstacle_x > 0: it is on
// the right); steer off a touch line when |mean y| >= 700; otherwise head for
// the goal (950, 0), turning on the spot when more than 30 deg off.
Command return_behaviour(const FieldPose& estimate, bool obstacle, double obstacle_x);

// One run; deterministic for (options.seed, run). False (with a message) when
// the filter refuses its set-up or a camera state is impossible.
bool run_return(const ReturnOptions& options, int run, ReturnRun* out, std::string* error);

// The conditions' streams: independent seeds from (seed, run, purpose).
std::uint64_t run_seed(std::uint64_t seed, int run, std::uint64_t purpose);

}  // namespace sim
}  // namespace turf

#endif  // TURF_SIM_RETURN_TASK_HPP
