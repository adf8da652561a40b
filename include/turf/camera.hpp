// turf: camera geometry (thesis ch. 3). Head angles and leg heights give the
// camera-to-robot transform rTc (eq. 3.4.1, 3.4.12); rTc and the camera model
// take an image point to the field (3.5.4-3.5.6) and give the image tilt phi
// (3.6.7). Frames, units and every constant: docs/geometry.md.
//
// Frames (sec. 3.2). Sigma_robot: origin on the field below the midpoint of
// the front shoulders, x to the robot's right, y forward, z up. Sigma_cam:
// origin at the lens focus, x along the optical axis, y = image left, z =
// image up. Sigma_image: pixel centres (0, 0) top-left .. (87, 59).
#ifndef TURF_CAMERA_HPP
#define TURF_CAMERA_HPP

#include <cstdint>

#include "turf/angle.hpp"
#include "turf/fixed.hpp"
#include "turf/status.hpp"

namespace turf {

// Lengths of the robot's own geometry, in 1/65536 mm: fine enough that their
// rounding never shows in a ground point (range +-32768 mm).
using mm_q16 = std::int32_t;
constexpr int kMm16Shift = 16;

// ------------------------------------------------------------------ constants
// Every constant of the geometry, in one place.

// The ERS-1100's body (sec. 3.4). W1, W2: thesis footnote to eq. 3.4.2.
// l1..l4 (neck and head lengths of eq. 3.4.1) are not given by the thesis:
// assumed values (spec sec. 3 NOTE). Joint ranges are not given either: these
// are this project's documented assumption, wide enough for every experiment
// of the thesis (tilt -35..15, pan -60..60, roll 0).
struct RobotConstants {
  mm_q16 w1;  // |P1 P2|, front shoulder to front shoulder
  mm_q16 w2;  // |P1 P3|, front shoulder to rear shoulder
  mm_q16 l1, l2, l3, l4;
  std::int32_t tilt_min_deg, tilt_max_deg;  // positive tilt raises the view
  std::int32_t pan_min_deg, pan_max_deg;    // positive pan turns it left
  std::int32_t roll_min_deg, roll_max_deg;
  mm_q4 leg_max;  // leg heights must be in (0, leg_max]
};

constexpr mm_q16 mm_to_q16(std::int32_t mm) noexcept { return mm * (1 << kMm16Shift); }

constexpr RobotConstants kErs1100{
    mm_to_q16(85),   // W1 = 85.0 mm
    8532787,         // W2 = 130.2 mm (130.199997 in q16)
    mm_to_q16(65),   // l1
    mm_to_q16(45),   // l2
    mm_to_q16(60),   // l3
    mm_to_q16(15),   // l4
    -90, 45, -90, 90, -30, 30,
    400 * kMmOne,    // 400 mm
};

// Camera models (sec. 3.3): a pixel (x_i, y_i) is the ray (1, u, v) in
// Sigma_cam with u = (x_m/2 - x_i) K_u and v = (y_m/2 - y_i) K_v.
//   pinhole (default): K_u = tan(h_m/2) / (x_m/2), K_v = tan(v_m/2) / (y_m/2):
//     pixel centres 0 and x_m are the edges of the field of view;
//   thesis (as printed in eq. 3.3.3-3.3.4): K_u = tan(h_m) / x_m,
//     K_v = tan(v_m) / y_m (spec sec. 3 NOTE: a focal length of x_m/tan(h_m)).
enum class CameraKind : std::uint8_t { pinhole, thesis };

struct CameraConstants {
  std::int32_t width, height;  // pixels: 88 x 60, so x_m = 87, y_m = 59
  std::int32_t h_fov_deg, v_fov_deg;  // 53 and 41 deg (appendix A)
};
constexpr CameraConstants kErs1100Camera{88, 60, 53, 41};

// The derived per-pixel slopes of a camera model.
struct CameraModel {
  CameraKind kind;
  std::int32_t width, height;
  subpx_q8 cx, cy;           // optical axis: (x_m/2, y_m/2) = (43.5, 29.5)
  std::int32_t ku_q36, kv_q36;  // K_u, K_v in 2^-36 per pixel
};

// Statuses: invalid_argument (a null pointer, a kind with no name, a size
// below 2 pixels or above 4096, a field of view outside (0, 120) deg, one
// whose tangent (of half the angle for the pinhole, of all of it as printed)
// is not in (0, 2), so at most 63.4 deg as printed, one whose slopes do not
// fit q36, or a camera so wide that the ray (1, u, v) to an image corner is
// 1.984 or longer, about 100 x 100 deg for a pinhole: the projection holds
// rays in q30; *out untouched).
Status make_camera_model(const CameraConstants& constants, CameraKind kind, CameraModel* out) noexcept;

// ------------------------------------------------------------------ posture
struct LegHeights {
  mm_q4 h1, h2, h3;  // shoulders above the field: left front, right front, left rear
};

struct Posture {
  const char* name;
  LegHeights legs;
};

// Table 3.1: the five resting postures the thesis prints (+-0.5 mm).
constexpr int kThesisPostureCount = 5;
extern const Posture kThesisPostures[kThesisPostureCount];

// Looks a posture up by name in a caller's table (kThesisPostures, or a
// table of the caller's own that extends it).
// Statuses: unknown_posture, invalid_argument (null pointers, count < 0).
Status find_posture(const Posture* table, int count, const char* name, LegHeights* out) noexcept;

// ------------------------------------------------------------------ transform
struct HeadAngles {
  Angle tilt, pan, roll;
};

// Degrees in q16 to head angles (the API edge: angle_from_deg_q16 for each).
constexpr HeadAngles head_angles_from_deg_q16(std::int32_t tilt, std::int32_t pan, std::int32_t roll) noexcept {
  return HeadAngles{angle_from_deg_q16(tilt), angle_from_deg_q16(pan), angle_from_deg_q16(roll)};
}

// rTc: rotation r[i][j] = t_(i+1)(j+1) in q30, translation t[i] = t_(i+1)4 in
// mm_q16 (the camera's position in Sigma_robot).
struct CameraTransform {
  q30 r[3][3];
  mm_q16 t[3];
};

// rTc = robotTbody * bodyTcam (eq. 3.4.1, 3.4.12).
// Statuses: joint_out_of_range (an angle outside the robot's range, read as
// signed degrees), invalid_argument (a leg height outside (0, leg_max], a null
// pointer), impossible_posture (1 - alpha^2 - beta^2 <= 0).
Status camera_transform(const RobotConstants& robot, const HeadAngles& head, const LegHeights& legs,
                        CameraTransform* out) noexcept;

// ------------------------------------------------------------------ projection
struct GroundPoint {
  mm_q4 x, y;  // in Sigma_robot on the field: x to the right, y forward
};

// The field point seen at image point (x, y) (eq. 3.5.4-3.5.6). The image is
// the union of the pixels: x in [-0.5, x_m + 0.5], y in [-0.5, y_m + 0.5].
// Statuses: outside_image, camera_below_ground (t34 <= 0), ray_parallel (the
// ray never meets the field), behind_camera (it meets it behind the lens),
// overflow (the point is more than 8.4 km from the lens along the optical
// axis: x_c is held in 1/256 mm), invalid_argument (null pointers).
Status ground_point(const CameraTransform& transform, const CameraModel& camera, subpx_q8 x, subpx_q8 y,
                    GroundPoint* out) noexcept;

// The image tilt phi (eq. 3.6.7), counter-clockwise positive, computed as the
// equivalent phi = atan2(-t32, t11 t22 - t21 t12) (docs/geometry.md), which
// has no acos and no square root.
// Statuses: looking_backwards (t21 < 0, the thesis's condition),
// camera_vertical (the optical axis is vertical: phi is undefined),
// invalid_argument (a null pointer).
Status image_tilt(const CameraTransform& transform, Angle* phi) noexcept;

}  // namespace turf

#endif  // TURF_CAMERA_HPP
