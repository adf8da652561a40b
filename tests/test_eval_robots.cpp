// The robot-distance experiment's matching rule and statistics (src/eval,
// docs/accuracy.md "Robots"): the usable observation nearest the truth's
// contact point, within 10 %, the goal.
#include <gtest/gtest.h>

#include <string>

#include "eval/robots_experiment.hpp"

namespace turf {
namespace eval {
namespace {

host::Json side_with_robot(double x, double y, bool contact_in_image) {
  return {{"params", {{"distance_mm", 500}, {"tilt_deg", 5}, {"pan_deg", 0}}},
          {"truth",
           {{"robots",
             {{{"team", "blue"},
               {"contact_robot_mm", {x, y}},
               {"contact_px", contact_in_image ? host::Json{43.5, 40} : host::Json()}}}}}}};
}

// Two usable observations and one unusable: the one nearer the contact is matched.
RobotResult two_robots() {
  RobotResult r{};
  r.count = 3;
  r.tilt = Status::ok;
  const struct {
    Team team;
    int x_mm, y_mm, distance_mm;
    Status status;
  } seen[3] = {{Team::red, 300, 800, 854, Status::ok},
               {Team::blue, 10, 480, 480, Status::ok},
               {Team::blue, 0, 500, 500, Status::behind_camera}};
  for (int k = 0; k < 3; ++k) {
    r.blobs[k].team = seen[k].team;
    r.blobs[k].pixels = 30 + k;
    r.observations[k].status = seen[k].status;
    r.observations[k].found = true;
    r.observations[k].position.x = seen[k].x_mm * kMmOne;
    r.observations[k].position.y = seen[k].y_mm * kMmOne;
    r.observations[k].distance = seen[k].distance_mm * kMmOne;
  }
  return r;
}

TEST(EvalRobots, TheNearestUsableObservationIsTheRobot) {
  RobotView v;
  std::string error;
  ASSERT_TRUE(read_robot_truth(side_with_robot(0, 500, true), &v, &error)) << error;
  EXPECT_TRUE(v.in_view);
  EXPECT_EQ(v.truth_mm, 500);
  EXPECT_EQ(v.distance_mm, 500);
  const RobotResult r = two_robots();
  match_robot(r, &v);
  EXPECT_EQ(v.robots, 3);
  EXPECT_EQ(v.usable, 2);
  ASSERT_TRUE(v.matched);
  EXPECT_EQ(v.pixels, 31);
  EXPECT_EQ(v.measured_mm, 480);
  EXPECT_EQ(v.error(), -20);
  EXPECT_TRUE(v.within());  // 20 <= 10 % of 500
  EXPECT_TRUE(v.team_right());
  EXPECT_EQ(v.others, 1);
}

TEST(EvalRobots, WithinTenPercentAndTheGoal) {
  RobotView near_miss;
  std::string error;
  ASSERT_TRUE(read_robot_truth(side_with_robot(0, 400, true), &near_miss, &error));
  match_robot(two_robots(), &near_miss);
  EXPECT_EQ(near_miss.error(), 80);
  EXPECT_FALSE(near_miss.within());  // 80 > 40
  RobotView hidden;
  ASSERT_TRUE(read_robot_truth(side_with_robot(0, 500, false), &hidden, &error));
  match_robot(two_robots(), &hidden);
  RobotsExperiment e;
  for (const RobotView* v : {&near_miss, &hidden}) {
    add_view(*v, &e.goal_range);
    add_view(*v, &e.all);
  }
  EXPECT_EQ(e.goal_range.views, 2);
  EXPECT_EQ(e.goal_range.in_image, 1);
  EXPECT_EQ(e.goal_range.matched, 2);
  EXPECT_EQ(e.goal_range.within, 1);
  EXPECT_EQ(e.goal_range.within_in_image, 0);
  EXPECT_EQ(e.goal_range.error_in_image.n(), 1);
  EXPECT_FALSE(e.goal_met());  // 0 of 1 with the contact in the image
  add_view(hidden, &e.goal_range);
  EXPECT_FALSE(e.goal_met());
  const Json j = summary_json(e.goal_range);
  EXPECT_EQ(j["within_10_percent"], 2);
  EXPECT_EQ(j["robot_found"], 3);
}

TEST(EvalRobots, ATruthWithoutWhatTheRuleNeedsIsRefused) {
  RobotView v;
  std::string error;
  EXPECT_FALSE(read_robot_truth(host::Json::object(), &v, &error));
  EXPECT_EQ(error, "side file without params.distance_mm");
  host::Json two = side_with_robot(0, 500, true);
  two["truth"]["robots"].push_back(two["truth"]["robots"][0]);
  EXPECT_FALSE(read_robot_truth(two, &v, &error));
  EXPECT_NE(error.find("more than one robot"), std::string::npos);
  host::Json no_contact = side_with_robot(0, 500, true);
  no_contact["truth"]["robots"][0]["contact_robot_mm"] = nullptr;
  EXPECT_FALSE(read_robot_truth(no_contact, &v, &error));
  host::Json none = side_with_robot(0, 500, true);
  none["truth"]["robots"] = host::Json::array();
  RobotView empty;
  EXPECT_TRUE(read_robot_truth(none, &empty, &error));
  EXPECT_FALSE(empty.in_view);
}

}  // namespace
}  // namespace eval
}  // namespace turf
