// turf render --pose X,Y,THETA_DEG <camera> [scene options] -o NAME.pam [--png FILE]:
// renders one synthetic frame (NAME.pam) and its camera state and truth
// (NAME.json, docs/formats.md); --png also writes a picture for people.
#include "cli/camera_options.hpp"
#include "host/frame_files.hpp"
#include "host/png.hpp"
#include "sim/render.hpp"
#include "sim/side_file.hpp"

namespace turf {
namespace cli {

namespace {

struct RenderOptions {
  eval::CameraOptions camera;
  std::vector<double> pose;
  std::vector<sim::OtherRobot> robots;
  std::vector<double> ball;
  int clutter = -1;  // -1: the scene's default
  bool green_person = false, no_lines = false, clean = false;
  std::uint64_t seed = 1;
  std::string out, png;
};

// "X,Y,THETA_DEG,red|blue"
std::string parse_robot(const std::string& text, sim::OtherRobot* out) {
  const auto comma = text.rfind(',');
  std::vector<double> p;
  Team team{};
  if (comma != std::string::npos && enum_from_name(text.substr(comma + 1).c_str(), &team) == Status::ok) {
    std::string rest = text.substr(0, comma);
    for (std::size_t at = 0; at <= rest.size();) {
      const std::size_t next = std::min(rest.find(',', at), rest.size());
      double v = 0;
      if (!CLI::detail::lexical_cast(rest.substr(at, next - at), v)) break;
      p.push_back(v);
      at = next + 1;
    }
  }
  if (p.size() != 3) return "--robot needs X,Y,THETA_DEG,red|blue";
  *out = sim::OtherRobot{sim::FieldPose{p[0], p[1], p[2]}, team};
  return "";
}

int run(const RenderOptions& o) {
  eval::Failure f;
  sim::RenderRequest req;
  if (!eval::camera_from_options(o.camera, &req.reading, &f)) return fail(f);
  req.pose = sim::FieldPose{o.pose[0], o.pose[1], o.pose[2]};
  req.scene.robots = o.robots;
  if (!o.ball.empty()) req.scene.ball = true, req.scene.ball_x_mm = o.ball[0], req.scene.ball_y_mm = o.ball[1];
  if (o.clutter >= 0) req.scene.clutter = o.clutter;
  req.scene.green_person = o.green_person;
  req.scene.painted_lines = !o.no_lines;
  req.seed = o.seed;
  req.scene.clutter_seed = o.seed;
  req.settings = o.clean ? sim::RenderSettings::clean() : sim::RenderSettings::thesis_conditions();
  req.settings.camera = o.camera.kind;
  Frame frame{};
  sim::Truth truth;
  std::string why;
  const std::string side = host::sidecar_path(o.out);
  if (!sim::render(req, &frame, &truth, &why)) return fail(Status::invalid_argument, why);
  if (!host::write_frame(o.out, frame, &why) || !host::write_sidecar(side, sim::sidecar_json(req, truth), &why) ||
      (!o.png.empty() && !host::write_frame_png(o.png, frame, 4, &why))) {
    return fail(Status::invalid_argument, why);
  }
  return print_json(Json{{"status", "ok"},
                         {"frame", o.out},
                         {"sidecar", side},
                         {"lines_in_view", truth.lines.size()},
                         {"robots_in_view", truth.robots.size()}});
}

}  // namespace

void add_render_command(CLI::App* app, int* exit_status) {
  auto o = std::make_shared<RenderOptions>();
  app->description(wrap(
      "turf render: one synthetic frame and its side file with the camera state and the truth "
      "(docs/synthetic_camera.md, docs/formats.md)."));
  add_numbers(app, "--pose", &o->pose, 3, "X,Y,THETA_DEG", "the observer's pose on the field (mm, deg)")->required();
  add_camera_options(app, &o->camera, "pinhole");
  app->add_option_function<std::vector<std::string>>(
         "--robot",
         [o](const std::vector<std::string>& v) {
           for (const std::string& r : v) parse_robot(r, &o->robots.emplace_back());
         },
         "another robot (repeatable)")
      ->type_name("X,Y,THETA_DEG,red|blue")
      ->take_all()
      ->check(CLI::Validator([](std::string& s) { sim::OtherRobot r; return parse_robot(s, &r); }, "ROBOT"));
  add_numbers(app, "--ball", &o->ball, 2, "X,Y", "the ball on the field (mm)");
  app->add_option("--clutter", o->clutter, "clutter objects beyond the walls")->type_name("N")->check(CLI::Range(0, 100));
  app->add_flag("--green-person", o->green_person, "a person in green beyond the walls");
  app->add_flag("--no-lines", o->no_lines, "no painted lines (as in the thesis's exp. 2)");
  app->add_flag("--clean", o->clean, "no noise, no CDT errors, exact legs and angles");
  app->add_option("--seed", o->seed, "the noise's seed; the same seed gives the same bytes")
      ->type_name("N")
      ->check(CLI::Range(0.0, 9007199254740992.0));
  app->add_option("-o", o->out, "the frame's file (its side file NAME.json beside it)")->type_name("NAME.pam")->required();
  app->add_option("--png", o->png, "a picture for people: the luminance and the C-image side by side")
      ->type_name("FILE");
  app->callback([o, exit_status] { *exit_status = run(*o); });
}

}  // namespace cli
}  // namespace turf
