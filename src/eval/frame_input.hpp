// A frame file and the camera state it was taken with, in the core's and the
// reference's formats, as `turf lines`, `turf robots` and the corpus
// experiments read them (host only).
#ifndef TURF_EVAL_FRAME_INPUT_HPP
#define TURF_EVAL_FRAME_INPUT_HPP

#include <array>
#include <string>

#include "eval/failure.hpp"
#include "host/camera_state.hpp"
#include "host/json.hpp"
#include "reference/camera_geometry.hpp"
#include "turf/camera.hpp"
#include "turf/frame.hpp"

namespace turf {
namespace eval {

using host::CameraState;

// The camera given on a command line: head angles (deg), leg heights (mm)
// or a Table 3.1 posture, the camera model; each with whether it was given.
struct CameraOptions {
  double tilt_deg = 0, pan_deg = 0, roll_deg = 0;
  bool have_tilt = false, have_pan = false, have_roll = false;
  std::array<double, 3> legs_mm{{0, 0, 0}};
  bool have_legs = false;
  std::string posture;  // empty: none given
  CameraKind kind = CameraKind::pinhole;
  bool have_kind = false;
  bool any_state() const { return have_tilt || have_pan || have_roll || have_legs || !posture.empty(); }
};

// The options' state: all three angles and exactly one of legs and posture
// (a posture resolved to its leg heights). Failures: invalid_argument or
// unknown_posture, as bad usage.
bool camera_from_options(const CameraOptions& options, CameraState* state, Failure* f);

// Where a frame's camera state comes from (the robot's reading, or what it was rendered with).
enum class CameraSource : std::uint8_t { reading, actual };

// A frame's camera state: from the options when any state option was given,
// else from its side file NAME.json: the reading (tilt_deg, pan_deg,
// roll_deg, legs_mm) or, for CameraSource::actual, truth.camera (a
// diagnostic that takes the reading's errors out). The model: --camera, else
// the side file's "camera", else pinhole.
bool frame_camera(const std::string& pam_path, const CameraOptions& options, CameraSource source, CameraState* state,
                  CameraKind* kind, Failure* f);

// truth.camera of a side file: the actual state the frame was rendered with
// (at its core_resolution). Failures: bad_side_file.
bool truth_camera(const host::Json& side, const std::string& pam_path, CameraState* state, Failure* f);

struct FrameWithCamera {
  Frame frame;
  CameraState state;
  CameraKind kind;
  HeadAngles head;
  LegHeights legs;
  CameraModel model;
  CameraTransform transform;
  ref::Transform ref_transform;
};

// The frame, its camera state (frame_camera) and the camera geometry of the
// core and of the reference for it. Failures: cannot_read or the frame
// parser's status, the camera state's (bad_side_file, invalid_argument,
// unknown_posture), or the camera geometry's status (joint_out_of_range, ...).
bool load_frame(const std::string& pam_path, const CameraOptions& options, CameraSource source,
                FrameWithCamera* out, Failure* f);

// What a camera-geometry status means, for an error message.
std::string camera_status_message(Status s);

}  // namespace eval
}  // namespace turf

#endif  // TURF_EVAL_FRAME_INPUT_HPP
