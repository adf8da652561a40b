// turf lines FRAME.pam: the walls and painted lines of one frame (thesis sec.
// 2.3) and their observation (lambda, zeta) as one JSON object; docs/lines.md
// describes every field.
#include "cli/frame_step.hpp"
#include "eval/pictures.hpp"

namespace turf {
namespace cli {

namespace {

struct LinesOptions {
  FrameStepOptions step;
  LineParams params = kDefaultLineParams;
  bool points = false;
};

}  // namespace

void add_lines_command(CLI::App* app, int* exit_status) {
  auto o = std::make_shared<LinesOptions>();
  app->description(wrap(
      "turf lines: the walls and painted lines of one frame (thesis sec. 2.3) and their observation (lambda, zeta) "
      "in the robot frame (sec. 4.3.1). The camera state is the frame's side file FRAME.json (the robot's reading: "
      "tilt_deg, pan_deg, roll_deg, legs_mm, and the camera model) unless given by the options."));
  add_frame_options(app, &o->step);
  add_choice(app, "--polarity", &o->params.polarity, kPolarityRuleNames,
             "polarity by the 2-D gradient (default), or the thesis's left/right rule (docs/lines.md)");
  add_choice(app, "--edge-pixel", &o->params.edge_pixel, kEdgePixelRuleNames,
             "eq. 2.3.2 on the mixed pixel (default), or on the boundary pixel (the thesis)");
  add_choice(app, "--kind-rule", &o->params.kind_rule, kKindRuleNames,
             "wall / line / unknown from the band beyond the edge (default), or the thesis's field-pixel counts "
             "(docs/lines.md)");
  add_choice(app, "--hough", &o->params.hough, kHoughRuleNames,
             "vote each point near its gradient's direction, then re-vote the peak's angle in full (default), or "
             "every angle (the thesis; docs/lines.md)");
  add_reference_flag(app, &o->step);
  app->add_flag("--points", o->points, "add the sub-pixel edge points");
  add_png_option(app, &o->step,
                 "the frame 4x with the points and segments (lines red, walls blue, unknown yellow; points: left "
                 "cyan, right magenta)");
  app->footer(
      "Prints {\"status\":\"ok\",\"kind_rule\",\"hough\",\"edge_points\":N,\"edge_points_dropped\":N,\"segments\":[{\n"
      "\"polarity\",\"theta_deg\",\"rho_px\",\"votes\",\"reliability\",\"kind\",\"field_pixels\":[n,n],\n"
      "\"band\":[narrow,open,other],\"end_px\":[x0,y0,x1,y1],\"end_mm\":[x0,y0,x1,y1]|null,\"clipped\":[b,b],\n"
      "\"lambda_mm\",\"zeta_deg\",\"field_toward_robot\",\"usable\",\"why_unusable\"}],\n"
      "\"painted\":{\"lambda_mm\",\"zeta_deg\"}|null} (pixels in Sigma_image, mm in Sigma_robot: x right,\n"
      "y forward; painted: both edges of one painted line, at its centre),\n"
      "or {\"status\":\"<name>\",\"error\":\"...\"} with exit status 1 (2 for bad usage).");
  app->callback([o, exit_status] {
    const LineParams params = o->params;
    const bool points = o->points;
    const auto step = [params](const eval::FrameWithCamera& input, eval::Implementation impl, eval::LinesReport* r,
                               eval::Failure* f) { return eval::report_lines(input, params, impl, r, f); };
    const auto to_json = [points](const eval::LinesReport& r) { return eval::lines_json(r, points); };
    *exit_status = run_frame_step<eval::LinesReport>(o->step, step, eval::write_lines_picture, to_json);
  });
}

}  // namespace cli
}  // namespace turf
