// Fuzz target: one call a frame (process_frame.hpp) on an arbitrary frame,
// camera state, odometry, landmark readings, settings and filter.
// Properties: bad settings, parameters, odometry or landmark readings give
// invalid_argument and leave the filter and the result untouched; otherwise
// ok or domain_error, the camera's status from camera_transform's set (not ok:
// nothing looked at), every reading one of the frame's usable observations
// (one with LineChoice::nearest, the nearest), and the filter exactly where
// the stages called alone (camera_transform, extract_lines, extract_robots,
// line_readings, srl_step) leave a copy of it.
#include <cstdint>
#include <cstring>

#include "fuzz_input.hpp"
#include "turf/process_frame.hpp"

namespace {
using namespace turf;
Frame g_frame;
FrameSettings g_settings;
ParticleFilter g_filter, g_before, g_alone;
FrameWorkspace g_workspace;
FrameResult g_result, g_sentinel;
LineWorkspace g_lines;
RobotWorkspace g_robots;
FilterWorkspace g_filter_ws;
LineResult g_line_result;
RobotResult g_robot_result;
ColourWorkspace g_colours;
LandmarkResult g_landmark_result;

// The stages alone, on a copy of the filter as it was: the same bits as
// process_frame (s its status, r its result).
void check_stages_alone(const FrameInput& input, const StepReadings& landmarks_only, Status s, const FrameResult& r) {
  g_alone = g_before;
  CameraTransform t{};
  StepReadings readings = landmarks_only;
  readings.line_count = 0;
  if (camera_transform(g_settings.robot, input.head, input.legs, &t) == Status::ok) {
    FUZZ_CHECK(extract_lines(g_frame, t, g_settings.camera, g_settings.lines, &g_lines, &g_line_result) == Status::ok);
    FUZZ_CHECK(extract_robots(g_frame, t, g_settings.camera, g_settings.foot, &g_robots, &g_robot_result) == Status::ok);
    FUZZ_CHECK(extract_landmarks(g_frame, t, g_settings.camera, &g_colours, &g_landmark_result) == Status::ok);
    FUZZ_CHECK(line_readings(g_line_result, g_settings.line_choice, &readings) == Status::ok);
    FUZZ_CHECK(g_robot_result.count == r.robots.count);
    FUZZ_CHECK(g_landmark_result.sightings.count == r.landmarks.sightings.count);
    for (int k = 0; k < g_landmark_result.sightings.count; ++k) {
      const LandmarkSighting& sighting = g_landmark_result.sightings.sightings[k];
      if (sighting.status == Status::ok && readings.landmark_count < kMaxReadings) {
        readings.landmarks[readings.landmark_count++] = sighting.reading;
      }
    }
  }
  StepResult step{};
  FUZZ_CHECK(srl_step(input.odometry, readings, &g_alone, &g_filter_ws, &step) == s);
  FUZZ_CHECK(std::memcmp(&g_alone, &g_filter, sizeof g_filter) == 0);
  FUZZ_CHECK(step.replaced == r.step.replaced && step.rejected == r.step.rejected);
}

// Segment j's SRL reading by its rule (process_frame.hpp): none when unusable
// or the pair's second edge; the pair's centre; a painted line's edge moved
// 12.5 mm to the centre; anything else as observed.
void check_segment_reading(const LineResult& lines, int j) {
  const LineObservation& o = lines.observations[j];
  LineReading x{};
  const Status s = segment_reading(lines, j, &x);
  if (o.status != Status::ok || (lines.painted.paired && j > 0)) {
    FUZZ_CHECK(s == Status::no_segment);
    return;
  }
  FUZZ_CHECK(s == Status::ok);
  if (lines.painted.paired) {
    FUZZ_CHECK(x.kind == LineKind::line && x.lambda == lines.painted.lambda && x.zeta.bam == lines.painted.zeta.bam);
    return;
  }
  FUZZ_CHECK(x.kind == lines.segments[j].kind);
  constexpr mm_q4 kHalf = kMmOne * 25 / 2;
  if (x.kind != LineKind::line) {
    FUZZ_CHECK(x.lambda == o.lambda && x.zeta.bam == o.zeta.bam);
  } else if (o.field_toward_robot || o.lambda >= kHalf) {
    FUZZ_CHECK(x.lambda == o.lambda + (o.field_toward_robot ? kHalf : -kHalf) && x.zeta.bam == o.zeta.bam);
  } else {
    FUZZ_CHECK(x.lambda == kHalf - o.lambda && x.zeta.bam == o.zeta.bam + (1u << 31));
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using fuzz::is_one_of;
  fuzz::Input in(data, size);
  const fuzz::CameraState camera = fuzz::camera_state(&in);
  FUZZ_CHECK(make_frame_settings(camera.kind, &g_settings) == Status::ok);
  const std::uint8_t choice = in.u8();
  g_settings.line_choice = choice >= 250 ? static_cast<LineChoice>(choice) : choice % 2 ? LineChoice::all : LineChoice::nearest;
  const std::uint8_t foot = in.u8();
  if (foot >= 250) g_settings.foot = static_cast<FootRule>(foot);
  if (in.u8() >= 250) g_settings.lines.min_reliability = in.i32();
  FrameInput input{};
  input.head = camera.head;
  input.legs = camera.legs;
  input.odometry = Odometry{in.in(-1100 * kMmOne, 1100 * kMmOne), in.in(-1100 * kMmOne, 1100 * kMmOne), Angle{in.u32()}};
  input.landmark_count = in.in(-1, kMaxReadings + 1);
  for (LandmarkReading& l : input.landmarks) l = LandmarkReading{in.in(-1, kLandmarkCount), in.in(0, 4000 * kMmOne), Angle{in.u32()}};
  FilterParams params = kDefaultFilterParams;
  const std::uint8_t rules = in.u8();
  params.line_reset = static_cast<ResetRule>(rules % 4);  // 3: a rule with no name
  if (init_uniform(in.u32(), kDefaultFilterParams, &g_filter) != Status::ok) return 0;
  g_filter.params = params;
  in.bytes(&g_frame, sizeof g_frame);

  g_before = g_filter;
  std::memset(&g_result, 0x2D, sizeof g_result);
  std::memset(&g_sentinel, 0x2D, sizeof g_sentinel);
  const Status s = process_frame(g_frame, input, g_settings, &g_filter, &g_workspace, &g_result);
  FUZZ_CHECK(is_one_of(s, {Status::ok, Status::domain_error, Status::invalid_argument}));
  StepReadings landmarks_only{};
  landmarks_only.landmark_count = input.landmark_count;
  for (int k = 0; k < kMaxReadings; ++k) landmarks_only.landmarks[k] = input.landmarks[k];
  const bool valid = check_line_params(g_settings.lines) == Status::ok &&
                     (g_settings.foot == FootRule::pixel || g_settings.foot == FootRule::edge) &&
                     (g_settings.line_choice == LineChoice::nearest || g_settings.line_choice == LineChoice::all) &&
                     check_filter_params(params) == Status::ok && odometry_in_range(input.odometry) &&
                     input.landmark_count >= 0 && input.landmark_count <= kMaxReadings &&
                     check_step_readings(landmarks_only, params) == Status::ok;
  FUZZ_CHECK((s == Status::invalid_argument) == !valid);
  if (s == Status::invalid_argument) {
    FUZZ_CHECK(std::memcmp(&g_filter, &g_before, sizeof g_filter) == 0);
    FUZZ_CHECK(std::memcmp(&g_result, &g_sentinel, sizeof g_result) == 0);
    return 0;
  }
  const FrameResult& r = g_result;
  FUZZ_CHECK(is_one_of(r.camera, {Status::ok, Status::joint_out_of_range, Status::invalid_argument,
                                   Status::impossible_posture}));
  if (r.camera != Status::ok) FUZZ_CHECK(r.lines.count == 0 && r.robots.count == 0 && r.readings.line_count == 0);
  FUZZ_CHECK(r.readings.line_count >= 0 &&
             r.readings.line_count <= (g_settings.line_choice == LineChoice::nearest ? 1 : kMaxLineSegments));
  // The caller's landmark readings, then the frame's usable sightings, up to kMaxReadings.
  int usable = 0;
  for (int k = 0; k < r.landmarks.sightings.count; ++k) usable += r.landmarks.sightings.sightings[k].status == Status::ok;
  const int offered = input.landmark_count + usable;
  FUZZ_CHECK(r.readings.landmark_count == (offered < kMaxReadings ? offered : kMaxReadings));
  FUZZ_CHECK(r.landmarks_unread == offered - r.readings.landmark_count);
  for (int j = 0; j < r.lines.count; ++j) check_segment_reading(r.lines, j);
  for (int k = 0; k < r.readings.line_count; ++k) {
    const LineReading& reading = r.readings.lines[k];
    bool from_a_segment = false;
    for (int j = 0; j < r.lines.count; ++j) {
      LineReading x{};
      if (segment_reading(r.lines, j, &x) != Status::ok) continue;
      if (g_settings.line_choice == LineChoice::nearest) FUZZ_CHECK(reading.lambda <= x.lambda);
      from_a_segment = from_a_segment ||
                       (x.lambda == reading.lambda && x.zeta.bam == reading.zeta.bam && x.kind == reading.kind);
    }
    FUZZ_CHECK(from_a_segment);
  }

  check_stages_alone(input, landmarks_only, s, g_result);
  return 0;
}
