// One call a frame (process_frame.hpp): camera transform, walls and lines,
// robots, landmarks, one SRL step. Everything is checked before anything is written,
// so that a refused call changes nothing.
#include <cstdint>

#include "turf/process_frame.hpp"

namespace turf {

namespace {

bool settings_valid(const FrameSettings& s) noexcept {
  return check_line_params(s.lines) == Status::ok && (s.foot == FootRule::pixel || s.foot == FootRule::edge) &&
         (s.line_choice == LineChoice::nearest || s.line_choice == LineChoice::all);
}

// The frame's usable landmark sightings after the caller's readings, while
// there is room; returns how many found none.
std::int32_t add_landmark_readings(const LandmarkSightings& sightings, StepReadings* readings) noexcept {
  std::int32_t unread = 0;
  for (std::int32_t i = 0; i < sightings.count; ++i) {
    if (sightings.sightings[i].status != Status::ok) continue;
    if (readings->landmark_count == kMaxReadings) {
      ++unread;
      continue;
    }
    readings->landmarks[readings->landmark_count++] = sightings.sightings[i].reading;
  }
  return unread;
}

}  // namespace

Status process_frame(const Frame& frame, const FrameInput& input, const FrameSettings& settings,
                     ParticleFilter* filter, FrameWorkspace* workspace, FrameResult* out) noexcept {
  if (filter == nullptr || workspace == nullptr || out == nullptr || !settings_valid(settings) ||
      check_filter_params(filter->params) != Status::ok || !odometry_in_range(input.odometry) ||
      input.landmark_count < 0 || input.landmark_count > kMaxReadings) {
    return Status::invalid_argument;
  }
  // The readings are built in the workspace (no 104-byte copy on the stack,
  // no memset), from the counted entries only.
  StepReadings& readings = workspace->readings;
  readings.line_count = 0;
  readings.landmark_count = input.landmark_count;
  for (std::int32_t i = 0; i < input.landmark_count; ++i) readings.landmarks[i] = input.landmarks[i];
  if (check_step_readings(readings, filter->params) != Status::ok) return Status::invalid_argument;

  out->camera = camera_transform(settings.robot, input.head, input.legs, &out->transform);
  // With the arguments checked, the two steps can refuse nothing; a count of
  // 0 stands for "not looked at" all the same.
  if (out->camera != Status::ok ||
      extract_lines(frame, out->transform, settings.camera, settings.lines, &workspace->lines, &out->lines) !=
          Status::ok) {
    out->lines.count = 0;
    out->lines.edge_points = out->lines.edge_points_dropped = 0;
  }
  if (out->camera != Status::ok ||
      extract_robots(frame, out->transform, settings.camera, settings.foot, &workspace->robots, &out->robots) !=
          Status::ok) {
    out->robots.count = 0;
    out->robots.runs_dropped = 0;
    out->robots.tilt = out->camera;
  }
  if (out->camera != Status::ok || !settings.read_landmarks ||
      extract_landmarks(frame, out->transform, settings.camera, &workspace->landmarks, &out->landmarks) !=
          Status::ok) {
    out->landmarks.blobs.count = out->landmarks.blobs.runs_dropped = out->landmarks.blobs.blobs_dropped = 0;
    out->landmarks.sightings.count = out->landmarks.sightings.dropped = 0;
    out->landmarks.sightings.tilt = out->camera;
  }
  (void)line_readings(out->lines, settings.line_choice, &readings);
  out->landmarks_unread = add_landmark_readings(out->landmarks.sightings, &readings);
  out->readings.line_count = readings.line_count;
  out->readings.landmark_count = readings.landmark_count;
  for (std::int32_t i = 0; i < readings.line_count; ++i) out->readings.lines[i] = readings.lines[i];
  for (std::int32_t i = 0; i < readings.landmark_count; ++i) out->readings.landmarks[i] = readings.landmarks[i];
  return srl_step(input.odometry, readings, filter, &workspace->filter, &out->step);
}

}  // namespace turf
