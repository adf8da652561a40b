// turf ground --tilt --pan --roll (--legs | --posture) [--camera] [--reference] X Y:
// the field point (mm, Sigma_robot: x right, y forward) seen at image point
// (X, Y) pixels, and the image tilt phi, as one JSON object. --reference uses
// the double-precision reference instead of the fixed-point core.
#include <cmath>

#include "cli/camera_options.hpp"
#include "reference/camera_geometry.hpp"

namespace turf {
namespace cli {

namespace {

struct GroundOptions {
  eval::CameraOptions camera;
  double x_px = 0, y_px = 0;
  bool reference = false;
};

// v to the nearest 1 / scale (the output's resolution).
double rounded(double v, double scale) { return std::round(v * scale) / scale; }

Status reference_ground(const HeadAngles& head, const LegHeights& legs, CameraKind kind, subpx_q8 x, subpx_q8 y,
                        double* x_mm, double* y_mm, double* phi_deg) {
  // The reference gets the core's inputs exactly (the quantised x, y too).
  ref::Transform t{};
  Status s = ref::camera_transform(kErs1100, head, legs, &t);
  if (s == Status::ok) s = ref::ground_point(t, kErs1100Camera, kind, x / 256.0, y / 256.0, x_mm, y_mm);
  if (s == Status::ok) s = ref::image_tilt(t, phi_deg);
  return s;
}

Status core_ground(const HeadAngles& head, const LegHeights& legs, CameraKind kind, subpx_q8 x, subpx_q8 y,
                   double* x_mm, double* y_mm, double* phi_deg) {
  CameraModel model{};
  CameraTransform t{};
  GroundPoint g{};
  Angle phi{0};
  Status s = make_camera_model(kErs1100Camera, kind, &model);
  if (s == Status::ok) s = camera_transform(kErs1100, head, legs, &t);
  if (s == Status::ok) s = ground_point(t, model, x, y, &g);
  if (s == Status::ok) s = image_tilt(t, &phi);
  *x_mm = g.x / 16.0;
  *y_mm = g.y / 16.0;
  *phi_deg = angle_to_deg_q16(phi) / 65536.0;
  return s;
}

int run(const GroundOptions& o, const CLI::App& app) {
  eval::Failure f;
  host::CameraState state;
  if (!eval::camera_from_options(o.camera, &state, &f)) return fail(f.status, f.error + "; " + usage_line(app), true);
  HeadAngles head{};
  LegHeights legs{};
  const char* unfit = nullptr;
  if (!host::to_core_camera(state, &head, &legs, &unfit)) return fail(Status::invalid_argument, unfit, true);
  subpx_q8 x = 0, y = 0;
  if (!host::pixels_to_subpx(o.x_px, &x) || !host::pixels_to_subpx(o.y_px, &y)) {
    return fail(Status::outside_image, eval::camera_status_message(Status::outside_image));
  }
  double x_mm = 0, y_mm = 0, phi_deg = 0;
  const Status s = o.reference ? reference_ground(head, legs, o.camera.kind, x, y, &x_mm, &y_mm, &phi_deg)
                               : core_ground(head, legs, o.camera.kind, x, y, &x_mm, &y_mm, &phi_deg);
  if (s != Status::ok) return fail(s, eval::camera_status_message(s));
  return print_json(
      Json{{"status", "ok"}, {"x_mm", rounded(x_mm, 1e4)}, {"y_mm", rounded(y_mm, 1e4)}, {"phi_deg", rounded(phi_deg, 1e6)}});
}

}  // namespace

void add_ground_command(CLI::App* app, int* exit_status) {
  auto o = std::make_shared<GroundOptions>();
  app->description(wrap(
      "turf ground: the field point (mm, Sigma_robot: x right, y forward) seen at image point (X, Y) px, and the "
      "image tilt phi (thesis ch. 3), by the core or, with --reference, by the double reference."));
  add_camera_options(app, &o->camera, "pinhole");
  app->add_flag("--reference", o->reference, "the double-precision reference instead of the core");
  app->add_option("X", o->x_px, "image column, px")->required();
  app->add_option("Y", o->y_px, "image row, px")->required();
  app->callback([o, exit_status, app] { *exit_status = run(*o, *app); });
}

}  // namespace cli
}  // namespace turf
