// turf: status codes returned by every fallible entry point.
#ifndef TURF_STATUS_HPP
#define TURF_STATUS_HPP

#include <cstdint>

namespace turf {

// One enum for the whole library so a caller can log any failure by name.
// Values are stable: new codes are appended, never renumbered.
enum class Status : std::uint8_t {
  ok = 0,
  division_by_zero,  // a divisor was zero
  overflow,          // the exact result does not fit the output format
  domain_error,      // the function is undefined there (e.g. atan2(0, 0))
  invalid_argument,  // an argument is outside its documented range
  // camera geometry (camera.hpp)
  joint_out_of_range,   // a head angle outside the robot's joint range
  impossible_posture,   // leg heights no body can have: 1 - alpha^2 - beta^2 <= 0
  unknown_posture,      // no posture of that name in the table
  outside_image,        // an image point outside the image
  camera_below_ground,  // the lens is at or below the field plane
  ray_parallel,         // the pixel's ray is parallel to the field
  behind_camera,        // the pixel's ray meets the field behind the lens
  looking_backwards,    // the optical axis points backwards (t21 < 0): phi undefined
  camera_vertical,      // the optical axis is vertical: phi undefined
  // frames (frame.hpp)
  bad_frame_header,   // not a TURF_YUVC PAM header
  wrong_frame_size,   // other dimensions than 88 x 60 x 4, or bytes after the pixels
  truncated_frame,    // fewer bytes than the pixels need
  // walls and lines (lines.hpp)
  no_segment,          // no peak, or too few points near it
  out_of_range,        // no part of the segment meets the field within the range
  degenerate_segment,  // the segment's endpoints meet the field at one point
  // landmarks (landmarks.hpp)
  clipped_by_border,  // a landmark's band touches the image border: its extent is unknown
  too_few_pixels,     // a landmark's band has too few pixels to be measured
  bands_disagree,     // a landmark's two bands differ in width: one is occluded or cluttered
  // walls and lines again
  too_short,  // a segment shorter on the field than LineParams::min_length (lines.hpp)
};

// Stable lower-case name of a status ("ok", "division_by_zero", ...).
// Never returns a null pointer; unknown values give "unknown_status".
const char* status_name(Status status) noexcept;

}  // namespace turf

#endif  // TURF_STATUS_HPP
