// turf robots FRAME.pam: the other robots of one frame (thesis sec. 2.4): the
// pixel where each stands on the carpet and that point on the field, as one
// JSON object; docs/robots.md describes every field.
#include <memory>

#include "cli/camera_options.hpp"
#include "eval/frame_reports.hpp"
#include "eval/pictures.hpp"

namespace turf {
namespace cli {

namespace {

struct RobotsOptions {
  std::string frame, png;
  eval::CameraOptions camera;
  FootRule foot = kDefaultFootRule;
  bool reference = false;
};

int run(const RobotsOptions& o) {
  const auto input = std::make_unique<eval::FrameWithCamera>();
  eval::Failure f;
  if (!eval::load_frame(o.frame, o.camera, eval::CameraSource::reading, input.get(), &f)) return fail(f);
  eval::RobotsReport report;
  const eval::Implementation impl = o.reference ? eval::Implementation::reference : eval::Implementation::core;
  if (!eval::report_robots(*input, o.foot, impl, &report, &f)) return fail(f);
  std::string why;
  if (!o.png.empty() && !eval::write_robots_picture(o.png, input->frame, report, &why)) {
    return fail("cannot_write", why);
  }
  return print_json(eval::robots_json(report));
}

}  // namespace

void add_robots_command(CLI::App* app, int* exit_status) {
  auto o = std::make_shared<RobotsOptions>();
  app->description(wrap(
      "turf robots: the other robots of one frame (thesis sec. 2.4): the pixel where each stands on the carpet, "
      "and that point on the field. The camera state is the frame's side file FRAME.json (the robot's reading) "
      "unless given by the options, as for `turf lines`."));
  app->add_option("FRAME.pam", o->frame, "the frame (docs/formats.md)")->required();
  add_camera_options(app, &o->camera, "the side file's, else pinhole");
  add_choice(app, "--foot", &o->foot, kFootRuleNames,
             "the found foot's image point: the first dark-green pixel's centre (the thesis), or half a step back "
             "from it, where the carpet begins (the default; docs/robots.md)");
  app->add_flag("--reference", o->reference, "run the double-precision reference instead of the core");
  app->add_option("--png", o->png,
                  "the frame 4x with each robot's centre (white), start line (yellow), searches (green: found dark "
                  "green, grey: reached the border) and foot (red: found, orange: the robot is nearer than this)")
      ->type_name("FILE");
  app->footer(
      "Prints {\"status\":\"ok\",\"tilt\":\"ok\"|\"<status>\",\"robots\":[{\"team\":\"red\"|\"blue\",\"pixels\",\n"
      "\"centre_px\":[x,y],\"foot_px\":[x,y]|null,\"found\":true|false,\"x_mm\",\"y_mm\",\"distance_mm\",\n"
      "\"usable\",\"why_unusable\"}]} (mm in Sigma_robot: x right, y forward; null unless usable),\n"
      "or {\"status\":\"<name>\",\"error\":\"...\"} with exit status 1 (2 for bad usage).");
  app->callback([o, exit_status] { *exit_status = run(*o); });
}

}  // namespace cli
}  // namespace turf
