// The closed-loop simulator (src/sim/walker, view, observe, return_task,
// avoidance): the walker's motion and head schedule, what the camera sees,
// the thesis's behaviour rules, and the determinism of seeded runs.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "sim/avoidance.hpp"
#include "sim/return_task.hpp"
#include "sim/view.hpp"
#include "sim/walker.hpp"

namespace turf {
namespace sim {
namespace {

// ------------------------------------------------------------------ walker

TEST(SimWalker, CommandsAreClampedAndRoundedToTheFiltersFormats) {
  EXPECT_EQ(forward_step(25).dtheta_deg, kMaxWalkingTurnDeg);
  EXPECT_EQ(forward_step(-25).dtheta_deg, -kMaxWalkingTurnDeg);
  EXPECT_EQ(forward_step(3).dy_mm, kStepLengthMm);
  EXPECT_EQ(spot_turn(-100).dtheta_deg, -kMaxSpotTurnDeg);
  EXPECT_EQ(side_step(1).dx_mm, kSideStepMm);
  EXPECT_EQ(side_step(-1).dx_mm, -kSideStepMm);
  EXPECT_TRUE(is_standing(kStand));
  EXPECT_FALSE(is_standing(spot_turn(1)));
  const Odometry odo = odometry_of(Command{-12.53, 80, -10});
  EXPECT_EQ(odo.dx, -200);  // -12.53 mm = -200.48 sixteenths
  EXPECT_EQ(odo.dy, 80 * kMmOne);
  EXPECT_EQ(angle_to_deg_q16(odo.dtheta), -10 * 65536);
  // Table 3.1's postures by what the legs do.
  EXPECT_EQ(posture_legs_mm(kStand, 3)[2], 125);
  EXPECT_EQ(posture_legs_mm(spot_turn(20), 0)[2], 113);
  EXPECT_NE(posture_legs_mm(forward_step(0), 0)[0], posture_legs_mm(forward_step(0), 1)[0]);
}

TEST(SimWalker, TheHeadFollowsTheThesisSchedule) {
  // Sec. 6.3: p through 0, 30, 60, 30, -30, -60, -30 every 0.8 s.
  const double want[] = {0, 30, 60, 30, -30, -60, -30, 0};
  for (int k = 0; k < 8; ++k) {
    EXPECT_EQ(scheduled_pan_deg(0.8 * k + 0.01), want[k]) << k;
    EXPECT_EQ(scheduled_pan_deg(0.8 * k + 0.79), want[k]) << k;
  }
  EXPECT_EQ(head_phase(0.0), 0);
  EXPECT_EQ(head_phase(1.6), 2);  // 1.6 / 0.8 is 2, not 1.999...
}

TEST(SimWalker, ANoiselessStepMovesThenTurns) {
  const GaitModel exact{1, 0, 0, 0, 0, 0, 0};
  Random rng{1};
  // Facing +y (theta 90): forward is +y, the right is +x.
  const FieldPose p = walk(FieldPose{100, 200, 90}, Command{10, 80, 30}, exact, Gait{1, 0}, &rng);
  EXPECT_NEAR(p.x_mm, 110, 1e-9);
  EXPECT_NEAR(p.y_mm, 280, 1e-9);
  EXPECT_NEAR(p.theta_deg, 120, 1e-9);
  // The stride scales the translation only; standing never moves.
  const FieldPose s = walk(FieldPose{0, 0, 0}, forward_step(0), exact, Gait{0.5, 0}, &rng);
  EXPECT_NEAR(s.x_mm, 40, 1e-9);
  const FieldPose still = walk(FieldPose{1, 2, 3}, kStand, GaitModel{}, Gait{0.9, 1}, &rng);
  EXPECT_EQ(still.x_mm, 1);
  EXPECT_EQ(still.theta_deg, 3);
  EXPECT_EQ(wrap_deg(190), -170);
  EXPECT_EQ(wrap_deg(-180), 180);
}

TEST(SimWalker, TheGaitNoiseHasTheFiltersSpread) {
  // 10 % of the step's length in dx and dy; 2 deg + 10 % of the turn.
  const GaitModel m;
  Random rng{7};
  const int n = 4000;
  double sx = 0, sxx = 0, sy = 0, syy = 0, st = 0, stt = 0;
  for (int k = 0; k < n; ++k) {
    const FieldPose p = walk(FieldPose{0, 0, 90}, Command{0, 80, 20}, m, Gait{1, 0}, &rng);
    sx += p.x_mm, sxx += p.x_mm * p.x_mm, sy += p.y_mm, syy += p.y_mm * p.y_mm;
    st += p.theta_deg - 110, stt += (p.theta_deg - 110) * (p.theta_deg - 110);
  }
  const auto sd = [n](double s, double ss) { return std::sqrt(ss / n - (s / n) * (s / n)); };
  EXPECT_NEAR(sx / n, 0, 0.5);
  EXPECT_NEAR(sy / n, 80, 0.5);
  EXPECT_NEAR(sd(sx, sxx), 8, 0.4);
  EXPECT_NEAR(sd(sy, syy), 8, 0.4);
  EXPECT_NEAR(st / n, 0, 0.15);
  EXPECT_NEAR(sd(st, stt), 4, 0.2);
}

TEST(SimWalker, CarryingAPointUndoesTheCommand) {
  // A point 500 mm ahead, after walking 80 mm forward and turning 90 deg left,
  // is 420 mm away on the right.
  double x = 0, y = 500;
  carry_point(Command{0, 80, 90}, &x, &y);
  EXPECT_NEAR(x, 420, 1e-9);
  EXPECT_NEAR(y, 0, 1e-9);
}

// ------------------------------------------------------------------ view

TEST(SimView, FeaturesAreTheirInFieldSegments) {
  const FloorSegment penalty2 = feature_segment(9);  // x = 950 (rho -950, kappa 90)
  EXPECT_NEAR(penalty2.x0, 950, 1e-6);
  EXPECT_NEAR(penalty2.x1, 950, 1e-6);
  EXPECT_NEAR(std::fabs(penalty2.y1 - penalty2.y0), 1800, 1e-3);
  const FloorSegment touch1 = feature_segment(0);  // y = 900, the corners cut at |x| = 1100
  EXPECT_NEAR(std::fabs(touch1.x1 - touch1.x0), 2200, 1e-3);
  const FloorSegment corner = feature_segment(4);
  EXPECT_NEAR(std::hypot(corner.x1 - corner.x0, corner.y1 - corner.y0), 300 * std::sqrt(2.0), 1e-3);
  EXPECT_NEAR(distance_to_feature_mm(9, 800, 0), 150, 1e-9);
  EXPECT_NEAR(distance_to_feature_mm(9, 950, 1000), 100, 1e-6);  // beyond its end
}

TEST(SimView, LambdaAndZetaFromThePose) {
  double lambda = 0, zeta = 0;
  line_from_pose(FieldPose{500, 0, 0}, 9, &lambda, &zeta);  // facing penalty line 2
  EXPECT_NEAR(lambda, 450, 1e-9);
  EXPECT_NEAR(zeta, 0, 1e-9);
  line_from_pose(FieldPose{500, 0, 90}, 9, &lambda, &zeta);  // the line on the right
  EXPECT_NEAR(zeta, -90, 1e-9);
  line_from_pose(FieldPose{500, 0, 180}, 9, &lambda, &zeta);  // behind
  EXPECT_NEAR(std::fabs(zeta), 180, 1e-9);
  // Eq. 4.3.12-4.3.13 at 400 mm.
  EXPECT_NEAR(sigma_lambda_mm(400), 16.935, 1e-9);
  EXPECT_NEAR(sigma_zeta_deg(400), 3.7913, 1e-9);
}

TEST(SimView, WhatTheCameraSees) {
  CameraState head;
  head.tilt_deg = -10;
  View view{};
  ASSERT_TRUE(make_view(head, CameraKind::pinhole, &view));
  EXPECT_TRUE(sees_point(view, 0, 500, 0));     // the floor ahead
  EXPECT_FALSE(sees_point(view, 0, 100, 0));    // below the image
  EXPECT_FALSE(sees_point(view, 0, -500, 0));   // behind
  EXPECT_FALSE(sees_point(view, 900, 500, 0));  // far to the right
  // From (500, 0) facing +x, penalty line 2 is in view over its middle part,
  // the halfway line (behind) not at all.
  const FieldPose p{500, 0, 0};
  EXPECT_GT(visible_length_mm(view, p, 9), 300);
  EXPECT_LT(visible_length_mm(view, p, 9), 1800);
  EXPECT_EQ(visible_length_mm(view, p, 10), 0);
  // Looking far up, nothing on the floor.
  head.tilt_deg = 40;
  ASSERT_TRUE(make_view(head, CameraKind::pinhole, &view));
  EXPECT_EQ(visible_length_mm(view, p, 9), 0);
}

TEST(SimView, Footprints) {
  EXPECT_TRUE(footprints_overlap(FieldPose{0, 0, 0}, FieldPose{0, 0, 0}));
  EXPECT_TRUE(footprints_overlap(FieldPose{0, 0, 0}, FieldPose{100, 50, 90}));  // its left legs over the head
  EXPECT_FALSE(footprints_overlap(FieldPose{0, 0, 0}, FieldPose{200, 50, 90}));
  EXPECT_FALSE(footprints_overlap(FieldPose{0, 0, 0}, FieldPose{500, 0, 0}));
  EXPECT_FALSE(footprints_overlap(FieldPose{0, 0, 90}, FieldPose{120, 0, 90}));  // side by side, 10 mm apart
  double x = 0, y = 0;
  nearest_footprint_point(FieldPose{0, 0, 90}, 0, 1000, &x, &y);  // the head's front edge
  EXPECT_NEAR(x, 0, 1e-9);
  EXPECT_NEAR(y, 90, 1e-9);
  for (int k = 0; k < kFootprintOutlinePoints; ++k) {
    footprint_outline_point(FieldPose{0, 0, 90}, k, &x, &y);
    const bool on_edge = std::fabs(std::fabs(x) - 55) < 1e-9 || std::fabs(y - 90) < 1e-9 || std::fabs(y + 160) < 1e-9;
    EXPECT_TRUE(on_edge) << k;
  }
}

TEST(SimObserve, ModelledReadingsCarryTheThesisNoise) {
  CameraState head;
  head.tilt_deg = -10;
  Looking looking;
  looking.lines = true;
  looking.walls = false;
  Random rng{3};
  double sum = 0, sum2 = 0;
  const int n = 400;
  for (int k = 0; k < n; ++k) {
    std::vector<SeenLine> seen;
    model_lines(FieldPose{500, 0, 0}, head, looking, &rng, &seen);
    ASSERT_EQ(seen.size(), 1u);
    EXPECT_EQ(seen[0].feature, 9);
    EXPECT_EQ(seen[0].reading.kind, LineKind::line);
    sum += seen[0].lambda_mm - 450, sum2 += (seen[0].lambda_mm - 450) * (seen[0].lambda_mm - 450);
  }
  EXPECT_NEAR(sum / n, 0, 3 * sigma_lambda_mm(450) / std::sqrt(n));
  EXPECT_NEAR(std::sqrt(sum2 / n), sigma_lambda_mm(450), 0.15 * sigma_lambda_mm(450));
  // Unknown kind, as the thesis's simulator; nothing when not looking.
  looking.kinds_known = false;
  std::vector<SeenLine> seen;
  model_lines(FieldPose{500, 0, 0}, head, looking, &rng, &seen);
  ASSERT_EQ(seen.size(), 1u);
  EXPECT_EQ(seen[0].reading.kind, LineKind::unknown);
  looking.lines = false;
  seen.clear();
  model_lines(FieldPose{500, 0, 0}, head, looking, &rng, &seen);
  EXPECT_TRUE(seen.empty());
  // A robot 600 mm ahead is seen at about 600 - 90 mm (its nearest point, the head).
  std::vector<SeenRobot> robots;
  model_robots(FieldPose{0, 0, 0}, head, {OtherRobot{FieldPose{600, 0, 90}, Team::red}}, &rng, &robots);
  ASSERT_EQ(robots.size(), 1u);
  EXPECT_NEAR(robots[0].y_mm, 545, 0.2 * 545);
}

// ------------------------------------------------------------------ the return task

ReturnOptions quick(ReturnCondition c) {
  ReturnOptions o;
  o.condition = c;
  o.trace = true;
  return o;
}

TEST(SimReturn, TheBehaviourRules) {
  // Facing +y at the start: turn right on the spot towards the goal.
  const Command first = return_behaviour(kReturnStart, false, 0);
  EXPECT_EQ(first.dy_mm, 0);
  EXPECT_EQ(first.dtheta_deg, -kMaxSpotTurnDeg);
  // Facing the goal: walk.
  EXPECT_EQ(return_behaviour(FieldPose{0, 0, 0}, false, 0).dy_mm, kStepLengthMm);
  // A robot on the right: step left; on the left: step right.
  EXPECT_LT(return_behaviour(FieldPose{0, 0, 0}, true, 100).dx_mm, 0);
  EXPECT_GT(return_behaviour(FieldPose{0, 0, 0}, true, -100).dx_mm, 0);
  // Near touch line 1 (mean y >= 700) heading along it: steer off (right).
  const Command off = return_behaviour(FieldPose{0, 720, 0}, false, 0);
  EXPECT_LT(off.dtheta_deg, 0);
  EXPECT_GT(return_behaviour(FieldPose{0, -720, 0}, false, 0).dtheta_deg, 0);
}

TEST(SimReturn, TheStopRuleAndWhenReadingsStart) {
  for (ReturnCondition c : {ReturnCondition::lines, ReturnCondition::both, ReturnCondition::dead_reckoning}) {
    for (int run = 0; run < 3; ++run) {
      ReturnRun r;
      std::string error;
      ASSERT_TRUE(run_return(quick(c), run, &r, &error)) << error;
      ASSERT_GE(r.trace.size(), 3u);
      EXPECT_TRUE(r.stopped);
      EXPECT_EQ(r.collisions, 0) << "the standing robot is avoided";
      EXPECT_NEAR(r.e_x_mm, r.final_x_mm - 950, 1e-9);
      bool started = false;
      for (const ReturnStep& s : r.trace) {
        // Readings only once the mean x was >= 0 before the step.
        const bool seen = !s.lines.empty() || s.landmarks > 0;
        EXPECT_TRUE(!seen || started) << condition_name(c) << " run " << run << " at " << s.t_s << " s";
        started = started || s.estimate.x_mm >= 0;
        if (c == ReturnCondition::dead_reckoning) {
          EXPECT_TRUE(s.lines.empty() && s.landmarks == 0);
        }
      }
      // A decision is taken on the estimate of the step before and walked
      // one step late. Without landmarks the run ends on the first stop: the
      // rule held before the last step only. With them the robot stands
      // kSettledSeconds (10 decisions) before the run ends.
      const std::size_t n = r.trace.size(), stops = c == ReturnCondition::both ? 10 : 1;
      const auto rule = [](const ReturnStep& s) { return s.estimate.x_mm + s.sd_x_mm > kStopX && s.sd_x_mm <= 300; };
      for (std::size_t k = n - 1 - stops; k + 1 < n; ++k) EXPECT_TRUE(rule(r.trace[k])) << k;
      if (stops == 1) {
        for (std::size_t k = 0; k + 2 < n; ++k) EXPECT_FALSE(rule(r.trace[k])) << k;
      }
      EXPECT_NEAR(r.t_g_s, r.trace[n - stops].t_s, 1e-9);
    }
  }
}

TEST(SimReturn, TheHeadTiltsUpForLandmarks) {
  ReturnRun r;
  std::string error;
  ASSERT_TRUE(run_return(quick(ReturnCondition::landmarks), 0, &r, &error)) << error;
  bool up = false;
  for (const ReturnStep& s : r.trace) {
    EXPECT_TRUE(s.head.tilt_deg == kLandmarkTiltDeg || s.head.tilt_deg == kLineTiltDeg);
    EXPECT_TRUE(s.lines.empty());
    up = up || s.head.tilt_deg == kLandmarkTiltDeg;
    if (s.landmarks > 0) {
      EXPECT_EQ(s.head.tilt_deg, kLandmarkTiltDeg);
    }
  }
  EXPECT_TRUE(up);
}

TEST(SimReturn, ASeededRunIsTheSameEveryTime) {
  for (ObserveMode mode : {ObserveMode::model, ObserveMode::frames}) {
    ReturnOptions o = quick(ReturnCondition::lines);
    o.observe = mode;
    o.max_seconds = mode == ObserveMode::frames ? 1.5 : 600;  // frames: 3 renders a run (slow under qemu)
    ReturnRun a, b, c;
    std::string error;
    ASSERT_TRUE(run_return(o, 4, &a, &error)) << error;
    ASSERT_TRUE(run_return(o, 4, &b, &error)) << error;
    ASSERT_TRUE(run_return(o, 5, &c, &error)) << error;
    EXPECT_EQ(a.final_x_mm, b.final_x_mm);
    EXPECT_EQ(a.final_y_mm, b.final_y_mm);
    EXPECT_EQ(a.steps, b.steps);
    EXPECT_EQ(a.resets, b.resets);
    ASSERT_EQ(a.trace.size(), b.trace.size());
    for (std::size_t k = 0; k < a.trace.size(); ++k) {
      EXPECT_EQ(a.trace[k].estimate.x_mm, b.trace[k].estimate.x_mm);
      EXPECT_EQ(a.trace[k].lines.size(), b.trace[k].lines.size());
    }
    EXPECT_NE(a.final_x_mm, c.final_x_mm) << "another run, another walk";
  }
}

TEST(SimReturn, LinesBringTheRobotToTheLine) {
  // 20 model runs: walls/lines stop far nearer the line than odometry alone.
  double lines = 0, odometry = 0;
  for (int run = 0; run < 20; ++run) {
    ReturnRun r;
    std::string error;
    ReturnOptions o;
    ASSERT_TRUE(run_return(o, run, &r, &error)) << error;
    lines += std::fabs(r.e_x_mm) / 20;
    o.condition = ReturnCondition::dead_reckoning;
    ASSERT_TRUE(run_return(o, run, &r, &error)) << error;
    odometry += std::fabs(r.e_x_mm) / 20;
  }
  EXPECT_LT(lines, 100);
  EXPECT_GT(odometry, 2 * lines);
}

// ------------------------------------------------------------------ avoidance

TEST(SimAvoidance, LinesAreAvoidedAndRunsRepeat) {
  AvoidOptions o;
  o.minutes = 3;
  LineAvoidance a, b;
  std::string error;
  ASSERT_TRUE(run_avoid_lines(o, &a, &error)) << error;
  ASSERT_TRUE(run_avoid_lines(o, &b, &error)) << error;
  EXPECT_EQ(a.steps, 360);
  EXPECT_GT(a.line_encounters + a.wall_encounters, 5);
  EXPECT_EQ(a.line_avoided + a.feet_out, a.line_encounters);
  EXPECT_EQ(a.wall_avoided + a.wall_hits, a.wall_encounters);
  EXPECT_GE(a.line_avoided + a.wall_avoided, 0.8 * (a.line_encounters + a.wall_encounters));
  EXPECT_EQ(a.stops, b.stops);
  EXPECT_EQ(a.line_encounters, b.line_encounters);
  o.seed = 2;  // another start and walk
  ASSERT_TRUE(run_avoid_lines(o, &b, &error)) << error;
  EXPECT_FALSE(a.stops == b.stops && a.line_encounters == b.line_encounters &&
               a.wall_encounters == b.wall_encounters && a.early_stops == b.early_stops);
}

TEST(SimAvoidance, RobotEncountersAreCountedOnce) {
  AvoidOptions o;
  o.minutes = 4;
  RobotAvoidance a, b;
  std::string error;
  ASSERT_TRUE(run_avoid_robots(o, &a, &error)) << error;
  ASSERT_TRUE(run_avoid_robots(o, &b, &error)) << error;
  EXPECT_EQ(a.steps, 480);
  EXPECT_EQ(a.avoided + a.collisions, a.encounters);
  EXPECT_LE(a.touch_turning, a.collisions);
  EXPECT_GT(a.stops + a.side_steps, 0);
  EXPECT_EQ(a.encounters, b.encounters);
  EXPECT_EQ(a.stops, b.stops);
}

}  // namespace
}  // namespace sim
}  // namespace turf
