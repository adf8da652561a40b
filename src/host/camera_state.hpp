// The camera's state in the host's units (degrees, millimetres), as a side
// file records it, and its conversion to the core's formats at the API edge.
#ifndef TURF_HOST_CAMERA_STATE_HPP
#define TURF_HOST_CAMERA_STATE_HPP

#include <array>
#include <cstdint>

#include "turf/angle.hpp"
#include "turf/camera.hpp"
#include "turf/fixed.hpp"

namespace turf {
namespace host {

// Head angles (deg) and leg heights (mm).
struct CameraState {
  double tilt_deg = 0, pan_deg = 0, roll_deg = 0;
  std::array<double, 3> legs_mm{{80, 75, 125}};
};

// Units to the core's formats, rounded to the nearest step by the library's
// rule (floor(x + 0.5)); false when the value is not finite or does not fit.
bool degrees_to_q16(double deg, std::int32_t* out);  // q16 degrees: |deg| < 32768
bool degrees_to_angle(double deg, Angle* out);       // via q16 degrees
bool pixels_to_subpx(double px, subpx_q8* out);  // 1/256 px
bool millimetres_to_q4(double mm, mm_q4* out);   // 1/16 mm

// The state in the core's formats; false (with a message) when a value does not fit.
bool to_core_camera(const CameraState& state, HeadAngles* head, LegHeights* legs, const char** error);
// The same for states known to fit (the simulator's own): each value that
// does not fit gives zero (which the core refuses: a leg of 0 mm).
HeadAngles head_angles(const CameraState& state);
LegHeights leg_heights(const CameraState& state);

}  // namespace host
}  // namespace turf

#endif  // TURF_HOST_CAMERA_STATE_HPP
