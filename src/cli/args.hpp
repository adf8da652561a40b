// Small helpers shared by the turf subcommands: option parsing, unit
// conversions at the API edge, JSON output.
#ifndef TURF_CLI_ARGS_HPP
#define TURF_CLI_ARGS_HPP

#include <string>

#include "reference/camera_geometry.hpp"
#include "turf/angle.hpp"
#include "turf/camera.hpp"
#include "turf/frame.hpp"
#include "turf/status.hpp"

namespace turf {
namespace cli {

// Strict number parsing: the whole text must be a finite number.
bool parse_number(const char* text, double* out);
// "a,b,c" -> three numbers.
bool parse_triple(const char* text, double out[3]);
// An option's value that must be one of two words: *is_a tells which.
bool parse_choice(const std::string& value, const char* a, const char* b, bool* is_a);

// Units at the API edge, rounded to the nearest step of the core's formats;
// false when the value does not fit the format.
bool degrees_to_angle(double deg, Angle* out);      // via q16 degrees
bool pixels_to_subpx(double px, subpx_q8* out);     // 1/256 px
bool millimetres_to_q4(double mm, mm_q4* out);      // 1/16 mm

// The options that give a camera state, shared by `ground` and `render`:
// --tilt --pan --roll DEG, --legs H1,H2,H3 | --posture NAME, --camera MODEL.
struct CameraOptions {
  double tilt = 0, pan = 0, roll = 0;
  bool have_tilt = false, have_pan = false, have_roll = false, have_legs = false;
  double legs_mm[3] = {0, 0, 0};
  const char* posture = nullptr;
  CameraKind kind = CameraKind::pinhole;
  bool have_kind = false;
};
enum class OptionResult { not_mine, taken, bad };
// Looks at argv[*i]; when it is a camera option, takes it (and its value,
// advancing *i). `bad` comes with a message in *error.
OptionResult parse_camera_option(int argc, char** argv, int* i, CameraOptions* o, std::string* error);
// All three angles and exactly one of --legs / --posture given; a posture
// resolved to its leg heights in legs_mm. On failure: the status and message.
bool finish_camera_options(CameraOptions* o, Status* status, std::string* error);

// The camera state of a frame file: from the options when any camera option
// was given (all then required), else from the frame's side file NAME.json
// (the robot's reading, never its truth; its "camera" member gives the model
// unless --camera was given). On failure: a status name and a message.
bool camera_for_frame(const std::string& pam_path, CameraOptions* o, std::string* status, std::string* error);

// The options' angles and legs in the core's formats.
bool to_core_camera(const CameraOptions& o, HeadAngles* head, LegHeights* legs, std::string* error);

// What a camera-geometry status means, for an error message.
std::string camera_status_message(Status s);

// A frame file and its camera state (camera_for_frame) in the core's formats,
// with the core's and the reference's transform and the camera model. On
// failure: prints {"status","error"} and returns the exit status (1, or 2 for
// bad usage); 0 on success.
struct FrameInput {
  Frame frame;
  CameraOptions camera;
  HeadAngles head;
  LegHeights legs;
  CameraModel model;
  CameraTransform transform;
  ref::Transform ref_transform;
};
int read_frame_input(const std::string& pam_path, const CameraOptions& options, FrameInput* out);

// Prints {"status":"<name>","error":"<message>"} and returns the exit status
// for a failure: 2 for usage errors (Status::invalid_argument from parsing), 1 otherwise.
int fail(Status status, const std::string& message, bool usage = false);
int fail(const std::string& status_name, const std::string& message, bool usage = false);

// The escaping JSON needs for a message.
std::string json_string(const std::string& text);

}  // namespace cli
}  // namespace turf

#endif  // TURF_CLI_ARGS_HPP
