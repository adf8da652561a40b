// The landmark accuracy experiment's truth, matching rule and statistics
// (src/eval, docs/accuracy.md "Landmarks"), on hand-made truths and
// sightings: which pillar is in view, which reading is matched to it, what
// the bands, the readings and the goals count.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "eval/landmarks_experiment.hpp"

namespace turf {
namespace eval {
namespace {

// A side file: the robot at the field's centre facing +y (theta 90), its
// head up 20 deg, the bands of pink/green (kLandmarks[1], 1100 mm ahead) in the
// image; truth.landmarks lists `listed`.
host::Json side_file(const host::Json& listed) {
  return {{"truth",
           {{"pose", {{"x_mm", 0}, {"y_mm", 0}, {"theta_deg", 90}}},
            {"camera", {{"tilt_deg", 20}, {"pan_deg", 0}, {"roll_deg", 0}, {"legs_mm", {80, 75, 125}}}},
            {"landmarks", listed}}}};
}

PillarTruth pillar(double bearing_deg, double distance_mm, bool in_image, bool in_view) {
  PillarTruth p;
  p.distance_mm = distance_mm;
  p.bearing_deg = bearing_deg;
  p.in_image = in_image;
  p.in_view = in_view;
  return p;
}

LandmarkSeen reading(int landmark, double bearing_deg, double distance_mm, Status status = Status::ok) {
  LandmarkSeen s;
  s.landmark = landmark;
  s.status = status;
  s.bearing_deg = bearing_deg;
  s.distance_mm = distance_mm;
  return s;
}

TEST(EvalLandmarks, BearingsWrapAndDistancesFallInBands) {
  EXPECT_DOUBLE_EQ(bearing_difference_deg(179, -179), -2);
  EXPECT_DOUBLE_EQ(bearing_difference_deg(-179, 179), 2);
  EXPECT_DOUBLE_EQ(bearing_difference_deg(370, 10), 0);
  EXPECT_DOUBLE_EQ(bearing_difference_deg(90, -90), 180);  // (-180, 180]
  EXPECT_EQ(landmark_band(399.9), 0);
  EXPECT_EQ(landmark_band(400), 1);
  EXPECT_EQ(landmark_band(1799), 3);
  EXPECT_EQ(landmark_band(1800), 4);
  EXPECT_EQ(landmark_band(2500), 5);
  EXPECT_EQ(landmark_band(1e6), 5);
  Stat s;
  EXPECT_TRUE(std::isnan(s.quantile(0.5)));
  for (double x : {4.0, 1.0, 3.0, 2.0}) s.add(x);
  EXPECT_DOUBLE_EQ(s.quantile(0.5), 2.5);
  EXPECT_DOUBLE_EQ(s.quantile(0.9), 3.7);
  EXPECT_DOUBLE_EQ(s.quantile(1), 4);
}

TEST(EvalLandmarks, TheTruthFromThePoseAndTheCamera) {
  LandmarkFrame frame;
  Failure f;
  ASSERT_TRUE(read_landmark_truth(side_file({{{"name", "pink/green"}, {"px", {43, 20}}}}), CameraKind::pinhole, "f",
                                  &frame, &f))
      << f.error;
  const PillarTruth& ahead = frame.pillars[1];  // (0, 1100): straight ahead
  EXPECT_NEAR(ahead.x_mm, 0, 1e-9);
  EXPECT_NEAR(ahead.y_mm, 1100, 1e-9);
  EXPECT_NEAR(ahead.distance_mm, 1100, 1e-9);
  EXPECT_NEAR(ahead.bearing_deg, 0, 1e-9);
  EXPECT_TRUE(ahead.in_image);
  EXPECT_TRUE(ahead.in_view);
  const PillarTruth& left = frame.pillars[0];  // (-1350, 1100): to the left, counter-clockwise
  EXPECT_NEAR(left.x_mm, -1350, 1e-9);
  EXPECT_NEAR(left.bearing_deg, std::atan2(1350, 1100) * 180 / 3.141592653589793, 1e-9);
  EXPECT_FALSE(left.in_image);
  EXPECT_FALSE(left.in_view);  // 51 deg off the axis, beyond the 26.5 deg half-width
  EXPECT_FALSE(frame.pillars[4].in_view);  // behind
  EXPECT_TRUE(frame.any_in_image());
  LandmarkFrame none;
  ASSERT_TRUE(read_landmark_truth(side_file(host::Json::array()), CameraKind::pinhole, "f", &none, &f));
  EXPECT_FALSE(none.any_in_image());
}

TEST(EvalLandmarks, ATruthWithoutWhatTheRulesNeedIsRefused) {
  LandmarkFrame frame;
  Failure f;
  EXPECT_FALSE(read_landmark_truth(host::Json::object(), CameraKind::pinhole, "f.pam", &frame, &f));
  EXPECT_EQ(f.status, "bad_side_file");
  EXPECT_EQ(f.error, "f.pam: side file without truth.pose or truth.landmarks");
  EXPECT_FALSE(read_landmark_truth(side_file({{{"name", "pink/purple"}}}), CameraKind::pinhole, "f.pam", &frame, &f));
  EXPECT_NE(f.error.find("names no pillar"), std::string::npos);
  host::Json no_camera = side_file(host::Json::array());
  no_camera["truth"].erase("camera");
  EXPECT_FALSE(read_landmark_truth(no_camera, CameraKind::pinhole, "f.pam", &frame, &f));
  EXPECT_NE(f.error.find("truth.camera"), std::string::npos);
}

// Pillar 1 in view ahead, 0 in the image (partly), 2 in view at -20 deg.
LandmarkFrame three_pillars() {
  LandmarkFrame frame;
  frame.pillars[1] = pillar(0, 1100, true, true);
  frame.pillars[0] = pillar(50, 1700, true, false);
  frame.pillars[2] = pillar(-20, 1500, true, true);
  return frame;
}

TEST(EvalLandmarks, ReadingsMatchThePillarTheyNameFirstThenTheNearest) {
  LandmarkFrame frame = three_pillars();
  frame.seen = {reading(2, 1.5, 1300),                             // pillar 1's place, pillar 2's name
                reading(1, 3, 1150),                               // names pillar 1, at its place
                reading(0, 50.5, 1800),                            // pillar 0: in the image, not in view
                reading(4, -60, 900),                              // names a pillar not in the image
                reading(2, -20, 0, Status::clipped_by_border)};  // not usable
  match_landmarks(&frame);
  EXPECT_EQ(frame.seen[0].pillar, -1);  // pillar 1 went to the reading naming it, though farther in bearing
  EXPECT_EQ(frame.seen[1].pillar, 1);
  EXPECT_EQ(frame.seen[2].pillar, -1);
  EXPECT_EQ(frame.seen[3].pillar, -1);
  EXPECT_EQ(frame.seen[4].pillar, -1);
  EXPECT_FALSE(frame.seen[0].named_right);  // pillar 2 is at -20 deg, 21.5 deg off
  EXPECT_TRUE(frame.seen[1].named_right);
  EXPECT_TRUE(frame.seen[2].named_right);  // right, though not in view
  EXPECT_FALSE(frame.seen[3].named_right);
  EXPECT_EQ(frame.matched(1), &frame.seen[1]);
  EXPECT_EQ(frame.matched(2), nullptr);
  // Without the reading that names it, pillar 1 takes the misnamed one at its place.
  LandmarkFrame misnamed = three_pillars();
  misnamed.seen = {reading(2, 1.5, 1300), reading(1, 12, 1100)};  // 12 deg: beyond the place
  match_landmarks(&misnamed);
  EXPECT_EQ(misnamed.seen[0].pillar, 1);
  EXPECT_EQ(misnamed.seen[1].pillar, -1);
}

TEST(EvalLandmarks, TheBandsTheReadingsAndTheGoals) {
  LandmarksExperiment e;
  LandmarkFrame a = three_pillars();
  a.seen = {reading(1, 0.5, 1150), reading(0, 50.5, 1800), reading(2, -20, 0, Status::bands_disagree)};
  a.seen[0].rule_mm[0] = 1150, a.seen[0].rule_mm[1] = 1320, a.seen[0].rule_mm[2] = 1045, a.seen[0].rule_mm[3] = 1067;
  LandmarkFrame b = three_pillars();
  b.seen = {reading(2, 0.1, 1400)};  // pillar 1's place, the wrong name, 27 % off
  LandmarkFrame empty;
  for (LandmarkFrame* frame : {&a, &b, &empty}) {
    match_landmarks(frame);
    e.frames.push_back(*frame);
  }
  summarize(&e);
  const LandmarksSummary& near = e.bands[landmark_band(1100)];  // 800-1200: pillar 1, twice
  EXPECT_EQ(near.in_view, 2);
  EXPECT_EQ(near.found, 2);
  EXPECT_EQ(near.right, 1);
  EXPECT_EQ(near.within, 1);  // 1150 of 1100: 4.5 %
  EXPECT_DOUBLE_EQ(near.bearing_abs_deg.quantile(0.5), 0.3);
  EXPECT_EQ(near.rules_compared, 1);
  EXPECT_NEAR(near.rule_abs[1].quantile(0.5), 0.2, 1e-12);  // the boundary rule: 1320 of 1100
  EXPECT_NEAR(near.rule_error[3].mean(), -0.03, 1e-12);  // the centres rule: 1067 of 1100, signed
  const LandmarksSummary& far = e.bands[landmark_band(1500)];  // pillar 2, twice, never found
  EXPECT_EQ(far.in_view, 2);
  EXPECT_EQ(far.found, 0);
  EXPECT_EQ(far.missed.at("bands_disagree"), 1);
  EXPECT_EQ(far.missed.at("not_seen"), 1);
  EXPECT_EQ(e.goal_range.in_view, 4);
  const LandmarkReadings& r = e.readings;
  EXPECT_EQ(r.frames, 3);
  EXPECT_EQ(r.sightings, 4);
  EXPECT_EQ(r.usable, 3);
  EXPECT_EQ(r.at_pillar_in_view, 2);
  EXPECT_EQ(r.not_in_view, 1);
  EXPECT_EQ(r.false_readings, 1);
  EXPECT_EQ(r.unusable.at("bands_disagree"), 1);
  EXPECT_EQ(r.frames_without_pillars, 1);
  EXPECT_EQ(r.frames_without_pillars_reporting, 0);
  int met = 0;
  for (const LandmarkGoal& g : e.goals()) met += g.met ? 1 : 0;
  EXPECT_EQ(met, 3);  // the bearing's two and the empty frame; not identity, within 10 %, not in view
  const Json j = summary_json(e.goal_range);
  EXPECT_EQ(j["pillars_in_view"], 4);
  EXPECT_EQ(j["right_identity_share"], 0.5);
  EXPECT_EQ(readings_json(r)["not_in_view_share"], 0.3333);
}

}  // namespace
}  // namespace eval
}  // namespace turf
