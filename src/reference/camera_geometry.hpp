// The double-precision reference of the camera geometry (thesis ch. 3),
// written straight from the equations: 4x4 homogeneous matrices multiplied
// as printed, libm trigonometry, the printed acos form of phi. It shares the
// declared data of the core (constants, posture table, statuses), no code.
#ifndef TURF_REFERENCE_CAMERA_GEOMETRY_HPP
#define TURF_REFERENCE_CAMERA_GEOMETRY_HPP

#include "turf/camera.hpp"

namespace turf {
namespace ref {

using Matrix4 = double[4][4];

struct Transform {
  double t[4][4];  // rTc, t[i][j] = t_(i+1)(j+1); lengths in mm
};

// The inputs exactly as the core sees them, in double.
double radians(Angle a);
double mm(mm_q4 v);
double mm16(mm_q16 v);

Status camera_transform(const RobotConstants& robot, const HeadAngles& head, const LegHeights& legs,
                        Transform* out);

// The camera model (sec. 3.3): image point (x_px, y_px) is the ray (1, u, v)
// in Sigma_cam, and back.
void camera_ray(const CameraConstants& camera, CameraKind kind, double x_px, double y_px, double* u, double* v);
void image_point(const CameraConstants& camera, CameraKind kind, double u, double v, double* x_px, double* y_px);

// A point of Sigma_robot (mm) to the image: behind_camera when it is not in
// front of the lens (x_c <= 0). The image point may lie outside the image.
Status project(const Transform& transform, const CameraConstants& camera, CameraKind kind, const double (&p)[3],
               double* x_px, double* y_px);

// (x_px, y_px) in pixels to the field, mm. `camera` and `kind` give the model.
Status ground_point(const Transform& transform, const CameraConstants& camera, CameraKind kind, double x_px,
                    double y_px, double* x_mm, double* y_mm);

// The part of the core's ground_point error against this reference that
// grows with the distance (docs/reliability.md, finding 7). The core's
// t31..t33 are q30, up to 16 * 2^-30 off the exact values (the camera test
// measures 15), and over the ERS-1100 image 1 + |u| + |v| < 2, so
// D = t31 + t32 u + t33 v is off by dD <= 2^-25. A point r mm away seen from
// a lens t34 mm above the field (D = -t34 / x_c, x_c <= r far away) then moves
// by r x_c dD / t34 <= 2^-25 r^2 / t34 mm: under 4e-3 mm within 3 m for
// t34 >= 75 mm, 32 mm at 400 m for t34 = 150 mm. Callers add the error that
// does not grow.
double ground_point_far_error_mm(double range_mm, double lens_height_mm);

// phi in degrees, (-180, 180].
Status image_tilt(const Transform& transform, double* phi_deg);

}  // namespace ref
}  // namespace turf

#endif  // TURF_REFERENCE_CAMERA_GEOMETRY_HPP
