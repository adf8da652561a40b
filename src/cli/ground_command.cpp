// turf ground --tilt DEG --pan DEG --roll DEG (--legs H1,H2,H3 | --posture NAME)
//            [--camera pinhole|thesis] [--reference] X Y
// The field point (mm, Sigma_robot: x right, y forward) seen at image point
// (X, Y) pixels, and the image tilt phi, as one JSON object. --reference uses
// the double-precision reference instead of the fixed-point core.
#include <cstdio>
#include <cstring>
#include <string>

#include "cli/args.hpp"
#include "cli/commands.hpp"
#include "reference/camera_geometry.hpp"
#include "turf/camera.hpp"

namespace turf {
namespace cli {

namespace {

constexpr const char* kUsage =
    "usage: turf ground --tilt DEG --pan DEG --roll DEG (--legs H1,H2,H3 | --posture NAME) "
    "[--camera pinhole|thesis] [--reference] X Y";

}  // namespace

int ground_command(int argc, char** argv) {
  CameraOptions camera;
  bool reference = false;
  const char* positional[2] = {nullptr, nullptr};
  int npos = 0;
  for (int i = 1; i < argc; ++i) {
    std::string why;
    const OptionResult r = parse_camera_option(argc, argv, &i, &camera, &why);
    if (r == OptionResult::bad) return fail(Status::invalid_argument, why, true);
    if (r == OptionResult::taken) continue;
    const char* a = argv[i];
    if (std::strcmp(a, "--reference") == 0) {
      reference = true;
    } else if (a[0] == '-' && a[1] == '-') {
      return fail(Status::invalid_argument, std::string("unknown option ") + a + "; " + kUsage, true);
    } else if (npos < 2) {
      positional[npos++] = a;
    } else {
      return fail(Status::invalid_argument, kUsage, true);
    }
  }
  Status status = Status::ok;
  std::string why;
  if (!finish_camera_options(&camera, &status, &why)) return fail(status, why + "; " + kUsage, true);
  double x_px = 0, y_px = 0;
  if (npos != 2 || !parse_number(positional[0], &x_px) || !parse_number(positional[1], &y_px)) {
    return fail(Status::invalid_argument, kUsage, true);
  }
  HeadAngles head{};
  LegHeights legs{};
  if (!to_core_camera(camera, &head, &legs, &why)) return fail(Status::invalid_argument, why, true);
  const CameraKind kind = camera.kind;
  subpx_q8 x = 0, y = 0;
  if (!pixels_to_subpx(x_px, &x) || !pixels_to_subpx(y_px, &y)) return fail(Status::outside_image, camera_status_message(Status::outside_image));

  double x_mm = 0, y_mm = 0, phi_deg = 0;
  Status s = Status::ok;
  if (reference) {
    // The reference gets the core's inputs exactly (the quantised x, y too).
    ref::Transform t{};
    s = ref::camera_transform(kErs1100, head, legs, &t);
    if (s == Status::ok) s = ref::ground_point(t, kErs1100Camera, kind, x / 256.0, y / 256.0, &x_mm, &y_mm);
    if (s == Status::ok) s = ref::image_tilt(t, &phi_deg);
  } else {
    CameraModel model{};
    CameraTransform t{};
    GroundPoint g{};
    Angle phi{0};
    s = make_camera_model(kErs1100Camera, kind, &model);
    if (s == Status::ok) s = camera_transform(kErs1100, head, legs, &t);
    if (s == Status::ok) s = ground_point(t, model, x, y, &g);
    if (s == Status::ok) s = image_tilt(t, &phi);
    x_mm = g.x / 16.0;
    y_mm = g.y / 16.0;
    phi_deg = angle_to_deg_q16(phi) / 65536.0;
  }
  if (s != Status::ok) return fail(s, camera_status_message(s));
  std::printf("{\"status\":\"ok\",\"x_mm\":%.4f,\"y_mm\":%.4f,\"phi_deg\":%.6f}\n", x_mm, y_mm, phi_deg);
  return 0;
}

}  // namespace cli
}  // namespace turf
