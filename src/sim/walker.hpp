// The walking robot of the closed-loop simulator (host only, doubles): the
// commands a behaviour gives, the true motion they make (the commanded step,
// scaled by the run's stride, plus the gait's noise), the posture and the head
// schedule (thesis sec. 6.3: the pan through 0, 30, 60, 30, -30, -60, -30 deg
// every 0.8 s). The gait figures are assumptions: docs/experiments.md.
#ifndef TURF_SIM_WALKER_HPP
#define TURF_SIM_WALKER_HPP

#include <array>
#include <cstdint>

#include "sim/random.hpp"
#include "sim/world.hpp"
#include "turf/localization.hpp"

namespace turf {
namespace sim {

// The thesis's gait (sec. 6.2.1, 5.3): about 80 mm a step, 2 steps a second.
// (It also prints 0.13 m/s, which would be 1.6 steps a second: the issue's
// 2 steps a second is kept, docs/experiments.md.)
constexpr double kStepSeconds = 0.5;
constexpr double kStepLengthMm = 80.0;
constexpr double kSideStepMm = 50.0;       // a side step (assumed)
constexpr double kMaxWalkingTurnDeg = 10.0;  // a turn made while stepping forward (assumed)
constexpr double kMaxSpotTurnDeg = 30.0;     // a turn on the spot (assumed)

// The head's pan schedule (sec. 6.3): one of kHeadPans every kHeadPeriodSeconds,
// asynchronous with the walk.
constexpr double kHeadPeriodSeconds = 0.8;
constexpr int kHeadPanCount = 7;
constexpr double kHeadPans[kHeadPanCount] = {0, 30, 60, 30, -30, -60, -30};
int head_phase(double t_s);  // floor(t / 0.8)
double scheduled_pan_deg(double t_s);

// One walking command in the robot frame, the thesis's convention: dx to the
// right, dy forward, dtheta counter-clockwise, "move, then turn".
struct Command {
  double dx_mm, dy_mm, dtheta_deg;
};
constexpr Command kStand{0, 0, 0};
Command forward_step(double turn_deg);  // 80 mm forward, the turn clamped to +-10 deg
Command spot_turn(double turn_deg);     // the turn clamped to +-30 deg
Command side_step(double sign);         // 50 mm to the right (sign > 0) or left
bool is_standing(const Command& c);

// The commanded step as the filter's odometry (rounded to its formats).
Odometry odometry_of(const Command& c);

// The leg heights (mm) the posture table gives while the command is walked:
// forward1 and forward2 of Table 3.1 on alternate steps, turn1 for a turn on
// the spot, forward1 standing.
std::array<double, 3> posture_legs_mm(const Command& c, int step);

// The gait's truth (assumed, docs/experiments.md). Per run: the stride, the
// share of a commanded translation the legs really make; a drift, a turn the
// legs add every walking step. Per step: the noise the filter's motion model
// assumes (localization.hpp's FilterParams: 10 % of the step's length in dx
// and dy, at least 2 mm; 2 deg + 10 % of the turn).
struct GaitModel {
  double stride_mean = 0.9, stride_sd = 0.05;
  double drift_sd_deg = 0.5;
  double translation_noise = 0.10, translation_noise_min_mm = 2.0;
  double rotation_noise_deg = 2.0, rotation_per_turn = 0.10;
};
struct Gait {
  double stride, drift_deg;
};
Gait draw_gait(const GaitModel& model, Random* rng);

// The true motion of one command (standing still: none).
FieldPose walk(const FieldPose& pose, const Command& c, const GaitModel& model, const Gait& gait, Random* rng);

// The true motion of command c, unless it would put the robot's footprint on
// `obstacle`'s (another robot standing) or outside the walls: then the robot
// stays where it is (its odometry still says it walked).
enum class Blocked : std::uint8_t { no, by_robot, by_wall };
Blocked walk_unless_blocked(const Command& c, const GaitModel& model, const Gait& gait, const FieldPose& obstacle,
                            Random* rng, FieldPose* pose);

// A point of the robot frame before command c, in the frame after it (the
// command as the robot believes it walked): how a robot carries what it saw.
void carry_point(const Command& c, double* x_mm, double* y_mm);

// The filter's estimate in the simulator's units (mm, deg).
struct Estimate {
  double x, y, theta, sd_x, sd_y, sd_theta;
};
Estimate estimate_of(const PoseEstimate& e);

// An angle wrapped to (-180, 180] deg.
double wrap_deg(double deg);
// Degrees and millimetres to the core's formats, rounded to nearest (via q16
// degrees; 1/16 mm).
Angle angle_of_deg(double deg);
mm_q4 q4_of_mm(double mm);

}  // namespace sim
}  // namespace turf

#endif  // TURF_SIM_WALKER_HPP
