// The thesis's robot-distance experiment (sec. 5.3.2, Fig. 5.8/5.9) on a
// rendered corpus: every frame of scenario robot_ahead through the core's
// extract_robots, exactly as `turf robots FRAME.pam` runs it (the camera
// state from the side file, the robot's reading), the usable observation
// nearest the truth's contact point matched to it. docs/accuracy.md gives the
// results (host only).
#ifndef TURF_EVAL_ROBOTS_EXPERIMENT_HPP
#define TURF_EVAL_ROBOTS_EXPERIMENT_HPP

#include <map>
#include <string>
#include <vector>

#include "eval/failure.hpp"
#include "eval/frame_input.hpp"
#include "eval/stats.hpp"
#include "turf/robots.hpp"

namespace turf {
namespace eval {

constexpr double kRobotWithin = 0.10;     // the thesis's target: within 10% of the distance
constexpr double kRobotGoalShare = 0.95;  // of the views with the contact in the image
constexpr double kRobotGoalFromMm = 200, kRobotGoalToMm = 1000;

// One view: its truth and the robot matched to it.
struct RobotView {
  std::string name;
  double distance_mm = 0, tilt_deg = 0, pan_deg = 0;  // the scenario's parameters
  bool in_view = false;                                // truth.robots has the robot
  std::string truth_team;
  double truth_x = 0, truth_y = 0, truth_mm = 0;  // contact_robot_mm and its length
  bool contact_in_image = false;
  double contact_px[2] = {0, 0};
  Status tilt = Status::ok;
  int robots = 0, usable = 0;  // robots the step reported; with a usable observation
  bool matched = false;
  Team team = Team::red;
  int pixels = 0;
  double centre[2] = {0, 0};
  int foot[2] = {0, 0};
  bool found = false;
  double x_mm = 0, y_mm = 0, measured_mm = 0;
  int others = 0;  // usable observations not matched
  double error() const { return measured_mm - truth_mm; }
  bool within() const;
  bool team_right() const;
};

// The side file's params and its one robot's truth; false with a message.
bool read_robot_truth(const host::Json& side, RobotView* v, std::string* error);
// Of the usable observations, the one nearest the truth's contact point.
void match_robot(const RobotResult& result, RobotView* v);

struct RobotsSummary {
  int views = 0, in_view = 0, in_image = 0;
  int matched = 0, matched_in_image = 0;  // the robot found (a usable observation matched)
  int found_flag = 0, nearer_than = 0;    // of the matched: the foot found / "nearer than" the border pixel
  int within = 0, within_in_image = 0, within_found_flag = 0;
  int not_usable = 0;  // robot in view, reported, but no usable observation
  int others = 0, other_views = 0, wrong_team = 0;
  Stat truth, measured, error;
  Stat error_in_image;  // the views with the contact in the image
};
void add_view(const RobotView& v, RobotsSummary* s);
Json summary_json(const RobotsSummary& s);

struct RobotsExperimentOptions {
  std::string corpus;
  FootRule foot = kDefaultFootRule;
  CameraSource camera = CameraSource::reading;
};

struct RobotsExperiment {
  RobotsExperimentOptions options;
  bool clean = false;
  std::vector<RobotView> views;
  std::map<double, RobotsSummary> by_distance;
  RobotsSummary goal_range, all;  // 200..1000 mm, every distance
  bool goal_met() const;
};

// Failures: the corpus's, no_frames, a frame's (load_frame), bad_side_file, the robot step's status.
bool run_robots_experiment(const RobotsExperimentOptions& options, RobotsExperiment* out, Failure* f);

Json robots_experiment_json(const RobotsExperiment& e);
std::string robots_experiment_markdown(const RobotsExperiment& e);
std::string robots_experiment_csv(const RobotsExperiment& e);
std::string robots_observations_csv(const RobotsExperiment& e);

}  // namespace eval
}  // namespace turf

#endif  // TURF_EVAL_ROBOTS_EXPERIMENT_HPP
