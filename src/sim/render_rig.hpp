// What the renderer's two parts share (render.cpp: the pixels; render_truth.cpp:
// the ground truth): the observing camera placed in the field.
#ifndef TURF_SIM_RENDER_RIG_HPP
#define TURF_SIM_RENDER_RIG_HPP

#include <cmath>

#include "sim/camera.hpp"
#include "sim/render.hpp"
#include "sim/world.hpp"

namespace turf {
namespace sim {

constexpr double kFront = 1.0;  // mm: what counts as in front of the lens

// The observing camera in the field: rays per image point, and back. The
// camera works in the robot frame (sim/camera.hpp); the rig turns by the
// pose (thesis eq. 4.3.5, robotTfield).
struct Rig {
  Camera camera;
  FieldPose pose;
  Vec3 lens;  // in the field

  Vec3 to_field_direction(const Vec3& r) const {
    const double th = pose.theta_deg * kPi / 180.0;
    const double s = std::sin(th), c = std::cos(th);
    return Vec3{r.x * s + r.y * c, -r.x * c + r.y * s, r.z};
  }
  Vec3 to_robot(const Vec3& p) const {
    Vec3 r{0, 0, p.z};
    field_to_robot(pose, p.x, p.y, &r.x, &r.y);
    return r;
  }
  Vec3 ray(double x_px, double y_px) const { return to_field_direction(camera.ray(x_px, y_px)); }
  // A field point to the image; false behind the lens (or within kFront of it).
  bool project(const Vec3& p, double* x_px, double* y_px) const {
    const Vec3 r = to_robot(p);
    return camera.depth(r) >= kFront && camera.project(r, x_px, y_px) == Status::ok;
  }
  // Distance in front of the lens along the optical axis.
  double camera_x(const Vec3& p) const { return camera.depth(to_robot(p)); }
};

inline Rig make_rig(const Camera& camera, const FieldPose& pose) {
  Vec3 lens{0, 0, camera.pose.lens.z};
  robot_to_field(pose, camera.pose.lens.x, camera.pose.lens.y, &lens.x, &lens.y);
  return Rig{camera, pose, lens};
}

// Fills the truth of a frame the rig sees of the world (render_truth.cpp).
void compute_truth(const World& world, const Rig& rig, const RenderRequest& req, Truth* truth);

}  // namespace sim
}  // namespace turf

#endif  // TURF_SIM_RENDER_RIG_HPP
