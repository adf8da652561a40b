// What the robot's camera can see (host only, doubles), and the thesis's own
// simulated readings (sec. 5.4.1): a wall/line's (lambda, zeta) from the true
// pose with the noise of eq. 4.3.12-4.3.13, a landmark's distance and bearing,
// another robot's position. The closed-loop simulator's `--observe model`
// (docs/experiments.md); `--observe frames` renders instead (observe.hpp).
#ifndef TURF_SIM_VIEW_HPP
#define TURF_SIM_VIEW_HPP

#include "sim/camera.hpp"
#include "sim/random.hpp"
#include "sim/render.hpp"
#include "sim/world.hpp"

namespace turf {
namespace sim {

// The part of field feature `index` (kFieldLines[index], 0 .. 10) inside the
// field, as a segment on the floor (mm).
struct FloorSegment {
  double x0, y0, x1, y1;
};
FloorSegment feature_segment(int index);

// Eq. 4.3.9-4.3.10 from a true pose: lambda (mm) and zeta (deg, (-180, 180])
// of feature `index`'s line.
void line_from_pose(const FieldPose& pose, int index, double* lambda_mm, double* zeta_deg);

// The thesis's noise model of a wall/line reading at distance lambda (eq.
// 4.3.12: sigma_lambda in mm; eq. 4.3.13: sigma_zeta in deg).
double sigma_lambda_mm(double lambda_mm);
double sigma_zeta_deg(double lambda_mm);

// The lens's view of the floor at a camera state: a floor point is seen when
// it projects into the image and lies within kViewRangeMm of the robot (the
// wall/line step's max_range, docs/lines.md).
constexpr double kViewRangeMm = 4000.0;
struct View {
  Camera camera;  // at the state's core_resolution, as the renderer's
};
// False when the camera state is impossible (camera_pose's statuses).
bool make_view(const CameraState& state, CameraKind kind, View* out);
// Whether the point (x, y, z) of Sigma_robot (mm) projects into the image.
bool sees_point(const View& view, double x_mm, double y_mm, double z_mm);

// The length (mm) of feature `index`'s in-field segment that the view sees,
// measured at every kViewSampleMm along it.
constexpr double kViewSampleMm = 10.0;
double visible_length_mm(const View& view, const FieldPose& pose, int index);

// The nearest point of a robot's footprint (legs and head: x in [-55, 55],
// y in [-160, 90] of its own frame) to a field point (px, py), in the field.
void nearest_footprint_point(const FieldPose& robot, double px, double py, double* x, double* y);

// Points of a footprint's outline in the field, every 10 mm or so (k in
// [0, kFootprintOutlinePoints)).
constexpr int kFootprintOutlinePoints = 72;
void footprint_outline_point(const FieldPose& robot, int k, double* x, double* y);

// Whether two robots' footprints overlap (they touch).
bool footprints_overlap(const FieldPose& a, const FieldPose& b);

// n . p - rho of feature `index` (field_line_normal): the signed distance
// (mm) from a field point to its centre line.
double signed_distance_mm(int index, double x_mm, double y_mm);

// Distance (mm) from a field point to the nearest point of the in-field
// part of feature `index` (0 when on it).
double distance_to_feature_mm(int index, double x_mm, double y_mm);

}  // namespace sim
}  // namespace turf

#endif  // TURF_SIM_VIEW_HPP
