// turf robots FRAME.pam: the other robots of one frame (thesis sec. 2.4): the
// pixel where each stands on the carpet and that point on the field, as one
// JSON object; docs/robots.md describes every field.
#include "cli/frame_step.hpp"
#include "eval/pictures.hpp"

namespace turf {
namespace cli {

namespace {

struct RobotsOptions {
  FrameStepOptions step;
  FootRule foot = kDefaultFootRule;
};

}  // namespace

void add_robots_command(CLI::App* app, int* exit_status) {
  auto o = std::make_shared<RobotsOptions>();
  app->description(wrap(
      "turf robots: the other robots of one frame (thesis sec. 2.4): the pixel where each stands on the carpet, "
      "and that point on the field. The camera state is the frame's side file FRAME.json (the robot's reading) "
      "unless given by the options, as for `turf lines`."));
  add_frame_options(app, &o->step);
  add_choice(app, "--foot", &o->foot, kFootRuleNames,
             "the found foot's image point: the first dark-green pixel's centre (the thesis), or half a step back "
             "from it, where the carpet begins (the default; docs/robots.md)");
  add_reference_flag(app, &o->step);
  add_png_option(app, &o->step,
                 "the frame 4x with each robot's centre (white), start line (yellow), searches (green: found dark "
                 "green, grey: reached the border) and foot (red: found, orange: the robot is nearer than this)");
  app->footer(
      "Prints {\"status\":\"ok\",\"tilt\":\"ok\"|\"<status>\",\"runs_dropped\":N,\"robots\":[{\"team\":\"red\"|\"blue\",\n"
      "\"pixels\",\"centre_px\":[x,y],\"foot_px\":[x,y]|null,\"found\":true|false,\"x_mm\",\"y_mm\",\"distance_mm\",\n"
      "\"usable\",\"why_unusable\"}]} (mm in Sigma_robot: x right, y forward; null unless usable;\n"
      "runs_dropped > 0: a team had more sticker runs than any field scene and gave no robot),\n"
      "or {\"status\":\"<name>\",\"error\":\"...\"} with exit status 1 (2 for bad usage).");
  app->callback([o, exit_status] {
    const FootRule foot = o->foot;
    const auto step = [foot](const eval::FrameWithCamera& input, eval::Implementation impl, eval::RobotsReport* r,
                             eval::Failure* f) { return eval::report_robots(input, foot, impl, r, f); };
    *exit_status = run_frame_step<eval::RobotsReport>(o->step, step, eval::write_robots_picture, eval::robots_json);
  });
}

}  // namespace cli
}  // namespace turf
