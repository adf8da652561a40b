#include "sim/return_task.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>

#include "sim/filter_checks.hpp"
#include "sim/view.hpp"

namespace turf {
namespace sim {

namespace {


FieldPose pose_of(const turf::Pose& p) { return FieldPose{p.x / 16.0, p.y / 16.0, angle_to_deg_q16(p.theta) / 65536.0}; }

bool uses_lines(ReturnCondition c) { return c == ReturnCondition::lines || c == ReturnCondition::both; }
bool uses_landmarks(ReturnCondition c) { return c == ReturnCondition::landmarks || c == ReturnCondition::both; }

// The robot seen lately (the nearest point seen, Sigma_robot), carried by the
// commands walked since.
struct RobotMemory {
  bool seen = false;
  double x = 0, y = 0, age = 0;
};

// The samples spread around the start (sec. 6.3), or uniform over the field
// (ReturnStart::uniform). False when the filter refuses its parameters.
bool init_filter(const ReturnOptions& o, Random* start_rng, ParticleFilter* filter) {
  const turf::Pose start{q4_of_mm(kReturnStart.x_mm), q4_of_mm(kReturnStart.y_mm),
                         angle_of_deg(kReturnStart.theta_deg)};
  const std::uint32_t filter_seed = static_cast<std::uint32_t>(start_rng->next());
  if (o.start == ReturnStart::uniform) return init_uniform(filter_seed, o.filter, filter) == Status::ok;
  return init_gaussian(filter_seed, o.filter, start, q4_of_mm(kStartSdMm),
                       static_cast<std::int32_t>(kStartSdDeg * 65536), filter) == Status::ok;
}

// ReturnStart::uniform's truth: anywhere inside the walls, 150 mm clear of
// them and of the standing robot, any heading.
FieldPose uniform_start(Random* rng) {
  for (;;) {
    const FieldPose p{rng->range(-kFieldHalfLengthMm + 150.0, kFieldHalfLengthMm - 150.0),
                      rng->range(-kFieldHalfWidthMm + 150.0, kFieldHalfWidthMm - 150.0), rng->range(-180.0, 180.0)};
    if (std::fabs(p.x_mm) + std::fabs(p.y_mm) <= kFieldCornerMm - 250.0 &&
        std::hypot(p.x_mm - kStandingRobot.x_mm, p.y_mm - kStandingRobot.y_mm) > 300.0) {
      return p;
    }
  }
}

// This step's decision from the estimate: stop past kStopX (sec. 6.3), else
// the return behaviour. Sets *over when the run is over after this step.
Command return_decision(const ReturnOptions& o, const Estimate& e, const RobotMemory& robot, double t, double* stood,
                        bool* over, ReturnRun* out) {
  const bool stop = e.x + e.sd_x > kStopX && (o.stop_max_sd_mm <= 0 || e.sd_x <= o.stop_max_sd_mm);
  if (stop) {
    if (!out->stopped) out->t_g_s = t + kStepSeconds;
    out->stopped = true;
    // Odometry and walls/lines: the run is over after this step; with
    // landmarks the robot keeps looking, and walks again if the samples
    // move back (sec. 6.3), until it has stood kSettledSeconds.
    *stood += kStepSeconds;
    // From a uniform start the run goes on: standing, it keeps looking.
    *over = o.start == ReturnStart::thesis && (!uses_landmarks(o.condition) || *stood >= kSettledSeconds);
    return kStand;
  }
  out->stopped = false;
  *stood = 0;
  const bool obstacle = robot.seen && robot.age <= kRobotMemorySeconds && robot.y > 0 && robot.y < kAvoidAheadMm &&
                        std::fabs(robot.x) < kAvoidSideMm;
  return return_behaviour(FieldPose{e.x, e.y, e.theta}, obstacle, robot.x);
}

// The true motion of command c: blocked by the standing robot or a wall.
void walk_blocked(const Command& c, const GaitModel& model, const Gait& gait, Random* gait_rng, FieldPose* truth,
                  ReturnRun* out) {
  const Blocked b = walk_unless_blocked(c, model, gait, kStandingRobot, gait_rng, truth);
  out->collisions += b == Blocked::by_robot ? 1 : 0;
  out->wall_contacts += b == Blocked::by_wall ? 1 : 0;
}

// The head (sec. 6.3): t = 25 while measuring landmarks, -10 otherwise;
// with both, the two alternate every head period; or the active head's
// `chosen` view. And what is looked for.
void plan_look(const ReturnOptions& o, bool measuring, const Estimate& e, const Command& c, int k, double t,
               const HeadView* chosen, CameraState* head, Looking* looking) {
  const bool landmark_phase =
      chosen != nullptr ? chosen->landmarks
                        : measuring && uses_landmarks(o.condition) &&
                              (o.condition == ReturnCondition::landmarks || head_phase(t) % 2 == 1);
  head->tilt_deg = landmark_phase ? kLandmarkTiltDeg : kLineTiltDeg;
  head->pan_deg = chosen != nullptr ? angle_to_deg_q16(chosen->head.pan) / 65536.0 : scheduled_pan_deg(t);
  head->legs_mm = posture_legs_mm(c, k);
  const bool spread_ok = o.line_gate_mm <= 0 || e.sd_x < o.line_gate_mm;
  looking->lines = measuring && uses_lines(o.condition) && !landmark_phase && spread_ok;
  // model: the penalty and halfway lines only, as the thesis's simulator (sec. 5.4.2).
  looking->walls = false;
  looking->kinds_known = o.model_kinds_known;
  looking->landmarks = landmark_phase;
  looking->robots = !landmark_phase;
}

// The nearest robot seen now replaces the memory.
void remember_robots(const Percept& seen, RobotMemory* robot) {
  for (std::size_t r = 0; r < seen.robots.size(); ++r) {
    const SeenRobot& sr = seen.robots[r];
    if (r == 0 || std::hypot(sr.x_mm, sr.y_mm) < std::hypot(robot->x, robot->y)) robot->x = sr.x_mm, robot->y = sr.y_mm;
    robot->seen = true;
    robot->age = 0;
  }
}

// The step's readings for the filter (up to kMaxReadings of each kind), and
// in `used` the walls/lines among them.
StepReadings readings_of(const Percept& seen, std::vector<SeenLine>* used) {
  StepReadings readings{};
  for (const SeenLine& l : seen.lines) {
    if (readings.line_count == kMaxReadings) break;
    readings.lines[readings.line_count++] = l.reading;
    used->push_back(l);
  }
  for (const LandmarkReading& l : seen.landmarks) {
    if (readings.landmark_count < kMaxReadings) readings.landmarks[readings.landmark_count++] = l;
  }
  return readings;
}

// The step kept for the pictures, with the filter's particles.
ReturnStep trace_step(double t, const FieldPose& truth, const Estimate& e, const Command& c, const CameraState& head,
                      const std::vector<SeenLine>& used, const Percept& seen, const StepResult& result,
                      const ParticleFilter& filter) {
  ReturnStep step{t + kStepSeconds, truth, FieldPose{e.x, e.y, e.theta}, e.sd_x, e.sd_y, e.sd_theta, c, head,
                  used, static_cast<int>(seen.landmarks.size()), static_cast<int>(seen.robots.size()),
                  result.replaced, {}};
  for (const Particle& p : filter.particles) step.particles.push_back(pose_of(p.pose));
  return step;
}

}  // namespace

const EnumName<ReturnStart> kReturnStartNames[2] = {{ReturnStart::thesis, "thesis"}, {ReturnStart::uniform, "uniform"}};
const EnumName<HeadMode> kHeadModeNames[2] = {{HeadMode::schedule, "schedule"}, {HeadMode::active, "active"}};

std::vector<HeadView> return_head_views(ReturnCondition condition, ObserveMode observe, CameraKind camera) {
  CameraModel model{};
  (void)make_camera_model(kErs1100Camera, camera, &model);
  const std::array<double, 3> legs = posture_legs_mm(kStand, 0);
  const LegHeights heights{q4_of_mm(legs[0]), q4_of_mm(legs[1]), q4_of_mm(legs[2])};
  std::vector<HeadView> views;
  for (const bool landmarks : {false, true}) {
    if (landmarks ? !uses_landmarks(condition) : !uses_lines(condition)) continue;
    for (const int pan : {0, 30, -30, 60, -60}) {
      const double tilt = landmarks ? kLandmarkTiltDeg : kLineTiltDeg;
      const HeadLooks looks{!landmarks && observe == ObserveMode::frames, !landmarks, landmarks,
                            q4_of_mm(kViewRangeMm), q4_of_mm(kHeadLandmarkNearMm), q4_of_mm(kViewRangeMm)};
      HeadView v{};
      if (make_head_view(kErs1100, model,
                         head_angles_from_deg_q16(static_cast<std::int32_t>(tilt * 65536), pan * 65536, 0), heights,
                         looks, &v) == Status::ok) {
        views.push_back(v);
      }
    }
  }
  return views;
}

const EnumName<ReturnCondition> kReturnConditionNames[4] = {{ReturnCondition::dead_reckoning, "dead-reckoning"},
                                                             {ReturnCondition::landmarks, "landmarks"},
                                                             {ReturnCondition::lines, "lines"},
                                                             {ReturnCondition::both, "both"}};

Command return_behaviour(const FieldPose& e, bool obstacle, double obstacle_x) {
  if (obstacle) return side_step(obstacle_x >= 0 ? -1.0 : 1.0);
  double desired = std::atan2(-e.y_mm, std::max(kGoalX - e.x_mm, 300.0)) * 180.0 / kPi;
  if (std::fabs(e.y_mm) >= kWallAvoidY) desired = e.y_mm > 0 ? -45.0 : 45.0;
  const double error = wrap_deg(desired - e.theta_deg);
  return std::fabs(error) > kMaxSpotTurnDeg ? spot_turn(error) : forward_step(error);
}

std::uint64_t run_seed(std::uint64_t seed, int run, std::uint64_t purpose) {
  Random r{seed * 0x9E3779B97F4A7C15ull + static_cast<std::uint64_t>(run) * 0xD1B54A32D192ED03ull + purpose};
  return r.next();
}

namespace {

// One run's state from step to step.
struct ReturnLoop {
  const ReturnOptions& o;
  ReturnRun* out;
  Random gait_rng, sense_rng, start_rng, fault_rng;
  Gait gait{};
  std::unique_ptr<ParticleFilter> filter = std::make_unique<ParticleFilter>();
  std::unique_ptr<FilterWorkspace> workspace = std::make_unique<FilterWorkspace>();
  Observer observer;
  std::vector<HeadView> views;  // the active head's (HeadMode::active)
  Estimate e{};
  // The truth starts where the samples are centred (sec. 6.3: the samples spread around it).
  FieldPose truth = kReturnStart;
  bool measuring = false;
  RobotMemory robot;
  double stood = 0;
  // A decision is walked one step late: the walk and the behaviour run
  // asynchronously, so a stop command still lets one step go (sec. 6.2.1;
  // the reason the stop rule reads 870 for a line at 950).
  Command pending = kStand;
  bool over = false;
  // The fault begins this many steps after the first measuring step.
  int fault_delay = 0;
  Fault fault;

  ReturnLoop(const ReturnOptions& options, int run, ReturnRun* result)
      : o(options), out(result), gait_rng{run_seed(o.seed, run, 1)}, sense_rng{run_seed(o.seed, run, 2)},
        start_rng{run_seed(o.seed, run, 3)}, fault_rng{run_seed(o.seed, run, 4)}, observer(o.observe, o.render) {
    gait = draw_gait(o.gait, &gait_rng);
    if (o.head == HeadMode::active) views = return_head_views(o.condition, o.observe, o.render.camera);
    fault_delay = static_cast<int>(fault_rng.integer(0, kFaultDelayMaxSteps));
  }

  void broke(int k, const std::string& what) {
    keep_broken("step " + std::to_string(k), what, &out->broken, &out->first_broken);
  }
  bool step(int k, std::string* error);
  const HeadView* active_view(int k);
  void track_recovery(int k);
};

bool ReturnLoop::step(int k, std::string* error) {
  const double t = k * kStepSeconds;
  // Measurements start once the mean x reaches 0 (sec. 6.3: past the robot);
  // from a uniform start, at once.
  if (!measuring && (e.x >= 0 || o.start == ReturnStart::uniform)) {
    measuring = true;
    fault = draw_fault(o.fault, k + fault_delay, kStandingRobot, &fault_rng);
    out->fault_first_step = fault.first_step;
    out->fault_end_step = fault.end_step;
  }
  const Command decision = return_decision(o, e, robot, t, &stood, &over, out);
  const Command c = pending;
  pending = decision;
  if (kidnapped_at(fault, k)) truth = fault.kidnap_to;
  walk_blocked(c, o.gait, gait, &gait_rng, &truth, out);
  // What the robot believes it walked: its odometry (a fault may make it lie).
  const Command said = odometry_said(fault, k, c);
  if (robot.seen) {
    carry_point(said, &robot.x, &robot.y);
    robot.age += kStepSeconds;
  }
  CameraState head;
  Looking looking;
  plan_look(o, measuring, e, c, k, t, active_view(k), &head, &looking);
  Percept seen;
  const std::vector<OtherRobot> others{OtherRobot{kStandingRobot, Team::blue}};
  if (!look_through(fault, k, &observer, truth, head, others, looking, &sense_rng, &seen)) {
    *error = "impossible camera state";
    return false;
  }
  for (const std::string& b : seen.broken) broke(k, b);
  remember_robots(seen, &robot);
  std::vector<SeenLine> used;
  const StepReadings readings = readings_of(seen, &used);
  StepResult result{};
  const Status s = srl_step(odometry_of(said), readings, filter.get(), workspace.get(), &result);
  if (s != Status::ok && s != Status::domain_error) broke(k, std::string("srl_step: ") + status_name(s));
  std::vector<std::string> broken;
  check_filter_state(*filter, &broken);
  if (s == Status::ok) check_estimate(result.estimate, &broken);
  for (const std::string& b : broken) broke(k, b);
  if (s == Status::ok) e = estimate_of(result.estimate);
  out->resets += result.replaced;
  out->steps = k + 1;
  const double off = std::hypot(e.x - truth.x_mm, e.y - truth.y_mm);
  if (off > kConfusionErrorMm && std::hypot(e.sd_x, e.sd_y) < kConfusionSpreadMm) out->confused = true;
  track_recovery(k);
  const bool localized = off <= kLocalizedMm && std::fabs(wrap_deg(e.theta - truth.theta_deg)) <= kLocalizedDeg;
  if (!localized) out->localized_steps = -1;
  if (localized && out->localized_steps < 0) out->localized_steps = k + 1;
  if (o.progress) o.progress(k + 1, t + kStepSeconds);
  if (o.trace) out->trace.push_back(trace_step(t, truth, e, c, head, used, seen, result, *filter));
  return true;
}

// The active head's choice from the filter as it stands (measuring only:
// before, the schedule looks for the standing robot); nullptr for the schedule.
const HeadView* ReturnLoop::active_view(int k) {
  if (views.empty() || !measuring) return nullptr;
  HeadChoice choice{};
  const Status s = choose_head(*filter, views.data(), static_cast<std::int32_t>(views.size()), workspace.get(), &choice);
  if (s != Status::ok) {
    broke(k, std::string("choose_head: ") + status_name(s));
    return nullptr;
  }
  return &views[static_cast<std::size_t>(choice.view)];
}

// The fault over (its last step done), the steps until the estimate is
// within kRecoveredMm of the truth.
void ReturnLoop::track_recovery(int k) {
  if (fault.end_step < 0 || k < fault.end_step - 1) return;
  out->fault_ended = true;
  if (out->recovery_steps < 0 && std::hypot(e.x - truth.x_mm, e.y - truth.y_mm) <= kRecoveredMm) {
    out->recovery_steps = k - (fault.end_step - 1);
  }
}

}  // namespace

bool run_return(const ReturnOptions& o, int run, ReturnRun* out, std::string* error) {
  *out = ReturnRun{};
  out->run = run;
  if (o.observe == ObserveMode::model && fault_needs_frames(o.fault)) {
    *error = std::string("the fault ") + fault_name(o.fault) + " needs frames mode";
    return false;
  }
  ReturnLoop l(o, run, out);
  if (o.start == ReturnStart::uniform) l.truth = uniform_start(&l.start_rng);
  out->start = l.truth;
  if (!init_filter(o, &l.start_rng, l.filter.get())) {
    *error = "the filter refused its parameters";
    return false;
  }
  PoseEstimate pe{};
  estimate_pose(*l.filter, &pe);
  l.e = estimate_of(pe);
  const int max_steps = static_cast<int>(o.max_seconds / kStepSeconds);
  for (int k = 0; k < max_steps && !l.over; ++k) {
    if (!l.step(k, error)) return false;
  }
  out->final_x_mm = l.truth.x_mm;
  out->final_y_mm = l.truth.y_mm;
  out->e_x_mm = l.truth.x_mm - kGoalX;
  if (!out->stopped) out->t_g_s = -1;
  return true;
}

}  // namespace sim
}  // namespace turf
