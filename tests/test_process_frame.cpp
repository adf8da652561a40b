// One call a frame (process_frame.hpp): the same results as the stages
// called alone, every refusal changes nothing, a failed camera still walks.
#include <gtest/gtest.h>

#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "corpus_files.hpp"
#include "turf/process_frame.hpp"

namespace turf {
namespace {

struct Fixture {
  FrameSettings settings{};
  ParticleFilter filter{};
  FrameWorkspace workspace{};
  FrameResult result{};
  Frame frame{};
};

std::unique_ptr<Fixture> make_fixture() {
  auto f = std::make_unique<Fixture>();
  EXPECT_EQ(make_frame_settings(CameraKind::pinhole, &f->settings), Status::ok);
  EXPECT_EQ(init_uniform(7, kDefaultFilterParams, &f->filter), Status::ok);
  return f;
}

FrameInput input_for(const testing::CorpusFile& file, std::int32_t step) {
  FrameInput in{};
  in.head = host::head_angles(file.reading);
  in.legs = host::leg_heights(file.reading);
  in.odometry = Odometry{3 * kMmOne, 50 * kMmOne, angle_from_deg(step % 2 == 0 ? 4 : -4)};
  if (step % 3 == 0) in.landmarks[in.landmark_count++] = LandmarkReading{step % kLandmarkCount, 900 * kMmOne, angle_from_deg(10)};
  return in;
}

bool same_particles(const ParticleFilter& a, const ParticleFilter& b) {
  for (int i = 0; i < kParticleCount; ++i) {
    const Particle& p = a.particles[i];
    const Particle& q = b.particles[i];
    if (p.pose.x != q.pose.x || p.pose.y != q.pose.y || p.pose.theta.bam != q.pose.theta.bam || p.weight != q.weight) {
      return false;
    }
  }
  return a.rng.s[0] == b.rng.s[0] && a.rng.s[3] == b.rng.s[3] && a.resets == b.resets;
}

// The frame's usable landmarks after the caller's, while there is room; how many found none.
int add_usable_landmarks(const LandmarkResult& landmarks, StepReadings* r) {
  int unread = 0;
  for (int k = 0; k < landmarks.sightings.count; ++k) {
    const LandmarkSighting& sighting = landmarks.sightings.sightings[k];
    if (sighting.status != Status::ok) continue;
    if (r->landmark_count == kMaxReadings) {
      ++unread;
    } else {
      r->landmarks[r->landmark_count++] = sighting.reading;
    }
  }
  return unread;
}

TEST(ProcessFrame, GivesWhatTheStagesCalledAloneGive) {
  std::vector<std::string> names;
  std::string error;
  ASSERT_TRUE(testing::corpus_names(testing::kCorpusDir, &names, &error)) << error;
  auto one = make_fixture();
  auto alone = make_fixture();  // the same filter, stepped by the stages one by one
  auto lines = std::make_unique<LineWorkspace>();
  auto robots = std::make_unique<RobotWorkspace>();
  auto filter_ws = std::make_unique<FilterWorkspace>();
  auto robot_result = std::make_unique<RobotResult>();
  auto colours = std::make_unique<ColourWorkspace>();
  auto landmark_result = std::make_unique<LandmarkResult>();
  auto file = std::make_unique<testing::CorpusFile>();
  int frames = 0, with_lines = 0, with_robots = 0, with_landmarks = 0;
  // Every 40th frame (every 400th under qemu), and one with a pillar in full view.
  std::vector<std::string> chosen{"random_0021"};
  for (std::size_t i = 0; i < names.size(); i += static_cast<std::size_t>(40 * testing::corpus_stride())) {
    chosen.push_back(names[i]);
  }
  for (const std::string& name : chosen) {
    ASSERT_TRUE(testing::load_corpus_file(testing::kCorpusDir, name, file.get(), &error)) << error;
    const FrameInput in = input_for(*file, frames);
    FrameSettings settings{};
    ASSERT_EQ(make_frame_settings(file->kind, &settings), Status::ok);
    const Status s = process_frame(file->frame, in, settings, &one->filter, &one->workspace, &one->result);
    ASSERT_EQ(s, Status::ok) << name;

    CameraTransform t{};
    ASSERT_EQ(camera_transform(kErs1100, in.head, in.legs, &t), one->result.camera);
    LineResult l{};
    ASSERT_EQ(extract_lines(file->frame, t, settings.camera, kDefaultLineParams, lines.get(), &l), Status::ok);
    ASSERT_EQ(extract_robots(file->frame, t, settings.camera, kDefaultFootRule, robots.get(), robot_result.get()),
              Status::ok);
    StepReadings r{};
    ASSERT_EQ(line_readings(l, LineChoice::nearest, &r), Status::ok);
    r.landmark_count = in.landmark_count;
    for (int k = 0; k < in.landmark_count; ++k) r.landmarks[k] = in.landmarks[k];
    ASSERT_EQ(extract_landmarks(file->frame, t, settings.camera, colours.get(), landmark_result.get()), Status::ok);
    const int unread = add_usable_landmarks(*landmark_result, &r);
    StepResult step{};
    ASSERT_EQ(srl_step(in.odometry, r, &alone->filter, filter_ws.get(), &step), Status::ok);

    const FrameResult& got = one->result;
    ASSERT_EQ(got.lines.count, l.count) << name;
    for (int k = 0; k < l.count; ++k) {
      EXPECT_EQ(got.lines.observations[k].status, l.observations[k].status);
      EXPECT_EQ(got.lines.observations[k].lambda, l.observations[k].lambda);
      EXPECT_EQ(got.lines.observations[k].zeta.bam, l.observations[k].zeta.bam);
      EXPECT_EQ(got.lines.segments[k].kind, l.segments[k].kind);
    }
    ASSERT_EQ(got.robots.count, robot_result->count) << name;
    for (int k = 0; k < got.robots.count; ++k) {
      EXPECT_EQ(got.robots.observations[k].position.x, robot_result->observations[k].position.x);
      EXPECT_EQ(got.robots.observations[k].position.y, robot_result->observations[k].position.y);
    }
    ASSERT_EQ(got.readings.line_count, r.line_count);
    ASSERT_EQ(got.readings.landmark_count, r.landmark_count);
    for (int k = 0; k < r.landmark_count; ++k) {
      EXPECT_EQ(got.readings.landmarks[k].landmark, r.landmarks[k].landmark);
      EXPECT_EQ(got.readings.landmarks[k].distance, r.landmarks[k].distance);
      EXPECT_EQ(got.readings.landmarks[k].bearing.bam, r.landmarks[k].bearing.bam);
    }
    EXPECT_EQ(got.landmarks.sightings.count, landmark_result->sightings.count);
    EXPECT_EQ(got.landmarks_unread, unread);
    if (r.line_count == 1) {
      EXPECT_EQ(got.readings.lines[0].lambda, r.lines[0].lambda);
    }
    EXPECT_EQ(got.step.estimate.mean.x, step.estimate.mean.x);
    EXPECT_EQ(got.step.replaced, step.replaced);
    ASSERT_TRUE(same_particles(one->filter, alone->filter)) << name;
    ++frames;
    with_lines += got.readings.line_count > 0;
    with_robots += got.robots.count > 0;
    with_landmarks += got.readings.landmark_count > in.landmark_count;
  }
  EXPECT_GE(frames, 6);
  EXPECT_GT(with_lines, 0);   // the comparison covered frames with readings
  EXPECT_GT(with_robots, 0);  // and with robots
  EXPECT_GT(with_landmarks, 0);  // and with landmarks from the frame
}

TEST(ProcessFrame, RefusesBadArgumentsAndChangesNothing) {
  auto f = make_fixture();
  FrameInput good{};
  good.head = head_angles_from_deg_q16(-15 * kQ16One, 0, 0);
  ASSERT_EQ(find_posture(kThesisPostures, kThesisPostureCount, "forward2", &good.legs), Status::ok);
  ASSERT_EQ(process_frame(f->frame, good, f->settings, &f->filter, &f->workspace, &f->result), Status::ok);

  std::vector<FrameInput> inputs(5, good);
  inputs[0].odometry.dy = 1001 * kMmOne;
  inputs[1].odometry.dx = -1001 * kMmOne;
  inputs[2].landmark_count = kMaxReadings + 1;
  inputs[3].landmark_count = -1;
  inputs[4].landmark_count = 1;
  inputs[4].landmarks[0] = LandmarkReading{0, 0, angle_from_deg(0)};  // distance 0: refused by srl_step
  std::vector<FrameSettings> settings(4, f->settings);
  settings[0].lines.edge_contrast = 0;
  settings[1].foot = static_cast<FootRule>(9);
  settings[2].line_choice = static_cast<LineChoice>(9);
  settings[3].lines.near_distance_q4 = 0;

  auto before = std::make_unique<Fixture>(*f);
  std::memset(&f->result, 0x5A, sizeof f->result);
  std::memset(&before->result, 0x5A, sizeof before->result);
  auto expect_refused = [&](const FrameInput& in, const FrameSettings& s, ParticleFilter* filter, const char* what) {
    EXPECT_EQ(process_frame(f->frame, in, s, filter, &f->workspace, &f->result), Status::invalid_argument) << what;
    EXPECT_EQ(std::memcmp(&f->result, &before->result, sizeof f->result), 0) << what << ": the result was written";
    EXPECT_TRUE(same_particles(f->filter, before->filter)) << what << ": the filter changed";
  };
  for (const FrameInput& in : inputs) expect_refused(in, f->settings, &f->filter, "input");
  for (const FrameSettings& s : settings) expect_refused(good, s, &f->filter, "settings");
  f->filter.params.draw_attempts = 0;
  before->filter.params.draw_attempts = 0;
  expect_refused(good, f->settings, &f->filter, "filter parameters");
  EXPECT_EQ(process_frame(f->frame, good, f->settings, nullptr, &f->workspace, &f->result), Status::invalid_argument);
  EXPECT_EQ(process_frame(f->frame, good, f->settings, &f->filter, nullptr, &f->result), Status::invalid_argument);
  EXPECT_EQ(process_frame(f->frame, good, f->settings, &f->filter, &f->workspace, nullptr), Status::invalid_argument);
}

TEST(ProcessFrame, ACameraOutOfRangeStillWalksTheStep) {
  auto f = make_fixture();
  auto twin = make_fixture();
  FrameInput in{};
  in.head = head_angles_from_deg_q16(80 * kQ16One, 0, 0);  // beyond the tilt joint's range
  ASSERT_EQ(find_posture(kThesisPostures, kThesisPostureCount, "turn1", &in.legs), Status::ok);
  in.odometry = Odometry{0, 80 * kMmOne, angle_from_deg(10)};
  ASSERT_EQ(process_frame(f->frame, in, f->settings, &f->filter, &f->workspace, &f->result), Status::ok);
  EXPECT_EQ(f->result.camera, Status::joint_out_of_range);
  EXPECT_EQ(f->result.lines.count, 0);
  EXPECT_EQ(f->result.robots.count, 0);
  EXPECT_EQ(f->result.robots.tilt, Status::joint_out_of_range);
  EXPECT_EQ(f->result.readings.line_count, 0);
  StepReadings none{};
  StepResult step{};
  ASSERT_EQ(srl_step(in.odometry, none, &twin->filter, &twin->workspace.filter, &step), Status::ok);
  EXPECT_TRUE(same_particles(f->filter, twin->filter));  // the odometry was applied all the same
  EXPECT_EQ(f->result.step.estimate.mean.x, step.estimate.mean.x);
}

LineResult two_observations(mm_q4 first, mm_q4 second, Status second_status) {
  LineResult r{};
  r.count = 2;
  r.segments[0].kind = LineKind::wall;
  r.segments[1].kind = LineKind::line;
  r.observations[0] = LineObservation{Status::ok, {false, false}, {0, 0, 0, 0}, {}, first, angle_from_deg(20), true};
  r.observations[1] = LineObservation{second_status, {false, false}, {0, 0, 0, 0}, {}, second, angle_from_deg(-30), true};
  return r;
}

TEST(ProcessFrame, APaintedLineIsReadAtItsCentre) {
  LineResult r = two_observations(700 * kMmOne, 400 * kMmOne, Status::ok);
  LineReading reading{};
  ASSERT_EQ(segment_reading(r, 0, &reading), Status::ok);  // a wall: as observed
  EXPECT_EQ(reading.lambda, 700 * kMmOne);
  r.observations[1].field_toward_robot = false;  // a far edge: the centre is nearer
  ASSERT_EQ(segment_reading(r, 1, &reading), Status::ok);
  EXPECT_EQ(reading.lambda, 400 * kMmOne - kMmOne * 25 / 2);
  EXPECT_EQ(reading.zeta.bam, angle_from_deg(-30).bam);
  r.observations[1].lambda = 5 * kMmOne;  // the robot stands on the band: the centre is behind the foot
  ASSERT_EQ(segment_reading(r, 1, &reading), Status::ok);
  EXPECT_EQ(reading.lambda, kMmOne * 15 / 2);
  EXPECT_EQ(reading.zeta.bam, (angle_from_deg(-30) + Angle{1u << 31}).bam);

  // Both edges of one painted line: one reading, at the mean.
  r.segments[0].kind = LineKind::line;
  r.observations[0] = LineObservation{Status::ok, {false, false}, {0, 0, 0, 0}, {}, 400 * kMmOne, angle_from_deg(-31),
                                      true};
  r.observations[1].lambda = 426 * kMmOne;
  ASSERT_EQ(pair_edges(r, &r.painted), Status::ok);
  ASSERT_TRUE(r.painted.paired);
  EXPECT_EQ(r.painted.lambda, 413 * kMmOne);
  EXPECT_NEAR(angle_to_deg_q16(r.painted.zeta) / 65536.0, -30.5, 1e-6);
  ASSERT_EQ(segment_reading(r, 0, &reading), Status::ok);
  EXPECT_EQ(reading.lambda, 413 * kMmOne);
  EXPECT_EQ(segment_reading(r, 1, &reading), Status::no_segment);  // the pair speaks once
  StepReadings all{};
  ASSERT_EQ(line_readings(r, LineChoice::all, &all), Status::ok);
  EXPECT_EQ(all.line_count, 1);

  // Not a pair: the far edge nearer than the near one, too far apart, not parallel, or a wall.
  const auto paired = [&](mm_q4 far_lambda, int far_zeta_deg, LineKind kind) {
    LineResult q = r;
    q.observations[1].lambda = far_lambda;
    q.observations[1].zeta = angle_from_deg(far_zeta_deg);
    q.segments[1].kind = kind;
    PaintedLine p{};
    return pair_edges(q, &p) == Status::ok && p.paired;
  };
  EXPECT_TRUE(paired(500 * kMmOne, -40, LineKind::line));  // 100 mm and 9 deg: still one line
  EXPECT_FALSE(paired(399 * kMmOne, -30, LineKind::line));
  EXPECT_FALSE(paired(501 * kMmOne, -30, LineKind::line));
  EXPECT_FALSE(paired(426 * kMmOne, -42, LineKind::line));
  EXPECT_FALSE(paired(426 * kMmOne, -30, LineKind::unknown));
  EXPECT_EQ(segment_reading(r, 2, &reading), Status::invalid_argument);
  EXPECT_EQ(segment_reading(r, 0, nullptr), Status::invalid_argument);
  EXPECT_EQ(pair_edges(r, nullptr), Status::invalid_argument);
  LineResult bad = r;
  bad.count = kMaxLineSegments + 1;
  PaintedLine untouched{true, 5, Angle{7}};
  EXPECT_EQ(pair_edges(bad, &untouched), Status::invalid_argument);
  EXPECT_TRUE(untouched.paired && untouched.lambda == 5 && untouched.zeta.bam == 7);
  EXPECT_EQ(segment_reading(bad, 0, &reading), Status::invalid_argument);
}

TEST(ProcessFrame, LineReadingsTakeTheNearestOrAllUsableOnes) {
  StepReadings r{};
  r.landmark_count = 2;
  ASSERT_EQ(line_readings(two_observations(700 * kMmOne, 400 * kMmOne, Status::ok), LineChoice::nearest, &r), Status::ok);
  ASSERT_EQ(r.line_count, 1);
  EXPECT_EQ(r.lines[0].lambda, 400 * kMmOne + kMmOne * 25 / 2);  // a painted line's near edge: its centre
  EXPECT_EQ(r.lines[0].kind, LineKind::line);
  EXPECT_EQ(r.landmark_count, 2);  // left alone
  ASSERT_EQ(line_readings(two_observations(700 * kMmOne, 700 * kMmOne, Status::ok), LineChoice::nearest, &r), Status::ok);
  EXPECT_EQ(r.lines[0].kind, LineKind::wall);  // a tie: the first
  ASSERT_EQ(line_readings(two_observations(700 * kMmOne, 400 * kMmOne, Status::ok), LineChoice::all, &r), Status::ok);
  ASSERT_EQ(r.line_count, 2);
  EXPECT_EQ(r.lines[1].zeta.bam, angle_from_deg(-30).bam);
  ASSERT_EQ(line_readings(two_observations(700 * kMmOne, 400 * kMmOne, Status::out_of_range), LineChoice::all, &r),
            Status::ok);
  ASSERT_EQ(r.line_count, 1);  // an unusable observation is no reading
  EXPECT_EQ(r.lines[0].lambda, 700 * kMmOne);
  LineResult empty{};
  ASSERT_EQ(line_readings(empty, LineChoice::nearest, &r), Status::ok);
  EXPECT_EQ(r.line_count, 0);

  r.line_count = 3;
  LineResult bad = two_observations(1, 2, Status::ok);
  bad.count = kMaxLineSegments + 1;
  EXPECT_EQ(line_readings(bad, LineChoice::all, &r), Status::invalid_argument);
  EXPECT_EQ(line_readings(empty, static_cast<LineChoice>(7), &r), Status::invalid_argument);
  EXPECT_EQ(line_readings(empty, LineChoice::all, nullptr), Status::invalid_argument);
  EXPECT_EQ(r.line_count, 3);  // untouched by the refusals
}

TEST(ProcessFrame, TheChecksItSharesWithSrlStep) {
  StepReadings r{};
  r.line_count = 1;
  r.lines[0] = LineReading{LineKind::unknown, 0, angle_from_deg(0)};
  r.landmark_count = 1;
  r.landmarks[0] = LandmarkReading{kLandmarkCount - 1, 1, angle_from_deg(0)};
  EXPECT_EQ(check_step_readings(r, kDefaultFilterParams), Status::ok);
  std::vector<StepReadings> bad(6, r);
  bad[0].line_count = kMaxReadings + 1;
  bad[1].landmark_count = -1;
  bad[2].lines[0].lambda = -1;
  bad[3].lines[0].kind = static_cast<LineKind>(3);
  bad[4].landmarks[0].landmark = kLandmarkCount;
  bad[5].landmarks[0].distance = 0;
  for (const StepReadings& b : bad) EXPECT_EQ(check_step_readings(b, kDefaultFilterParams), Status::invalid_argument);
  EXPECT_TRUE(odometry_in_range(Odometry{1000 * kMmOne, -1000 * kMmOne, angle_from_deg(180)}));
  EXPECT_FALSE(odometry_in_range(Odometry{1000 * kMmOne + 1, 0, angle_from_deg(0)}));
  EXPECT_FALSE(odometry_in_range(Odometry{0, -1000 * kMmOne - 1, angle_from_deg(0)}));
}

TEST(ProcessFrame, DefaultSettingsAreTheLibrarysDefaults) {
  FrameSettings s{};
  ASSERT_EQ(make_frame_settings(CameraKind::thesis, &s), Status::ok);
  CameraModel thesis{};
  ASSERT_EQ(make_camera_model(kErs1100Camera, CameraKind::thesis, &thesis), Status::ok);
  EXPECT_EQ(s.camera.kind, CameraKind::thesis);
  EXPECT_EQ(s.camera.ku_q36, thesis.ku_q36);
  EXPECT_EQ(s.robot.w1, kErs1100.w1);
  EXPECT_EQ(s.lines.edge_contrast, kDefaultLineParams.edge_contrast);
  EXPECT_EQ(s.foot, kDefaultFootRule);
  EXPECT_EQ(s.line_choice, LineChoice::nearest);
  FrameSettings untouched{};
  untouched.foot = FootRule::pixel;
  EXPECT_EQ(make_frame_settings(static_cast<CameraKind>(5), &untouched), Status::invalid_argument);
  EXPECT_EQ(untouched.foot, FootRule::pixel);
  EXPECT_EQ(make_frame_settings(CameraKind::pinhole, nullptr), Status::invalid_argument);
  EXPECT_EQ(sizeof(FrameWorkspace), kFrameWorkspaceBytes);
}

}  // namespace
}  // namespace turf
