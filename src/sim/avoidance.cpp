#include "sim/avoidance.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "sim/filter_checks.hpp"
#include "sim/view.hpp"
#include "turf/field.hpp"

namespace turf {
namespace sim {

namespace {


// Where the avoidance experiments start: between the halfway line (x = 0)
// and penalty line 2 (x = 950), sec. 6.2.1.
constexpr double kHalfX0 = 150, kHalfX1 = 800, kHalfY = 650;
constexpr double kLineHalfWidth = 12.5;
// Sec. 6.2.2: the head's (t, p) cycle while avoiding robots; the wall/line
// experiment (whose head the thesis does not give) uses the same pans with
// the head lowered to t = -30, so that the floor from 145 mm on is in view.
constexpr double kRobotTiltDeg = 10.0, kLineAvoidTiltDeg = -30.0;
constexpr double kAvoidancePans[4] = {0, -45, 0, 45};
// With the head at t = 10 the floor is in view from 350 mm on: the robots of
// the robot experiment turn from walls/lines within this (assumed).
constexpr double kRobotsAvoidLineMm = 350.0;
// A robot does not turn on the spot while the other is remembered nearer.
constexpr double kTurnClearanceMm = 450.0, kMaxWaitSeconds = 4.0;
// How long a wall/line seen is remembered (carried by the commands walked).
constexpr double kLineMemorySeconds = 2.0;

// One robot of an avoidance experiment: its truth and gait, and what it is
// doing: a decision is walked one step late (return_task.cpp), a turn away
// from a line takes several steps.
struct Agent {
  FieldPose truth;
  Gait gait;
  Random rng;
  Command pending = kStand;
  int turn_steps = 0;
  double turn_per_step = 0;
  // The nearest wall/line seen lately, as the foot of its perpendicular in
  // Sigma_robot, carried by the commands walked since: a line soon passes
  // below the image (the floor nearer than 145-350 mm, by the tilt, is out of view).
  bool remembers = false;
  double foot_x = 0, foot_y = 0, age = 0;
  // The other robot seen lately (the nearest point seen, Sigma_robot),
  // carried likewise: the floor nearer than 350 mm is out of view at t = 10.
  bool remembers_robot = false;
  double robot_x = 0, robot_y = 0, robot_age = 0;
  double waited = 0;  // seconds a turn has waited for the other robot
};

Agent make_agent(const FieldPose& start, const GaitModel& model, std::uint64_t seed) {
  Agent a{start, Gait{}, Random{seed}};
  a.gait = draw_gait(model, &a.rng);
  return a;
}

FieldPose random_start(Random* rng) {
  return FieldPose{rng->range(kHalfX0, kHalfX1), rng->range(-kHalfY, kHalfY), rng->range(-180.0, 180.0)};
}

double lambda_of(const Agent& a) { return std::hypot(a.foot_x, a.foot_y); }
double zeta_of(const Agent& a) { return std::atan2(-a.foot_x, a.foot_y) * 180.0 / kPi; }

// The remembered line seen from where command c leads: the line n . p =
// lambda (n its unit normal) from the moved origin and the turned axes.
void carry_line(const Command& c, Agent* a) {
  if (!a->remembers) return;
  const double lambda = lambda_of(*a), nx = a->foot_x / lambda, ny = a->foot_y / lambda;
  const double moved = lambda - (nx * c.dx_mm + ny * c.dy_mm);
  const double r = -c.dtheta_deg * kPi / 180.0;
  a->foot_x = moved * (nx * std::cos(r) - ny * std::sin(r));
  a->foot_y = moved * (nx * std::sin(r) + ny * std::cos(r));
  a->age += kStepSeconds;
  a->remembers = moved > 0 && a->age <= kLineMemorySeconds;
}

// The nearest wall/line of this step's readings replaces the memory.
void remember_lines(const Percept& seen, Agent* a) {
  const SeenLine* near = nullptr;
  for (const SeenLine& l : seen.lines) {
    if (l.lambda_mm > 0 && (near == nullptr || l.lambda_mm < near->lambda_mm)) near = &l;
  }
  if (near == nullptr) return;
  const double z = near->zeta_deg * kPi / 180.0;
  a->remembers = true;
  a->foot_x = -near->lambda_mm * std::sin(z), a->foot_y = near->lambda_mm * std::cos(z);
  a->age = 0;
}

// Fig. 6.1 (its details assumed): when the remembered wall/line will be
// within `within_mm` once the command being walked is done (a decision takes
// effect one step late: the thesis's reason for 200 mm), its foot ahead, the
// robot stops and plans to turn on the spot until the line is behind it
// (180 - |zeta| deg away from it, plus up to kTurnJitterDeg). True when it did.
bool plan_line_avoidance(double within_mm, Agent* a) {
  Agent after = *a;
  carry_line(a->pending, &after);
  if (!after.remembers || lambda_of(after) > within_mm || std::fabs(zeta_of(after)) >= 90) return false;
  const double zeta = zeta_of(after);
  const double total = 180.0 - std::fabs(zeta) + kTurnJitterDeg * a->rng.uniform();
  const double direction = zeta >= 0 ? -1.0 : 1.0;  // the line on the left: turn right
  a->turn_steps = static_cast<int>(std::ceil(total / kMaxSpotTurnDeg));
  a->turn_per_step = direction * total / a->turn_steps;
  a->remembers = false;
  return true;
}

// The next decision of a robot that is turning away, or else walks straight on.
Command walking_decision(Agent* a) {
  if (a->turn_steps > 0) {
    --a->turn_steps;
    return spot_turn(a->turn_per_step);
  }
  return forward_step(0);
}

// Whether the robot at `p` walks into a wall: its head or front legs (the
// front of its footprint, y >= 0 of its own frame) beyond the field. (A
// turn on the spot swings the rear over the sloped wall: that is no fall.)
bool front_meets_wall(const FieldPose& p) {
  for (int k = 0; k < kFootprintOutlinePoints; ++k) {
    double x = 0, y = 0, xr = 0, yr = 0;
    footprint_outline_point(p, k, &x, &y);
    field_to_robot(p, x, y, &xr, &yr);
    if (yr >= 0 && !inside_field(q4_of_mm(x), q4_of_mm(y))) return true;
  }
  return false;
}

// The true motion of an agent's pending command, blocked by a wall or by
// another robot's footprint (then it stays: the legs push in vain); then the
// memory carried by the command as the odometry says it was walked (`said`).
enum class Moved { freely, wall, robot };
Moved move_agent(Agent* a, const GaitModel& model, const FieldPose* other, const Command& said) {
  const FieldPose moved = walk(a->truth, a->pending, model, a->gait, &a->rng);
  carry_line(said, a);
  if (a->remembers_robot) {
    carry_point(said, &a->robot_x, &a->robot_y);
    a->robot_age += kStepSeconds;
    a->remembers_robot = a->robot_age <= kRobotMemorySeconds;
  }
  if (front_meets_wall(moved) && !(a->pending.dx_mm == 0 && a->pending.dy_mm == 0)) return Moved::wall;
  if (other != nullptr && footprints_overlap(moved, *other)) return Moved::robot;
  a->truth = moved;
  return Moved::freely;
}

// The wall/line avoidance of one step: perceive, remember, decide.
Command line_decision(const Percept& seen, double within_mm, Agent* a, bool* stopped) {
  remember_lines(seen, a);
  *stopped = a->turn_steps == 0 && !is_standing(a->pending) && plan_line_avoidance(within_mm, a);
  return *stopped ? kStand : walking_decision(a);
}

double footprint_gap(const FieldPose& a, const FieldPose& b) {
  if (footprints_overlap(a, b)) return 0;
  double gap = 1e300;
  for (int k = 0; k < kFootprintOutlinePoints; ++k) {
    double x = 0, y = 0, nx = 0, ny = 0;
    footprint_outline_point(a, k, &x, &y);
    nearest_footprint_point(b, x, y, &nx, &ny);
    gap = std::min(gap, std::hypot(nx - x, ny - y));
  }
  return gap;
}

// One feature's encounter in progress (Table 6.1), from the truth.
struct Encounter {
  bool active = false, failed = false;
  double side = 0;  // the sign of the signed distance when it began
  bool in_fault = false;  // it began in a fault's window or within kFaultSteps after it
};

// Feet beyond feature j's far edge, seen from `side`.
int feet_out(const FieldPose& p, int j, double side) {
  int n = 0;
  for (const auto& f : kRobotFeet) {
    double x = 0, y = 0;
    robot_to_field(p, f[0], f[1], &x, &y);
    n += side * signed_distance_mm(j, x, y) < -kLineHalfWidth;
  }
  return n;
}

// An encounter over: avoided, or failed.
void close_encounter(const Encounter& e, bool wall, LineAvoidance* out) {
  (wall ? out->wall_avoided : out->line_avoided) += !e.failed;
  (wall ? out->wall_hits : out->feet_out) += e.failed;
  out->fault_avoided += e.in_fault && !e.failed;
}

// One step of the wall/line encounters (Table 6.1), from the truth: one
// begins when the origin is within kEncounterMm of a feature while heading
// for it (its foot of perpendicular within 60 deg of straight ahead); it
// fails when the footprint meets a wall or two feet get beyond a line.
void track_line_encounters(const FieldPose& p, bool hit_wall, bool in_fault, Encounter (&enc)[kFieldLineCount],
                           LineAvoidance* out) {
  for (int j = 0; j < kFieldLineCount; ++j) {
    const bool wall = kFieldLines[j].kind == FeatureKind::wall;
    const double d = distance_to_feature_mm(j, p.x_mm, p.y_mm);
    Encounter& e = enc[j];
    double lambda = 0, zeta = 0;
    line_from_pose(p, j, &lambda, &zeta);
    if (!e.active && d < kEncounterMm && std::fabs(zeta) < 60) {
      e = Encounter{true, false, signed_distance_mm(j, p.x_mm, p.y_mm) >= 0 ? 1.0 : -1.0, in_fault};
      ++(wall ? out->wall_encounters : out->line_encounters);
      out->fault_encounters += in_fault;
    }
    if (!e.active) continue;
    e.failed = e.failed || (wall ? hit_wall && d < kEncounterEndMm : feet_out(p, j, e.side) >= 2);
    if (d > kEncounterEndMm) {
      e.active = false;
      close_encounter(e, wall, out);
    }
  }
}

// The robot seen now replaces the memory (within a step, the nearest seen).
// True when the robot remembered is within L_f ahead and L_s aside (sec.
// 6.2.2): the robot then stops, or side-steps away from it.
bool remember_robot(const Percept& seen, Agent* a) {
  for (const SeenRobot& r : seen.robots) {
    if (!a->remembers_robot || a->robot_age > 0 || std::hypot(r.x_mm, r.y_mm) < std::hypot(a->robot_x, a->robot_y)) {
      a->remembers_robot = true, a->robot_x = r.x_mm, a->robot_y = r.y_mm, a->robot_age = 0;
    }
  }
  return a->remembers_robot && a->robot_y > 0 && a->robot_y < kAvoidAheadMm && std::fabs(a->robot_x) < kAvoidSideMm;
}

// The decision of one robot of the robot experiment: with the other robot
// `near`, stop (the stop type) or side-step away from it; else avoid
// walls/lines.
void robot_decision(const Percept& seen, bool near, bool stop_type, Agent* a, RobotAvoidance* out) {
  // A turn on the spot swings the rear through 160 mm: it waits while
  // the other robot is remembered that near (assumed, docs/experiments.md).
  // It waits at most kMaxWaitSeconds (two robots may wait for each other).
  const bool too_close_to_turn = a->remembers_robot && std::hypot(a->robot_x, a->robot_y) < kTurnClearanceMm;
  if (a->turn_steps > 0 && too_close_to_turn && a->waited < kMaxWaitSeconds) {
    a->pending = kStand;
    a->waited += kStepSeconds;
    ++out->waits;
  } else if (near && a->turn_steps == 0) {
    a->waited = 0;
    remember_lines(seen, a);
    a->pending = stop_type ? kStand : side_step(a->robot_x >= 0 ? -1.0 : 1.0);
    ++(stop_type ? out->stops : out->side_steps);
  } else {
    bool stopped = false;
    if (a->turn_steps == 0) a->waited = 0;
    a->pending = line_decision(seen, kRobotsAvoidLineMm, a, &stopped);
    out->line_stops += stopped;
  }
}

// The two robots' encounter in progress (Table 6.2), from the truth.
struct RobotEncounter {
  bool active = false, failed = false;
};

// One step of the encounter: it begins within kRobotEncounterMm, fails when
// the two touch, ends beyond kRobotEncounterEndMm.
void track_robot_encounter(const Agent (&agents)[2], bool touched, RobotEncounter* e, RobotAvoidance* out) {
  const double gap = footprint_gap(agents[0].truth, agents[1].truth);
  if (!e->active && gap < kRobotEncounterMm) {
    e->active = true, e->failed = false;
    ++out->encounters;
  }
  if (!e->active) return;
  if ((touched || gap <= 0) && !e->failed) {  // what the two were doing when they first touched
    out->touch_turning += agents[0].turn_steps > 0 || agents[1].turn_steps > 0 ||
                          agents[0].pending.dtheta_deg != 0 || agents[1].pending.dtheta_deg != 0;
    out->touch_unseen += !agents[0].remembers_robot && !agents[1].remembers_robot;
  }
  e->failed = e->failed || touched || gap <= 0;
  if (gap > kRobotEncounterEndMm) {
    e->active = false;
    out->avoided += !e->failed;
    out->collisions += e->failed;
  }
}

}  // namespace

bool run_avoid_lines(const AvoidOptions& o, LineAvoidance* out, std::string* error) {
  *out = LineAvoidance{};
  if (o.observe == ObserveMode::model && fault_needs_frames(o.fault)) {
    *error = std::string("the fault ") + fault_name(o.fault) + " needs frames mode";
    return false;
  }
  Random start_rng{o.seed * 0x9E3779B97F4A7C15ull + 11}, sense{o.seed * 0x9E3779B97F4A7C15ull + 12};
  Random fault_rng{o.seed * 0x9E3779B97F4A7C15ull + 13};
  Agent a = make_agent(random_start(&start_rng), o.gait, start_rng.next());
  Observer observer(o.observe, o.render);
  Encounter enc[kFieldLineCount];
  const FieldPose no_robot{1e6, 1e6, 0};  // a kidnap avoids no robot here
  Fault fault;
  const int steps = static_cast<int>(o.minutes * 60 / kStepSeconds);
  for (int k = 0; k < steps; ++k) {
    const double t = k * kStepSeconds;
    if (o.fault != FaultClass::none && k % kFaultPeriodSteps == kFaultPhaseSteps) {
      fault = draw_fault(o.fault, k, no_robot, &fault_rng);
      ++out->fault_windows;
    }
    CameraState head;
    head.tilt_deg = kLineAvoidTiltDeg;
    head.pan_deg = kAvoidancePans[head_phase(t) % 4];
    head.legs_mm = posture_legs_mm(a.pending, k);
    if (kidnapped_at(fault, k)) a.truth = fault.kidnap_to;
    const bool hit_wall = move_agent(&a, o.gait, nullptr, odometry_said(fault, k, a.pending)) == Moved::wall;
    Looking looking;
    looking.lines = true;
    Percept seen;
    if (!look_through(fault, k, &observer, a.truth, head, {}, looking, &sense, &seen)) {
      *error = "impossible camera state";
      return false;
    }
    for (const std::string& b : seen.broken) {
      keep_broken("step " + std::to_string(k), b, &out->broken, &out->first_broken);
    }
    bool stopped = false;
    a.pending = line_decision(seen, kAvoidLineMm, &a, &stopped);
    if (stopped) {
      ++out->stops;
      double nearest = 1e300;
      for (int j = 0; j < kFieldLineCount; ++j) {
        nearest = std::min(nearest, distance_to_feature_mm(j, a.truth.x_mm, a.truth.y_mm));
      }
      if (nearest > kAvoidLineMm + kStepLengthMm) ++out->early_stops;
    }
    const bool in_fault = fault.first_step >= 0 && k >= fault.first_step && k < fault.end_step + kFaultSteps;
    track_line_encounters(a.truth, hit_wall, in_fault, enc, out);
    out->steps = k + 1;
    if (o.progress && k % 2 == 1) o.progress(t + kStepSeconds);
  }
  for (int j = 0; j < kFieldLineCount; ++j) {
    if (enc[j].active) close_encounter(enc[j], kFieldLines[j].kind == FeatureKind::wall, out);
  }
  return true;
}

bool run_avoid_robots(const AvoidOptions& o, RobotAvoidance* out, std::string* error) {
  *out = RobotAvoidance{};
  Random start_rng{o.seed * 0x9E3779B97F4A7C15ull + 21}, sense{o.seed * 0x9E3779B97F4A7C15ull + 22};
  // Agent 0 is the stop type, agent 1 the side-step type (sec. 6.2.2).
  Agent agents[2] = {make_agent(random_start(&start_rng), o.gait, start_rng.next()),
                     make_agent(random_start(&start_rng), o.gait, start_rng.next())};
  while (footprint_gap(agents[0].truth, agents[1].truth) < kRobotEncounterEndMm) {
    agents[1].truth = random_start(&start_rng);
  }
  Observer observers[2] = {Observer(o.observe, o.render), Observer(o.observe, o.render)};
  RobotEncounter encounter;
  int head_hold[2] = {-1, -1};  // the head's phase, held while a robot is near
  const int steps = static_cast<int>(o.minutes * 60 / kStepSeconds);
  for (int k = 0; k < steps; ++k) {
    const double t = k * kStepSeconds;
    bool touched = false;
    for (int i = 0; i < 2; ++i) {
      Agent& a = agents[i];
      const Agent& other = agents[1 - i];
      touched = move_agent(&a, o.gait, &other.truth, a.pending) == Moved::robot || touched;
      const int phase = head_hold[i] >= 0 ? head_hold[i] : head_phase(t);
      CameraState head;
      head.tilt_deg = kRobotTiltDeg;
      head.pan_deg = kAvoidancePans[phase % 4];
      head.legs_mm = posture_legs_mm(a.pending, k);
      Looking looking;
      looking.lines = true;
      looking.robots = true;
      Percept seen;
      if (!observers[i].look(a.truth, head, {OtherRobot{other.truth, i == 0 ? Team::blue : Team::red}}, looking,
                             &sense, &seen)) {
        *error = "impossible camera state";
        return false;
      }
      const bool near = remember_robot(seen, &a);
      head_hold[i] = near && a.robot_age == 0 ? phase : -1;
      robot_decision(seen, near, i == 0, &a, out);
    }
    track_robot_encounter(agents, touched, &encounter, out);
    out->steps = k + 1;
    if (o.progress && k % 2 == 1) o.progress(t + kStepSeconds);
  }
  if (encounter.active) {
    out->avoided += !encounter.failed;
    out->collisions += encounter.failed;
  }
  return true;
}

}  // namespace sim
}  // namespace turf
