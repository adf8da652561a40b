// turf lines FRAME.pam: the walls and painted lines of one frame (thesis sec.
// 2.3) and their observation (lambda, zeta) as one JSON object; docs/lines.md
// describes every field.
#include <memory>

#include "cli/camera_options.hpp"
#include "eval/frame_reports.hpp"
#include "eval/pictures.hpp"

namespace turf {
namespace cli {

namespace {

struct LinesOptions {
  std::string frame, png;
  eval::CameraOptions camera;
  LineParams params = kDefaultLineParams;
  bool reference = false, points = false;
};

int run(const LinesOptions& o) {
  const auto input = std::make_unique<eval::FrameWithCamera>();
  eval::Failure f;
  if (!eval::load_frame(o.frame, o.camera, eval::CameraSource::reading, input.get(), &f)) return fail(f);
  eval::LinesReport report;
  const eval::Implementation impl = o.reference ? eval::Implementation::reference : eval::Implementation::core;
  if (!eval::report_lines(*input, o.params, impl, &report, &f)) return fail(f);
  std::string why;
  if (!o.png.empty() && !eval::write_lines_picture(o.png, input->frame, report, &why)) return fail("cannot_write", why);
  return print_json(eval::lines_json(report, o.points));
}

}  // namespace

void add_lines_command(CLI::App* app, int* exit_status) {
  auto o = std::make_shared<LinesOptions>();
  app->description(wrap(
      "turf lines: the walls and painted lines of one frame (thesis sec. 2.3) and their observation (lambda, zeta) "
      "in the robot frame (sec. 4.3.1). The camera state is the frame's side file FRAME.json (the robot's reading: "
      "tilt_deg, pan_deg, roll_deg, legs_mm, and the camera model) unless given by the options."));
  app->add_option("FRAME.pam", o->frame, "the frame (docs/formats.md)")->required();
  add_camera_options(app, &o->camera, "the side file's, else pinhole");
  add_choice(app, "--polarity", &o->params.polarity, kPolarityRuleNames,
             "polarity by the 2-D gradient (default), or the thesis's left/right rule (docs/lines.md)");
  add_choice(app, "--edge-pixel", &o->params.edge_pixel, kEdgePixelRuleNames,
             "eq. 2.3.2 on the mixed pixel (default), or on the boundary pixel (the thesis)");
  app->add_flag("--reference", o->reference, "run the double-precision reference instead of the core");
  app->add_flag("--points", o->points, "add the sub-pixel edge points");
  app->add_option("--png", o->png,
                  "the frame 4x with the points and segments (lines red, walls blue, unknown yellow; points: left "
                  "cyan, right magenta)")
      ->type_name("FILE");
  app->footer(
      "Prints {\"status\":\"ok\",\"edge_points\":N,\"edge_points_dropped\":N,\"segments\":[{\"polarity\",\n"
      "\"theta_deg\",\"rho_px\",\"votes\",\"reliability\",\"kind\",\"end_px\":[x0,y0,x1,y1],\n"
      "\"end_mm\":[x0,y0,x1,y1]|null,\"clipped\":[b,b],\"lambda_mm\",\"zeta_deg\",\"field_toward_robot\",\n"
      "\"usable\",\"why_unusable\"}]} (pixels in Sigma_image, mm in Sigma_robot: x right, y forward),\n"
      "or {\"status\":\"<name>\",\"error\":\"...\"} with exit status 1 (2 for bad usage).");
  app->callback([o, exit_status] { *exit_status = run(*o); });
}

}  // namespace cli
}  // namespace turf
