// The synthetic camera's own forward camera (host only, doubles): the lens's
// pose in Sigma_robot from the head angles and leg heights, the ray through
// an image point, and the image of a point. Written from the thesis's
// equations (spec sec. 3: eq. 3.3.3-3.3.4 with the project's two camera
// models, 3.4.1, 3.4.5-3.4.12), not from the double reference
// (src/reference/camera_geometry.cpp), so that the renderer and the oracle
// its frames are checked against are two implementations of chapter 3: an
// error in either shows as a disagreement (tests/test_sim_camera.cpp) instead
// of cancelling out.
//
// Frames as in include/turf/camera.hpp and docs/geometry.md. Sigma_robot: on
// the field below the midpoint of the front shoulders, x right, y forward, z
// up. Sigma_body: at that midpoint, x forward along the body, y left along
// the shoulders, z up from the body. Sigma_cam: at the lens focus, x the
// optical axis, y image left, z image up. Image: pixel centres (0, 0) at the
// top left to (x_m, y_m) = (87, 59). Lengths in mm, angles in degrees.
#ifndef TURF_SIM_CAMERA_HPP
#define TURF_SIM_CAMERA_HPP

#include <array>

#include "host/camera_state.hpp"
#include "sim/world.hpp"
#include "turf/camera.hpp"
#include "turf/status.hpp"

namespace turf {
namespace sim {

// The camera's state: head angles (deg) and leg heights (mm; h1, h2, h3:
// left front, right front, left rear).
using host::CameraState;

// rTc = robotTbody * bodyTcam (eq. 3.4.1, 3.4.12) as Sigma_cam's axes and
// origin in Sigma_robot: the columns of rTc.
struct CameraPose {
  Vec3 forward;  // x_c, the optical axis (unit)
  Vec3 left;     // y_c, image left (unit)
  Vec3 up;       // z_c, image up (unit)
  Vec3 lens;     // the lens focus, mm
};

// The pose of the ERS-1100's camera (kErs1100's body and joint ranges).
// Statuses, those of the reference's camera_transform on the same state
// (checked first to last): joint_out_of_range (an angle outside
// [min, max] deg of its joint), invalid_argument (a leg height outside
// (0, 400] mm), impossible_posture (1 - alpha^2 - beta^2 <= 0); *out
// untouched. The reference decides the ranges on the angle in binary units
// (2^32 a turn): for a state at the core's resolution (sim::core_resolution)
// the two decisions are the same; an arbitrary double may differ from it
// within half a unit (4e-8 deg) of a limit.
Status camera_pose(const CameraState& state, CameraPose* out);

// The observing camera: its pose and its camera model (sec. 3.3). A pixel
// (x_i, y_i) is the ray (1, u, v) in Sigma_cam, u = (x_m/2 - x_i) / f_x,
// v = (y_m/2 - y_i) / f_y, with the focal lengths f in pixels:
//   pinhole: f_x = (x_m/2) / tan(h_m/2), f_y = (y_m/2) / tan(v_m/2);
//   thesis (eq. 3.3.3-3.3.4 as printed): f_x = x_m / tan(h_m), f_y = y_m / tan(v_m).
struct Camera {
  CameraPose pose;
  CameraKind kind;
  double focal_x_px, focal_y_px;

  // The direction in Sigma_robot of the ray through image point (x_px, y_px):
  // the image of (1, u, v), so that a point t along it is t mm in front of
  // the lens along the optical axis.
  Vec3 ray(double x_px, double y_px) const;
  // x_c of a point of Sigma_robot (mm): its distance in front of the lens
  // along the optical axis (negative behind it).
  double depth(const Vec3& p) const;
  // The image point of a point of Sigma_robot (mm); it may lie outside the
  // image. behind_camera (nothing written) when x_c <= 0.
  Status project(const Vec3& p, double* x_px, double* y_px) const;
};

// The ERS-1100's camera (kErs1100Camera) at a state; camera_pose's statuses,
// and invalid_argument for a kind with no name.
Status make_camera(const CameraState& state, CameraKind kind, Camera* out);

}  // namespace sim
}  // namespace turf

#endif  // TURF_SIM_CAMERA_HPP
