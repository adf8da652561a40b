// turf: one call a camera frame, for firmware (docs/embedding.md).
//
//   process_frame: the camera transform of the frame's head and legs
//   (ch. 3), the walls and lines (sec. 2.3), the other robots and where they
//   stand (sec. 2.4), the landmark pillars (docs/landmarks.md), then one step
//   of Sensor Resetting Localization (ch. 4) with the step's odometry, the
//   frame's wall/line reading and its landmark readings.
//
// Nothing is allocated and nothing is kept outside the caller's objects: the
// settings (read only), the particle filter (the state carried from frame to
// frame) and the workspace (scratch) are the caller's, placed in static
// storage. Two filters with two workspaces can run in two threads; one
// workspace must not be shared by two calls at once. Every stage can still be
// called alone (lines.hpp, robots.hpp, landmarks.hpp, localization.hpp).
#ifndef TURF_PROCESS_FRAME_HPP
#define TURF_PROCESS_FRAME_HPP

#include <cstdint>

#include "turf/camera.hpp"
#include "turf/frame.hpp"
#include "turf/landmarks.hpp"
#include "turf/lines.hpp"
#include "turf/localization.hpp"
#include "turf/robots.hpp"
#include "turf/status.hpp"

namespace turf {

// Which of the frame's wall/line observations become SRL readings.
enum class LineChoice : std::uint8_t {
  nearest,  // the one with the smallest lambda: one reading a step, as in thesis sec. 6.3 (a
            // painted line's two edges would otherwise count twice, and the nearest is the most exact)
  all,      // every usable one (at most kMaxLineSegments)
};

// The SRL reading segment i of a wall/line result gives (docs/lines.md, "One
// reading a painted line"): none when its observation is unusable or it is
// the second edge of the result's painted pair; the pair's centre line for
// the first; else LineReading{kind, lambda, zeta}, with a painted line's edge
// moved to the line's centre (kFieldLines' rho): 12.5 mm beyond a near edge
// (field_toward_robot), 12.5 mm nearer for a far edge. Statuses: ok,
// no_segment (no reading; *out untouched), invalid_argument (a null
// pointer, i outside 0 .. count - 1, a count outside 0 .. kMaxLineSegments).
Status segment_reading(const LineResult& lines, std::int32_t i, LineReading* out) noexcept;

// A wall/line result as SRL readings: segment_reading of every segment, by
// `choice` (ties: the first in polarity order). Sets out->line_count and
// out->lines, leaves the landmarks. Statuses: invalid_argument (a null
// pointer, a choice with no name, a result whose count is outside 0 ..
// kMaxLineSegments; *out untouched).
Status line_readings(const LineResult& lines, LineChoice choice, StepReadings* out) noexcept;

struct FrameSettings {
  RobotConstants robot;    // kErs1100
  CameraModel camera;      // make_camera_model(kErs1100Camera, kind)
  LineParams lines;        // kDefaultLineParams
  FootRule foot;           // kDefaultFootRule
  LineChoice line_choice;  // LineChoice::nearest
  // true: the frame's usable landmark sightings become readings (false: the
  // landmark step is not run, its counts are 0).
  bool read_landmarks;
};

// The defaults above, with the camera model of `kind` (pinhole unless the
// thesis's own is wanted: docs/geometry.md). Statuses: invalid_argument (a
// null pointer, a kind with no name; *out untouched).
Status make_frame_settings(CameraKind kind, FrameSettings* out) noexcept;

// What the robot read with the frame.
struct FrameInput {
  HeadAngles head;    // the head's joint angles when the frame was taken
  LegHeights legs;    // the posture's leg heights (find_posture)
  Odometry odometry;  // the step walked since the previous call (|dx|, |dy| <= 1000 mm)
  // Landmark readings from the caller's own detector (0 .. kMaxReadings),
  // weighed after the wall/line reading and before the frame's own.
  std::int32_t landmark_count;
  LandmarkReading landmarks[kMaxReadings];
};

// Scratch of the three steps; its contents between calls mean nothing.
// kFrameWorkspaceBytes = sizeof(FrameWorkspace): 86,180 bytes on the 32-bit
// targets (the wall/line step, the two Hough accumulators and their tables, is 64,880 of it),
// more where pointers are wider (the Hough's per-point table pointers).
struct FrameWorkspace {
  LineWorkspace lines;
  RobotWorkspace robots;
  ColourWorkspace landmarks;
  FilterWorkspace filter;
  StepReadings readings;  // the SRL step's readings while it runs
};
constexpr std::uint32_t kFrameWorkspaceBytes = sizeof(FrameWorkspace);
static_assert(sizeof(void*) != 4 || kFrameWorkspaceBytes == 86180, "docs/embedding.md states this size");

struct FrameResult {
  // camera_transform's status for the input's head and legs. Not ok (e.g.
  // joint_out_of_range): the frame was not looked at (lines.count,
  // robots.count and landmarks' counts are 0) and the step ran on the
  // odometry and the caller's landmark readings alone.
  Status camera;
  CameraTransform transform;
  LineResult lines;       // extract_lines
  RobotResult robots;     // extract_robots: robots.observations[i].position in Sigma_robot
  LandmarkResult landmarks;  // extract_landmarks
  // Usable landmark sightings that found no room among the readings (the
  // caller's come first; at most kMaxReadings in all).
  std::int32_t landmarks_unread;
  StepReadings readings;  // what the SRL step was given (the counted entries; the rest is not written)
  StepResult step;        // srl_step: the estimate, samples re-placed, readings rejected
};

// One frame's work (above). `frame` is the camera's 88 x 60 YUV + colour
// detection planes (frame.hpp; parse_frame_pam reads a PAM file into one).
// Statuses:
//   ok;
//   domain_error: the step was taken, but its estimate is undefined
//     (srl_step: the weights sum to 0 or the headings cancel; never seen);
//   invalid_argument: a null pointer, settings out of range
//     (check_line_params, a foot rule or line choice with no name), the
//     filter's parameters out of range (check_filter_params), odometry out of
//     range, a landmark count outside 0 .. kMaxReadings or a landmark reading
//     srl_step refuses. Then nothing changed: the filter and *out are as
//     they were (the workspace's contents mean nothing between calls).
Status process_frame(const Frame& frame, const FrameInput& input, const FrameSettings& settings,
                     ParticleFilter* filter, FrameWorkspace* workspace, FrameResult* out) noexcept;

}  // namespace turf

#endif  // TURF_PROCESS_FRAME_HPP
